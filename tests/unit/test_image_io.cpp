// Image reading and writing: round trips, failures that leave nothing behind, sRGB decoding.
#include <doctest/doctest.h>

#include "test_util.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "image_io.h"
#include "png_writer.h"

namespace fs = std::filesystem;
using namespace medusa;
using namespace medusa::test;

namespace {

ImageData gradient(int w, int h, int channels)
{
    ImageData image;
    image.name = "gradient";
    image.width = w;
    image.height = h;
    image.channels = channels;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < channels; ++c) image.pixels.push_back(float(x + y * w + c) / float(w * h + channels));
    return image;
}

}  // namespace

TEST_CASE("png round trip is exact to 8-bit quantization")
{
    TempDir dir("png");
    ImageData image = gradient(7, 5, 3);
    const fs::path file = dir.path / "g.png";
    write_image(file, image);
    REQUIRE(fs::exists(file));
    auto back = load_image(file, false);
    CHECK(back->width == 7);
    CHECK(back->height == 5);
    CHECK(back->channels == 3);
    CHECK_FALSE(back->srgb);
    REQUIRE(back->pixels.size() == image.pixels.size());
    for (size_t i = 0; i < image.pixels.size(); ++i)
        CHECK(std::abs(back->pixels[i] - image.pixels[i]) <= 0.5f / 255.0f + 1e-6f);
    // Only g.png is left: the temporary file was renamed.
    CHECK(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()) == 1);
}

TEST_CASE("png clamps out-of-range values")
{
    TempDir dir("clamp");
    ImageData image = gradient(2, 1, 1);
    image.pixels = {-0.5f, 3.0f};
    write_image(dir.path / "c.png", image);
    auto back = load_image(dir.path / "c.png", false);
    CHECK(back->pixels[0] == 0.0f);
    CHECK(back->pixels[1] == 1.0f);
}

// A frame-sized image of every channel count, written by engine/png_writer.h and read back by
// OpenImageIO's PNG reader: every value is the nearest of the 256 codes (so the Paeth filter and
// the zlib stream decode exactly), not-a-number and infinities are 0, out-of-range values clamp.
TEST_CASE("png writer: every channel count at 1280x720 decodes to the nearest 8-bit code")
{
    TempDir dir("png-writer");
    for (int channels = 1; channels <= 4; ++channels) {
        CAPTURE(channels);
        ImageData image;
        image.name = "noise";
        image.width = 1280;
        image.height = 720;
        image.channels = channels;
        uint32_t state = 12345u;
        for (size_t i = 0; i < size_t(image.width) * image.height * channels; ++i) {
            state = state * 1664525u + 1013904223u;  // noise and steps, against a filter that only fits smooth data
            image.pixels.push_back(i % 97 < 50 ? float(state >> 8) / float(1 << 24) : float(i % 1280) / 1279.0f);
        }
        image.pixels[0] = std::nanf("");
        image.pixels[1] = std::numeric_limits<float>::infinity();
        image.pixels[2] = -0.25f;
        image.pixels[3] = 1.5f;
        const fs::path file = dir.path / ("c" + std::to_string(channels) + ".png");
        write_png(file, image);
        auto back = load_image(file, false);
        REQUIRE(back->width == image.width);
        REQUIRE(back->height == image.height);
        REQUIRE(back->channels == channels);
        size_t wrong = 0;
        for (size_t i = 0; i < image.pixels.size(); ++i) {
            const float v = image.pixels[i];
            const float expected = std::isfinite(v) ? std::round(std::clamp(v, 0.0f, 1.0f) * 255.0f) : 0.0f;
            wrong += std::round(back->pixels[i] * 255.0f) != expected;
        }
        CHECK(wrong == 0);
    }
}

TEST_CASE("png writer: an inconsistent image is an error naming the file, and nothing is written")
{
    TempDir dir("png-bad");
    ImageData five = gradient(2, 2, 5);
    CHECK(contains(message_of([&] { write_png(dir.path / "five.png", five); }),
                   "five.png: cannot write image: inconsistent size or channel count"));
    ImageData empty;
    CHECK_THROWS_AS(write_png(dir.path / "empty.png", empty), InputError);
    CHECK(fs::is_empty(dir.path));
}

