// The environment behind the scene: a full-screen triangle at the far plane, depth-tested so it
// only covers pixels nothing else drew.
#pragma once

#include "frame_view.h"

namespace medusa {

class SkyPass {
public:
    SkyPass(Context& context, FrameGraph& graph, const GpuScene& scene);
    void add(FrameGraph& graph, const FrameView& frame);

private:
    PipelineLayoutHandle layout_;
    PipelineHandle pipeline_;
};

}  // namespace medusa
