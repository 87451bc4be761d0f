#version 460
// Which triangle covers each texel of texture space: 0 none, else (triangle << 1 | seam copy) + 1.
// The lighting pass then shades each covered texel once. Lit here, the bust's small triangles
// (a few texels each) had lavapipe shade every 4x4 block they touch (docs/skin.md, "Lighting
// texture space once per texel").
#include "skin_shared.h"

layout(location = 0) flat in uint seamCopy;
layout(location = 0) out uint outTriangle;

void main()
{
    outTriangle = ((uint(gl_PrimitiveID) << 1) | seamCopy) + 1u;
}
