#version 460
// One direction of one step of the skin blur chain, along u or v, clamped to the used
// sub-rectangle. The step's Gaussian has sigma = sigmaWorld * stretch in UV units, that is
// sigma_t texels at this texel; the kernel has that variance exactly at any texel size
// (docs/skin.md, "Exact variances"):
//  - sigma_t below one texel: three taps at whole texel offsets (exactly on texel centres, so no
//    filtering is added) with weights 1 - sigma_t^2 and sigma_t^2 / 2 on either side;
//  - wider: the 7-tap kernel, its taps spaced so that their own variance plus what bilinear
//    filtering adds between texels (f (1 - f) for a tap a fraction f past a texel) make sigma_t^2.
// RGBA is blurred alike: alpha, the coverage, is the denominator of the normalized convolution
// the composite divides by (the seam mask).
#include "skin_shared.h"

layout(set = 0, binding = SKIN_BLUR_BINDING_SOURCE) uniform sampler2D source;
layout(set = 0, binding = SKIN_BLUR_BINDING_STRETCH) uniform sampler2D stretchMap;

layout(push_constant) uniform SkinBlurPushBlock { SkinBlurPush blur; };

layout(location = 0) out vec4 outColor;

// The variance, in texels^2, that bilinear filtering adds to the 7-tap kernel spaced `s` texels.
float bilinear_variance(float s)
{
    float added = 0.0;
    for (int k = 1; k <= 3; ++k) {
        float f = fract(float(k) * s);
        added += 2.0 * blur.tapWeights[k] * f * (1.0 - f);
    }
    return added / blur.kernelWeightSum;
}

// The 7-tap spacing (texels) whose variance, filtering included, is sigma^2 (a fixed point: the
// filtering term changes little with the spacing, so a few steps converge to well under 1%).
float tap_spacing(float sigma)
{
    float variance = sigma * sigma;
    float s = sigma / sqrt(blur.kernelVariance);
    for (int i = 0; i < 4; ++i) s = sqrt(max(variance - bilinear_variance(s), 0.0) / blur.kernelVariance);
    return s;
}

void main()
{
    float invSize = blur.invSize, scale = blur.detailScale;
    vec2 direction = vec2(blur.directionU, blur.directionV);
    vec2 coord = gl_FragCoord.xy * invSize;
    float stretch = dot(textureLod(stretchMap, coord, 0.0).rg, direction);
    float sigma = blur.sigmaWorld * stretch * scale / invSize;  // texels
    vec2 lo = vec2(0.5 * invSize), hi = vec2(scale - 0.5 * invSize);
    // Both kernels in one set of seven taps (lavapipe runs both sides of a branch that differs
    // between pixels): below a texel the taps +-1 sit on whole texels and +-2, +-3 weigh nothing.
    bool narrow = sigma < 1.0;
    vec4 weights = narrow ? vec4(1.0 - sigma * sigma, 0.5 * sigma * sigma, 0.0, 0.0) : blur.tapWeights;
    vec2 delta = direction * ((narrow ? 1.0 : tap_spacing(sigma)) * invSize);
    vec4 sum = weights.x * textureLod(source, coord, 0.0);
    for (int k = 1; k <= 3; ++k) {
        sum += weights[k] * (textureLod(source, clamp(coord + float(k) * delta, lo, hi), 0.0) +
                             textureLod(source, clamp(coord - float(k) * delta, lo, hi), 0.0));
    }
    outColor = sum;
}
