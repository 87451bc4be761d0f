#include "skin_shadow_pass.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace medusa {

SkinShadowPass::SkinShadowPass(Context& context, FrameGraph& graph, const GpuScene& scene)
{
    layout_ = create_pipeline_layout(context, {scene.frame_layout(), scene.material_layout()}, sizeof(glm::mat4));
    GraphicsPipelineDesc desc;
    desc.vertexShader = "skin_shadow.vert";
    desc.fragmentShader = "empty.frag";
    desc.layout = layout_;
    desc.renderPass = graph.compatible_render_pass({}, kDepthFormat);
    desc.colorAttachments = 0;
    desc.positionOnly = true;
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

ImageRef SkinShadowPass::add(FrameGraph& graph, const FrameView& frame, const GpuObject& object,
                             const std::string& surface, const FacialLight& light, uint32_t size, uint32_t texels)
{
    ImageDesc desc;
    desc.format = kDepthFormat;
    desc.width = desc.height = size;
    const ImageRef shadow = graph.create("skin/shadow/" + surface, desc);
    graph.add_pass("skin-shadow/" + surface)
        .render_area(texels, texels)  // skinDetailScale: the used sub-rectangle only
        .depth(shadow, LoadOp::Clear, 1.0f)
        .record([this, &frame, &object, light, texels](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
            const VkDescriptorSet set = frame.scene.frame_set_without_shadow(ctx);
            vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set, 0, nullptr);
            vkCmdPushConstants(ctx.cmd, layout_, VK_SHADER_STAGE_ALL, 0, sizeof(glm::mat4), &light.viewProj);
            if (light.present) frame.scene.draw(ctx.cmd, object, layout_);
        });
    return shadow;
}

}  // namespace medusa
