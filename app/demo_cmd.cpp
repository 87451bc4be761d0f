// medusa demo: a GLFW window with a swapchain, mouse orbit/zoom/pan, keys for shots, and the
// Dear ImGui overlay (demo_overlay.h). Input, overlay and frame are separate steps of one loop.
// R (or the overlay's button) reloads every shader from disk: see reload_shaders().
// A scene with a sequence plays it (Playback): the sequence's camera and the playing shot's
// options at a time that follows the wall clock; keys and the overlay pause, step and seek.
// Two frames are in flight (--frames-in-flight): the next frame is declared and recorded in the
// other frame slot while the GPU renders the current one (FrameGraph and GpuScene keep what the
// host writes once per slot); a slot's timings are read when its fence is next waited for.
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <optional>

#include "app.h"
#include "demo_overlay.h"
#include "demo_window.h"
#include "engine/image_io.h"
#include "engine/msaa.h"
#include "engine/texels.h"
#include "engine/vk_check.h"
#include "passes/registry.h"

namespace medusa::app {

namespace {

// Orbit camera state derived from a shot: yaw/pitch/distance around the target.
struct Orbit {
    glm::vec3 target{0.0f};
    float yaw = 0.0f, pitch = 0.0f, distance = 5.0f, fov = 40.0f;
    void from(const Shot& shot) { from(Camera::from_shot(shot)); }
    void from(const Camera& camera)
    {
        target = camera.target;
        const glm::vec3 d = camera.position - camera.target;
        distance = glm::length(d);
        yaw = std::atan2(d.x, d.z);
        pitch = std::asin(glm::clamp(d.y / std::max(distance, 1e-4f), -1.0f, 1.0f));
        fov = camera.fovYDegrees;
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

// Radians of orbit per pixel dragged, the share of the distance panned per pixel, and the zoom
// factor per wheel step.
constexpr float kOrbitPerPixel = 0.005f;
constexpr float kPanPerPixel = 0.0015f;
constexpr float kZoomPerStep = 0.9f;
// Left/Right step the sequence by one frame of a 24 fps film.
constexpr double kStepSeconds = 1.0 / 24.0;

// printf to stdout, flushed: the tests read the log while the demo runs (tests/cli/demo_sequence.sh).
__attribute__((format(printf, 1, 2))) void say(const char* format, ...)
{
    va_list args;
    va_start(args, format);
    std::vprintf(format, args);
    va_end(args);
    std::fflush(stdout);
}

// The sequence's clock at its start: --time (checked), else 0; no sequence: still shots at time 0.
// --shot given: the demo starts on that still shot's (free) camera, the sequence playing.
Playback start_playback(const Scene& scene, const CommonOptions& common)
{
    if (common.time) check_sequence_time(scene, *common.time, "--time");
    Playback playback;
    playback.duration = scene.sequence.duration();
    playback.time = common.time.value_or(0.0);
    playback.sequenceCamera = !scene.sequence.empty() && !common.shotGiven;
    return playback;
}

// The shot's skinDetailScale as the scene sets it, or "auto".
std::string shot_detail_scale(const nlohmann::json& shotOptions)
{
    const auto value = shotOptions.find("skinDetailScale");
    if (value == shotOptions.end()) return "auto";
    if (!value->is_number()) return value->is_string() ? value->get<std::string>() : value->dump();
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", value->get<double>());
    return text;
}

void record_overlay(PassContext& ctx, const int&)
{
    Overlay::record(ctx.cmd);
}

ContextOptions demo_context_options(const CommonOptions& common)
{
    ContextOptions options;
    options.validation = common.validation;
    options.deviceName = common.device;
    options.swapchain = true;
    options.instanceExtensions = Window::required_extensions();
    return options;
}

class Demo {
public:
    Demo(const CommonOptions& common, const DemoOptions& demo)
        : scene_(load_registered_scene(common.scene)), playback_(start_playback(scene_, common)),
          shot_(find_shot(scene_, common.shot)), options_(frame_options(common, scene_.shots[shot_])),
          screenshotFile_(demo.screenshot), context_(demo_context_options(common)), surface_(context_, window_),
          swapchain_(context_, surface_.get())
    {
        swapchain_.create({1280, 720});
        gpuScene_ = std::make_unique<GpuScene>(context_, scene_);
        graph_ = std::make_unique<FrameGraph>(context_, demo.framesInFlight);
        renderer_ = std::make_unique<Renderer>(context_, *graph_, *gpuScene_, swapchain_.format, technique_registry());
        overlay_ = std::make_unique<Overlay>(context_, window_,
                                             graph_->compatible_render_pass({swapchain_.format}, VK_FORMAT_UNDEFINED),
                                             uint32_t(swapchain_.images.size()));
        for (uint32_t slot = 0; slot < demo.framesInFlight; ++slot) inFlight_.push_back(in_flight_frame());
        overlayState_.framesInFlight = demo.framesInFlight;
        orbit_.from(scene_.shots[shot_]);
    }

    ~Demo()
    {
        if (context_.device()) vkDeviceWaitIdle(context_.device());
    }

    // Renders until the window closes, or `frames` frames when that is not 0.
    void run(int frames)
    {
        if (!scene_.sequence.empty())
            say("medusa: playing sequence (%zu shots, %.1f s)\n", scene_.sequence.shots.size(), playback_.duration);
        for (int frame = 0; !glfwWindowShouldClose(window_.get()) && (frames == 0 || frame < frames);) {
            glfwPollEvents();
            if (!window_visible()) continue;
            collect_finished_frames();
            overlay_->begin_frame();
            advance_clock();
            read_input();
            build_overlay();
            if (overlayState_.reloadRequested) reload_shaders();
            if (overlayState_.sequenceCameraRequested) follow_sequence_camera();
            print_pause_change();
            follow_playing_shot();
            if (render(frames > 0 && frame == frames - 1)) ++frame;
        }
        VK_CHECK(vkDeviceWaitIdle(context_.device()));
        for (uint32_t slot = 0; slot < inFlight_.size(); ++slot) finish_frame(slot);
        print_rate();
        if (screenshotBuffer_) write_screenshot();
    }

private:
    // Frames per second from the first frame's start to the last one's end, and the medians the
    // overlay shows.
    void print_rate() const
    {
        if (!firstFrameStart_ || framesRendered_ == 0) return;
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - *firstFrameStart_).count();
        say("medusa: %d frames in %.2f s (%.2f frames/s), median GPU %.1f ms, CPU record %.1f ms, %zu in flight\n",
            framesRendered_, seconds, framesRendered_ / seconds, overlayState_.stats.gpu_ms(),
            overlayState_.stats.cpu_ms(), inFlight_.size());
    }

    // A frame slot: its command buffer and fence, the semaphore its swapchain image is acquired
    // with, and its last frame's CPU time until that frame's timings are read.
    struct InFlightFrame {
        std::unique_ptr<FrameCommands> commands;
        SemaphoreHandle acquired;
        bool pending = false;  // submitted; its timings not read yet
        double cpuMs = 0.0;
    };

    InFlightFrame in_flight_frame()
    {
        InFlightFrame frame;
        frame.commands = std::make_unique<FrameCommands>(context_);
        VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VkSemaphore semaphore;
        VK_CHECK(vkCreateSemaphore(context_.device(), &info, nullptr, &semaphore));
        frame.acquired = SemaphoreHandle(context_.device(), semaphore);
        return frame;
    }

    // Waits for the slot's last frame and adds its timings to the overlay's.
    void finish_frame(uint32_t slot)
    {
        InFlightFrame& frame = inFlight_[slot];
        if (!frame.pending) return;
        frame.commands->wait();
        overlayState_.stats.add(graph_->read_timings(slot), frame.cpuMs);
        frame.pending = false;
    }

    // The timings of frames that have finished, oldest first, without waiting: the overlay shows
    // them a frame sooner than the next use of their slot would.
    void collect_finished_frames()
    {
        for (uint32_t k = 0; k < inFlight_.size(); ++k) {
            const uint32_t slot = (slot_ + k) % uint32_t(inFlight_.size());  // slot_ holds the oldest
            if (!inFlight_[slot].pending || !inFlight_[slot].commands->finished()) return;
            finish_frame(slot);
        }
    }

    // False while the window is minimized (it waits for events); recreates the swapchain after
    // a resize.
    bool window_visible()
    {
        int width = 0, height = 0;
        glfwGetFramebufferSize(window_.get(), &width, &height);
        if (width == 0 || height == 0) {
            glfwWaitEvents();
            return false;
        }
        if (resize_ || width != int(swapchain_.extent.width) || height != int(swapchain_.extent.height)) {
            VK_CHECK(vkDeviceWaitIdle(context_.device()));
            graph_->clear_pool();
            swapchain_.create({uint32_t(width), uint32_t(height)});
            resize_ = false;
        }
        return true;
    }

    // Sequence time follows the wall clock between frames (on a slow device it skips frames), with
    // --frames too.
    void advance_clock()
    {
        const auto now = std::chrono::steady_clock::now();
        if (lastFrameStart_) playback_.advance(std::chrono::duration<double>(now - *lastFrameStart_).count());
        lastFrameStart_ = now;
    }

    // Orbit (left drag), pan (right drag), zoom (wheel), shots (keys 1-9, N, P), R reloads the
    // shaders, Esc or Q quits; with a sequence also Space, Left, Right, Home and C.
    void read_input()
    {
        glm::dvec2 cursor;
        glfwGetCursorPos(window_.get(), &cursor.x, &cursor.y);
        const glm::vec2 delta = glm::vec2(cursor - lastCursor_);
        lastCursor_ = cursor;
        if (!overlay_->wants_mouse()) move_camera(delta);
        for (int key : window_.take_pressed_keys())
            if (!overlay_->wants_keyboard()) apply_key(key);
    }

    void apply_key(int key)
    {
        const size_t shots = scene_.shots.size();
        if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9 && size_t(key - GLFW_KEY_1) < shots)
            select_shot(size_t(key - GLFW_KEY_1));
        if (key == GLFW_KEY_N) select_shot((shot_ + 1) % shots);
        if (key == GLFW_KEY_P) select_shot((shot_ + shots - 1) % shots);
        if (key == GLFW_KEY_R) reload_shaders();
        if (key == GLFW_KEY_ESCAPE || key == GLFW_KEY_Q) glfwSetWindowShouldClose(window_.get(), GLFW_TRUE);
        if (!scene_.sequence.empty()) apply_sequence_key(key);
    }

