#include "frame_graph.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include <glm/gtc/packing.hpp>

#include "image_io.h"
#include "texels.h"
#include "pipeline.h"
#include "vk_check.h"

namespace medusa {

// ---- FrameGraph (PassContext and PassBuilder: pass_builder.cpp) ----------------------------

namespace {

VkImageUsageFlags usage_bit(Use use)
{
    switch (use) {
    case Use::SampledFragment:
    case Use::SampledVertex:
    case Use::SampledCompute: return VK_IMAGE_USAGE_SAMPLED_BIT;
    case Use::StorageRead:
    case Use::StorageWrite: return VK_IMAGE_USAGE_STORAGE_BIT;
    case Use::ColorAttachment: return VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    case Use::DepthAttachment:
    case Use::DepthRead: return VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    case Use::TransferSrc: return VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    case Use::TransferDst: return VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    case Use::Present: return 0;
    }
    return 0;
}

bool is_attachment(Use use)
{
    return use == Use::ColorAttachment || use == Use::DepthAttachment || use == Use::DepthRead;
}

std::string shape_key(const ImageDesc& d)
{
    char key[128];
    std::snprintf(key, sizeof key, "%d:%ux%u:m%u:l%u:c%d:u%x:s%d", d.format, d.width, d.height, d.mipLevels, d.layers,
                  d.cube ? 1 : 0, d.usage, int(d.samples));
    return key;
}

VkAttachmentLoadOp load_op(LoadOp op)
{
    switch (op) {
    case LoadOp::Clear: return VK_ATTACHMENT_LOAD_OP_CLEAR;
    case LoadOp::Load: return VK_ATTACHMENT_LOAD_OP_LOAD;
    case LoadOp::DontCare: return VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    }
    return VK_ATTACHMENT_LOAD_OP_LOAD;
}

// The per-frame descriptor pool (PassContext::allocate_set), reset at begin_frame(). A frame with
// two skin surfaces allocates about 40 sets (16 a surface); 2048 leaves room for many more.
// A set holds at most kSamplersPerSet combined image samplers (the skin composite has 10).
constexpr uint32_t kMaxSetsPerFrame = 2048;
constexpr uint32_t kSamplersPerSet = 16;

}  // namespace

FrameGraph::FrameGraph(Context& context, uint32_t frameSlots) : context_(context)
{
    if (frameSlots < 1 || frameSlots > kMaxFramesInFlight)
        throw std::logic_error("FrameGraph: " + std::to_string(frameSlots) + " frame slots (1 to " +
                               std::to_string(kMaxFramesInFlight) + ")");
    slots_.resize(frameSlots);
    for (FrameSlot& slot : slots_)
        slot.descriptors =
            create_descriptor_pool(context, kMaxSetsPerFrame,
                                   {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kMaxSetsPerFrame * kSamplersPerSet},
                                    {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kMaxSetsPerFrame},
                                    {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, kMaxSetsPerFrame},
                                    {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, kMaxSetsPerFrame},
                                    {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kMaxSetsPerFrame}});
}

FrameGraph::~FrameGraph() = default;

void FrameGraph::begin_frame(uint32_t slot)
{
    if (slot >= slots_.size())
        throw std::logic_error("FrameGraph::begin_frame: slot " + std::to_string(slot) + " of a graph with " +
                               std::to_string(slots_.size()));
    slot_ = slot;
    VK_CHECK(vkResetDescriptorPool(context_.device(), slots_[slot].descriptors, 0));
    images_.clear();
    buffers_.clear();
    passes_.clear();
    dumps_.clear();
}

ImageRef FrameGraph::create(const std::string& name, ImageDesc desc)
{
    Logical logical;
    logical.name = name;
    logical.desc = desc;
    images_.push_back(std::move(logical));
    return ImageRef{static_cast<uint32_t>(images_.size() - 1)};
}

ImageRef FrameGraph::create_cleared(const std::string& name, ImageDesc desc, VkClearValue clear)
{
    const ImageRef image = create(name, desc);
    images_[image.index].firstUseClear = clear;
    return image;
}

ImageRef FrameGraph::import(const std::string& name, VkImage image, VkImageView view, const ImageDesc& desc,
                            const ImportOptions& options)
{
    Logical logical;
    logical.name = name;
    logical.desc = desc;
    logical.imported = true;
    logical.image = image;
    logical.view = view;
    logical.importOptions = options;
    images_.push_back(std::move(logical));
    return ImageRef{static_cast<uint32_t>(images_.size() - 1)};
}

