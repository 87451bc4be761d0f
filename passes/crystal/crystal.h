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

// How the sphere the internal segments are traced against is fitted to the crystal's mesh. Its
// centre is the centre of the object's bounds at rest; "sphereRadius" overrides the radius. The
// sphere is fitted at rest (Object::transform) and moves with the object.
enum class CrystalFit {
    FarthestVertex,  // the smallest sphere about the centre that holds every vertex
    EqualVolume,     // the sphere of the mesh's volume
    EqualMeanChord,  // the sphere whose mean chord 4V/S is the mesh's: radius 3V/S
};
// The default, the one nearest an exact trace of the faceted crystal (docs/crystal.md): the
// smaller spheres leave entry points outside them, and the model then traps more light than the
// crystal does.
inline constexpr CrystalFit kCrystalFit = CrystalFit::FarthestVertex;
Sphere crystal_sphere(const GpuObject& object, const CrystalParams& params, CrystalFit fit = kCrystalFit);

const Option& fresnel_option();
const TechniqueInfo& crystal_technique();

}  // namespace medusa
