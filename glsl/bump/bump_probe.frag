#version 460
// Test probe: writes the bumped world normal of bump.glsl's dispatcher for the form it is
// compiled with (BUMP_FORM, BUMP_MAPS).
#include "common/common.glsl"
#include "bump.glsl"

layout(location = 0) in vec3 worldPos;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 worldTangent;
layout(location = 0) out vec4 outNormal;

void main()
{
    outNormal = vec4(bumped_normal(uv, worldPos, worldNormal, worldTangent), 1.0);
}
