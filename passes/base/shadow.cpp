#include "shadow.h"

namespace medusa {

namespace {

struct ShadowDraw {
    VkPipeline pipeline;
    VkPipelineLayout layout;
    const GpuScene* scene;
};

void record_shadow(PassContext& ctx, const ShadowDraw& draw)
{
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.pipeline);
    const VkDescriptorSet set = draw.scene->frame_set_without_shadow(ctx);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.layout, FRAME_SET, 1, &set, 0, nullptr);
    for (const GpuObject& object : draw.scene->objects())
        if (object.object->castsShadow) draw.scene->draw(ctx.cmd, object, draw.layout);
}

class ShadowPass final : public Technique {
public:
    explicit ShadowPass(const TechniqueSetup& setup)
    {
        layout_ = create_pipeline_layout(setup.context, {setup.scene.frame_layout(), setup.scene.material_layout()});
        GraphicsPipelineDesc desc;
        desc.vertexShader = "base/shadow.vert";
        desc.fragmentShader = "common/empty.frag";
        desc.layout = layout_;
        desc.renderPass = setup.graph.compatible_render_pass({}, kDepthFormat);
        desc.colorAttachments = 0;
        desc.vertexAttributes = kVertexPosition;
        desc.cull = VK_CULL_MODE_NONE;  // the light's projection is not y-flipped, so winding flips
        desc.depthBias = true;
        desc.depthClamp = true;  // casters in front of the near plane still cast
        pipeline_ = create_graphics_pipeline(setup.context, desc);
    }

    void declare(FrameGraph& graph, const FrameView& frame) override
    {
        PassBuilder pass = graph.add_pass("shadow");
        pass.depth(frame.shadowMap, LoadOp::Clear, 1.0f);
        read_geometry(pass, frame).record(ShadowDraw{pipeline_, layout_, frame.scene}, record_shadow);
    }

private:
    PipelineLayoutHandle layout_;
    PipelineHandle pipeline_;
};

}  // namespace

const TechniqueInfo& shadow_technique()
{
    static const TechniqueInfo info{
        .name = "shadow",
        .benchGroups = {{"shadow", "key light shadow map"}},
        .create = [](const TechniqueSetup& setup) -> std::unique_ptr<Technique> {
            return std::make_unique<ShadowPass>(setup);
        },
    };
    return info;
}

}  // namespace medusa
