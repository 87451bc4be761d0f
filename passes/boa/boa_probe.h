// Test probe of glsl/boa/boa.frag's grating terms for a flat patch (N = z, T = x): light at
// `lightAngle`, view angles from `firstView` to `lastView` (radians, in the xz-plane) across
// `columns` pixels of one row; writes (diffraction rgb, order-0 highlight) to an RGBA32F image.
#pragma once

#include "boa.h"

namespace medusa {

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
