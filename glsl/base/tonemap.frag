#version 460
// HDR scene radiance to display: exposure and a filmic curve (Narkowicz's ACES fit). The output
// attachment is an sRGB format, so the hardware applies the sRGB encoding.
// TONEMAP_SOURCE_UINT (the demo's image viewer showing an integer image, such as the skin's
// triangle ids): each value gets a colour of its own, 0 black.
#include "base_shared.h"

layout(push_constant) uniform TonemapPushBlock { TonemapPush params; };
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 outColor;

#ifdef TONEMAP_SOURCE_UINT
layout(set = 0, binding = TONEMAP_BINDING_SOURCE) uniform usampler2D ids;

// A well-mixed hash (lowbias32), so that neighbouring ids get unrelated colours.
uint hash(uint x)
{
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    return x ^ (x >> 16);
}

void main()
{
    uint id = texture(ids, uv).r;
    uint h = hash(id);
    vec3 colour = vec3(uvec3(h, h >> 8, h >> 16) & 255u) / 255.0;
    outColor = vec4(id == 0u ? vec3(0.0) : 0.25 + 0.75 * colour, 1.0);
}
#else
layout(set = 0, binding = TONEMAP_BINDING_SOURCE) uniform sampler2D hdr;

vec3 aces(vec3 x)
{
    return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

void main()
{
    vec4 value = texture(hdr, uv);
    if (params.showRaw != 0u) {  // an intermediate image, shown as it is
        outColor = vec4(clamp(abs(value.rgb), 0.0, 1.0), 1.0);
        return;
    }
    outColor = vec4(aces(value.rgb * params.exposure), 1.0);
}
#endif
