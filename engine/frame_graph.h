// The frame scheduler. Passes declare the images they read and write and how; the graph then
//  - runs the passes in the order they were added, checking every read has a writer before it,
//  - gives transient images physical images from a pool that lives across frames, where images of
//    one shape whose lifetimes do not overlap share one image (and so its memory),
//  - derives every barrier and layout transition (synchronization2) from the declarations,
//  - builds a VkRenderPass and framebuffer for passes with attachments (so that synchronization
//    validation sees attachment hazards), and
//  - writes a timestamp pair around every pass.
// Frames in flight: a graph made for N frame slots keeps N descriptor pools and timestamp pools,
// so that a frame can be declared and recorded in one slot while the frame of another is still
// on the GPU; the caller waits for the last frame of a slot before it begins a frame in it.
#pragma once

#include <compare>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "context.h"
#include "graph_plan.h"
#include "handle.h"
#include "resources.h"

namespace medusa {

// The most frames the demo has in flight; everything the host writes per frame exists this often.
constexpr uint32_t kMaxFramesInFlight = 2;

struct ImageRef {
    uint32_t index = UINT32_MAX;
    bool valid() const { return index != UINT32_MAX; }
};

// A buffer the graph tracks: imported each frame (FrameGraph::import_buffer), its barriers derived
// from the passes' declarations like an image's.
struct BufferRef {
    uint32_t index = UINT32_MAX;
    bool valid() const { return index != UINT32_MAX; }
};

class FrameGraph;
struct PassDecl;

// What a pass's record function gets. The images it hands out are only those the pass declared:
// asking for another is a std::logic_error naming the pass and the image.
struct PassContext {
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    Context& context;
    FrameGraph& graph;
    const PassDecl& pass;
    VkRenderPass renderPass = VK_NULL_HANDLE;  // set for passes with attachments (already begun)
    VkExtent2D extent{};                       // attachment size, or 0 for passes without

    VkImageView view(ImageRef image) const;
    VkImage image(ImageRef image) const;
    const ImageDesc& desc(ImageRef image) const;
    VkBuffer buffer(BufferRef buffer) const;
    VkDescriptorSet allocate_set(VkDescriptorSetLayout layout) const;  // valid for this frame
    // Sets viewport and scissor to the top-left `width` x `height` texels.
    void set_viewport(uint32_t width, uint32_t height) const;
};

// Copies mip 0 of `image` (which the pass declares transfer_src) into `buffer`, tightly packed:
// the record function of readbacks, pass dumps and screenshots.
struct ImageCopy {
    ImageRef image;
    VkBuffer buffer;
};
void record_image_copy(PassContext& ctx, const ImageCopy& copy);

// Resolves multisampled `source` (declared transfer_src) into single-sampled `target` (declared
// transfer_dst) of the same format and size: the MSAA resolve.
struct ImageResolve {
    ImageRef source;
    ImageRef target;
};
void record_image_resolve(PassContext& ctx, const ImageResolve& resolve);

// Copies mip 0 of `source` (declared transfer_src) into `target` (declared transfer_dst) of the
// same format and size.
struct ImageToImageCopy {
    ImageRef source;
    ImageRef target;
};
void record_image_to_image_copy(PassContext& ctx, const ImageToImageCopy& copy);

struct ImageUse {
    ImageRef image;
    Use use;
    LoadOp load = LoadOp::Load;
    VkClearValue clear{};
};

struct BufferUse {
    BufferRef buffer;
    BufferUsage usage;
};

struct PassDecl {
    std::string name;
    std::vector<ImageUse> uses;
    std::vector<BufferUse> bufferUses;
    std::function<void(PassContext&)> record;
    VkExtent2D area{};      // 0: the attachments' full size
    bool dump = false;      // synthetic pass inserted for --dump-passes
    std::string group;      // bench group (TechniqueInfo::benchGroups), "" outside techniques
    std::string technique;  // the technique that declared it (set by the renderer)
};

class PassBuilder {
public:
    PassBuilder(FrameGraph& graph, size_t index) : graph_(graph), index_(index) {}
    PassBuilder& sample(ImageRef image, Use use = Use::SampledFragment);
    PassBuilder& storage_read(ImageRef image);
    PassBuilder& storage_write(ImageRef image);
    PassBuilder& color(ImageRef image, LoadOp load, glm::vec4 clear = glm::vec4(0.0f));
    PassBuilder& depth(ImageRef image, LoadOp load, float clear = 1.0f);
    PassBuilder& depth_read(ImageRef image);
    PassBuilder& transfer_src(ImageRef image);
    PassBuilder& transfer_dst(ImageRef image);
    // Buffers: a read needs a write of the same buffer by an earlier pass of the frame.
    PassBuilder& vertex_input(BufferRef buffer);
    PassBuilder& storage_read(BufferRef buffer);  // by a compute shader
    PassBuilder& fragment_storage_read(BufferRef buffer);
    PassBuilder& storage_write(BufferRef buffer);
    PassBuilder& transfer_src(BufferRef buffer);
    // Renders only the top-left `width` x `height` of the attachments (clears included): the
    // texture-space passes at a reduced skinDetailScale.
    PassBuilder& render_area(uint32_t width, uint32_t height);
    // The bench group the pass's GPU time counts towards.
    PassBuilder& group(const std::string& id);
    // The pass's commands: `fn` gets the context and a copy of `data` that the graph keeps until
    // the frame is recorded. `fn` is a plain function (a lambda without captures), so the record
    // step cannot reach the declaring code's locals, which are gone by then.
    template <typename Data>
    PassBuilder& record(Data data, void (*fn)(PassContext&, const Data&))
    {
        return set_record([data = std::move(data), fn](PassContext& ctx) { fn(ctx, data); });
    }

private:
    PassBuilder& add(ImageRef image, Use use, LoadOp load = LoadOp::Load, VkClearValue clear = {});
    PassBuilder& add(BufferRef buffer, BufferUsage usage);
    PassBuilder& set_record(std::function<void(PassContext&)> fn);
    FrameGraph& graph_;
    size_t index_;
};

// The image a pass's cost scales with: its first colour attachment, else its depth attachment,
// else its first storage image; the size is the pass's render area where it sets one. Passes
// with none of these (copies, resolves) have an invalid target.
struct PassTarget {
    uint32_t width = 0, height = 0;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    bool valid() const { return width > 0 && height > 0; }
    auto operator<=>(const PassTarget&) const = default;
};

struct PassTiming {
    std::string name;
    std::string group;
    std::string technique;
    double gpuMs = 0.0;
    PassTarget target;
};

struct ImportOptions {
    bool discard = false;  // contents on import are not needed (e.g. a freshly acquired swapchain image)
    // When the contents are kept: the layout the image is in the first time the graph sees it
    // (after that the graph tracks it across frames).
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 waitStage = VK_PIPELINE_STAGE_2_NONE;  // a semaphore wait stage to chain from
    std::optional<Use> finalUse;                                 // state to leave the image in at the end of the frame
    bool listed = false;  // among written_image_names() though imported (an image a pass keeps across frames)
};

class FrameGraph {
public:
    explicit FrameGraph(Context& context, uint32_t frameSlots = 1);
    ~FrameGraph();
    FrameGraph(const FrameGraph&) = delete;
    FrameGraph& operator=(const FrameGraph&) = delete;

