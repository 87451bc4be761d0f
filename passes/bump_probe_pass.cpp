#include "bump_probe_pass.h"

namespace medusa {

BumpProbePass::BumpProbePass(Context& context, FrameGraph& graph, const GpuScene& scene, float defaultHeight)
{
    for (const GpuObject& object : scene.objects()) objects_.push_back(&object);
    bumpSets_ = std::make_unique<BumpSets>(context, scene, objects_, defaultHeight);
    layout_ = create_pipeline_layout(context, {scene.frame_layout(), scene.material_layout(), bumpSets_->layout()},
                                     sizeof(int32_t));
    GraphicsPipelineDesc desc;
    desc.vertexShader = "mesh.vert";
    desc.fragmentShader = "bump_probe.frag";
    desc.layout = layout_;
    desc.renderPass = graph.compatible_render_pass({VK_FORMAT_R32G32B32A32_SFLOAT}, kDepthFormat);
    pipeline_ = create_graphics_pipeline(context, desc);
}

ImageRef BumpProbePass::add(FrameGraph& graph, const GpuScene& scene, BumpForm form, uint32_t width, uint32_t height)
{
    ImageDesc desc;
    desc.format = VK_FORMAT_R32G32B32A32_SFLOAT;
    desc.width = width;
    desc.height = height;
    const ImageRef normals = graph.create("bump-probe-normal", desc);
    desc.format = kDepthFormat;
    const ImageRef depth = graph.create("bump-probe-depth", desc);
    graph.add_pass("bump-probe")
        .color(normals, LoadOp::Clear)
        .depth(depth, LoadOp::Clear, 1.0f)
        .record([this, &scene, form](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
            const VkDescriptorSet set = scene.frame_set_without_shadow(ctx);
            vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set, 0, nullptr);
            const int32_t push = int32_t(form);
            vkCmdPushConstants(ctx.cmd, layout_, VK_SHADER_STAGE_ALL, 0, sizeof push, &push);
            for (const GpuObject* object : objects_) {
                const VkDescriptorSet bumpSet = bumpSets_->set(*object);
                vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 2, 1, &bumpSet, 0, nullptr);
                scene.draw(ctx.cmd, *object, layout_);
            }
        });
    return normals;
}

}  // namespace medusa
