// The bench's unit of cost: a plain full-screen copy pass (one texel fetched and written per
// pixel) into an image of a pass's own size, format and sample count, timed in the same run.
// A pass's time over its copy's ("copies") is the figure that carries from one device to another.
#pragma once

#include <string>
#include <vector>

#include "engine/context.h"
#include "engine/frame_graph.h"

namespace medusa::app {

struct CopyReference {
    PassTarget target;  // as the passes have it (a depth format included)
    VkFormat copiedAs;  // the colour format the copy writes: the target's, or R32F for depth
    double ms = 0.0;    // median over the frames
};

// One copy pass for each distinct valid target, all in one frame graph, `frames` times.
std::vector<CopyReference> measure_copies(Context& context, const std::vector<PassTarget>& targets, int frames);

// The reference for `target`, or nullptr.
const CopyReference* copy_for(const std::vector<CopyReference>& copies, const PassTarget& target);

// "1024x1024 RGBA16F", "1280x720 RGBA16F x4".
std::string describe(const PassTarget& target);

}  // namespace medusa::app
