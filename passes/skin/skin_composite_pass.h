// The skin in screen space: the mesh drawn normally into frame.hdr (depth-tested against
// frame.depth, loaded), reading the six blurred targets in the used sub-rectangle (uv * scale).
#pragma once

#include <array>

#include "skin_lighting_pass.h"

namespace medusa {

class SkinCompositePass {
public:
    SkinCompositePass(Context& context, FrameGraph& graph, const GpuScene& scene, const SkinShared& shared);

    // Declares "skin-composite/<surface>".
    void add(FrameGraph& graph, const FrameView& frame, const GpuObject& object, const std::string& surface,
             ImageRef facialShadow, const std::array<ImageRef, SKIN_GAUSSIANS>& blurs, const SkinPush& push);

private:
    const GpuScene& scene_;
    SkinShared shared_;
    DescriptorSetLayoutHandle setLayout_;
    PipelineLayoutHandle layout_;
    PipelineHandle pipeline_;
};

}  // namespace medusa
