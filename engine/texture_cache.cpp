#include "texture_cache.h"

#include <cstring>
#include <fstream>
#include <vector>

#include "cache_file.h"
#include "procedural.h"
#include "shader.h"

namespace medusa {

namespace {

constexpr char kMagic[8] = {'M', 'D', 'S', 'T', 'E', 'X', '0', '1'};

struct Header {
    char magic[8];
    int32_t width, height, channels, srgb;
};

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

void write_texture(const std::filesystem::path& file, const ImageData& image)
{
    Header header{};
    std::memcpy(header.magic, kMagic, sizeof kMagic);
    header.width = image.width;
    header.height = image.height;
    header.channels = image.channels;
    header.srgb = image.srgb ? 1 : 0;
    std::vector<char> bytes(sizeof header + image.pixels.size() * sizeof(float));
    std::memcpy(bytes.data(), &header, sizeof header);
    std::memcpy(bytes.data() + sizeof header, image.pixels.data(), image.pixels.size() * sizeof(float));
    write_cache_file(file, bytes.data(), bytes.size());
}

// "<generator>-<parameters' key>-": every build's file for this texture starts so.
std::string texture_stem(const std::string& generator, const nlohmann::json& params)
{
    return generator + "-" + cache_key(generator + "|" + params.dump()) + "-";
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
    return dir / "textures" / (texture_stem(generator, params) + cache_key(procedural_texture_build()) + ".tex");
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
