// The frame scheduler's decisions, free of Vulkan calls so that they can be unit-tested on the CPU:
// how each declared use maps to a layout, stages and accesses; which barrier a use needs given
// what happened to the image before; and which transient images can share one physical image.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace medusa {

enum class Use {
    SampledFragment,  // texture() in a fragment shader
    SampledVertex,    // texture() in a vertex shader
    SampledCompute,   // texture() in a compute shader
    StorageRead,      // imageLoad in a compute shader
    StorageWrite,     // imageStore in a compute shader
    ColorAttachment,  // written (and read back when loaded) by a render pass
    DepthAttachment,  // depth test and write
    DepthRead,        // depth test without writes
    TransferSrc,
    TransferDst,
    Present,  // the final state of a swapchain image
};

enum class LoadOp { Clear, Load, DontCare };

// How a pass uses a buffer the graph tracks (vertex data written on the GPU, e.g. morphed meshes).
enum class BufferUsage {
    VertexInput,          // read as vertex attributes
    StorageRead,          // read by a compute shader
    FragmentStorageRead,  // read by a fragment shader as a storage buffer
    StorageWrite,         // written by a compute shader
    TransferSrc,          // copied from (readbacks)
};

struct Access {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;
    bool write = false;
};

// `loaded` says whether an attachment's previous contents are read (LoadOp::Load).
Access access_for(Use use, bool loaded = false);
bool is_write(Use use);
// The same for a buffer: layout is always UNDEFINED, so transition() never changes one.
Access access_for(BufferUsage usage);
const char* use_name(Use use);

// What the scheduler knows about one physical image between passes.
struct ImageState {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 writeStages = VK_PIPELINE_STAGE_2_NONE;  // last write (and later layout changes)
    VkAccessFlags2 writeAccess = VK_ACCESS_2_NONE;
    VkPipelineStageFlags2 readStages = VK_PIPELINE_STAGE_2_NONE;  // reads since the last write
    VkAccessFlags2 visibleAccess = VK_ACCESS_2_NONE;              // accesses the last write is visible to
    VkPipelineStageFlags2 visibleStages = VK_PIPELINE_STAGE_2_NONE;
};

struct Barrier {
    VkPipelineStageFlags2 srcStages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 srcAccess = VK_ACCESS_2_NONE;
    VkPipelineStageFlags2 dstStages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 dstAccess = VK_ACCESS_2_NONE;
    VkImageLayout oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImageLayout newLayout = VK_IMAGE_LAYOUT_UNDEFINED;
};

// Updates `state` for `next` and returns the barrier that must precede it, if any. `discard`
// means the previous contents are not needed (first use of a transient image in the frame): the
// old layout becomes UNDEFINED, but earlier accesses to the memory are still waited for.
std::optional<Barrier> transition(ImageState& state, const Access& next, bool discard);

// Transient-image aliasing. Each logical image has a shape key (format, size, usage...) and a
// lifetime [first, last] in pass indices; images with equal keys whose lifetimes do not overlap
// get the same physical slot. Returns the slot of each logical image; slots are numbered from 0
// and `slotKeys` receives each slot's key.
struct Lifetime {
    std::string key;
    int first = 0;
    int last = 0;
};
std::vector<int> assign_slots(const std::vector<Lifetime>& images, std::vector<std::string>& slotKeys);

}  // namespace medusa
