#version 460
// The skin mesh unwrapped into texture space: each texel of the target is the surface point with
// that UV. The viewport (the used sub-rectangle) maps texture space [0, 1] onto it; UV [0, 1] lands
// inside its border (skin.texspaceBorder). Only where each vertex lands is needed here: this pass
// records which triangle covers each texel (skin_triangles.frag), and the lighting pass rebuilds
// the point from that triangle's vertices. Seam copies (passes/skin/seam_gutter.h) are drawn as
// instance 1, with their unfolded uv, which places them beside the chart edge they continue.
#include "skin_shared.h"

layout(push_constant) uniform SkinPushBlock { SkinPush skin; };

layout(location = 2) in vec2 inTexspaceUV;  // the mesh's own uv, or a seam copy's unfolded uv

layout(location = 0) flat out uint seamCopy;

void main()
{
    seamCopy = uint(gl_InstanceIndex);
    vec2 texspace = skin_texspace(inTexspaceUV, skin.texspaceBorder);
    gl_Position = vec4(texspace * 2.0 - 1.0, 0.0, 1.0);
}
