#include "skin_composite_pass.h"

#include "skin_profile.h"

namespace medusa {

namespace {

struct CompositeDraw {
    VkPipeline pipeline;
    VkPipelineLayout layout;
    VkDescriptorSetLayout setLayout;
    SkinTables tables;
    const GpuScene* scene;
    const GpuObject* object;
    VkDescriptorSet bumpSet;
    ImageRef shadowMap, facialShadow;
    std::array<ImageRef, SKIN_GAUSSIANS> blurs;
    SkinPush push;
};

void record_composite(PassContext& ctx, const CompositeDraw& draw)
{
    const VkDescriptorSet skinSet = ctx.allocate_set(draw.setLayout);
    DescriptorWriter writer(skinSet);
    write_skin_tables(writer, draw.tables, ctx.view(draw.facialShadow));
    for (uint32_t i = 0; i < SKIN_GAUSSIANS; ++i)
        writer.image(SKIN_BINDING_BLURRED + i, ctx.view(draw.blurs[i]), draw.tables.linear);
    writer.update(ctx.context.device());
    const VkDescriptorSet frameSet = draw.scene->frame_set(ctx, draw.shadowMap);
    const VkDescriptorSet sets[] = {draw.bumpSet, skinSet};
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.pipeline);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.layout, FRAME_SET, 1, &frameSet, 0, nullptr);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.layout, BUMP_SET, 2, sets, 0, nullptr);
    vkCmdPushConstants(ctx.cmd, draw.layout, VK_SHADER_STAGE_ALL, 0, sizeof draw.push, &draw.push);
    draw.scene->draw(ctx.cmd, *draw.object, draw.layout);
}

}  // namespace

SkinCompositePass::SkinCompositePass(Context& context, FrameGraph& graph, const GpuScene& scene,
                                     const SkinShared& shared)
    : scene_(scene), shared_(shared)
{
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (uint32_t b = 0; b < SKIN_BINDING_BLURRED + SKIN_GAUSSIANS; ++b) bindings.push_back(sampler_binding(b));
    setLayout_ = create_set_layout(context, bindings);
    layout_ = create_pipeline_layout(
        context, {scene.frame_layout(), scene.material_layout(), shared.bump.layout(), setLayout_}, sizeof(SkinPush));
    pipeline_ = create_graphics_pipeline(context, scene_pipeline_desc(graph, "skin/skin_composite.frag", layout_));
}

void SkinCompositePass::add(FrameGraph& graph, const FrameView& frame, const GpuObject& object,
                            const std::string& surface, ImageRef facialShadow,
                            const std::array<ImageRef, SKIN_GAUSSIANS>& blurs, const SkinPush& push)
{
    const CompositeDraw draw{pipeline_,
                             layout_,
                             setLayout_,
                             skin_tables(shared_, scene_),
                             &scene_,
                             &object,
                             shared_.bump.set(object),
                             frame.shadowMap,
                             facialShadow,
                             blurs,
                             push};
    PassBuilder pass = add_scene_pass(graph, frame, "skin-composite/" + surface);
    pass.group(kSkinCompositeGroup).sample(facialShadow);
    for (ImageRef blur : blurs) pass.sample(blur);
    pass.record(draw, record_composite);
}

}  // namespace medusa
