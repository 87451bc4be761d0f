// The frame graph's two faces towards passes: the context a record function gets (the images and
// buffers it declared) and the builder a declaration uses (frame_graph.h).
#include "frame_graph.h"

#include <cstring>
#include <stdexcept>

#include "pipeline.h"
#include "vk_check.h"

namespace medusa {
// ---- PassContext ------------------------------------------------------------------------------

namespace {

void check_declared(const PassDecl& pass, ImageRef image, const std::string& imageName)
{
    for (const ImageUse& use : pass.uses)
        if (use.image.index == image.index) return;
    throw std::logic_error("pass '" + pass.name + "' uses image '" + imageName + "' it did not declare");
}

}  // namespace

VkImageView PassContext::view(ImageRef image) const
{
    check_declared(pass, image, graph.images_.at(image.index).name);
    return graph.images_[image.index].view;
}

VkImage PassContext::image(ImageRef image) const
{
    check_declared(pass, image, graph.images_.at(image.index).name);
    return graph.images_[image.index].image;
}

const ImageDesc& PassContext::desc(ImageRef image) const
{
    check_declared(pass, image, graph.images_.at(image.index).name);
    return graph.images_[image.index].desc;
}

void record_image_copy(PassContext& ctx, const ImageCopy& copy)
{
    const ImageDesc& d = ctx.desc(copy.image);
    VkBufferImageCopy region{};
    region.imageSubresource = {aspect_of(d.format), 0, 0, 1};
    region.imageExtent = {d.width, d.height, 1};
    vkCmdCopyImageToBuffer(ctx.cmd, ctx.image(copy.image), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, copy.buffer, 1,
                           &region);
}

void record_image_resolve(PassContext& ctx, const ImageResolve& resolve)
{
    const ImageDesc& d = ctx.desc(resolve.source);
    VkImageResolve region{};
    region.srcSubresource = region.dstSubresource = {aspect_of(d.format), 0, 0, 1};
    region.extent = {d.width, d.height, 1};
    vkCmdResolveImage(ctx.cmd, ctx.image(resolve.source), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                      ctx.image(resolve.target), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
}

void record_image_to_image_copy(PassContext& ctx, const ImageToImageCopy& copy)
{
    const ImageDesc& d = ctx.desc(copy.source);
    VkImageCopy region{};
    region.srcSubresource = region.dstSubresource = {aspect_of(d.format), 0, 0, 1};
    region.extent = {d.width, d.height, 1};
    vkCmdCopyImage(ctx.cmd, ctx.image(copy.source), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, ctx.image(copy.target),
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
}

VkBuffer PassContext::buffer(BufferRef buffer) const
{
    const std::string& name = graph.buffers_.at(buffer.index).name;
    for (const BufferUse& use : pass.bufferUses)
        if (use.buffer.index == buffer.index) return graph.buffers_[buffer.index].buffer;
    throw std::logic_error("pass '" + pass.name + "' uses buffer '" + name + "' it did not declare");
}

VkDescriptorSet PassContext::allocate_set(VkDescriptorSetLayout layout) const
{
    return allocate_descriptor_set(context.device(), graph.slots_[graph.slot_].descriptors, layout);
}

void PassContext::set_viewport(uint32_t width, uint32_t height) const
{
    const VkViewport viewport{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, {width, height}};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

// ---- PassBuilder ------------------------------------------------------------------------------

PassBuilder& PassBuilder::add(ImageRef image, Use use, LoadOp load, VkClearValue clear)
{
    if (!image.valid()) throw std::logic_error("pass '" + graph_.passes_[index_].name + "' declares an invalid image");
    for (const ImageUse& u : graph_.passes_[index_].uses)
        if (u.image.index == image.index)
            throw std::logic_error("pass '" + graph_.passes_[index_].name + "' declares image '" +
                                   graph_.images_[image.index].name + "' twice");
    graph_.passes_[index_].uses.push_back({image, use, load, clear});
    return *this;
}

PassBuilder& PassBuilder::add(BufferRef buffer, BufferUsage usage)
{
    PassDecl& pass = graph_.passes_[index_];
    if (!buffer.valid()) throw std::logic_error("pass '" + pass.name + "' declares an invalid buffer");
    for (const BufferUse& u : pass.bufferUses)
        if (u.buffer.index == buffer.index)
            throw std::logic_error("pass '" + pass.name + "' declares buffer '" + graph_.buffers_[buffer.index].name +
                                   "' twice");
    pass.bufferUses.push_back({buffer, usage});
    return *this;
}
PassBuilder& PassBuilder::vertex_input(BufferRef buffer)
{
    return add(buffer, BufferUsage::VertexInput);
}
PassBuilder& PassBuilder::storage_read(BufferRef buffer)
{
    return add(buffer, BufferUsage::StorageRead);
}
PassBuilder& PassBuilder::fragment_storage_read(BufferRef buffer)
{
    return add(buffer, BufferUsage::FragmentStorageRead);
}
PassBuilder& PassBuilder::storage_write(BufferRef buffer)
{
    return add(buffer, BufferUsage::StorageWrite);
}

PassBuilder& PassBuilder::transfer_src(BufferRef buffer)
{
    return add(buffer, BufferUsage::TransferSrc);
}

PassBuilder& PassBuilder::sample(ImageRef image, Use use)
{
    return add(image, use);
}
PassBuilder& PassBuilder::storage_read(ImageRef image)
{
    return add(image, Use::StorageRead);
}
// A storage write may be an image's first use: what it does not write is undefined, as after a
// DontCare load.
PassBuilder& PassBuilder::storage_write(ImageRef image)
{
    return add(image, Use::StorageWrite, LoadOp::DontCare);
}
PassBuilder& PassBuilder::transfer_src(ImageRef image)
{
    return add(image, Use::TransferSrc);
}
PassBuilder& PassBuilder::transfer_dst(ImageRef image)
{
    return add(image, Use::TransferDst, LoadOp::DontCare);
}

PassBuilder& PassBuilder::render_area(uint32_t width, uint32_t height)
{
    graph_.passes_[index_].area = {width, height};
    return *this;
}
PassBuilder& PassBuilder::depth_read(ImageRef image)
{
    return add(image, Use::DepthRead);
}

PassBuilder& PassBuilder::color(ImageRef image, LoadOp load, glm::vec4 clear)
{
    VkClearValue value{};
    std::memcpy(value.color.float32, &clear, sizeof(float) * 4);
    return add(image, Use::ColorAttachment, load, value);
}

PassBuilder& PassBuilder::depth(ImageRef image, LoadOp load, float clear)
{
    VkClearValue value{};
    value.depthStencil = {clear, 0};
    return add(image, Use::DepthAttachment, load, value);
}

PassBuilder& PassBuilder::group(const std::string& id)
{
    graph_.passes_[index_].group = id;
    return *this;
}

PassBuilder& PassBuilder::set_record(std::function<void(PassContext&)> fn)
{
    graph_.passes_[index_].record = std::move(fn);
    return *this;
}

}  // namespace medusa
