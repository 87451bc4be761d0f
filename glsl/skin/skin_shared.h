// The skin technique's GPU contract, shared by passes/skin/*.cpp and glsl/skin/*: the diffusion
// profile, the push constants of the texture-space lighting, composite and blur shaders, and
// their binding numbers (docs/techniques.md section 1, docs/skin.md).
#ifndef MEDUSA_SKIN_SHARED_H
#define MEDUSA_SKIN_SHARED_H

#ifdef __cplusplus
#include "glsl/shared_types.h"
#else
#include "shared_types.h"
#endif

// The six-Gaussian profile: variance in mm^2 of each Gaussian and its RGB weight (each channel
// sums to 1). d'Eon and Luebke, GPU Gems 3 chapter 14.
#define SKIN_GAUSSIANS 6
#define SKIN_PROFILE_VARIANCES 0.0064, 0.0484, 0.187, 0.567, 1.99, 7.41
#define SKIN_PROFILE_WEIGHTS                                                                                           \
    vec3(0.233, 0.455, 0.649), vec3(0.100, 0.336, 0.344), vec3(0.118, 0.198, 0.0), vec3(0.113, 0.007, 0.007),          \
        vec3(0.358, 0.004, 0.0), vec3(0.078, 0.0, 0.0)

// Set 3 of the lighting and composite shaders (sets 0-2: frame, material, bump).
#define SKIN_SET 3
#define SKIN_BINDING_FACIAL_SHADOW 0   // compare sampler
#define SKIN_BINDING_FACIAL_DEPTH 1    // the same map, raw depth
#define SKIN_BINDING_FACIAL_ENTRY 2    // N.L where the key light enters the surface (skin_shadow.frag)
#define SKIN_BINDING_BECKMANN 3        // P(N.H, m)
#define SKIN_BINDING_RHOD 4            // rhodTex(cos, m)
#define SKIN_BINDING_BLURRED 5         // composite: the six blurred irradiances at 5..10
#define SKIN_BINDING_SCREEN_DIFFUSE 5  // screen method's composite: the blurred irradiance ...
#define SKIN_BINDING_SCREEN_DEPTH 6    // ... and the view depth of the screen light pass

// Set 4 of the texture-space geometry shader (skin_geometry.frag): which triangle covers each texel
// (skin_triangles.frag) and the vertices the texel's surface point is rebuilt from.
#define SKIN_TRIANGLE_SET 4
#define SKIN_TRIANGLE_BINDING_IDS 0            // R32_UINT: 0 none, else (triangle << 1 | seam copy) + 1
#define SKIN_TRIANGLE_BINDING_VERTICES 1       // the mesh's vertices at the frame's time (Vertex)
#define SKIN_TRIANGLE_BINDING_INDICES 2        // the mesh's index buffer
#define SKIN_TRIANGLE_BINDING_COPY_SOURCE 3    // the seam copies: the mesh vertex of each, three per triangle
#define SKIN_TRIANGLE_BINDING_COPY_TEXSPACE 4  // where each copy vertex lands (Vertex, only uv)

// Set 4 of the texture-space lighting shader (skin_lighting.frag): the surface point of each texel
// (skin_geometry.frag), read with texelFetch.
#define SKIN_GEOMETRY_SET 4
#define SKIN_GEOMETRY_BINDING_POSITION 0  // RGBA32F: world position, alpha 1 on covered texels
#define SKIN_GEOMETRY_BINDING_NORMALS 1   // RGBA16F: the interpolated and the shading normal, octahedral
#define SKIN_GEOMETRY_BINDING_ALBEDO 2    // RGBA16F: the albedo (rgb)

// Set 0 of the blur shader.
#define SKIN_BLUR_BINDING_SOURCE 0
#define SKIN_BLUR_BINDING_STRETCH 1  // nearest
#define SKIN_BLUR_BINDING_SPACING 2  // uniform buffer: the tap spacing table (blur_spacing_table())
// The spacing table: the 7-tap spacing (texels) for sigma = 1 + i / SKIN_BLUR_SPACING_STEPS texels,
// i = 0 .. SKIN_BLUR_SPACING_ENTRIES - 1, packed four to a vec4.
#define SKIN_BLUR_SPACING_ENTRIES 2048
#define SKIN_BLUR_SPACING_STEPS 64

