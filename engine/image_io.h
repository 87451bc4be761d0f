// Reading and writing images through OpenImageIO.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "scene.h"

namespace medusa {

// The largest image read: kMaxImageSide a side and kMaxImagePixels in all (2^28, 4 GiB as RGBA
// floats would be more than any texture here needs). Checked from the file's header, before any
// pixel is decoded.
constexpr long long kMaxImageSide = 16384;
constexpr long long kMaxImagePixels = 1LL << 28;

// The file name's extension in lower case (".png" for "F.PNG"): image formats go by it.
std::string lower_extension(const std::filesystem::path& file);

// Throws InputError naming `name` and the size when width x height is empty or over the limits.
void check_image_size(const std::string& name, long long width, long long height);

// Loads an image as linear float pixels. `srgb` decodes 8-bit colour from sRGB.
// Throws InputError naming the file when it is missing or is not an image.
std::shared_ptr<ImageData> load_image(const std::filesystem::path& file, bool srgb);

// The same for an encoded image held in memory (a glTF's embedded image); `format` is the
// OpenImageIO format's file extension ("png", "jpg") and `name` the name errors give.
std::shared_ptr<ImageData> decode_image(const std::string& name, const std::string& format,
                                        const std::vector<unsigned char>& bytes, bool srgb);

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
