// The per-frame set (0) and the per-object material set (1) of every scene pass, declared from
// glsl/common/frame_shared.h, and the lighting helpers the materials share.
#ifndef MEDUSA_COMMON_GLSL
#define MEDUSA_COMMON_GLSL

#include "common/frame_shared.h"
#include "common/texture_anisotropic.glsl"

const float PI = 3.14159265358979;
// World-space offset along the normal before the shadow-map lookup, against self-shadowing acne:
// a fixed 4 mm, chosen on the default scene (whose units are metres).
const float SHADOW_NORMAL_OFFSET = 0.004;

layout(set = FRAME_SET, binding = FRAME_BINDING_UNIFORMS) uniform FrameBlock { FrameUniforms frame; };
layout(set = FRAME_SET, binding = FRAME_BINDING_SHADOW_MAP) uniform sampler2DShadow shadowMap;
layout(set = FRAME_SET, binding = FRAME_BINDING_ENVIRONMENT) uniform samplerCube environment;
layout(set = FRAME_SET, binding = FRAME_BINDING_SHADOW_DEPTH) uniform sampler2D shadowDepth;

layout(set = MATERIAL_SET, binding = MATERIAL_BINDING_UNIFORMS) uniform ObjectBlock { ObjectUniforms object; };
layout(set = MATERIAL_SET, binding = MATERIAL_BINDING_BASE_COLOR) uniform sampler2D baseColorTexture;
// The material's albedo from `lookup`, the shader's own read of baseColorTexture. Without a
// texture (MATERIAL_BASE_COLOR_MAP 0, medusa::material_defines) the stand-in is white and the
// lookup is not made: the choice is a constant the compiler folds.
#define MATERIAL_ALBEDO(lookup) (object.baseColor * (MATERIAL_BASE_COLOR_MAP != 0 ? (lookup).rgb : vec3(1.0)))
layout(set = MATERIAL_SET, binding = MATERIAL_BINDING_NORMAL) uniform sampler2D normalTexture;

// The unit tangent of the shading frame: `tangent` made perpendicular to the unit normal N. Where
// the interpolated tangent vanishes or lies along N (degenerate UVs, a multisampled pixel's centre
// extrapolated past a sliver triangle), any unit vector perpendicular to N: a NaN here would reach
// texture coordinates, and lavapipe has been seen to hang sampling at NaN.
vec3 tangent_along(vec3 N, vec3 tangent)
{
    vec3 t = tangent - N * dot(N, tangent);
    float len = length(t);
    if (len > 1e-6 && !isnan(len) && !isinf(len)) return t / len;
    vec3 axis = abs(N.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
    return normalize(cross(axis, N));
}

// Direction towards the light and its unshadowed irradiance scale at `p`.
void light_at(int i, vec3 p, out vec3 L, out vec3 radiance)
{
    GpuLight light = frame.lights[i];
    if (light.type == LIGHT_DIRECTIONAL) {
        L = -light.direction;
        radiance = light.color;
        return;
    }
    vec3 toLight = light.position - p;
    float d = length(toLight);
    L = toLight / d;
    float cosAngle = dot(-L, light.direction);
    float cone = smoothstep(light.cosCone, mix(light.cosCone, 1.0, 0.2), cosAngle);
    radiance = light.color * cone / max(d * d, 1e-4);
}

// The 3x3 box of bilinear comparison taps one texel apart, centred on `coord`, in four taps. Per
// axis the nine taps weight the four texels around `coord` by (1 - f, 1, 1, f) / 3 (f: how far
// `coord` lies past the texel centre below it), which two bilinear taps give exactly: one between
// texels -1 and 0 (weight 2 - f), one between texels 1 and 2 (weight 1 + f). Taps are clamped to
// [lo, hi], the texel centres of the region in use.
float pcf_3x3(sampler2DShadow map, vec2 coord, float depth, float size, vec2 lo, vec2 hi)
{
    vec2 t = coord * size - 0.5;
    vec2 base = floor(t), f = t - base;
    vec2 wa = 2.0 - f, wb = 1.0 + f;
    vec2 a = clamp((base - 0.5 + 1.0 / wa) / size, lo, hi);
    vec2 b = clamp((base + 1.5 + f / wb) / size, lo, hi);
    float sum = wa.x * wa.y * texture(map, vec3(a, depth)) + wb.x * wa.y * texture(map, vec3(b.x, a.y, depth)) +
                wa.x * wb.y * texture(map, vec3(a.x, b.y, depth)) + wb.x * wb.y * texture(map, vec3(b, depth));
    return sum / 9.0;
}

// Key-light shadow with the hardware (bilinear) comparison sampler, one tap or the 3x3 box
// (`wide`); 1 = lit.
float shadow_pcf(vec3 worldPos, vec3 N, bool wide)
{
    if (frame.shadowPresent == 0u) return 1.0;
    vec3 offsetPos = worldPos + N * SHADOW_NORMAL_OFFSET;
    vec4 clip = frame.shadowViewProj * vec4(offsetPos, 1.0);
    vec3 ndc = clip.xyz / clip.w;
    vec2 uv = ndc.xy * 0.5 + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))) || ndc.z > 1.0) return 1.0;
    if (!wide) return texture(shadowMap, vec3(uv, ndc.z));
    return pcf_3x3(shadowMap, uv, ndc.z, 1.0 / frame.shadowTexel, vec2(-1.0), vec2(2.0));
}

float shadow_at(vec3 worldPos, vec3 N) { return shadow_pcf(worldPos, N, true); }

// The shadow of light i, given the key light's (keyShadow = shadow_at(...)). Take the key light's
// shadow once, before the loop over the lights: lavapipe evaluates both sides of a branch, so a
// lookup under `isKey` inside the loop is paid once per light.
float light_shadow(int i, float keyShadow)
{
    return frame.lights[i].isKey != 0u ? keyShadow : 1.0;
}

float fresnel_schlick(float cosTheta, float F0)
{
    float base = 1.0 - clamp(cosTheta, 0.0, 1.0);
    float e = base * base * base * base * base;
    return e + F0 * (1.0 - e);
}

// Pre-filtered environment radiance along `dir` for a lobe of roughness `roughness` in [0, 1].
vec3 environment_radiance(vec3 dir, float roughness)
{
    float lod = roughness * (frame.environmentMips - 1.0);
    return textureLod(environment, dir, lod).rgb * frame.environmentIntensity;
}

// Cosine-weighted average environment radiance around N (irradiance / pi), from the SH: the
// diffuse ambient. One cube-map lookup at the top mip costs several times this on lavapipe.
vec3 environment_diffuse(vec3 N)
{
    vec3 e = frame.irradianceSH[0].rgb * 0.282095
           + frame.irradianceSH[1].rgb * 0.488603 * N.y + frame.irradianceSH[2].rgb * 0.488603 * N.z
           + frame.irradianceSH[3].rgb * 0.488603 * N.x
           + frame.irradianceSH[4].rgb * 1.092548 * N.x * N.y + frame.irradianceSH[5].rgb * 1.092548 * N.y * N.z
           + frame.irradianceSH[6].rgb * 0.315392 * (3.0 * N.z * N.z - 1.0)
           + frame.irradianceSH[7].rgb * 1.092548 * N.x * N.z
           + frame.irradianceSH[8].rgb * 0.546274 * (N.x * N.x - N.y * N.y);
    return max(e, vec3(0.0)) / PI * frame.environmentIntensity;
}

#endif
