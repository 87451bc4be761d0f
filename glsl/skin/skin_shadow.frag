#version 460
// Where the key light enters the skin surface (the texel's depth, the first surface the light
// meets), the cosine between the surface and the light: light that is transmitted to a point in
// the surface's shadow entered here, with this share of the light's irradiance. At the light's
// silhouette the cosine falls to 0, and so does the light a shadow map's near-zero thickness there
// would otherwise let through (a translucent shadow map's entry irradiance, d'Eon and Luebke).
#include "common/common.glsl"

layout(location = 0) in vec3 worldPos;
layout(location = 1) in vec3 worldNormal;
layout(location = 0) out float outEntryCos;

void main()
{
    outEntryCos = 0.0;
    for (int i = 0; i < SCENE_LIGHTS; ++i) {
        if (frame.lights[i].isKey == 0u) continue;
        vec3 L, radiance;
        light_at(i, worldPos, L, radiance);
        outEntryCos = max(dot(normalize(worldNormal), L), 0.0);
    }
}
