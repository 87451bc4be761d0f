// The boa technique's push constants, shared by passes/boa/*.cpp and glsl/boa/boa.frag.
#ifndef MEDUSA_BOA_SHARED_H
#define MEDUSA_BOA_SHARED_H

#ifdef __cplusplus
#include "glsl/shared_types.h"
#else
#include "shared_types.h"
#endif

GPU_SHARED_BEGIN

// Weight of the grating terms against the diffuse albedo: the grating reflects like the specular
// layer, well below the diffuse (chosen by eye on the boa demo; the talk gives no value).
GPU_CONST float BOA_GRATING_WEIGHT = 0.08;
// Weight of the order-0 highlight against the diffraction orders (chosen with the one above).
GPU_CONST float BOA_HIGHLIGHT_WEIGHT = 0.5;

struct BoaPush {
    uint orders;      // N: diffraction orders summed
    float spacingNm;  // grating spacing d
    float sharpness;  // Stam's r (1 / roughness), per micrometre of d
    float strength;   // weight of the diffraction and order-0 terms
    float roughness;  // specular lobe
    float pad0;
    // BOA_PROBE only: light angle and the swept view angles (radians, in the xz-plane), columns.
    float probeLightAngle;
    float probeFirstView;
    float probeLastView;
    float probeColumns;
};

GPU_SHARED_END

#endif
