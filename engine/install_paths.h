// Where the program finds its data folders (glsl/, scenes/) at run time, so that a build tree, a
// copied build and an installed prefix (bin/medusa, share/medusa/...) all work.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace medusa {

// The running program's file (/proc/self/exe); empty when it cannot be read.
std::filesystem::path executable_path();

// A place a data folder may be, and why it is looked at ("next to the executable", ...).
struct DataDirCandidate {
    std::filesystem::path dir;
    std::string origin;
};

// Where data folder `name` ("glsl", "scenes") may be, in order: `name` next to the executable,
// ../share/medusa/`name` from the executable's folder (an installed layout), and, for a program
// inside the build tree only, the source tree's `name`.
std::vector<DataDirCandidate> data_dir_candidates(const std::string& name);

// The image codec module's file name, and the folders it may be in, in order: next to the
// executable (the build tree), ../lib/medusa from the executable's folder (an installed layout),
// and, for a program inside the build tree only (the tests), the build tree's top folder.
constexpr const char* kImageCodecFile = "medusa_image_codec.so";
std::vector<DataDirCandidate> image_codec_candidates();

// The shader folder given on the command line (--shader-dir); it comes before MEDUSA_GLSL_DIR.
void set_shader_directory_override(const std::filesystem::path& dir);
const std::filesystem::path& shader_directory_override();

// The default scene: scenes/medusa.json in the first data_dir_candidates("scenes") that has it
// (the source tree's path when none has, so that the error names a real place).
std::string default_scene_file();

}  // namespace medusa
