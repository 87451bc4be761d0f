#include "skin_blur_pass.h"

#include <cmath>

namespace medusa {

namespace {

struct BlurPush {
    glm::vec4 step;     // direction, sigma in world units (spacing-corrected), detail scale
    glm::vec4 weights;  // taps 0, +-1, +-2, +-3
    glm::vec4 info;     // 1 / size
};

}  // namespace

SkinBlurPass::SkinBlurPass(Context& context, FrameGraph& graph, const GpuScene& scene)
    : context_(context), scene_(scene)
{
    setLayout_ = create_set_layout(context, {sampler_binding(0), sampler_binding(1)});
    layout_ = create_pipeline_layout(context, {setLayout_}, sizeof(BlurPush));
    pipeline_ = create_graphics_pipeline(
        context,
        fullscreen_pipeline_desc("skin_blur.frag", layout_,
                                 graph.compatible_render_pass({VK_FORMAT_R16G16B16A16_SFLOAT}, VK_FORMAT_UNDEFINED)));
}

SkinBlurPass::Chain SkinBlurPass::add(FrameGraph& graph, ImageRef irradiance, ImageRef stretch,
                                      const std::string& surface, float mmPerUnit, uint32_t size, uint32_t texels,
                                      KernelKind kind)
{
    ImageDesc desc;
    desc.format = VK_FORMAT_R16G16B16A16_SFLOAT;
    desc.width = desc.height = size;
    const BlurKernel kernel = blur_kernel(kind);
    Chain chain;
    chain.temp = graph.create("skin/temp/" + surface, desc);
    ImageRef source = irradiance;
    for (int i = 0; i < 6; ++i) {
        const std::string step = std::to_string(i + 1);
        chain.blurs[i] = graph.create("skin/blur" + step + "/" + surface, desc);
        const float sigmaWorld = std::sqrt(skin_step_variance(i)) / mmPerUnit;
        add_direction(graph, "skin-blur" + step + "-h/" + surface, source, stretch, chain.temp, {1.0f, 0.0f},
                      sigmaWorld, kernel, size, texels);
        add_direction(graph, "skin-blur" + step + "-v/" + surface, chain.temp, stretch, chain.blurs[i], {0.0f, 1.0f},
                      sigmaWorld, kernel, size, texels);
        source = chain.blurs[i];
    }
    return chain;
}

void SkinBlurPass::add_direction(FrameGraph& graph, const std::string& name, ImageRef source, ImageRef stretch,
                                 ImageRef target, glm::vec2 direction, float sigmaWorld, const BlurKernel& kernel,
                                 uint32_t size, uint32_t texels)
{
    BlurPush push;
    push.step = glm::vec4(direction, sigmaWorld * kernel.spacingScale, float(texels) / float(size));
    push.weights = glm::vec4(kernel.weights[0], kernel.weights[1], kernel.weights[2], kernel.weights[3]);
    push.info = glm::vec4(1.0f / float(size), 0.0f, 0.0f, 0.0f);
    // Every used texel is written (a full-viewport triangle); the rest is never read (taps clamp).
    graph.add_pass(name)
        .render_area(texels, texels)  // skinDetailScale: the used sub-rectangle only
        .sample(source)
        .sample(stretch)
        .color(target, LoadOp::DontCare)
        .record([this, source, stretch, push, texels](PassContext& ctx) {
            const VkDescriptorSet set = ctx.allocate_set(setLayout_);
            DescriptorWriter(set)
                .image(0, ctx.view(source), scene_.sampler(SamplerKind::LinearClamp))
                .image(1, ctx.view(stretch), scene_.sampler(SamplerKind::NearestClamp))
                .update(context_.device());
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
            vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set, 0, nullptr);
            vkCmdPushConstants(ctx.cmd, layout_, VK_SHADER_STAGE_ALL, 0, sizeof push, &push);
            vkCmdDraw(ctx.cmd, 3, 1, 0, 0);
        });
}

}  // namespace medusa
