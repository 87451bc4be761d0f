#version 460
// Crystals: Fresnel reflection of the environment, refraction into the crystal and up to a few
// internal segments against the object's bounding sphere (crystal.glsl), and a sharp highlight
// from the scene's lights.
#include "common.glsl"
#include "crystal.glsl"

layout(location = 0) in vec3 worldPos;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 worldTangent;
layout(location = 0) out vec4 outColor;

// Matches CrystalPush in passes/crystal_pass.cpp.
layout(push_constant) uniform Push {
    vec4 sphere;      // xyz world centre, w radius
    vec4 absorption;  // rgb per world unit, w index of refraction
    vec4 shape;       // x facet size, y segments, z exact Fresnel (0/1), w highlight exponent
} push;

vec3 crystal_environment(vec3 dir)
{
    return environment_radiance(dir, 0.0);
}

vec3 highlight(vec3 N, vec3 V)
{
    float exponent = push.shape.w;
    vec3 color = vec3(0.0);
    for (int i = 0; i < frame.lightCount.x; ++i) {
        vec3 L, radiance;
        light_at(i, worldPos, L, radiance);
        float NdotL = dot(N, L);
        if (NdotL <= 0.0) continue;
        vec3 H = normalize(L + V);
        float F = crystal_entry_fresnel(dot(H, V), push.absorption.w, push.shape.z > 0.5);
        float spec = (exponent + 8.0) / (8.0 * PI) * pow(max(dot(N, H), 0.0), exponent) * F;
        color += radiance * NdotL * spec * light_shadow(i, worldPos, N);
    }
    return color;
}

void main()
{
    vec3 N = normalize(worldNormal);
    vec3 V = normalize(frame.cameraPosition.xyz - worldPos);
    CrystalMedium m;
    m.centre = push.sphere.xyz;
    m.radius = push.sphere.w;
    m.absorption = push.absorption.rgb;
    m.ior = push.absorption.w;
    m.facetSize = push.shape.x;
    m.segments = int(push.shape.y + 0.5);
    m.exact = push.shape.z > 0.5;
    outColor = vec4(highlight(N, V) + crystal_radiance(worldPos, V, N, m), 1.0);
}
