// What the on-disk caches share (compiled shaders in shader.cpp, the driver's pipeline cache,
// procedural textures): a file name from the text that identifies an entry, and a whole-file
// write. A cache is an optimisation, so failing to write one is not an error. The whole-file write
// itself (write_whole_file) also writes the PNG frames (png_writer.h), which do report failure.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace medusa {

// 16 hex digits of the FNV-1a hash of `text`.
std::string cache_key(const std::string& text);

// Writes `size` bytes to a temporary name beside `file`, then renames it over `file`: a reader
// sees the whole file or none. On any failure nothing is left behind and the result says why;
// it is empty on success. Makes no folders.
std::string write_whole_file(const std::filesystem::path& file, const void* data, size_t size);

// write_whole_file() after making the file's folder, failures ignored.
void write_cache_file(const std::filesystem::path& file, const void* data, size_t size);

}  // namespace medusa
