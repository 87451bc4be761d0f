#include "skin_blur_pass.h"

#include <algorithm>
#include <cmath>

namespace medusa {

namespace {

static_assert(sizeof(glsl::SkinBlurPush) == 48, "glsl/skin/skin_shared.h: SkinBlurPush layout");

struct BlurDraw {
    VkPipeline pipeline;
    VkPipelineLayout layout;
    VkDescriptorSetLayout setLayout;
    VkSampler linear, nearest;
    VkBuffer spacing;
    ImageRef source, stretch;
    glsl::SkinBlurPush push;
};

void record_blur(PassContext& ctx, const BlurDraw& draw)
{
    const VkDescriptorSet set = ctx.allocate_set(draw.setLayout);
    DescriptorWriter(set)
        .image(SKIN_BLUR_BINDING_SOURCE, ctx.view(draw.source), draw.linear)
        .image(SKIN_BLUR_BINDING_STRETCH, ctx.view(draw.stretch), draw.nearest)
        .buffer(SKIN_BLUR_BINDING_SPACING, draw.spacing, 0, VK_WHOLE_SIZE)
        .update(ctx.context.device());
    draw_fullscreen(ctx.cmd, draw.pipeline, draw.layout, set, &draw.push, sizeof draw.push);
}

// The kernel's spacing table (blur_spacing_table()) as the shader's uniform block; written once.
Buffer upload_spacing_table(Context& context, KernelKind kind)
{
    const std::vector<float> table = blur_spacing_table(blur_kernel(kind));
    Buffer buffer(context, table.size() * sizeof(float), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true);
    buffer.write(table.data(), table.size() * sizeof(float));
    return buffer;
}

}  // namespace

SkinBlurPass::SkinBlurPass(Context& context, FrameGraph& graph, const GpuScene& scene)
    : scene_(scene), spacing_{upload_spacing_table(context, KernelKind::ExactGaussian),
                              upload_spacing_table(context, KernelKind::Reference7Tap)}
{
    setLayout_ = create_set_layout(context, {sampler_binding(SKIN_BLUR_BINDING_SOURCE),
                                             sampler_binding(SKIN_BLUR_BINDING_STRETCH),
                                             uniform_binding(SKIN_BLUR_BINDING_SPACING, VK_SHADER_STAGE_FRAGMENT_BIT)});
    layout_ = create_pipeline_layout(context, {setLayout_}, sizeof(glsl::SkinBlurPush));
    GraphicsPipelineDesc desc = fullscreen_pipeline_desc(
        "skin/skin_blur.frag", layout_, graph.compatible_render_pass({kHdrFormat}, VK_FORMAT_UNDEFINED));
    for (int skip = 0; skip < 2; ++skip) {
        desc.defines = {"SKIN_BLUR_SKIP_OUTER=" + std::to_string(skip)};
        pipelines_[skip] = create_graphics_pipeline(context, desc);
    }
}

SkinBlurPass::Chain SkinBlurPass::add(FrameGraph& graph, ImageRef irradiance, ImageRef stretch,
                                      const std::string& surface, float mmPerUnit, SurfaceStretch surfaceStretch,
                                      uint32_t size, uint32_t texels, KernelKind kind)
{
    ImageDesc desc;
    desc.format = kHdrFormat;
    desc.width = desc.height = size;
    const BlurKernel kernel = blur_kernel(kind);
    glsl::SkinBlurPush push{};
    push.tapWeights = glm::vec4(kernel.weights[0], kernel.weights[1], kernel.weights[2], kernel.weights[3]);
    push.kernelVariance = kernel_variance(kernel.weights);
    push.kernelWeightSum = kernel.weights[0] + 2.0f * (kernel.weights[1] + kernel.weights[2] + kernel.weights[3]);
    push.detailScale = float(texels) / float(size);
    push.invSize = 1.0f / float(size);
    Chain chain;
    chain.temp = graph.create("skin/temp/" + surface, desc);
    // Blur 1 at the densest texels, in texels^2: below kSubTexelVariance it is the irradiance.
    const float texelsPerMm = surfaceStretch.densest * float(texels) / mmPerUnit;
    const bool skipFirst =
        surfaceStretch.densest > 0.0f && kSkinVariances[0] * texelsPerMm * texelsPerMm < kSubTexelVariance;
    ImageRef source = irradiance;
    float realized = 0.0f;  // the variance (mm^2) of `source`
    for (int i = 0; i < SKIN_GAUSSIANS; ++i) {
        if (i == 0 && skipFirst) {
            chain.blurs[0] = irradiance;
            continue;
        }
        const std::string step = std::to_string(i + 1);
        chain.blurs[i] = graph.create("skin/blur" + step + "/" + surface, desc);
        push.sigmaWorld = std::sqrt(kSkinVariances[i] - realized) / mmPerUnit;
        // Narrow (below one texel) on at least three quarters of the surface: measured faster with
        // the outer taps skipped where narrow, and slower when fewer texels are (docs/benchmark.md).
        const float typicalSigma = push.sigmaWorld * surfaceStretch.typical * float(texels);
        const bool narrow = surfaceStretch.typical > 0.0f && typicalSigma < 1.0f;
        push.directionU = 1.0f;
        push.directionV = 0.0f;
        add_direction(graph, "skin-blur" + step + "-h/" + surface, {source, stretch, chain.temp, kind, narrow}, push,
                      texels);
        push.directionU = 0.0f;
        push.directionV = 1.0f;
        add_direction(graph, "skin-blur" + step + "-v/" + surface, {chain.temp, stretch, chain.blurs[i], kind, narrow},
                      push, texels);
        source = chain.blurs[i];
        realized = kSkinVariances[i];
    }
    return chain;
}

namespace {

// Each triangle's stretch and world area, sorted by stretch.
std::vector<std::pair<float, float>> stretch_by_area(const Object& object)
{
    const MeshData& mesh = *object.mesh;
    const glm::mat3 model(object.transform);
    std::vector<std::pair<float, float>> stretchAndArea;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const Vertex& a = mesh.vertices[mesh.indices[t]];
        const Vertex& b = mesh.vertices[mesh.indices[t + 1]];
        const Vertex& c = mesh.vertices[mesh.indices[t + 2]];
        const glm::vec3 e1 = model * (b.position - a.position), e2 = model * (c.position - a.position);
        const glm::vec2 d1 = b.uv - a.uv, d2 = c.uv - a.uv;
        const float det = d1.x * d2.y - d2.x * d1.y;
        const float area = glm::length(glm::cross(e1, e2));
        if (std::abs(det) < 1e-20f || area <= 0.0f) continue;
        const glm::vec3 dPdu = (e1 * d2.y - e2 * d1.y) / det, dPdv = (e2 * d1.x - e1 * d2.x) / det;
        stretchAndArea.push_back({1.0f / std::min(glm::length(dPdu), glm::length(dPdv)), area});
    }
    std::sort(stretchAndArea.begin(), stretchAndArea.end());
    return stretchAndArea;
}

// The stretch below which `share` of the area of `sorted` (stretch_by_area) lies; 0 for none.
float stretch_percentile(const std::vector<std::pair<float, float>>& sorted, double share)
{
    if (sorted.empty()) return 0.0f;
    double total = 0.0, below = 0.0;
    for (const auto& entry : sorted) total += entry.second;
    for (const auto& [stretch, area] : sorted) {
        below += area;
        if (below >= share * total) return stretch;
    }
    return sorted.back().first;
}

}  // namespace

SurfaceStretch surface_stretch(const Object& object)
{
    const std::vector<std::pair<float, float>> sorted = stretch_by_area(object);
    return {stretch_percentile(sorted, 0.99), stretch_percentile(sorted, 0.75)};
}

void SkinBlurPass::add_direction(FrameGraph& graph, const std::string& name, const Direction& images,
                                 const glsl::SkinBlurPush& push, uint32_t texels)
{
    const BlurDraw draw{pipelines_[images.narrow ? 1 : 0].get(),
                        layout_,
                        setLayout_,
                        scene_.sampler(SamplerKind::LinearClamp),
                        scene_.sampler(SamplerKind::NearestClamp),
                        spacing_[images.kind == KernelKind::Reference7Tap ? 1 : 0].get(),
                        images.source,
                        images.stretch,
                        push};
    // Every used texel is written (a full-viewport triangle); the rest is never read (taps clamp).
    graph.add_pass(name)
        .group(kSkinTextureSpaceGroup)
        .render_area(texels, texels)  // skinDetailScale: the used sub-rectangle only
        .sample(images.source)
        .sample(images.stretch)
        .color(images.target, LoadOp::DontCare)
        .record(draw, record_blur);
}

}  // namespace medusa
