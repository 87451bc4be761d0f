#include "frame_view.h"

namespace medusa {

VkPipeline ScenePipeline::get(VkSampleCountFlagBits samples, const std::vector<std::string>& defines)
{
    auto key = std::make_pair(samples, defines);
    auto found = variants_.find(key);
    if (found != variants_.end()) return found->second;
    GraphicsPipelineDesc desc = desc_;
    desc.samples = samples;
    desc.renderPass = graph_->compatible_render_pass({kHdrFormat}, kDepthFormat, samples);
    desc.defines.insert(desc.defines.end(), defines.begin(), defines.end());
    return variants_.emplace(std::move(key), create_graphics_pipeline(*context_, desc)).first->second;
}

}  // namespace medusa
