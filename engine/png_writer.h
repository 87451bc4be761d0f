// An 8-bit PNG writer on zlib alone. A frame written as PNG (render, sequence, screenshots) no
// longer needs the image codec module: loading OpenImageIO's libraries took a core for 0.3-0.7 s
// of a headless render's start-up, for the one image it writes (docs/benchmark.md, "Start-up").
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "scene.h"

namespace medusa {

// The PNG file's bytes: 1-4 channels (grey, grey + alpha, RGB, RGBA) of 8 bits each, values
// already encoded, clamped to [0, 1] and rounded; not-a-number and infinities are written as 0.
// Every row is Paeth-filtered. Throws std::invalid_argument for an inconsistent image.
std::vector<uint8_t> encode_png(const ImageData& image);

// Writes encode_png(image) to a temporary file beside `file` and renames it over `file`, so no
// half-written file is ever left. Throws InputError naming the file on failure.
void write_png(const std::filesystem::path& file, const ImageData& image);

}  // namespace medusa
