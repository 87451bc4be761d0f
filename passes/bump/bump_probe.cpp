#include "bump_probe.h"

namespace medusa {

namespace {

struct ProbeDraw {
    VkPipeline pipeline;
    VkPipelineLayout layout;
    const GpuScene* scene;
    const BumpSets* bumpSets;
    std::vector<const GpuObject*> objects;
    glsl::BumpProbePush push;
};

void record_probe(PassContext& ctx, const ProbeDraw& draw)
{
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.pipeline);
    const VkDescriptorSet set = draw.scene->frame_set_without_shadow(ctx);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.layout, FRAME_SET, 1, &set, 0, nullptr);
    vkCmdPushConstants(ctx.cmd, draw.layout, VK_SHADER_STAGE_ALL, 0, sizeof draw.push, &draw.push);
    for (const GpuObject* object : draw.objects) {
        const VkDescriptorSet bumpSet = draw.bumpSets->set(*object);
        vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.layout, BUMP_SET, 1, &bumpSet, 0,
                                nullptr);
        draw.scene->draw(ctx.cmd, *object, draw.layout);
    }
}

}  // namespace

BumpProbePass::BumpProbePass(Context& context, FrameGraph& graph, const GpuScene& scene, float defaultHeight)
    : scene_(scene)
{
    for (const GpuObject& object : scene.objects()) objects_.push_back(&object);
    bumpSets_ = std::make_unique<BumpSets>(context, scene, objects_, defaultHeight);
    layout_ = create_pipeline_layout(context, {scene.frame_layout(), scene.material_layout(), bumpSets_->layout()},
                                     sizeof(glsl::BumpProbePush));
    GraphicsPipelineDesc desc;
    desc.vertexShader = "common/mesh.vert";
    desc.fragmentShader = "bump/bump_probe.frag";
    desc.layout = layout_;
    desc.renderPass = graph.compatible_render_pass({VK_FORMAT_R32G32B32A32_SFLOAT}, kDepthFormat);
    pipeline_ = create_graphics_pipeline(context, desc);
}

ImageRef BumpProbePass::add(FrameGraph& graph, BumpForm form, uint32_t width, uint32_t height)
{
    ImageDesc desc;
    desc.format = VK_FORMAT_R32G32B32A32_SFLOAT;
    desc.width = width;
    desc.height = height;
    const ImageRef normals = graph.create("bump-probe-normal", desc);
    desc.format = kDepthFormat;
    const ImageRef depth = graph.create("bump-probe-depth", desc);
    ProbeDraw draw{pipeline_, layout_, &scene_, bumpSets_.get(), objects_, {}};
    draw.push.bumpForm = uint32_t(form);
    const std::vector<DeformedGeometry> geometry = scene_.declare_deformation(graph);  // meshes at the scene's time
    PassBuilder pass = graph.add_pass("bump-probe");
    pass.color(normals, LoadOp::Clear).depth(depth, LoadOp::Clear, 1.0f);
    for (const DeformedGeometry& g : geometry) pass.vertex_input(g.vertices);
    pass.record(draw, record_probe);
    return normals;
}

}  // namespace medusa
