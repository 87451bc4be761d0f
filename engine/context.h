// Instance, physical device choice, logical device and queue; the validation-message counter.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "handle.h"
#include "memory.h"
#include "pipeline_cache.h"

namespace medusa {

struct ContextOptions {
    bool validation = false;                      // Khronos layer with synchronization validation
    std::string deviceName;                       // substring of the device name; empty = prefer a discrete GPU
    std::vector<std::string> instanceExtensions;  // e.g. from glfwGetRequiredInstanceExtensions
    bool swapchain = false;                       // enable VK_KHR_swapchain on the device
    bool quiet = false;                           // do not print the chosen device
};

// Raised when no usable device exists or a required feature is missing.
struct DeviceError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class Context {
public:
    explicit Context(const ContextOptions& options);
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physical() const { return physical_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    uint32_t queue_family() const { return queueFamily_; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    std::string device_name() const { return properties_.deviceName; }
    Allocator& allocator() { return *allocator_; }
    // Every pipeline is created with it; kept on disk between runs (pipeline_cache.h).
    VkPipelineCache pipeline_cache() const { return pipelineCache_->get(); }

    // Records `record` into a fresh command buffer, submits it and waits for it.
    void submit_and_wait(const std::function<void(VkCommandBuffer)>& record);

    // Number of validation messages (warnings and errors) reported so far.
    static uint32_t validation_messages();
    // The text of every validation message so far (for tests that expect one).
    static std::vector<std::string> validation_message_texts();

private:
    void create_instance(const ContextOptions& options);
    void pick_physical_device(const ContextOptions& options);
    void create_device(const ContextOptions& options);

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties_{};
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queueFamily_ = 0;
    std::unique_ptr<Allocator> allocator_;
    std::unique_ptr<PipelineCache> pipelineCache_;
    CommandPoolHandle oneShotPool_;
};

}  // namespace medusa
