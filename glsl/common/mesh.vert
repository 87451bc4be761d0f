#version 460
// The mesh vertex shader shared by screen-space passes: world position, normal, tangent and UV.
#include "common/common.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUV;
layout(location = 3) in vec4 inTangent;

layout(location = 0) out vec3 worldPos;
layout(location = 1) out vec3 worldNormal;
layout(location = 2) out vec2 uv;
layout(location = 3) out vec4 worldTangent;

void main()
{
    vec4 world = object.model * vec4(inPosition, 1.0);
    worldPos = world.xyz;
    worldNormal = normalize(mat3(object.normalMatrix) * inNormal);
    worldTangent = vec4(normalize(mat3(object.model) * inTangent.xyz), inTangent.w);
    uv = inUV;
    gl_Position = frame.viewProj * world;
}
