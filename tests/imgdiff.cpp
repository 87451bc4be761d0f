// Image comparison for the frame tests, with filament's tolerance by default: at most 0.1% of
// pixels may differ by more than 5/255 in any channel.
//   imgdiff A B [--threshold 5] [--fraction 0.001]   exit 0 when within tolerance, 1 otherwise
//   imgdiff --not-blank A                            exit 0 when the image has real content
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "engine/image_io.h"

using namespace medusa;

namespace {

int not_blank(const ImageData& image)
{
    // Not one flat colour: the standard deviation of luminance must be visible (> 2/255), and
    // at least 5% of pixels must differ from the first pixel.
    double sum = 0.0, sum2 = 0.0;
    size_t differ = 0;
    const size_t count = size_t(image.width) * image.height;
    for (size_t i = 0; i < count; ++i) {
        double l = 0.0;
        bool different = false;
        for (int c = 0; c < std::min(3, image.channels); ++c) {
            l += image.pixels[i * image.channels + c] / 3.0;
            different = different || std::fabs(image.pixels[i * image.channels + c] - image.pixels[c]) > 4.0f / 255.0f;
        }
        if (different) ++differ;
        sum += l;
        sum2 += l * l;
    }
    const double mean = sum / count, stddev = std::sqrt(std::max(0.0, sum2 / count - mean * mean));
    std::printf("imgdiff: %s: luminance mean %.3f, stddev %.3f, %.1f%% pixels differ from the first\n",
                image.name.c_str(), mean, stddev, 100.0 * differ / count);
    return stddev > 2.0 / 255.0 && differ > count / 20 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv)
{
    try {
        if (argc == 3 && std::strcmp(argv[1], "--not-blank") == 0) return not_blank(*load_image(argv[2], false));
        if (argc < 3) {
            std::fprintf(stderr, "usage: imgdiff A B [--threshold N] [--fraction F] | imgdiff --not-blank A\n");
            return 2;
        }
        double threshold = 5.0, fraction = 0.001;
        for (int i = 3; i + 1 < argc; i += 2) {
            if (std::strcmp(argv[i], "--threshold") == 0)
                threshold = std::stod(argv[i + 1]);
            else if (std::strcmp(argv[i], "--fraction") == 0)
                fraction = std::stod(argv[i + 1]);
            else {
                std::fprintf(stderr, "imgdiff: unknown option %s\n", argv[i]);
                return 2;
            }
        }
        const auto a = load_image(argv[1], false), b = load_image(argv[2], false);
        if (a->width != b->width || a->height != b->height) {
            std::printf("imgdiff: sizes differ: %dx%d vs %dx%d\n", a->width, a->height, b->width, b->height);
            return 1;
        }
        const int channels = std::min(std::min(a->channels, b->channels), 3);
        size_t off = 0;
        double worst = 0.0;
        const size_t count = size_t(a->width) * a->height;
        for (size_t i = 0; i < count; ++i) {
            double d = 0.0;
            for (int c = 0; c < channels; ++c)
                d = std::max(d, 255.0 * std::fabs(a->pixels[i * a->channels + c] - b->pixels[i * b->channels + c]));
            worst = std::max(worst, d);
            if (d > threshold) ++off;
        }
        const double offFraction = double(off) / count;
        std::printf("imgdiff: %zu of %zu pixels (%.4f%%) differ by more than %.1f/255 (max %.1f); allowed %.4f%%\n",
                    off, count, 100.0 * offFraction, threshold, worst, 100.0 * fraction);
        return offFraction <= fraction ? 0 : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "imgdiff: %s\n", e.what());
        return 2;
    }
}
