#include "skin_lighting_pass.h"

#include "skin_profile.h"

namespace medusa {

SkinTables skin_tables(const SkinShared& shared, const GpuScene& scene)
{
    return {shared.beckmann.view(), shared.rhod.view(), scene.sampler(SamplerKind::ShadowCompare),
            scene.sampler(SamplerKind::NearestClamp), scene.sampler(SamplerKind::LinearClamp)};
}

void write_skin_tables(DescriptorWriter& writer, const SkinTables& tables, VkImageView facialShadow)
{
    writer.image(SKIN_BINDING_FACIAL_SHADOW, facialShadow, tables.compare)
        .image(SKIN_BINDING_FACIAL_DEPTH, facialShadow, tables.nearest)
        .image(SKIN_BINDING_BECKMANN, tables.beckmann, tables.linear)
        .image(SKIN_BINDING_RHOD, tables.rhod, tables.linear);
}

namespace {

struct LightingDraw {
    VkPipeline pipeline;
    VkPipelineLayout layout;
    VkDescriptorSetLayout setLayout;
    SkinTables tables;
    const GpuScene* scene;
    const GpuObject* object;
    VkDescriptorSet bumpSet;
    ImageRef shadowMap, facialShadow;
    SkinPush push;
};

void record_lighting(PassContext& ctx, const LightingDraw& draw)
{
    const VkDescriptorSet skinSet = ctx.allocate_set(draw.setLayout);
    DescriptorWriter writer(skinSet);
    write_skin_tables(writer, draw.tables, ctx.view(draw.facialShadow));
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

SkinLightingPass::SkinLightingPass(Context& context, FrameGraph& graph, const GpuScene& scene, const SkinShared& shared)
    : scene_(scene), shared_(shared)
{
    setLayout_ = create_set_layout(context, {sampler_binding(SKIN_BINDING_FACIAL_SHADOW),
                                             sampler_binding(SKIN_BINDING_FACIAL_DEPTH),
                                             sampler_binding(SKIN_BINDING_BECKMANN), sampler_binding(SKIN_BINDING_RHOD)});
    layout_ = create_pipeline_layout(
        context, {scene.frame_layout(), scene.material_layout(), shared.bump.layout(), setLayout_}, sizeof(SkinPush));
    GraphicsPipelineDesc desc;
    desc.vertexShader = "skin/skin_texspace.vert";
    desc.fragmentShader = "skin/skin_lighting.frag";
    desc.layout = layout_;
    desc.renderPass =
        graph.compatible_render_pass({VK_FORMAT_R16G16B16A16_SFLOAT, VK_FORMAT_R16G16_SFLOAT}, VK_FORMAT_UNDEFINED);
    desc.colorAttachments = 2;
    desc.depthTest = desc.depthWrite = false;
    desc.cull = VK_CULL_MODE_NONE;  // UV charts may be mirrored
    pipeline_ = create_graphics_pipeline(context, desc);
}

SkinLightingPass::Output SkinLightingPass::add(FrameGraph& graph, const FrameView& frame, const GpuObject& object,
                                               const std::string& surface, ImageRef facialShadow, const SkinPush& push,
                                               uint32_t size)
{
    ImageDesc desc;
    desc.format = VK_FORMAT_R16G16B16A16_SFLOAT;
    desc.width = desc.height = size;
    Output out;
    out.irradiance = graph.create("skin/irradiance/" + surface, desc);
    desc.format = VK_FORMAT_R16G16_SFLOAT;
    out.stretch = graph.create("skin/stretch/" + surface, desc);
    const LightingDraw draw{pipeline_,
                            layout_,
                            setLayout_,
                            skin_tables(shared_, scene_),
                            &scene_,
                            &object,
                            shared_.bump.set(object),
                            frame.shadowMap,
                            facialShadow,
                            push};
    graph.add_pass("skin-light/" + surface)
        .group(kSkinTextureSpaceGroup)
        .render_area(push.texels, push.texels)                  // skinDetailScale: the used sub-rectangle only
        .color(out.irradiance, LoadOp::Clear, glm::vec4(0.0f))  // alpha 0: not covered
        .color(out.stretch, LoadOp::Clear, glm::vec4(0.0f))
        .sample(frame.shadowMap)
        .sample(facialShadow)
        .record(draw, record_lighting);
    return out;
}

}  // namespace medusa
