#include "frame_uniforms.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "frame_view.h"

namespace medusa {

glm::mat4 key_light_matrix(const Light& light, const Sphere& bounds)
{
    const glm::vec3 dir = glm::normalize(light.direction);
    const glm::vec3 up = std::abs(dir.y) > 0.95f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const float r = std::max(bounds.radius, 1e-3f);
    if (light.type == LightType::Spot) {
        const float distance = glm::length(light.position - bounds.center);
        const float nearPlane = std::max(0.05f, distance - r);
        const float farPlane = distance + r;
        return glm::perspective(glm::radians(light.coneDegrees * 2.0f), 1.0f, nearPlane, farPlane) *
               glm::lookAt(light.position, light.position + dir, up);
    }
    const glm::vec3 eye = bounds.center - dir * (r * 1.5f);
    return glm::ortho(-r, r, -r, r, 0.5f * r, 2.5f * r) * glm::lookAt(eye, bounds.center, up);
}

namespace {

// The key light: the first shadow-casting one among the lights the frame uniforms hold; -1: none.
int key_light_index(const GpuScene& gpuScene)
{
    for (uint32_t i = 0; i < gpuScene.light_count(); ++i)
        if (gpuScene.scene().lights[i].castsShadow) return int(i);
    return -1;
}

glsl::GpuLight gpu_light(const Light& light, bool key)
{
    glsl::GpuLight out{};
    out.position = light.position;
    out.type = light.type == LightType::Spot ? LIGHT_SPOT : LIGHT_DIRECTIONAL;
    out.direction = glm::normalize(light.direction);
    out.cosCone = std::cos(glm::radians(light.coneDegrees));
    out.color = light.color * light.intensity;
    out.isKey = key ? 1u : 0u;
    return out;
}

}  // namespace

std::optional<glm::mat4> key_light_view_proj(const GpuScene& gpuScene)
{
    const int key = key_light_index(gpuScene);
    if (key < 0) return std::nullopt;
    return key_light_matrix(gpuScene.scene().lights[key], gpuScene.bounds());
}

FrameUniforms make_frame_uniforms(const GpuScene& gpuScene, const Camera& camera, uint32_t width, uint32_t height)
{
    const Scene& scene = gpuScene.scene();
    FrameUniforms u{};
    u.view = camera.view();
    u.proj = camera.projection(float(width) / float(height));
    u.viewProj = u.proj * u.view;
    u.invViewProj = glm::inverse(u.viewProj);
    u.cameraPosition = camera.position;
    u.viewportWidth = float(width);
    u.viewportHeight = float(height);
    u.environmentIntensity = scene.environment.kind == EnvironmentKind::Sky ? 1.0f : scene.environment.intensity;
    u.environmentMips = float(gpuScene.environment().desc().mipLevels);
    const int keyLight = key_light_index(gpuScene);
    const int count = int(gpuScene.light_count());
    for (int i = 0; i < count; ++i) {
        u.lights[i] = gpu_light(scene.lights[i], i == keyLight);
    }
    u.lightCount = uint32_t(count);
    for (int i = 0; i < 9; ++i) u.irradianceSH[i] = glm::vec4(gpuScene.irradiance_sh()[i], 0.0f);
    if (const std::optional<glm::mat4> shadow = key_light_view_proj(gpuScene)) {
        u.shadowViewProj = *shadow;
        u.shadowTexel = 1.0f / float(kShadowMapSize);
        u.shadowPresent = 1u;
    }
    return u;
}

}  // namespace medusa
