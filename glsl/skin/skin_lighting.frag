#version 460
// Texture-space irradiance of a skin surface (rgb; alpha 1 marks covered texels, the seam mask)
// and the stretch map: texture-space units per world unit along u and v.
// Texture space: dFdx(uv) is one texel along u and dFdy(uv) one along v, an isotropic footprint.
// With SKIN_SCREEN_SPACE (the screen method, skin_screen_light_pass): the same irradiance drawn
// in screen space, and the view depth (world units) instead of the stretch.
#ifndef SKIN_SCREEN_SPACE
#define BUMP_ISOTROPIC_FOOTPRINT
#endif
#include "skin_common.glsl"

layout(location = 0) in vec3 worldPos;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 worldTangent;
layout(location = 0) out vec4 outIrradiance;
#ifdef SKIN_SCREEN_SPACE
layout(location = 1) out float outViewDepth;
#else
layout(location = 1) out vec2 outStretch;
#endif

void main()
{
#ifdef SKIN_SCREEN_SPACE
    outViewDepth = -(frame.view * vec4(worldPos, 1.0)).z;
#else
    // One texel is 1 / texels of texture space, so |dP/dx| * texels is the world length of one unit.
    vec3 dPdx = dFdx(worldPos), dPdy = dFdy(worldPos);
    float texels = float(skin.texels);
    outStretch = vec2(1.0 / max(length(dPdx) * texels, 1e-20), 1.0 / max(length(dPdy) * texels, 1e-20));
#endif

    vec3 Ng = normalize(worldNormal);
    vec3 N = skin_normal(uv, worldPos, worldNormal, worldTangent);
    float m = skin.roughness, rhoS = skin.rhoS;
    vec3 albedo = object.baseColor * texture(baseColorTexture, uv).rgb;

    vec3 E = vec3(0.0);
    for (int i = 0; i < int(frame.lightCount); ++i) {
        vec3 L, radiance;
        light_at(i, worldPos, L, radiance);
        float NdotL = max(dot(N, L), 0.0);
        float shadow = 1.0;
        if (frame.lights[i].isKey != 0u) {
            shadow = skin_key_shadow(worldPos, Ng, 0);
            // Light that entered where the key light meets the surface first (with that point's
            // N.L), attenuated by the thickness it crossed to reach this shadowed point. Only a
            // surface facing away from the light is reached from inside: one facing it lies in a
            // cast shadow (the neck under the chin), and the depth difference there spans air.
            float awayFromLight = smoothstep(0.0, 0.1, -dot(Ng, L));
            float back = awayFromLight * (1.0 - shadow) * skin.translucency;
            if (back > 0.0) E += radiance * back * facial_transmission(worldPos);
        }
        E += radiance * NdotL * shadow * (1.0 - rhoS * skin_rhod(NdotL, m));
    }
    E += PI * environment_diffuse(N);  // irradiance from the environment
    outIrradiance = vec4(E * pow(albedo, vec3(skin.mixRatio)), 1.0);
}
