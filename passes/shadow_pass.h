// The key light's shadow map: depth of every shadow caster seen from the light.
#pragma once

#include <glm/glm.hpp>

#include "frame_view.h"

namespace medusa {

class ShadowPass {
public:
    static constexpr uint32_t kSize = 2048;

    ShadowPass(Context& context, FrameGraph& graph, const GpuScene& scene);
    // Declares the pass writing `frame.shadowMap`.
    void add(FrameGraph& graph, const FrameView& frame);

    // The light's view-projection for `light` covering `bounds` (orthographic for directional
    // lights, perspective for spots); depth range in world units goes to `depthRange`.
    static glm::mat4 light_matrix(const Light& light, const Sphere& bounds, float& depthRange);

private:
    PipelineLayoutHandle layout_;
    PipelineHandle pipeline_;
};

}  // namespace medusa
