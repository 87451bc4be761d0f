#include "demo_window.h"

#include <algorithm>
#include <utility>

#include "engine/vk_check.h"

namespace medusa::app {

Window::Window()
{
    if (!glfwInit()) throw DeviceError("demo: cannot initialise GLFW (no display? run under xvfb-run or set DISPLAY)");
    if (!glfwVulkanSupported()) throw DeviceError("demo: GLFW finds no Vulkan loader");
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    window_ = glfwCreateWindow(1280, 720, "medusa", nullptr, nullptr);
    if (!window_) throw DeviceError("demo: cannot create a window");
    // Installed before the overlay's ImGui backend, which chains to the callback it finds.
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, on_key);
}

void Window::on_key(GLFWwindow* window, int key, int, int action, int)
{
    if (action == GLFW_PRESS) static_cast<Window*>(glfwGetWindowUserPointer(window))->pressedKeys_.push_back(key);
}

std::vector<int> Window::take_pressed_keys()
{
    return std::exchange(pressedKeys_, {});
}

Window::~Window()
{
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
}

std::vector<std::string> Window::required_extensions()
{
    uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    return std::vector<std::string>(names, names + count);
}

Surface::Surface(Context& context, const Window& window) : instance_(context.instance())
{
    VK_CHECK(glfwCreateWindowSurface(context.instance(), window.get(), nullptr, &surface_));
    VkBool32 presentable = VK_FALSE;
    VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(context.physical(), context.queue_family(), surface_, &presentable));
    if (!presentable) {
        vkDestroySurfaceKHR(instance_, surface_, nullptr);
        throw DeviceError(context.device_name() + " cannot present to this window");
    }
}

Surface::~Surface()
{
    vkDestroySurfaceKHR(instance_, surface_, nullptr);
}

VkSurfaceFormatKHR Swapchain::choose_format() const
{
    uint32_t count = 0;
    VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(context_.physical(), surface_, &count, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(count);
    VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(context_.physical(), surface_, &count, formats.data()));
    for (const VkSurfaceFormatKHR& f : formats)
        if (f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB) return f;
    return formats[0];
}

void Swapchain::create(VkExtent2D wanted)
{
    VkSurfaceCapabilitiesKHR caps;
    VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(context_.physical(), surface_, &caps));
    extent = caps.currentExtent.width != UINT32_MAX ? caps.currentExtent : wanted;
    const VkSurfaceFormatKHR surfaceFormat = choose_format();
    format = surfaceFormat.format;
    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface_;
    info.minImageCount = std::max(caps.minImageCount, 2u);
    if (caps.maxImageCount) info.minImageCount = std::min(info.minImageCount + 1, caps.maxImageCount);
    info.imageFormat = format;
    info.imageColorSpace = surfaceFormat.colorSpace;
    info.imageExtent = extent;
    info.imageArrayLayers = 1;
    info.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    info.presentMode = VK_PRESENT_MODE_FIFO_KHR;
    info.clipped = VK_TRUE;
    info.oldSwapchain = swapchain_;
    VkSwapchainKHR created;
    VK_CHECK(vkCreateSwapchainKHR(context_.device(), &info, nullptr, &created));
    destroy();
    swapchain_ = created;
    create_views();
}

void Swapchain::create_views()
{
    uint32_t count = 0;
    VK_CHECK(vkGetSwapchainImagesKHR(context_.device(), swapchain_, &count, nullptr));
    images.resize(count);
    VK_CHECK(vkGetSwapchainImagesKHR(context_.device(), swapchain_, &count, images.data()));
    for (VkImage image : images) {
        VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        viewInfo.image = image;
        viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
        viewInfo.format = format;
        viewInfo.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        VkImageView view;
        VK_CHECK(vkCreateImageView(context_.device(), &viewInfo, nullptr, &view));
        views.emplace_back(context_.device(), view);
        VkSemaphoreCreateInfo semInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VkSemaphore sem;
        VK_CHECK(vkCreateSemaphore(context_.device(), &semInfo, nullptr, &sem));
        rendered.emplace_back(context_.device(), sem);
    }
}

void Swapchain::destroy()
{
    views.clear();
    rendered.clear();
    if (swapchain_) vkDestroySwapchainKHR(context_.device(), swapchain_, nullptr);
    swapchain_ = VK_NULL_HANDLE;
}

}  // namespace medusa::app