// Set 0 of the screen method's blur shader (skin_screen_blur.frag).
#define SKIN_SCREEN_BINDING_SOURCE 0  // irradiance, linear
#define SKIN_SCREEN_BINDING_DEPTH 1   // view depth, nearest (0: not skin)
#define SKIN_SCREEN_BINDING_KERNEL 2  // uniform buffer: SKIN_SCREEN_MAX_TAPS vec4 (rgb weight, offset mm)
#define SKIN_SCREEN_MAX_TAPS 25

GPU_SHARED_BEGIN

GPU_CONST float SKIN_F0 = 0.028;        // Schlick F0 of skin (index of refraction 1.4)
GPU_CONST float SKIN_LUT_MIN_M = 0.05;  // the specular tables' lowest Beckmann roughness

// Push constants of glsl/skin/skin_triangles.frag, skin_lighting.frag, skin_screen_light.frag and
// skin_composite.frag, one set per surface.
struct SkinPush {
    mat4 facialViewProj;  // the key light's matrix fitted to this skin surface
    float mmPerUnit;      // millimetres per world unit
    float mixRatio;       // share of the albedo applied before the blur
    float roughness;      // Beckmann m
    float rhoS;           // specular intensity
    float translucency;   // 0..1: light through thin parts
    float detailScale;    // used texels / target size
    float lightNear;      // facial light's depth range, world units
    float lightFar;
    uint lightOrthographic;    // 1: directional key light
    uint facialShadowPresent;  // 0: the scene has no key light
    uint pad0;                 // (the bump form is a define: glsl/bump/bump.glsl)
    uint texels;               // texels a side in use
    float normalOffset;        // world offset along the normal before the facial shadow lookup
    uint targetSize;           // texels a side of every texture-space target
    uint seamMask;             // 1: divide by the blurred coverage
    float texspaceBorder;      // UV [0, 1] lands on [b, 1 - b] of the used texels (seam_gutter.h)
};

// Push constants of glsl/skin/skin_shadow.vert.
struct SkinShadowPush {
    mat4 lightViewProj;  // the key light fitted to the surface
};

// Push constants of glsl/skin/skin_blur.frag, one direction of one blur step.
struct SkinBlurPush {
    vec4 tapWeights;        // the 7-tap kernel: taps 0, +-1, +-2, +-3
    float kernelVariance;   // its variance in tap^2 (sum w k^2 / sum w)
    float kernelWeightSum;  // w0 + 2 (w1 + w2 + w3)
    float directionU;       // (1, 0): along u, (0, 1): along v
    float directionV;
    float sigmaWorld;   // the step's sigma in world units
    float detailScale;  // used texels / target size
    float invSize;      // 1 / target size
    float pad0;
};

// Push constants of glsl/skin/skin_screen_blur.frag, one direction of the screen method's blur.
struct SkinScreenBlurPush {
    int directionX;  // (1, 0): along x, (0, 1): along y
    int directionY;
    float focalPx;    // pixels per unit of (lateral size / view depth): (height / 2) / tan(fovY / 2)
    float mmPerUnit;  // millimetres per world unit
    float invWidth;   // 1 / the frame's size in pixels
    float invHeight;
    uint taps;  // kernel taps in use (odd)
    uint pad0;
};

GPU_SHARED_END

#ifdef __cplusplus
namespace medusa::glsl {
inline constexpr float SKIN_VARIANCES[SKIN_GAUSSIANS] = {SKIN_PROFILE_VARIANCES};
inline constexpr vec3 SKIN_WEIGHTS[SKIN_GAUSSIANS] = {SKIN_PROFILE_WEIGHTS};
}  // namespace medusa::glsl
#else
const float SKIN_VARIANCES[SKIN_GAUSSIANS] = float[SKIN_GAUSSIANS](SKIN_PROFILE_VARIANCES);
const vec3 SKIN_WEIGHTS[SKIN_GAUSSIANS] = vec3[SKIN_GAUSSIANS](SKIN_PROFILE_WEIGHTS);
// Where uv lands in texture space (0..1 of the used texels): inside a border kept for seam copies
// beyond the UV square's edge (passes/skin/seam_gutter.h, texspace_of).
vec2 skin_texspace(vec2 uv, float border)
{
    return vec2(border) + uv * (1.0 - 2.0 * border);
}
#endif

#endif
