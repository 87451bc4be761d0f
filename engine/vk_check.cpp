#include "vk_check.h"

#include <filesystem>

namespace medusa {

const char* result_name(VkResult result)
{
    switch (result) {
#define MEDUSA_RESULT(r)                                                                                               \
    case r: return #r;
        MEDUSA_RESULT(VK_SUCCESS)
        MEDUSA_RESULT(VK_NOT_READY)
        MEDUSA_RESULT(VK_TIMEOUT)
        MEDUSA_RESULT(VK_EVENT_SET)
        MEDUSA_RESULT(VK_EVENT_RESET)
        MEDUSA_RESULT(VK_INCOMPLETE)
        MEDUSA_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
        MEDUSA_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        MEDUSA_RESULT(VK_ERROR_INITIALIZATION_FAILED)
        MEDUSA_RESULT(VK_ERROR_DEVICE_LOST)
        MEDUSA_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
        MEDUSA_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
        MEDUSA_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
        MEDUSA_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
        MEDUSA_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
        MEDUSA_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
        MEDUSA_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
        MEDUSA_RESULT(VK_ERROR_FRAGMENTED_POOL)
        MEDUSA_RESULT(VK_ERROR_UNKNOWN)
        MEDUSA_RESULT(VK_ERROR_OUT_OF_POOL_MEMORY)
        MEDUSA_RESULT(VK_ERROR_INVALID_EXTERNAL_HANDLE)
        MEDUSA_RESULT(VK_ERROR_FRAGMENTATION)
        MEDUSA_RESULT(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
        MEDUSA_RESULT(VK_PIPELINE_COMPILE_REQUIRED)
        MEDUSA_RESULT(VK_ERROR_SURFACE_LOST_KHR)
        MEDUSA_RESULT(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
        MEDUSA_RESULT(VK_SUBOPTIMAL_KHR)
        MEDUSA_RESULT(VK_ERROR_OUT_OF_DATE_KHR)
        MEDUSA_RESULT(VK_ERROR_VALIDATION_FAILED_EXT)
#undef MEDUSA_RESULT
    default: return "VK_RESULT_UNKNOWN";
    }
}

void throw_vk_error(VkResult result, const char* call, const char* file, int line)
{
    std::string message = std::string(call) + " failed with " + result_name(result) + " at " +
                          std::filesystem::path(file).filename().string() + ":" + std::to_string(line);
    throw VulkanError(message, result);
}

}  // namespace medusa
