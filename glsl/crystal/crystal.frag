#version 460
// Crystals: Fresnel reflection of the environment, refraction into the crystal and up to a few
// internal segments against the object's bounding sphere (crystal.glsl), and a sharp highlight
// from the scene's lights.
#include "common/common.glsl"
#include "crystal.glsl"

layout(location = 0) in vec3 worldPos;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 worldTangent;
layout(location = 0) out vec4 outColor;

#include "crystal_shared.h"

layout(push_constant) uniform CrystalPushBlock { CrystalPush push; };

vec3 crystal_environment(vec3 dir)
{
    return environment_radiance(dir, 0.0);
}

vec3 highlight(vec3 N, vec3 V)
{
    float exponent = push.highlightExponent;
    float keyShadow = shadow_at(worldPos, N);
    vec3 color = vec3(0.0);
    for (int i = 0; i < SCENE_LIGHTS; ++i) {
        vec3 L, radiance;
        light_at(i, worldPos, L, radiance);
        float NdotL = dot(N, L);
        if (NdotL <= 0.0) continue;
        vec3 H = normalize(L + V);
        float F = crystal_entry_fresnel(dot(H, V), push.ior, push.exactFresnel != 0u);
        float spec = (exponent + 8.0) / (8.0 * PI) * pow(max(dot(N, H), 0.0), exponent) * F;
        color += radiance * NdotL * spec * light_shadow(i, keyShadow);
    }
    return color;
}

void main()
{
    vec3 N = normalize(worldNormal);
    vec3 V = normalize(frame.cameraPosition - worldPos);
    CrystalMedium m;
    m.centre = push.sphereCentre;
    m.radius = push.sphereRadius;
    m.absorption = push.absorption;
    m.ior = push.ior;
    m.facetSize = push.facetSize;
    m.segments = int(push.segments);
    m.exact = push.exactFresnel != 0u;
    outColor = vec4(highlight(N, V) + crystal_radiance(worldPos, V, N, m), 1.0);
}
