// medusa render --sequence: the scene's sequence as numbered frames, and optionally a video made
// from them by the system's ffmpeg.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "app.h"
#include "engine/image_io.h"

extern char** environ;

namespace medusa::app {
namespace {

namespace fs = std::filesystem;

// The ffmpeg on PATH, or empty.
fs::path find_ffmpeg()
{
    const char* path = std::getenv("PATH");
    std::string dirs = path ? path : "/usr/bin:/bin";
    for (size_t start = 0; start <= dirs.size();) {
        const size_t end = std::min(dirs.find(':', start), dirs.size());
        const fs::path candidate = fs::path(dirs.substr(start, end - start)) / "ffmpeg";
        if (end > start && ::access(candidate.c_str(), X_OK) == 0) return candidate;
        start = end + 1;
    }
    return {};
}

std::string frame_name(size_t index)
{
    char name[32];
    std::snprintf(name, sizeof name, "frame-%05zu.png", index);
    return name;
}

void print_progress(size_t done, size_t total, double elapsedS)
{
    const double left = done > 0 ? elapsedS / double(done) * double(total - done) : 0.0;
    const int width = 30, filled = int(width * done / total);
    std::fprintf(stderr, "\rmedusa: [%s%s] %zu/%zu frames (%3d%%), %.0f s left ", std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), done, total, int(100 * done / total), left);
    if (done == total) std::fprintf(stderr, "\n");
    std::fflush(stderr);
}

// Runs ffmpeg on the frames; throws InputError when it fails (the partial video is removed).
void encode_video(const fs::path& ffmpeg, const fs::path& dir, double fps, const fs::path& video)
{
    const std::string rate = std::to_string(fps), pattern = (dir / "frame-%05d.png").string();
    std::vector<std::string> args = {
        ffmpeg.string(), "-loglevel", "error",   "-y",       "-framerate", rate,          "-i",
        pattern,         "-c:v",      "libx264", "-pix_fmt", "yuv420p",    video.string()};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    int status = 0;
    const bool ran = posix_spawn(&pid, ffmpeg.c_str(), nullptr, nullptr, argv.data(), environ) == 0 &&
                     waitpid(pid, &status, 0) == pid;
    if (ran && WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
    std::error_code ec;
    fs::remove(video, ec);
    throw InputError(video.string() + ": ffmpeg failed (" + ffmpeg.string() + " exited with status " +
                     std::to_string(ran && WIFEXITED(status) ? WEXITSTATUS(status) : -1) + "); the frames are in " +
                     dir.string());
}

struct SequenceRange {
    double from = 0.0, to = 0.0, fps = 24.0;
    size_t frames = 0;
};

SequenceRange sequence_range(const Scene& scene, const SequenceArgs& args)
{
    SequenceRange r;
    r.fps = args.fps;
    r.from = args.from.value_or(0.0);
    check_sequence_time(scene, r.from, "--from");
    r.to = args.to.value_or(scene.sequence.duration());
    check_sequence_time(scene, r.to, "--to");
    if (!(r.to > r.from))
        throw InputError(scene.file.string() + ": --to " + std::to_string(r.to) + " must be after --from " +
                         std::to_string(r.from));
    r.frames = std::max<size_t>(1, size_t(std::ceil((r.to - r.from) * r.fps - 1e-9)));
    return r;
}

// Renders every frame; frame i shows t = from + i / fps. On any failure the frames written so
// far (and the folders this run made) are removed.
void write_frames(Headless& headless, const SequenceRange& range, const fs::path& dir)
{
    std::vector<fs::path> written;
    const fs::path made = first_missing(dir);
    const auto start = std::chrono::steady_clock::now();
    try {
        fs::create_directories(dir);
        for (size_t i = 0; i < range.frames; ++i) {
            headless.set_sequence_time(range.from + double(i) / range.fps);
            headless.render();
            const fs::path file = dir / frame_name(i), partial = dir / (".partial-" + frame_name(i));
            write_image(partial, headless.pixels(false));
            fs::rename(partial, file);
            written.push_back(file);
            print_progress(i + 1, range.frames,
                           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        }
    } catch (...) {
        std::error_code ec;
        for (const fs::path& file : written) fs::remove(file, ec);
        remove_made(made);
        throw;
    }
}

}  // namespace

int run_render_sequence(const CommonOptions& common, uint32_t width, uint32_t height, const SequenceArgs& args)
{
    const fs::path ffmpeg = args.video.empty() ? fs::path() : find_ffmpeg();
    if (!args.video.empty() && ffmpeg.empty())
        throw InputError(args.video + ": --video needs ffmpeg, which is not on PATH (Debian: apt-get install ffmpeg)");
    check_folder_can_be_made(args.dir, "--sequence");
    Headless headless(common, width, height);
    const SequenceRange range = sequence_range(headless.scene(), args);
    write_frames(headless, range, args.dir);
    std::printf("medusa: wrote %zu frames (%ux%u, %.6g fps, t = %.6g to %.6g s) to %s\n", range.frames, width, height,
                range.fps, range.from, range.to, args.dir.c_str());
    if (!args.video.empty()) {
        encode_video(ffmpeg, args.dir, range.fps, args.video);
        std::printf("medusa: wrote %s\n", args.video.c_str());
    }
    return kOk;
}

}  // namespace medusa::app
