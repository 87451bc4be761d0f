#include "boa_pass.h"

#include <algorithm>
#include <cmath>

namespace medusa {

namespace {

const std::vector<std::string> kBoaKeys = {"gratingSpacingNm",    "roughness",  "orders",
                                           "diffractionStrength", "bumpHeight", "uvScale"};

std::string where(const Scene& scene, const Object& object, const std::string& key)
{
    return scene.file.string() + ": object '" + object.name + "': material." + key;
}

double number(const Scene& scene, const Object& object, const std::string& key, double fallback, double lo, double hi)
{
    const nlohmann::json& params = object.material.params;
    if (!params.contains(key)) return fallback;
    const nlohmann::json& v = params[key];
    if (!v.is_number() || v.get<double>() < lo || v.get<double>() > hi)
        throw InputError(where(scene, object, key) + ": expected a number in [" + std::to_string(lo) + ", " +
                         std::to_string(hi) + "], got " + v.dump());
    return v.get<double>();
}

PipelineLayoutHandle boa_layout(Context& context, const GpuScene& scene, VkDescriptorSetLayout bumpLayout)
{
    return create_pipeline_layout(context, {scene.frame_layout(), scene.material_layout(), bumpLayout},
                                  sizeof(BoaPush));
}

}  // namespace

BoaPush boa_parameters(const Scene& scene, const Object& object)
{
    for (const auto& [key, value] : object.material.params.items())
        if (std::find(kBoaKeys.begin(), kBoaKeys.end(), key) == kBoaKeys.end())
            throw InputError(where(scene, object, key) +
                             ": unknown boa parameter (expected gratingSpacingNm, roughness, "
                             "orders, diffractionStrength, bumpHeight, uvScale)");
    BoaPush p;
    p.spacingNm = float(number(scene, object, "gratingSpacingNm", 1600.0, 200.0, 20000.0));
    const double orders = number(scene, object, "orders", 3.0, 1.0, 16.0);
    if (orders != std::floor(orders))
        throw InputError(where(scene, object, "orders") + ": expected a whole number, got " + std::to_string(orders));
    p.orders = int32_t(orders);
    p.roughness = std::max(0.05f, float(number(scene, object, "roughness", 0.3, 0.0, 1.0)));
    p.sharpness = 1.0f / p.roughness;
    p.strength = float(number(scene, object, "diffractionStrength", 1.0, 0.0, 100.0));
    return p;
}

BoaPass::BoaPass(Context& context, FrameGraph& graph, const GpuScene& scene)
{
    const std::vector<const GpuObject*> boas = scene.objects_of(MaterialType::Boa);
    for (const GpuObject* object : boas) params_[object] = boa_parameters(scene.scene(), *object->object);
    bumpSets_ = std::make_unique<BumpSets>(context, scene, boas, kDefaultBumpHeight);
    if (boas.empty()) return;  // nothing to draw: skip compiling the shader
    layout_ = boa_layout(context, scene, bumpSets_->layout());
    pipeline_ = create_graphics_pipeline(context, scene_pipeline_desc(graph, "boa.frag", layout_));
}

void BoaPass::add(FrameGraph& graph, const FrameView& frame)
{
    if (params_.empty()) return;
    add_scene_pass(graph, frame, "boa").record([this, &frame](PassContext& ctx) {
        vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
        const VkDescriptorSet set = frame.scene.frame_set(ctx, frame.shadowMap);
        vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set, 0, nullptr);
        for (const auto& [object, params] : params_) {
            BoaPush push = params;
            push.bumpForm = int32_t(frame.options.bumpForm);
            vkCmdPushConstants(ctx.cmd, layout_, VK_SHADER_STAGE_ALL, 0, sizeof push, &push);
            const VkDescriptorSet bumpSet = bumpSets_->set(*object);
            vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 2, 1, &bumpSet, 0, nullptr);
            frame.scene.draw(ctx.cmd, *object, layout_);
        }
    });
}

BoaProbe::BoaProbe(Context& context, FrameGraph& graph)
{
    layout_ = create_pipeline_layout(context, {}, sizeof(BoaPush));
    GraphicsPipelineDesc desc = fullscreen_pipeline_desc(
        "boa.frag", layout_, graph.compatible_render_pass({VK_FORMAT_R32G32B32A32_SFLOAT}, VK_FORMAT_UNDEFINED));
    desc.defines = {"BOA_PROBE"};
    pipeline_ = create_graphics_pipeline(context, desc);
}

ImageRef BoaProbe::add(FrameGraph& graph, const BoaPush& params, float lightAngle, float firstView, float lastView,
                       uint32_t columns)
{
    ImageDesc desc;
    desc.format = VK_FORMAT_R32G32B32A32_SFLOAT;
    desc.width = columns;
    desc.height = 1;
    const ImageRef terms = graph.create("boa-probe-terms", desc);
    BoaPush push = params;
    push.probe = glm::vec4(lightAngle, firstView, lastView, float(columns));
    graph.add_pass("boa-probe").color(terms, LoadOp::Clear).record([this, push](PassContext& ctx) {
        vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
        vkCmdPushConstants(ctx.cmd, layout_, VK_SHADER_STAGE_ALL, 0, sizeof push, &push);
        vkCmdDraw(ctx.cmd, 3, 1, 0, 0);
    });
    return terms;
}

}  // namespace medusa
