#include "frame_commands.h"

#include "vk_check.h"

namespace medusa {

FrameCommands::FrameCommands(Context& context) : context_(context)
{
    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = context.queue_family();
    VkCommandPool pool;
    VK_CHECK(vkCreateCommandPool(context.device(), &poolInfo, nullptr, &pool));
    pool_ = CommandPoolHandle(context.device(), pool);
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = pool;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    VK_CHECK(vkAllocateCommandBuffers(context.device(), &alloc, &cmd_));
    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fence;
    VK_CHECK(vkCreateFence(context.device(), &fenceInfo, nullptr, &fence));
    fence_ = FenceHandle(context.device(), fence);
}

VkCommandBuffer FrameCommands::begin()
{
    VK_CHECK(vkResetCommandBuffer(cmd_, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd_, &begin));
    return cmd_;
}

void FrameCommands::end()
{
    VK_CHECK(vkEndCommandBuffer(cmd_));
}

void FrameCommands::submit(VkSubmitInfo submit)
{
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd_;
    const VkFence fence = fence_;
    VK_CHECK(vkResetFences(context_.device(), 1, &fence));
    VK_CHECK(vkQueueSubmit(context_.queue(), 1, &submit, fence));
}

void FrameCommands::wait()
{
    const VkFence fence = fence_;
    VK_CHECK(vkWaitForFences(context_.device(), 1, &fence, VK_TRUE, UINT64_MAX));
}

bool FrameCommands::finished() const
{
    const VkResult status = vkGetFenceStatus(context_.device(), fence_);
    if (status != VK_NOT_READY) VK_CHECK(status);
    return status == VK_SUCCESS;
}

}  // namespace medusa
