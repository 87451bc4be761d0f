// PLACEHOLDER until its technique lands: declares no pass.
#pragma once

#include "frame_view.h"

namespace medusa {

class BoaPass {
public:
    BoaPass(Context&, FrameGraph&, const GpuScene&) {}
    void add(FrameGraph&, const FrameView&) {}
};

}  // namespace medusa
