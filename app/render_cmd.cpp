#include <cstdio>

#include "app.h"
#include "engine/image_io.h"

namespace medusa::app {
namespace {

namespace fs = std::filesystem;

// The folder the output image goes into exists (write_image makes no folders) and the name is
// not a folder itself.
void check_output_folder(const fs::path& out)
{
    const fs::path folder = out.parent_path().empty() ? fs::path(".") : out.parent_path();
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
        throw InputError(out.string() + ": --out folder '" + folder.string() + "' does not exist");
    if (fs::is_directory(out, ec)) throw InputError(out.string() + ": --out names a folder, not an image file");
}

}  // namespace

fs::path first_missing(const fs::path& path)
{
    std::error_code ec;
    fs::path missing;
    for (fs::path p = path; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
        missing = p;
        if (p == p.parent_path()) break;
    }
    return missing;
}

void check_folder_can_be_made(const fs::path& dir, const std::string& option)
{
    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
        throw InputError(dir.string() + ": " + option + " is not a folder");
    const fs::path missing = first_missing(dir);
    const fs::path above = missing.empty() ? dir : missing.parent_path();
    if (!above.empty() && !fs::is_directory(above, ec))
        throw InputError(dir.string() + ": " + option + " folder cannot be made ('" + above.string() +
                         "' is not a folder)");
}

void remove_made(const fs::path& made)
{
    std::error_code ec;
    if (!made.empty()) fs::remove_all(made, ec);
}

int run_render(const CommonOptions& common, uint32_t width, uint32_t height, const std::string& out,
               const std::string& dumpDir)
{
    const std::string ext = lower_extension(out);
    if (ext != ".png" && ext != ".exr") throw InputError(out + ": --out must end in .png or .exr");
    check_output_folder(out);  // fail before rendering, not after the dumps were written
    if (!dumpDir.empty()) check_folder_can_be_made(dumpDir, "--dump-passes");
    // EXR images (the frame or the pass dumps) need the image codec module: it loads on another
    // thread while the device and pipelines are made. PNG needs no module (engine/png_writer.h).
    const bool writesExr = ext == ".exr" || !dumpDir.empty();
    Headless headless(common, width, height, writesExr);
    const Headless::FrameResult frame = headless.render(!dumpDir.empty());
    const fs::path madeDumps = dumpDir.empty() ? fs::path() : first_missing(dumpDir);
    try {
        if (!dumpDir.empty()) headless.graph().write_dumps(dumpDir);
        write_image(out, headless.pixels(ext == ".exr"));  // last: a failed dump leaves no frame behind
    } catch (...) {
        remove_made(madeDumps);  // a failed run leaves no dump folder it made
        throw;
    }
    std::printf("medusa: wrote %s (%ux%u, %zu passes, %.1f ms)\n", out.c_str(), width, height, frame.passes.size(),
                frame.wallMs);
    return kOk;
}

}  // namespace medusa::app
