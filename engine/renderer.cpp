#include "renderer.h"

#include <cmath>

#include "passes/boa_pass.h"
#include "passes/crystal_pass.h"
#include "passes/forward_pass.h"
#include "passes/skin_passes.h"
#include "passes/shadow_pass.h"
#include "passes/sky_pass.h"
#include "passes/tonemap_pass.h"

namespace medusa {

Renderer::Renderer(Context& context, FrameGraph& graph, GpuScene& scene, VkFormat outputFormat)
    : context_(context), scene_(scene)
{
    shadow_ = std::make_unique<ShadowPass>(context, graph, scene);
    forward_ = std::make_unique<ForwardPass>(context, graph, scene);
    skin_ = std::make_unique<SkinPasses>(context, graph, scene);
    boa_ = std::make_unique<BoaPass>(context, graph, scene);
    crystal_ = std::make_unique<CrystalPass>(context, graph, scene);
    sky_ = std::make_unique<SkyPass>(context, graph, scene);
    tonemap_ = std::make_unique<TonemapPass>(context, graph, scene, outputFormat);
}

Renderer::~Renderer() = default;

FrameUniforms make_frame_uniforms(const GpuScene& gpuScene, const Camera& camera, uint32_t width, uint32_t height)
{
    const Scene& scene = gpuScene.scene();
    FrameUniforms u{};
    u.view = camera.view();
    u.proj = camera.projection(float(width) / float(height));
    u.viewProj = u.proj * u.view;
    u.invViewProj = glm::inverse(u.viewProj);
    u.cameraPosition = glm::vec4(camera.position, 1.0f);
    u.viewport = glm::vec4(float(width), float(height), 1.0f / width, 1.0f / height);
    u.environmentInfo = glm::vec4(scene.environment.kind == EnvironmentKind::Sky ? 1.0f : scene.environment.intensity,
                                  float(gpuScene.environment().desc().mipLevels), 0.0f, 0.0f);
    int keyLight = -1;
    const int count = std::min<int>(kMaxLights, static_cast<int>(scene.lights.size()));
    for (int i = 0; i < count; ++i) {
        const Light& light = scene.lights[i];
        const bool key = light.castsShadow && keyLight < 0;
        if (key) keyLight = i;
        u.lights[i].positionType = glm::vec4(light.position, light.type == LightType::Spot ? 1.0f : 0.0f);
        u.lights[i].directionCos =
            glm::vec4(glm::normalize(light.direction), std::cos(glm::radians(light.coneDegrees)));
        u.lights[i].color = glm::vec4(light.color * light.intensity, key ? 1.0f : 0.0f);
    }
    u.lightCount = glm::ivec4(count, 0, 0, 0);
    for (int i = 0; i < 9; ++i) u.irradianceSH[i] = glm::vec4(gpuScene.irradiance_sh()[i], 0.0f);
    if (keyLight >= 0) {
        float depthRange = 1.0f;
        u.shadowViewProj = ShadowPass::light_matrix(scene.lights[keyLight], gpuScene.bounds(), depthRange);
        u.shadowInfo = glm::vec4(1.0f / ShadowPass::kSize, 1.0f, float(keyLight), depthRange);
    }
    return u;
}

void Renderer::build_frame(FrameGraph& graph, const Camera& camera, uint32_t width, uint32_t height, ImageRef output,
                           const FrameOptions& options)
{
    scene_.write_frame(make_frame_uniforms(scene_, camera, width, height));

    ImageDesc shadowDesc;
    shadowDesc.format = kDepthFormat;
    shadowDesc.width = shadowDesc.height = ShadowPass::kSize;
    ImageDesc hdrDesc;
    hdrDesc.format = kHdrFormat;
    hdrDesc.width = width;
    hdrDesc.height = height;
    ImageDesc depthDesc = hdrDesc;
    depthDesc.format = kDepthFormat;

    frame_ = std::make_unique<FrameView>(FrameView{scene_, camera, width, height});
    frame_->shadowMap = graph.create("shadow-map", shadowDesc);
    frame_->hdr = graph.create("hdr", hdrDesc);
    frame_->depth = graph.create("depth", depthDesc);
    frame_->options = options;
    frame_->skinDetailScale = SkinPasses::choose_detail_scale(options, scene_, camera, height);

    shadow_->add(graph, *frame_);
    forward_->add(graph, *frame_);
    skin_->add(graph, *frame_);  // every skin surface in turn, sharing one set of targets
    boa_->add(graph, *frame_);
    crystal_->add(graph, *frame_);
    sky_->add(graph, *frame_);
    tonemap_->exposure = scene_.scene().exposure;
    tonemap_->add(graph, *frame_, output, options.showImage.empty() ? ImageRef{} : graph.find(options.showImage));
}

}  // namespace medusa
