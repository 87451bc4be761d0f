// Reading and writing images through OpenImageIO.
#pragma once

#include <filesystem>
#include <memory>

#include "scene.h"

namespace medusa {

// Loads an image as linear float pixels. `srgb` decodes 8-bit colour from sRGB.
// Throws InputError naming the file when it is missing or is not an image.
std::shared_ptr<ImageData> load_image(const std::filesystem::path& file, bool srgb);

// The image upside down (its rows reversed): a texture authored for a bottom-left UV origin, as
// this renderer samples with v = 0 at the top row (glTF's convention). With `normalMap` the
// green channel is negated too: the map's "up" (+Y) pointed towards +v before the flip, and
// must point towards -v (glTF's +Y, the tangent frame's bitangent) after it.
ImageData flipped_vertically(const ImageData& image, bool normalMap);

// Writes an image; the format comes from the extension (.png: 8-bit, values are already encoded;
// .exr: half float). Writes to a temporary file beside `file` and renames it, so no half-written
// file is ever left. Throws InputError on failure.
void write_image(const std::filesystem::path& file, const ImageData& image);

}  // namespace medusa
