// next_mip(): the CPU mip chain that texture uploads use instead of blits, against the closed
// forms of a linear blit to half size (the 2x2 mean for even sizes, the bilinear sample at each
// texel's centre for odd ones).
#include <doctest/doctest.h>

#include <cmath>
#include <numeric>

#include "resources.h"

using namespace medusa;

namespace {

ImageData image_of(int w, int h, int channels, const std::vector<float>& pixels)
{
    ImageData image;
    image.name = "test";
    image.width = w;
    image.height = h;
    image.channels = channels;
    image.pixels = pixels;
    return image;
}

float at(const ImageData& image, int x, int y, int c = 0)
{
    return image.pixels[(size_t(y) * image.width + x) * image.channels + c];
}

}  // namespace

TEST_CASE("mip chain: an even size halves to the mean of each 2x2 block, every channel")
{
    // 4x2, two channels: the second is the first times -2.
    std::vector<float> pixels;
    for (float v : {1.0f, 2.0f, 10.0f, 20.0f, 3.0f, 4.0f, 30.0f, 40.0f}) pixels.insert(pixels.end(), {v, -2.0f * v});
    const ImageData half = next_mip(image_of(4, 2, 2, pixels));
    REQUIRE(half.width == 2);
    REQUIRE(half.height == 1);
    REQUIRE(half.channels == 2);
    CHECK(at(half, 0, 0) == doctest::Approx(2.5));
    CHECK(at(half, 1, 0) == doctest::Approx(25.0));
    CHECK(at(half, 0, 0, 1) == doctest::Approx(-5.0));
    CHECK(at(half, 1, 0, 1) == doctest::Approx(-50.0));
}

TEST_CASE("mip chain: an odd size takes the bilinear sample at each new texel's centre")
{
    // 5x3 to 2x1: the centres fall at x = 0.75 and 3.25, y = 1 (in texels of the level above).
    std::vector<float> pixels(15);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x) pixels[size_t(y) * 5 + x] = float(x * x) + 10.0f * float(y);
    const ImageData half = next_mip(image_of(5, 3, 1, pixels));
    REQUIRE(half.width == 2);
    REQUIRE(half.height == 1);
    CHECK(at(half, 0, 0) == doctest::Approx(0.25 * 0.0 + 0.75 * 1.0 + 10.0));
    CHECK(at(half, 1, 0) == doctest::Approx(0.75 * 9.0 + 0.25 * 16.0 + 10.0));
}

TEST_CASE("mip chain: a side of one stays one; the chain of a 16x16 image keeps its mean down to 1x1")
{
    const ImageData column = next_mip(image_of(1, 4, 1, {1.0f, 3.0f, 5.0f, 11.0f}));
    REQUIRE(column.width == 1);
    REQUIRE(column.height == 2);
    CHECK(at(column, 0, 0) == doctest::Approx(2.0));
    CHECK(at(column, 0, 1) == doctest::Approx(8.0));

    std::vector<float> pixels(256);
    uint32_t state = 7u;
    for (float& v : pixels) v = float((state = state * 1664525u + 1013904223u) >> 8) / float(1 << 24);
    const double mean = std::accumulate(pixels.begin(), pixels.end(), 0.0) / 256.0;
    ImageData level = image_of(16, 16, 1, pixels);
    for (int side = 8; side >= 1; side /= 2) {
        level = next_mip(level);
        REQUIRE(level.width == side);
        REQUIRE(level.height == side);
        const double levelMean = std::accumulate(level.pixels.begin(), level.pixels.end(), 0.0) / (side * side);
        CHECK(levelMean == doctest::Approx(mean).epsilon(1e-5));
    }
}
