#include "texture_cache.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>

#include "procedural.h"
#include "shader.h"

namespace medusa {

namespace {

constexpr char kMagic[8] = {'M', 'D', 'S', 'T', 'E', 'X', '0', '1'};

struct Header {
    char magic[8];
    int32_t width, height, channels, srgb;
};

uint64_t fnv1a(const std::string& text)
{
    uint64_t h = 1469598103934665603ull;
    for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
    return h;
}

std::shared_ptr<ImageData> read_texture(const std::filesystem::path& file, const std::string& name)
{
    std::ifstream in(file, std::ios::binary);
    Header header{};
    if (!in || !in.read(reinterpret_cast<char*>(&header), sizeof header)) return nullptr;
    if (std::memcmp(header.magic, kMagic, sizeof kMagic) != 0 || header.width <= 0 || header.height <= 0 ||
        header.width > 8192 || header.height > 8192 || header.channels < 1 || header.channels > 4)
        return nullptr;
    auto image = std::make_shared<ImageData>();
    image->name = name;
    image->width = header.width;
    image->height = header.height;
    image->channels = header.channels;
    image->srgb = header.srgb != 0;
    image->pixels.resize(size_t(header.width) * size_t(header.height) * size_t(header.channels));
    const auto bytes = static_cast<std::streamsize>(image->pixels.size() * sizeof(float));
    if (!in.read(reinterpret_cast<char*>(image->pixels.data()), bytes) || in.peek() != EOF) return nullptr;
    return image;
}

// Write then rename: a reader sees the whole file or none. A cache that cannot be written is
// not an error.
void write_texture(const std::filesystem::path& file, const ImageData& image)
{
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
    if (ec) return;
    const std::filesystem::path temp = file.string() + ".tmp" + std::to_string(std::random_device{}());
    {
        std::ofstream out(temp, std::ios::binary);
        Header header{};
        std::memcpy(header.magic, kMagic, sizeof kMagic);
        header.width = image.width;
        header.height = image.height;
        header.channels = image.channels;
        header.srgb = image.srgb ? 1 : 0;
        out.write(reinterpret_cast<const char*>(&header), sizeof header);
        out.write(reinterpret_cast<const char*>(image.pixels.data()),
                  static_cast<std::streamsize>(image.pixels.size() * sizeof(float)));
        if (!out) {
            out.close();
            std::filesystem::remove(temp, ec);
            return;
        }
    }
    std::filesystem::rename(temp, file, ec);
    if (ec) std::filesystem::remove(temp, ec);
}

std::string hex_key(const std::string& text)
{
    char key[17];
    std::snprintf(key, sizeof key, "%016llx", static_cast<unsigned long long>(fnv1a(text)));
    return key;
}

// "<generator>-<parameters' key>-": every build's file for this texture starts so.
std::string texture_stem(const std::string& generator, const nlohmann::json& params)
{
    return generator + "-" + hex_key(generator + "|" + params.dump()) + "-";
}

// The files of this texture from other builds of the generators: one file per texture is kept.
void remove_other_builds(const std::filesystem::path& file, const std::string& stem)
{
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(file.parent_path(), ec)) {
        const std::string name = entry.path().filename().string();
        if (entry.path() != file && name.rfind(stem, 0) == 0 && entry.path().extension() == ".tex")
            std::filesystem::remove(entry.path(), ec);
    }
}

}  // namespace

std::filesystem::path texture_cache_file(const std::string& generator, const nlohmann::json& params)
{
    const std::filesystem::path dir = shader_cache_directory();
    if (dir.empty()) return {};
    return dir / "textures" / (texture_stem(generator, params) + hex_key(procedural_texture_build()) + ".tex");
}

std::shared_ptr<ImageData> cached_texture(const std::string& generator, const nlohmann::json& params,
                                          const std::string& where)
{
    const std::filesystem::path file = texture_cache_file(generator, params);
    if (!file.empty())
        if (std::shared_ptr<ImageData> image = read_texture(file, generator)) return image;
    std::shared_ptr<ImageData> image = generate_texture(generator, params, where);
    if (!file.empty()) {
        write_texture(file, *image);
        remove_other_builds(file, texture_stem(generator, params));
    }
    return image;
}

}  // namespace medusa
