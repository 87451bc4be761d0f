// A technique defined outside passes/, in this one file (and its shader under tests/data/glsl):
// the renderer, the scene parser, the option machinery and the bench groups take it without any
// other change. docs/engine.md walks through the same technique.
#include <filesystem>

#include "harness.h"

#include "engine/renderer.h"
#include "passes/registry.h"
#include "tests/data/glsl/flat/flat_shared.h"

using namespace medusa;
using namespace medusa::test;

namespace {

const std::string kShaderDir = std::string(MEDUSA_TEST_DATA_DIR) + "/glsl";

const Option& flat_gain_option()
{
    static const Option option{.name = "flat-gain",
                               .help = "test: scale on the flat material's emission",
                               .kind = OptionKind::Scale,
                               .min = 0.0f,
                               .max = 10.0f,
                               .defaultValue = "1"};
    return option;
}

glm::vec3 read_flat_params(const ParamReader& reader)
{
    const glm::vec3 emission = reader.rgb("emission", glm::vec3(1.0f), Range{0.0, 100.0});
    reader.reject_unknown();
    return emission;
}

struct FlatDraw {
    VkPipeline pipeline;
    VkPipelineLayout layout;
    const GpuScene* scene;
    ImageRef shadowMap;
    std::vector<std::pair<const GpuObject*, glsl::FlatPush>> objects;
};

void record_flat(PassContext& ctx, const FlatDraw& draw)
{
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.pipeline);
    const VkDescriptorSet set = draw.scene->frame_set(ctx, draw.shadowMap);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.layout, FRAME_SET, 1, &set, 0, nullptr);
    for (const auto& [object, push] : draw.objects) {
        vkCmdPushConstants(ctx.cmd, draw.layout, VK_SHADER_STAGE_ALL, 0, sizeof push, &push);
        draw.scene->draw(ctx.cmd, *object, draw.layout);
    }
}

class FlatTechnique final : public Technique {
public:
    explicit FlatTechnique(const TechniqueSetup& setup) : scene_(setup.scene)
    {
        for (const GpuObject* object : setup.scene.objects_of("flat"))
            objects_.emplace_back(object, read_flat_params(ParamReader("test", *object->object)));
        layout_ = create_pipeline_layout(setup.context, {setup.scene.frame_layout(), setup.scene.material_layout()},
                                         sizeof(glsl::FlatPush));
        pipeline_ = create_graphics_pipeline(setup.context,
                                             scene_pipeline_desc(setup.graph, kShaderDir + "/flat/flat.frag", layout_));
    }

    void declare(FrameGraph& graph, const FrameView& frame) override
    {
        FlatDraw draw{pipeline_, layout_, &scene_, frame.shadowMap, {}};
        for (const auto& [object, emission] : objects_)
            draw.objects.push_back({object, {emission, *frame.options.scale(flat_gain_option())}});
        add_scene_pass(graph, frame, "flat").record(draw, record_flat);
    }

    std::vector<ReportLine> report(const FrameGraph&) const override
    {
        return {{"flat objects", std::to_string(objects_.size())}};
    }

private:
    const GpuScene& scene_;
    std::vector<std::pair<const GpuObject*, glm::vec3>> objects_;
    PipelineLayoutHandle layout_;
    PipelineHandle pipeline_;
};

const TechniqueInfo& flat_technique()
{
    static const TechniqueInfo info{
        .name = "flat",
        .material = "flat",
        .readParams = [](const ParamReader& reader) { read_flat_params(reader); },
        .options = {&flat_gain_option()},
        .benchGroups = {{"flat", "flat test material"}},
        .create = [](const TechniqueSetup& setup) -> std::unique_ptr<Technique> {
            return std::make_unique<FlatTechnique>(setup);
        },
    };
    return info;
}

// The registry with the flat technique added before the sky (the one line a new technique adds).
TechniqueList with_flat()
{
    TechniqueList list = technique_registry();
    const auto sky = std::find_if(list.begin(), list.end(), [](const TechniqueInfo* t) { return t->name == "sky"; });
    list.insert(sky, &flat_technique());
    return list;
}

