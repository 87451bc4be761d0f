#include "context.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <mutex>

#include "shader.h"
#include "vk_check.h"

namespace medusa {

namespace {

std::atomic<uint32_t> g_validationMessages{0};
std::mutex g_messageMutex;
std::vector<std::string> g_messageTexts;

VKAPI_ATTR VkBool32 VKAPI_CALL on_validation_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                     VkDebugUtilsMessageTypeFlagsEXT,
                                                     const VkDebugUtilsMessengerCallbackDataEXT* data, void*)
{
    const char* level = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error" : "warning";
    ++g_validationMessages;
    {
        std::lock_guard<std::mutex> lock(g_messageMutex);
        g_messageTexts.emplace_back(data->pMessage ? data->pMessage : "");
    }
    std::fprintf(stderr, "validation %s: %s\n", level, data->pMessage);
    return VK_FALSE;
}

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

int device_rank(VkPhysicalDeviceType type)
{
    switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
    default: return 4;
    }
}

}  // namespace

uint32_t Context::validation_messages()
{
    return g_validationMessages.load();
}

std::vector<std::string> Context::validation_message_texts()
{
    std::lock_guard<std::mutex> lock(g_messageMutex);
    return g_messageTexts;
}

Context::Context(const ContextOptions& options)
{
    create_instance(options);
    pick_physical_device(options);
    create_device(options);
    allocator_ = std::make_unique<Allocator>(physical_, device_);
    pipelineCache_ =
        std::make_unique<PipelineCache>(device_, PipelineCache::file_for(shader_cache_directory(), properties_));
    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
    poolInfo.queueFamilyIndex = queueFamily_;
    VkCommandPool pool;
    VK_CHECK(vkCreateCommandPool(device_, &poolInfo, nullptr, &pool));
    oneShotPool_ = CommandPoolHandle(device_, pool);
}

Context::~Context()
{
    if (device_) vkDeviceWaitIdle(device_);
    oneShotPool_.reset();
    pipelineCache_.reset();
    allocator_.reset();
    if (device_) vkDestroyDevice(device_, nullptr);
    if (messenger_) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(instance_, messenger_, nullptr);
    }
    if (instance_) vkDestroyInstance(instance_, nullptr);
}

