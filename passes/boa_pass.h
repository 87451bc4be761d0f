// Rainbow boa scales: every MaterialType::Boa object, shaded by glsl/boa.frag (Stam's diffraction
// grating plus diffuse and specular) on a normal bumped by its scale displacement maps in the
// frame's BumpForm, into the HDR and depth targets after the skin. Material keys (validated):
// gratingSpacingNm (d, default 1600), roughness (specular lobe; Stam's r = 1 / roughness, default
// 0.3), orders (N, default 3), diffractionStrength (default 1), and bumpHeight / uvScale
// (engine/normal_from_height.h; bumpHeight default 0.002 world units).
#pragma once

#include <map>
#include <memory>

#include "engine/normal_from_height.h"
#include "frame_view.h"

namespace medusa {

// Matches `BoaPush` in glsl/boa.frag.
struct BoaPush {
    int32_t bumpForm = 0;
    int32_t orders = 3;
    float spacingNm = 1600.0f;
    float sharpness = 1.0f / 0.3f;
    float strength = 1.0f;
    float roughness = 0.3f;
    float unused[2] = {0.0f, 0.0f};
    glm::vec4 probe{0.0f};
};

// Reads and validates the boa keys of `object` (InputError naming the object and key).
BoaPush boa_parameters(const Scene& scene, const Object& object);

class BoaPass {
public:
    static constexpr float kDefaultBumpHeight = 0.002f;

    BoaPass(Context& context, FrameGraph& graph, const GpuScene& scene);
    void add(FrameGraph& graph, const FrameView& frame);

    VkPipelineLayout layout() const { return layout_; }
    const BumpSets& bump_sets() const { return *bumpSets_; }

private:
    std::unique_ptr<BumpSets> bumpSets_;
    std::map<const GpuObject*, BoaPush> params_;
    PipelineLayoutHandle layout_;
    PipelineHandle pipeline_;
};

// Test probe: the grating terms of glsl/boa.frag for a flat patch (N = z, T = x), light at
// `lightAngle`, view angles from `firstView` to `lastView` (radians, in the xz-plane) across
// `columns` pixels of one row; writes (diffraction rgb, order-0 highlight) to an RGBA16F image.
class BoaProbe {
public:
    BoaProbe(Context& context, FrameGraph& graph);
    ImageRef add(FrameGraph& graph, const BoaPush& params, float lightAngle, float firstView, float lastView,
                 uint32_t columns);

private:
    PipelineLayoutHandle layout_;
    PipelineHandle pipeline_;
};

}  // namespace medusa