    // Space plays/pauses, Left/Right step one frame back/forward (and pause), Home goes to the
    // start, C returns to the sequence's camera.
    void apply_sequence_key(int key)
    {
        if (key == GLFW_KEY_SPACE) playback_.playing = !playback_.playing;
        if (key == GLFW_KEY_LEFT || key == GLFW_KEY_RIGHT) {
            playback_.seek(playback_.time + (key == GLFW_KEY_LEFT ? -kStepSeconds : kStepSeconds));
            say("medusa: step to t = %.3f s\n", playback_.time);
        }
        if (key == GLFW_KEY_HOME) {
            playback_.time = 0.0;
            say("medusa: back to t = 0\n");
        }
        if (key == GLFW_KEY_C) follow_sequence_camera();
    }

    void print_pause_change()
    {
        if (scene_.sequence.empty() || playback_.playing == printedPlaying_) return;
        printedPlaying_ = playback_.playing;
        say("medusa: %s at t = %.3f s\n", playback_.playing ? "playing" : "paused", playback_.time);
    }

    // The playing shot's options whenever it changes, unless a still shot's are in use.
    void follow_playing_shot()
    {
        if (scene_.sequence.empty()) return;
        const size_t shot = shot_at(scene_.sequence, playback_.time);
        if (shot == playingShot_) return;
        playingShot_ = shot;
        if (!stillShotOptions_) options_.set_from_shot(scene_.sequence.shots[shot].options);
        say("medusa: shot %s (%zu) at t = %.3f s\n", scene_.sequence.shots[shot].name.c_str(), shot, playback_.time);
    }

