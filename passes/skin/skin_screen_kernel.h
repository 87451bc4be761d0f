// The screen-space skin kernel (docs/skin.md, "Screen-space diffusion"): the profile's
// sum-of-Gaussians cut along a line, sampled at `taps` offsets in millimetres, with RGB weights
// per tap. Applied along x and then y on screen (Jimenez et al., "Separable Subsurface
// Scattering", 2015), scaled per pixel so that offsets are millimetres on the surface.
#pragma once

#include <vector>

#include <glm/glm.hpp>

namespace medusa {

// The sample counts the screen method offers, and the one it uses unless told.
inline constexpr int kScreenKernelTapChoices[] = {11, 17, 25};
inline constexpr int kScreenKernelDefaultTaps = 17;

struct ScreenKernelTap {
    float offsetMm;    // along the line, on the surface
    glm::vec3 weight;  // per channel; each channel sums to 1 over the taps
};

// `taps` (odd, >= 3) offsets spread over +-3 sigma of the profile's widest Gaussian, denser near
// the centre (offset = range t |t|, t evenly spaced in [-1, 1]); each tap weighs the 1D profile
// over the interval it stands for. Then, per channel, the taps off the centre are scaled and the
// centre takes the rest so that each channel's variance is the profile's, sum_i w_i v_i, exactly:
// the narrow Gaussians fall between the taps and would otherwise be lost.
std::vector<ScreenKernelTap> screen_kernel(int taps);

// Per channel: the profile's variance along a line, sum_i w_i v_i (mm^2) ...
glm::dvec3 profile_line_variance();
// ... and the kernel's, sum_k weight_k offset_k^2.
glm::dvec3 kernel_line_variance(const std::vector<ScreenKernelTap>& kernel);

}  // namespace medusa
