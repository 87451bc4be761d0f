#include "sky.h"

namespace medusa {

namespace {

struct SkyDraw {
    VkPipeline pipeline;
    VkPipelineLayout layout;
    const GpuScene* scene;
};

void record_sky(PassContext& ctx, const SkyDraw& draw)
{
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.pipeline);
    const VkDescriptorSet set = draw.scene->frame_set_without_shadow(ctx);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.layout, FRAME_SET, 1, &set, 0, nullptr);
    vkCmdDraw(ctx.cmd, 3, 1, 0, 0);
}

class SkyPass final : public Technique {
public:
    explicit SkyPass(const TechniqueSetup& setup)
    {
        layout_ = create_pipeline_layout(setup.context, {setup.scene.frame_layout()});
        GraphicsPipelineDesc desc = fullscreen_pipeline_desc("base/sky.frag", layout_, VK_NULL_HANDLE);
        desc.depthTest = true;  // only where nothing was drawn: the far plane passes LESS_OR_EQUAL
        pipeline_ = ScenePipeline(setup.context, setup.graph, desc);
        pipeline_.check();
    }

    void declare(FrameGraph& graph, const FrameView& frame) override
    {
        graph.add_pass("sky")
            .color(frame.hdr, LoadOp::Load)
            .depth(frame.depth, LoadOp::Load)
            .record(SkyDraw{pipeline_.get(frame.samples), layout_, frame.scene}, record_sky);
    }

private:
    PipelineLayoutHandle layout_;
    ScenePipeline pipeline_;
};

}  // namespace

const TechniqueInfo& sky_technique()
{
    static const TechniqueInfo info{
        .name = "sky",
        .benchGroups = {{"sky", "sky"}},
        .create = [](const TechniqueSetup& setup) -> std::unique_ptr<Technique> {
            return std::make_unique<SkyPass>(setup);
        },
    };
    return info;
}

}  // namespace medusa
