// Anisotropic filtering in the shader (no descriptors of its own: glsl/common/filter_probe.comp
// tests it on its own).
#ifndef MEDUSA_TEXTURE_ANISOTROPIC_GLSL
#define MEDUSA_TEXTURE_ANISOTROPIC_GLSL

// A UV derivative fit to sample with: finite and at most one UV unit per pixel. A pixel's centre
// extrapolated past a sliver triangle (multisampling shades pixels the centre of which the triangle
// misses) can give inf or NaN; lavapipe's anisotropic sampling loops without end on such
// gradients, even in lanes that a branch masks off.
vec2 safe_uv_gradient(vec2 g)
{
    return mix(clamp(g, vec2(-1.0), vec2(1.0)), vec2(0.0), bvec2(isnan(g.x), isnan(g.y)));
}

// Anisotropic filtering in the shader, through a trilinear sampler: up to ANISO_TAPS trilinear taps
// spread along the major axis of the pixel's footprint (duvdx, duvdy), each filtering its share of
// that axis, so the footprint is filtered to at most ANISO_TAPS:1 like a hardware anisotropic
// filter of that limit. lavapipe's own anisotropic filter is an elliptical weighted average over
// the footprint's bounding box and costs several of these taps on every lookup (docs/benchmark.md,
// "Anisotropic filtering in the shader").
const int ANISO_TAPS = 4;

vec4 texture_anisotropic(sampler2D s, vec2 uv, vec2 duvdx, vec2 duvdy)
{
    duvdx = safe_uv_gradient(duvdx);
    duvdy = safe_uv_gradient(duvdy);
    vec2 size = vec2(textureSize(s, 0));
    float lx = length(duvdx * size), ly = length(duvdy * size);
    vec2 major = lx > ly ? duvdx : duvdy, minor = lx > ly ? duvdy : duvdx;
    float ratio = max(lx, ly) / min(lx, ly);
    // A zero footprint (0 / 0) takes one tap.
    int taps = ratio > 1.0 ? int(min(ceil(ratio), float(ANISO_TAPS))) : 1;
    vec2 step = major / float(taps);
    // Always ANISO_TAPS lookups, the ones past `taps` weighed out: a loop of constant count is
    // unrolled, and on lavapipe texture lookups inside a loop of varying count cost more than the
    // lookups this skips (forward x0.95 at one sample, docs/benchmark.md).
    vec4 sum = vec4(0.0);
    for (int i = 0; i < ANISO_TAPS; ++i) {
        vec4 tap = textureGrad(s, uv + step * (float(i) + 0.5 - 0.5 * float(taps)), step, minor);
        sum += i < taps ? tap : vec4(0.0);
    }
    return sum / float(taps);
}

#endif
