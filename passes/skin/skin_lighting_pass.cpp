#include "skin_lighting_pass.h"

#include "skin_profile.h"

namespace medusa {

namespace {

void record_lighting(PassContext& ctx, const SkinSurfaceDraw& draw)
{
    DescriptorWriter writer = skin_set_writer(ctx, draw);
    writer.update(ctx.context.device());
    draw_skin_surface(ctx, draw, writer.set());
}

}  // namespace

SkinLightingPass::SkinLightingPass(Context& context, FrameGraph& graph, const GpuScene& scene, const SkinShared& shared)
    : SkinSurfacePass(context, scene, shared, SKIN_BINDING_RHOD + 1)
{
    GraphicsPipelineDesc desc;
    desc.vertexShader = "skin/skin_texspace.vert";
    desc.fragmentShader = "skin/skin_lighting.frag";
    desc.layout = layout_;
    desc.renderPass = graph.compatible_render_pass({kHdrFormat, VK_FORMAT_R16G16_SFLOAT}, VK_FORMAT_UNDEFINED);
    desc.colorAttachments = 2;
    desc.depthTest = desc.depthWrite = false;
    desc.cull = VK_CULL_MODE_NONE;  // UV charts may be mirrored
    pipeline_ = create_graphics_pipeline(context, desc);
}

SkinLightingPass::Output SkinLightingPass::add(FrameGraph& graph, const FrameView& frame, const GpuObject& object,
                                               const std::string& surface, const FacialMaps& facial,
                                               const SkinPush& push, uint32_t size)
{
    ImageDesc desc;
    desc.format = kHdrFormat;
    desc.width = desc.height = size;
    Output out;
    out.irradiance = graph.create("skin/irradiance/" + surface, desc);
    desc.format = VK_FORMAT_R16G16_SFLOAT;
    out.stretch = graph.create("skin/stretch/" + surface, desc);
    PassBuilder pass = graph.add_pass("skin-light/" + surface);
    pass.group(kSkinTextureSpaceGroup)
        .render_area(push.texels, push.texels)                  // skinDetailScale: the used sub-rectangle only
        .color(out.irradiance, LoadOp::Clear, glm::vec4(0.0f))  // alpha 0: not covered
        .color(out.stretch, LoadOp::Clear, glm::vec4(0.0f));
    declare_skin_inputs(pass, frame, facial);
    pass.record(surface_draw(pipeline_, frame, object, facial, push, TextureFootprint::Isotropic), record_lighting);
    return out;
}

}  // namespace medusa
