#include "skin_lighting_pass.h"

namespace medusa {

SkinLightingPass::SkinLightingPass(Context& context, FrameGraph& graph, const GpuScene& scene, const SkinShared& shared)
    : context_(context), scene_(scene), shared_(shared)
{
    setLayout_ =
        create_set_layout(context, {sampler_binding(0), sampler_binding(1), sampler_binding(2), sampler_binding(3)});
    layout_ = create_pipeline_layout(
        context, {scene.frame_layout(), scene.material_layout(), shared.bump.layout(), setLayout_}, sizeof(SkinPush));
    GraphicsPipelineDesc desc;
    desc.vertexShader = "skin_texspace.vert";
    desc.fragmentShader = "skin_lighting.frag";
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
    const uint32_t texels = uint32_t(push.info.w);
    graph.add_pass("skin-light/" + surface)
        .render_area(texels, texels)                            // skinDetailScale: the used sub-rectangle only
        .color(out.irradiance, LoadOp::Clear, glm::vec4(0.0f))  // alpha 0: not covered
        .color(out.stretch, LoadOp::Clear, glm::vec4(0.0f))
        .sample(frame.shadowMap)
        .sample(facialShadow)
        .record([this, &frame, &object, facialShadow, push, texels](PassContext& ctx) {
            const VkDescriptorSet skinSet = ctx.allocate_set(setLayout_);
            DescriptorWriter(skinSet)
                .image(0, ctx.view(facialShadow), scene_.sampler(SamplerKind::ShadowCompare))
                .image(1, ctx.view(facialShadow), scene_.sampler(SamplerKind::NearestClamp))
                .image(2, shared_.beckmann.view(), scene_.sampler(SamplerKind::LinearClamp))
                .image(3, shared_.rhod.view(), scene_.sampler(SamplerKind::LinearClamp))
                .update(context_.device());
            const VkDescriptorSet sets[] = {frame.scene.frame_set(ctx, frame.shadowMap), shared_.bump.set(object),
                                            skinSet};
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
            vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &sets[0], 0, nullptr);
            vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 2, 2, &sets[1], 0, nullptr);
            vkCmdPushConstants(ctx.cmd, layout_, VK_SHADER_STAGE_ALL, 0, sizeof push, &push);
            frame.scene.draw(ctx.cmd, object, layout_);
        });
    return out;
}

}  // namespace medusa
