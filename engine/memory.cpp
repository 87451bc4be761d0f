#include "memory.h"

#include <sys/mman.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>

#include "vk_check.h"

namespace medusa {

namespace {
VkDeviceSize align_up(VkDeviceSize value, VkDeviceSize alignment)
{
    return (value + alignment - 1) / alignment * alignment;
}

// On a CPU device (lavapipe) device memory is the process's own anonymous memory, and the first
// write to each 4 KiB page faults: at start-up the uploads and the first frame took some 80,000
// faults, expensive in a virtual machine. Transparent huge pages (where the system allows them on
// request) make that 2 MiB a fault. A hint: where the kernel refuses, nothing changes.
void advise_huge_pages(void* mapped, VkDeviceSize size)
{
    constexpr uintptr_t kHugePage = 2u << 20;
    const uintptr_t begin = (reinterpret_cast<uintptr_t>(mapped) + kHugePage - 1) & ~(kHugePage - 1);
    const uintptr_t end = (reinterpret_cast<uintptr_t>(mapped) + size) & ~(kHugePage - 1);
    if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}
}  // namespace

Allocator::Allocator(VkPhysicalDevice physical, VkDevice device) : device_(device)
{
    vkGetPhysicalDeviceMemoryProperties(physical, &properties_);
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(physical, &props);
    granularity_ = std::max<VkDeviceSize>(1, props.limits.bufferImageGranularity);
    hostIsDevice_ = props.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
}

Allocator::~Allocator()
{
    for (Block& block : blocks_)
        if (block.memory != VK_NULL_HANDLE) vkFreeMemory(device_, block.memory, nullptr);
}

uint32_t Allocator::find_memory_type(uint32_t typeBits, VkMemoryPropertyFlags preferred) const
{
    for (uint32_t i = 0; i < properties_.memoryTypeCount; ++i)
        if ((typeBits & (1u << i)) && (properties_.memoryTypes[i].propertyFlags & preferred) == preferred) return i;
    // Fall back to any allowed type if the preferred properties are not available (host-visible
    // requests still need HOST_VISIBLE, checked by the caller through Allocation::mapped).
    for (uint32_t i = 0; i < properties_.memoryTypeCount; ++i)
        if (typeBits & (1u << i)) return i;
    throw std::runtime_error("no Vulkan memory type satisfies the resource's requirements");
}

int Allocator::create_block(uint32_t memoryType, VkDeviceSize size)
{
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = size;
    info.memoryTypeIndex = memoryType;
    Block block;
    VK_CHECK(vkAllocateMemory(device_, &info, nullptr, &block.memory));
    block.memoryType = memoryType;
    block.size = size;
    if (properties_.memoryTypes[memoryType].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)
        VK_CHECK(vkMapMemory(device_, block.memory, 0, VK_WHOLE_SIZE, 0, &block.mapped));
    if (hostIsDevice_ && block.mapped) advise_huge_pages(block.mapped, size);
    block.freeRanges[0] = size;
    blocks_.push_back(std::move(block));
    return static_cast<int>(blocks_.size() - 1);
}

Allocation Allocator::allocate(const VkMemoryRequirements& requirements, VkMemoryPropertyFlags preferred)
{
    const uint32_t type = find_memory_type(requirements.memoryTypeBits, preferred);
    const VkDeviceSize alignment = std::max(requirements.alignment, granularity_);
    const VkDeviceSize size = align_up(requirements.size, granularity_);

    auto try_block = [&](int index) -> Allocation {
        Block& block = blocks_[index];
        for (auto it = block.freeRanges.begin(); it != block.freeRanges.end(); ++it) {
            const VkDeviceSize start = align_up(it->first, alignment);
            const VkDeviceSize end = it->first + it->second;
            if (start + size > end) continue;
            const VkDeviceSize rangeStart = it->first;
            block.freeRanges.erase(it);
            if (start > rangeStart) block.freeRanges[rangeStart] = start - rangeStart;
            if (start + size < end) block.freeRanges[start + size] = end - (start + size);
            inUse_ += size;
            void* mapped = block.mapped ? static_cast<char*>(block.mapped) + start : nullptr;
            return Allocation{block.memory, start, size, mapped, index};
        }
        return Allocation{};
    };

    for (int i = 0; i < static_cast<int>(blocks_.size()); ++i) {
        if (blocks_[i].memoryType != type || blocks_[i].memory == VK_NULL_HANDLE) continue;
        Allocation allocation = try_block(i);
        if (allocation.block >= 0) return allocation;
    }
    const int index = create_block(type, std::max(kBlockSize, align_up(size, kBlockSize)));
    return try_block(index);
}

void Allocator::free(Allocation& allocation)
{
    if (allocation.block < 0) return;
    Block& block = blocks_[allocation.block];
    VkDeviceSize offset = allocation.offset;
    VkDeviceSize size = allocation.size;
    inUse_ -= size;
    auto next = block.freeRanges.lower_bound(offset);
    if (next != block.freeRanges.end() && offset + size == next->first) {
        size += next->second;
        next = block.freeRanges.erase(next);
    }
    if (next != block.freeRanges.begin()) {
        auto previous = std::prev(next);
        if (previous->first + previous->second == offset) {
            offset = previous->first;
            size += previous->second;
            block.freeRanges.erase(previous);
        }
    }
    block.freeRanges[offset] = size;
    allocation = Allocation{};
}

VkDeviceSize Allocator::bytes_reserved() const
{
    VkDeviceSize total = 0;
    for (const Block& block : blocks_) total += block.size;
    return total;
}

}  // namespace medusa
