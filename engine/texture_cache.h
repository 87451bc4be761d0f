// Procedural textures kept on disk between runs (issue: start-up). The generators are
// deterministic, so a texture is named by its generator, its parameters and the build of the
// generator code: the same key gives the same pixels, and rebuilding the generators (a new
// compile of procedural_textures.cpp) starts a new key; the file of an older build of the same
// texture is removed when the new one is written. The files live in
// shader_cache_directory()/textures; without a cache directory every texture is generated.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "scene.h"

namespace medusa {

// generate_texture(), read from the cache when the same texture was generated before, and
// written to it after it is generated. A missing, short or malformed cache file is generated
// again; a parameter the generator rejects throws whether or not anything is cached.
std::shared_ptr<ImageData> cached_texture(const std::string& generator, const nlohmann::json& params,
                                          const std::string& where);

// The file cached_texture() uses for this texture (empty without a cache directory).
std::filesystem::path texture_cache_file(const std::string& generator, const nlohmann::json& params);

}  // namespace medusa
