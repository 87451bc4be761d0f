#version 460
// One direction of one step of the skin blur chain, along u or v, clamped to the used
// sub-rectangle. The step's Gaussian has sigma = sigmaWorld * stretch in UV units, that is
// sigma_t texels at this texel; the kernel has that variance exactly at any texel size
// (docs/skin.md, "The blur: exact variances at any texel size"):
//  - sigma_t below one texel: three taps at whole texel offsets (exactly on texel centres, so no
//    filtering is added) with weights 1 - sigma_t^2 and sigma_t^2 / 2 on either side;
//  - wider: the 7-tap kernel, its taps spaced so that their own variance plus what bilinear
//    filtering adds between texels (f (1 - f) for a tap a fraction f past a texel) make sigma_t^2;
//    the spacing comes from a table over sigma_t (tap_spacing()).
// RGBA is blurred alike: alpha, the coverage, is the denominator of the normalized convolution
// the composite divides by (the seam mask).
// SKIN_BLUR_SKIP_OUTER (0 or 1, medusa::SkinBlurPass): 1 for a pass expected to be narrow nearly
// everywhere. Its taps +-2, +-3 then sit in a loop that narrow texels do not enter: lavapipe skips
// a loop no lane of a vector enters, but a loop costs more than the same taps unrolled, so a pass
// of wide texels is faster without it. The sum is the same either way.
#include "skin_shared.h"

#ifndef SKIN_BLUR_SKIP_OUTER
#error "SKIN_BLUR_SKIP_OUTER (0 or 1) must be defined: medusa::SkinBlurPass"
#endif

layout(set = 0, binding = SKIN_BLUR_BINDING_SOURCE) uniform sampler2D source;
layout(set = 0, binding = SKIN_BLUR_BINDING_STRETCH) uniform sampler2D stretchMap;

layout(push_constant) uniform SkinBlurPushBlock { SkinBlurPush blur; };

layout(location = 0) out vec4 outColor;

layout(set = 0, binding = SKIN_BLUR_BINDING_SPACING) uniform SkinBlurSpacingBlock {
    vec4 spacingTable[SKIN_BLUR_SPACING_ENTRIES / 4];
};

float spacing_entry(int i)
{
    return spacingTable[i >> 2][i & 3];
}

// The 7-tap spacing (texels) whose variance, filtering included, is sigma^2 (sigma >= 1): the
// fixed point solved on the CPU (blur_tap_spacing()), interpolated from the table. Past its last
// entry the filtering adds about its mean, 1/6 per tap of the weights +-1..3.
float tap_spacing(float sigma)
{
    float x = max(sigma - 1.0, 0.0) * float(SKIN_BLUR_SPACING_STEPS);
    int last = SKIN_BLUR_SPACING_ENTRIES - 1;
    int i = min(int(x), last - 1);
    float table = mix(spacing_entry(i), spacing_entry(i + 1), x - float(i));
    float meanFiltering = (blur.kernelWeightSum - blur.tapWeights.x) / 6.0 / blur.kernelWeightSum;
    float beyond = sqrt(max(sigma * sigma - meanFiltering, 0.0) / blur.kernelVariance);
    return x >= float(last) ? beyond : table;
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
    vec4 sum = weights.x * textureLod(source, coord, 0.0) +
               weights.y * (textureLod(source, clamp(coord + delta, lo, hi), 0.0) +
                            textureLod(source, clamp(coord - delta, lo, hi), 0.0));
    for (int k = SKIN_BLUR_SKIP_OUTER != 0 && narrow ? 4 : 2; k <= 3; ++k) {
        sum += weights[k] * (textureLod(source, clamp(coord + float(k) * delta, lo, hi), 0.0) +
                             textureLod(source, clamp(coord - float(k) * delta, lo, hi), 0.0));
    }
    outColor = sum;
}
