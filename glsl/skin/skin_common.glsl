// Shared by the skin lighting (texture space) and composite (screen space) shaders: the push
// constants and set 3 (skin_shared.h), the facial shadow, the specular lookup tables and the
// shading normal. Set 2 is glsl/bump/bump.glsl's.
#ifndef MEDUSA_SKIN_COMMON_GLSL
#define MEDUSA_SKIN_COMMON_GLSL

#include "common/common.glsl"
#include "bump/bump.glsl"
#include "skin_shared.h"

layout(push_constant) uniform SkinPushBlock { SkinPush skin; };

layout(set = SKIN_SET, binding = SKIN_BINDING_FACIAL_SHADOW) uniform sampler2DShadow facialShadow;
layout(set = SKIN_SET, binding = SKIN_BINDING_FACIAL_DEPTH) uniform sampler2D facialDepth;
layout(set = SKIN_SET, binding = SKIN_BINDING_FACIAL_ENTRY) uniform sampler2D facialEntry;
layout(set = SKIN_SET, binding = SKIN_BINDING_BECKMANN) uniform sampler2D beckmannTable;
layout(set = SKIN_SET, binding = SKIN_BINDING_RHOD) uniform sampler2D rhodTable;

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
    float n = skin.lightNear, f = skin.lightFar;
    return skin.lightOrthographic != 0u ? n + z * (f - n) : n * f / (f - z * (f - n));
}

// Where `worldPos` falls in the used sub-rectangle of the facial maps (target coordinates), and
// its light-space depth; false outside the light's frustum.
bool facial_coord(vec3 worldPos, out vec2 coord, out float depth)
{
    vec4 clip = skin.facialViewProj * vec4(worldPos, 1.0);
    vec3 ndc = clip.xyz / clip.w;
    vec2 uv = ndc.xy * 0.5 + 0.5;
    coord = uv * skin.detailScale;
    depth = ndc.z;
    return !(any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))) || ndc.z > 1.0);
}

// The facial shadow in the used sub-rectangle of its map, one tap or the 3x3 box (`wide`); 1 = lit.
float facial_shadow(vec3 worldPos, vec3 N, bool wide)
{
    vec2 coord;
    float depth;
    if (skin.facialShadowPresent == 0u || !facial_coord(worldPos + N * skin.normalOffset, coord, depth)) return 1.0;
    float size = float(skin.targetSize);
    vec2 lo = vec2(0.5 / size), hi = vec2(skin.detailScale - 0.5 / size);
    if (!wide) return texture(facialShadow, vec3(clamp(coord, lo, hi), depth));
    return pcf_3x3(facialShadow, coord, depth, size, lo, hi);
}

// Light through `thicknessMm` of skin: each Gaussian of the profile attenuates as exp(-d^2 / 2v).
vec3 skin_transmittance(float thicknessMm)
{
    vec3 t = vec3(0.0);
    for (int i = 0; i < SKIN_GAUSSIANS; ++i)
        t += SKIN_WEIGHTS[i] * exp(-thicknessMm * thicknessMm / (2.0 * SKIN_VARIANCES[i]));
    return t;
}

// The share of the key light's irradiance that reaches `worldPos` through the skin: for each of
// the 2x2 facial-map texels around it, N.L where the light entered times the transmittance of the
// thickness it crossed (how far the point lies behind the first surface the light meets),
// weighted bilinearly. Filtering the transmittance, not the depth, keeps the light's silhouettes
// (where depth jumps) from turning into a stair-stepped line.
vec3 facial_transmission(vec3 worldPos)
{
    vec2 coord;
    float depth;
    if (skin.facialShadowPresent == 0u || !facial_coord(worldPos, coord, depth)) return vec3(0.0);
    float size = float(skin.targetSize);
    vec2 texelPos = coord * size - 0.5;
    vec2 base = floor(texelPos), f = texelPos - base;
    vec2 gatherAt = (base + 1.0) / size;
    vec4 occluders = textureGather(facialDepth, gatherAt);  // (0,1) (1,1) (1,0) (0,0)
    vec4 entries = textureGather(facialEntry, gatherAt);
    vec4 weights = vec4((1.0 - f.x) * f.y, f.x * f.y, f.x * (1.0 - f.y), (1.0 - f.x) * (1.0 - f.y));
    float here = skin_linear_depth(depth);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < 4; ++i) {
        float thickness = max(0.0, here - skin_linear_depth(occluders[i]));
        sum += weights[i] * entries[i] * skin_transmittance(thickness * skin.mmPerUnit);
    }
    return sum;
}

