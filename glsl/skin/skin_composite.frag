#version 460
// The skin in screen space: the six blurred irradiances weighted per channel (each divided by its
// blurred coverage, so empty texels across seams do not darken it), the post-scatter albedo, the
// energy left after the specular at the view, plus the Kelemen/Szirmay-Kalos specular.
// With SKIN_SCREEN_DIFFUSE (the screen method): the diffuse is the screen-space blurred irradiance
// at this pixel instead (skin_screen_blur.frag; the kernel's weights already sum the profile).
#include "skin_common.glsl"

#ifdef SKIN_SCREEN_DIFFUSE
layout(set = SKIN_SET, binding = SKIN_BINDING_BLURRED + 0) uniform sampler2D screenDiffuse;

// The blurred irradiance at this pixel; at a silhouette, where the pixel's centre missed the skin
// but a sample hit it, the mean of the neighbours that are skin.
vec3 screen_diffuse()
{
    ivec2 p = ivec2(gl_FragCoord.xy), last = textureSize(screenDiffuse, 0) - 1;
    vec4 here = texelFetch(screenDiffuse, p, 0);
    if (here.a > 0.5) return here.rgb;
    vec4 sum = vec4(0.0);
    for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x) {
            vec4 n = texelFetch(screenDiffuse, clamp(p + ivec2(x, y), ivec2(0), last), 0);
            if (n.a > 0.5) sum += vec4(n.rgb, 1.0);
        }
    return sum.a > 0.0 ? sum.rgb / sum.a : vec3(0.0);
}
#else
layout(set = SKIN_SET, binding = SKIN_BINDING_BLURRED + 0) uniform sampler2D blurred0;
layout(set = SKIN_SET, binding = SKIN_BINDING_BLURRED + 1) uniform sampler2D blurred1;
layout(set = SKIN_SET, binding = SKIN_BINDING_BLURRED + 2) uniform sampler2D blurred2;
layout(set = SKIN_SET, binding = SKIN_BINDING_BLURRED + 3) uniform sampler2D blurred3;
layout(set = SKIN_SET, binding = SKIN_BINDING_BLURRED + 4) uniform sampler2D blurred4;
layout(set = SKIN_SET, binding = SKIN_BINDING_BLURRED + 5) uniform sampler2D blurred5;

// Blurred irradiance over blurred coverage (or the plain blur with the seam mask off).
vec3 blurred_irradiance(sampler2D target, vec2 coord)
{
    vec4 b = texture(target, coord);
    if (skin.seamMask == 0u) return b.rgb;
    return b.a > 1e-4 ? b.rgb / b.a : vec3(0.0);
}
#endif

layout(location = 0) in vec3 worldPos;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 worldTangent;
layout(location = 0) out vec4 outColor;

void main()
{
    vec3 N = skin_normal(uv, worldPos, worldNormal, worldTangent);
    vec3 Ng = normalize(worldNormal);
    vec3 V = normalize(frame.cameraPosition - worldPos);
    float mixRatio = skin.mixRatio, m = skin.roughness, rhoS = skin.rhoS;
#ifdef SKIN_SCREEN_DIFFUSE
    vec3 diffuse = screen_diffuse();
#else
    float scale = skin.detailScale, half_texel = 0.5 / float(skin.targetSize);
    vec2 coord = clamp(skin_texspace(uv, skin.texspaceBorder) * scale, vec2(half_texel), vec2(scale - half_texel));

    vec3 diffuse = SKIN_WEIGHTS[0] * blurred_irradiance(blurred0, coord) + SKIN_WEIGHTS[1] * blurred_irradiance(blurred1, coord) +
                   SKIN_WEIGHTS[2] * blurred_irradiance(blurred2, coord) + SKIN_WEIGHTS[3] * blurred_irradiance(blurred3, coord) +
                   SKIN_WEIGHTS[4] * blurred_irradiance(blurred4, coord) + SKIN_WEIGHTS[5] * blurred_irradiance(blurred5, coord);
#endif
    vec3 albedo = object.baseColor * texture(baseColorTexture, uv).rgb;
    float NdotV = max(dot(N, V), 0.0);
    vec3 color = diffuse * pow(albedo, vec3(1.0 - mixRatio)) * (1.0 - rhoS * skin_rhod(NdotV, m)) / PI;

    for (int i = 0; i < int(frame.lightCount); ++i) {
        vec3 L, radiance;
        light_at(i, worldPos, L, radiance);
        float shadow = 1.0;
        if (frame.lights[i].isKey != 0u) shadow = skin_key_shadow(worldPos, Ng, 1);
        color += radiance * shadow * skin_specular(N, L, V, m, rhoS);
    }
    color += environment_radiance(reflect(-V, N), m) * rhoS * skin_rhod(NdotV, m);
    outColor = vec4(color, 1.0);
}