void Context::create_instance(const ContextOptions& options)
{
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "medusa";
    app.apiVersion = VK_API_VERSION_1_3;

    std::vector<const char*> extensions;
    for (const std::string& e : options.instanceExtensions) extensions.push_back(e.c_str());
    std::vector<const char*> layers;
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    const VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    VkDebugUtilsMessengerCreateInfoEXT messengerInfo{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messengerInfo.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messengerInfo.pfnUserCallback = on_validation_message;

    const void* next = nullptr;
    if (options.validation) {
        uint32_t count = 0;
        vkEnumerateInstanceLayerProperties(&count, nullptr);
        std::vector<VkLayerProperties> available(count);
        vkEnumerateInstanceLayerProperties(&count, available.data());
        const bool found = std::any_of(available.begin(), available.end(), [](const VkLayerProperties& l) {
            return std::strcmp(l.layerName, "VK_LAYER_KHRONOS_validation") == 0;
        });
        if (!found)
            throw DeviceError("--validation: VK_LAYER_KHRONOS_validation is not installed "
                              "(Debian package vulkan-validationlayers)");
        layers.push_back("VK_LAYER_KHRONOS_validation");
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
        features.enabledValidationFeatureCount = 1;
        features.pEnabledValidationFeatures = enables;
        messengerInfo.pNext = &features;
        next = &messengerInfo;
    }

    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pNext = next;
    info.pApplicationInfo = &app;
    info.enabledLayerCount = static_cast<uint32_t>(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    const VkResult result = vkCreateInstance(&info, nullptr, &instance_);
    if (result == VK_ERROR_INCOMPATIBLE_DRIVER || result == VK_ERROR_INITIALIZATION_FAILED)
        throw DeviceError(std::string("no Vulkan 1.3 driver could be loaded (vkCreateInstance: ") +
                          result_name(result) + "); install mesa-vulkan-drivers");
    VK_CHECK(result);

    if (options.validation) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
        messengerInfo.pNext = nullptr;
        VK_CHECK(create(instance_, &messengerInfo, nullptr, &messenger_));
    }
}

void Context::pick_physical_device(const ContextOptions& options)
{
    uint32_t count = 0;
    VK_CHECK(vkEnumeratePhysicalDevices(instance_, &count, nullptr));
    std::vector<VkPhysicalDevice> devices(count);
    VK_CHECK(vkEnumeratePhysicalDevices(instance_, &count, devices.data()));
    if (devices.empty()) throw DeviceError("no Vulkan device found; install mesa-vulkan-drivers for lavapipe");

    std::string names;
    int bestRank = 1 << 30;
    for (VkPhysicalDevice device : devices) {
        VkPhysicalDeviceProperties props;
        vkGetPhysicalDeviceProperties(device, &props);
        names += std::string(names.empty() ? "" : ", ") + props.deviceName;
        if (props.apiVersion < VK_API_VERSION_1_3) continue;
        if (!options.deviceName.empty()) {
            if (lower(props.deviceName).find(lower(options.deviceName)) == std::string::npos) continue;
        }
        const int rank = device_rank(props.deviceType);
        if (rank < bestRank) {
            bestRank = rank;
            physical_ = device;
            properties_ = props;
        }
    }
    if (!physical_) {
        if (!options.deviceName.empty())
            throw DeviceError("--device '" + options.deviceName + "' matches no Vulkan 1.3 device (found: " + names +
                              ")");
        throw DeviceError("no Vulkan 1.3 device found (found: " + names + ")");
    }
    if (!options.quiet) {
        std::printf("medusa: device: %s\n", properties_.deviceName);
        std::fflush(stdout);
    }
}

void Context::create_device(const ContextOptions& options)
{
    uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &familyCount, families.data());
    bool found = false;
    for (uint32_t i = 0; i < familyCount; ++i) {
        const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
        if ((families[i].queueFlags & need) == need && families[i].timestampValidBits > 0) {
            queueFamily_ = i;
            found = true;
            break;
        }
    }
    if (!found)
        throw DeviceError(std::string(properties_.deviceName) + " has no graphics+compute queue with timestamps");

    VkPhysicalDeviceVulkan13Features have13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 have{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &have13};
    vkGetPhysicalDeviceFeatures2(physical_, &have);
    auto require = [&](VkBool32 present, const char* name) {
        if (!present) throw DeviceError(std::string(properties_.deviceName) + " lacks the required feature " + name);
    };
    require(have13.synchronization2, "synchronization2");
    require(have13.maintenance4, "maintenance4");
    require(have.features.samplerAnisotropy, "samplerAnisotropy");
    require(have.features.depthClamp, "depthClamp");
    require(have.features.geometryShader, "geometryShader");  // gl_PrimitiveID in skin_triangles.frag

    VkPhysicalDeviceVulkan13Features want13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    want13.synchronization2 = VK_TRUE;
    want13.maintenance4 = VK_TRUE;  // glslang emits LocalSizeId for vulkan1.3 targets
    VkPhysicalDeviceFeatures2 want{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &want13};
    want.features.samplerAnisotropy = VK_TRUE;
    want.features.depthClamp = VK_TRUE;
    want.features.geometryShader = VK_TRUE;

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = queueFamily_;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;

    std::vector<const char*> extensions;
    if (options.swapchain) extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.pNext = &want;
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queueInfo;
    info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    VK_CHECK(vkCreateDevice(physical_, &info, nullptr, &device_));
    vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);
}

void Context::submit_and_wait(const std::function<void(VkCommandBuffer)>& record)
{
    VkCommandBufferAllocateInfo allocInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    allocInfo.commandPool = oneShotPool_;
    allocInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    allocInfo.commandBufferCount = 1;
    VkCommandBuffer cmd;
    VK_CHECK(vkAllocateCommandBuffers(device_, &allocInfo, &cmd));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
    record(cmd);
    VK_CHECK(vkEndCommandBuffer(cmd));

    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fenceRaw;
    VK_CHECK(vkCreateFence(device_, &fenceInfo, nullptr, &fenceRaw));
    FenceHandle fence(device_, fenceRaw);
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd;
    VK_CHECK(vkQueueSubmit(queue_, 1, &submit, fence));
    VK_CHECK(vkWaitForFences(device_, 1, &fenceRaw, VK_TRUE, UINT64_MAX));
    vkFreeCommandBuffers(device_, oneShotPool_, 1, &cmd);
}

}  // namespace medusa