    // Starts declaring a new frame in frame slot `slot` (below the graph's frameSlots). The GPU
    // work of the last frame recorded in that slot must have finished (its timings are then lost
    // unless read_timings(slot) was called).
    void begin_frame(uint32_t slot = 0);
    uint32_t frame_slot() const { return slot_; }
    uint32_t frame_slots() const { return static_cast<uint32_t>(slots_.size()); }

    ImageRef create(const std::string& name, ImageDesc desc);
    // An image whose first use in the frame, an attachment, clears it to `clear` whatever load op
    // that pass declares: the scene's HDR target and depth, which the first of the techniques that
    // draw into them clears. Any other first use is the usual error of a read before a write.
    ImageRef create_cleared(const std::string& name, ImageDesc desc, VkClearValue clear);
    ImageRef import(const std::string& name, VkImage image, VkImageView view, const ImageDesc& desc,
                    const ImportOptions& options = {});
    ImageRef import(const Image& image, const ImportOptions& options = {});
    // A buffer for this frame; what the graph knows of its accesses carries over from frame to frame.
    BufferRef import_buffer(const std::string& name, VkBuffer buffer);
    PassBuilder add_pass(const std::string& name);
    // The image of this frame with this name (created or imported), or an invalid ref.
    ImageRef find(const std::string& name) const;
    // What an image of this frame was created or imported with.
    const ImageDesc& desc(ImageRef image) const { return images_.at(image.index).desc; }
    // Names of this frame's single-sampled images that some pass writes, and of those imported as
    // `listed` (written in an earlier frame), in creation order (what can be shown or dumped: a
    // multisampled image is seen through its resolve).
    std::vector<std::string> written_image_names() const;

    // Plans the frame (aliasing, barriers) and records it. Throws std::logic_error on a read of
    // an image nothing wrote.
    void execute(VkCommandBuffer cmd);

    // After the frame's fence: per-pass GPU times, in execution order, of the last frame recorded
    // in the current slot, or in `slot`.
    std::vector<PassTiming> read_timings() { return read_timings(slot_); }
    std::vector<PassTiming> read_timings(uint32_t slot);

