// What every pass sees of the frame being declared.
#pragma once

#include <cstdint>

#include "camera.h"
#include "frame_graph.h"
#include "gpu_scene.h"

namespace medusa {

constexpr VkFormat kHdrFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

struct FrameView {
    GpuScene& scene;
    Camera camera;
    uint32_t width = 0;
    uint32_t height = 0;
    ImageRef shadowMap;  // the key light's depth map
    ImageRef hdr;        // scene radiance, kHdrFormat
    ImageRef depth;      // scene depth, kDepthFormat
    float skinDetailScale = 1.0f;
};

}  // namespace medusa
