// Test probe for glsl/bump/bump.glsl: draws every object of a scene with the bump dispatcher in a
// chosen form and writes the bumped world normal (xyz, w = 1 where covered) to an RGBA32F image.
#pragma once

#include <memory>
#include <vector>

#include "bump.h"
#include "bump_sets.h"
#include "engine/frame_view.h"

namespace medusa {

class BumpProbePass {
public:
    // `defaultHeight`: world displacement for objects without "bumpHeight".
    BumpProbePass(Context& context, FrameGraph& graph, const GpuScene& scene, float defaultHeight);
    // Declares "bump-probe"; set 0 comes from the scene's frame uniforms (the caller writes them).
    ImageRef add(FrameGraph& graph, BumpForm form, uint32_t width, uint32_t height);

    const BumpSets& bump_sets() const { return *bumpSets_; }

private:
    const GpuScene& scene_;
    std::vector<const GpuObject*> objects_;
    std::unique_ptr<BumpSets> bumpSets_;
    PipelineLayoutHandle layout_;
    PipelineVariants pipelines_;  // one per form and map count
};

}  // namespace medusa
