// Bump mapping from one or two displacement maps, three forms selectable at run time
// (docs/bump.md). Include after common/common.glsl.
//
// Dispatcher (what a material calls; call it in uniform control flow: it takes derivatives):
//   vec3 bumped_normal(vec2 uv, vec3 worldPos, vec3 worldNormal, vec4 worldTangent)
//   vec3 bumped_normal_grad(...): the same with the derivatives of uv and worldPos given
//     The form (BUMP_FORM: BUMP_SCREEN_SPACE / BUMP_SURFACE_GRADIENT / BUMP_NORMAL_MAP,
//     bump_shared.h) and the number of height maps (BUMP_MAPS, 0-2) are preprocessor
//     defines, one pipeline per pair (medusa::bump_defines, passes/bump/bump.h): lavapipe
//     evaluates both sides of a branch, so a form or a map count read at run time would pay for
//     the texture taps of every form and both maps. Reads set BUMP_SET (default 2; define it
//     before the include to move it), filled per object by medusa::BumpSets
//     (passes/bump/bump_sets.h): the height maps and the world displacement of each, the world
//     size of one UV unit, and the normal maps derived from the same heights. Two displacement
//     maps of one size arrive summed into one height map (BumpSets); otherwise several maps add
//     their height differences (or surface gradients, or slopes).
// Building blocks (pure functions):
//   vec2 bump_height_differences(sampler2D h, vec2 uv, vec2 duvdx, vec2 duvdy)
//   vec2 bump_normal_slope(sampler2D slopeMap, vec2 uv, vec2 duvdx, vec2 duvdy)
//   vec3 bump_screen_space(vec2 duvdx, vec2 duvdy, vec2 dH, vec2 uvWorld, vec3 N, vec3 T, vec3 B)
//   vec3 bump_surface_gradient(vec3 dPdx, vec3 dPdy, vec2 dH, vec3 N)
//   vec3 bump_normal_map(vec2 slope, vec3 N, vec3 T, vec3 B)
// T, B, N: unit world frame with T along +u and B = cross(N, T) * w along -v (glTF).
#ifndef MEDUSA_BUMP_GLSL
#define MEDUSA_BUMP_GLSL

#include "bump/bump_shared.h"

layout(set = BUMP_SET, binding = BUMP_BINDING_UNIFORMS) uniform BumpBlock { BumpUniforms bump; };
layout(set = BUMP_SET, binding = BUMP_BINDING_NORMAL0) uniform sampler2D bumpNormal0;  // slope maps
layout(set = BUMP_SET, binding = BUMP_BINDING_NORMAL1) uniform sampler2D bumpNormal1;
layout(set = BUMP_SET, binding = BUMP_BINDING_HEIGHT0) uniform sampler2D bumpHeight0;  // height maps
layout(set = BUMP_SET, binding = BUMP_BINDING_HEIGHT1) uniform sampler2D bumpHeight1;

// h(uv + dFdx(uv)) - h(uv) and h(uv + dFdy(uv)) - h(uv): the talk's three taps, all at the
// footprint's LOD so that the differences do not mix mip levels.
vec2 bump_height_differences(sampler2D h, vec2 uv, vec2 duvdx, vec2 duvdy)
{
    float h0 = textureGrad(h, uv, duvdx, duvdy).r;
    float hx = textureGrad(h, uv + duvdx, duvdx, duvdy).r;
    float hy = textureGrad(h, uv + duvdy, duvdx, duvdy).r;
    return vec2(hx - h0, hy - h0);
}

// The cross product of the pixel's two edges over the height field, in UV axes scaled to world
// units. cross(a, b) = det * (-h_u, -h_v, 1); sign(det) keeps it out of the surface whichever way
// the UVs wind (Vulkan y-down with glTF v-down gives det > 0, a mirrored island det < 0).
vec3 bump_screen_space(vec2 duvdx, vec2 duvdy, vec2 dH, vec2 uvWorld, vec3 N, vec3 T, vec3 B)
{
    float det = duvdx.x * duvdy.y - duvdy.x * duvdx.y;
    if (det == 0.0) return N;
    vec3 a = vec3(duvdx * uvWorld, dH.x);
    vec3 b = vec3(duvdy * uvWorld, dH.y);
    vec3 n = sign(det) * cross(a, b);
    // Axes: u along T, v along -B.
    return normalize(n.x * T - n.y * B + n.z * N);
}

