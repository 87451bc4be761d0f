// GLSL -> SPIR-V through the glslang library at run time, with #include "file" resolved against
// the shader directory, and an on-disk SPIR-V cache keyed by a hash of every source involved.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "context.h"
#include "handle.h"
#include "scene.h"

namespace medusa {

// A shader failed to compile; what() is "file:line: error ..." for every error glslang reported.
struct ShaderError : InputError {
    using InputError::InputError;
};

// The directory shaders are read from: --shader-dir (set_shader_directory_override), else
// MEDUSA_GLSL_DIR from the environment, else the first of data_dir_candidates("glsl") that holds
// shared_types.h (install_paths.h). Throws ShaderError naming every place looked at.
std::filesystem::path shader_directory();

// Where compiled shaders are cached: MEDUSA_SHADER_CACHE, else $XDG_CACHE_HOME/medusa/spirv, else
// ~/.cache/medusa/spirv; empty (no cache) without any of them. The pipeline cache lives there too.
std::filesystem::path shader_cache_directory();

// Compiles `name` (a path under the shader directory; the stage comes from .vert/.frag/.comp).
// `defines` are "NAME" or "NAME=VALUE" lines added after #version.
std::vector<uint32_t> compile_glsl(const std::string& name, const std::vector<std::string>& defines = {});

// The uniform and push-constant blocks of a shader as glslang lays them out (every member, used
// or not): what the tests compare with the C++ side of the shared headers.
struct BlockLayout {
    struct Member {
        std::string name;  // "skin.mmPerUnit" for member mmPerUnit of struct member skin
        int offset;
    };
    std::string name;  // the block's name ("SkinPushBlock")
    int size;
    std::vector<Member> members;
};
std::vector<BlockLayout> reflect_blocks(const std::string& name, const std::vector<std::string>& defines = {});

ShaderModuleHandle load_shader(Context& context, const std::string& name, const std::vector<std::string>& defines = {});

}  // namespace medusa
