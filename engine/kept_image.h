// Images a technique keeps across frames (the skin's triangle ids, geometry and facial maps, the key
// light's map of the casters that stand still), redrawn only when what they were drawn from
// changes. The graph tracks an imported image's layout and accesses from frame to frame, so the
// barriers of a kept image come from its uses like a transient's.
#pragma once

#include <string>

#include "context.h"
#include "frame_graph.h"
#include "options.h"
#include "resources.h"

namespace medusa {

// --keep-across-frames: off draws every kept image again in every frame, as a frame in which
// everything moves does. The bench sweeps it to show what a still frame saves.
const Option& keep_option();
bool keeps_across_frames(const OptionValues& options);

// An image of `size`^2 texels that can be drawn, sampled, copied from and dumped.
Image kept_image(Context& context, VkFormat format, uint32_t size, const std::string& name);

// Brings `image` into this frame: with its contents when `current`, to be redrawn otherwise. The
// first import of an image is never current (nothing has drawn it yet); the demo's image viewer
// lists it in every frame.
ImageRef import_kept_image(FrameGraph& graph, const Image& image, bool current);

}  // namespace medusa
