#include "skin_blur_pass.h"

#include <cmath>

namespace medusa {

namespace {

static_assert(sizeof(glsl::SkinBlurPush) == 48, "glsl/skin/skin_shared.h: SkinBlurPush layout");

struct BlurDraw {
    VkPipeline pipeline;
    VkPipelineLayout layout;
    VkDescriptorSetLayout setLayout;
    VkSampler linear, nearest;
    ImageRef source, stretch;
    glsl::SkinBlurPush push;
};

void record_blur(PassContext& ctx, const BlurDraw& draw)
{
    const VkDescriptorSet set = ctx.allocate_set(draw.setLayout);
    DescriptorWriter(set)
        .image(SKIN_BLUR_BINDING_SOURCE, ctx.view(draw.source), draw.linear)
        .image(SKIN_BLUR_BINDING_STRETCH, ctx.view(draw.stretch), draw.nearest)
        .update(ctx.context.device());
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.pipeline);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.layout, 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(ctx.cmd, draw.layout, VK_SHADER_STAGE_ALL, 0, sizeof draw.push, &draw.push);
    vkCmdDraw(ctx.cmd, 3, 1, 0, 0);
}

}  // namespace

SkinBlurPass::SkinBlurPass(Context& context, FrameGraph& graph, const GpuScene& scene) : scene_(scene)
{
    setLayout_ = create_set_layout(
        context, {sampler_binding(SKIN_BLUR_BINDING_SOURCE), sampler_binding(SKIN_BLUR_BINDING_STRETCH)});
    layout_ = create_pipeline_layout(context, {setLayout_}, sizeof(glsl::SkinBlurPush));
    pipeline_ = create_graphics_pipeline(
        context, fullscreen_pipeline_desc("skin/skin_blur.frag", layout_,
                                          graph.compatible_render_pass({kHdrFormat}, VK_FORMAT_UNDEFINED)));
}

SkinBlurPass::Chain SkinBlurPass::add(FrameGraph& graph, ImageRef irradiance, ImageRef stretch,
                                      const std::string& surface, float mmPerUnit, uint32_t size, uint32_t texels,
                                      KernelKind kind)
{
    ImageDesc desc;
    desc.format = kHdrFormat;
    desc.width = desc.height = size;
    const BlurKernel kernel = blur_kernel(kind);
    glsl::SkinBlurPush push{};
    push.tapWeights = glm::vec4(kernel.weights[0], kernel.weights[1], kernel.weights[2], kernel.weights[3]);
    push.detailScale = float(texels) / float(size);
    push.invSize = 1.0f / float(size);
    Chain chain;
    chain.temp = graph.create("skin/temp/" + surface, desc);
    ImageRef source = irradiance;
    for (int i = 0; i < SKIN_GAUSSIANS; ++i) {
        const std::string step = std::to_string(i + 1);
        chain.blurs[i] = graph.create("skin/blur" + step + "/" + surface, desc);
        push.sigmaWorld = std::sqrt(skin_step_variance(i)) / mmPerUnit * kernel.spacingScale;
        push.directionU = 1.0f;
        push.directionV = 0.0f;
        add_direction(graph, "skin-blur" + step + "-h/" + surface, source, stretch, chain.temp, push, texels);
        push.directionU = 0.0f;
        push.directionV = 1.0f;
        add_direction(graph, "skin-blur" + step + "-v/" + surface, chain.temp, stretch, chain.blurs[i], push, texels);
        source = chain.blurs[i];
    }
    return chain;
}

void SkinBlurPass::add_direction(FrameGraph& graph, const std::string& name, ImageRef source, ImageRef stretch,
                                 ImageRef target, const glsl::SkinBlurPush& push, uint32_t texels)
{
    const BlurDraw draw{pipeline_,
                        layout_,
                        setLayout_,
                        scene_.sampler(SamplerKind::LinearClamp),
                        scene_.sampler(SamplerKind::NearestClamp),
                        source,
                        stretch,
                        push};
    // Every used texel is written (a full-viewport triangle); the rest is never read (taps clamp).
    graph.add_pass(name)
        .group(kSkinTextureSpaceGroup)
        .render_area(texels, texels)  // skinDetailScale: the used sub-rectangle only
        .sample(source)
        .sample(stretch)
        .color(target, LoadOp::DontCare)
        .record(draw, record_blur);
}

}  // namespace medusa
