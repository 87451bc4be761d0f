#version 460
// One direction of the screen method's diffusion (Jimenez et al. 2015): the skin's irradiance
// blurred along x or y by the profile's kernel (passes/skin/skin_screen_kernel.h), its offsets in
// millimetres on the surface. Per pixel, one millimetre is (view depth / focalPx) world units across
// the screen, lengthened by the surface's slope along the direction (from the view depth of the
// neighbours), so that the taps follow the surface, not the screen. A tap that is not skin, or
// that lies off the tangent plane by more than a fraction of its own offset (another surface, a
// fold, what lies behind a silhouette), counts as the centre instead (follow-surface).
// Runs only on skin pixels: the pass depth-tests against the skin's own depth (GREATER at z = 1).
#include "skin_shared.h"

layout(set = 0, binding = SKIN_SCREEN_BINDING_SOURCE) uniform sampler2D source;
layout(set = 0, binding = SKIN_SCREEN_BINDING_DEPTH) uniform sampler2D viewDepth;
layout(set = 0, binding = SKIN_SCREEN_BINDING_KERNEL) uniform KernelBlock { vec4 taps[SKIN_SCREEN_MAX_TAPS]; } kernel;

layout(push_constant) uniform SkinScreenBlurPushBlock { SkinScreenBlurPush blur; };

layout(location = 0) out vec4 outColor;

// View depth's change per pixel along `dir` at `p`, from whichever neighbours are skin (0: none).
float depth_slope(ivec2 p, ivec2 dir, float d)
{
    ivec2 last = textureSize(viewDepth, 0) - 1;
    float plus = texelFetch(viewDepth, clamp(p + dir, ivec2(0), last), 0).r;
    float minus = texelFetch(viewDepth, clamp(p - dir, ivec2(0), last), 0).r;
    if (plus > 0.0 && minus > 0.0) return 0.5 * (plus - minus);
    if (plus > 0.0) return plus - d;
    if (minus > 0.0) return d - minus;
    return 0.0;
}

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 centre = texelFetch(source, p, 0);
    float d = texelFetch(viewDepth, p, 0).r;
    if (centre.a < 0.5 || d <= 0.0) {
        outColor = vec4(0.0);
        return;
    }
    ivec2 dir = ivec2(blur.directionX, blur.directionY);
    float worldPerPx = d / blur.focalPx;
    float slope = depth_slope(p, dir, d) / worldPerPx;  // tan of the surface's tilt along dir
    float mmPerPx = worldPerPx * sqrt(1.0 + slope * slope) * blur.mmPerUnit;
    vec3 sum = vec3(0.0);
    for (uint k = 0u; k < blur.taps; ++k) {
        vec4 tap = kernel.taps[k];
        float offsetPx = tap.w / mmPerPx;
        vec2 coord = (gl_FragCoord.xy + vec2(dir) * offsetPx) * vec2(blur.invWidth, blur.invHeight);
        vec4 c = texture(source, coord);
        float sd = textureLod(viewDepth, coord, 0.0).r;
        // Bilinear taps at a silhouette mix in empty texels: renormalize by the coverage.
        vec3 colour = c.a > 0.5 ? c.rgb / c.a : centre.rgb;
        if (tap.w != 0.0 && sd > 0.0) {
            float offPlaneMm = abs(sd - (d + slope * worldPerPx * offsetPx)) * blur.mmPerUnit;
            colour = mix(colour, centre.rgb, clamp(2.0 * offPlaneMm / abs(tap.w) - 0.5, 0.0, 1.0));
        } else if (sd <= 0.0) {
            colour = centre.rgb;
        }
        sum += tap.rgb * colour;
    }
    outColor = vec4(sum, 1.0);
}
