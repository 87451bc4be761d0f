#include "skin_composite_pass.h"

namespace medusa {

SkinCompositePass::SkinCompositePass(Context& context, FrameGraph& graph, const GpuScene& scene,
                                     const SkinShared& shared)
    : context_(context), scene_(scene), shared_(shared)
{
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (uint32_t b = 0; b < 10; ++b) bindings.push_back(sampler_binding(b));
    setLayout_ = create_set_layout(context, bindings);
    layout_ = create_pipeline_layout(
        context, {scene.frame_layout(), scene.material_layout(), shared.bump.layout(), setLayout_}, sizeof(SkinPush));
    pipeline_ = create_graphics_pipeline(context, scene_pipeline_desc(graph, "skin_composite.frag", layout_));
}

void SkinCompositePass::add(FrameGraph& graph, const FrameView& frame, const GpuObject& object,
                            const std::string& surface, ImageRef facialShadow, const std::array<ImageRef, 6>& blurs,
                            const SkinPush& push)
{
    PassBuilder pass = add_scene_pass(graph, frame, "skin-composite/" + surface);
    pass.sample(facialShadow);
    for (ImageRef blur : blurs) pass.sample(blur);
    pass.record([this, &frame, &object, facialShadow, blurs, push](PassContext& ctx) {
        const VkDescriptorSet skinSet = ctx.allocate_set(setLayout_);
        DescriptorWriter writer(skinSet);
        writer.image(0, ctx.view(facialShadow), scene_.sampler(SamplerKind::ShadowCompare))
            .image(1, ctx.view(facialShadow), scene_.sampler(SamplerKind::NearestClamp))
            .image(2, shared_.beckmann.view(), scene_.sampler(SamplerKind::LinearClamp))
            .image(3, shared_.rhod.view(), scene_.sampler(SamplerKind::LinearClamp));
        for (uint32_t i = 0; i < 6; ++i)
            writer.image(4 + i, ctx.view(blurs[i]), scene_.sampler(SamplerKind::LinearClamp));
        writer.update(context_.device());
        const VkDescriptorSet sets[] = {frame.scene.frame_set(ctx, frame.shadowMap), shared_.bump.set(object), skinSet};
        vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
        vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &sets[0], 0, nullptr);
        vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 2, 2, &sets[1], 0, nullptr);
        vkCmdPushConstants(ctx.cmd, layout_, VK_SHADER_STAGE_ALL, 0, sizeof push, &push);
        frame.scene.draw(ctx.cmd, object, layout_);
    });
}

}  // namespace medusa