TEST_CASE("exr round trip keeps half-float precision and values above 1")
{
    TempDir dir("exr");
    ImageData image = gradient(6, 4, 4);
    for (auto& v : image.pixels) v = v * 40.0f - 3.0f;
    const fs::path file = dir.path / "g.exr";
    write_image(file, image);
    auto back = load_image(file, true);  // float data is never sRGB-decoded
    CHECK_FALSE(back->srgb);
    REQUIRE(back->pixels.size() == image.pixels.size());
    for (size_t i = 0; i < image.pixels.size(); ++i)
        CHECK(std::abs(back->pixels[i] - image.pixels[i]) <= std::abs(image.pixels[i]) * 1e-3f + 1e-3f);
}

TEST_CASE("sRGB decode of 8-bit 128 gives 0.2158")
{
    TempDir dir("srgb");
    ImageData image = gradient(1, 1, 4);
    image.pixels = {128.0f / 255.0f, 0.0f, 1.0f, 128.0f / 255.0f};
    write_image(dir.path / "s.png", image);
    auto back = load_image(dir.path / "s.png", true);
    CHECK(back->srgb);
    CHECK(back->pixels[0] == doctest::Approx(0.2158).epsilon(0.001));
    CHECK(back->pixels[1] == 0.0f);
    CHECK(back->pixels[2] == doctest::Approx(1.0f));
    CHECK(back->pixels[3] == doctest::Approx(128.0 / 255.0));  // alpha stays linear
    auto raw = load_image(dir.path / "s.png", false);
    CHECK(raw->pixels[0] == doctest::Approx(128.0 / 255.0));
}

TEST_CASE("writing into a missing directory throws and leaves no file")
{
    TempDir dir("missing");
    const fs::path file = dir.path / "no-such-dir" / "x.png";
    const std::string msg = message_of([&] { write_image(file, gradient(2, 2, 3)); });
    CHECK(msg.find("x.png") != std::string::npos);
    CHECK_FALSE(fs::exists(dir.path / "no-such-dir"));
    CHECK(fs::is_empty(dir.path));
}

TEST_CASE("unknown extension and bad sizes are errors")
{
    TempDir dir("ext");
    CHECK(message_of([&] { write_image(dir.path / "x.bmpx", gradient(2, 2, 3)); }).find("unknown extension") !=
          std::string::npos);
    ImageData bad = gradient(2, 2, 3);
    bad.pixels.pop_back();
    CHECK_THROWS_AS(write_image(dir.path / "x.png", bad), InputError);
    CHECK(fs::is_empty(dir.path));
}

TEST_CASE("reading a text file or a missing file names the file")
{
    TempDir dir("text");
    const fs::path text = dir.path / "notes.png";
    std::ofstream(text) << "this is not an image\n";
    CHECK(message_of([&] { load_image(text, true); }).find(text.string()) != std::string::npos);
    const fs::path missing = dir.path / "missing.png";
    const std::string msg = message_of([&] { load_image(missing, false); });
    CHECK(msg.find(missing.string()) != std::string::npos);
    CHECK(msg.find("not found") != std::string::npos);
}

TEST_CASE("EXR output is the same bytes each time (no timestamp)")
{
    TempDir dir("exr-determinism");
    write_image(dir.path / "a.exr", gradient(4, 4, 4));
    ::sleep(1);  // OpenImageIO's default timestamp has whole seconds
    write_image(dir.path / "b.exr", gradient(4, 4, 4));
    std::ifstream a(dir.path / "a.exr", std::ios::binary), b(dir.path / "b.exr", std::ios::binary);
    const std::string bytesA{std::istreambuf_iterator<char>(a), {}}, bytesB{std::istreambuf_iterator<char>(b), {}};
    CHECK(!bytesA.empty());
    CHECK(bytesA == bytesB);
}

TEST_CASE("an image over the size limit is refused from its header, naming the file and the size")
{
    TempDir dir("size-limit");
    const fs::path wide = dir.path / "wide.exr";
    write_image(wide, gradient(int(kMaxImageSide) + 1, 1, 1));
    const std::string msg = message_of([&] { load_image(wide, false); });
    CHECK(contains(msg, wide.string() + ": image is 16385x1, larger than the limit of 16384 a side"));
    CHECK(message_of([] { check_image_size("x", 16384, 16384); }) == "(no InputError thrown)");
    CHECK(contains(message_of([] { check_image_size("x", 16384, 16385); }), "x: image is 16384x16385"));
    CHECK(contains(message_of([] { check_image_size("x", 0, 4); }), "x: image has no pixels"));
}
