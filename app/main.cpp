// medusa: render (headless frame dump), demo (window) and bench (per-pass GPU times).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>

#include <malloc.h>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include "app.h"
#include "engine/image_io.h"
#include "engine/install_paths.h"
#include "medusa_revision.h"
#include "engine/shader.h"
#include "engine/vk_check.h"
#include "passes/registry.h"

using namespace medusa;
using namespace medusa::app;

namespace {

// A technique option's values; the canonical form is stored ("Exact" -> "exact").
CLI::Validator option_validator(const Option& option)
{
    return CLI::Validator(
        [&option](std::string& value) -> std::string {
            std::string why;
            const std::optional<std::string> canonical = option.normalize(value, why);
            if (!canonical) return why;
            value = *canonical;
            return {};
        },
        option.value_syntax());
}

// One flag per registered technique option (--bump-form, --detail-scale, ...); a value given
// lands in `options.techniqueOptions`.
void add_technique_options(CLI::App& command, CommonOptions& options)
{
    for (const Option* option : all_options(technique_registry())) {
        const std::string help = option->help + " (default " + option->defaultValue +
                                 (option->shotKey.empty() ? "" : "; a shot may set it as " + option->shotKey) + ")";
        command
            .add_option_function<std::string>(
                "--" + option->name,
                [&options, option](const std::string& value) { options.techniqueOptions[option->name] = value; }, help)
            ->check(option_validator(*option));
    }
}

std::string join_names(const std::vector<std::string>& names)
{
    std::string joined;
    for (const std::string& n : names) joined += (joined.empty() ? "" : ", ") + n;
    return joined;
}

// "all", "none", or a comma-separated list of the bench's sweeps (parse_sweeps).
CLI::Validator sweeps_validator()
{
    return CLI::Validator(
        [](std::string& value) -> std::string {
            try {
                parse_sweeps(value);
            } catch (const InputError& e) {
                return e.what();
            }
            return "";
        },
        "all|none|LIST");
}

// A file name ending in one of `allowed` (lower case; the name's case does not matter: F.PNG).
CLI::Validator extension_validator(std::vector<std::string> allowed)
{
    std::string names;
    for (const std::string& e : allowed) names += (names.empty() ? "" : " or ") + e;
    return CLI::Validator(
        [allowed, names](std::string& value) -> std::string {
            if (value.empty()) return "empty file name";
            const std::string ext = lower_extension(value);
            for (const std::string& e : allowed)
                if (ext == e) return {};
            return "'" + value.substr(0, 200) + "' must end in " + names;
        },
        names);
}

CLI::Validator non_empty_file_name()
{
    return CLI::Validator([](std::string& value) -> std::string { return value.empty() ? "empty file name" : ""; },
                          "FILE");
}

void add_common(CLI::App& command, CommonOptions& options)
{
    command.add_option("--scene", options.scene, "scene file (.json) or a glTF file (.gltf/.glb)")
        ->check(non_empty_file_name());
    command.add_option_function<std::string>(
        "--shot",
        [&options](const std::string& shot) {
            options.shot = shot;
            options.shotGiven = true;
        },
        "shot name or index");
    command
        .add_option_function<double>(
            "--time", [&options](double t) { options.time = t; },
            "the scene's sequence at this time in seconds: its animation, and its camera and "
            "shot options unless --shot is given")
        ->check(CLI::Range(0.0, 1e5));
    command.add_option("--device", options.device, "use the Vulkan device whose name contains this");
    command
        .add_option_function<std::string>(
            "--shader-dir", [](const std::string& dir) { set_shader_directory_override(dir); },
            "read the GLSL shaders from this folder (before MEDUSA_GLSL_DIR, glsl/ next to the executable, "
            "../share/medusa/glsl)")
        ->check(non_empty_file_name());
    add_technique_options(command, options);
    command.add_flag("--validation", options.validation,
                     "Khronos validation with synchronization validation; any message makes the exit code 3");
}

// Freed memory stays in the process for reuse. lavapipe allocates and frees large blocks every
// frame (vertex and binning data of the passes with many triangles); with glibc's default
// thresholds, which adapt only after a large block has been freed, each frame's blocks came from
// and went back to the system, and their pages were faulted in again every frame. That was the
// "slow mode" of docs/benchmark.md: the shadow map 31 ms against 7.5, the frame 189 against 155
// at one sample, in any process that had not happened to free a large block first (one that
// generated its procedural textures instead of reading them from the cache did). For the
// commands that render many frames; it keeps about 30 MB more resident (a short bench at one
// sample: 391 against 361 MB).
void keep_freed_memory()
{
#ifdef __GLIBC__
    mallopt(M_MMAP_THRESHOLD, 32 << 20);   // blocks below this come from the heap (32 MiB: glibc's most)
    mallopt(M_TRIM_THRESHOLD, 256 << 20);  // and the heap keeps this much free memory
#endif
}

// Vulkan's window-system code prints an error line when XDG_RUNTIME_DIR is unset (as in CI and
// containers); give the process a private one instead.
void ensure_runtime_dir()
{
    if (std::getenv("XDG_RUNTIME_DIR")) return;
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("medusa-runtime-" + std::to_string(getuid()));
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    std::filesystem::permissions(dir, std::filesystem::perms::owner_all, ec);
    if (!ec) setenv("XDG_RUNTIME_DIR", dir.c_str(), 0);
}

struct RenderArgs {
    CommonOptions common;
    uint32_t width = 1280, height = 720;
    std::string out = "frame.png", dumpDir;
    SequenceArgs sequence;
};

void add_sequence_options(CLI::App& render, RenderArgs& args, CLI::Option* out, CLI::Option* dump)
{
    SequenceArgs& s = args.sequence;
    CLI::Option* sequence =
        render.add_option("--sequence", s.dir, "render the scene's sequence into this folder as frame-NNNNN.png")
            ->check(non_empty_file_name())
            ->excludes(out)
            ->excludes(dump)
            ->excludes("--time");
    render.add_option("--fps", s.fps, "--sequence: frames per second (default 24)")
        ->check(CLI::Range(0.01, 1000.0))
        ->needs(sequence);
    render
        .add_option_function<double>(
            "--from", [&s](double t) { s.from = t; }, "--sequence: first time (s)")
        ->check(CLI::Range(0.0, 1e5))
        ->needs(sequence);
    render
        .add_option_function<double>(
            "--to", [&s](double t) { s.to = t; }, "--sequence: end time (s, not included)")
        ->check(CLI::Range(0.0, 1e5))
        ->needs(sequence);
    render.add_option("--video", s.video, "--sequence: also encode the frames into this .mp4 with ffmpeg")
        ->check(extension_validator({".mp4"}))
        ->needs(sequence);
}

CLI::App* add_render_command(CLI::App& cli, RenderArgs& args)
{
    CLI::App* render = cli.add_subcommand("render", "render one frame headless and write it to an image");
    add_common(*render, args.common);
    render->add_option("--width", args.width, "image width")->check(CLI::Range(16u, 8192u));
    render->add_option("--height", args.height, "image height")->check(CLI::Range(16u, 8192u));
    CLI::Option* out = render->add_option("--out", args.out, "output image (.png or .exr)")
                           ->check(extension_validator({".png", ".exr"}));
    CLI::Option* dump = render
                            ->add_option("--dump-passes", args.dumpDir,
                                         "also write every image each pass wrote, as EXR, into this folder")
                            ->check(non_empty_file_name());
    add_sequence_options(*render, args, out, dump);
    return render;
}

struct BenchArgs {
    CommonOptions common;
    uint32_t width = 1280, height = 720;
    int frames = 30, warmup = 3;
    std::string json, sweeps = "all";
    bool sequence = false;
};

CLI::App* add_bench_command(CLI::App& cli, BenchArgs& args)
{
    CLI::App* bench = cli.add_subcommand("bench", "render frames and print per-pass GPU times");
    add_common(*bench, args.common);
    bench->add_option("--width", args.width, "frame width")->check(CLI::Range(16u, 8192u));
    bench->add_option("--height", args.height, "frame height")->check(CLI::Range(16u, 8192u));
    bench->add_option("--frames", args.frames, "measured frames")->check(CLI::Range(1, 100000));
    bench->add_option("--warmup", args.warmup, "frames rendered before measuring")->check(CLI::Range(0, 100000));
    bench->add_option("--json", args.json, "also write the results as JSON to this file")
        ->check(extension_validator({".json"}));
    bench
        ->add_option("--sweeps", args.sweeps,
                     "the option sweeps to run after the main measurement: all, none, or a comma-separated list of " +
                         join_names(bench_sweep_names()) + " (default all)")
        ->check(sweeps_validator());
    bench
        ->add_flag("--sequence", args.sequence,
                   "per shot of the scene's sequence: median frame and skin texture-space times, and what "
                   "skinDetailScale saved against 1 (--frames per shot, default 3)")
        ->excludes("--sweeps")
        ->excludes("--warmup")
        ->excludes("--time");
    return bench;
}

struct DemoArgs {
    CommonOptions common;
    DemoOptions demo;
};

CLI::App* add_demo_command(CLI::App& cli, DemoArgs& args)
{
    CLI::App* demo =
        cli.add_subcommand("demo", "open a window and render the scene interactively (drag: orbit, right drag: pan, "
                                   "wheel: zoom, keys 1-9: shots, N/P: next/previous shot, Space: play/pause the "
                                   "sequence, Left/Right: one frame back/forward, Home: start, C: the sequence's "
                                   "camera, R: reload shaders, Esc or Q: quit)");
    add_common(*demo, args.common);
    demo->add_option("--frames", args.demo.frames, "exit after this many frames (0: run until closed)")
        ->check(CLI::Range(0, 1000000));
    demo->add_option("--screenshot", args.demo.screenshot, "write the last frame to this image (.png) on exit")
        ->check(extension_validator({".png"}));
    demo->add_option("--frames-in-flight", args.demo.framesInFlight,
                     "frames declared and recorded while earlier ones are still on the GPU (default " +
                         std::to_string(kMaxFramesInFlight) + ")")
        ->check(CLI::Range(1u, kMaxFramesInFlight));
    return demo;
}

}  // namespace

