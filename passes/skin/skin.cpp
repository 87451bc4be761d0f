#include "skin.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "detail_scale.h"
#include "passes/bump/bump.h"
#include "passes/bump/bump_sets.h"
#include "seam_gutter.h"
#include "skin_blur_pass.h"
#include "skin_composite_pass.h"
#include "skin_geometry_pass.h"
#include "skin_lighting_pass.h"
#include "skin_screen_blur_pass.h"
#include "skin_screen_kernel.h"
#include "skin_screen_light_pass.h"
#include "skin_shadow_pass.h"

namespace medusa {

namespace {

// How far a seam copy reaches from its seam, in millimetres on the surface: 4 sigma of the
// profile's widest Gaussian, where its weight left outside is 6e-5.
const float kSeamReachMm = 4.0f * std::sqrt(kSkinVariances[SKIN_GAUSSIANS - 1]);

}  // namespace

SkinTechnique::SkinTechnique(const TechniqueSetup& setup)
    : scene_(setup.scene), objects_(setup.scene.objects_of("skin")), size_(kSkinTextureSize)
{
    const std::string file = setup.scene.scene().file.string();
    for (const GpuObject* object : objects_) {
        params_.push_back(read_skin_params(ParamReader(file, *object->object)));
        stretch_.push_back(surface_stretch(*object->object));
        const SeamGutter gutter = build_seam_gutter(*object->object->mesh, object->object->transform,
                                                    kSeamReachMm / params_.back().mmPerUnit);
        gutters_.push_back(upload_gutter(setup.context, gutter));
        borders_.push_back(texture_space_border(gutter.overflow));
    }
    bump_ = std::make_unique<BumpSets>(setup.context, setup.scene, objects_, kSkinDefaultBumpHeight);
    beckmann_ = upload_texture(setup.context, beckmann_table(), VK_FORMAT_R32_SFLOAT, false);
    rhod_ = upload_texture(setup.context, rhod_table(), VK_FORMAT_R32_SFLOAT, false);
    shared_ = std::make_unique<SkinShared>(SkinShared{*bump_, beckmann_, rhod_});
    shadow_ = std::make_unique<SkinShadowPass>(setup.context, setup.graph, setup.scene);
    geometry_ = std::make_unique<SkinGeometryPass>(setup.context, setup.graph, setup.scene, *shared_);
    lighting_ = std::make_unique<SkinLightingPass>(setup.context, setup.graph, setup.scene, *shared_);
    blur_ = std::make_unique<SkinBlurPass>(setup.context, setup.graph, setup.scene);
    composite_ = std::make_unique<SkinCompositePass>(setup.context, setup.graph, setup.scene, *shared_);
    screenLight_ = std::make_unique<SkinScreenLightPass>(setup.context, setup.graph, setup.scene, *shared_);
    screenBlur_ = std::make_unique<SkinScreenBlurPass>(setup.context, setup.graph, setup.scene);
    screenComposite_ = std::make_unique<SkinScreenCompositePass>(setup.context, setup.graph, setup.scene, *shared_);
}

SkinTechnique::~SkinTechnique() = default;

float SkinTechnique::choose_detail_scale(const FrameView& frame, const GpuObject& object) const
{
    return medusa::choose_detail_scale(frame.options.scale(detail_scale_option()), {object.bounds}, frame.camera,
                                       frame.height);
}

float SkinTechnique::last_detail_scale(const std::string& surface) const
{
    float largest = 0.0f;
    for (const Surface& s : surfaces_) {
        if (s.name == surface) return s.detailScale;
        largest = std::max(largest, s.detailScale);
    }
    if (!surface.empty()) throw std::logic_error("skin: no surface named '" + surface + "' in the last frame");
    return largest;
}

SkinPush SkinTechnique::surface_push(const FrameView& frame, const GpuObject& object, const SkinParams& params,
                                     const FacialLight& light, uint32_t texels, float border) const
{
    SkinPush push{};
    push.facialViewProj = light.viewProj;
    push.mmPerUnit = params.mmPerUnit;
    push.mixRatio = params.mixRatio;
    push.roughness = params.roughness;
    push.rhoS = params.rhoS;
    push.translucency = params.translucency;
    push.detailScale = float(texels) / float(size_);
    push.lightNear = light.nearPlane;
    push.lightFar = light.farPlane;
    push.lightOrthographic = light.orthographic ? 1u : 0u;
    push.facialShadowPresent = light.present ? 1u : 0u;
    push.texels = texels;
    // Offset along the normal against acne: two texels of the facial map's footprint (2 r wide).
    push.normalOffset = 4.0f * object.bounds.radius / float(texels);
    push.targetSize = size_;
    push.seamMask = frame.options.toggle(seam_mask_option()) ? 1u : 0u;
    push.texspaceBorder = border;
    return push;
}

bool SkinTechnique::stitched(const FrameView& frame, size_t i) const
{
    return frame.options.toggle(seam_gutter_option()) && gutters_[i].vertexCount > 0;
}

SkinTechnique::Surface SkinTechnique::add_surface(FrameGraph& graph, const FrameView& frame, size_t i)
{
    const GpuObject& object = *objects_[i];
    Surface s;
    s.name = object.object->name;
    s.object = &object;
    s.detailScale = choose_detail_scale(frame, object);
    const uint32_t texels = detail_texels(s.detailScale, size_);
    const bool screen = frame.options.text(skin_method_option()) == "screen";
    const FacialLight light = SkinShadowPass::facial_light(scene_.scene(), object.bounds);
    const float border = !screen && stitched(frame, i) ? borders_[i] : 0.0f;
    const SkinPush push = surface_push(frame, object, params_[i], light, texels, border);
    s.facial = shadow_->add(graph, frame, object, s.name, light, size_, texels);
    if (screen)
        add_screen_space(graph, frame, i, s, push);
    else
        add_texture_space(graph, frame, i, s, push);
    return s;
}

void SkinTechnique::add_texture_space(FrameGraph& graph, const FrameView& frame, size_t i, Surface& s,
                                      const SkinPush& push)
{
    const GutterMesh* gutter = stitched(frame, i) ? &gutters_[i] : nullptr;
    const SurfaceGeometry geometry = geometry_->add(graph, frame, *s.object, s.name, push, size_, gutter);
    s.irradiance = lighting_->add(graph, frame, *s.object, s.name, s.facial, geometry, push, size_);
    s.stretch = geometry.stretch;
    // The border shrinks UV onto 1 - 2 border of texture space: stretch in texture-space units.
    const float border = 1.0f - 2.0f * push.texspaceBorder;
    const SurfaceStretch stretch{stretch_[i].densest * border, stretch_[i].typical * border};
    const SkinBlurPass::Chain chain =
        blur_->add(graph, s.irradiance, s.stretch, s.name, params_[i].mmPerUnit, stretch, size_, push.texels, kernel_);
    s.temp = chain.temp;
    s.blurs = chain.blurs;
    composite_->add(graph, frame, *s.object, s.name, s.facial, s.blurs, push);
}

void SkinTechnique::add_screen_space(FrameGraph& graph, const FrameView& frame, size_t i, Surface& s,
                                     const SkinPush& push)
{
    const SkinScreenLightPass::Output lit = screenLight_->add(graph, frame, *s.object, s.name, s.facial, push);
    const int taps = std::stoi(frame.options.text(sss_samples_option()));
    const SkinScreenBlurPass::Output blurred = screenBlur_->add(graph, frame, lit, s.name, params_[i].mmPerUnit, taps);
    s.screenImages = {lit.irradiance, lit.viewDepth, lit.zbuffer, blurred.temp, blurred.diffuse};
    screenComposite_->add(graph, frame, *s.object, s.name, s.facial, blurred.diffuse, lit.viewDepth, push);
}

void SkinTechnique::declare(FrameGraph& graph, const FrameView& frame)
{
    surfaces_.clear();
    for (size_t i = 0; i < objects_.size(); ++i) surfaces_.push_back(add_surface(graph, frame, i));
}

VkDeviceSize SkinTechnique::texture_space_bytes(const FrameGraph& graph) const
{
    std::vector<ImageRef> images;
    for (const Surface& s : surfaces_) {
        // Not the facial maps, triangle ids, geometry and stretch: each surface keeps its own
        // (kept_bytes).
        images.insert(images.end(), {s.irradiance, s.temp});
        images.insert(images.end(), s.blurs.begin(), s.blurs.end());
    }
    std::erase_if(images, [](ImageRef image) { return !image.valid(); });  // the screen method has none
    return graph.pool_bytes(images);
}

VkDeviceSize SkinTechnique::kept_bytes() const
{
    return geometry_->kept_bytes() + shadow_->kept_bytes();
}

VkDeviceSize SkinTechnique::screen_space_bytes(const FrameGraph& graph) const
{
    std::vector<ImageRef> images;
    for (const Surface& s : surfaces_) images.insert(images.end(), s.screenImages.begin(), s.screenImages.end());
    return graph.pool_bytes(images);
}

std::vector<ReportLine> SkinTechnique::report(const FrameGraph& graph) const
{
    if (objects_.empty()) return {};
    std::string scales;
    for (const Surface& s : surfaces_) {
        char scale[32];
        std::snprintf(scale, sizeof scale, "%.3f", s.detailScale);
        scales += (scales.empty() ? "" : ", ") + (surfaces_.size() > 1 ? s.name + " " : "") + scale;
    }
    std::string copies;
    for (size_t i = 0; i < objects_.size(); ++i) {
        char line[96];
        std::snprintf(line, sizeof line, "%u triangles, border %.4f", gutters_[i].vertexCount / 3, borders_[i]);
        copies += (copies.empty() ? "" : "; ") + (objects_.size() > 1 ? objects_[i]->object->name + " " : "") + line;
    }
    std::string bounds;
    for (const GpuObject* object : objects_) {
        char line[160];
        std::snprintf(line, sizeof line, "%s centre (%.4f, %.4f, %.4f) radius %.4f", object->object->name.c_str(),
                      object->bounds.center.x, object->bounds.center.y, object->bounds.center.z, object->bounds.radius);
        bounds += (bounds.empty() ? "" : "; ") + std::string(line);
    }
    char bytes[64], keptBytes[64], screenBytes[64];
    std::snprintf(bytes, sizeof bytes, "%.1f MiB", double(texture_space_bytes(graph)) / (1 << 20));
    std::snprintf(keptBytes, sizeof keptBytes, "%.1f MiB", double(kept_bytes()) / (1 << 20));
    std::snprintf(screenBytes, sizeof screenBytes, "%.1f MiB", double(screen_space_bytes(graph)) / (1 << 20));
    const bool screen = !surfaces_.empty() && !surfaces_.front().screenImages.empty();
    return {{"skin method", screen ? "screen" : "texture"},
            {"skinDetailScale", scales},
            {"seam copies", copies},
            {"skin surfaces", std::to_string(objects_.size())},
            {"bounding spheres", bounds},
            {"texture-space targets", bytes},
            {"kept across frames, all surfaces (facial maps, triangle ids, geometry)", keptBytes},
            {"screen-space targets", screenBytes}};
}

const Option& detail_scale_option()
{
    static const Option option{
        .name = "detail-scale",
        .help = "skinDetailScale: the fraction of the 1024^2 texture-space targets the skin passes use; auto: from "
                "the skin's projected size",
        .kind = OptionKind::Scale,
        .min = 0.0f,
        .max = 1.0f,
        .allowAuto = true,
        .defaultValue = "auto",
        .shotKey = "skinDetailScale",
        .sweep = {{"1", "0.5", "0.25", "auto"}, {kSkinTextureSpaceGroup}},
    };
    return option;
}

const Option& seam_mask_option()
{
    static const Option option{
        .name = "seam-mask",
        .help = "skin: mask texels outside the UV charts in the blur (on) or blur them as black (off)",
        .kind = OptionKind::Toggle,
        .defaultValue = "on",
    };
    return option;
}

const Option& seam_gutter_option()
{
    static const Option option{
        .name = "seam-gutter",
        .help = "skin: copy the surface across each UV seam beside it so that the diffusion crosses seams (on) or "
                "cut the diffusion at seams (off)",
        .kind = OptionKind::Toggle,
        .defaultValue = "on",
        .sweep = {{"off", "on"}, {kSkinTextureSpaceGroup}},  // the cost of the copies
    };
    return option;
}

const Option& skin_method_option()
{
    static const Option option{
        .name = "skin-method",
        .help = "skin diffusion: texture (texture space, d'Eon and Luebke, the Medusa demo's) or screen (screen "
                "space, Jimenez's separable kernel of the same profile)",
        .kind = OptionKind::Choice,
        .choices = {"texture", "screen"},
        .defaultValue = "texture",
        .sweep = {{"texture", "screen"}, {kSkinTextureSpaceGroup, kSkinScreenSpaceGroup, kSkinCompositeGroup}},
    };
    return option;
}

const Option& sss_samples_option()
{
    static const Option option{
        .name = "sss-samples",
        .help = "skin, screen method: taps of its kernel along each direction",
        .kind = OptionKind::Choice,
        .choices = {"11", "17", "25"},
        .defaultValue = std::to_string(kScreenKernelDefaultTaps),
    };
    return option;
}

const TechniqueInfo& skin_technique()
{
    static const TechniqueInfo info{
        .name = "skin",
        .material = "skin",
        .readParams = [](const ParamReader& reader) { read_skin_params(reader); },
        .options = {&detail_scale_option(), &seam_mask_option(), &seam_gutter_option(), &skin_method_option(),
                    &sss_samples_option()},
        .benchGroups = {{kSkinTextureSpaceGroup, "skin texture space"},
                        {kSkinScreenSpaceGroup, "skin screen space"},
                        {kSkinCompositeGroup, "skin composite"}},
        .create = [](const TechniqueSetup& setup) -> std::unique_ptr<Technique> {
            return std::make_unique<SkinTechnique>(setup);
        },
    };
    return info;
}

}  // namespace medusa