ImageRef FrameGraph::import(const Image& image, const ImportOptions& options)
{
    return import(image.name(), image.get(), image.view(), image.desc(), options);
}

BufferRef FrameGraph::import_buffer(const std::string& name, VkBuffer buffer)
{
    buffers_.push_back({name, buffer});
    return BufferRef{static_cast<uint32_t>(buffers_.size() - 1)};
}

PassBuilder FrameGraph::add_pass(const std::string& name)
{
    PassDecl pass;
    pass.name = name;
    passes_.push_back(std::move(pass));
    return PassBuilder(*this, passes_.size() - 1);
}

ImageRef FrameGraph::find(const std::string& name) const
{
    for (uint32_t i = 0; i < images_.size(); ++i)
        if (images_[i].name == name) return ImageRef{i};
    return ImageRef{};
}

std::vector<std::string> FrameGraph::written_image_names() const
{
    std::vector<bool> written(images_.size(), false);
    for (const PassDecl& pass : passes_)
        for (const ImageUse& use : pass.uses)
            if (is_write(use.use)) written[use.image.index] = true;
    std::vector<std::string> names;
    for (uint32_t i = 0; i < images_.size(); ++i)
        if ((images_[i].imported ? images_[i].importOptions.listed : written[i]) &&
            images_[i].desc.samples == VK_SAMPLE_COUNT_1_BIT)
            names.push_back(images_[i].name);
    return names;
}

VkRenderPass FrameGraph::compatible_render_pass(const std::vector<VkFormat>& colors, VkFormat depth,
                                                VkSampleCountFlagBits samples)
{
    // Load ops and layouts do not affect render pass compatibility; formats and sample counts do.
    std::vector<Attachment> attachments;
    for (VkFormat format : colors) attachments.push_back({format, Use::ColorAttachment, LoadOp::Clear, samples});
    if (depth != VK_FORMAT_UNDEFINED) attachments.push_back({depth, Use::DepthAttachment, LoadOp::Clear, samples});
    return render_pass_for(attachments);
}

std::vector<FrameGraph::Attachment> FrameGraph::attachments_of(const PassDecl& pass) const
{
    std::vector<Attachment> attachments;
    for (const ImageUse& use : pass.uses)
        if (is_attachment(use.use)) {
            const ImageDesc& desc = images_[use.image.index].desc;
            attachments.push_back({desc.format, use.use, use.load, desc.samples});
        }
    return attachments;
}

std::string FrameGraph::dump_file_name(int number, const std::string& pass, const std::string& image)
{
    std::string file = (number < 10 ? "0" : "") + std::to_string(number) + "-" + pass + "-" + image + ".exr";
    std::replace_if(
        file.begin(), file.end(), [](char c) { return c == '/' || c == ' ' || c == ':'; }, '_');
    return file;
}

namespace {

void record_dump_copies(PassContext& ctx, const std::vector<ImageCopy>& copies)
{
    for (const ImageCopy& copy : copies) record_image_copy(ctx, copy);
}

}  // namespace

void FrameGraph::add_dump_passes()
{
    std::vector<PassDecl> declared = std::move(passes_);
    passes_.clear();
    for (size_t number = 0; number < declared.size(); ++number) {
        std::vector<ImageRef> written;
        for (const ImageUse& use : declared[number].uses)
            if (is_write(use.use) && images_[use.image.index].desc.samples == VK_SAMPLE_COUNT_1_BIT)
                written.push_back(use.image);
        const std::string name = declared[number].name;
        passes_.push_back(std::move(declared[number]));
        if (written.empty()) continue;

        PassBuilder dump = add_pass("dump:" + name);
        passes_.back().dump = true;
        std::vector<ImageCopy> copies;
        for (ImageRef image : written) {
            const Logical& logical = images_[image.index];
            const VkDeviceSize bytes =
                VkDeviceSize(logical.desc.width) * logical.desc.height * bytes_per_texel(logical.desc.format);
            dumps_.push_back(Dump{dump_file_name(int(number), name, logical.name), logical.desc,
                                  std::make_unique<Buffer>(context_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true)});
            dump.transfer_src(image);
            copies.push_back({image, dumps_.back().buffer->get()});
        }
        dump.record(copies, record_dump_copies);
    }
}

