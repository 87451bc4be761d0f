// The skin in screen space: the mesh drawn normally into frame.hdr (depth-tested against
// frame.depth, loaded), reading the six blurred targets in the used sub-rectangle (uv * scale).
#pragma once

#include <array>

#include "skin_surface.h"

namespace medusa {

class SkinCompositePass : SkinSurfacePass {
public:
    SkinCompositePass(Context& context, FrameGraph& graph, const GpuScene& scene, const SkinShared& shared);

    // Declares "skin-composite/<surface>".
    void add(FrameGraph& graph, const FrameView& frame, const GpuObject& object, const std::string& surface,
             const FacialMaps& facial, const std::array<ImageRef, SKIN_GAUSSIANS>& blurs, const SkinPush& push);

private:
    ScenePipeline pipeline_;
};

}  // namespace medusa
