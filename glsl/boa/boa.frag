#version 460
// Rainbow boa scales (docs/boa.md): Stam's diffraction grating along the scale tangent T, orders
// 1..N of d |T.(L+V)| = n lambda through a CIE colour-matching fit, the order-0 anisotropic
// highlight, plus Lambert diffuse and a normalized Blinn-Phong specular, on a normal bumped by the
// scale displacement maps (bump.glsl). With BOA_PROBE defined it instead evaluates the grating
// terms for a flat patch (N = z, T = x) over a sweep of view angles, one per pixel column.
#include "common/common.glsl"
#include "bump/bump.glsl"
#include "wavelength.glsl"

#include "boa_shared.h"

layout(push_constant) uniform BoaPushBlock { BoaPush pc; };

// Diffraction colour of orders 1..N and the order-0 highlight for unit L, V and unit frame N, T.
void grating_terms(vec3 L, vec3 V, vec3 N, vec3 T, out vec3 diffraction, out float highlight)
{
    vec3 H = L + V;  // not normalized: the grating equation needs |T.(L+V)|
    float u = abs(dot(T, H)) * pc.spacingNm;
    diffraction = vec3(0.0);
    for (uint n = 1u; n <= pc.orders; ++n) diffraction += wavelength_to_rgb(u / float(n));
    float e = pc.sharpness * (pc.spacingNm * 1e-3) * dot(T, H) / max(dot(N, H), 1e-4);
    highlight = exp(-e * e);
}

#ifdef BOA_PROBE
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 outTerms;

void main()
{
    float t = (gl_FragCoord.x - 0.5) / max(pc.probeColumns - 1.0, 1.0);
    float viewAngle = mix(pc.probeFirstView, pc.probeLastView, t);
    vec3 L = vec3(sin(pc.probeLightAngle), 0.0, cos(pc.probeLightAngle));
    vec3 V = vec3(sin(viewAngle), 0.0, cos(viewAngle));
    vec3 diffraction;
    float highlight;
    grating_terms(L, V, vec3(0.0, 0.0, 1.0), vec3(1.0, 0.0, 0.0), diffraction, highlight);
    outTerms = vec4(diffraction, highlight);
}
#else
#ifndef MATERIAL_BASE_COLOR_MAP
#error "MATERIAL_BASE_COLOR_MAP (0 or 1) must be defined: medusa::material_defines"
#endif
layout(location = 0) in vec3 worldPos;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 worldTangent;
layout(location = 0) out vec4 outColor;

void main()
{
    vec3 N = bumped_normal(uv, worldPos, worldNormal, worldTangent);
    vec3 T = tangent_along(N, worldTangent.xyz);
    vec3 V = normalize(frame.cameraPosition - worldPos);
    vec3 albedo = MATERIAL_ALBEDO(texture(baseColorTexture, uv));
    float F0 = object.specularF0;
    float r = clamp(pc.roughness, 0.05, 1.0);
    float exponent = 2.0 / (r * r * r * r) - 2.0;

    float keyShadow = shadow_at(worldPos, N);
    vec3 color = vec3(0.0);
    for (int i = 0; i < SCENE_LIGHTS; ++i) {
        vec3 L, radiance;
        light_at(i, worldPos, L, radiance);
        float NdotL = max(dot(N, L), 0.0);
        if (NdotL <= 0.0) continue;
        vec3 H = normalize(L + V);
        float F = fresnel_schlick(dot(H, V), F0);
        float spec = (exponent + 8.0) / (8.0 * PI) * pow(max(dot(N, H), 0.0), exponent) * F;
        vec3 diffraction;
        float highlight;
        grating_terms(L, V, N, T, diffraction, highlight);
        vec3 grating = pc.strength * BOA_GRATING_WEIGHT * (diffraction + BOA_HIGHLIGHT_WEIGHT * vec3(highlight));
        float shadow = light_shadow(i, keyShadow);
        color += radiance * NdotL * shadow * (albedo * (1.0 - F) / PI + vec3(spec) + grating);
    }
    float NdotV = max(dot(N, V), 0.0);
    float Fv = fresnel_schlick(NdotV, F0);
    color += albedo * environment_diffuse(N) * (1.0 - Fv);
    color += environment_radiance(reflect(-V, N), r) * Fv;
    outColor = vec4(color, 1.0);
}
#endif
