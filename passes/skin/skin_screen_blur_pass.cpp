#include "skin_screen_blur_pass.h"

#include <cmath>
#include <stdexcept>

#include "skin_screen_kernel.h"

namespace medusa {

namespace {

static_assert(sizeof(glsl::SkinScreenBlurPush) == 32, "glsl/skin/skin_shared.h: SkinScreenBlurPush layout");

struct ScreenBlurDraw {
    VkPipeline pipeline;
    VkPipelineLayout layout;
    VkDescriptorSetLayout setLayout;
    VkSampler linear, nearest;
    VkBuffer kernel;
    ImageRef source, viewDepth;
    glsl::SkinScreenBlurPush push;
};

void record_screen_blur(PassContext& ctx, const ScreenBlurDraw& draw)
{
    const VkDescriptorSet set = ctx.allocate_set(draw.setLayout);
    DescriptorWriter(set)
        .image(SKIN_SCREEN_BINDING_SOURCE, ctx.view(draw.source), draw.linear)
        .image(SKIN_SCREEN_BINDING_DEPTH, ctx.view(draw.viewDepth), draw.nearest)
        .buffer(SKIN_SCREEN_BINDING_KERNEL, draw.kernel, 0, VK_WHOLE_SIZE)
        .update(ctx.context.device());
    draw_fullscreen(ctx.cmd, draw.pipeline, draw.layout, set, &draw.push, sizeof draw.push);
}

Buffer upload_kernel(Context& context, int taps)
{
    std::array<glm::vec4, SKIN_SCREEN_MAX_TAPS> packed{};
    const std::vector<ScreenKernelTap> kernel = screen_kernel(taps);
    for (size_t k = 0; k < kernel.size(); ++k) packed[k] = glm::vec4(kernel[k].weight, kernel[k].offsetMm);
    Buffer buffer(context, sizeof packed, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true);
    buffer.write(packed.data(), sizeof packed);
    return buffer;
}

}  // namespace

SkinScreenBlurPass::SkinScreenBlurPass(Context& context, FrameGraph& graph, const GpuScene& scene) : scene_(scene)
{
    setLayout_ = create_set_layout(
        context, {sampler_binding(SKIN_SCREEN_BINDING_SOURCE), sampler_binding(SKIN_SCREEN_BINDING_DEPTH),
                  uniform_binding(SKIN_SCREEN_BINDING_KERNEL, VK_SHADER_STAGE_FRAGMENT_BIT)});
    layout_ = create_pipeline_layout(context, {setLayout_}, sizeof(glsl::SkinScreenBlurPush));
    GraphicsPipelineDesc desc = fullscreen_pipeline_desc("skin/skin_screen_blur.frag", layout_,
                                                         graph.compatible_render_pass({kHdrFormat}, kDepthFormat));
    desc.depthTest = true;  // the triangle at z = 1 passes where the skin's depth is nearer: skin only
    desc.depthWrite = false;
    desc.depthCompare = VK_COMPARE_OP_GREATER;
    pipeline_ = create_graphics_pipeline(context, desc);
    for (size_t i = 0; i < kernels_.size(); ++i) kernels_[i] = upload_kernel(context, kScreenKernelTapChoices[i]);
}

const Buffer& SkinScreenBlurPass::kernel_buffer(int taps) const
{
    for (size_t i = 0; i < kernels_.size(); ++i)
        if (kScreenKernelTapChoices[i] == taps) return kernels_[i];
    throw std::logic_error("skin screen blur: no kernel of " + std::to_string(taps) + " taps");
}

SkinScreenBlurPass::Output SkinScreenBlurPass::add(FrameGraph& graph, const FrameView& frame,
                                                   const SkinScreenLightPass::Output& lit, const std::string& surface,
                                                   float mmPerUnit, int taps)
{
    ImageDesc desc;
    desc.format = kHdrFormat;
    desc.width = frame.width;
    desc.height = frame.height;
    const ImageRef temp = graph.create("skin/screen-temp/" + surface, desc);
    const ImageRef diffuse = graph.create("skin/screen-diffuse/" + surface, desc);
    glsl::SkinScreenBlurPush push{};
    push.focalPx = 0.5f * float(frame.height) / std::tan(0.5f * glm::radians(frame.camera.fovYDegrees));
    push.mmPerUnit = mmPerUnit;
    push.invWidth = 1.0f / float(frame.width);
    push.invHeight = 1.0f / float(frame.height);
    push.taps = uint32_t(taps);
    ScreenBlurDraw draw{pipeline_,
                        layout_,
                        setLayout_,
                        scene_.sampler(SamplerKind::LinearClamp),
                        scene_.sampler(SamplerKind::NearestClamp),
                        kernel_buffer(taps).get(),
                        lit.irradiance,
                        lit.viewDepth,
                        push};
    draw.push.directionX = 1;
    graph.add_pass("skin-screen-blur-x/" + surface)
        .group(kSkinScreenSpaceGroup)
        .sample(lit.irradiance)
        .sample(lit.viewDepth)
        .color(temp, LoadOp::Clear, glm::vec4(0.0f))
        .depth_read(lit.zbuffer)
        .record(draw, record_screen_blur);
    draw.source = temp;
    draw.push.directionX = 0;
    draw.push.directionY = 1;
    graph.add_pass("skin-screen-blur-y/" + surface)
        .group(kSkinScreenSpaceGroup)
        .sample(temp)
        .sample(lit.viewDepth)
        .color(diffuse, LoadOp::Clear, glm::vec4(0.0f))
        .depth_read(lit.zbuffer)
        .record(draw, record_screen_blur);
    return {temp, diffuse};
}

}  // namespace medusa
