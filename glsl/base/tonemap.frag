#version 460
// HDR scene radiance to display: exposure and a filmic curve (Narkowicz's ACES fit). The output
// attachment is an sRGB format, so the hardware applies the sRGB encoding.
#include "base_shared.h"

layout(set = 0, binding = TONEMAP_BINDING_SOURCE) uniform sampler2D hdr;
layout(push_constant) uniform TonemapPushBlock { TonemapPush params; };
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 outColor;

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
