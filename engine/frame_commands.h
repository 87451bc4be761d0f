// One primary command buffer and its fence, re-recorded every frame (the headless path records a
// frame at a time and waits for it; the demo has one per frame in flight).
#pragma once

#include <vulkan/vulkan.h>

#include "context.h"
#include "handle.h"

namespace medusa {

class FrameCommands {
public:
    explicit FrameCommands(Context& context);

    // Resets the command buffer and begins recording (one-time submit).
    VkCommandBuffer begin();
    void end();
    // Submits with `submit` (its command buffer is filled in) and signals the fence.
    void submit(VkSubmitInfo submit);
    void wait();
    // Whether the last submission has finished (does not wait).
    bool finished() const;

private:
    Context& context_;
    CommandPoolHandle pool_;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    FenceHandle fence_;
};

}  // namespace medusa
