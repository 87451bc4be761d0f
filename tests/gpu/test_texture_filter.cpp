// Anisotropic filtering in the shader (glsl/common/texture_anisotropic.glsl) against the exact
// mean over each pixel footprint, through glsl/common/filter_probe.comp: footprints up to 4:1 at
// every orientation on a texture of stripes, where an isotropic filter blurs across the stripes
// that the footprint's minor axis still resolves.
#include <cmath>
#include <limits>

#include "glsl/common/filter_probe_shared.h"
#include "harness.h"

using namespace medusa;
using namespace medusa::test;

namespace {

constexpr int kTextureSize = 256;
constexpr int kStripePeriod = 8;  // texels along v: 4 bright, 4 dark

ImageData stripes()
{
    ImageData image;
    image.name = "stripes";
    image.width = image.height = kTextureSize;
    image.channels = 1;
    for (int y = 0; y < kTextureSize; ++y)
        for (int x = 0; x < kTextureSize; ++x) image.pixels.push_back((y / (kStripePeriod / 2)) % 2 ? 1.0f : 0.0f);
    return image;
}

struct Footprint {
    glm::vec2 uv, duvdx, duvdy;
    bool hostile = false;  // NaN or infinite derivatives: only the shader's filter is evaluated
};

// Major axis `major` texels long at `degrees` from u, minor axis major / ratio across it; the
// centre moves over the stripes from case to case.
std::vector<Footprint> footprints()
{
    std::vector<Footprint> out;
    const float texel = 1.0f / kTextureSize;
    for (int degrees = 0; degrees < 180; degrees += 15)
        for (float ratio : {1.0f, 2.0f, 3.0f, 4.0f})
            for (float major : {4.0f, 8.0f, 16.0f}) {
                const float a = glm::radians(float(degrees));
                const glm::vec2 along(std::cos(a), std::sin(a)), across(-along.y, along.x);
                const float shift = float(out.size() % 7) * 1.37f;  // texels, against aligned centres
                out.push_back(
                    {glm::vec2(0.5f, 0.5f + shift * texel), along * major * texel, across * (major / ratio) * texel});
            }
    return out;
}

struct ProbeDispatch {
    VkPipeline pipeline;
    VkPipelineLayout layout;
    VkDescriptorSetLayout setLayout;
    VkImageView texture;
    VkSampler trilinear, anisotropic;
    VkBuffer cases;
    ImageRef result;
    uint32_t count;
};

void record_probe(PassContext& ctx, const ProbeDispatch& probe)
{
    const VkDescriptorSet set = ctx.allocate_set(probe.setLayout);
    DescriptorWriter(set)
        .image(FILTER_PROBE_BINDING_TRILINEAR, probe.texture, probe.trilinear)
        .image(FILTER_PROBE_BINDING_ANISOTROPIC, probe.texture, probe.anisotropic)
        .buffer(FILTER_PROBE_BINDING_CASES, probe.cases, 0, VK_WHOLE_SIZE)
        .storage_image(FILTER_PROBE_BINDING_RESULT, ctx.view(probe.result))
        .update(ctx.context.device());
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, probe.pipeline);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, probe.layout, 0, 1, &set, 0, nullptr);
    vkCmdDispatch(ctx.cmd, (probe.count + 63) / 64, 1, 1);
}