// `wide` picks the 3x3 box over one bilinear compare. The texture-space lighting pass takes one
// compare, since the diffusion blur that follows filters the shadow edge anyway; the screen-space
// composite's specular takes the box.
float skin_key_shadow(vec3 worldPos, vec3 N, bool wide)
{
    return min(facial_shadow(worldPos, N, wide), shadow_pcf(worldPos, N, wide));
}

// The light a skin point receives, times the share of the albedo applied before the blur: the
// texture-space irradiance (alpha of the lighting targets aside). Ng: the interpolated normal; N:
// the shading normal.
vec3 skin_irradiance(vec3 worldPos, vec3 Ng, vec3 N, vec3 albedo)
{
    float m = skin.roughness, rhoS = skin.rhoS;
    // The key light's shadow and transmission, once (see light_shadow in common.glsl).
    float keyShadow = skin_key_shadow(worldPos, Ng, false);
    vec3 keyTransmission = facial_transmission(worldPos);
    vec3 E = vec3(0.0);
    for (int i = 0; i < SCENE_LIGHTS; ++i) {
        vec3 L, radiance;
        light_at(i, worldPos, L, radiance);
        float NdotL = max(dot(N, L), 0.0);
        float shadow = light_shadow(i, keyShadow);
        if (frame.lights[i].isKey != 0u) {
            // Light that entered where the key light meets the surface first (with that point's
            // N.L), attenuated by the thickness it crossed to reach this shadowed point. Only a
            // surface facing away from the light is reached from inside: one facing it lies in a
            // cast shadow (the neck under the chin), and the depth difference there spans air.
            float awayFromLight = smoothstep(0.0, 0.1, -dot(Ng, L));
            float back = awayFromLight * (1.0 - shadow) * skin.translucency;
            if (back > 0.0) E += radiance * back * keyTransmission;
        }
        E += radiance * NdotL * shadow * (1.0 - rhoS * skin_rhod(NdotL, m));
    }
    E += PI * environment_diffuse(N);  // irradiance from the environment
    return E * pow(albedo, vec3(skin.mixRatio));
}

// A unit vector as two numbers in [-1, 1] (octahedral: the octahedron |x| + |y| + |z| = 1 unfolded
// onto a square), and back.
vec2 oct_encode(vec3 n)
{
    vec2 p = n.xy / (abs(n.x) + abs(n.y) + abs(n.z));
    vec2 signs = vec2(p.x >= 0.0 ? 1.0 : -1.0, p.y >= 0.0 ? 1.0 : -1.0);
    return n.z >= 0.0 ? p : (1.0 - abs(p.yx)) * signs;
}

vec3 oct_decode(vec2 p)
{
    vec3 n = vec3(p, 1.0 - abs(p.x) - abs(p.y));
    vec2 signs = vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
    if (n.z < 0.0) n.xy = (1.0 - abs(n.yx)) * signs;
    return normalize(n);
}

vec3 skin_mapped_normal(vec3 N, vec4 worldTangent, vec3 mapped)
{
    vec3 T = tangent_along(N, worldTangent.xyz);
    vec3 B = cross(N, T) * worldTangent.w;
    vec3 t = mapped * 2.0 - 1.0;
    return normalize(T * t.x + B * t.y + N * t.z);
}

#if defined(BUMP_FORM) && defined(BUMP_MAPS)  // as bump.glsl's dispatcher
#if !defined(MATERIAL_NORMAL_MAP) || !defined(MATERIAL_BASE_COLOR_MAP)
#error "MATERIAL_NORMAL_MAP and MATERIAL_BASE_COLOR_MAP (0 or 1) must be defined: medusa::material_defines"
#endif
// The material's normal map (if MATERIAL_NORMAL_MAP), then the displacement maps through
// glsl/bump/bump.glsl.
vec3 skin_normal(vec2 uv, vec3 worldPos, vec3 worldNormal, vec4 worldTangent)
{
    vec3 N = normalize(worldNormal);
    if (MATERIAL_NORMAL_MAP != 0) N = skin_mapped_normal(N, worldTangent, texture(normalTexture, uv).xyz);
    return bumped_normal(uv, worldPos, N, worldTangent);
}

// skin_normal with the derivatives of uv and worldPos given (any control flow).
vec3 skin_normal_grad(vec2 uv, vec2 duvdx, vec2 duvdy, vec3 dPdx, vec3 dPdy, vec3 worldNormal, vec4 worldTangent)
{
    vec3 N = normalize(worldNormal);
    if (MATERIAL_NORMAL_MAP != 0)
        N = skin_mapped_normal(N, worldTangent, textureGrad(normalTexture, uv, duvdx, duvdy).xyz);
    return bumped_normal_grad(uv, duvdx, duvdy, dPdx, dPdy, N, worldTangent);
}
#endif

#endif
