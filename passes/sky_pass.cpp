#include "sky_pass.h"

namespace medusa {

SkyPass::SkyPass(Context& context, FrameGraph& graph, const GpuScene& scene)
{
    layout_ = create_pipeline_layout(context, {scene.frame_layout()});
    GraphicsPipelineDesc desc =
        fullscreen_pipeline_desc("sky.frag", layout_, graph.compatible_render_pass({kHdrFormat}, kDepthFormat));
    desc.depthTest = true;  // only where nothing was drawn: the far plane passes LESS_OR_EQUAL
    pipeline_ = create_graphics_pipeline(context, desc);
}

void SkyPass::add(FrameGraph& graph, const FrameView& frame)
{
    graph.add_pass("sky")
        .color(frame.hdr, LoadOp::Load)
        .depth(frame.depth, LoadOp::Load)
        .record([this, &frame](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
            const VkDescriptorSet set = frame.scene.frame_set_without_shadow(ctx);
            vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set, 0, nullptr);
            vkCmdDraw(ctx.cmd, 3, 1, 0, 0);
        });
}

}  // namespace medusa
