#include "tonemap.h"

#include "glsl/base/base_shared.h"

namespace medusa {

namespace {

struct TonemapDraw {
    VkPipeline pipeline;  // of the input's component type
    VkPipelineLayout layout;
    VkDescriptorSetLayout setLayout;
    VkSampler sampler;
    ImageRef input;
    glsl::TonemapPush push;
};
static_assert(sizeof(glsl::TonemapPush) == 16, "glsl/base/base_shared.h: TonemapPush layout");

void record_tonemap(PassContext& ctx, const TonemapDraw& draw)
{
    const VkDescriptorSet set = ctx.allocate_set(draw.setLayout);
    DescriptorWriter(set)
        .image(TONEMAP_BINDING_SOURCE, ctx.view(draw.input), draw.sampler)
        .update(ctx.context.device());
    draw_fullscreen(ctx.cmd, draw.pipeline, draw.layout, set, &draw.push, sizeof draw.push);
}

class TonemapPass final : public Technique {
public:
    explicit TonemapPass(const TechniqueSetup& setup) : context_(setup.context), scene_(setup.scene)
    {
        setLayout_ = create_set_layout(setup.context, {sampler_binding(TONEMAP_BINDING_SOURCE)});
        layout_ = create_pipeline_layout(setup.context, {setLayout_}, sizeof(glsl::TonemapPush));
        GraphicsPipelineDesc desc =
            fullscreen_pipeline_desc("base/tonemap.frag", layout_,
                                     setup.graph.compatible_render_pass({setup.outputFormat}, VK_FORMAT_UNDEFINED));
        pipeline_ = create_graphics_pipeline(setup.context, desc);
        desc.defines = {"TONEMAP_SOURCE_UINT"};
        uintDesc_ = desc;
    }

    void declare(FrameGraph& graph, const FrameView& frame) override
    {
        const bool raw = frame.shownImage.valid();
        const ImageRef input = raw ? frame.shownImage : frame.hdr;
        // The viewer may show any image the frame wrote: integer ones through a usampler, and
        // those the device cannot filter (depth, integers) with nearest sampling.
        const VkFormat format = graph.desc(input).format;
        const bool ids = is_uint_format(format);
        const bool filterable = !ids && !is_depth_format(format);
        if (ids && !uintPipeline_) uintPipeline_ = create_graphics_pipeline(context_, uintDesc_);  // on first use
        TonemapDraw draw{ids ? uintPipeline_.get() : pipeline_.get(),
                         layout_,
                         setLayout_,
                         scene_.sampler(filterable ? SamplerKind::LinearClamp : SamplerKind::NearestClamp),
                         input,
                         {}};
        draw.push.exposure = scene_.scene().exposure;
        draw.push.showRaw = raw ? 1u : 0u;
        graph.add_pass("tonemap").sample(draw.input).color(frame.output, LoadOp::DontCare).record(draw, record_tonemap);
    }

private:
    Context& context_;
    const GpuScene& scene_;
    DescriptorSetLayoutHandle setLayout_;
    PipelineLayoutHandle layout_;
    PipelineHandle pipeline_;
    GraphicsPipelineDesc uintDesc_;  // unsigned integer images (the viewer): made when first shown
    PipelineHandle uintPipeline_;
};

}  // namespace

const TechniqueInfo& tonemap_technique()
{
    static const TechniqueInfo info{
        .name = "tonemap",
        .benchGroups = {{"tonemap", "tone mapping"}},
        .create = [](const TechniqueSetup& setup) -> std::unique_ptr<Technique> {
            return std::make_unique<TonemapPass>(setup);
        },
        .afterResolve = true,
    };
    return info;
}

}  // namespace medusa
