#include "skin_shadow_pass.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "glsl/skin/skin_shared.h"
#include "skin_profile.h"

namespace medusa {

namespace {

constexpr VkFormat kEntryFormat = VK_FORMAT_R16_SFLOAT;

struct FacialShadowDraw {
    VkPipeline pipeline;
    VkPipelineLayout layout;
    const GpuScene* scene;
    const GpuObject* object;
    bool lightPresent;
    glsl::SkinShadowPush push;
};

void record_facial_shadow(PassContext& ctx, const FacialShadowDraw& draw)
{
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.pipeline);
    const VkDescriptorSet set = draw.scene->frame_set_without_shadow(ctx);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.layout, FRAME_SET, 1, &set, 0, nullptr);
    vkCmdPushConstants(ctx.cmd, draw.layout, VK_SHADER_STAGE_ALL, 0, sizeof draw.push, &draw.push);
    if (draw.lightPresent) draw.scene->draw(ctx.cmd, *draw.object, draw.layout);
}

}  // namespace

SkinShadowPass::SkinShadowPass(Context& context, FrameGraph& graph, const GpuScene& scene) : context_(context)
{
    layout_ =
        create_pipeline_layout(context, {scene.frame_layout(), scene.material_layout()}, sizeof(glsl::SkinShadowPush));
    GraphicsPipelineDesc desc;
    desc.vertexShader = "skin/skin_shadow.vert";
    desc.fragmentShader = "skin/skin_shadow.frag";
    desc.defines = scene.light_defines();
    desc.layout = layout_;
    desc.renderPass = graph.compatible_render_pass({kEntryFormat}, kDepthFormat);
    desc.vertexAttributes = kVertexPosition | kVertexNormal;
    desc.cull = VK_CULL_MODE_NONE;  // the light's projection is not y-flipped
    desc.depthBias = true;
    desc.depthClamp = true;
    pipeline_ = create_graphics_pipeline(context, desc);
}

FacialLight SkinShadowPass::facial_light(const Scene& scene, const Sphere& bounds)
{
    FacialLight out;
    const Light* key = nullptr;
    for (const Light& light : scene.lights)
        if (light.castsShadow) {
            key = &light;
            break;
        }
    if (!key) return out;
    out.present = true;
    const glm::vec3 dir = glm::normalize(key->direction);
    const glm::vec3 up = std::abs(dir.y) > 0.95f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const float r = std::max(bounds.radius, 1e-4f);
    if (key->type == LightType::Spot) {
        const float distance = glm::length(key->position - bounds.center);
        out.orthographic = false;
        out.nearPlane = std::max(1e-3f * r, distance - r);
        out.farPlane = distance + r;
        // The narrower of the cone and the cone that just contains the sphere.
        const float fit = distance > r ? 2.0f * std::asin(r / distance) : glm::radians(2.0f * key->coneDegrees);
        const float fov = std::min(fit, glm::radians(2.0f * key->coneDegrees));
        out.viewProj =
            glm::perspective(fov, 1.0f, out.nearPlane, out.farPlane) * glm::lookAt(key->position, bounds.center, up);
        return out;
    }
    out.nearPlane = 0.5f * r;
    out.farPlane = 2.5f * r;
    const glm::vec3 eye = bounds.center - dir * (1.5f * r);
    out.viewProj = glm::ortho(-r, r, -r, r, out.nearPlane, out.farPlane) * glm::lookAt(eye, bounds.center, up);
    return out;
}

FacialMaps SkinShadowPass::add(FrameGraph& graph, const FrameView& frame, const GpuObject& object,
                               const std::string& surface, const FacialLight& light, uint32_t size, uint32_t texels)
{
    FacialCache& cache = caches_[&object];
    if (cache.depth.get() == VK_NULL_HANDLE) {
        cache.depth = kept_image(context_, kDepthFormat, size, "skin/shadow/" + surface);
        cache.entry = kept_image(context_, kEntryFormat, size, "skin/entry/" + surface);
    }
    const FacialKey key{light.present, light.viewProj, object.transform, object.poseWeights, texels};
    const bool current = keeps_across_frames(frame.options) && cache.drawn == key;
    const FacialMaps out{import_kept_image(graph, cache.depth, current),
                         import_kept_image(graph, cache.entry, current)};
    if (current) return out;
    cache.drawn = key;
    FacialShadowDraw draw{pipeline_, layout_, frame.scene, &object, light.present, {light.viewProj}};
    PassBuilder pass = graph.add_pass("skin-shadow/" + surface);
    pass.group(kSkinTextureSpaceGroup)
        .render_area(texels, texels)  // skinDetailScale: the used sub-rectangle only
        .color(out.entry, LoadOp::Clear, glm::vec4(0.0f))
        .depth(out.depth, LoadOp::Clear, 1.0f);
    read_geometry(pass, frame).record(draw, record_facial_shadow);
    return out;
}

VkDeviceSize SkinShadowPass::kept_bytes() const
{
    VkDeviceSize bytes = 0;
    for (const auto& [object, cache] : caches_) bytes += cache.depth.bytes() + cache.entry.bytes();
    return bytes;
}

}  // namespace medusa
