#include "pipeline.h"

#include <algorithm>
#include <cstddef>
#include <stdexcept>

#include "scene.h"
#include "shader.h"
#include "vk_check.h"

namespace medusa {

namespace {

// Depth bias of the shadow passes (desc.depthBias) against acne: 1.5 units plus 2 units of slope,
// a common starting point, kept as the shadow passes were first tuned with it (changing it moves
// every shadow edge of the golden frames).
constexpr float kDepthBiasConstant = 1.5f;
constexpr float kDepthBiasSlope = 2.0f;

// The mesh layout of engine/scene.h's Vertex: position, normal, uv, tangent at locations 0-3.
struct VertexInput {
    VkVertexInputBindingDescription binding{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX};
    static constexpr VkVertexInputAttributeDescription kAll[4] = {
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
        {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv)},
        {3, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(Vertex, tangent)},
    };
    VkVertexInputAttributeDescription attributes[4] = {};
    VkPipelineVertexInputStateCreateInfo state{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};

    explicit VertexInput(const GraphicsPipelineDesc& desc)
    {
        if (!desc.meshVertices) return;
        state.vertexBindingDescriptionCount = 1;
        state.pVertexBindingDescriptions = &binding;
        for (uint32_t location = 0; location < 4; ++location)
            if (desc.vertexAttributes & (1u << location))
                attributes[state.vertexAttributeDescriptionCount++] = kAll[location];
        state.pVertexAttributeDescriptions = attributes;
    }
    VertexInput(const VertexInput&) = delete;  // `state` points into this object
};

VkPipelineRasterizationStateCreateInfo rasterization_state(const GraphicsPipelineDesc& desc)
{
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = desc.cull;
    raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    raster.lineWidth = 1.0f;
    raster.depthClampEnable = desc.depthClamp;
    raster.depthBiasEnable = desc.depthBias;
    raster.depthBiasConstantFactor = kDepthBiasConstant;
    raster.depthBiasSlopeFactor = kDepthBiasSlope;
    return raster;
}

VkPipelineDepthStencilStateCreateInfo depth_state(const GraphicsPipelineDesc& desc)
{
    VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = desc.depthTest;
    depth.depthWriteEnable = desc.depthWrite;
    depth.depthCompareOp = desc.depthCompare;
    return depth;
}

}  // namespace

PipelineHandle create_graphics_pipeline(Context& context, const GraphicsPipelineDesc& desc)
{
    ShaderModuleHandle vs = load_shader(context, desc.vertexShader, desc.defines);
    ShaderModuleHandle fs = load_shader(context, desc.fragmentShader, desc.defines);
    VkPipelineShaderStageCreateInfo stages[2]{};
    stages[0] = {
        VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT, vs, "main"};
    stages[1] = {
        VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_FRAGMENT_BIT, fs, "main"};

    const VertexInput vertexInput(desc);
    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    const VkPipelineRasterizationStateCreateInfo raster = rasterization_state(desc);
    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = desc.samples;
    const VkPipelineDepthStencilStateCreateInfo depth = depth_state(desc);
    VkPipelineColorBlendAttachmentState opaque{};
    opaque.colorWriteMask = 0xF;
    const std::vector<VkPipelineColorBlendAttachmentState> blends(desc.colorAttachments, opaque);
    VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = desc.colorAttachments;
    blend.pAttachments = blends.data();
    const VkDynamicState dynamics[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamics;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.stageCount = 2;
    info.pStages = stages;
    info.pVertexInputState = &vertexInput.state;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = desc.layout;
    info.renderPass = desc.renderPass;
    VkPipeline pipeline;
    VK_CHECK(vkCreateGraphicsPipelines(context.device(), context.pipeline_cache(), 1, &info, nullptr, &pipeline));
    return PipelineHandle(context.device(), pipeline);
}

std::vector<std::string> joined_defines(std::vector<std::string> a, const std::vector<std::string>& b)
{
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

void check_shaders(const GraphicsPipelineDesc& desc, const std::vector<std::string>& defines)
{
    const std::vector<std::string> all = joined_defines(desc.defines, defines);
    compile_glsl(desc.vertexShader, all);
    compile_glsl(desc.fragmentShader, all);
}

VkPipeline PipelineVariants::get(const std::vector<std::string>& defines)
{
    auto found = variants_.find(defines);
    if (found != variants_.end()) return found->second;
    GraphicsPipelineDesc desc = desc_;
    desc.defines = joined_defines(desc.defines, defines);
    return variants_.emplace(defines, create_graphics_pipeline(*context_, desc)).first->second;
}

GraphicsPipelineDesc fullscreen_pipeline_desc(const std::string& fragmentShader, VkPipelineLayout layout,
                                              VkRenderPass renderPass)
{
    GraphicsPipelineDesc desc;
    desc.vertexShader = "common/fullscreen.vert";
    desc.fragmentShader = fragmentShader;
    desc.meshVertices = false;
    desc.layout = layout;
    desc.renderPass = renderPass;
    desc.depthTest = desc.depthWrite = false;
    desc.cull = VK_CULL_MODE_NONE;
    return desc;
}

void draw_fullscreen(VkCommandBuffer cmd, VkPipeline pipeline, VkPipelineLayout layout, VkDescriptorSet set,
                     const void* push, uint32_t pushBytes)
{
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &set, 0, nullptr);
    if (pushBytes > 0) vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_ALL, 0, pushBytes, push);
    vkCmdDraw(cmd, 3, 1, 0, 0);
}

