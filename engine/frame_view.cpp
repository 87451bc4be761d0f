#include "frame_view.h"

namespace medusa {

VkPipeline ScenePipeline::get(VkSampleCountFlagBits samples, const std::vector<std::string>& defines)
{
    auto found = variants_.find(samples);
    if (found == variants_.end()) {
        GraphicsPipelineDesc desc = desc_;
        desc.samples = samples;
        desc.renderPass = graph_->compatible_render_pass({kHdrFormat}, kDepthFormat, samples);
        found = variants_.emplace(samples, PipelineVariants(*context_, std::move(desc))).first;
    }
    return found->second.get(defines);
}

}  // namespace medusa
