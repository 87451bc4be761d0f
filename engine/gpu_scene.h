// The scene on the GPU: meshes, material textures and descriptor sets, the environment cube map,
// per-object uniforms, and the per-frame uniforms and descriptor set (set 0) every pass shares.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "camera.h"
#include "glsl/common/frame_shared.h"
#include "context.h"
#include "frame_graph.h"
#include "morph_deformer.h"
#include "pipeline.h"
#include "resources.h"
#include "scene.h"

namespace medusa {

struct GpuMesh {
    Buffer vertices;  // the rest vertices (also a storage buffer: the morph pass reads them)
    Buffer indices;
    uint32_t indexCount = 0;
    uint32_t vertexCount = 0;
    // Morph targets: offsets of target k, vertex v at [k * vertexCount + v], each a vec4 position,
    // normal and tangent (glsl/common/deform_shared.h). Empty when the mesh has none.
    Buffer targets;
    uint32_t targetCount = 0;
    std::vector<float> largestOffsets;  // per target (largest_offsets()): how far the bounds grow
};

// How a pass reads an object's textures. lavapipe pays for anisotropic filtering on every lookup,
// whatever the footprint (x2.2 the skin composite, measured), so each pass says whether it buys
// anything. Anisotropic: the device's sampler, for surfaces whose textures carry detail at the
// pixel scale at grazing angles (the boa's scales). Trilinear: texture-space passes, where one
// pixel is one step along u and one along v, so the footprint is round; the skin's screen passes,
// where anisotropy was measured to change nothing visible (docs/skin.md); and the standard
// material, which filters anisotropically in its shader (glsl/common/texture_anisotropic.glsl).
enum class TextureFilter { Anisotropic, Trilinear };

// What the host writes for a frame (object uniforms, morph weights, the frame uniforms) exists
// once per frame slot (FrameGraph::frame_slot()), so that a frame can be declared while the one
// before it is still on the GPU; GpuScene::use_frame_slot() picks the slot.
struct GpuObject {
    const Object* object = nullptr;
    GpuMesh* mesh = nullptr;
    // Per frame slot: the material set of each filter, whose uniforms are that slot's.
    std::array<VkDescriptorSet, kMaxFramesInFlight> materialSets{};           // TextureFilter::Anisotropic
    std::array<VkDescriptorSet, kMaxFramesInFlight> trilinearMaterialSets{};  // TextureFilter::Trilinear
    glm::mat4 transform{1.0f};  // at the scene's time (GpuScene::set_time)
    Sphere bounds;              // at the scene's time
    // Objects whose mesh has morph targets: each slot's weights (host-written; GpuScene::weights())
    // and the vertices the morph pass writes from them, which every pass draws instead of the mesh's.
    std::array<std::unique_ptr<Buffer>, kMaxFramesInFlight> weights;
    std::vector<float> poseWeights;  // the weights at the scene's time, one per morph target
    const Buffer* deformed = nullptr;
    VkBuffer vertex_buffer() const { return deformed ? deformed->get() : mesh->vertices.get(); }
};

// The preprocessor defines `object`'s material compiles its pipelines with: whether it has a
// base-colour texture (MATERIAL_BASE_COLOR_MAP=0 or 1; without one, the colour is baseColor and
// nothing is looked up) and a normal map (MATERIAL_NORMAL_MAP=0 or 1). lavapipe evaluates both
// sides of a branch, so a map behind a run-time flag would cost every object without one its
// taps. material_check_defines(): the variant with both, which PipelineVariants::check compiles
// at start.
std::vector<std::string> material_defines(const GpuObject& object);
inline std::vector<std::string> material_check_defines()
{
    return {"MATERIAL_BASE_COLOR_MAP=1", "MATERIAL_NORMAL_MAP=1"};
}

// An object's morphed vertices this frame, as the graph tracks them.
struct DeformedGeometry {
    const GpuObject* object;
    BufferRef vertices;
};

using FrameUniforms = glsl::FrameUniforms;
using ObjectUniforms = glsl::ObjectUniforms;
static_assert(sizeof(glsl::GpuLight) == 48, "glsl/common/frame_shared.h: GpuLight layout");
static_assert(sizeof(FrameUniforms) == 704, "glsl/common/frame_shared.h: FrameUniforms layout");
static_assert(sizeof(ObjectUniforms) == 160, "glsl/common/frame_shared.h: ObjectUniforms layout");

class GpuScene {
public:
    GpuScene(Context& context, const Scene& scene);
    GpuScene(const GpuScene&) = delete;
    GpuScene& operator=(const GpuScene&) = delete;

