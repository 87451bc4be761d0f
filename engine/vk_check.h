// VkResult checking that stays on in release builds.
#pragma once

#include <stdexcept>
#include <string>

#include <vulkan/vulkan.h>

namespace medusa {

// A Vulkan call failed; what() names the call, the source location and the result.
struct VulkanError : std::runtime_error {
    VkResult result;
    VulkanError(const std::string& message, VkResult r) : std::runtime_error(message), result(r) {}
};

const char* result_name(VkResult result);
[[noreturn]] void throw_vk_error(VkResult result, const char* call, const char* file, int line);

}  // namespace medusa

#define VK_CHECK(call)                                                                                                 \
    do {                                                                                                               \
        VkResult vk_check_result_ = (call);                                                                            \
        if (vk_check_result_ != VK_SUCCESS) ::medusa::throw_vk_error(vk_check_result_, #call, __FILE__, __LINE__);     \
    } while (0)
