// Shared by the three entry points: exit codes, common options and the headless frame loop.
#pragma once

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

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
    bool shotGiven = false;  // --shot was given (with --time: that still shot's camera, the sequence's animation)
    std::string device;
    bool validation = false;
    // --time: render the sequence at this time (its camera and shot options) instead of a still shot.
    std::optional<double> time;
    // The technique options given on the command line (by Option::name), already checked.
    std::map<std::string, std::string> techniqueOptions;
};

// Loads the scene file with the registry's schema (materials checked by their techniques).
Scene load_registered_scene(const std::string& file);
// Every registered option at its default, then `shot`'s values, then the command line's.
OptionValues frame_options(const CommonOptions& options, const Shot& shot);

// What a frame of the sequence at time t shows: the sequence's camera, and the options of the
// shot playing (over the command line's, which win).
struct SequenceView {
    Camera camera;
    size_t shot = 0;  // index into Scene::sequence.shots
};
SequenceView sequence_view(const Scene& scene, double t);
// Throws InputError naming the scene file when it has no sequence, or t is outside [0, duration].
void check_sequence_time(const Scene& scene, double t, const std::string& option);

// Everything needed to render frames offscreen into an sRGB image and read it back.
class Headless {
public:
    // `writesExr`: the image codec module (needed for EXR, not for PNG) starts loading on another
    // thread once the device exists, so that it is ready when the frame is written.
    Headless(const CommonOptions& common, uint32_t width, uint32_t height, bool writesExr = false);
    ~Headless();

    struct FrameResult {
        std::vector<PassTiming> passes;
        double wallMs = 0.0;  // submit to fence
    };
    FrameResult render(bool dumpPasses = false);
    // Moves to sequence time t: the sequence's camera, the playing shot's options, every animated
    // object posed at t (check_sequence_time first).
    void set_sequence_time(double t);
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
    double time = 0.0;  // where the animated objects are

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

// The first folder of `path` (itself included) that does not exist yet; empty when all do.
std::filesystem::path first_missing(const std::filesystem::path& path);
// An output folder can be made: it is a folder already, or it is missing below an existing
// folder. Nothing is created; the InputError names `option` ("--dump-passes").
void check_folder_can_be_made(const std::filesystem::path& dir, const std::string& option);
// Removes `made` (the first folder a run created) after a failed write; nothing when empty.
void remove_made(const std::filesystem::path& made);

int run_render(const CommonOptions& common, uint32_t width, uint32_t height, const std::string& out,
               const std::string& dumpDir);
struct SequenceArgs {
    std::string dir;                 // where frame-NNNNN.png go
    double fps = 24.0;               // frames per second of sequence time
    std::optional<double> from, to;  // default: the whole sequence
    std::string video;               // "" or an .mp4 to encode with ffmpeg
};
int run_render_sequence(const CommonOptions& common, uint32_t width, uint32_t height, const SequenceArgs& args);
// `sweeps`: "all", "none" or a comma-separated list of bench_sweep_names().
int run_bench(const CommonOptions& common, uint32_t width, uint32_t height, int frames, int warmup,
              const std::string& json, const std::string& sweeps);
// --sequence: per-shot medians of the frame and of the skin's texture-space passes, and the same
// at skinDetailScale 1.
int run_bench_sequence(const CommonOptions& common, uint32_t width, uint32_t height, int frames,
                       const std::string& json);
// Fails (InputError) unless the folder of the --json file exists and is writable; "" passes.
void check_json_folder(const std::string& json);
// Writes `out` to `file` through a temporary file (no half-written JSON is left behind).
void write_json_file(const std::string& file, const nlohmann::json& out);
// The options the bench sweeps (Option::sweep), by name, in the order it runs them.
std::vector<std::string> bench_sweep_names();
// The names `text` selects ("all", "none" or a comma-separated list); InputError on an unknown one.
std::vector<std::string> parse_sweeps(const std::string& text);
struct DemoOptions {
    int frames = 0;                                // exit after this many frames (0: when the window closes)
    std::string screenshot;                        // write the last frame to this .png ("" = none)
    uint32_t framesInFlight = kMaxFramesInFlight;  // frames declared and recorded ahead of the GPU
};
int run_demo(const CommonOptions& common, const DemoOptions& demo);

}  // namespace medusa::app