    const Scene& scene() const { return scene_; }
    // The lights the frame uniforms hold (the scene's first MAX_LIGHTS), and the define that
    // compiles their count into a shader's loops over them (SCENE_LIGHTS=n): lavapipe runs a loop
    // of run-time count without unrolling it, and the lookups inside cost more (docs/benchmark.md).
    uint32_t light_count() const;
    std::vector<std::string> light_defines() const { return {"SCENE_LIGHTS=" + std::to_string(light_count())}; }
    const std::vector<GpuObject>& objects() const { return objects_; }
    std::vector<const GpuObject*> objects_of(const std::string& materialType) const;
    Sphere bounds() const { return bounds_; }

    // The frame slot that set_time(), write_frame(), the material sets and weights() use from now
    // on: the graph's (FrameGraph::frame_slot()), whose previous frame's GPU work has finished.
    void use_frame_slot(uint32_t slot);
    // Poses every object at sequence time t (engine/animation.h): its uniforms (transform), bounds
    // and morph weights, in this frame slot. Call before the frame that shows time t is declared.
    void set_time(double t);
    double time() const { return time_; }
    // Declares the morph pass of every object with targets ("morph/<object>") and returns the
    // deformed vertex buffers, which every pass that draws meshes declares as vertex input.
    std::vector<DeformedGeometry> declare_deformation(FrameGraph& graph) const;

    VkDescriptorSetLayout frame_layout() const { return frameLayout_; }
    VkDescriptorSetLayout material_layout() const { return materialLayout_; }
    const Image& environment() const { return environment_; }
    // Irradiance of the environment as 9 SH coefficients (Ramamoorthi & Hanrahan), already
    // convolved with the cosine lobe: E(n) = sum c_i Y_i(n).
    const std::array<glm::vec3, 9>& irradiance_sh() const { return irradianceSH_; }
    VkSampler sampler(SamplerKind kind) const { return samplers_[static_cast<int>(kind)]; }

    // Per-frame uniforms of this frame slot: written by the renderer before recording.
    void write_frame(const FrameUniforms& uniforms) { frameBuffers_[slot_].write(&uniforms, sizeof uniforms); }
    // This frame slot's morph weights of an object with morph targets.
    VkBuffer weights(const GpuObject& object) const { return object.weights[slot_]->get(); }
    // Set 0 for this frame; `shadowMap` must be declared as sampled by the calling pass.
    VkDescriptorSet frame_set(const PassContext& ctx, ImageRef shadowMap) const;
    // Set 0 with a 1x1 stand-in for the shadow map, for passes that run before it is written.
    VkDescriptorSet frame_set_without_shadow(const PassContext& ctx) const;

    // Binds the object's material set (set 1) for `filter`.
    void bind_material(VkCommandBuffer cmd, const GpuObject& object, VkPipelineLayout layout,
                       TextureFilter filter) const;
    // Binds the object's buffers and material set and draws it.
    void draw(VkCommandBuffer cmd, const GpuObject& object, VkPipelineLayout layout,
              TextureFilter filter = TextureFilter::Anisotropic) const;

private:
    void create_layouts();
    void upload_environment();
    void create_dummy_depth();
    VkDescriptorSet create_material_set(const Object& object, VkDeviceSize uniformOffset, VkSampler filtered);
    VkDeviceSize object_uniform_offset(size_t index, uint32_t slot) const;
    const Image& texture_for(const ImageData* data, VkFormat format, const Image& fallback);
    GpuMesh* upload_mesh(const MeshData& data);
    void add_deformation(GpuObject& gpu);
    void write_object_uniforms(size_t index, const glm::mat4& transform, uint32_t slot);

    Context& context_;
    const Scene& scene_;
    std::vector<SamplerHandle> samplers_;
    DescriptorSetLayoutHandle frameLayout_;
    DescriptorSetLayoutHandle materialLayout_;
    DescriptorPoolHandle materialPool_;
    std::vector<std::unique_ptr<GpuMesh>> meshes_;
    std::map<const MeshData*, GpuMesh*> meshOf_;
    std::vector<std::unique_ptr<Image>> textures_;
    std::map<const ImageData*, const Image*> textureOf_;
    Image white_, flatNormal_, dummyDepth_;
    Image environment_;
    std::array<glm::vec3, 9> irradianceSH_{};
    Buffer objectBuffer_;  // [slot][object], objectStride_ apart
    std::array<Buffer, kMaxFramesInFlight> frameBuffers_;
    std::vector<GpuObject> objects_;
    std::vector<std::unique_ptr<Buffer>> deformed_;  // the deformed vertices of objects with targets
    VkDeviceSize objectStride_ = 0;
    Sphere bounds_;
    double time_ = 0.0;
    uint32_t slot_ = 0;
    MorphDeformer deformer_;
};

}  // namespace medusa
