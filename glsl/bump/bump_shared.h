// Bump mapping's set (BUMP_SET, 2 by default) and constants, shared by passes/bump/bump_sets.cpp
// and glsl/bump/bump.glsl.
#ifndef MEDUSA_BUMP_SHARED_H
#define MEDUSA_BUMP_SHARED_H

#ifdef __cplusplus
#include "glsl/shared_types.h"
#else
#include "shared_types.h"
#endif

// The three forms, selectable per frame (the --bump-form option), compiled into each pipeline as
// BUMP_FORM (glsl/bump/bump.glsl).
#define BUMP_SCREEN_SPACE 0u
#define BUMP_SURFACE_GRADIENT 1u
#define BUMP_NORMAL_MAP 2u

#ifndef BUMP_SET
#define BUMP_SET 2
#endif
#define BUMP_BINDING_UNIFORMS 0
#define BUMP_BINDING_NORMAL0 1  // slope (two-channel normal) map derived from height map 0
#define BUMP_BINDING_NORMAL1 2
#define BUMP_BINDING_HEIGHT0 3  // the displacement maps (R16), or one map that sums two of one size
#define BUMP_BINDING_HEIGHT1 4

GPU_SHARED_BEGIN

struct BumpUniforms {
    float height0;  // world displacement of a height of 1 in height map 0
    float height1;  // ... in height map 1
    uint mapCount;  // height maps in use (0-2); the shaders have it as BUMP_MAPS
    float pad0;
    float uvWorldU;  // world size of one UV unit along u
    float uvWorldV;  // ... along v
    float pad1;
    float pad2;
};

GPU_SHARED_END

#endif
