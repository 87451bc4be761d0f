#version 460
// The environment cube map behind everything: drawn at the far plane where nothing else was.
#include "common/common.glsl"

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 outColor;

void main()
{
    vec4 far = frame.invViewProj * vec4(uv * 2.0 - 1.0, 1.0, 1.0);
    vec3 dir = normalize(far.xyz / far.w - frame.cameraPosition);
    outColor = vec4(textureLod(environment, dir, 0.0).rgb * frame.environmentIntensity, 1.0);
}