void FrameGraph::apply_first_use_clears()
{
    std::vector<bool> used(images_.size(), false);
    for (PassDecl& pass : passes_)
        for (ImageUse& use : pass.uses) {
            const uint32_t i = use.image.index;
            if (used[i]) continue;
            used[i] = true;
            const bool attachment = use.use == Use::ColorAttachment || use.use == Use::DepthAttachment;
            if (images_[i].firstUseClear && attachment && use.load == LoadOp::Load) {
                use.load = LoadOp::Clear;
                use.clear = *images_[i].firstUseClear;
            }
        }
}

std::vector<Lifetime> FrameGraph::lifetimes(std::vector<VkImageUsageFlags>& usage) const
{
    std::vector<Lifetime> lifetimes(images_.size(), Lifetime{"", -1, -1});
    usage.assign(images_.size(), 0);
    for (int p = 0; p < static_cast<int>(passes_.size()); ++p) {
        for (const ImageUse& use : passes_[p].uses) {
            const uint32_t i = use.image.index;
            Lifetime& life = lifetimes[i];
            if (life.first < 0 && !images_[i].imported && !(is_write(use.use) && use.load != LoadOp::Load))
                throw std::logic_error("pass '" + passes_[p].name + "' uses image '" + images_[i].name + "' as " +
                                       use_name(use.use) + " before any pass writes it");
            if (life.first < 0) life.first = p;
            life.last = p;
            usage[i] |= usage_bit(use.use);
        }
    }
    return lifetimes;
}

int FrameGraph::pool_image_for(const std::string& key, const Logical& owner)
{
    for (size_t p = 0; p < pool_.size(); ++p) {
        if (pool_[p].usedThisFrame || pool_[p].key != key) continue;
        pool_[p].usedThisFrame = true;
        return static_cast<int>(p);
    }
    PoolImage image;
    image.key = key;
    image.image = std::make_unique<Image>(context_, owner.desc, "pool:" + owner.name);
    image.usedThisFrame = true;
    pool_.push_back(std::move(image));
    return static_cast<int>(pool_.size() - 1);
}

void FrameGraph::plan_slots()
{
    std::vector<VkImageUsageFlags> usage;
    const std::vector<Lifetime> lives = lifetimes(usage);
    std::vector<size_t> transient;
    std::vector<Lifetime> toAssign;
    for (size_t i = 0; i < images_.size(); ++i) {
        if (images_[i].imported || lives[i].first < 0) continue;  // unused transients get no memory
        // A canonical usage per format class, so that images used in different ways can still
        // share: only storage use (not allowed on every format) makes a separate shape.
        const VkImageUsageFlags common =
            VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
        images_[i].desc.usage =
            is_depth_format(images_[i].desc.format)
                ? common | VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT
                : common | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | (usage[i] & VK_IMAGE_USAGE_STORAGE_BIT);
        transient.push_back(i);
        toAssign.push_back({shape_key(images_[i].desc), lives[i].first, lives[i].last});
    }
    std::vector<std::string> slotKeys;
    const std::vector<int> slots = assign_slots(toAssign, slotKeys);

    // This frame's slots onto pool images of the same shape, creating any that are missing.
    for (PoolImage& p : pool_) p.usedThisFrame = false;
    std::vector<int> poolOfSlot(slotKeys.size(), -1);
    for (size_t t = 0; t < transient.size(); ++t) {
        int& pool = poolOfSlot[slots[t]];
        if (pool < 0) pool = pool_image_for(slotKeys[slots[t]], images_[transient[t]]);
        Logical& image = images_[transient[t]];
        image.slot = pool;
        image.image = pool_[pool].image->get();
        image.view = pool_[pool].image->view();
    }
}

ImageState& FrameGraph::state_of(uint32_t logical)
{
    const Logical& image = images_[logical];
    if (image.slot >= 0) return pool_[image.slot].state;
    auto [it, first] = importedStates_.try_emplace(image.image);
    if (first) it->second.layout = image.importOptions.layout;  // its state before the graph saw it
    return it->second;
}

