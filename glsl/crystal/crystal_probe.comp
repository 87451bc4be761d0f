#version 460
// Test probe for crystal.glsl: texel (x, y) holds the boundary terms at angle
// theta = x / (width - 1) * 90 degrees, with Schlick (row 0) or exact Fresnel (row 1):
// r = reflectance entering from air at theta, g = transmitted and b = continuing part for light
// inside at theta, a = the white-furnace energy of a smooth sphere hit at theta (push.segments).
#include "crystal.glsl"

layout(local_size_x = 64) in;
#include "crystal_shared.h"

layout(set = 0, binding = CRYSTAL_PROBE_BINDING_RESULT, rgba32f) uniform writeonly image2D result;
layout(push_constant) uniform CrystalProbePushBlock { CrystalProbePush push; };

vec3 crystal_environment(vec3 dir)
{
    return vec3(1.0);
}

void main()
{
    ivec2 size = imageSize(result);
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (texel.x >= size.x || texel.y >= size.y) return;
    bool exact = texel.y == 1;
    float theta = float(texel.x) / float(size.x - 1) * radians(90.0);
    float c = cos(theta);
    vec2 split = crystal_exit_split(c, push.ior, exact);

    CrystalMedium m;
    m.centre = vec3(0.0);
    m.radius = 1.0;
    m.absorption = vec3(0.0);
    m.ior = push.ior;
    m.facetSize = 0.0;
    m.segments = int(push.segments);
    m.exact = exact;
    vec3 N = vec3(0.0, 0.0, 1.0);
    vec3 V = vec3(sin(theta), 0.0, c);
    float furnace = crystal_radiance(N, V, N, m).r;
    imageStore(result, texel, vec4(crystal_entry_fresnel(c, push.ior, exact), split, furnace));
}
