#include "forward.h"

namespace medusa {

namespace {

struct ForwardDraw {
    std::vector<std::pair<const GpuObject*, VkPipeline>> objects;  // each with its material's pipeline
    VkPipelineLayout layout;
    const GpuScene* scene;
    ImageRef shadowMap;
};

void record_forward(PassContext& ctx, const ForwardDraw& draw)
{
    const VkDescriptorSet set = draw.scene->frame_set(ctx, draw.shadowMap);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.layout, FRAME_SET, 1, &set, 0, nullptr);
    for (const auto& [object, pipeline] : draw.objects) {
        vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
        draw.scene->draw(ctx.cmd, *object, draw.layout, TextureFilter::Trilinear);  // glsl/base/standard.frag filters
    }
}

class ForwardPass final : public Technique {
public:
    explicit ForwardPass(const TechniqueSetup& setup)
    {
        layout_ = create_pipeline_layout(setup.context, {setup.scene.frame_layout(), setup.scene.material_layout()});
        pipeline_ =
            ScenePipeline(setup.context, setup.graph, scene_pipeline_desc("base/standard.frag", layout_, setup.scene));
        pipeline_.check(material_check_defines());
    }

    void declare(FrameGraph& graph, const FrameView& frame) override
    {
        PassBuilder pass = graph.add_pass("forward");
        pass.color(frame.hdr, LoadOp::Load).depth(frame.depth, LoadOp::Load).sample(frame.shadowMap);
        ForwardDraw draw{{}, layout_, frame.scene, frame.shadowMap};
        for (const GpuObject* object : frame.scene->objects_of(kStandardMaterial))
            draw.objects.emplace_back(object, pipeline_.get(frame.samples, material_defines(*object)));
        read_geometry(pass, frame).record(std::move(draw), record_forward);
    }

private:
    PipelineLayoutHandle layout_;
    ScenePipeline pipeline_;
};

// The common keys are the scene parser's; "roughness" is also copied into the parameters for the
// techniques that read it, so it is read here too.
void read_standard_params(const ParamReader& reader)
{
    reader.number("roughness", 0.5f, Range{0.0, 1.0});
    reader.reject_unknown();
}

}  // namespace

const TechniqueInfo& standard_technique()
{
    static const TechniqueInfo info{
        .name = "standard",
        .material = kStandardMaterial,
        .readParams = read_standard_params,
        .benchGroups = {{"standard", "standard materials"}},
        .create = [](const TechniqueSetup& setup) -> std::unique_ptr<Technique> {
            return std::make_unique<ForwardPass>(setup);
        },
    };
    return info;
}

}  // namespace medusa
