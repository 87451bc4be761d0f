#version 460
// The standard material: Lambert diffuse plus a normalized Blinn-Phong lobe with Schlick Fresnel,
// shadowed by the key light, with image-based ambient from the environment. Its textures are read
// through the material's trilinear samplers, filtered anisotropically here (texture_anisotropic).
// MATERIAL_NORMAL_MAP, MATERIAL_BASE_COLOR_MAP (0 or 1): whether the material has a normal map and a
// base-colour texture (medusa::material_defines).
#include "common/common.glsl"

#if !defined(MATERIAL_NORMAL_MAP) || !defined(MATERIAL_BASE_COLOR_MAP)
#error "MATERIAL_NORMAL_MAP and MATERIAL_BASE_COLOR_MAP (0 or 1) must be defined: medusa::material_defines"
#endif

layout(location = 0) in vec3 worldPos;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 worldTangent;
layout(location = 0) out vec4 outColor;

vec3 shading_normal(vec2 duvdx, vec2 duvdy)
{
    vec3 N = normalize(worldNormal);
    if (MATERIAL_NORMAL_MAP == 0) return N;
    vec3 T = tangent_along(N, worldTangent.xyz);
    vec3 B = cross(N, T) * worldTangent.w;
    vec3 t = texture_anisotropic(normalTexture, uv, duvdx, duvdy).xyz * 2.0 - 1.0;
    return normalize(T * t.x + B * t.y + N * t.z);
}

void main()
{
    vec2 duvdx = dFdx(uv), duvdy = dFdy(uv);
    vec3 albedo = MATERIAL_ALBEDO(texture_anisotropic(baseColorTexture, uv, duvdx, duvdy));
    float roughness = clamp(object.roughness, 0.05, 1.0);
    float F0 = object.specularF0;
    vec3 N = shading_normal(duvdx, duvdy);
    vec3 V = normalize(frame.cameraPosition - worldPos);
    float exponent = 2.0 / (roughness * roughness * roughness * roughness) - 2.0;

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
        float shadow = light_shadow(i, keyShadow);
        color += radiance * NdotL * shadow * (albedo * (1.0 - F) / PI + vec3(spec));
    }
    float NdotV = max(dot(N, V), 0.0);
    float Fv = fresnel_schlick(NdotV, F0);
    color += albedo * environment_diffuse(N) * (1.0 - Fv);
    color += environment_radiance(reflect(-V, N), roughness) * Fv;
    outColor = vec4(color, 1.0);
}
