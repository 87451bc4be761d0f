#version 460
// The test technique: every "flat" object emits its material's colour times the option's gain.
#include "common/common.glsl"
#include "flat_shared.h"

layout(push_constant) uniform FlatPushBlock { FlatPush pc; };

layout(location = 0) out vec4 outColor;

void main() { outColor = vec4(pc.emission * pc.gain, 1.0); }
