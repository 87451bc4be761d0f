// Opaque objects with the standard material, lit and shadowed, into the HDR target. Clears the
// HDR and depth targets: it is the first pass that draws the scene from the camera.
#pragma once

#include "frame_view.h"

namespace medusa {

class ForwardPass {
public:
    ForwardPass(Context& context, FrameGraph& graph, const GpuScene& scene);
    void add(FrameGraph& graph, const FrameView& frame);

private:
    PipelineLayoutHandle layout_;
    PipelineHandle pipeline_;
};

}  // namespace medusa
