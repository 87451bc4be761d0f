#version 460
// Test probe for texture_anisotropic.glsl: for each footprint (uv and its screen derivatives) in
// the cases block, result texel i holds r = texture_anisotropic through the trilinear sampler,
// g = the footprint's exact mean (the parallelogram uv + s duvdx + t duvdy, s and t in
// [-1/2, 1/2], on FILTER_PROBE_SUBSAMPLES^2 bilinear taps of mip 0), b = the trilinear sampler
// alone, a = the device's anisotropic sampler (0 for a case marked hostile: its NaN or infinite
// derivatives would hang lavapipe's anisotropic sampler).
#include "common/texture_anisotropic.glsl"
#include "common/filter_probe_shared.h"

layout(local_size_x = 64) in;

layout(set = 0, binding = FILTER_PROBE_BINDING_TRILINEAR) uniform sampler2D trilinear;
layout(set = 0, binding = FILTER_PROBE_BINDING_ANISOTROPIC) uniform sampler2D anisotropic;
layout(set = 0, binding = FILTER_PROBE_BINDING_CASES) uniform FilterProbeCases {
    vec4 cases[2 * FILTER_PROBE_MAX_CASES];  // uv, hostile (1) or not (0), unused; duvdx, duvdy
};
layout(set = 0, binding = FILTER_PROBE_BINDING_RESULT, rgba32f) uniform writeonly image2D result;

float footprint_mean(vec2 uv, vec2 duvdx, vec2 duvdy)
{
    const int n = FILTER_PROBE_SUBSAMPLES;
    float sum = 0.0;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            vec2 st = (vec2(i, j) + 0.5) / float(n) - 0.5;
            sum += textureLod(trilinear, uv + st.x * duvdx + st.y * duvdy, 0.0).r;
        }
    return sum / float(n * n);
}

void main()
{
    int i = int(gl_GlobalInvocationID.x);
    if (i >= imageSize(result).x) return;
    vec2 uv = cases[2 * i].xy, duvdx = cases[2 * i + 1].xy, duvdy = cases[2 * i + 1].zw;
    float ours = texture_anisotropic(trilinear, uv, duvdx, duvdy).r;
    if (cases[2 * i].z != 0.0) {
        imageStore(result, ivec2(i, 0), vec4(ours, 0.0, 0.0, 0.0));
        return;
    }
    imageStore(result, ivec2(i, 0),
               vec4(ours, footprint_mean(uv, duvdx, duvdy), textureGrad(trilinear, uv, duvdx, duvdy).r,
                    textureGrad(anisotropic, uv, duvdx, duvdy).r));
}
