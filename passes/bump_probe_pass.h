// Test probe for bump.glsl: draws the given objects with the bump dispatcher in a chosen form and
// writes the bumped world normal (xyz, w = 1 where covered) to an RGBA32F image.
#pragma once

#include <memory>
#include <vector>

#include "engine/normal_from_height.h"
#include "frame_view.h"

namespace medusa {

class BumpProbePass {
public:
    // `defaultHeight`: world displacement for objects without "bumpHeight".
    BumpProbePass(Context& context, FrameGraph& graph, const GpuScene& scene, float defaultHeight);
    // Set 0 comes from the scene's frame uniforms (the caller writes them).
    ImageRef add(FrameGraph& graph, const GpuScene& scene, BumpForm form, uint32_t width, uint32_t height);

    const BumpSets& bump_sets() const { return *bumpSets_; }

private:
    std::vector<const GpuObject*> objects_;
    std::unique_ptr<BumpSets> bumpSets_;
    PipelineLayoutHandle layout_;
    PipelineHandle pipeline_;
};

}  // namespace medusa
