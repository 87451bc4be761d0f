#include "png_writer.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "cache_file.h"

namespace medusa {
namespace {

namespace fs = std::filesystem;

void put_u32(std::vector<uint8_t>& out, uint32_t v)
{
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(uint8_t(v >> shift));
}

// One chunk: length, type, data, and the CRC of type and data.
void put_chunk(std::vector<uint8_t>& out, const char type[4], const uint8_t* data, size_t size)
{
    put_u32(out, static_cast<uint32_t>(size));
    const size_t typeAt = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data, data + size);
    const uLong crc = crc32(0L, out.data() + typeAt, static_cast<uInt>(size + 4));
    put_u32(out, static_cast<uint32_t>(crc));
}

// Rounds half up; v * 255 + 0.5 stays exact enough in float for every v in [0, 1].
uint8_t to_byte(float v)
{
    return std::isfinite(v) ? uint8_t(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f) : 0;
}

uint8_t paeth(int left, int up, int upLeft)
{
    const int p = left + up - upLeft;
    const int dl = std::abs(p - left), du = std::abs(p - up), dul = std::abs(p - upLeft);
    return uint8_t(dl <= du && dl <= dul ? left : du <= dul ? up : upLeft);
}

// The image's rows as PNG scanlines: each a filter byte (4, Paeth) and the filtered bytes.
std::vector<uint8_t> filtered_scanlines(const ImageData& image)
{
    const size_t bpp = size_t(image.channels), row = size_t(image.width) * bpp;
    std::vector<uint8_t> previous(row, 0), current(row);
    std::vector<uint8_t> out;
    out.reserve((row + 1) * size_t(image.height));
    for (int y = 0; y < image.height; ++y) {
        const float* src = image.pixels.data() + size_t(y) * row;
        for (size_t i = 0; i < row; ++i) current[i] = to_byte(src[i]);
        out.push_back(4);
        for (size_t i = 0; i < row; ++i) {
            const int left = i >= bpp ? current[i - bpp] : 0, upLeft = i >= bpp ? previous[i - bpp] : 0;
            out.push_back(uint8_t(current[i] - paeth(left, previous[i], upLeft)));
        }
        std::swap(previous, current);
    }
    return out;
}

std::vector<uint8_t> deflated(const std::vector<uint8_t>& data)
{
    uLongf size = compressBound(static_cast<uLong>(data.size()));
    std::vector<uint8_t> out(size);
    if (compress2(out.data(), &size, data.data(), static_cast<uLong>(data.size()), Z_DEFAULT_COMPRESSION) != Z_OK)
        throw std::runtime_error("zlib compress2 failed");
    out.resize(size);
    return out;
}

}  // namespace

std::vector<uint8_t> encode_png(const ImageData& image)
{
    if (image.width <= 0 || image.height <= 0 || image.channels < 1 || image.channels > 4 ||
        image.pixels.size() != size_t(image.width) * size_t(image.height) * size_t(image.channels))
        throw std::invalid_argument("inconsistent size or channel count");
    static constexpr uint8_t kColourType[5] = {0, 0, 4, 2, 6};  // by channel count
    std::vector<uint8_t> header;
    put_u32(header, static_cast<uint32_t>(image.width));
    put_u32(header, static_cast<uint32_t>(image.height));
    header.insert(header.end(),
                  {8, kColourType[image.channels], 0, 0, 0});  // depth, type, deflate, filter, no interlace

    const std::vector<uint8_t> data = deflated(filtered_scanlines(image));
    std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    put_chunk(png, "IHDR", header.data(), header.size());
    put_chunk(png, "IDAT", data.data(), data.size());
    put_chunk(png, "IEND", nullptr, 0);
    return png;
}

void write_png(const fs::path& file, const ImageData& image)
{
    std::vector<uint8_t> png;
    try {
        png = encode_png(image);
    } catch (const std::exception& e) {
        throw InputError(file.string() + ": cannot write image: " + e.what());
    }
    const std::string why = write_whole_file(file, png.data(), png.size());
    if (!why.empty()) throw InputError(file.string() + ": cannot write image: " + why);
}

}  // namespace medusa