int main(int argc, char** argv)
{
    ensure_runtime_dir();
    CLI::App cli{"medusa: the techniques of NVIDIA's 2008 Medusa demo on Vulkan"};
    cli.set_version_flag("--version", std::string("medusa ") + MEDUSA_VERSION + " (" + MEDUSA_REVISION + ")");
    cli.require_subcommand(1);

    RenderArgs renderArgs;
    BenchArgs benchArgs;
    DemoArgs demoArgs;
    CLI::App* render = add_render_command(cli, renderArgs);
    CLI::App* bench = add_bench_command(cli, benchArgs);
    add_demo_command(cli, demoArgs);

    try {
        cli.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return cli.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return cli.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return cli.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "medusa: %s\n", e.what());
        std::fprintf(stderr, "Run 'medusa --help' or 'medusa <command> --help' for usage.\n");
        return kUsage;
    }

    // A single frame gains nothing from it: its pages are faulted in once either way.
    if (!render->parsed() || !renderArgs.sequence.dir.empty()) keep_freed_memory();
    bool validation = false;
    try {
        if (render->parsed()) {
            validation = renderArgs.common.validation;
            if (!renderArgs.sequence.dir.empty())
                return finish(
                    run_render_sequence(renderArgs.common, renderArgs.width, renderArgs.height, renderArgs.sequence),
                    validation);
            return finish(
                run_render(renderArgs.common, renderArgs.width, renderArgs.height, renderArgs.out, renderArgs.dumpDir),
                validation);
        }
        if (bench->parsed()) {
            validation = benchArgs.common.validation;
            if (benchArgs.sequence)
                return finish(run_bench_sequence(benchArgs.common, benchArgs.width, benchArgs.height,
                                                 bench->count("--frames") ? benchArgs.frames : 3, benchArgs.json),
                              validation);
            return finish(run_bench(benchArgs.common, benchArgs.width, benchArgs.height, benchArgs.frames,
                                    benchArgs.warmup, benchArgs.json, benchArgs.sweeps),
                          validation);
        }
        validation = demoArgs.common.validation;
        return finish(run_demo(demoArgs.common, demoArgs.demo), validation);
    } catch (const InputError& e) {
        std::fprintf(stderr, "medusa: %s\n", e.what());
    } catch (const DeviceError& e) {
        std::fprintf(stderr, "medusa: %s\n", e.what());
    } catch (const VulkanError& e) {
        std::fprintf(stderr, "medusa: Vulkan error: %s\n", e.what());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "medusa: error: %s\n", e.what());
    }
    return finish(kError, validation);
}
