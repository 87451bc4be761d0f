// The base passes' push constants and bindings, shared by passes/base/*.cpp and glsl/base/*.
#ifndef MEDUSA_BASE_SHARED_H
#define MEDUSA_BASE_SHARED_H

#ifdef __cplusplus
#include "glsl/shared_types.h"
#else
#include "shared_types.h"
#endif

#define TONEMAP_BINDING_SOURCE 0

GPU_SHARED_BEGIN

struct TonemapPush {
    float exposure;  // scale on scene radiance before the curve
    uint showRaw;    // 1: an intermediate image, shown as it is (the demo's image viewer)
    uint pad0;
    uint pad1;
};

GPU_SHARED_END

#endif
