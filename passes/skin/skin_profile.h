// Skin: the diffusion profile (docs/techniques.md section 1), the blur kernels, the skin material
// parameters, and the lookup tables of the Kelemen/Szirmay-Kalos specular: the Beckmann
// distribution and rhodTex, the lobe's directional albedo (what the specular takes from the light).
#pragma once

#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "engine/params.h"
#include "glsl/skin/skin_shared.h"

namespace medusa {

// The six-Gaussian profile (glsl/skin/skin_shared.h): variance in mm^2 and RGB weight of each.
inline constexpr std::array<float, SKIN_GAUSSIANS> kSkinVariances = std::to_array(glsl::SKIN_VARIANCES);
inline constexpr std::array<glm::vec3, SKIN_GAUSSIANS> kSkinWeights = std::to_array(glsl::SKIN_WEIGHTS);
inline constexpr float kSkinF0 = glsl::SKIN_F0;

// Variance (mm^2) of blur step i: the first from the irradiance, then v_i - v_(i-1).
float skin_step_variance(int step);

// A symmetric 7-tap kernel: weights at offsets 0, +-1, +-2, +-3 (times the tap spacing).
struct BlurKernel {
    std::array<float, 4> weights{};
    // Spacing multiplier that makes the kernel's variance sigma^2 when taps are spaced at
    // sigma * spacingScale (1 / sqrt of the kernel's variance in tap^2).
    float spacingScale = 1.0f;
};
enum class KernelKind { ExactGaussian, Reference7Tap };
// ExactGaussian: exp(-k^2/2) normalized (variance 0.996 tap^2); Reference7Tap: GPU Gems 3's
// 0.006, 0.061, 0.242, 0.383 (variance 1.079 tap^2). Both come with their spacing correction.
BlurKernel blur_kernel(KernelKind kind);
// sum w_k k^2 / sum w_k over the seven taps.
float kernel_variance(const std::array<float, 4>& weights);
// The variance (texels^2) of the 7-tap kernel with its taps `spacing` texels apart, sampled with
// bilinear filtering: the taps' own variance plus f (1 - f) for each tap a fraction f past a texel.
double blur_realized_variance(const BlurKernel& kernel, double spacing);
// The spacing (texels) whose realized variance is sigma^2 (sigma >= 1 texel), by the fixed point
// the blur shader used to solve per texel.
double blur_tap_spacing(const BlurKernel& kernel, double sigma);
// blur_tap_spacing() at sigma = 1 + i / SKIN_BLUR_SPACING_STEPS for the SKIN_BLUR_SPACING_ENTRIES
// entries the blur shader interpolates (glsl/skin/skin_blur.frag).
std::vector<float> blur_spacing_table(const BlurKernel& kernel);
// What the shader reads from the table at sigma texels: linear between entries; past the last,
// the spacing for the filtering's mean variance (f (1 - f) averages 1/6).
double blur_table_spacing(const BlurKernel& kernel, const std::vector<float>& table, double sigma);

// The skin passes' bench groups: everything in texture space (facial shadow, lighting, blurs),
// and the screen-space composite.
inline constexpr const char* kSkinTextureSpaceGroup = "skin.texture-space";
inline constexpr const char* kSkinCompositeGroup = "skin.composite";

// World displacement of a height of 1 on skin without "bumpHeight": 0.4 mm on a bust in metres.
inline constexpr float kSkinDefaultBumpHeight = 0.0004f;

// Material parameters of a "skin" material (Material::params).
struct SkinParams {
    float mmPerUnit = 1000.0f;  // millimetres per model (world) unit
    float mixRatio = 0.5f;      // share of the albedo applied before the blur
    float roughness = 0.3f;     // Beckmann m
    float rhoS = 0.18f;         // specular intensity
    float translucency = 0.0f;  // 0..1: light through thin parts
};
// Reads (and so validates) the skin keys of one material; the bump keys are read too.
SkinParams read_skin_params(const ParamReader& reader);

// Beckmann P(h) = exp(-tan^2 a / m^2) / (m^2 cos^4 a), as docs/techniques.md writes it (no 1/pi).
double beckmann(double cosH, double m);
// rhodTex(cos, m): integral over the hemisphere of P(h) F(h.V) / dot(h, h) (N.L) for a view
// direction at cos = N.V; h = L + V unnormalized, Schlick F0 = kSkinF0.
double skin_rhod(double cosV, double m);

// Table ranges: x = cosine in [0, 1], y = m in [kLutMinRoughness, 1]; texel centres at the ends.
inline constexpr float kLutMinRoughness = glsl::SKIN_LUT_MIN_M;
ImageData beckmann_table(int width = 256, int height = 32);  // one channel, P(N.H, m)
ImageData rhod_table(int size = 32);                         // one channel, rhodTex(cos, m)

}  // namespace medusa
