// Texture uploads (engine/resources.h): every mip level in the image is next_mip() of the level
// above, encoded, on an odd-sized texture whose chain runs down to 1x1; read back level by level.
#include <cmath>
#include <limits>

#include "harness.h"

using namespace medusa;
using namespace medusa::test;

namespace {

ImageData noise(int w, int h)
{
    ImageData image;
    image.name = "noise";
    image.width = w;
    image.height = h;
    image.channels = 4;
    uint32_t state = 99u;
    for (int i = 0; i < w * h * 4; ++i)
        image.pixels.push_back(float((state = state * 1664525u + 1013904223u) >> 8) / float(1 << 24));
    return image;
}

ImageDesc level_desc(const ImageDesc& desc, uint32_t level)
{
    ImageDesc out = desc;
    out.width = std::max(1u, desc.width >> level);
    out.height = std::max(1u, desc.height >> level);
    out.mipLevels = 1;
    return out;
}

// Every mip level of a 2D image, decoded to linear float.
std::vector<ImageData> read_levels(const Image& image)
{
    Context& context = gpu();
    const ImageDesc& desc = image.desc();
    std::vector<std::unique_ptr<Buffer>> buffers;
    for (uint32_t level = 0; level < desc.mipLevels; ++level) {
        const ImageDesc d = level_desc(desc, level);
        buffers.push_back(std::make_unique<Buffer>(context,
                                                   VkDeviceSize(d.width) * d.height * bytes_per_texel(d.format),
                                                   VK_BUFFER_USAGE_TRANSFER_DST_BIT, true));
    }
    context.submit_and_wait([&](VkCommandBuffer cmd) {
        image_barrier(cmd, image.get(), {VK_IMAGE_ASPECT_COLOR_BIT, 0, desc.mipLevels, 0, 1},
                      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                      VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        for (uint32_t level = 0; level < desc.mipLevels; ++level) {
            const ImageDesc d = level_desc(desc, level);
            VkBufferImageCopy copy{};
            copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
            copy.imageExtent = {d.width, d.height, 1};
            vkCmdCopyImageToBuffer(cmd, image.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffers[level]->get(), 1,
                                   &copy);
        }
    });
    std::vector<ImageData> levels;
    for (uint32_t level = 0; level < desc.mipLevels; ++level)
        levels.push_back(decode_texels(buffers[level]->mapped(), level_desc(desc, level), "level"));
    return levels;
}

int srgb_code(float linear)
{
    const double v = std::clamp(double(linear), 0.0, 1.0);
    return int(std::floor(255.0 * (v <= 0.0031308 ? v * 12.92 : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055) + 0.5));
}

}  // namespace

TEST_CASE("texture upload: each mip level of an odd-sized sRGB texture is the CPU chain, down to 1x1")
{
    const ImageData pixels = noise(37, 20);
    const Image texture = upload_texture(gpu(), pixels, VK_FORMAT_R8G8B8A8_SRGB, true);
    REQUIRE(texture.desc().mipLevels == 6);  // 37x20, 18x10, 9x5, 4x2, 2x1, 1x1
    const std::vector<ImageData> levels = read_levels(texture);
    ImageData expected = pixels;
    for (uint32_t level = 0; level < levels.size(); ++level) {
        CAPTURE(level);
        if (level > 0) expected = next_mip(expected);
        REQUIRE(levels[level].width == expected.width);
        REQUIRE(levels[level].height == expected.height);
        int wrong = 0;
        for (size_t i = 0; i < expected.pixels.size(); ++i) {
            const bool alpha = i % 4 == 3;  // stored linearly, as UNORM
            const int want = alpha ? int(std::lround(expected.pixels[i] * 255.0f)) : srgb_code(expected.pixels[i]);
            const int got =
                alpha ? int(std::lround(levels[level].pixels[i] * 255.0f)) : srgb_code(levels[level].pixels[i]);
            wrong += want != got;
        }
        CHECK(wrong == 0);
    }
    EXPECT_NO_VALIDATION();
}

TEST_CASE("texture upload: a half-float texture keeps each level's values to half precision")
{
    const ImageData pixels = noise(16, 16);
    const Image texture = upload_texture(gpu(), pixels, VK_FORMAT_R16G16B16A16_SFLOAT, true);
    const std::vector<ImageData> levels = read_levels(texture);
    REQUIRE(levels.size() == 5);
    ImageData expected = pixels;
    for (uint32_t level = 0; level < levels.size(); ++level) {
        CAPTURE(level);
        if (level > 0) expected = next_mip(expected);
        float largest = 0.0f;
        for (size_t i = 0; i < expected.pixels.size(); ++i)
            largest = std::max(largest, std::abs(levels[level].pixels[i] - expected.pixels[i]));
        CHECK(largest <= 1.0f / 2048.0f);  // half of a half-float step below 1
    }
    EXPECT_NO_VALIDATION();
}

TEST_CASE("texture upload: not-a-number, negative and over-range values encode as 0, 0 and 255")
{
    ImageData pixels;
    pixels.name = "hostile";
    pixels.width = 4;
    pixels.height = 1;
    pixels.channels = 1;
    pixels.pixels = {std::numeric_limits<float>::quiet_NaN(), -1.0f, 2.0f, 0.5f};
    for (VkFormat format : {VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_R8G8B8A8_SRGB}) {
        CAPTURE(format);
        const Image texture = upload_texture(gpu(), pixels, format, false);
        const ImageData back = read_levels(texture)[0];
        const bool srgb = format == VK_FORMAT_R8G8B8A8_SRGB;
        const int expected[4] = {0, 0, 255, srgb ? 188 : 128};  // sRGB of 0.5 is 0.7354, code 188
        for (int x = 0; x < 4; ++x) {
            CAPTURE(x);
            CHECK((srgb ? srgb_code(texel(back, x, 0, 0)) : int(std::lround(texel(back, x, 0, 0) * 255.0f))) ==
                  expected[x]);
        }
    }
    EXPECT_NO_VALIDATION();
}
