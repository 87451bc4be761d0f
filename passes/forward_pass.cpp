#include "forward_pass.h"

namespace medusa {

ForwardPass::ForwardPass(Context& context, FrameGraph& graph, const GpuScene& scene)
{
    layout_ = create_pipeline_layout(context, {scene.frame_layout(), scene.material_layout()});
    pipeline_ = create_graphics_pipeline(context, scene_pipeline_desc(graph, "standard.frag", layout_));
}

void ForwardPass::add(FrameGraph& graph, const FrameView& frame)
{
    graph.add_pass("forward")
        .color(frame.hdr, LoadOp::Clear)
        .depth(frame.depth, LoadOp::Clear, 1.0f)
        .sample(frame.shadowMap)
        .record([this, &frame](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
            const VkDescriptorSet set = frame.scene.frame_set(ctx, frame.shadowMap);
            vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set, 0, nullptr);
            for (const GpuObject* object : frame.scene.objects_of(MaterialType::Standard))
                frame.scene.draw(ctx.cmd, *object, layout_);
        });
}

}  // namespace medusa
