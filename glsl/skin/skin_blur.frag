#version 460
// One direction of one step of the skin blur chain: 7 taps spaced sigma (world units) * stretch
// along u or v, clamped to the used sub-rectangle. RGBA is blurred alike: alpha, the coverage,
// is the denominator of the normalized convolution the composite divides by (the seam mask).
#include "skin_shared.h"

layout(set = 0, binding = SKIN_BLUR_BINDING_SOURCE) uniform sampler2D source;
layout(set = 0, binding = SKIN_BLUR_BINDING_STRETCH) uniform sampler2D stretchMap;

layout(push_constant) uniform SkinBlurPushBlock { SkinBlurPush blur; };

layout(location = 0) out vec4 outColor;

void main()
{
    float invSize = blur.invSize, scale = blur.detailScale;
    vec2 direction = vec2(blur.directionU, blur.directionV);
    vec2 coord = gl_FragCoord.xy * invSize;
    float stretch = dot(texture(stretchMap, coord).rg, direction);
    vec2 delta = direction * (blur.sigmaWorld * stretch * scale);  // UV spacing * scale = target coordinates
    vec2 lo = vec2(0.5 * invSize), hi = vec2(scale - 0.5 * invSize);
    vec4 sum = blur.tapWeights.x * texture(source, coord);
    for (int k = 1; k <= 3; ++k) {
        float w = blur.tapWeights[k];
        sum += w * (texture(source, clamp(coord + float(k) * delta, lo, hi)) +
                    texture(source, clamp(coord - float(k) * delta, lo, hi)));
    }
    outColor = sum;
}