void FrameGraph::record_barriers(VkCommandBuffer cmd, const PassDecl& pass, std::vector<bool>& seen)
{
    std::vector<VkImageMemoryBarrier2> barriers;
    for (const ImageUse& use : pass.uses) {
        const uint32_t i = use.image.index;
        const Logical& image = images_[i];
        ImageState& state = state_of(i);
        bool discard = false;
        if (!seen[i]) {
            seen[i] = true;
            discard = !image.imported || image.importOptions.discard;
            if (image.imported && image.importOptions.waitStage != VK_PIPELINE_STAGE_2_NONE) {
                state = ImageState{};
                state.writeStages = image.importOptions.waitStage;
            }
        }
        const std::optional<Barrier> b = transition(state, access_for(use.use, use.load == LoadOp::Load), discard);
        if (!b) continue;
        VkImageMemoryBarrier2 vb{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
        vb.srcStageMask = b->srcStages;
        vb.srcAccessMask = b->srcAccess;
        vb.dstStageMask = b->dstStages;
        vb.dstAccessMask = b->dstAccess;
        vb.oldLayout = b->oldLayout;
        vb.newLayout = b->newLayout;
        vb.srcQueueFamilyIndex = vb.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        vb.image = image.image;
        vb.subresourceRange = {aspect_of(image.desc.format), 0, VK_REMAINING_MIP_LEVELS, 0, VK_REMAINING_ARRAY_LAYERS};
        barriers.push_back(vb);
    }
    std::vector<VkBufferMemoryBarrier2> bufferBarriers;
    add_buffer_barriers(pass, bufferBarriers);
    if ((barriers.empty() && bufferBarriers.empty()) || pass.name == missingBarrierPass_) return;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = static_cast<uint32_t>(barriers.size());
    dep.pImageMemoryBarriers = barriers.data();
    dep.bufferMemoryBarrierCount = static_cast<uint32_t>(bufferBarriers.size());
    dep.pBufferMemoryBarriers = bufferBarriers.data();
    vkCmdPipelineBarrier2(cmd, &dep);
}

// Buffers keep their contents (there is no layout to discard), so their state carries across
// frames: a write waits for the previous frame's reads.
void FrameGraph::add_buffer_barriers(const PassDecl& pass, std::vector<VkBufferMemoryBarrier2>& barriers)
{
    for (const BufferUse& use : pass.bufferUses) {
        const VkBuffer buffer = buffers_[use.buffer.index].buffer;
        const std::optional<Barrier> b = transition(bufferStates_[buffer], access_for(use.usage), false);
        if (!b) continue;
        VkBufferMemoryBarrier2 vb{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
        vb.srcStageMask = b->srcStages;
        vb.srcAccessMask = b->srcAccess;
        vb.dstStageMask = b->dstStages;
        vb.dstAccessMask = b->dstAccess;
        vb.srcQueueFamilyIndex = vb.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        vb.buffer = buffer;
        vb.offset = 0;
        vb.size = VK_WHOLE_SIZE;
        barriers.push_back(vb);
    }
}

// A buffer read before any pass of the frame wrote it would see the last frame's data.
void FrameGraph::check_buffer_reads() const
{
    std::vector<bool> written(buffers_.size(), false);
    for (const PassDecl& pass : passes_)
        for (const BufferUse& use : pass.bufferUses) {
            if (use.usage == BufferUsage::StorageWrite) {
                written[use.buffer.index] = true;
            } else if (!written[use.buffer.index]) {
                throw std::logic_error("pass '" + pass.name + "' reads buffer '" + buffers_[use.buffer.index].name +
                                       "' before any pass of the frame wrote it");
            }
        }
}

VkRenderPass FrameGraph::render_pass_for(const std::vector<Attachment>& uses)
{
    std::vector<VkAttachmentDescription> attachments;
    std::vector<VkAttachmentReference> colorRefs;
    VkAttachmentReference depthRef{VK_ATTACHMENT_UNUSED, VK_IMAGE_LAYOUT_UNDEFINED};
    std::string key;
    for (const Attachment& use : uses) {
        const Access access = access_for(use.use);
        VkAttachmentDescription a{};
        a.format = use.format;
        a.samples = use.samples;
        a.loadOp = load_op(use.load);
        a.storeOp = use.use == Use::DepthRead ? VK_ATTACHMENT_STORE_OP_NONE : VK_ATTACHMENT_STORE_OP_STORE;
        a.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
        a.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        a.initialLayout = a.finalLayout = access.layout;  // the graph's barriers do every transition
        const VkAttachmentReference ref{static_cast<uint32_t>(attachments.size()), access.layout};
        if (use.use == Use::ColorAttachment)
            colorRefs.push_back(ref);
        else
            depthRef = ref;
        attachments.push_back(a);
        key += std::to_string(a.format) + "/" + std::to_string(a.loadOp) + "/" + std::to_string(a.storeOp) + "/" +
               std::to_string(a.initialLayout) + "/" + std::to_string(a.samples) + ";";
    }
    auto found = renderPasses_.find(key);
    if (found != renderPasses_.end()) return found->second;

    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = static_cast<uint32_t>(colorRefs.size());
    subpass.pColorAttachments = colorRefs.data();
    subpass.pDepthStencilAttachment = depthRef.attachment == VK_ATTACHMENT_UNUSED ? nullptr : &depthRef;
    VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    info.attachmentCount = static_cast<uint32_t>(attachments.size());
    info.pAttachments = attachments.data();
    info.subpassCount = 1;
    info.pSubpasses = &subpass;
    VkRenderPass renderPass;
    VK_CHECK(vkCreateRenderPass(context_.device(), &info, nullptr, &renderPass));
    renderPasses_.emplace(key, RenderPassHandle(context_.device(), renderPass));
    return renderPass;
}

VkFramebuffer FrameGraph::framebuffer_for(VkRenderPass renderPass, const PassDecl& pass, VkExtent2D extent)
{
    std::vector<VkImageView> views;
    char key[64];
    std::snprintf(key, sizeof key, "%p:%ux%u", static_cast<void*>(renderPass), extent.width, extent.height);
    std::string fullKey = key;
    for (const ImageUse& use : pass.uses) {
        if (!is_attachment(use.use)) continue;
        views.push_back(images_[use.image.index].view);
        std::snprintf(key, sizeof key, ":%p", static_cast<void*>(views.back()));
        fullKey += key;
    }
    auto found = framebuffers_.find(fullKey);
    if (found != framebuffers_.end()) return found->second;
    VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    info.renderPass = renderPass;
    info.attachmentCount = static_cast<uint32_t>(views.size());
    info.pAttachments = views.data();
    info.width = extent.width;
    info.height = extent.height;
    info.layers = 1;
    VkFramebuffer framebuffer;
    VK_CHECK(vkCreateFramebuffer(context_.device(), &info, nullptr, &framebuffer));
    framebuffers_.emplace(fullKey, FramebufferHandle(context_.device(), framebuffer));
    return framebuffer;
}

void FrameGraph::record_pass(VkCommandBuffer cmd, const PassDecl& pass, uint32_t index)
{
    PassContext ctx{cmd, context_, *this, pass};
    std::vector<VkClearValue> clears;
    for (const ImageUse& use : pass.uses) {
        if (!is_attachment(use.use)) continue;
        const ImageDesc& d = images_[use.image.index].desc;
        if (ctx.extent.width == 0)
            ctx.extent = {d.width, d.height};
        else if (ctx.extent.width != d.width || ctx.extent.height != d.height)
            throw std::logic_error("pass '" + pass.name + "' has attachments of different sizes");
        clears.push_back(use.clear);
    }
    const VkQueryPool queries = slots_[slot_].queries;
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, queries, 2 * index);
    if (!clears.empty()) {
        ctx.renderPass = render_pass_for(attachments_of(pass));
        VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
        begin.renderPass = ctx.renderPass;
        begin.framebuffer = framebuffer_for(ctx.renderPass, pass, ctx.extent);
        const VkExtent2D area = pass.area.width ? VkExtent2D{std::min(pass.area.width, ctx.extent.width),
                                                             std::min(pass.area.height, ctx.extent.height)}
                                                : ctx.extent;
        begin.renderArea = {{0, 0}, area};
        begin.clearValueCount = static_cast<uint32_t>(clears.size());
        begin.pClearValues = clears.data();
        vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
        ctx.set_viewport(area.width, area.height);
    }
    if (pass.record) pass.record(ctx);
    if (!clears.empty()) vkCmdEndRenderPass(cmd);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, queries, 2 * index + 1);
}

