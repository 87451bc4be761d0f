// The per-frame uniforms (set 0) of a camera and target size: matrices, lights and the key
// light's shadow frustum. The renderer writes them before each frame; tests that build frames
// from single passes use them too.
#pragma once

#include <cstdint>
#include <optional>

#include <glm/glm.hpp>

#include "camera.h"
#include "gpu_scene.h"

namespace medusa {

FrameUniforms make_frame_uniforms(const GpuScene& scene, const Camera& camera, uint32_t width, uint32_t height);

// The view-projection of `light` covering `bounds`: orthographic for directional lights,
// perspective (the light's cone) for spots.
glm::mat4 key_light_matrix(const Light& light, const Sphere& bounds);

// The key light's (the first shadow-casting light's) view-projection over the scene's bounds at
// its time, which the shadow map is drawn with; none without a key light.
std::optional<glm::mat4> key_light_view_proj(const GpuScene& scene);

}  // namespace medusa
