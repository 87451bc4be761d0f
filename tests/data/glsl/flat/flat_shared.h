// The test technique's push constants (tests/gpu/test_technique.cpp), shared by C++ and GLSL.
#ifndef MEDUSA_TEST_FLAT_SHARED_H
#define MEDUSA_TEST_FLAT_SHARED_H

#ifdef __cplusplus
#include "glsl/shared_types.h"
#else
#include "shared_types.h"
#endif

GPU_SHARED_BEGIN

struct FlatPush {
    vec3 emission;  // radiance the surface emits
    float gain;     // the --flat-gain option
};

GPU_SHARED_END

#endif
