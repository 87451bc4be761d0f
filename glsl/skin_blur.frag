#version 460
// One direction of one step of the skin blur chain: 7 taps spaced sigma (world units) * stretch
// along u or v, clamped to the used sub-rectangle. RGBA is blurred alike: alpha, the coverage,
// is the denominator of the normalized convolution the composite divides by (the seam mask).
layout(set = 0, binding = 0) uniform sampler2D source;
layout(set = 0, binding = 1) uniform sampler2D stretchMap;  // nearest

layout(push_constant) uniform BlurPush {
    vec4 step;     // xy direction (1,0) or (0,1), z sigma in world units (spacing-corrected), w detail scale
    vec4 weights;  // taps 0, +-1, +-2, +-3
    vec4 info;     // x 1 / target size
} blur;

layout(location = 0) out vec4 outColor;

void main()
{
    float invSize = blur.info.x, scale = blur.step.w;
    vec2 coord = gl_FragCoord.xy * invSize;
    float stretch = dot(texture(stretchMap, coord).rg, blur.step.xy);
    vec2 delta = blur.step.xy * (blur.step.z * stretch * scale);  // UV spacing * scale = target coordinates
    vec2 lo = vec2(0.5 * invSize), hi = vec2(scale - 0.5 * invSize);
    vec4 sum = blur.weights.x * texture(source, coord);
    for (int k = 1; k <= 3; ++k) {
        float w = blur.weights[k];
        sum += w * (texture(source, clamp(coord + float(k) * delta, lo, hi)) +
                    texture(source, clamp(coord - float(k) * delta, lo, hi)));
    }
    outColor = sum;
}
