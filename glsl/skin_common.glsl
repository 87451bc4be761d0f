// Shared by the skin lighting (texture space) and composite (screen space) shaders: the push
// constants (SkinPush in passes/skin_passes.h), the facial shadow, the specular lookup tables and
// the shading normal. Set 2 is glsl/bump.glsl's, set 3 the skin pass's own.
#ifndef MEDUSA_SKIN_COMMON_GLSL
#define MEDUSA_SKIN_COMMON_GLSL

#include "common.glsl"
#include "bump.glsl"

layout(push_constant) uniform SkinPush {
    mat4 facialViewProj;  // the key light's matrix fitted to this skin surface
    vec4 material;        // mmPerUnit, mixRatio, roughness m, rhoS
    vec4 facial;          // translucency, detail scale (used texels / size), light near, light far
    vec4 info;            // x 1 orthographic light, y facial shadow present, z bump form, w texels used
    vec4 extra;           // x normal offset (world), y target size (texels), z seam mask on
} skin;

layout(set = 3, binding = 0) uniform sampler2DShadow facialShadow;
layout(set = 3, binding = 1) uniform sampler2D facialDepth;
layout(set = 3, binding = 2) uniform sampler2D beckmannTable;  // P(N.H, m)
layout(set = 3, binding = 3) uniform sampler2D rhodTable;      // rhodTex(cos, m)

const float SKIN_F0 = 0.028;
const float SKIN_LUT_MIN_M = 0.05;
const float SKIN_VARIANCES[6] = float[6](0.0064, 0.0484, 0.187, 0.567, 1.99, 7.41);
const vec3 SKIN_WEIGHTS[6] = vec3[6](vec3(0.233, 0.455, 0.649), vec3(0.100, 0.336, 0.344), vec3(0.118, 0.198, 0.0),
                                     vec3(0.113, 0.007, 0.007), vec3(0.358, 0.004, 0.0), vec3(0.078, 0.0, 0.0));

// Texel-centred lookup: x in [0, 1], y = m mapped from [SKIN_LUT_MIN_M, 1].
vec2 skin_lut_coord(sampler2D table, float x, float m)
{
    vec2 size = vec2(textureSize(table, 0));
    vec2 t = vec2(clamp(x, 0.0, 1.0), clamp((m - SKIN_LUT_MIN_M) / (1.0 - SKIN_LUT_MIN_M), 0.0, 1.0));
    return (t * (size - 1.0) + 0.5) / size;
}

float skin_rhod(float cosTheta, float m) { return texture(rhodTable, skin_lut_coord(rhodTable, cosTheta, m)).r; }
float skin_beckmann(float NdotH, float m) { return texture(beckmannTable, skin_lut_coord(beckmannTable, NdotH, m)).r; }

// Kelemen/Szirmay-Kalos: N.L rho_s P F / dot(h, h), h = L + V unnormalized.
float skin_specular(vec3 N, vec3 L, vec3 V, float m, float rhoS)
{
    float NdotL = dot(N, L);
    if (NdotL <= 0.0) return 0.0;
    vec3 h = L + V;
    vec3 H = normalize(h);
    float P = skin_beckmann(dot(N, H), m);
    float F = fresnel_schlick(dot(H, V), SKIN_F0);
    return max(NdotL * rhoS * P * F / dot(h, h), 0.0);
}

// Light-space depth in world units (linear for both projections).
float skin_linear_depth(float z)
{
    float n = skin.facial.z, f = skin.facial.w;
    return skin.info.x > 0.5 ? n + z * (f - n) : n * f / (f - z * (f - n));
}

// (2r+1)^2 PCF in the used sub-rectangle of the facial shadow map; `thickness` (world units) is
// how far the point lies behind the first surface the light meets.
float facial_shadow(vec3 worldPos, vec3 N, int r, out float thickness)
{
    thickness = 0.0;
    if (skin.info.y < 0.5) return 1.0;
    vec4 clip = skin.facialViewProj * vec4(worldPos + N * skin.extra.x, 1.0);
    vec3 ndc = clip.xyz / clip.w;
    vec2 uv = ndc.xy * 0.5 + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))) || ndc.z > 1.0) return 1.0;
    float texel = 1.0 / skin.extra.y;
    float scale = skin.facial.y;
    vec2 lo = vec2(0.5 * texel), hi = vec2(scale - 0.5 * texel);
    vec2 coord = uv * scale;
    float sum = 0.0;
    for (int y = -r; y <= r; ++y)
        for (int x = -r; x <= r; ++x)
            sum += texture(facialShadow, vec3(clamp(coord + vec2(x, y) * texel, lo, hi), ndc.z));
    vec4 plain = skin.facialViewProj * vec4(worldPos, 1.0);
    float occluder = texture(facialDepth, clamp(coord, lo, hi)).r;
    thickness = max(0.0, skin_linear_depth(plain.z / plain.w) - skin_linear_depth(occluder));
    return sum / float((2 * r + 1) * (2 * r + 1));
}

// `r` is the PCF radius in texels: the texture-space lighting pass uses 0 (one bilinear compare),
// since the diffusion blur that follows filters the shadow edge anyway, and it is the most costly
// part of that pass on lavapipe; the screen-space composite's specular uses 1.
float skin_key_shadow(vec3 worldPos, vec3 N, int r, out float thickness)
{
    return min(facial_shadow(worldPos, N, r, thickness), shadow_pcf(worldPos, N, r));
}

// The material's normal map (if any), then the displacement maps through glsl/bump.glsl.
vec3 skin_normal(vec2 uv, vec3 worldPos, vec3 worldNormal, vec4 worldTangent)
{
    vec3 N = normalize(worldNormal);
    if (object.material.z > 0.5) {
        vec3 T = normalize(worldTangent.xyz - N * dot(N, worldTangent.xyz));
        vec3 B = cross(N, T) * worldTangent.w;
        vec3 t = texture(normalTexture, uv).xyz * 2.0 - 1.0;
        N = normalize(T * t.x + B * t.y + N * t.z);
    }
    return bumped_normal(int(skin.info.z + 0.5), uv, worldPos, N, worldTangent);
}

#endif
