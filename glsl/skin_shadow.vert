#version 460
// Depth of one skin surface from the key light, with the light matrix fitted to that surface.
#include "common.glsl"

layout(location = 0) in vec3 inPosition;
layout(push_constant) uniform Push { mat4 lightViewProj; } push;

void main()
{
    gl_Position = push.lightViewProj * object.model * vec4(inPosition, 1.0);
}
