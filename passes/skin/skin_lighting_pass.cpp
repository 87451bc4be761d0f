#include "skin_lighting_pass.h"

#include "skin_profile.h"

namespace medusa {

namespace {

struct LightingDraw {
    SkinSurfaceDraw surface;
    VkDescriptorSetLayout geometrySetLayout;
    SurfaceGeometry geometry;
};

// Set 4: the surface point of each texel, read with texelFetch.
VkDescriptorSet geometry_set(PassContext& ctx, const LightingDraw& draw)
{
    const VkSampler nearest = draw.surface.tables.nearest;
    DescriptorWriter writer(ctx.allocate_set(draw.geometrySetLayout));
    writer.image(SKIN_GEOMETRY_BINDING_POSITION, ctx.view(draw.geometry.position), nearest)
        .image(SKIN_GEOMETRY_BINDING_NORMALS, ctx.view(draw.geometry.normals), nearest)
        .image(SKIN_GEOMETRY_BINDING_ALBEDO, ctx.view(draw.geometry.albedo), nearest);
    writer.update(ctx.context.device());
    return writer.set();
}

void record_lighting(PassContext& ctx, const LightingDraw& draw)
{
    DescriptorWriter skinSet = skin_set_writer(ctx, draw.surface);
    skinSet.update(ctx.context.device());
    const VkDescriptorSet geometry = geometry_set(ctx, draw);
    bind_skin_surface(ctx, draw.surface, skinSet.set());
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.surface.layout, SKIN_GEOMETRY_SET, 1,
                            &geometry, 0, nullptr);
    vkCmdDraw(ctx.cmd, 3, 1, 0, 0);
}

}  // namespace

SkinLightingPass::SkinLightingPass(Context& context, FrameGraph& graph, const GpuScene& scene, const SkinShared& shared)
    : SkinSurfacePass(context, scene, shared, SKIN_BINDING_RHOD + 1)
{
    geometrySetLayout_ = create_set_layout(context, {sampler_binding(SKIN_GEOMETRY_BINDING_POSITION),
                                                     sampler_binding(SKIN_GEOMETRY_BINDING_NORMALS),
                                                     sampler_binding(SKIN_GEOMETRY_BINDING_ALBEDO)});
    lightingLayout_ = create_pipeline_layout(
        context, {scene.frame_layout(), scene.material_layout(), shared.bump.layout(), setLayout_, geometrySetLayout_},
        sizeof(SkinPush));
    GraphicsPipelineDesc lighting = fullscreen_pipeline_desc(
        "skin/skin_lighting.frag", lightingLayout_, graph.compatible_render_pass({kHdrFormat}, VK_FORMAT_UNDEFINED));
    lighting.defines = scene.light_defines();
    lightingPipeline_ = create_graphics_pipeline(context, lighting);
}

ImageRef SkinLightingPass::add(FrameGraph& graph, const FrameView& frame, const GpuObject& object,
                               const std::string& surface, const FacialMaps& facial, const SurfaceGeometry& geometry,
                               const SkinPush& push, uint32_t size)
{
    ImageDesc desc;
    desc.width = desc.height = size;
    desc.format = kHdrFormat;
    const ImageRef irradiance = graph.create("skin/irradiance/" + surface, desc);
    PassBuilder pass = graph.add_pass("skin-light/" + surface);
    pass.group(kSkinTextureSpaceGroup)
        .render_area(push.texels, push.texels)
        .color(irradiance, LoadOp::Clear, glm::vec4(0.0f))  // alpha 0: not covered
        .sample(geometry.position)
        .sample(geometry.normals)
        .sample(geometry.albedo);
    declare_skin_maps(pass, frame, facial);
    SkinSurfaceDraw draw = surface_draw(lightingPipeline_.get(), frame, object, facial, push);
    draw.layout = lightingLayout_;
    pass.record(LightingDraw{draw, geometrySetLayout_, geometry}, record_lighting);
    return irradiance;
}

}  // namespace medusa
