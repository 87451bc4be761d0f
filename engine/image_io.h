// Reading and writing images through OpenImageIO, except PNG output (engine/png_writer.h). The
// OpenImageIO code is a module of its own (engine/codec/, medusa_image_codec.so), loaded the first
// time it is needed, or ahead of that on another thread by preload_image_codec(): OpenImageIO
// pulls in some 260 shared libraries, and loading them with the program cost 0.4-0.6 s of every start.
#pragma once

#include <algorithm>
#include <cctype>
#include <cstdint>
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
inline std::string lower_extension(const std::filesystem::path& file)
{
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return std::tolower(ch); });
    return ext;
}

// Throws InputError naming `name` and the size when width x height is empty or over the limits.
inline void check_image_size(const std::string& name, long long width, long long height)
{
    if (width <= 0 || height <= 0) throw InputError(name + ": image has no pixels");
    if (width > kMaxImageSide || height > kMaxImageSide || width * height > kMaxImagePixels)
        throw InputError(name + ": image is " + std::to_string(width) + "x" + std::to_string(height) +
                         ", larger than the limit of " + std::to_string(kMaxImageSide) + " a side and " +
                         std::to_string(kMaxImagePixels) + " pixels");
}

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

// Writes an image; the format comes from the extension (.png: 8-bit, values are already encoded,
// written by engine/png_writer.h without the codec module; .exr: half float). Writes to a temporary file beside `file`
// and renames it, so no half-written file is ever left. Throws InputError on failure.
void write_image(const std::filesystem::path& file, const ImageData& image);

// Starts loading the image codec module on another thread (once), so that it is loaded when the
// first image is read or written. Without it the first use loads it.
void preload_image_codec();

// What the module (engine/codec/image_codec_oiio.cpp) exports, through its one C symbol
// `medusa_image_codec`: load_image(), decode_image() and write_image() as above. The version
// changes with the struct, so a stale module is refused with a message.
constexpr uint32_t kImageCodecVersion = 1;
struct ImageCodec {
    uint32_t version;
    std::shared_ptr<ImageData> (*load)(const std::filesystem::path& file, bool srgb);
    std::shared_ptr<ImageData> (*decode)(const std::string& name, const std::string& format,
                                         const std::vector<unsigned char>& bytes, bool srgb);
    void (*write)(const std::filesystem::path& file, const ImageData& image);
};

}  // namespace medusa
