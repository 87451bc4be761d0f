// Shared by the three entry points: exit codes, common options and the headless frame loop.
#pragma once

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/frame_commands.h"
#include "engine/frame_graph.h"
#include "engine/gpu_scene.h"
#include "engine/install_paths.h"
#include "engine/renderer.h"

namespace medusa::app {

enum ExitCode { kOk = 0, kError = 1, kUsage = 2, kValidation = 3 };

struct CommonOptions {
    std::string scene = default_scene_file();  // scenes/medusa.json (install_paths.h)
    std::string shot = "0";
    std::string device;
    bool validation = false;
    // The technique options given on the command line (by Option::name), already checked.
    std::map<std::string, std::string> techniqueOptions;
};

// Loads the scene file with the registry's schema (materials checked by their techniques).
Scene load_registered_scene(const std::string& file);
// Every registered option at its default, then `shot`'s values, then the command line's.
OptionValues frame_options(const CommonOptions& options, const Shot& shot);

// Everything needed to render frames offscreen into an sRGB image and read it back.
class Headless {
public:
    Headless(const CommonOptions& common, uint32_t width, uint32_t height);
    ~Headless();

    struct FrameResult {
        std::vector<PassTiming> passes;
        double wallMs = 0.0;  // submit to fence
    };
    FrameResult render(bool dumpPasses = false);
    // The last frame's pixels: sRGB-encoded (for PNG) or linear (for EXR) floats, RGBA.
    ImageData pixels(bool linear) const;
    // What the techniques report of the last frame.
    std::vector<TechniqueReport> report() const { return renderer_->report(*graph_); }
    // Recompiles every shader from disk (see reload_shaders); keeps the old pipelines on an error.
    ReloadResult reload_shaders() { return medusa::reload_shaders(*context_, *graph_, *gpuScene_, renderer_); }

    Context& context() { return *context_; }
    FrameGraph& graph() { return *graph_; }
    const Scene& scene() const { return scene_; }
    Camera camera;
    OptionValues options;

private:
    Scene scene_;
    uint32_t width_, height_;
    std::unique_ptr<Context> context_;
    std::unique_ptr<GpuScene> gpuScene_;
    std::unique_ptr<FrameGraph> graph_;
    std::unique_ptr<Renderer> renderer_;
    std::unique_ptr<Image> output_;
    std::unique_ptr<Buffer> readback_;
    std::unique_ptr<FrameCommands> commands_;
};

// Prints the validation count and turns it into the exit code (3) when any were reported.
int finish(int code, bool validation);

int run_render(const CommonOptions& common, uint32_t width, uint32_t height, const std::string& out,
               const std::string& dumpDir);
// `sweeps`: "all", "none" or a comma-separated list of bench_sweep_names().
int run_bench(const CommonOptions& common, uint32_t width, uint32_t height, int frames, int warmup,
              const std::string& json, const std::string& sweeps);
// The options the bench sweeps (Option::sweep), by name, in the order it runs them.
std::vector<std::string> bench_sweep_names();
// The names `text` selects ("all", "none" or a comma-separated list); InputError on an unknown one.
std::vector<std::string> parse_sweeps(const std::string& text);
int run_demo(const CommonOptions& common, int frames, const std::string& screenshot);

}  // namespace medusa::app