const char* kScene = R"({"shots": [{"name": "a", "position": [0, 0, 3], "target": [0, 0, 0], "fov": 30}],
    "environment": {"type": "sky", "zenith": [0,0,0], "horizon": [0,0,0], "ground": [0,0,0], "sunIntensity": 0},
    "objects": [{"name": "tile", "mesh": {"generator": "plane", "params": {"size": [2, 2], "facing": "z"}},
                 "material": {"type": "flat", "emission": [0.25, 0.5, 0.75]}}]})";

}  // namespace

TEST_CASE("technique: one defined in a single file renders through the renderer, parser, options and groups")
{
    const TechniqueList list = with_flat();
    const Scene scene = parse_scene(kScene, "flat-test.json", scene_schema(list));
    // The parser knows the new material and its keys.
    const std::string bad = R"({"shots": [{"name": "a", "position": [0, 0, 3], "target": [0, 0, 0]}],
        "objects": [{"name": "t", "mesh": {"generator": "plane"}, "material": {"type": "flat", "glow": 1}}]})";
    CHECK_THROWS_WITH_AS(parse_scene(bad, "bad.json", scene_schema(list)),
                         doctest::Contains("objects[0].material.glow: unknown key for a flat material"), InputError);
    CHECK_THROWS_AS(parse_scene(kScene, "flat-test.json", scene_schema(technique_registry())), InputError);

    GpuScene gpuScene(gpu(), scene);
    FrameGraph graph(gpu());
    Renderer renderer(gpu(), graph, gpuScene, VK_FORMAT_R8G8B8A8_SRGB, list);
    OptionValues options(all_options(list));
    options.set(flat_gain_option(), "2");
    const Camera camera = Camera::from_shot(scene.shots[0]);
    const ImageData hdr = run_frame(graph, [&](FrameGraph& g) {
        ImageDesc desc;
        desc.format = VK_FORMAT_R8G8B8A8_SRGB;
        desc.width = desc.height = 32;
        renderer.build_frame(g, FrameRequest{camera, 32, 32, g.create("output", desc), options, ""});
        return std::vector<ImageRef>{g.find("hdr")};
    })[0];
    CHECK(texel(hdr, 16, 16, 0) == doctest::Approx(0.5f));  // emission times the gain of 2
    CHECK(texel(hdr, 16, 16, 1) == doctest::Approx(1.0f));
    CHECK(texel(hdr, 16, 16, 2) == doctest::Approx(1.5f));
    bool timed = false;
    for (const PassTiming& t : graph.read_timings())
        if (t.name == "flat") timed = t.group == "flat" && t.technique == "flat";
    CHECK(timed);
    const std::vector<TechniqueReport> reports = renderer.report(graph);
    bool reported = false;
    for (const TechniqueReport& r : reports) reported |= r.technique == "flat" && r.lines[0].value == "1";
    CHECK(reported);
    EXPECT_NO_VALIDATION();
}

TEST_CASE("technique: a pass in a bench group its technique does not declare is an error")
{
    struct Stray final : Technique {
        void declare(FrameGraph& graph, const FrameView& frame) override
        {
            graph.add_pass("stray").group("someone-else").color(frame.hdr, LoadOp::Clear);
        }
    };
    static const TechniqueInfo stray{
        .name = "stray",
        .benchGroups = {{"stray", "stray"}},
        .create = [](const TechniqueSetup&) -> std::unique_ptr<Technique> { return std::make_unique<Stray>(); }};
    const Scene scene = parse_scene(kScene, "flat-test.json", scene_schema(with_flat()));
    GpuScene gpuScene(gpu(), scene);
    FrameGraph graph(gpu());
    Renderer renderer(gpu(), graph, gpuScene, VK_FORMAT_R8G8B8A8_SRGB, {&stray});
    graph.begin_frame();
    CHECK_THROWS_WITH_AS(renderer.build_frame(graph, FrameRequest{Camera{}, 16, 16, {}, OptionValues{}, ""}),
                         doctest::Contains("'someone-else'"), std::logic_error);
}
