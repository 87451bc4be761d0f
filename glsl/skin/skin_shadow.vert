#version 460
// Depth of one skin surface from the key light, with the light matrix fitted to that surface.
#include "common/common.glsl"
#include "skin_shared.h"

layout(location = 0) in vec3 inPosition;
layout(push_constant) uniform SkinShadowPushBlock { SkinShadowPush push; };

void main()
{
    gl_Position = push.lightViewProj * object.model * vec4(inPosition, 1.0);
}
