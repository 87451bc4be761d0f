#include "skin_profile.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "passes/bump/bump_sets.h"

namespace medusa {

float skin_step_variance(int step)
{
    return step == 0 ? kSkinVariances[0] : kSkinVariances[step] - kSkinVariances[step - 1];
}

float kernel_variance(const std::array<float, 4>& w)
{
    float sum = w[0], moment = 0.0f;
    for (int k = 1; k < 4; ++k) {
        sum += 2.0f * w[k];
        moment += 2.0f * w[k] * float(k * k);
    }
    return moment / sum;
}

double blur_realized_variance(const BlurKernel& kernel, double spacing)
{
    const std::array<float, 4>& w = kernel.weights;
    const double sum = w[0] + 2.0 * (w[1] + w[2] + w[3]);
    double variance = 0.0;
    for (int k = 1; k <= 3; ++k) {
        const double position = k * spacing, f = position - std::floor(position);
        variance += 2.0 * w[k] * (position * position + f * (1.0 - f));
    }
    return variance / sum;
}

double blur_tap_spacing(const BlurKernel& kernel, double sigma)
{
    const double taps = kernel_variance(kernel.weights);
    double s = sigma / std::sqrt(taps);
    for (int i = 0; i < 4; ++i) {
        const double filtering = blur_realized_variance(kernel, s) - taps * s * s;
        s = std::sqrt(std::max(sigma * sigma - filtering, 0.0) / taps);
    }
    return s;
}

std::vector<float> blur_spacing_table(const BlurKernel& kernel)
{
    std::vector<float> table(SKIN_BLUR_SPACING_ENTRIES);
    for (int i = 0; i < SKIN_BLUR_SPACING_ENTRIES; ++i)
        table[i] = float(blur_tap_spacing(kernel, 1.0 + double(i) / SKIN_BLUR_SPACING_STEPS));
    return table;
}

double blur_table_spacing(const BlurKernel& kernel, const std::vector<float>& table, double sigma)
{
    const double x = std::max(0.0, (sigma - 1.0) * SKIN_BLUR_SPACING_STEPS);
    const int last = SKIN_BLUR_SPACING_ENTRIES - 1;
    if (x >= last) {
        const std::array<float, 4>& w = kernel.weights;
        const double meanFiltering = 2.0 * (w[1] + w[2] + w[3]) / 6.0 / (w[0] + 2.0 * (w[1] + w[2] + w[3]));
        return std::sqrt(std::max(sigma * sigma - meanFiltering, 0.0) / kernel_variance(kernel.weights));
    }
    const int i = int(x);
    return table[i] + (table[i + 1] - table[i]) * (x - i);
}

BlurKernel blur_kernel(KernelKind kind)
{
    BlurKernel kernel;
    if (kind == KernelKind::Reference7Tap) {
        kernel.weights = {0.383f, 0.242f, 0.061f, 0.006f};
    } else {
        float sum = 0.0f;
        for (int k = 0; k < 4; ++k) {
            kernel.weights[k] = std::exp(-0.5f * float(k * k));
            sum += k == 0 ? kernel.weights[k] : 2.0f * kernel.weights[k];
        }
        for (float& w : kernel.weights) w /= sum;
    }
    kernel.spacingScale = 1.0f / std::sqrt(kernel_variance(kernel.weights));
    return kernel;
}

namespace {

double schlick(double cosTheta, double f0)
{
    const double x = 1.0 - std::clamp(cosTheta, 0.0, 1.0), x2 = x * x, e = x2 * x2 * x;
    return e + f0 * (1.0 - e);
}

double lut_roughness(int row, int rows)
{
    return kLutMinRoughness + (1.0 - kLutMinRoughness) * double(row) / double(rows - 1);
}

}  // namespace

SkinParams read_skin_params(const ParamReader& reader)
{
    SkinParams p;
    p.mmPerUnit = reader.number("mmPerUnit", p.mmPerUnit, Range{0.0, 1e9, true});
    p.mixRatio = reader.number("mixRatio", p.mixRatio, Range{0.0, 1.0});
    p.roughness = reader.number("roughness", p.roughness, Range{kLutMinRoughness, 1.0});
    p.rhoS = reader.number("rhoS", p.rhoS, Range{0.0, 1.0});
    p.translucency = reader.number("translucency", p.translucency, Range{0.0, 1.0});
    read_bump_params(reader, kSkinDefaultBumpHeight);
    reader.reject_unknown();
    return p;
}

double beckmann(double cosH, double m)
{
    if (cosH <= 1e-6) return 0.0;
    const double c2 = cosH * cosH, tan2 = (1.0 - c2) / c2;
    return std::exp(-tan2 / (m * m)) / (m * m * c2 * c2);
}

namespace {

// The quadrature's angles, with their sines and cosines computed once (rhod_table() evaluates
// skin_rhod() a thousand times; the trigonometry was most of the start-up's CPU time).
constexpr int kRhodTheta = 256, kRhodPhi = 64;  // phi over [0, pi], doubled by symmetry

struct RhodAngles {
    std::array<double, kRhodTheta> sinTheta, cosTheta;
    std::array<double, kRhodPhi> cosPhi;  // V has no y, so H's sin(phi) never enters V.H
};

const RhodAngles& rhod_angles()
{
    static const RhodAngles angles = [] {
        RhodAngles a;
        for (int t = 0; t < kRhodTheta; ++t) {
            const double theta = (t + 0.5) * 0.5 * M_PI / kRhodTheta;
            a.sinTheta[t] = std::sin(theta);
            a.cosTheta[t] = std::cos(theta);
        }
        for (int f = 0; f < kRhodPhi; ++f) {
            const double phi = (f + 0.5) * M_PI / kRhodPhi;
            a.cosPhi[f] = std::cos(phi);
        }
        return a;
    }();
    return angles;
}

}  // namespace

double skin_rhod(double cosV, double m)
{
    // Integrated over the half vector: dw_L = 4 (V.H) dw_H and dot(h, h) = 4 (V.H)^2, so the
    // integrand is P F (N.L) / (V.H) over the hemisphere of H.
    const RhodAngles& a = rhod_angles();
    const double sinV = std::sqrt(std::max(0.0, 1.0 - cosV * cosV));
    double sum = 0.0;
    for (int t = 0; t < kRhodTheta; ++t) {
        const double st = a.sinTheta[t], ct = a.cosTheta[t];
        const double p = beckmann(ct, m);
        for (int f = 0; f < kRhodPhi; ++f) {
            const double VH = sinV * st * a.cosPhi[f] + cosV * ct;  // V = (sinV, 0, cosV)
            if (VH <= 0.0) continue;
            const double NL = 2.0 * VH * ct - cosV;  // N.(2 (V.H) H - V)
            if (NL <= 0.0) continue;
            sum += p * schlick(VH, kSkinF0) * NL / VH * st;
        }
    }
    return 2.0 * sum * (0.5 * M_PI / kRhodTheta) * (M_PI / kRhodPhi);
}

ImageData beckmann_table(int width, int height)
{
    ImageData image{"skin-beckmann", width, height, 1, false, {}};
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            image.pixels.push_back(float(beckmann(double(x) / (width - 1), lut_roughness(y, height))));
    return image;
}

ImageData rhod_table(int size)
{
    ImageData image{"skin-rhod", size, size, 1, false, {}};
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            image.pixels.push_back(float(skin_rhod(std::max(1e-3, double(x) / (size - 1)), lut_roughness(y, size))));
    return image;
}

}  // namespace medusa
