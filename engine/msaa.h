// Multisample anti-aliasing of the screen-space passes: the --msaa option, the sample count it
// asks of the device, and the resolve that turns the multisampled HDR target into the one-sample
// image tone mapping reads. Texture-space and shadow passes are never multisampled.
#pragma once

#include <string>

#include "context.h"
#include "frame_graph.h"
#include "options.h"

namespace medusa {

const Option& msaa_option();

// The bench group of the resolve pass (the renderer's own, see frame_info()).
inline constexpr const char* kMsaaResolveGroup = "frame.msaa-resolve";

// The sample count --msaa gives; throws InputError naming the option and the counts the device
// supports for colour and depth attachments when it has not that one.
VkSampleCountFlagBits msaa_samples(const OptionValues& options, const Context& context);

// Adds the pass that resolves multisampled `source` into a new one-sample image `name` of the
// same format and size, and returns it.
ImageRef add_msaa_resolve(FrameGraph& graph, ImageRef source, const std::string& name);

}  // namespace medusa
