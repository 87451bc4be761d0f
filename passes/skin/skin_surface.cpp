#include "skin_surface.h"

namespace medusa {

DescriptorWriter skin_set_writer(PassContext& ctx, const SkinSurfaceDraw& draw)
{
    DescriptorWriter writer(ctx.allocate_set(draw.setLayout));
    const VkImageView facialDepth = ctx.view(draw.facial.depth);
    writer.image(SKIN_BINDING_FACIAL_SHADOW, facialDepth, draw.tables.compare)
        .image(SKIN_BINDING_FACIAL_DEPTH, facialDepth, draw.tables.nearest)
        .image(SKIN_BINDING_FACIAL_ENTRY, ctx.view(draw.facial.entry), draw.tables.nearest)
        .image(SKIN_BINDING_BECKMANN, draw.tables.beckmann, draw.tables.linear)
        .image(SKIN_BINDING_RHOD, draw.tables.rhod, draw.tables.linear);
    return writer;
}

void bind_skin_surface(PassContext& ctx, const SkinSurfaceDraw& draw, VkDescriptorSet skinSet)
{
    const VkDescriptorSet frameSet = draw.scene->frame_set(ctx, draw.shadowMap);
    const VkDescriptorSet sets[] = {draw.bumpSet, skinSet};
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.pipeline);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.layout, FRAME_SET, 1, &frameSet, 0, nullptr);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.layout, BUMP_SET, 2, sets, 0, nullptr);
    vkCmdPushConstants(ctx.cmd, draw.layout, VK_SHADER_STAGE_ALL, 0, sizeof draw.push, &draw.push);
}

void draw_skin_surface(PassContext& ctx, const SkinSurfaceDraw& draw, VkDescriptorSet skinSet)
{
    bind_skin_surface(ctx, draw, skinSet);
    draw.scene->draw(ctx.cmd, *draw.object, draw.layout, kSkinTextureFilter);
}

void declare_skin_maps(PassBuilder& pass, const FrameView& frame, const FacialMaps& facial)
{
    pass.sample(frame.shadowMap).sample(facial.depth).sample(facial.entry);
}

void declare_skin_inputs(PassBuilder& pass, const FrameView& frame, const FacialMaps& facial)
{
    declare_skin_maps(pass, frame, facial);
    read_geometry(pass, frame);
}

SkinSurfacePass::SkinSurfacePass(Context& context, const GpuScene& scene, const SkinShared& shared,
                                 uint32_t set3Samplers)
    : scene_(scene), shared_(shared)
{
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (uint32_t b = 0; b < set3Samplers; ++b) bindings.push_back(sampler_binding(b));
    setLayout_ = create_set_layout(context, bindings);
    layout_ = create_pipeline_layout(
        context, {scene.frame_layout(), scene.material_layout(), shared.bump.layout(), setLayout_}, sizeof(SkinPush));
}

SkinSurfaceDraw SkinSurfacePass::surface_draw(VkPipeline pipeline, const FrameView& frame, const GpuObject& object,
                                              const FacialMaps& facial, const SkinPush& push) const
{
    const SkinTables tables{shared_.beckmann.view(), shared_.rhod.view(), scene_.sampler(SamplerKind::ShadowCompare),
                            scene_.sampler(SamplerKind::NearestClamp), scene_.sampler(SamplerKind::LinearClamp)};
    return {
        pipeline,        layout_, setLayout_, tables, &scene_, &object, shared_.bump.set(object, kSkinTextureFilter),
        frame.shadowMap, facial,  push};
}

}  // namespace medusa