void FrameGraph::execute(VkCommandBuffer cmd)
{
    apply_first_use_clears();
    if (dump_) add_dump_passes();
    check_buffer_reads();
    plan_slots();

    FrameSlot& slot = slots_[slot_];
    reserve_queries(slot, static_cast<uint32_t>(passes_.size() * 2));
    vkCmdResetQueryPool(cmd, slot.queries, 0, slot.queryCapacity);

    std::vector<bool> seen(images_.size(), false);
    slot.recorded.clear();
    for (uint32_t p = 0; p < passes_.size(); ++p) {
        const PassDecl& pass = passes_[p];
        record_barriers(cmd, pass, seen);
        record_pass(cmd, pass, p);
        if (pass.dump)
            slot.recorded.emplace_back();
        else
            slot.recorded.push_back(PassTiming{pass.name, pass.group, pass.technique, 0.0, target_of(pass)});
    }

    // Leave imported images in the state their owner asked for (e.g. PRESENT_SRC).
    PassDecl finals;
    finals.name = "final";
    for (uint32_t i = 0; i < images_.size(); ++i)
        if (images_[i].imported && images_[i].importOptions.finalUse && seen[i])
            finals.uses.push_back({ImageRef{i}, *images_[i].importOptions.finalUse, LoadOp::Load, {}});
    record_barriers(cmd, finals, seen);

    // Device writes that the host reads after the fence (readbacks, dumps) need a memory barrier
    // to the host domain; a fence alone does not make them visible.
    VkMemoryBarrier2 host{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    host.srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    host.srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT;
    host.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    host.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &host;
    vkCmdPipelineBarrier2(cmd, &dep);
}

void FrameGraph::reserve_queries(FrameSlot& slot, uint32_t needed)
{
    if (needed <= slot.queryCapacity) return;
    slot.queries.reset();
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = std::max(needed, 128u);
    VkQueryPool pool;
    VK_CHECK(vkCreateQueryPool(context_.device(), &info, nullptr, &pool));
    slot.queries = QueryPoolHandle(context_.device(), pool);
    slot.queryCapacity = info.queryCount;
}

std::vector<PassTiming> FrameGraph::read_timings(uint32_t slotIndex)
{
    const FrameSlot& slot = slots_.at(slotIndex);
    std::vector<PassTiming> timings;
    const uint32_t passes = static_cast<uint32_t>(slot.recorded.size());
    if (passes == 0) return timings;
    std::vector<uint64_t> stamps(passes * 2);
    VK_CHECK(vkGetQueryPoolResults(context_.device(), slot.queries, 0, passes * 2, stamps.size() * 8, stamps.data(), 8,
                                   VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    const double period = context_.properties().limits.timestampPeriod;
    for (uint32_t p = 0; p < passes; ++p) {
        if (!slot.recorded[p]) continue;
        timings.push_back(*slot.recorded[p]);
        timings.back().gpuMs = double(stamps[2 * p + 1] - stamps[2 * p]) * period * 1e-6;
    }
    return timings;
}

PassTarget FrameGraph::target_of(const PassDecl& pass) const
{
    for (Use kind : {Use::ColorAttachment, Use::DepthAttachment, Use::StorageWrite})
        for (const ImageUse& use : pass.uses) {
            if (use.use != kind) continue;
            const ImageDesc& desc = images_[use.image.index].desc;
            const bool area = pass.area.width > 0;
            return {area ? pass.area.width : desc.width, area ? pass.area.height : desc.height, desc.format,
                    desc.samples};
        }
    return {};
}

void FrameGraph::write_dumps(const std::filesystem::path& directory)
{
    std::filesystem::create_directories(directory);
    for (const Dump& dump : dumps_)
        write_image(directory / dump.file, decode_texels(dump.buffer->mapped(), dump.desc, dump.file));
}

VkDeviceSize FrameGraph::transient_bytes() const
{
    VkDeviceSize total = 0;
    for (const PoolImage& p : pool_) total += p.image->bytes();
    return total;
}

std::vector<std::vector<std::string>> FrameGraph::aliasing_report() const
{
    std::vector<std::vector<std::string>> report(pool_.size());
    for (const Logical& image : images_)
        if (image.slot >= 0) report[image.slot].push_back(image.name);
    return report;
}

VkDeviceSize FrameGraph::pool_bytes(const std::vector<ImageRef>& images) const
{
    std::vector<bool> counted(pool_.size(), false);
    VkDeviceSize total = 0;
    for (ImageRef ref : images) {
        const int slot = images_.at(ref.index).slot;
        if (slot < 0 || counted[slot]) continue;
        counted[slot] = true;
        total += pool_[slot].image->bytes();
    }
    return total;
}

void FrameGraph::clear_pool()
{
    VK_CHECK(vkDeviceWaitIdle(context_.device()));
    framebuffers_.clear();
    pool_.clear();
    importedStates_.clear();
}

}  // namespace medusa
