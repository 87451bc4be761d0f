// A small device-memory sub-allocator: large blocks per memory type, first-fit free lists,
// neighbours merged on free. Host-visible blocks stay mapped.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include <vulkan/vulkan.h>

namespace medusa {

struct Allocation {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize offset = 0;
    VkDeviceSize size = 0;
    void* mapped = nullptr;  // null unless host-visible
    int block = -1;          // -1: no allocation
};

class Allocator {
public:
    static constexpr VkDeviceSize kBlockSize = 64ull << 20;

    Allocator(VkPhysicalDevice physical, VkDevice device);
    ~Allocator();
    Allocator(const Allocator&) = delete;
    Allocator& operator=(const Allocator&) = delete;

    Allocation allocate(const VkMemoryRequirements& requirements, VkMemoryPropertyFlags preferred);
    void free(Allocation& allocation);

    VkDeviceSize bytes_in_use() const { return inUse_; }
    VkDeviceSize bytes_reserved() const;

private:
    struct Block {
        VkDeviceMemory memory = VK_NULL_HANDLE;
        uint32_t memoryType = 0;
        VkDeviceSize size = 0;
        void* mapped = nullptr;
        std::map<VkDeviceSize, VkDeviceSize> freeRanges;  // offset -> size
    };
    uint32_t find_memory_type(uint32_t typeBits, VkMemoryPropertyFlags preferred) const;
    int create_block(uint32_t memoryType, VkDeviceSize size);

    VkDevice device_;
    VkPhysicalDeviceMemoryProperties properties_{};
    VkDeviceSize granularity_ = 1;
    bool hostIsDevice_ = false;  // a CPU device (lavapipe): device memory is the process's own
    std::vector<Block> blocks_;
    VkDeviceSize inUse_ = 0;
};

}  // namespace medusa
