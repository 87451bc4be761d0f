// The image codec module: image files through OpenImageIO, linear float pixels in, PNG (8-bit)
// or EXR (half) out. It is built as a module of its own (medusa_image_codec.so) that the program
// loads when it first needs it (engine/image_io.cpp), because OpenImageIO pulls in some 260
// shared libraries whose loading took 0.4-0.6 s of every start of the program.
// Only header code of the engine is used here (ImageData, InputError, the size check).
#include "engine/image_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <string>
#include <system_error>

#include <unistd.h>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

namespace medusa {
namespace {

namespace fs = std::filesystem;

float srgb_to_linear(float c)
{
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

// Removes `tmp` (if it was created) and throws.
[[noreturn]] void fail_write(const fs::path& file, const fs::path& tmp, const std::string& why)
{
    std::error_code ec;
    fs::remove(tmp, ec);
    throw InputError(file.string() + ": cannot write image: " + why);
}

// A decoder's messages (one a line) joined into one line.
std::string one_line(std::string text)
{
    while (!text.empty() && text.back() == '\n') text.pop_back();
    for (size_t at = text.find('\n'); at != std::string::npos; at = text.find('\n', at)) text.replace(at, 1, "; ");
    return text;
}

// Reads the pixels of an opened image as floats, after checking its header's size; `name` is
// the file named in errors. OpenImageIO reports a decoder's complaints through has_error() even
// when read_image() returns true (a truncated JPEG, for one), so both are checked.
std::shared_ptr<ImageData> read_opened_image(OIIO::ImageInput& in, const std::string& name, bool srgb)
{
    const OIIO::ImageSpec spec = in.spec();
    check_image_size(name, spec.width, spec.height);
    if (spec.nchannels <= 0 || spec.depth > 1) throw InputError(name + ": image has no pixels or is a volume");
    auto image = std::make_shared<ImageData>();
    image->name = name;
    image->width = spec.width;
    image->height = spec.height;
    image->channels = std::min(spec.nchannels, 4);
    image->pixels.resize(size_t(spec.width) * size_t(spec.height) * size_t(image->channels));
    const bool read = in.read_image(0, 0, 0, image->channels, OIIO::TypeDesc::FLOAT, image->pixels.data());
    if (!read || in.has_error()) {
        const std::string why = one_line(in.geterror());
        throw InputError(name + ": cannot read image pixels (" + (why.empty() ? "decoder failed" : why) + ")");
    }
    in.close();

    // Only integer files carry sRGB-encoded values; float files (EXR, HDR) are linear already.
    const bool integer =
        spec.format.basetype == OIIO::TypeDesc::UINT8 || spec.format.basetype == OIIO::TypeDesc::UINT16;
    if (srgb && integer) {
        const int colourChannels = std::min(image->channels, 3);  // alpha stays linear
        for (size_t i = 0; i < image->pixels.size(); ++i) {
            if (int(i % size_t(image->channels)) < colourChannels) {
                image->pixels[i] = srgb_to_linear(image->pixels[i]);
            }
        }
        image->srgb = true;
    }
    return image;
}

OIIO::ImageSpec read_config()
{
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);  // keep straight alpha as stored, no premultiplying
    return config;
}

}  // namespace

namespace {

std::shared_ptr<ImageData> load_file(const fs::path& file, bool srgb)
{
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) {
        throw InputError(file.string() + ": image file not found");
    }
    const OIIO::ImageSpec config = read_config();
    auto in = OIIO::ImageInput::open(file.string(), &config);
    if (!in) {
        throw InputError(file.string() + ": not a readable image (" + one_line(OIIO::geterror()) + ")");
    }
    return read_opened_image(*in, file.string(), srgb);
}

std::shared_ptr<ImageData> decode_bytes(const std::string& name, const std::string& format,
                                        const std::vector<unsigned char>& bytes, bool srgb)
{
    OIIO::Filesystem::IOMemReader memory(bytes.data(), bytes.size());
    OIIO::ImageSpec config = read_config();
    void* proxy = &memory;  // OpenImageIO 2.4 reads through the proxy only when the config names it
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    auto in = OIIO::ImageInput::open("embedded." + format, &config, &memory);
    if (!in) {
        throw InputError(name + ": not a readable image (" + one_line(OIIO::geterror()) + ")");
    }
    return read_opened_image(*in, name, srgb);
}

// Writes an EXR (half float); PNG is written without this module (engine/png_writer.h).
void write_file(const fs::path& file, const ImageData& image)
{
    const std::string ext = lower_extension(file);
    if (ext != ".exr") {
        throw InputError(file.string() + ": cannot write image: unknown extension '" + ext +
                         "' (expected .png or .exr)");
    }
    if (image.width <= 0 || image.height <= 0 || image.channels < 1 || image.channels > 4 ||
        image.pixels.size() != size_t(image.width) * size_t(image.height) * size_t(image.channels)) {
        throw InputError(file.string() + ": cannot write image: inconsistent size or channel count");
    }

    // Same directory, same extension (OpenImageIO picks the format by it), unique per process.
    std::string tmpName(1, '.');  // appended piecewise: GCC 12's -Wrestrict misfires on "." + string
    tmpName += file.stem().string();
    tmpName += ".tmp";
    tmpName += std::to_string(::getpid());
    tmpName += ext;
    const fs::path tmp = file.parent_path() / tmpName;

    auto out = OIIO::ImageOutput::create(tmp.string());
    if (!out) fail_write(file, tmp, OIIO::geterror());
    OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::HALF);
    spec.attribute("oiio:UnassociatedAlpha", 1);  // our alpha is straight, not premultiplied
    // OpenImageIO stamps an EXR with the time it was written (capDate) unless DateTime is given:
    // an empty one keeps the same frame the same bytes.
    spec.attribute("DateTime", "");
    if (!out->open(tmp.string(), spec)) fail_write(file, tmp, out->geterror());
    if (!out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data())) {
        std::string why = out->geterror();
        out->close();
        fail_write(file, tmp, why);
    }
    if (!out->close()) fail_write(file, tmp, out->geterror());
    out.reset();

    std::error_code ec;
    fs::rename(tmp, file, ec);
    if (ec) fail_write(file, tmp, "rename from " + tmp.string() + " failed: " + ec.message());
}

}  // namespace

}  // namespace medusa

extern "C" const medusa::ImageCodec* medusa_image_codec()
{
    static const medusa::ImageCodec codec{medusa::kImageCodecVersion, medusa::load_file, medusa::decode_bytes,
                                          medusa::write_file};
    return &codec;
}
