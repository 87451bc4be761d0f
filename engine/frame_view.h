// What every pass sees of the frame being declared: the scene, the camera, the frame's shared
// targets and the options in force. Passes copy what they need into their record data; a
// FrameView does not outlive the declaration of its frame.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "camera.h"
#include "frame_graph.h"
#include "gpu_scene.h"
#include "options.h"
#include "pipeline.h"

namespace medusa {

constexpr VkFormat kHdrFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr uint32_t kShadowMapSize = 2048;  // the key light's shadow map, texels a side

struct FrameView {
    const GpuScene* scene = nullptr;
    Camera camera;
    uint32_t width = 0;
    uint32_t height = 0;
    ImageRef shadowMap;   // the key light's depth map (kShadowMapSize^2)
    ImageRef hdr;         // scene radiance, kHdrFormat, `samples` per pixel (one after the resolve)
    ImageRef depth;       // scene depth, kDepthFormat, `samples` per pixel
    ImageRef output;      // the display image the frame ends in
    ImageRef shownImage;  // the demo's image viewer: show this image instead of hdr (may be invalid)
    OptionValues options;
    double time = 0.0;                       // sequence time of the frame (seconds)
    std::vector<DeformedGeometry> geometry;  // the morphed vertex buffers (GpuScene::declare_deformation)
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;  // of hdr and depth while the scene is drawn (--msaa)
};

// Every pass that draws scene meshes reads the frame's morphed vertices: declaring them orders the
// pass after the morph passes (and the next frame's morph passes after it).
inline PassBuilder& read_geometry(PassBuilder& pass, const FrameView& frame)
{
    for (const DeformedGeometry& g : frame.geometry) pass.vertex_input(g.vertices);
    return pass;
}

// The graph's handle of `object`'s morphed vertices this frame; none when it has no morph targets.
inline std::optional<BufferRef> deformed_vertices(const FrameView& frame, const GpuObject& object)
{
    for (const DeformedGeometry& g : frame.geometry)
        if (g.object == &object) return g.vertices;
    return std::nullopt;
}

// A pass that shades meshes into the frame's HDR target over the scene depth, lit with the key
// light's shadow map (set 0 from GpuScene::frame_set): the declarations every such pass shares.
inline PassBuilder add_scene_pass(FrameGraph& graph, const FrameView& frame, const std::string& name)
{
    PassBuilder pass = graph.add_pass(name);
    pass.color(frame.hdr, LoadOp::Load).depth(frame.depth, LoadOp::Load).sample(frame.shadowMap);
    read_geometry(pass, frame);
    return pass;
}

// The pipeline of such a pass: glsl/common/mesh.vert and `fragmentShader`, depth-tested, into
// kHdrFormat (its render pass and sample count are ScenePipeline's), with the scene's light count
// compiled in (GpuScene::light_defines).
inline GraphicsPipelineDesc scene_pipeline_desc(const std::string& fragmentShader, VkPipelineLayout layout,
                                                const GpuScene& scene)
{
    GraphicsPipelineDesc desc;
    desc.vertexShader = "common/mesh.vert";
    desc.fragmentShader = fragmentShader;
    desc.defines = scene.light_defines();
    desc.layout = layout;
    return desc;
}

// A pipeline that draws into the frame's hdr and depth targets: PipelineVariants (one per set of
// defines) for each sample count (the frame's --msaa), each created the first time a frame asks.
class ScenePipeline {
public:
    ScenePipeline() = default;
    ScenePipeline(Context& context, FrameGraph& graph, GraphicsPipelineDesc desc)
        : context_(&context), graph_(&graph), desc_(std::move(desc))
    {
    }
    // The pipeline for `samples`, with `defines` added to the description's (PipelineVariants).
    VkPipeline get(VkSampleCountFlagBits samples, const std::vector<std::string>& defines = {});
    // As PipelineVariants::check: a source that does not compile throws where the pass is made.
    void check(const std::vector<std::string>& defines = {}) const { check_shaders(desc_, defines); }

private:
    Context* context_ = nullptr;
    FrameGraph* graph_ = nullptr;
    GraphicsPipelineDesc desc_;
    std::map<VkSampleCountFlagBits, PipelineVariants> variants_;
};

}  // namespace medusa
