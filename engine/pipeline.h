// Small direct helpers for pipelines and descriptor sets.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include <vulkan/vulkan.h>

#include "context.h"
#include "handle.h"

namespace medusa {

constexpr uint32_t kVertexPosition = 1u << 0, kVertexNormal = 1u << 1, kVertexUv = 1u << 2, kVertexTangent = 1u << 3;
constexpr uint32_t kAllVertexAttributes = kVertexPosition | kVertexNormal | kVertexUv | kVertexTangent;

struct GraphicsPipelineDesc {
    std::string vertexShader;  // a path under the shader directory (glsl/), or an absolute path
    std::string fragmentShader;
    std::vector<std::string> defines;
    bool meshVertices = true;  // false: no vertex input (full-screen triangle)
    // Which of Vertex's attributes the vertex shader reads, bit i for location i: position, normal,
    // uv, tangent (kVertexPosition...).
    uint32_t vertexAttributes = kAllVertexAttributes;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkRenderPass renderPass = VK_NULL_HANDLE;
    uint32_t colorAttachments = 1;
    bool depthTest = true;
    bool depthWrite = true;
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
    VkCullModeFlags cull = VK_CULL_MODE_BACK_BIT;
    bool depthBias = false;  // slope-scaled bias, for shadow maps
    bool depthClamp = false;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;  // the render pass's attachments' samples
};

PipelineHandle create_graphics_pipeline(Context& context, const GraphicsPipelineDesc& desc);
// `a` followed by `b`: preprocessor defines from two sources.
std::vector<std::string> joined_defines(std::vector<std::string> a, const std::vector<std::string>& b);

// Compiles `desc`'s shaders to SPIR-V with `defines` added to its own; throws ShaderError.
void check_shaders(const GraphicsPipelineDesc& desc, const std::vector<std::string>& defines);

// The pipelines of one description that differ only in preprocessor defines added to its own,
// each created on first use. For a value fixed per draw that a shader branches on (a form, a map
// count): lavapipe evaluates both sides of a branch, so such a value is better compiled in.
class PipelineVariants {
public:
    PipelineVariants() = default;
    PipelineVariants(Context& context, GraphicsPipelineDesc desc) : context_(&context), desc_(std::move(desc)) {}
    VkPipeline get(const std::vector<std::string>& defines = {});
    // Compiles the shaders with `defines` added (SPIR-V only, cached), so that a source that does
    // not compile throws its ShaderError where the pass is made (a shader reload keeps the old
    // renderer then), not in the middle of a frame.
    void check(const std::vector<std::string>& defines = {}) const { check_shaders(desc_, defines); }

private:
    Context* context_ = nullptr;
    GraphicsPipelineDesc desc_;
    std::map<std::vector<std::string>, PipelineHandle> variants_;
};

// A full-screen triangle (glsl/common/fullscreen.vert, no vertex input) with `fragmentShader`, no depth
// test and no culling: the image-processing passes.
GraphicsPipelineDesc fullscreen_pipeline_desc(const std::string& fragmentShader, VkPipelineLayout layout,
                                              VkRenderPass renderPass);
// Records such a pass's draw: binds `pipeline` and `set` as set 0, pushes `pushBytes` of `push` (to
// every stage) where given, and draws the triangle.
void draw_fullscreen(VkCommandBuffer cmd, VkPipeline pipeline, VkPipelineLayout layout, VkDescriptorSet set,
                     const void* push = nullptr, uint32_t pushBytes = 0);

DescriptorPoolHandle create_descriptor_pool(Context& context, uint32_t maxSets,
                                            const std::vector<VkDescriptorPoolSize>& sizes,
                                            VkDescriptorPoolCreateFlags flags = 0);
PipelineHandle create_compute_pipeline(Context& context, const std::string& shader, VkPipelineLayout layout,
                                       const std::vector<std::string>& defines = {});

// One set of `layout` from `pool`.
VkDescriptorSet allocate_descriptor_set(VkDevice device, VkDescriptorPool pool, VkDescriptorSetLayout layout);

DescriptorSetLayoutHandle create_set_layout(Context& context,
                                            const std::vector<VkDescriptorSetLayoutBinding>& bindings);
PipelineLayoutHandle create_pipeline_layout(Context& context, const std::vector<VkDescriptorSetLayout>& sets,
                                            uint32_t pushConstantBytes = 0);

// Binding helpers: a sampler binding visible to `stages`, a uniform buffer, a storage image.
VkDescriptorSetLayoutBinding sampler_binding(uint32_t binding,
                                             VkShaderStageFlags stages = VK_SHADER_STAGE_FRAGMENT_BIT);
VkDescriptorSetLayoutBinding uniform_binding(uint32_t binding, VkShaderStageFlags stages, bool dynamic = false);
VkDescriptorSetLayoutBinding storage_image_binding(uint32_t binding,
                                                   VkShaderStageFlags stages = VK_SHADER_STAGE_COMPUTE_BIT);
VkDescriptorSetLayoutBinding storage_buffer_binding(uint32_t binding,
                                                    VkShaderStageFlags stages = VK_SHADER_STAGE_COMPUTE_BIT);

// Collects descriptor writes for one set and applies them in one vkUpdateDescriptorSets.
class DescriptorWriter {
public:
    explicit DescriptorWriter(VkDescriptorSet set) : set_(set) {}
    VkDescriptorSet set() const { return set_; }
    DescriptorWriter& image(uint32_t binding, VkImageView view, VkSampler sampler,
                            VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    DescriptorWriter& storage_image(uint32_t binding, VkImageView view);
    DescriptorWriter& buffer(uint32_t binding, VkBuffer buffer, VkDeviceSize offset, VkDeviceSize range,
                             bool dynamic = false);
    DescriptorWriter& storage_buffer(uint32_t binding, VkBuffer buffer, VkDeviceSize offset = 0,
                                     VkDeviceSize range = VK_WHOLE_SIZE);
    void update(VkDevice device);

private:
    VkDescriptorSet set_;
    std::vector<VkDescriptorImageInfo> images_;
    std::vector<VkDescriptorBufferInfo> buffers_;
    struct Pending {
        uint32_t binding;
        VkDescriptorType type;
        size_t index;
    };
    std::vector<Pending> pending_;
};

}  // namespace medusa
