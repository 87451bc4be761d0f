// What every pass sees of the frame being declared.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "camera.h"
#include "frame_graph.h"
#include "gpu_scene.h"
#include "pipeline.h"

namespace medusa {

constexpr VkFormat kHdrFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

// The three bump-mapping forms that can be compared in one run.
enum class BumpForm { ScreenSpace, SurfaceGradient, NormalMap };

// Run-time switches shared by the entry points (set from the command line or by the bench).
struct FrameOptions {
    std::optional<float> detailScale;      // --detail-scale S; unset = the shot's or automatic
    std::optional<float> shotDetailScale;  // the shot's fixed value, if the scene gives one
    BumpForm bumpForm = BumpForm::ScreenSpace;
    bool exactFresnel = false;  // crystals: exact dielectric Fresnel instead of Schlick
    bool skinSeamMask = true;   // off: the blur treats texels outside the UV charts as black
    std::string showImage;      // demo: show this graph image instead of the tonemapped frame
};

struct FrameView {
    GpuScene& scene;
    Camera camera;
    uint32_t width = 0;
    uint32_t height = 0;
    ImageRef shadowMap;  // the key light's depth map
    ImageRef hdr;        // scene radiance, kHdrFormat
    ImageRef depth;      // scene depth, kDepthFormat
    FrameOptions options;
    float skinDetailScale = 1.0f;  // chosen by the renderer for this frame
};

// A pass that shades meshes into the frame's HDR target over the scene depth, lit with the key
// light's shadow map (set 0 from GpuScene::frame_set): the declarations every such pass shares.
inline PassBuilder add_scene_pass(FrameGraph& graph, const FrameView& frame, const std::string& name)
{
    PassBuilder pass = graph.add_pass(name);
    pass.color(frame.hdr, LoadOp::Load).depth(frame.depth, LoadOp::Load).sample(frame.shadowMap);
    return pass;
}

// The pipeline of such a pass: glsl/mesh.vert and `fragmentShader`, depth-tested, into kHdrFormat.
inline GraphicsPipelineDesc scene_pipeline_desc(FrameGraph& graph, const std::string& fragmentShader,
                                                VkPipelineLayout layout)
{
    GraphicsPipelineDesc desc;
    desc.vertexShader = "mesh.vert";
    desc.fragmentShader = fragmentShader;
    desc.layout = layout;
    desc.renderPass = graph.compatible_render_pass({kHdrFormat}, kDepthFormat);
    return desc;
}

}  // namespace medusa
