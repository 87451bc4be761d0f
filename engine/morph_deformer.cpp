#include "morph_deformer.h"

#include "glsl/common/deform_shared.h"
#include "gpu_scene.h"

namespace medusa {

namespace {

struct DeformRecord {
    VkPipeline pipeline;
    VkPipelineLayout layout;
    VkDescriptorSetLayout setLayout;
    VkBuffer base, targets, weights;
    BufferRef output;
    glsl::DeformPush push;
};

void record_deform(PassContext& ctx, const DeformRecord& r)
{
    const VkDescriptorSet set = ctx.allocate_set(r.setLayout);
    DescriptorWriter(set)
        .storage_buffer(DEFORM_BINDING_BASE, r.base)
        .storage_buffer(DEFORM_BINDING_TARGETS, r.targets)
        .storage_buffer(DEFORM_BINDING_WEIGHTS, r.weights)
        .storage_buffer(DEFORM_BINDING_OUTPUT, ctx.buffer(r.output))
        .update(ctx.context.device());
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, r.pipeline);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, r.layout, 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(ctx.cmd, r.layout, VK_SHADER_STAGE_ALL, 0, sizeof r.push, &r.push);
    vkCmdDispatch(ctx.cmd, (r.push.vertexCount + DEFORM_GROUP_SIZE - 1) / DEFORM_GROUP_SIZE, 1, 1);
}

}  // namespace

MorphDeformer::MorphDeformer(Context& context)
{
    setLayout_ = create_set_layout(
        context, {storage_buffer_binding(DEFORM_BINDING_BASE), storage_buffer_binding(DEFORM_BINDING_TARGETS),
                  storage_buffer_binding(DEFORM_BINDING_WEIGHTS), storage_buffer_binding(DEFORM_BINDING_OUTPUT)});
    layout_ = create_pipeline_layout(context, {setLayout_}, sizeof(glsl::DeformPush));
    pipeline_ = create_compute_pipeline(context, "common/deform.comp", layout_);
}

void MorphDeformer::declare(FrameGraph& graph, const std::string& name, const DeformJob& job) const
{
    DeformRecord r{pipeline_,   layout_,    setLayout_, job.mesh->vertices.get(), job.mesh->targets.get(),
                   job.weights, job.output, {}};
    r.push.vertexCount = job.mesh->vertexCount;
    r.push.targetCount = job.mesh->targetCount;
    graph.add_pass(name).group(job.group).storage_write(job.output).record(r, record_deform);
}

}  // namespace medusa
