// The image functions of image_io.h: the codec module's loading, and the vertical flip.
#include "image_io.h"

#include <dlfcn.h>

#include <future>
#include <mutex>
#include <stdexcept>

#include "install_paths.h"
#include "png_writer.h"

namespace medusa {

namespace fs = std::filesystem;

namespace {

// Opens the first candidate module that exists; a module that exists but does not load (or is
// of another version) is an error naming it, and no module anywhere is one naming every place.
const ImageCodec* load_codec()
{
    std::string looked;
    std::error_code ec;
    for (const DataDirCandidate& c : image_codec_candidates()) {
        const fs::path file = c.dir / kImageCodecFile;
        looked += "\n  " + file.string() + " (" + c.origin + ")";
        if (!fs::is_regular_file(file, ec)) continue;
        void* module = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!module) throw std::runtime_error(file.string() + ": cannot load the image codec module: " + dlerror());
        using Entry = const ImageCodec* (*)();
        const auto entry = reinterpret_cast<Entry>(dlsym(module, "medusa_image_codec"));
        const ImageCodec* codec = entry ? entry() : nullptr;
        if (!codec || codec->version != kImageCodecVersion)
            throw std::runtime_error(file.string() + ": not an image codec module of this build (version " +
                                     std::to_string(codec ? codec->version : 0u) + ", expected " +
                                     std::to_string(kImageCodecVersion) + ")");
        return codec;  // never unloaded: OpenImageIO's libraries stay for the process
    }
    throw std::runtime_error("no image codec module (" + std::string(kImageCodecFile) + ") found; looked in:" + looked);
}

std::shared_future<const ImageCodec*> codec_loading()
{
    static std::mutex mutex;
    static std::shared_future<const ImageCodec*> loading;
    const std::lock_guard<std::mutex> lock(mutex);
    if (!loading.valid()) loading = std::async(std::launch::async, load_codec).share();
    return loading;
}

const ImageCodec& codec()
{
    return *codec_loading().get();  // a loading error is thrown here, by every use
}

}  // namespace

void preload_image_codec()
{
    codec_loading();
}

std::shared_ptr<ImageData> load_image(const fs::path& file, bool srgb)
{
    return codec().load(file, srgb);
}

std::shared_ptr<ImageData> decode_image(const std::string& name, const std::string& format,
                                        const std::vector<unsigned char>& bytes, bool srgb)
{
    return codec().decode(name, format, bytes, srgb);
}

void write_image(const fs::path& file, const ImageData& image)
{
    if (lower_extension(file) == ".png") return write_png(file, image);
    codec().write(file, image);
}

ImageData flipped_vertically(const ImageData& image, bool normalMap)
{
    ImageData out = image;
    const size_t row = size_t(image.width) * size_t(image.channels);
    for (int y = 0; y < image.height; ++y)
        std::copy_n(image.pixels.begin() + long(size_t(image.height - 1 - y) * row), row,
                    out.pixels.begin() + long(size_t(y) * row));
    if (normalMap && image.channels >= 2)
        for (size_t i = 1; i < out.pixels.size(); i += size_t(image.channels)) out.pixels[i] = 1.0f - out.pixels[i];
    out.name = image.name + (normalMap ? " (flipped, green negated)" : " (flipped)");
    return out;
}

}  // namespace medusa
