#include "tonemap_pass.h"

namespace medusa {

TonemapPass::TonemapPass(Context& context, FrameGraph& graph, const GpuScene& scene, VkFormat outputFormat)
    : context_(context), scene_(scene)
{
    setLayout_ = create_set_layout(context, {sampler_binding(0)});
    layout_ = create_pipeline_layout(context, {setLayout_}, 2 * sizeof(float));
    pipeline_ = create_graphics_pipeline(
        context, fullscreen_pipeline_desc("tonemap.frag", layout_,
                                          graph.compatible_render_pass({outputFormat}, VK_FORMAT_UNDEFINED)));
}

void TonemapPass::add(FrameGraph& graph, const FrameView& frame, ImageRef output, ImageRef source)
{
    const bool raw = source.valid();
    const ImageRef input = raw ? source : frame.hdr;
    graph.add_pass("tonemap")
        .sample(input)
        .color(output, LoadOp::DontCare)
        .record([this, input, raw](PassContext& ctx) {
            const VkDescriptorSet set = ctx.allocate_set(setLayout_);
            DescriptorWriter(set)
                .image(0, ctx.view(input), scene_.sampler(SamplerKind::LinearClamp))
                .update(context_.device());
            const float params[2] = {exposure, raw ? 1.0f : 0.0f};
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
            vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set, 0, nullptr);
            vkCmdPushConstants(ctx.cmd, layout_, VK_SHADER_STAGE_ALL, 0, sizeof params, params);
            vkCmdDraw(ctx.cmd, 3, 1, 0, 0);
        });
}

}  // namespace medusa
