#include "bump_probe.h"

namespace medusa {

namespace {

struct ProbeDraw {
    VkPipelineLayout layout;
    const GpuScene* scene;
    const BumpSets* bumpSets;
    std::vector<std::pair<const GpuObject*, VkPipeline>> objects;  // the pipeline for its map count
};

void record_probe(PassContext& ctx, const ProbeDraw& draw)
{
    const VkDescriptorSet set = draw.scene->frame_set_without_shadow(ctx);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.layout, FRAME_SET, 1, &set, 0, nullptr);
    for (const auto& [object, pipeline] : draw.objects) {
        vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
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
    layout_ = create_pipeline_layout(context, {scene.frame_layout(), scene.material_layout(), bumpSets_->layout()});
    GraphicsPipelineDesc desc;
    desc.vertexShader = "common/mesh.vert";
    desc.fragmentShader = "bump/bump_probe.frag";
    desc.layout = layout_;
    desc.renderPass = graph.compatible_render_pass({VK_FORMAT_R32G32B32A32_SFLOAT}, kDepthFormat);
    pipelines_ = PipelineVariants(context, desc);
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
    ProbeDraw draw{layout_, &scene_, bumpSets_.get(), {}};
    for (const GpuObject* object : objects_)
        draw.objects.emplace_back(object, pipelines_.get(bumpSets_->defines(*object, form)));
    const std::vector<DeformedGeometry> geometry = scene_.declare_deformation(graph);  // meshes at the scene's time
    PassBuilder pass = graph.add_pass("bump-probe");
    pass.color(normals, LoadOp::Clear).depth(depth, LoadOp::Clear, 1.0f);
    for (const DeformedGeometry& g : geometry) pass.vertex_input(g.vertices);
    pass.record(draw, record_probe);
    return normals;
}

}  // namespace medusa
