// The crystal technique's push constants, shared by passes/crystal/*.cpp and glsl/crystal/*.
#ifndef MEDUSA_CRYSTAL_SHARED_H
#define MEDUSA_CRYSTAL_SHARED_H

#ifdef __cplusplus
#include "glsl/shared_types.h"
#else
#include "shared_types.h"
#endif

#define CRYSTAL_MAX_SEGMENTS 6  // internal segments traced at most (the talk's six bounces)
#define CRYSTAL_PROBE_BINDING_RESULT 0

GPU_SHARED_BEGIN

struct CrystalPush {
    vec3 sphereCentre;  // the bounding sphere the internal segments are traced against (world)
    float sphereRadius;
    vec3 absorption;  // per world unit, per channel
    float ior;
    float facetSize;          // 0 = the smooth sphere's normals inside
    uint segments;            // internal segments traced, 0..CRYSTAL_MAX_SEGMENTS
    uint exactFresnel;        // 1: exact dielectric Fresnel, 0: Schlick
    float highlightExponent;  // Blinn-Phong exponent of the lights' highlight
};

// Push constants of the test probe (glsl/crystal/crystal_probe.comp).
struct CrystalProbePush {
    float ior;
    uint segments;
    uint pad0;
    uint pad1;
};

GPU_SHARED_END

#endif
