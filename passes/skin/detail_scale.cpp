#include "detail_scale.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace medusa {

float projected_sphere_radius_px(float radius, float distance, float fovYRadians, uint32_t heightPx)
{
    const float d2r2 = distance * distance - radius * radius;
    if (d2r2 <= 0.0f) return std::numeric_limits<float>::infinity();
    return radius / std::sqrt(d2r2) * (0.5f * float(heightPx)) / std::tan(0.5f * fovYRadians);
}

float detail_scale_for_radius(float radiusPx)
{
    if (!(radiusPx < std::numeric_limits<float>::max())) return 1.0f;
    return std::clamp(2.0f * radiusPx * kTexelsPerPixel / float(kSkinTextureSize), kMinDetailScale, 1.0f);
}

uint32_t detail_texels(float scale, uint32_t size)
{
    return std::clamp<uint32_t>(uint32_t(std::lround(double(scale) * size)), 1u, size);
}

float automatic_detail_scale(const std::vector<Sphere>& skin, const Camera& camera, uint32_t heightPx)
{
    if (skin.empty()) return 1.0f;
    float scale = kMinDetailScale;
    for (const Sphere& s : skin) {
        const float d = glm::length(s.center - camera.position);
        const float r = projected_sphere_radius_px(s.radius, d, glm::radians(camera.fovYDegrees), heightPx);
        scale = std::max(scale, detail_scale_for_radius(r));
    }
    return scale;
}

float choose_detail_scale(std::optional<float> value, const std::vector<Sphere>& skin, const Camera& camera,
                          uint32_t heightPx)
{
    if (value) return *value;
    return automatic_detail_scale(skin, camera, heightPx);
}

}  // namespace medusa
