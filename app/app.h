// Shared by the three entry points: exit codes, common options and the headless frame loop.
#pragma once

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/frame_graph.h"
#include "engine/gpu_scene.h"
#include "engine/renderer.h"

namespace medusa::app {

enum ExitCode { kOk = 0, kError = 1, kUsage = 2, kValidation = 3 };

struct CommonOptions {
    std::string scene = std::string(MEDUSA_SOURCE_DIR) + "/scenes/medusa.json";
    std::string shot = "0";
    std::string device;
    std::string detailScale = "auto";  // "auto" or a number in (0, 1]
    BumpForm bumpForm = BumpForm::ScreenSpace;
    bool exactFresnel = false;
    bool skinSeamMask = true;
    bool validation = false;
};

// FrameOptions from the command line's switches (the shot's own skinDetailScale is added by the caller).
FrameOptions frame_options(const CommonOptions& options);

// Parses --detail-scale: nullopt for "auto"; throws InputError for anything else that is not in (0, 1].
std::optional<float> parse_detail_scale(const std::string& text);

// Everything needed to render frames offscreen into an sRGB image and read it back.
class Headless {
public:
    Headless(const CommonOptions& options, uint32_t width, uint32_t height);
    ~Headless();

    struct FrameResult {
        std::vector<PassTiming> passes;
        double wallMs = 0.0;  // submit to fence
    };
    FrameResult render(bool dumpPasses = false);
    // The last frame's pixels: sRGB-encoded (for PNG) or linear (for EXR) floats, RGBA.
    ImageData pixels(bool linear) const;

    Context& context() { return *context_; }
    float detail_scale() const { return renderer_->frame().skinDetailScale; }  // of the last frame
    FrameGraph& graph() { return *graph_; }
    const Scene& scene() const { return scene_; }
    Camera camera;
    FrameOptions frameOptions;

private:
    Scene scene_;
    uint32_t width_, height_;
    std::unique_ptr<Context> context_;
    std::unique_ptr<GpuScene> gpuScene_;
    std::unique_ptr<FrameGraph> graph_;
    std::unique_ptr<Renderer> renderer_;
    std::unique_ptr<Image> output_;
    std::unique_ptr<Buffer> readback_;
    CommandPoolHandle pool_;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    FenceHandle fence_;
};

// Prints the validation count and turns it into the exit code (3) when any were reported.
int finish(int code, bool validation);

int run_render(const CommonOptions& common, uint32_t width, uint32_t height, const std::string& out,
               const std::string& dumpDir);
int run_bench(const CommonOptions& common, uint32_t width, uint32_t height, int frames, int warmup,
              const std::string& json);
int run_demo(const CommonOptions& common, int frames, const std::string& screenshot);

}  // namespace medusa::app
