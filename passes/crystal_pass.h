// Crystals (the talk's gemstones): every MaterialType::Crystal object drawn into the HDR target
// with Fresnel reflection of the environment plus refracted light followed through a few internal
// segments of the object's bounding sphere, absorbed on the way (glsl/crystal.glsl).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "frame_view.h"

namespace medusa {

// A crystal material's parameters, validated (see docs/crystal.md for the keys).
struct CrystalParams {
    float ior = 1.5f;
    glm::vec3 absorption{0.0f};         // per world unit, per channel
    int segments = 6;                   // "bounces": internal segments traced, 0..kMaxSegments
    float facetSize = 0.0f;             // 0 = smooth sphere normals inside
    std::optional<float> sphereRadius;  // overrides the radius computed from the mesh
    float roughness = 0.1f;             // width of the lights' highlight
    static constexpr int kMaxSegments = 6;
};

// Reads `object`'s material params; throws InputError naming the object and the key. `where`
// prefixes messages (the scene file).
CrystalParams crystal_params(const Object& object, const std::string& where);

// The sphere the internal segments are traced against: GpuObject::bounds' centre and the
// smallest radius about it that holds every vertex (or the "sphereRadius" override).
Sphere crystal_sphere(const GpuObject& object, const CrystalParams& params);

class CrystalPass {
public:
    CrystalPass(Context& context, FrameGraph& graph, const GpuScene& scene);
    void add(FrameGraph& graph, const FrameView& frame);

private:
    struct Item {
        const GpuObject* object;
        CrystalParams params;
        Sphere sphere;
    };
    PipelineLayoutHandle layout_;
    PipelineHandle pipeline_;
    std::vector<Item> items_;
};

}  // namespace medusa
