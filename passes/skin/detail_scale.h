// skinDetailScale: how much of the 1024^2 texture-space targets a skin surface needs this frame,
// from how many pixels its bounding sphere covers on screen (docs/techniques.md section 1). Pure
// math.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "engine/camera.h"

namespace medusa {

constexpr uint32_t kSkinTextureSize = 1024;  // texels a side of the full texture-space targets (the talk's)
constexpr float kMinDetailScale = 0.125f;    // 128 texels a side at the least
constexpr float kTexelsPerPixel = 1.0f;      // k of the mapping below

// Screen-space radius in pixels of a sphere of radius r whose centre is at distance d from the
// eye: r / sqrt(d^2 - r^2) * (H / 2) / tan(fovY / 2). Exact for a sphere on the view axis; the
// camera inside the sphere gives +infinity.
float projected_sphere_radius_px(float radius, float distance, float fovYRadians, uint32_t heightPx);

// The documented mapping: scale = clamp(2 * radius_px * kTexelsPerPixel / 1024, 1/8, 1)
// (one texel a side per pixel of the sphere's screen diameter).
float detail_scale_for_radius(float radiusPx);

// Texels a side the texture-space passes use at `scale` of a `size`-texel target (at least 1).
uint32_t detail_texels(float scale, uint32_t size);

// Automatic scale for a frame: the largest of the skin spheres' scales (1 without any).
float automatic_detail_scale(const std::vector<Sphere>& skin, const Camera& camera, uint32_t heightPx);

// The frame's choice: `value` (the detail-scale option: --detail-scale, else the shot's
// skinDetailScale), else (nullopt, "auto") automatic.
float choose_detail_scale(std::optional<float> value, const std::vector<Sphere>& skin, const Camera& camera,
                          uint32_t heightPx);

}  // namespace medusa
