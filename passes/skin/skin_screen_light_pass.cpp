#include "skin_screen_light_pass.h"

namespace medusa {

namespace {

void record_screen_light(PassContext& ctx, const SkinSurfaceDraw& draw)
{
    DescriptorWriter writer = skin_set_writer(ctx, draw);
    writer.update(ctx.context.device());
    draw_skin_surface(ctx, draw, writer.set());
}

}  // namespace

SkinScreenLightPass::SkinScreenLightPass(Context& context, FrameGraph& graph, const GpuScene& scene,
                                         const SkinShared& shared)
    : SkinSurfacePass(context, scene, shared, SKIN_BINDING_RHOD + 1)
{
    GraphicsPipelineDesc desc = scene_pipeline_desc("skin/skin_screen_light.frag", layout_, scene);
    desc.renderPass = graph.compatible_render_pass({kHdrFormat, VK_FORMAT_R32_SFLOAT}, kDepthFormat);
    desc.colorAttachments = 2;
    pipelines_ = PipelineVariants(context, desc);
    pipelines_.check(surface_check_defines());
}

SkinScreenLightPass::Output SkinScreenLightPass::add(FrameGraph& graph, const FrameView& frame, const GpuObject& object,
                                                     const std::string& surface, const FacialMaps& facial,
                                                     const SkinPush& push)
{
    ImageDesc desc;
    desc.width = frame.width;
    desc.height = frame.height;
    Output out;
    desc.format = kHdrFormat;
    out.irradiance = graph.create("skin/screen-irradiance/" + surface, desc);
    desc.format = VK_FORMAT_R32_SFLOAT;
    out.viewDepth = graph.create("skin/screen-depth/" + surface, desc);
    desc.format = kDepthFormat;
    out.zbuffer = graph.create("skin/screen-zbuffer/" + surface, desc);
    PassBuilder pass = graph.add_pass("skin-screen-light/" + surface);
    pass.group(kSkinScreenSpaceGroup)
        .color(out.irradiance, LoadOp::Clear, glm::vec4(0.0f))  // alpha 0: not skin
        .color(out.viewDepth, LoadOp::Clear, glm::vec4(0.0f))
        .depth(out.zbuffer, LoadOp::Clear, 1.0f);
    declare_skin_inputs(pass, frame, facial);
    const VkPipeline pipeline = pipelines_.get(surface_defines(frame, object));
    pass.record(surface_draw(pipeline, frame, object, facial, push), record_screen_light);
    return out;
}

}  // namespace medusa
