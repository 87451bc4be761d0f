// The demo's window (GLFW), its Vulkan surface and its swapchain.
#pragma once

#include <vector>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "engine/context.h"
#include "engine/handle.h"

namespace medusa::app {

class Window {
public:
    Window();
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;
    GLFWwindow* get() const { return window_; }
    // The keys pressed since the last call, in order. They come from a key callback, so a tap
    // whose press and release fall inside one frame still counts (polling would miss it).
    std::vector<int> take_pressed_keys();
    // The instance extensions GLFW needs for a surface.
    static std::vector<std::string> required_extensions();

private:
    static void on_key(GLFWwindow* window, int key, int scancode, int action, int mods);
    GLFWwindow* window_ = nullptr;
    std::vector<int> pressedKeys_;
};

// The window's surface; throws DeviceError when the context's queue cannot present to it.
class Surface {
public:
    Surface(Context& context, const Window& window);
    ~Surface();
    Surface(const Surface&) = delete;
    Surface& operator=(const Surface&) = delete;
    VkSurfaceKHR get() const { return surface_; }

private:
    VkInstance instance_;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
};

class Swapchain {
public:
    Swapchain(Context& context, VkSurfaceKHR surface) : context_(context), surface_(surface) {}
    ~Swapchain() { destroy(); }
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    // (Re)creates the swapchain at the surface's size (or `wanted` where the surface leaves it open).
    void create(VkExtent2D wanted);
    VkSwapchainKHR get() const { return swapchain_; }

    VkExtent2D extent{};
    VkFormat format = VK_FORMAT_UNDEFINED;
    std::vector<VkImage> images;
    std::vector<ImageViewHandle> views;
    std::vector<SemaphoreHandle> rendered;  // one per image: present may still wait on it

private:
    VkSurfaceFormatKHR choose_format() const;
    void create_views();
    void destroy();

    Context& context_;
    VkSurfaceKHR surface_;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
};

}  // namespace medusa::app
