// HDR radiance to the display image (an sRGB format): exposure and a filmic curve.
#pragma once

#include "frame_view.h"

namespace medusa {

class TonemapPass {
public:
    TonemapPass(Context& context, FrameGraph& graph, const GpuScene& scene, VkFormat outputFormat);
    void add(FrameGraph& graph, const FrameView& frame, ImageRef output);
    float exposure = 1.0f;

private:
    Context& context_;
    const GpuScene& scene_;
    DescriptorSetLayoutHandle setLayout_;
    PipelineLayoutHandle layout_;
    PipelineHandle pipeline_;
};

}  // namespace medusa
