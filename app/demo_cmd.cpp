// medusa demo: a GLFW window with a swapchain, mouse orbit/zoom/pan, keys for shots, and a
// Dear ImGui overlay with per-pass GPU times, the shot, skinDetailScale and an image viewer.
#include <cmath>
#include <cstdio>
#include <map>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>

#include "app.h"
#include "engine/image_io.h"
#include "engine/vk_check.h"

namespace medusa::app {

namespace {

void check_imgui(VkResult result)
{
    if (result != VK_SUCCESS) throw_vk_error(result, "Dear ImGui Vulkan backend", __FILE__, __LINE__);
}

// Orbit camera state derived from a shot: yaw/pitch/distance around the target.
struct Orbit {
    glm::vec3 target{0.0f};
    float yaw = 0.0f, pitch = 0.0f, distance = 5.0f, fov = 40.0f;
    void from(const Shot& shot)
    {
        target = shot.target;
        const glm::vec3 d = shot.position - shot.target;
        distance = glm::length(d);
        yaw = std::atan2(d.x, d.z);
        pitch = std::asin(glm::clamp(d.y / std::max(distance, 1e-4f), -1.0f, 1.0f));
        fov = shot.fovYDegrees;
    }
    Camera camera() const
    {
        Camera c;
        c.target = target;
        c.position = target + distance * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                                                   std::cos(pitch) * std::cos(yaw));
        c.fovYDegrees = fov;
        return c;
    }
};

class Window {
public:
    Window()
    {
        if (!glfwInit())
            throw DeviceError("demo: cannot initialise GLFW (no display? run under xvfb-run or set DISPLAY)");
        if (!glfwVulkanSupported()) throw DeviceError("demo: GLFW finds no Vulkan loader");
        glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
        window_ = glfwCreateWindow(1280, 720, "medusa", nullptr, nullptr);
        if (!window_) throw DeviceError("demo: cannot create a window");
    }
    ~Window()
    {
        if (window_) glfwDestroyWindow(window_);
        glfwTerminate();
    }
    GLFWwindow* get() const { return window_; }

private:
    GLFWwindow* window_ = nullptr;
};

class Swapchain {
public:
    Swapchain(Context& context, VkSurfaceKHR surface) : context_(context), surface_(surface) {}
    ~Swapchain() { destroy(); }

    void create(VkExtent2D wanted)
    {
        VkSurfaceCapabilitiesKHR caps;
        VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(context_.physical(), surface_, &caps));
        extent = caps.currentExtent.width != UINT32_MAX ? caps.currentExtent : wanted;
        uint32_t count = 0;
        VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(context_.physical(), surface_, &count, nullptr));
        std::vector<VkSurfaceFormatKHR> formats(count);
        VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(context_.physical(), surface_, &count, formats.data()));
        format = formats[0].format;
        VkColorSpaceKHR space = formats[0].colorSpace;
        for (const VkSurfaceFormatKHR& f : formats)
            if (f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB) {
                format = f.format;
                space = f.colorSpace;
                break;
            }
        VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
        info.surface = surface_;
        info.minImageCount = std::max(caps.minImageCount, 2u);
        if (caps.maxImageCount) info.minImageCount = std::min(info.minImageCount + 1, caps.maxImageCount);
        info.imageFormat = format;
        info.imageColorSpace = space;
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
    void destroy()
    {
        views.clear();
        rendered.clear();
        if (swapchain_) vkDestroySwapchainKHR(context_.device(), swapchain_, nullptr);
        swapchain_ = VK_NULL_HANDLE;
    }
    VkSwapchainKHR get() const { return swapchain_; }

    VkExtent2D extent{};
    VkFormat format = VK_FORMAT_UNDEFINED;
    std::vector<VkImage> images;
    std::vector<ImageViewHandle> views;
    std::vector<SemaphoreHandle> rendered;  // one per image: present may still wait on it

private:
    Context& context_;
    VkSurfaceKHR surface_;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
};

}  // namespace

