// The screen-space skin kernel (passes/skin/skin_screen_kernel.h) against the profile it samples.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "passes/skin/skin_profile.h"
#include "passes/skin/skin_screen_kernel.h"

using namespace medusa;

namespace {

// The profile's share within [-x, x] along a line, per channel: sum_i w_i erf(x / sqrt(2 v_i)).
glm::dvec3 profile_share_within(double x)
{
    glm::dvec3 share(0.0);
    for (int i = 0; i < SKIN_GAUSSIANS; ++i)
        share += glm::dvec3(kSkinWeights[i]) * std::erf(x / std::sqrt(2.0 * kSkinVariances[i]));
    return share;
}

}  // namespace

TEST_CASE("screen kernel: each channel's variance is the profile's, its weights sum to 1 and none is negative")
{
    const glm::dvec3 target = profile_line_variance();
    CHECK(target.r == doctest::Approx(1.3827).epsilon(1e-3));  // red sum_i w_i v_i, mm^2
    for (int taps : kScreenKernelTapChoices) {
        INFO(taps << " taps");
        const std::vector<ScreenKernelTap> kernel = screen_kernel(taps);
        REQUIRE(kernel.size() == size_t(taps));
        glm::dvec3 sum(0.0);
        for (size_t k = 0; k < kernel.size(); ++k) {
            sum += glm::dvec3(kernel[k].weight);
            CHECK(glm::all(glm::greaterThanEqual(kernel[k].weight, glm::vec3(0.0f))));
            const ScreenKernelTap& mirror = kernel[kernel.size() - 1 - k];
            CHECK(mirror.offsetMm == doctest::Approx(-kernel[k].offsetMm));
            CHECK(glm::all(glm::equal(mirror.weight, kernel[k].weight)));
        }
        for (int c = 0; c < 3; ++c) {
            CHECK(sum[c] == doctest::Approx(1.0).epsilon(1e-5));
            const double variance = kernel_line_variance(kernel)[c];
            MESSAGE(taps << " taps, channel " << std::string(1, "RGB"[c]) << ": variance " << variance
                         << " mm^2, profile " << target[c]);
            CHECK(std::abs(variance / target[c] - 1.0) < 0.03);
        }
    }
    CHECK_THROWS(screen_kernel(4));
}

TEST_CASE("screen kernel: its weight within each offset follows the profile's share within it")
{
    for (int taps : kScreenKernelTapChoices) {
        const std::vector<ScreenKernelTap> kernel = screen_kernel(taps);
        const int centre = taps / 2;
        double worst = 0.0;
        // Within [-x, x], x halfway to the next tap: the taps from -k to k against the profile.
        for (int k = 1; k < centre; ++k) {
            const double x = 0.5 * (kernel[centre + k].offsetMm + kernel[centre + k + 1].offsetMm);
            glm::dvec3 within(0.0);
            for (int j = -k; j <= k; ++j) within += glm::dvec3(kernel[centre + j].weight);
            const glm::dvec3 error = glm::abs(within - profile_share_within(x));
            worst = std::max({worst, error.r, error.g, error.b});
        }
        MESSAGE(taps << " taps: largest difference of the kernel's share within an offset from the profile's: "
                     << worst);
        CHECK(worst < 0.05);
    }
}
