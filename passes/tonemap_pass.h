// HDR radiance to the display image (an sRGB format): exposure and a filmic curve. It can also
// show any other image of the frame unchanged (the demo's image viewer).
#pragma once

#include "frame_view.h"

namespace medusa {

class TonemapPass {
public:
    TonemapPass(Context& context, FrameGraph& graph, const GpuScene& scene, VkFormat outputFormat);
    // Shows `source` instead of frame.hdr when it is valid.
    void add(FrameGraph& graph, const FrameView& frame, ImageRef output, ImageRef source = {});
    float exposure = 1.0f;

private:
    Context& context_;
    const GpuScene& scene_;
    DescriptorSetLayoutHandle setLayout_;
    PipelineLayoutHandle layout_;
    PipelineHandle pipeline_;
};

}  // namespace medusa
