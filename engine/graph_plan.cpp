#include "graph_plan.h"

#include <algorithm>
#include <numeric>

namespace medusa {

Access access_for(Use use, bool loaded)
{
    constexpr VkPipelineStageFlags2 depthStages =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    switch (use) {
    case Use::SampledFragment:
        return {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, false};
    case Use::SampledVertex:
        return {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT,
                VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, false};
    case Use::SampledCompute:
        return {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, false};
    case Use::StorageRead:
        return {VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT,
                false};
    case Use::StorageWrite:
        return {VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT, true};
    case Use::ColorAttachment:
        return {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | (loaded ? VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT : 0), true};
    case Use::DepthAttachment:
        return {VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, depthStages,
                VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT, true};
    case Use::DepthRead:
        return {VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL, depthStages,
                VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT, false};
    case Use::TransferSrc:
        return {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                false};
    case Use::TransferDst:
        return {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                true};
    case Use::Present: return {VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, false};
    }
    return {};
}

Access access_for(BufferUsage usage)
{
    switch (usage) {
    case BufferUsage::VertexInput:
        return {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT,
                VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT, false};
    case BufferUsage::StorageRead:
        return {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT,
                false};
    case BufferUsage::FragmentStorageRead:
        return {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT,
                false};
    case BufferUsage::StorageWrite:
        return {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                true};
    case BufferUsage::TransferSrc:
        return {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT, false};
    }
    return {};
}

bool is_write(Use use)
{
    return access_for(use).write;
}

const char* use_name(Use use)
{
    switch (use) {
    case Use::SampledFragment: return "sampled (fragment)";
    case Use::SampledVertex: return "sampled (vertex)";
    case Use::SampledCompute: return "sampled (compute)";
    case Use::StorageRead: return "storage read";
    case Use::StorageWrite: return "storage write";
    case Use::ColorAttachment: return "colour attachment";
    case Use::DepthAttachment: return "depth attachment";
    case Use::DepthRead: return "depth read-only";
    case Use::TransferSrc: return "transfer source";
    case Use::TransferDst: return "transfer destination";
    case Use::Present: return "present";
    }
    return "?";
}

std::optional<Barrier> transition(ImageState& state, const Access& next, bool discard)
{
    const bool touched = state.writeStages != VK_PIPELINE_STAGE_2_NONE || state.readStages != VK_PIPELINE_STAGE_2_NONE;
    const bool layoutChange = discard || state.layout != next.layout;
    Barrier b;
    b.oldLayout = discard ? VK_IMAGE_LAYOUT_UNDEFINED : state.layout;
    b.newLayout = next.layout;
    b.dstStages = next.stages;
    b.dstAccess = next.access;

    if (next.write || layoutChange) {
        // Write-after-read needs an execution dependency on the readers; write-after-write and
        // a layout change need the last write made available first.
        b.srcStages = state.writeStages | state.readStages;
        b.srcAccess = state.writeAccess;
        if (next.write) {
            // Not even the writer's own stage sees the write: a later dispatch or draw reading it
            // needs a barrier of its own (separate commands are not ordered).
            state.writeStages = next.stages;
            state.writeAccess = next.access;
            state.readStages = VK_PIPELINE_STAGE_2_NONE;
            state.visibleStages = VK_PIPELINE_STAGE_2_NONE;
            state.visibleAccess = VK_ACCESS_2_NONE;
        } else {
            // The layout transition is itself a write, ordered before `next` by this barrier;
            // later readers in other stages must chain from `next.stages`.
            state.writeStages |= next.stages;
            state.readStages = next.stages;
            state.visibleStages = next.stages;
            state.visibleAccess = next.access;
        }
        state.layout = next.layout;
        // The first access of memory nothing touched yet needs no barrier (the state is recorded
        // all the same, so that the next access gets its barrier).
        if (!touched && !layoutChange) return std::nullopt;
        return b;
    }

    // A read in the same layout: a barrier only when the last write is not yet visible to it.
    state.readStages |= next.stages;
    const bool visible = (next.stages & ~state.visibleStages) == 0 && (next.access & ~state.visibleAccess) == 0;
    if (visible || state.writeStages == VK_PIPELINE_STAGE_2_NONE) {
        return std::nullopt;
    }
    b.srcStages = state.writeStages;
    b.srcAccess = state.writeAccess;
    state.visibleStages |= next.stages;
    state.visibleAccess |= next.access;
    return b;
}

std::vector<int> assign_slots(const std::vector<Lifetime>& images, std::vector<std::string>& slotKeys)
{
    std::vector<int> order(images.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return images[a].first < images[b].first; });
    std::vector<int> slotOf(images.size(), -1);
    std::vector<int> slotFreeAfter;  // last pass index that uses each slot
    slotKeys.clear();
    for (int index : order) {
        const Lifetime& image = images[index];
        int chosen = -1;
        for (size_t s = 0; s < slotKeys.size(); ++s) {
            if (slotKeys[s] == image.key && slotFreeAfter[s] < image.first) {
                chosen = static_cast<int>(s);
                break;
            }
        }
        if (chosen < 0) {
            chosen = static_cast<int>(slotKeys.size());
            slotKeys.push_back(image.key);
            slotFreeAfter.push_back(-1);
        }
        slotOf[index] = chosen;
        slotFreeAfter[chosen] = image.last;
    }
    return slotOf;
}

}  // namespace medusa
