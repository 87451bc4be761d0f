#include "skin_composite_pass.h"

#include "skin_profile.h"

namespace medusa {

namespace {

struct CompositeDraw {
    SkinSurfaceDraw surface;
    std::array<ImageRef, SKIN_GAUSSIANS> blurs;
};

struct ScreenCompositeDraw {
    SkinSurfaceDraw surface;
    ImageRef diffuse, viewDepth;
};

void record_screen_composite(PassContext& ctx, const ScreenCompositeDraw& draw)
{
    DescriptorWriter writer = skin_set_writer(ctx, draw.surface);
    writer.image(SKIN_BINDING_SCREEN_DIFFUSE, ctx.view(draw.diffuse), draw.surface.tables.nearest)
        .image(SKIN_BINDING_SCREEN_DEPTH, ctx.view(draw.viewDepth), draw.surface.tables.nearest)
        .update(ctx.context.device());
    draw_skin_surface(ctx, draw.surface, writer.set());
}

void record_composite(PassContext& ctx, const CompositeDraw& draw)
{
    DescriptorWriter writer = skin_set_writer(ctx, draw.surface);
    for (uint32_t i = 0; i < SKIN_GAUSSIANS; ++i)
        writer.image(SKIN_BINDING_BLURRED + i, ctx.view(draw.blurs[i]), draw.surface.tables.linear);
    writer.update(ctx.context.device());
    draw_skin_surface(ctx, draw.surface, writer.set());
}

}  // namespace

SkinCompositePass::SkinCompositePass(Context& context, FrameGraph& graph, const GpuScene& scene,
                                     const SkinShared& shared)
    : SkinSurfacePass(context, scene, shared, SKIN_BINDING_BLURRED + SKIN_GAUSSIANS)
{
    pipeline_ = ScenePipeline(context, graph, scene_pipeline_desc("skin/skin_composite.frag", layout_, scene));
    pipeline_.check(surface_check_defines());
}

void SkinCompositePass::add(FrameGraph& graph, const FrameView& frame, const GpuObject& object,
                            const std::string& surface, const FacialMaps& facial,
                            const std::array<ImageRef, SKIN_GAUSSIANS>& blurs, const SkinPush& push)
{
    PassBuilder pass = graph.add_pass("skin-composite/" + surface);
    pass.group(kSkinCompositeGroup).color(frame.hdr, LoadOp::Load).depth(frame.depth, LoadOp::Load);
    declare_skin_inputs(pass, frame, facial);
    for (ImageRef blur : blurs) pass.sample(blur);
    const VkPipeline pipeline = pipeline_.get(frame.samples, surface_defines(frame, object));
    pass.record(CompositeDraw{surface_draw(pipeline, frame, object, facial, push), blurs}, record_composite);
}

SkinScreenCompositePass::SkinScreenCompositePass(Context& context, FrameGraph& graph, const GpuScene& scene,
                                                 const SkinShared& shared)
    : SkinSurfacePass(context, scene, shared, SKIN_BINDING_SCREEN_DEPTH + 1)
{
    GraphicsPipelineDesc desc = scene_pipeline_desc("skin/skin_composite.frag", layout_, scene);
    desc.defines.push_back("SKIN_SCREEN_DIFFUSE");
    pipeline_ = ScenePipeline(context, graph, desc);
    pipeline_.check(surface_check_defines());
}

void SkinScreenCompositePass::add(FrameGraph& graph, const FrameView& frame, const GpuObject& object,
                                  const std::string& surface, const FacialMaps& facial, ImageRef diffuse,
                                  ImageRef viewDepth, const SkinPush& push)
{
    PassBuilder pass = graph.add_pass("skin-composite/" + surface);
    pass.group(kSkinCompositeGroup).color(frame.hdr, LoadOp::Load).depth(frame.depth, LoadOp::Load);
    declare_skin_inputs(pass, frame, facial);
    pass.sample(diffuse).sample(viewDepth);
    const VkPipeline pipeline = pipeline_.get(frame.samples, surface_defines(frame, object));
    const SkinSurfaceDraw draw = surface_draw(pipeline, frame, object, facial, push);
    pass.record(ScreenCompositeDraw{draw, diffuse, viewDepth}, record_screen_composite);
}

}  // namespace medusa
