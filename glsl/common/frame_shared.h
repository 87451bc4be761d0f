// The per-frame set (0) and the per-object material set (1) every scene pass binds: their
// uniform structs and binding numbers, shared by engine/gpu_scene.cpp and glsl/common/common.glsl.
#ifndef MEDUSA_FRAME_SHARED_H
#define MEDUSA_FRAME_SHARED_H

#ifdef __cplusplus
#include "glsl/shared_types.h"
#else
#include "shared_types.h"
#endif

#define FRAME_SET 0
#define FRAME_BINDING_UNIFORMS 0
#define FRAME_BINDING_SHADOW_MAP 1    // the key light's shadow map, compare sampler
#define FRAME_BINDING_ENVIRONMENT 2   // the environment cube map
#define FRAME_BINDING_SHADOW_DEPTH 3  // the same shadow map, raw depth

#define MATERIAL_SET 1
#define MATERIAL_BINDING_UNIFORMS 0
#define MATERIAL_BINDING_BASE_COLOR 1
#define MATERIAL_BINDING_NORMAL 2
// Set 1 exists with each filter (medusa::TextureFilter): its textures all read anisotropic or
// all trilinear. The displacement maps are the bump's, in its own set (glsl/bump/bump_shared.h).

#define MAX_LIGHTS 4
#define LIGHT_DIRECTIONAL 0
#define LIGHT_SPOT 1

GPU_SHARED_BEGIN

struct GpuLight {
    vec3 position;   // spot only
    uint type;       // LIGHT_DIRECTIONAL or LIGHT_SPOT
    vec3 direction;  // the direction the light travels, unit length
    float cosCone;   // spot: cosine of the cone's half-angle
    vec3 color;      // rgb times intensity
    uint isKey;      // 1 for the shadowed key light
};

struct FrameUniforms {
    mat4 view;
    mat4 proj;
    mat4 viewProj;
    mat4 invViewProj;
    mat4 shadowViewProj;  // the key light's
    vec3 cameraPosition;
    float shadowTexel;  // 1 / shadow map size
    float viewportWidth;
    float viewportHeight;
    float environmentIntensity;
    float environmentMips;  // mip levels of the environment cube map
    uint shadowPresent;     // 1 when there is a key light
    uint lightCount;        // the shaders loop over SCENE_LIGHTS, the same count compiled in (GpuScene::light_defines)
    uint pad0;
    uint pad1;
    GpuLight lights[MAX_LIGHTS];
    vec4 irradianceSH[9];  // rgb: the environment's irradiance as order-2 SH; w unused
};

struct ObjectUniforms {
    mat4 model;
    mat4 normalMatrix;
    vec3 baseColor;
    float roughness;
    float specularF0;
    uint pad0;
    uint pad1;
    uint pad2;
};

GPU_SHARED_END

#endif