// The world length of one UV unit along u and along v at this pixel: dP/du and dP/dv from the
// screen derivatives of the position and of the UVs (inverting their 2x2 Jacobian). The mesh's
// parametrization stretches differently over its parts; one scale per object would bump some
// parts more than others. The object's mean where the UVs do not vary across the pixel.
vec2 bump_local_uv_world(vec3 dPdx, vec3 dPdy, vec2 duvdx, vec2 duvdy)
{
    float det = duvdx.x * duvdy.y - duvdy.x * duvdx.y;
    if (det == 0.0) return vec2(bump.uvWorldU, bump.uvWorldV);
    vec3 dPdu = (dPdx * duvdy.y - dPdy * duvdx.y) / det;
    vec3 dPdv = (dPdy * duvdx.x - dPdx * duvdy.x) / det;
    return vec2(length(dPdu), length(dPdv));
}

// Mikkelsen 2010: tangent-free, from screen derivatives of position and of the world height.
vec3 bump_surface_gradient(vec3 dPdx, vec3 dPdy, vec2 dH, vec3 N)
{
    vec3 R1 = cross(dPdy, N);
    vec3 R2 = cross(N, dPdx);
    float det = dot(dPdx, R1);
    if (det == 0.0) return N;
    return normalize(abs(det) * N - sign(det) * (dH.x * R1 + dH.y * R2));
}

// Tangent-space world slope (n.xy / n.z of a normal map, summed over maps) to a world normal.
vec3 bump_normal_map(vec2 slope, vec3 N, vec3 T, vec3 B)
{
    return normalize(slope.x * T + slope.y * B + N);
}

// The slope map's tangent-space slopes per UV unit (passes/bump/bump_sets.cpp). A texel's u slope
// belongs half a texel further along u, its v slope half a texel along v: two taps, shifted back.
vec2 bump_normal_slope(sampler2D slopeMap, vec2 uv, vec2 duvdx, vec2 duvdy)
{
    vec2 half_texel = 0.5 / vec2(textureSize(slopeMap, 0));
    return vec2(textureGrad(slopeMap, uv - vec2(half_texel.x, 0.0), duvdx, duvdy).r,
                textureGrad(slopeMap, uv - vec2(0.0, half_texel.y), duvdx, duvdy).g);
}

// The dispatcher exists where BUMP_FORM and BUMP_MAPS are defined (a shader that includes this
// file without bumping needs neither).
#if defined(BUMP_FORM) && defined(BUMP_MAPS)

// bumped_normal with the derivatives of uv and worldPos per pixel along x and y given: the
// texture-space lighting pass reconstructs them per triangle, having no quad of the triangle to
// take them from. Any control flow.
vec3 bumped_normal_grad(vec2 uv, vec2 duvdx, vec2 duvdy, vec3 dPdx, vec3 dPdy, vec3 worldNormal, vec4 worldTangent)
{
    const uint form = BUMP_FORM, count = BUMP_MAPS;
    vec3 N = normalize(worldNormal);
    vec3 T = tangent_along(N, worldTangent.xyz);
    vec3 B = cross(N, T) * worldTangent.w;
    if (count == 0u) return N;
    duvdx = safe_uv_gradient(duvdx);
    duvdy = safe_uv_gradient(duvdy);
    vec2 uvWorld = bump_local_uv_world(dPdx, dPdy, duvdx, duvdy);
    if (form == BUMP_NORMAL_MAP) {
        // Slopes per UV unit, to world slopes with this pixel's UV-to-world scale.
        vec2 slope = bump_normal_slope(bumpNormal0, uv, duvdx, duvdy);
        if (count > 1u) slope += bump_normal_slope(bumpNormal1, uv, duvdx, duvdy);
        return bump_normal_map(slope / uvWorld, N, T, B);
    }
    vec2 dH = bump.height0 * bump_height_differences(bumpHeight0, uv, duvdx, duvdy);
    if (count > 1u) dH += bump.height1 * bump_height_differences(bumpHeight1, uv, duvdx, duvdy);
    if (form == BUMP_SURFACE_GRADIENT) return bump_surface_gradient(dPdx, dPdy, dH, N);
    return bump_screen_space(duvdx, duvdy, dH, uvWorld, N, T, B);
}

vec3 bumped_normal(vec2 uv, vec3 worldPos, vec3 worldNormal, vec4 worldTangent)
{
    return bumped_normal_grad(uv, dFdx(uv), dFdy(uv), dFdx(worldPos), dFdy(worldPos), worldNormal, worldTangent);
}

#endif

#endif
