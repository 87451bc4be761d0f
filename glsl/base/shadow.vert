#version 460
// Depth-only rendering from the key light.
#include "common/common.glsl"

layout(location = 0) in vec3 inPosition;

void main()
{
    gl_Position = frame.shadowViewProj * object.model * vec4(inPosition, 1.0);
}
