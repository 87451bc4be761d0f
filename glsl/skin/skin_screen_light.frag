#version 460
// The screen method's irradiance (skin_screen_light_pass): what the texture-space lighting pass
// computes per texel, drawn in screen space (rgb; alpha 1 marks skin), and the view depth (world
// units) its blur weighs neighbours by.
#include "skin_common.glsl"

layout(location = 0) in vec3 worldPos;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 worldTangent;
layout(location = 0) out vec4 outIrradiance;
layout(location = 1) out float outViewDepth;

void main()
{
    outViewDepth = -(frame.view * vec4(worldPos, 1.0)).z;
    vec3 N = skin_normal(uv, worldPos, worldNormal, worldTangent);
    vec3 albedo = MATERIAL_ALBEDO(texture(baseColorTexture, uv));
    outIrradiance = vec4(skin_irradiance(worldPos, normalize(worldNormal), N, albedo), 1.0);
}
