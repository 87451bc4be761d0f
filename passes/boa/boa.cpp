#include "boa.h"

#include <algorithm>
#include <map>
#include <memory>

#include "passes/bump/bump.h"
#include "passes/bump/bump_sets.h"

namespace medusa {

namespace {

constexpr float kDefaultBumpHeight = 0.002f;  // world units of a height of 1 (2 mm of scale relief)
constexpr float kMinRoughness = 0.05f;        // below this the lobe is narrower than the shader resolves

struct BoaObjectDraw {
    const GpuObject* object;
    BoaPush push;
    VkPipeline pipeline;  // for the frame's bump form and the object's map count
};

struct BoaDraw {
    VkPipelineLayout layout;
    const GpuScene* scene;
    const BumpSets* bumpSets;
    ImageRef shadowMap;
    std::vector<BoaObjectDraw> objects;
};

void record_boa(PassContext& ctx, const BoaDraw& draw)
{
    const VkDescriptorSet set = draw.scene->frame_set(ctx, draw.shadowMap);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.layout, FRAME_SET, 1, &set, 0, nullptr);
    for (const auto& [object, push, pipeline] : draw.objects) {
        vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
        vkCmdPushConstants(ctx.cmd, draw.layout, VK_SHADER_STAGE_ALL, 0, sizeof push, &push);
        const VkDescriptorSet bumpSet = draw.bumpSets->set(*object);
        vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.layout, BUMP_SET, 1, &bumpSet, 0,
                                nullptr);
        draw.scene->draw(ctx.cmd, *object, draw.layout);
    }
}

class BoaPass final : public Technique {
public:
    explicit BoaPass(const TechniqueSetup& setup) : scene_(setup.scene)
    {
        const std::vector<const GpuObject*> boas = setup.scene.objects_of("boa");
        const std::string file = setup.scene.scene().file.string();
        for (const GpuObject* object : boas)
            objects_.emplace_back(object, read_boa_params(ParamReader(file, *object->object)));
        bumpSets_ = std::make_unique<BumpSets>(setup.context, setup.scene, boas, kDefaultBumpHeight);
        if (boas.empty()) return;  // nothing to draw: skip compiling the shader
        layout_ = create_pipeline_layout(
            setup.context, {setup.scene.frame_layout(), setup.scene.material_layout(), bumpSets_->layout()},
            sizeof(BoaPush));
        pipeline_ =
            ScenePipeline(setup.context, setup.graph, scene_pipeline_desc("boa/boa.frag", layout_, setup.scene));
        pipeline_.check(joined_defines(bump_check_defines(), material_check_defines()));
    }

    void declare(FrameGraph& graph, const FrameView& frame) override
    {
        if (objects_.empty()) return;
        BoaDraw draw{layout_, &scene_, bumpSets_.get(), frame.shadowMap, {}};
        for (const auto& [object, push] : objects_) {
            const VkPipeline pipeline =
                pipeline_.get(frame.samples, joined_defines(bumpSets_->defines(*object, bump_form(frame.options)),
                                                            material_defines(*object)));
            draw.objects.push_back({object, push, pipeline});
        }
        add_scene_pass(graph, frame, "boa").record(draw, record_boa);
    }

private:
    const GpuScene& scene_;
    std::unique_ptr<BumpSets> bumpSets_;
    std::vector<std::pair<const GpuObject*, BoaPush>> objects_;
    PipelineLayoutHandle layout_;
    ScenePipeline pipeline_;
};

}  // namespace

BoaPush read_boa_params(const ParamReader& reader)
{
    BoaPush p{};
    p.spacingNm = reader.number("gratingSpacingNm", 1600.0f, Range{200.0, 20000.0});
    p.orders = uint32_t(reader.whole("orders", 3, 1, 16));
    p.roughness = std::max(kMinRoughness, reader.number("roughness", 0.3f, Range{0.0, 1.0}));
    p.sharpness = 1.0f / p.roughness;
    p.strength = reader.number("diffractionStrength", 1.0f, Range{0.0, 100.0});
    read_bump_params(reader, kDefaultBumpHeight);
    reader.reject_unknown();
    return p;
}

const TechniqueInfo& boa_technique()
{
    static const TechniqueInfo info{
        .name = "boa",
        .material = "boa",
        .readParams = [](const ParamReader& reader) { read_boa_params(reader); },
        .benchGroups = {{"boa", "boa scales"}},
        .create = [](const TechniqueSetup& setup) -> std::unique_ptr<Technique> {
            return std::make_unique<BoaPass>(setup);
        },
    };
    return info;
}

}  // namespace medusa