// Per footprint: the shader's anisotropic filter, the exact mean, trilinear, the device's anisotropic sampler.
ImageData run_probe(const std::vector<Footprint>& cases)
{
    Context& context = gpu();
    REQUIRE(cases.size() <= FILTER_PROBE_MAX_CASES);
    const Image texture = upload_texture(context, stripes(), VK_FORMAT_R16_UNORM, true);
    const SamplerHandle trilinear = create_sampler(context, SamplerKind::LinearRepeat);
    const SamplerHandle anisotropic = create_sampler(context, SamplerKind::TrilinearAnisoRepeat);
    std::vector<glm::vec4> block(2 * FILTER_PROBE_MAX_CASES, glm::vec4(0.0f));
    for (size_t i = 0; i < cases.size(); ++i) {
        block[2 * i] = glm::vec4(cases[i].uv, cases[i].hostile ? 1.0f : 0.0f, 0.0f);
        block[2 * i + 1] = glm::vec4(cases[i].duvdx, cases[i].duvdy);
    }
    Buffer uniforms(context, block.size() * sizeof(glm::vec4), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true);
    uniforms.write(block.data(), block.size() * sizeof(glm::vec4));
    constexpr VkShaderStageFlags compute = VK_SHADER_STAGE_COMPUTE_BIT;
    DescriptorSetLayoutHandle setLayout =
        create_set_layout(context, {sampler_binding(FILTER_PROBE_BINDING_TRILINEAR, compute),
                                    sampler_binding(FILTER_PROBE_BINDING_ANISOTROPIC, compute),
                                    uniform_binding(FILTER_PROBE_BINDING_CASES, compute),
                                    storage_image_binding(FILTER_PROBE_BINDING_RESULT)});
    PipelineLayoutHandle layout = create_pipeline_layout(context, {setLayout});
    PipelineHandle pipeline = create_compute_pipeline(context, "common/filter_probe.comp", layout);
    FrameGraph graph(context);
    return run_frame(graph, [&](FrameGraph& g) {
        ImageDesc desc;
        desc.format = VK_FORMAT_R32G32B32A32_SFLOAT;
        desc.width = uint32_t(cases.size());
        desc.height = 1;
        const ImageRef result = g.create("filter-probe", desc);
        const ProbeDispatch probe{pipeline,          layout,         setLayout, texture.view(),        trilinear.get(),
                                  anisotropic.get(), uniforms.get(), result,    uint32_t(cases.size())};
        g.add_pass("filter-probe").storage_write(result).record(probe, record_probe);
        return std::vector<ImageRef>{result};
    })[0];
}

}  // namespace

TEST_CASE("texture filter: anisotropic filtering in the shader follows the footprint's mean where trilinear blurs")
{
    const std::vector<Footprint> cases = footprints();
    const ImageData probe = run_probe(cases);
    double ours = 0.0, trilinear = 0.0, device = 0.0, worst = 0.0;
    for (int i = 0; i < int(cases.size()); ++i) {
        const float exact = texel(probe, i, 0, 1);
        ours += std::abs(texel(probe, i, 0, 0) - exact);
        trilinear += std::abs(texel(probe, i, 0, 2) - exact);
        device += std::abs(texel(probe, i, 0, 3) - exact);
        worst = std::max(worst, double(std::abs(texel(probe, i, 0, 0) - exact)));
    }
    const double n = double(cases.size());
    MESSAGE("mean |error| against the footprint's mean: shader ", ours / n, ", trilinear ", trilinear / n,
            ", device anisotropic ", device / n, "; shader worst ", worst);
    // Measured on llvmpipe: shader 0.008, trilinear 0.055, the device's anisotropic sampler 0.13
    // (lavapipe's elliptical weighted average weighs a wider, Gaussian footprint); worst 0.073.
    CHECK(ours / n < 0.02);
    CHECK(ours < trilinear / 3.0);
    CHECK(worst < 0.15);
    EXPECT_NO_VALIDATION();
}

TEST_CASE("texture filter: NaN and infinite derivatives give a finite value in the texture's range")
{
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    const glm::vec2 uv(0.5f), zero(0.0f);
    const std::vector<Footprint> cases = {{uv, {inf, 0.0f}, zero, true},
                                          {uv, {nan, nan}, {1e30f, 0.0f}, true},
                                          {uv, {-inf, inf}, {nan, 0.0f}, true},
                                          {uv, zero, zero, true}};
    const ImageData probe = run_probe(cases);
    for (int i = 0; i < int(cases.size()); ++i) {
        const float value = texel(probe, i, 0, 0);
        INFO("case " << i << ": " << value);
        CHECK(std::isfinite(value));
        CHECK(value >= 0.0f);
        CHECK(value <= 1.0f);
    }
    EXPECT_NO_VALIDATION();
}
