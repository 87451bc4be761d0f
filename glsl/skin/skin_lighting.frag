#version 460
// Texture-space irradiance of a skin surface (rgb; alpha 1 marks covered texels, the seam mask):
// irradiance from every light, shadowed by the facial and the key light's shadow maps, times
// 1 - rho_s rhodTex(N.L), times the pre-scatter share of the albedo. A full-screen pass over the
// used texels; each texel's surface point comes from skin_geometry.frag, which the surface keeps
// across frames while its pose and used texels stay the same.
#include "skin_common.glsl"

layout(set = SKIN_GEOMETRY_SET, binding = SKIN_GEOMETRY_BINDING_POSITION) uniform sampler2D surfacePosition;
layout(set = SKIN_GEOMETRY_SET, binding = SKIN_GEOMETRY_BINDING_NORMALS) uniform sampler2D surfaceNormals;
layout(set = SKIN_GEOMETRY_SET, binding = SKIN_GEOMETRY_BINDING_ALBEDO) uniform sampler2D surfaceAlbedo;

layout(location = 0) out vec4 outIrradiance;

void main()
{
    ivec2 texel = ivec2(gl_FragCoord.xy);
    vec4 position = texelFetch(surfacePosition, texel, 0);
    vec4 normals = texelFetch(surfaceNormals, texel, 0);
    vec3 albedo = texelFetch(surfaceAlbedo, texel, 0).rgb;
    // An uncovered texel (all zeros) is lit at the origin facing +z, and writes zeros.
    vec3 E = skin_irradiance(position.xyz, oct_decode(normals.xy), oct_decode(normals.zw), albedo);
    outIrradiance = position.w != 0.0 ? vec4(E, 1.0) : vec4(0.0);
}
