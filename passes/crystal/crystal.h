// Crystals (the talk's gemstones): every "crystal" object drawn into the HDR target with Fresnel
// reflection of the environment plus refracted light followed through a few internal segments of
// a bounding sphere, absorbed on the way (glsl/crystal/crystal.glsl). The --fresnel option
// switches Schlick's approximation and the exact dielectric Fresnel per frame. docs/crystal.md.
#pragma once

#include <optional>

#include "engine/technique.h"
#include "glsl/crystal/crystal_shared.h"

namespace medusa {

// A crystal material's parameters (docs/crystal.md lists the keys).
struct CrystalParams {
    float ior = 1.5f;
    glm::vec3 absorption{0.0f};         // per world unit, per channel
    int segments = 6;                   // "bounces": internal segments traced, 0..CRYSTAL_MAX_SEGMENTS
    float facetSize = 0.0f;             // 0 = smooth sphere normals inside
    std::optional<float> sphereRadius;  // overrides the radius computed from the mesh
    float roughness = 0.1f;             // width of the lights' highlight
};

// Reads (and so validates) one crystal material.
CrystalParams read_crystal_params(const ParamReader& reader);

// The sphere the internal segments are traced against: GpuObject::bounds' centre and the
// smallest radius about it that holds every vertex (or the "sphereRadius" override).
Sphere crystal_sphere(const GpuObject& object, const CrystalParams& params);

const Option& fresnel_option();
const TechniqueInfo& crystal_technique();

}  // namespace medusa
