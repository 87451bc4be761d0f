#include "skin_passes.h"

#include "detail_scale.h"
#include "normal_from_height.h"
#include "skin_blur_pass.h"
#include "skin_composite_pass.h"
#include "skin_lighting_pass.h"
#include "skin_shadow_pass.h"

namespace medusa {

namespace {
constexpr float kDefaultBumpHeight = 0.0004f;  // world units of a height of 1 (0.4 mm on a bust in metres)
}

VkDeviceSize texture_space_bytes(const FrameGraph& graph)
{
    return graph.transient_bytes_with_prefix("skin/");
}

SkinPasses::SkinPasses(Context& context, FrameGraph& graph, const GpuScene& scene) : scene_(scene)
{
    const std::vector<const GpuObject*> skin = scene.objects_of(MaterialType::Skin);
    for (const GpuObject* object : skin) params_.push_back(read_skin_params(scene.scene(), *object->object));
    bump_ = std::make_unique<BumpSets>(context, scene, skin, kDefaultBumpHeight);
    beckmann_ = upload_texture(context, beckmann_table(), VK_FORMAT_R32_SFLOAT, false);
    rhod_ = upload_texture(context, rhod_table(), VK_FORMAT_R32_SFLOAT, false);
    shared_ = std::make_unique<SkinShared>(SkinShared{*bump_, beckmann_, rhod_});
    shadow_ = std::make_unique<SkinShadowPass>(context, graph, scene);
    lighting_ = std::make_unique<SkinLightingPass>(context, graph, scene, *shared_);
    blur_ = std::make_unique<SkinBlurPass>(context, graph, scene);
    composite_ = std::make_unique<SkinCompositePass>(context, graph, scene, *shared_);
}

SkinPasses::~SkinPasses() = default;

float SkinPasses::choose_detail_scale(const FrameOptions& options, const GpuScene& scene, const Camera& camera,
                                      uint32_t height)
{
    std::vector<Sphere> spheres;
    for (const GpuObject* object : scene.objects_of(MaterialType::Skin)) spheres.push_back(object->bounds);
    return medusa::choose_detail_scale(options.detailScale, options.shotDetailScale, spheres, camera, height);
}

void SkinPasses::add(FrameGraph& graph, const FrameView& frame)
{
    surfaces_.clear();
    const std::vector<const GpuObject*> skin = frame.scene.objects_of(MaterialType::Skin);
    const uint32_t texels = detail_texels(frame.skinDetailScale, size_);
    for (size_t i = 0; i < skin.size(); ++i) {
        Surface s;
        s.name = skin[i]->object->name;
        s.object = skin[i];
        s.params = params_[i];
        s.texels = texels;
        const FacialLight light = SkinShadowPass::facial_light(frame.scene.scene(), skin[i]->bounds);

        SkinPush push;
        push.facialViewProj = light.viewProj;
        push.material = glm::vec4(s.params.mmPerUnit, s.params.mixRatio, s.params.roughness, s.params.rhoS);
        push.facial = glm::vec4(s.params.translucency, float(texels) / float(size_), light.nearPlane, light.farPlane);
        push.info = glm::vec4(light.orthographic ? 1.0f : 0.0f, light.present ? 1.0f : 0.0f,
                              float(static_cast<int>(frame.options.bumpForm)), float(texels));
        // Offset along the normal against acne: two texels of the facial map's footprint.
        push.extra = glm::vec4(4.0f * skin[i]->bounds.radius / float(texels), float(size_),
                               frame.options.skinSeamMask ? 1.0f : 0.0f, 0.0f);

        s.shadow = shadow_->add(graph, frame, *skin[i], s.name, light, size_, texels);
        const SkinLightingPass::Output lit = lighting_->add(graph, frame, *skin[i], s.name, s.shadow, push, size_);
        s.irradiance = lit.irradiance;
        s.stretch = lit.stretch;
        const SkinBlurPass::Chain chain =
            blur_->add(graph, lit.irradiance, lit.stretch, s.name, s.params.mmPerUnit, size_, texels, kernel_);
        s.temp = chain.temp;
        s.blurs = chain.blurs;
        composite_->add(graph, frame, *skin[i], s.name, s.shadow, s.blurs, push);
        surfaces_.push_back(s);
    }
}

}  // namespace medusa