    void use_sequence_camera(bool on)
    {
        if (playback_.sequenceCamera == on) return;
        playback_.sequenceCamera = on;
        say("medusa: %s camera at t = %.3f s\n", on ? "the sequence's" : "free", playback_.time);
    }

    // Back from the free camera (C or the overlay's button) to the sequence's camera and options.
    void follow_sequence_camera()
    {
        overlayState_.sequenceCameraRequested = false;
        if (scene_.sequence.empty()) return;
        use_sequence_camera(true);
        stillShotOptions_ = false;
        options_.set_from_shot(scene_.sequence.shots[shot_at(scene_.sequence, playback_.time)].options);
    }

    // A drag or the wheel leaves the sequence's camera; the orbit starts where that camera is.
    void free_camera(glm::vec2 delta)
    {
        const bool drag = glfwGetMouseButton(window_.get(), GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS ||
                          glfwGetMouseButton(window_.get(), GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
        const bool moves = (drag && delta != glm::vec2(0.0f)) || overlay_->mouse_wheel() != 0.0f;
        if (!playback_.sequenceCamera || !moves) return;
        orbit_.from(sequence_view(scene_, playback_.time).camera);
        use_sequence_camera(false);
    }

    void move_camera(glm::vec2 delta)
    {
        free_camera(delta);
        if (glfwGetMouseButton(window_.get(), GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS) {
            orbit_.yaw -= delta.x * kOrbitPerPixel;
            orbit_.pitch = glm::clamp(orbit_.pitch + delta.y * kOrbitPerPixel, -1.5f, 1.5f);
        }
        if (glfwGetMouseButton(window_.get(), GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS) {
            const Camera c = orbit_.camera();
            const glm::vec3 forward = glm::normalize(c.target - c.position);
            const glm::vec3 right = glm::normalize(glm::cross(forward, c.up));
            const glm::vec3 up = glm::cross(right, forward);
            orbit_.target += (-right * delta.x + up * delta.y) * (orbit_.distance * kPanPerPixel);
        }
        orbit_.distance *= std::pow(kZoomPerStep, overlay_->mouse_wheel());
    }

    void select_shot(size_t shot)
    {
        shot_ = shot;
        orbit_.from(scene_.shots[shot]);
        options_.set_from_shot(scene_.shots[shot].options);
        use_sequence_camera(false);
        stillShotOptions_ = true;
    }

    // A new renderer compiles every shader from disk; on a compile error the old one stays and the
    // overlay shows the message until a reload succeeds.
    void reload_shaders()
    {
        overlayState_.reloadRequested = false;
        const ReloadResult result = medusa::reload_shaders(context_, *graph_, *gpuScene_, renderer_);
        overlayState_.reloadError = result.message;
        if (result.ok) {
            std::printf("medusa: shaders reloaded\n");
            std::fflush(stdout);  // seen at once by whoever watches the log (tests/cli/demo_reload.sh)
        } else
            std::fprintf(stderr, "medusa: shader reload failed, the previous shaders stay:\n%s\n",
                         result.message.c_str());
    }

    void build_overlay()
    {
        overlayState_.shotLabel = "shot " + std::to_string(shot_) + ": " + scene_.shots[shot_].name;
        overlayState_.options = &options_;
        if (!scene_.sequence.empty()) sequence_labels();
        if (playback_.sequenceCamera) overlayState_.shotLabel = "sequence shot " + overlayState_.sequence.shot;
        overlay_->build(overlayState_, context_.device_name());
    }

    void sequence_labels()
    {
        const size_t shot = shot_at(scene_.sequence, playback_.time);
        const SequenceShot& playing = scene_.sequence.shots[shot];
        overlayState_.playback = &playback_;
        overlayState_.sequence.shot = std::to_string(shot) + ": " + playing.name;
        overlayState_.sequence.detailScale = shot_detail_scale(playing.options);
    }

    Camera frame_camera() const
    {
        return playback_.sequenceCamera ? sequence_view(scene_, playback_.time).camera : orbit_.camera();
    }

    // One frame into the next swapchain image, in the next frame slot once that slot's last frame
    // has finished; false when the image could not be acquired (the frame is tried again after
    // the resize).
    bool render(bool lastFrame)
    {
        finish_frame(slot_);
        InFlightFrame& frame = inFlight_[slot_];
        uint32_t imageIndex = 0;
        const VkResult acquire = vkAcquireNextImageKHR(context_.device(), swapchain_.get(), UINT64_MAX, frame.acquired,
                                                       VK_NULL_HANDLE, &imageIndex);
        if (acquire == VK_ERROR_OUT_OF_DATE_KHR) {
            resize_ = true;
            return false;
        }
        if (acquire != VK_SUBOPTIMAL_KHR) VK_CHECK(acquire);
        const auto start = std::chrono::steady_clock::now();
        if (!firstFrameStart_) firstFrameStart_ = start;
        ++framesRendered_;
        declare_frame(imageIndex, lastFrame && !screenshotFile_.empty());
        graph_->execute(frame.commands->begin());
        frame.commands->end();
        const std::chrono::duration<double, std::milli> cpu = std::chrono::steady_clock::now() - start;
        submit_and_present(imageIndex, frame);
        frame.pending = true;
        frame.cpuMs = cpu.count();
        overlayState_.reports = renderer_->report(*graph_);
        slot_ = (slot_ + 1) % uint32_t(inFlight_.size());
        return true;
    }

    // An --msaa the device lacks: from the command line an error (before the first frame), from
    // the overlay a message and the last count that worked.
    void keep_supported_msaa()
    {
        try {
            msaa_samples(options_, context_);
            supportedMsaa_ = options_.text(msaa_option());
        } catch (const InputError& e) {
            if (supportedMsaa_.empty()) throw;
            std::fprintf(stderr, "medusa: %s\n", e.what());
            options_.set(msaa_option(), supportedMsaa_);
        }
    }

    void declare_frame(uint32_t imageIndex, bool screenshot)
    {
        keep_supported_msaa();
        graph_->begin_frame(slot_);
        ImageDesc desc;
        desc.format = swapchain_.format;
        desc.width = swapchain_.extent.width;
        desc.height = swapchain_.extent.height;
        desc.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
        ImportOptions import;
        import.discard = true;
        import.waitStage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;  // the acquire semaphore's wait
        import.finalUse = Use::Present;
        FrameRequest request{frame_camera(), desc.width, desc.height, {}, options_, shown_image_name(), playback_.time};
        request.output =
            graph_->import("swapchain", swapchain_.images[imageIndex], swapchain_.views[imageIndex], desc, import);
        renderer_->build_frame(*graph_, request);
        graph_->add_pass("overlay").color(request.output, LoadOp::Load).record(0, record_overlay);
        if (screenshot) {
            screenshotBuffer_ = std::make_unique<Buffer>(context_, VkDeviceSize(desc.width) * desc.height * 4,
                                                         VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
            graph_->add_pass("screenshot")
                .transfer_src(request.output)
                .record(ImageCopy{request.output, screenshotBuffer_->get()}, record_image_copy);
        }
        overlayState_.imageNames = graph_->written_image_names();
    }

    std::string shown_image_name() const
    {
        const int shown = overlayState_.shownImage;
        return shown > 0 && shown <= int(overlayState_.imageNames.size()) ? overlayState_.imageNames[shown - 1] : "";
    }

    // Submits the recorded frame and presents it.
    void submit_and_present(uint32_t imageIndex, InFlightFrame& frame)
    {
        const VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
        const VkSemaphore waitSem = frame.acquired, signalSem = swapchain_.rendered[imageIndex];
        VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
        submit.waitSemaphoreCount = 1;
        submit.pWaitSemaphores = &waitSem;
        submit.pWaitDstStageMask = &waitStage;
        submit.signalSemaphoreCount = 1;
        submit.pSignalSemaphores = &signalSem;
        frame.commands->submit(submit);
        VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
        present.waitSemaphoreCount = 1;
        present.pWaitSemaphores = &signalSem;
        present.swapchainCount = 1;
        const VkSwapchainKHR swapchain = swapchain_.get();
        present.pSwapchains = &swapchain;
        present.pImageIndices = &imageIndex;
        const VkResult presented = vkQueuePresentKHR(context_.queue(), &present);
        if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR)
            resize_ = true;
        else
            VK_CHECK(presented);
    }

    void write_screenshot()
    {
        ImageDesc raw;
        // The bytes as stored (sRGB-encoded, which PNG wants): the same layout read as UNORM.
        const bool bgra = swapchain_.format == VK_FORMAT_B8G8R8A8_SRGB || swapchain_.format == VK_FORMAT_B8G8R8A8_UNORM;
        raw.format = bgra ? VK_FORMAT_B8G8R8A8_UNORM : VK_FORMAT_R8G8B8A8_UNORM;
        raw.width = swapchain_.extent.width;
        raw.height = swapchain_.extent.height;
        write_image(screenshotFile_, decode_texels(screenshotBuffer_->mapped(), raw, screenshotFile_));
        std::printf("medusa: wrote %s\n", screenshotFile_.c_str());
    }

    Scene scene_;
    Playback playback_;
    std::optional<size_t> playingShot_;  // the sequence shot of the last frame
    bool printedPlaying_ = true;
    bool stillShotOptions_ = false;  // a still shot's options (keys 1-9, N, P) until C
    std::optional<std::chrono::steady_clock::time_point> lastFrameStart_;
    std::optional<std::chrono::steady_clock::time_point> firstFrameStart_;  // of the first frame recorded
    int framesRendered_ = 0;
    size_t shot_;
    OptionValues options_;
    std::string supportedMsaa_;  // the last --msaa value the device had
    std::string screenshotFile_;
    Window window_;
    Context context_;
    Surface surface_;
    Swapchain swapchain_;
    std::unique_ptr<GpuScene> gpuScene_;
    std::unique_ptr<FrameGraph> graph_;
    std::unique_ptr<Renderer> renderer_;
    std::unique_ptr<Overlay> overlay_;
    std::vector<InFlightFrame> inFlight_;
    uint32_t slot_ = 0;  // the frame slot of the next frame
    std::unique_ptr<Buffer> screenshotBuffer_;
    Orbit orbit_;
    OverlayState overlayState_;
    glm::dvec2 lastCursor_{0.0};
    bool resize_ = false;
};

}  // namespace

int run_demo(const CommonOptions& common, const DemoOptions& options)
{
    if (!options.screenshot.empty() && std::filesystem::path(options.screenshot).extension() != ".png")
        throw InputError(options.screenshot + ": --screenshot must end in .png");
    Demo demo(common, options);
    demo.run(options.frames);
    return kOk;
}

}  // namespace medusa::app
