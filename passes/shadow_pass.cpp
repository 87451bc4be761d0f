#include "shadow_pass.h"

#include <glm/gtc/matrix_transform.hpp>

namespace medusa {

ShadowPass::ShadowPass(Context& context, FrameGraph& graph, const GpuScene& scene)
{
    layout_ = create_pipeline_layout(context, {scene.frame_layout(), scene.material_layout()});
    GraphicsPipelineDesc desc;
    desc.vertexShader = "shadow.vert";
    desc.fragmentShader = "empty.frag";
    desc.layout = layout_;
    desc.renderPass = graph.compatible_render_pass({}, kDepthFormat);
    desc.colorAttachments = 0;
    desc.positionOnly = true;
    desc.cull = VK_CULL_MODE_NONE;  // the light's projection is not y-flipped, so winding flips
    desc.depthBias = true;
    desc.depthClamp = true;  // casters in front of the near plane still cast
    pipeline_ = create_graphics_pipeline(context, desc);
}

glm::mat4 ShadowPass::light_matrix(const Light& light, const Sphere& bounds, float& depthRange)
{
    const glm::vec3 dir = glm::normalize(light.direction);
    const glm::vec3 up = std::abs(dir.y) > 0.95f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const float r = std::max(bounds.radius, 1e-3f);
    if (light.type == LightType::Spot) {
        const float distance = glm::length(light.position - bounds.center);
        const float nearPlane = std::max(0.05f, distance - r);
        const float farPlane = distance + r;
        depthRange = farPlane - nearPlane;
        return glm::perspective(glm::radians(light.coneDegrees * 2.0f), 1.0f, nearPlane, farPlane) *
               glm::lookAt(light.position, light.position + dir, up);
    }
    depthRange = 2.0f * r;
    const glm::vec3 eye = bounds.center - dir * (r * 1.5f);
    return glm::ortho(-r, r, -r, r, 0.5f * r, 2.5f * r) * glm::lookAt(eye, bounds.center, up);
}

void ShadowPass::add(FrameGraph& graph, const FrameView& frame)
{
    graph.add_pass("shadow").depth(frame.shadowMap, LoadOp::Clear, 1.0f).record([this, &frame](PassContext& ctx) {
        vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
        const VkDescriptorSet set = frame.scene.frame_set_without_shadow(ctx);
        vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set, 0, nullptr);
        for (const GpuObject& object : frame.scene.objects())
            if (object.object->castsShadow) frame.scene.draw(ctx.cmd, object, layout_);
    });
}

}  // namespace medusa
