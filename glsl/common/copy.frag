#version 460
// The bench's copy reference: each pixel fetches one texel of a same-sized source and writes it.
layout(set = 0, binding = 0) uniform sampler2D source;
layout(location = 0) out vec4 outColor;

void main()
{
    outColor = texelFetch(source, ivec2(gl_FragCoord.xy), 0);
}