DescriptorPoolHandle create_descriptor_pool(Context& context, uint32_t maxSets,
                                            const std::vector<VkDescriptorPoolSize>& sizes,
                                            VkDescriptorPoolCreateFlags flags)
{
    VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    info.flags = flags;
    info.maxSets = maxSets;
    info.poolSizeCount = static_cast<uint32_t>(sizes.size());
    info.pPoolSizes = sizes.data();
    VkDescriptorPool pool;
    VK_CHECK(vkCreateDescriptorPool(context.device(), &info, nullptr, &pool));
    return DescriptorPoolHandle(context.device(), pool);
}

PipelineHandle create_compute_pipeline(Context& context, const std::string& shader, VkPipelineLayout layout,
                                       const std::vector<std::string>& defines)
{
    ShaderModuleHandle cs = load_shader(context, shader, defines);
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {
        VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT, cs, "main"};
    info.layout = layout;
    VkPipeline pipeline;
    VK_CHECK(vkCreateComputePipelines(context.device(), context.pipeline_cache(), 1, &info, nullptr, &pipeline));
    return PipelineHandle(context.device(), pipeline);
}

VkDescriptorSet allocate_descriptor_set(VkDevice device, VkDescriptorPool pool, VkDescriptorSetLayout layout)
{
    VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    info.descriptorPool = pool;
    info.descriptorSetCount = 1;
    info.pSetLayouts = &layout;
    VkDescriptorSet set;
    VK_CHECK(vkAllocateDescriptorSets(device, &info, &set));
    return set;
}

DescriptorSetLayoutHandle create_set_layout(Context& context, const std::vector<VkDescriptorSetLayoutBinding>& bindings)
{
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.bindingCount = static_cast<uint32_t>(bindings.size());
    info.pBindings = bindings.data();
    VkDescriptorSetLayout layout;
    VK_CHECK(vkCreateDescriptorSetLayout(context.device(), &info, nullptr, &layout));
    return DescriptorSetLayoutHandle(context.device(), layout);
}

PipelineLayoutHandle create_pipeline_layout(Context& context, const std::vector<VkDescriptorSetLayout>& sets,
                                            uint32_t pushConstantBytes)
{
    const VkPushConstantRange range{VK_SHADER_STAGE_ALL, 0, pushConstantBytes};
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = static_cast<uint32_t>(sets.size());
    info.pSetLayouts = sets.data();
    info.pushConstantRangeCount = pushConstantBytes ? 1 : 0;
    info.pPushConstantRanges = &range;
    VkPipelineLayout layout;
    VK_CHECK(vkCreatePipelineLayout(context.device(), &info, nullptr, &layout));
    return PipelineLayoutHandle(context.device(), layout);
}

VkDescriptorSetLayoutBinding sampler_binding(uint32_t binding, VkShaderStageFlags stages)
{
    return {binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, stages, nullptr};
}

VkDescriptorSetLayoutBinding uniform_binding(uint32_t binding, VkShaderStageFlags stages, bool dynamic)
{
    return {binding, dynamic ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC : VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, stages,
            nullptr};
}

VkDescriptorSetLayoutBinding storage_image_binding(uint32_t binding, VkShaderStageFlags stages)
{
    return {binding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, stages, nullptr};
}

VkDescriptorSetLayoutBinding storage_buffer_binding(uint32_t binding, VkShaderStageFlags stages)
{
    return {binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, stages, nullptr};
}

DescriptorWriter& DescriptorWriter::image(uint32_t binding, VkImageView view, VkSampler sampler, VkImageLayout layout)
{
    images_.push_back({sampler, view, layout});
    pending_.push_back({binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, images_.size() - 1});
    return *this;
}

DescriptorWriter& DescriptorWriter::storage_image(uint32_t binding, VkImageView view)
{
    images_.push_back({VK_NULL_HANDLE, view, VK_IMAGE_LAYOUT_GENERAL});
    pending_.push_back({binding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, images_.size() - 1});
    return *this;
}

DescriptorWriter& DescriptorWriter::buffer(uint32_t binding, VkBuffer buffer, VkDeviceSize offset, VkDeviceSize range,
                                           bool dynamic)
{
    buffers_.push_back({buffer, offset, range});
    pending_.push_back({binding,
                        dynamic ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC : VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                        buffers_.size() - 1});
    return *this;
}

DescriptorWriter& DescriptorWriter::storage_buffer(uint32_t binding, VkBuffer buffer, VkDeviceSize offset,
                                                   VkDeviceSize range)
{
    buffers_.push_back({buffer, offset, range});
    pending_.push_back({binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, buffers_.size() - 1});
    return *this;
}

void DescriptorWriter::update(VkDevice device)
{
    std::vector<VkWriteDescriptorSet> writes;
    for (const Pending& p : pending_) {
        VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstSet = set_;
        w.dstBinding = p.binding;
        w.descriptorCount = 1;
        w.descriptorType = p.type;
        if (p.type == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER || p.type == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC ||
            p.type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER)
            w.pBufferInfo = &buffers_[p.index];
        else
            w.pImageInfo = &images_[p.index];
        writes.push_back(w);
    }
    vkUpdateDescriptorSets(device, static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);
}

}  // namespace medusa
