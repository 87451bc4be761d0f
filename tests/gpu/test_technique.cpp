// A technique defined outside passes/, in this one file (and its shader under tests/data/glsl):
// the renderer, the scene parser, the option machinery and the bench groups take it without any
// other change. docs/engine.md walks through the same technique. Its uniform emission also makes
// it the probe of --msaa: a pixel's value is its coverage.
#include <filesystem>

#include "harness.h"

#include "engine/msaa.h"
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
        pipeline_ = ScenePipeline(setup.context, setup.graph,
                                  scene_pipeline_desc(kShaderDir + "/flat/flat.frag", layout_, setup.scene));
    }

    void declare(FrameGraph& graph, const FrameView& frame) override
    {
        FlatDraw draw{pipeline_.get(frame.samples), layout_, &scene_, frame.shadowMap, {}};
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
    ScenePipeline pipeline_;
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
    CHECK_THROWS_WITH_AS(
        renderer.build_frame(graph, FrameRequest{Camera{}, 16, 16, {}, OptionValues(all_options({&stray})), ""}),
        doctest::Contains("'someone-else'"), std::logic_error);
}

namespace {

struct SphereCoverage {
    double meanError = 0.0;              // mean |rendered - exact| coverage over the pixels the edge crosses
    int partial = 0;                     // pixels with a coverage strictly between 5% and 95%
    bool quarterSteps = true;            // every pixel's value is a multiple of 1/4 (four samples averaged)
    double area = 0.0, exactArea = 0.0;  // sum of coverages, and pi r^2
};

// A unit sphere of emission 1 at 4 units from the eye against a black sky, 128x128 at fov 30:
// its outline is a circle of radius f / sqrt(d^2 - 1) px about the image centre. The rendered
// (resolved) value of each pixel against the exact coverage of that disc (32x32 points a pixel).
SphereCoverage sphere_coverage(const std::string& msaa)
{
    const char* json = R"({"shots": [{"name": "a", "position": [0, 0, 4], "target": [0, 0, 0], "fov": 30}],
        "environment": {"type": "sky", "zenith": [0,0,0], "horizon": [0,0,0], "ground": [0,0,0], "sunIntensity": 0},
        "objects": [{"name": "ball", "mesh": {"generator": "sphere", "params": {"radius": 1, "segments": 256, "rings": 128}},
                     "material": {"type": "flat", "emission": [1, 1, 1]}}]})";
    const TechniqueList list = with_flat();
    const Scene scene = parse_scene(json, "msaa-test.json", scene_schema(list));
    GpuScene gpuScene(gpu(), scene);
    FrameGraph graph(gpu());
    Renderer renderer(gpu(), graph, gpuScene, VK_FORMAT_R8G8B8A8_SRGB, list);
    OptionValues options(all_options(list));
    options.set(msaa_option(), msaa);
    const int size = 128;
    const ImageData hdr = run_frame(graph, [&](FrameGraph& g) {
        ImageDesc desc;
        desc.format = VK_FORMAT_R8G8B8A8_SRGB;
        desc.width = desc.height = size;
        renderer.build_frame(
            g, FrameRequest{Camera::from_shot(scene.shots[0]), size, size, g.create("output", desc), options, ""});
        return std::vector<ImageRef>{g.find("hdr")};
    })[0];

    const double radius = (size / 2.0) / std::tan(glm::radians(15.0)) / std::sqrt(15.0), centre = size / 2.0;
    SphereCoverage out;
    out.exactArea = M_PI * radius * radius;
    int edgePixels = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            int inside = 0;
            for (int j = 0; j < 32; ++j)
                for (int i = 0; i < 32; ++i) {
                    const double px = x + (i + 0.5) / 32.0 - centre, py = y + (j + 0.5) / 32.0 - centre;
                    inside += px * px + py * py < radius * radius;
                }
            const double exact = inside / 1024.0, rendered = texel(hdr, x, y, 0);
            out.area += rendered;
            out.partial += rendered > 0.05 && rendered < 0.95;
            out.quarterSteps &= std::abs(rendered * 4.0 - std::round(rendered * 4.0)) < 0.01;
            if (exact > 0.0 && exact < 1.0) {
                out.meanError += std::abs(rendered - exact);
                ++edgePixels;
            }
        }
    out.meanError /= edgePixels;
    return out;
}

}  // namespace

TEST_CASE("msaa: a sphere's edge against the sky has intermediate coverage at 4 samples, none at 1")
{
    const SphereCoverage one = sphere_coverage("1"), four = sphere_coverage("4");
    MESSAGE("edge coverage error: 1 sample " << one.meanError << ", 4 samples " << four.meanError << "; partial pixels "
                                             << one.partial << " and " << four.partial << "; area " << one.area
                                             << " and " << four.area << " (exact " << four.exactArea << ")");
    CHECK(one.partial == 0);
    CHECK(four.partial > 200);  // of the ~390 pixels along the outline
    CHECK(four.quarterSteps);
    CHECK(four.meanError < 0.5 * one.meanError);
    CHECK(four.area == doctest::Approx(four.exactArea).epsilon(0.005));
    EXPECT_NO_VALIDATION();
}
