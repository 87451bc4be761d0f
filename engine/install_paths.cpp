#include "install_paths.h"

namespace medusa {

namespace fs = std::filesystem;

namespace {

// True when `file` lies inside folder `dir` (both made absolute and normal first).
bool is_inside(const fs::path& file, const fs::path& dir)
{
    std::error_code ec;
    const fs::path f = fs::weakly_canonical(file, ec), d = fs::weakly_canonical(dir, ec);
    if (ec || d.empty()) return false;
    const fs::path rel = f.lexically_relative(d);
    return !rel.empty() && *rel.begin() != "..";
}

fs::path& override_dir()
{
    static fs::path dir;
    return dir;
}

}  // namespace

fs::path executable_path()
{
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path() : exe;
}

namespace {

// The places something the program ships may be: `nextToExe` ("" for the executable's folder
// itself) and `installed` relative to the executable's folder, and `buildTree` for a program
// inside the build tree only (or when the executable's path is unknown).
std::vector<DataDirCandidate> program_candidates(const fs::path& nextToExe, const fs::path& installed,
                                                 const fs::path& buildTree, const std::string& buildTreeName)
{
    const fs::path exe = executable_path();
    if (exe.empty()) return {{buildTree, buildTreeName + " (the executable's path is unknown)"}};
    const fs::path bin = exe.parent_path();
    std::vector<DataDirCandidate> candidates{{nextToExe.empty() ? bin : bin / nextToExe, "next to the executable"},
                                             {(bin / installed).lexically_normal(), "the installed layout"}};
    if (is_inside(exe, MEDUSA_BINARY_DIR)) candidates.push_back({buildTree, buildTreeName});
    return candidates;
}

}  // namespace

std::vector<DataDirCandidate> data_dir_candidates(const std::string& name)
{
    return program_candidates(name, fs::path("..") / "share" / "medusa" / name, fs::path(MEDUSA_SOURCE_DIR) / name,
                              "the source tree");
}

std::vector<DataDirCandidate> image_codec_candidates()
{
    return program_candidates("", fs::path("..") / "lib" / "medusa", fs::path(MEDUSA_BINARY_DIR), "the build tree");
}

void set_shader_directory_override(const fs::path& dir)
{
    override_dir() = dir;
}

const fs::path& shader_directory_override()
{
    return override_dir();
}

std::string default_scene_file()
{
    std::error_code ec;
    for (const DataDirCandidate& c : data_dir_candidates("scenes"))
        if (fs::is_regular_file(c.dir / "medusa.json", ec)) return (c.dir / "medusa.json").string();
    return (fs::path(MEDUSA_SOURCE_DIR) / "scenes" / "medusa.json").string();
}

}  // namespace medusa
