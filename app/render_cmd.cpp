#include <cstdio>

#include "app.h"
#include "engine/image_io.h"

namespace medusa::app {

int run_render(const CommonOptions& common, uint32_t width, uint32_t height, const std::string& out,
               const std::string& dumpDir)
{
    const std::string ext = std::filesystem::path(out).extension().string();
    if (ext != ".png" && ext != ".exr") throw InputError(out + ": --out must end in .png or .exr");
    if (!dumpDir.empty()) {  // fail before rendering, not after the frame was written
        std::error_code ec;
        std::filesystem::create_directories(dumpDir, ec);
        if (ec || !std::filesystem::is_directory(dumpDir))
            throw InputError(dumpDir + ": --dump-passes folder cannot be created (" + ec.message() + ")");
    }
    Headless headless(common, width, height);
    const Headless::FrameResult frame = headless.render(!dumpDir.empty());
    if (!dumpDir.empty()) headless.graph().write_dumps(dumpDir);
    write_image(out, headless.pixels(ext == ".exr"));  // last: a failed dump leaves no frame behind
    std::printf("medusa: wrote %s (%ux%u, %zu passes, %.1f ms)\n", out.c_str(), width, height, frame.passes.size(),
                frame.wallMs);
    return kOk;
}

}  // namespace medusa::app
