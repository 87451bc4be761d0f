#version 460
// The skin mesh unwrapped into texture space: each texel of the target is the surface point with
// that UV. The viewport (the used sub-rectangle) maps texture space [0, 1] onto it; UV [0, 1] lands
// inside its border (skin.texspaceBorder). Seam copies (passes/skin/seam_gutter.h) come with their
// own uv for the material and an unfolded one that places them beside the chart edge they continue.
#include "common/common.glsl"
#include "skin_shared.h"

layout(push_constant) uniform SkinPushBlock { SkinPush skin; };

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUV;
layout(location = 3) in vec4 inTangent;
layout(location = 4) in vec2 inTexspaceUV;  // the mesh's own uv, or a seam copy's unfolded uv

layout(location = 0) out vec3 worldPos;
layout(location = 1) out vec3 worldNormal;
layout(location = 2) out vec2 uv;
layout(location = 3) out vec4 worldTangent;

void main()
{
    worldPos = (object.model * vec4(inPosition, 1.0)).xyz;
    worldNormal = normalize(mat3(object.normalMatrix) * inNormal);
    worldTangent = vec4(normalize(mat3(object.model) * inTangent.xyz), inTangent.w);
    uv = inUV;
    vec2 texspace = skin_texspace(inTexspaceUV, skin.texspaceBorder);
    gl_Position = vec4(texspace * 2.0 - 1.0, 0.0, 1.0);
}
