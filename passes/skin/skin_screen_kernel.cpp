#include "skin_screen_kernel.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "skin_profile.h"

namespace medusa {

namespace {

// The profile along a line through its centre, per channel: sum_i w_i G1(v_i, x).
glm::dvec3 line_profile(double x)
{
    glm::dvec3 sum(0.0);
    for (int i = 0; i < SKIN_GAUSSIANS; ++i) {
        const double v = kSkinVariances[i];
        sum += glm::dvec3(kSkinWeights[i]) * (std::exp(-x * x / (2.0 * v)) / std::sqrt(2.0 * M_PI * v));
    }
    return sum;
}

std::vector<double> tap_offsets(int taps)
{
    const double range = 3.0 * std::sqrt(double(kSkinVariances[SKIN_GAUSSIANS - 1]));
    const int half = taps / 2;
    std::vector<double> offsets;
    for (int k = -half; k <= half; ++k) {
        const double t = double(k) / half;
        offsets.push_back(range * t * std::abs(t));
    }
    return offsets;
}

}  // namespace

glm::dvec3 profile_line_variance()
{
    glm::dvec3 v(0.0);
    for (int i = 0; i < SKIN_GAUSSIANS; ++i) v += glm::dvec3(kSkinWeights[i]) * double(kSkinVariances[i]);
    return v;
}

glm::dvec3 kernel_line_variance(const std::vector<ScreenKernelTap>& kernel)
{
    glm::dvec3 v(0.0);
    for (const ScreenKernelTap& tap : kernel) v += glm::dvec3(tap.weight) * double(tap.offsetMm) * double(tap.offsetMm);
    return v;
}

std::vector<ScreenKernelTap> screen_kernel(int taps)
{
    if (taps < 3 || taps % 2 == 0)
        throw std::invalid_argument("screen_kernel: taps must be odd and >= 3, got " + std::to_string(taps));
    const std::vector<double> x = tap_offsets(taps);
    const int centre = taps / 2;
    std::vector<glm::dvec3> w(x.size());
    glm::dvec3 sum(0.0);
    for (size_t k = 0; k < x.size(); ++k) {
        const double lo = k == 0 ? x[0] : 0.5 * (x[k - 1] + x[k]);
        const double hi = k + 1 == x.size() ? x[k] : 0.5 * (x[k] + x[k + 1]);
        w[k] = line_profile(x[k]) * (hi - lo);
        sum += w[k];
    }
    glm::dvec3 variance(0.0);
    for (size_t k = 0; k < x.size(); ++k) {
        w[k] /= sum;
        variance += w[k] * x[k] * x[k];
    }
    // Off-centre taps scaled by target / variance, the centre the rest: variance exact, sum 1.
    const glm::dvec3 scale = profile_line_variance() / variance;
    glm::dvec3 offCentre(0.0);
    for (size_t k = 0; k < x.size(); ++k)
        if (int(k) != centre) offCentre += (w[k] *= scale);
    w[centre] = 1.0 - offCentre;
    std::vector<ScreenKernelTap> kernel;
    for (size_t k = 0; k < x.size(); ++k) kernel.push_back({float(x[k]), glm::vec3(w[k])});
    return kernel;
}

}  // namespace medusa
