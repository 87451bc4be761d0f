#version 460
// One skin surface seen from the key light, with the light matrix fitted to that surface: its
// depth, and (for skin_shadow.frag) its world position and normal.
#include "common/common.glsl"
#include "skin_shared.h"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 0) out vec3 worldPos;
layout(location = 1) out vec3 worldNormal;
layout(push_constant) uniform SkinShadowPushBlock { SkinShadowPush push; };

void main()
{
    vec4 world = object.model * vec4(inPosition, 1.0);
    worldPos = world.xyz;
    worldNormal = normalize(mat3(object.normalMatrix) * inNormal);
    gl_Position = push.lightViewProj * world;
}