int run_demo(const CommonOptions& common, int frames, const std::string& screenshot)
{
    if (!screenshot.empty() && std::filesystem::path(screenshot).extension() != ".png")
        throw InputError(screenshot + ": --screenshot must end in .png");
    Scene scene = load_scene(common.scene);
    size_t shot = find_shot(scene, common.shot);
    FrameOptions options = frame_options(common);
    Window window;

    ContextOptions contextOptions;
    contextOptions.validation = common.validation;
    contextOptions.deviceName = common.device;
    contextOptions.swapchain = true;
    uint32_t extensionCount = 0;
    const char** extensions = glfwGetRequiredInstanceExtensions(&extensionCount);
    for (uint32_t i = 0; i < extensionCount; ++i) contextOptions.instanceExtensions.push_back(extensions[i]);
    Context context(contextOptions);
    VkSurfaceKHR surface;
    VK_CHECK(glfwCreateWindowSurface(context.instance(), window.get(), nullptr, &surface));
    struct SurfaceOwner {
        VkInstance instance;
        VkSurfaceKHR surface;
        ~SurfaceOwner() { vkDestroySurfaceKHR(instance, surface, nullptr); }
    } surfaceOwner{context.instance(), surface};
    VkBool32 presentable = VK_FALSE;
    VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(context.physical(), context.queue_family(), surface, &presentable));
    if (!presentable) throw DeviceError(context.device_name() + " cannot present to this window");

    Swapchain swapchain(context, surface);
    swapchain.create({1280, 720});
    {
        GpuScene gpuScene(context, scene);
        FrameGraph graph(context);
        Renderer renderer(context, graph, gpuScene, swapchain.format);

        // Dear ImGui draws inside the graph's overlay pass, whose render pass is compatible with this one.
        const DescriptorPoolHandle imguiPool =
            create_descriptor_pool(context, 16, {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16}},
                                   VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT);
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;
        ImGui_ImplGlfw_InitForVulkan(window.get(), true);
        ImGui_ImplVulkan_InitInfo initInfo{};
        initInfo.Instance = context.instance();
        initInfo.PhysicalDevice = context.physical();
        initInfo.Device = context.device();
        initInfo.QueueFamily = context.queue_family();
        initInfo.Queue = context.queue();
        initInfo.DescriptorPool = imguiPool;
        initInfo.MinImageCount = 2;
        initInfo.ImageCount = static_cast<uint32_t>(swapchain.images.size());
        initInfo.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
        initInfo.CheckVkResultFn = check_imgui;
        ImGui_ImplVulkan_Init(&initInfo, graph.compatible_render_pass({swapchain.format}, VK_FORMAT_UNDEFINED));
        context.submit_and_wait([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
        ImGui_ImplVulkan_DestroyFontUploadObjects();

        VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
        poolInfo.queueFamilyIndex = context.queue_family();
        VkCommandPool rawPool;
        VK_CHECK(vkCreateCommandPool(context.device(), &poolInfo, nullptr, &rawPool));
        CommandPoolHandle commandPool(context.device(), rawPool);
        VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        alloc.commandPool = rawPool;
        alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        alloc.commandBufferCount = 1;
        VkCommandBuffer cmd;
        VK_CHECK(vkAllocateCommandBuffers(context.device(), &alloc, &cmd));
        VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        VkFence rawFence;
        VK_CHECK(vkCreateFence(context.device(), &fenceInfo, nullptr, &rawFence));
        FenceHandle fence(context.device(), rawFence);
        VkSemaphoreCreateInfo semInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VkSemaphore rawAcquired;
        VK_CHECK(vkCreateSemaphore(context.device(), &semInfo, nullptr, &rawAcquired));
        SemaphoreHandle acquired(context.device(), rawAcquired);

        Orbit orbit;
        orbit.from(scene.shots[shot]);
        std::vector<PassTiming> timings;
        std::vector<std::string> imageNames;
        int shownImage = 0;  // 0 = the final frame
        bool autoScale = !options.detailScale;
        float manualScale = options.detailScale.value_or(1.0f);
        glm::dvec2 lastCursor(0.0);
        std::unique_ptr<Buffer> screenshotBuffer;
        bool resize = false;
        std::map<int, bool> keyDown;

        for (int frame = 0; !glfwWindowShouldClose(window.get()) && (frames == 0 || frame < frames); ++frame) {
            glfwPollEvents();
            int fbWidth = 0, fbHeight = 0;
            glfwGetFramebufferSize(window.get(), &fbWidth, &fbHeight);
            if (fbWidth == 0 || fbHeight == 0) {  // minimized: wait until the window is visible again
                glfwWaitEvents();
                --frame;
                continue;
            }
            if (resize || fbWidth != int(swapchain.extent.width) || fbHeight != int(swapchain.extent.height)) {
                VK_CHECK(vkDeviceWaitIdle(context.device()));
                graph.clear_pool();
                swapchain.create({uint32_t(fbWidth), uint32_t(fbHeight)});
                resize = false;
            }

            // Input: orbit (left drag), pan (right drag), zoom (wheel via ImGui's io), shots (keys 1-9, N/P).
            ImGui_ImplVulkan_NewFrame();
            ImGui_ImplGlfw_NewFrame();
            ImGui::NewFrame();
            ImGuiIO& io = ImGui::GetIO();
            glm::dvec2 cursor;
            glfwGetCursorPos(window.get(), &cursor.x, &cursor.y);
            const glm::vec2 delta = glm::vec2(cursor - lastCursor);
            lastCursor = cursor;
            if (!io.WantCaptureMouse) {
                if (glfwGetMouseButton(window.get(), GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS) {
                    orbit.yaw -= delta.x * 0.005f;
                    orbit.pitch = glm::clamp(orbit.pitch + delta.y * 0.005f, -1.5f, 1.5f);
                }
                if (glfwGetMouseButton(window.get(), GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS) {
                    const Camera c = orbit.camera();
                    const glm::vec3 forward = glm::normalize(c.target - c.position);
                    const glm::vec3 right = glm::normalize(glm::cross(forward, c.up));
                    const glm::vec3 up = glm::cross(right, forward);
                    orbit.target += (-right * delta.x + up * delta.y) * (orbit.distance * 0.0015f);
                }
                orbit.distance *= std::pow(0.9f, io.MouseWheel);
            }
            auto pressed = [&](int key) {
                const bool down = glfwGetKey(window.get(), key) == GLFW_PRESS;
                const bool edge = down && !keyDown[key];
                keyDown[key] = down;
                return edge && !io.WantCaptureKeyboard;
            };
            for (int k = 0; k < 9 && k < int(scene.shots.size()); ++k)
                if (pressed(GLFW_KEY_1 + k)) orbit.from(scene.shots[shot = k]);
            if (pressed(GLFW_KEY_N)) orbit.from(scene.shots[shot = (shot + 1) % scene.shots.size()]);
            if (pressed(GLFW_KEY_P))
                orbit.from(scene.shots[shot = (shot + scene.shots.size() - 1) % scene.shots.size()]);
            if (pressed(GLFW_KEY_ESCAPE)) glfwSetWindowShouldClose(window.get(), GLFW_TRUE);

            ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
            ImGui::Begin("medusa", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
            ImGui::Text("%s", context.device_name().c_str());
            ImGui::Text("shot %zu: %s  (keys 1-9, N, P)", shot, scene.shots[shot].name.c_str());
            ImGui::Text("skinDetailScale in use: %.3f",
                        renderer.frame_count() ? renderer.frame().skinDetailScale : 0.0f);
            ImGui::Checkbox("automatic skinDetailScale", &autoScale);
            if (!autoScale) ImGui::SliderFloat("skinDetailScale", &manualScale, 0.125f, 1.0f);
            int bump = static_cast<int>(options.bumpForm);
            ImGui::Combo("bump", &bump, "screen-space\0surface gradient\0normal map\0");
            options.bumpForm = static_cast<BumpForm>(bump);
            ImGui::Checkbox("exact Fresnel (crystals)", &options.exactFresnel);
            std::string items = "final frame";
            items.push_back('\0');
            for (const std::string& name : imageNames) items += name + '\0';
            ImGui::Combo("show", &shownImage, items.c_str());
            ImGui::Separator();
            double total = 0.0;
            for (const PassTiming& t : timings) {
                ImGui::Text("%-28s %8.2f ms", t.name.c_str(), t.gpuMs);
                total += t.gpuMs;
            }
            ImGui::Text("%-28s %8.2f ms", "GPU total", total);
            ImGui::End();
            ImGui::Render();

            uint32_t imageIndex = 0;
            const VkResult acquire = vkAcquireNextImageKHR(context.device(), swapchain.get(), UINT64_MAX, acquired,
                                                           VK_NULL_HANDLE, &imageIndex);
            if (acquire == VK_ERROR_OUT_OF_DATE_KHR) {  // this frame does not count: try again after the resize
                resize = true;
                --frame;
                continue;
            }
            if (acquire != VK_SUBOPTIMAL_KHR) VK_CHECK(acquire);

            options.detailScale = autoScale ? std::nullopt : std::optional<float>(manualScale);
            options.shotDetailScale = autoScale ? scene.shots[shot].skinDetailScale : std::nullopt;
            options.showImage =
                shownImage > 0 && shownImage <= int(imageNames.size()) ? imageNames[shownImage - 1] : "";

            graph.begin_frame();
            ImageDesc desc;
            desc.format = swapchain.format;
            desc.width = swapchain.extent.width;
            desc.height = swapchain.extent.height;
            desc.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
            ImportOptions import;
            import.discard = true;
            import.waitStage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;  // the acquire semaphore's wait
            import.finalUse = Use::Present;
            const ImageRef output =
                graph.import("swapchain", swapchain.images[imageIndex], swapchain.views[imageIndex], desc, import);
            renderer.build_frame(graph, orbit.camera(), desc.width, desc.height, output, options);
            graph.add_pass("overlay").color(output, LoadOp::Load).record([](PassContext& ctx) {
                ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), ctx.cmd);
            });
            const bool lastFrame = frames > 0 && frame == frames - 1;
            if (lastFrame && !screenshot.empty()) {
                screenshotBuffer = std::make_unique<Buffer>(context, VkDeviceSize(desc.width) * desc.height * 4,
                                                            VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
                graph.add_pass("screenshot").transfer_src(output).record([&](PassContext& ctx) {
                    VkBufferImageCopy region{};
                    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                    region.imageExtent = {desc.width, desc.height, 1};
                    vkCmdCopyImageToBuffer(ctx.cmd, ctx.image(output), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                           screenshotBuffer->get(), 1, &region);
                });
            }
            imageNames = graph.written_image_names();

            VK_CHECK(vkResetCommandBuffer(cmd, 0));
            VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
            begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
            VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
            graph.execute(cmd);
            VK_CHECK(vkEndCommandBuffer(cmd));
            const VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
            const VkSemaphore waitSem = acquired, signalSem = swapchain.rendered[imageIndex];
            VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
            submit.waitSemaphoreCount = 1;
            submit.pWaitSemaphores = &waitSem;
            submit.pWaitDstStageMask = &waitStage;
            submit.commandBufferCount = 1;
            submit.pCommandBuffers = &cmd;
            submit.signalSemaphoreCount = 1;
            submit.pSignalSemaphores = &signalSem;
            const VkFence f = fence;
            VK_CHECK(vkResetFences(context.device(), 1, &f));
            VK_CHECK(vkQueueSubmit(context.queue(), 1, &submit, f));
            VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
            present.waitSemaphoreCount = 1;
            present.pWaitSemaphores = &signalSem;
            present.swapchainCount = 1;
            const VkSwapchainKHR sc = swapchain.get();
            present.pSwapchains = &sc;
            present.pImageIndices = &imageIndex;
            const VkResult presented = vkQueuePresentKHR(context.queue(), &present);
            if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR)
                resize = true;
            else
                VK_CHECK(presented);
            VK_CHECK(vkWaitForFences(context.device(), 1, &f, VK_TRUE, UINT64_MAX));
            timings = graph.read_timings();
        }
        VK_CHECK(vkDeviceWaitIdle(context.device()));
        if (screenshotBuffer) {
            ImageDesc raw;
            // The bytes as stored (sRGB-encoded, which PNG wants): the same layout read as UNORM.
            const bool bgra =
                swapchain.format == VK_FORMAT_B8G8R8A8_SRGB || swapchain.format == VK_FORMAT_B8G8R8A8_UNORM;
            raw.format = bgra ? VK_FORMAT_B8G8R8A8_UNORM : VK_FORMAT_R8G8B8A8_UNORM;
            raw.width = swapchain.extent.width;
            raw.height = swapchain.extent.height;
            write_image(screenshot, decode_texels(screenshotBuffer->mapped(), raw, screenshot));
            std::printf("medusa: wrote %s\n", screenshot.c_str());
        }
        ImGui_ImplVulkan_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
    return kOk;
}

}  // namespace medusa::app
