#include "boa_probe.h"

namespace medusa {

namespace {

struct ProbeDraw {
    VkPipeline pipeline;
    VkPipelineLayout layout;
    BoaPush push;
};

void record_probe(PassContext& ctx, const ProbeDraw& draw)
{
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.pipeline);
    vkCmdPushConstants(ctx.cmd, draw.layout, VK_SHADER_STAGE_ALL, 0, sizeof draw.push, &draw.push);
    vkCmdDraw(ctx.cmd, 3, 1, 0, 0);
}

}  // namespace

BoaProbe::BoaProbe(Context& context, FrameGraph& graph)
{
    layout_ = create_pipeline_layout(context, {}, sizeof(BoaPush));
    GraphicsPipelineDesc desc = fullscreen_pipeline_desc(
        "boa/boa.frag", layout_, graph.compatible_render_pass({VK_FORMAT_R32G32B32A32_SFLOAT}, VK_FORMAT_UNDEFINED));
    desc.defines = {"BOA_PROBE"};
    pipeline_ = create_graphics_pipeline(context, desc);
}

ImageRef BoaProbe::add(FrameGraph& graph, const BoaPush& params, float lightAngle, float firstView, float lastView,
                       uint32_t columns)
{
    ImageDesc desc;
    desc.format = VK_FORMAT_R32G32B32A32_SFLOAT;
    desc.width = columns;
    desc.height = 1;
    const ImageRef terms = graph.create("boa-probe-terms", desc);
    ProbeDraw draw{pipeline_, layout_, params};
    draw.push.probeLightAngle = lightAngle;
    draw.push.probeFirstView = firstView;
    draw.push.probeLastView = lastView;
    draw.push.probeColumns = float(columns);
    graph.add_pass("boa-probe").color(terms, LoadOp::Clear).record(draw, record_probe);
    return terms;
}

}  // namespace medusa
