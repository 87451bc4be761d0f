#version 460
// The skin in screen space: the six blurred irradiances weighted per channel (each divided by its
// blurred coverage, so empty texels across seams do not darken it), the post-scatter albedo, the
// energy left after the specular at the view, plus the Kelemen/Szirmay-Kalos specular.
// With SKIN_SCREEN_DIFFUSE (the screen method): the diffuse is the screen-space blurred irradiance
// at this pixel instead (skin_screen_blur.frag; the kernel's weights already sum the profile).
#include "skin_common.glsl"

#ifdef SKIN_SCREEN_DIFFUSE
layout(set = SKIN_SET, binding = SKIN_BINDING_SCREEN_DIFFUSE) uniform sampler2D screenDiffuse;
layout(set = SKIN_SET, binding = SKIN_BINDING_SCREEN_DEPTH) uniform sampler2D screenDepth;  // view depth, 0 off skin

// The blurred irradiance of this fragment's surface point. The screen targets hold one surface per
// pixel (the nearest at its centre) while the composite shades every sample, so where a pixel
// straddles two skin surfaces (an ear's rim before the head, a fold) or the skin's silhouette, the
// pixel's own value may belong to another surface: if its view depth is off this fragment's by more
// than a millimetre or two pixels' width, the pixel of the 3x3 around it whose depth is nearest is
// taken instead.
vec3 screen_diffuse(float viewDepth)
{
    ivec2 p = ivec2(gl_FragCoord.xy), size = textureSize(screenDiffuse, 0), last = size - 1;
    float focalPx = 0.5 * float(size.y) * abs(frame.proj[1][1]);
    float sameSurface = max(1.0 / skin.mmPerUnit, 2.0 * viewDepth / focalPx);
    float here = texelFetch(screenDepth, p, 0).r;
    if (here > 0.0 && abs(here - viewDepth) <= sameSurface) return texelFetch(screenDiffuse, p, 0).rgb;
    vec3 best = vec3(0.0);
    float bestGap = 1e30;
    for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x) {
            ivec2 q = clamp(p + ivec2(x, y), ivec2(0), last);
            float d = texelFetch(screenDepth, q, 0).r;
            if (d > 0.0 && abs(d - viewDepth) < bestGap) {
                bestGap = abs(d - viewDepth);
                best = texelFetch(screenDiffuse, q, 0).rgb;
            }
        }
    return best;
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
    vec3 diffuse = screen_diffuse(-(frame.view * vec4(worldPos, 1.0)).z);
#else
    float scale = skin.detailScale, half_texel = 0.5 / float(skin.targetSize);
    vec2 coord = clamp(skin_texspace(uv, skin.texspaceBorder) * scale, vec2(half_texel), vec2(scale - half_texel));

    vec3 diffuse = SKIN_WEIGHTS[0] * blurred_irradiance(blurred0, coord) + SKIN_WEIGHTS[1] * blurred_irradiance(blurred1, coord) +
                   SKIN_WEIGHTS[2] * blurred_irradiance(blurred2, coord) + SKIN_WEIGHTS[3] * blurred_irradiance(blurred3, coord) +
                   SKIN_WEIGHTS[4] * blurred_irradiance(blurred4, coord) + SKIN_WEIGHTS[5] * blurred_irradiance(blurred5, coord);
#endif
    vec3 albedo = MATERIAL_ALBEDO(texture(baseColorTexture, uv));
    float NdotV = max(dot(N, V), 0.0);
    vec3 color = diffuse * pow(albedo, vec3(1.0 - mixRatio)) * (1.0 - rhoS * skin_rhod(NdotV, m)) / PI;

    float keyShadow = skin_key_shadow(worldPos, Ng, true);
    for (int i = 0; i < SCENE_LIGHTS; ++i) {
        vec3 L, radiance;
        light_at(i, worldPos, L, radiance);
        color += radiance * light_shadow(i, keyShadow) * skin_specular(N, L, V, m, rhoS);
    }
    color += environment_radiance(reflect(-V, N), m) * rhoS * skin_rhod(NdotV, m);
    outColor = vec4(color, 1.0);
}
