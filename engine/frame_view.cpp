#include "frame_view.h"

namespace medusa {

VkPipeline ScenePipeline::get(VkSampleCountFlagBits samples)
{
    auto found = variants_.find(samples);
    if (found != variants_.end()) return found->second;
    GraphicsPipelineDesc desc = desc_;
    desc.samples = samples;
    desc.renderPass = graph_->compatible_render_pass({kHdrFormat}, kDepthFormat, samples);
    return variants_.emplace(samples, create_graphics_pipeline(*context_, desc)).first->second;
}

}  // namespace medusa