    // --dump-passes: after each pass, copy every single-sampled image it wrote; write_dumps() (after the fence)
    // writes them as EXR files NN-<pass>-<image>.exr into `directory`.
    void set_dump(bool enabled) { dump_ = enabled; }
    void write_dumps(const std::filesystem::path& directory);

    // A render pass with these attachment formats; every pass with the same formats is compatible
    // with it, so pipelines can be created before the frame.
    VkRenderPass compatible_render_pass(const std::vector<VkFormat>& colors, VkFormat depth,
                                        VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);

    // Bytes of the pool's physical images, and the number of them, after the last execute().
    VkDeviceSize transient_bytes() const;
    size_t transient_images() const { return pool_.size(); }
    // Names of the logical images of the last frame that were given each physical image.
    std::vector<std::vector<std::string>> aliasing_report() const;
    // Bytes of the distinct pool images that held `images` in the last frame.
    VkDeviceSize pool_bytes(const std::vector<ImageRef>& images) const;
    // Drops the pool, cached framebuffers and what is known of imported images (for a resize,
    // when swapchain images are replaced).
    void clear_pool();

    const std::vector<PassDecl>& passes() const { return passes_; }
    PassDecl& pass(size_t index) { return passes_.at(index); }

    // Fault injection for the test that proves validation catches hazards: the barriers that
    // should precede the named pass are not recorded.
    void inject_missing_barrier(const std::string& passName) { missingBarrierPass_ = passName; }

private:
    friend class PassBuilder;
    friend struct PassContext;

    struct Logical {
        std::string name;
        ImageDesc desc;
        bool imported = false;
        VkImage image = VK_NULL_HANDLE;
        VkImageView view = VK_NULL_HANDLE;
        ImportOptions importOptions;
        std::optional<VkClearValue> firstUseClear;
        int slot = -1;
    };
    struct PoolImage {
        std::string key;
        std::unique_ptr<Image> image;
        ImageState state;
        bool usedThisFrame = false;
    };

    void apply_first_use_clears();
    void add_dump_passes();
    static std::string dump_file_name(int number, const std::string& pass, const std::string& image);
    std::vector<Lifetime> lifetimes(std::vector<VkImageUsageFlags>& usage) const;
    int pool_image_for(const std::string& key, const Logical& owner);
    void plan_slots();
    ImageState& state_of(uint32_t logical);
    void record_barriers(VkCommandBuffer cmd, const PassDecl& pass, std::vector<bool>& seen);
    void add_buffer_barriers(const PassDecl& pass, std::vector<VkBufferMemoryBarrier2>& barriers);
    void check_buffer_reads() const;
    void record_pass(VkCommandBuffer cmd, const PassDecl& pass, uint32_t index);
    PassTarget target_of(const PassDecl& pass) const;
    struct Attachment {
        VkFormat format;
        Use use;
        LoadOp load;
        VkSampleCountFlagBits samples;
    };
    std::vector<Attachment> attachments_of(const PassDecl& pass) const;
    VkRenderPass render_pass_for(const std::vector<Attachment>& attachments);
    VkFramebuffer framebuffer_for(VkRenderPass renderPass, const PassDecl& pass, VkExtent2D extent);

    Context& context_;
    std::vector<Logical> images_;
    std::vector<PassDecl> passes_;
    std::vector<PoolImage> pool_;
    std::map<VkImage, ImageState> importedStates_;
    struct LogicalBuffer {
        std::string name;
        VkBuffer buffer = VK_NULL_HANDLE;
    };
    std::vector<LogicalBuffer> buffers_;
    std::map<VkBuffer, ImageState> bufferStates_;
    std::map<std::string, RenderPassHandle> renderPasses_;
    std::map<std::string, FramebufferHandle> framebuffers_;
    // Per frame slot: the descriptor pool PassContext::allocate_set() draws from (reset at
    // begin_frame()), the timestamp queries and what each recorded pass was.
    struct FrameSlot {
        DescriptorPoolHandle descriptors;
        QueryPoolHandle queries;
        uint32_t queryCapacity = 0;
        // Every recorded pass, in query order: its timing without the GPU time, or none for a
        // dump pass (its time is not reported).
        std::vector<std::optional<PassTiming>> recorded;
    };
    void reserve_queries(FrameSlot& slot, uint32_t needed);
    std::vector<FrameSlot> slots_;
    uint32_t slot_ = 0;
    bool dump_ = false;
    std::string missingBarrierPass_;
    struct Dump {
        std::string file;
        ImageDesc desc;
        std::unique_ptr<Buffer> buffer;
    };
    std::vector<Dump> dumps_;
};

}  // namespace medusa
