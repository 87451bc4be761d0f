#include "crystal.h"

#include <algorithm>
#include <cmath>

namespace medusa {

namespace {

using CrystalPush = glsl::CrystalPush;
static_assert(sizeof(CrystalPush) == 48, "glsl/crystal/crystal_shared.h: CrystalPush layout");

struct CrystalItem {
    const GpuObject* object;
    CrystalParams params;
    Sphere sphere;
};

struct CrystalDraw {
    VkPipeline pipeline;
    VkPipelineLayout layout;
    const GpuScene* scene;
    ImageRef shadowMap;
    bool exactFresnel;
    std::vector<CrystalItem> items;
};

CrystalPush crystal_push(const CrystalItem& item, bool exactFresnel)
{
    CrystalPush push{};
    push.sphereCentre = item.sphere.center;
    push.sphereRadius = item.sphere.radius;
    push.absorption = item.params.absorption;
    push.ior = item.params.ior;
    push.facetSize = item.params.facetSize;
    push.segments = uint32_t(item.params.segments);
    push.exactFresnel = exactFresnel ? 1u : 0u;
    // The Blinn-Phong exponent of a Beckmann lobe of width alpha = roughness^2: 2 / alpha^2 - 2.
    push.highlightExponent = 2.0f / std::pow(item.params.roughness, 4.0f) - 2.0f;
    return push;
}

void record_crystals(PassContext& ctx, const CrystalDraw& draw)
{
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.pipeline);
    const VkDescriptorSet set = draw.scene->frame_set(ctx, draw.shadowMap);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.layout, FRAME_SET, 1, &set, 0, nullptr);
    for (const CrystalItem& item : draw.items) {
        const CrystalPush push = crystal_push(item, draw.exactFresnel);
        vkCmdPushConstants(ctx.cmd, draw.layout, VK_SHADER_STAGE_ALL, 0, sizeof push, &push);
        draw.scene->draw(ctx.cmd, *item.object, draw.layout);
    }
}

// The sphere fitted at rest, carried along by the object's transform at the frame's time.
Sphere posed_sphere(const GpuObject& object, const Sphere& rest)
{
    const glm::mat4 move = object.transform * glm::inverse(object.object->transform);
    const float scale = std::cbrt(std::abs(glm::determinant(glm::mat3(move))));
    return {glm::vec3(move * glm::vec4(rest.center, 1.0f)), rest.radius * scale};
}

class CrystalPass final : public Technique {
public:
    explicit CrystalPass(const TechniqueSetup& setup) : scene_(setup.scene)
    {
        const std::string file = setup.scene.scene().file.string();
        for (const GpuObject* object : setup.scene.objects_of("crystal")) {
            const CrystalParams params = read_crystal_params(ParamReader(file, *object->object));
            items_.push_back({object, params, crystal_sphere(*object, params)});
        }
        if (items_.empty()) return;
        layout_ = create_pipeline_layout(setup.context, {setup.scene.frame_layout(), setup.scene.material_layout()},
                                         sizeof(CrystalPush));
        pipeline_ = ScenePipeline(setup.context, setup.graph,
                                  scene_pipeline_desc("crystal/crystal.frag", layout_, setup.scene));
        pipeline_.check();
    }

    void declare(FrameGraph& graph, const FrameView& frame) override
    {
        if (items_.empty()) return;
        const bool exact = frame.options.choice(fresnel_option()) == 1;
        std::vector<CrystalItem> posed = items_;
        for (CrystalItem& item : posed) item.sphere = posed_sphere(*item.object, item.sphere);
        add_scene_pass(graph, frame, "crystal")
            .record(CrystalDraw{pipeline_.get(frame.samples), layout_, &scene_, frame.shadowMap, exact, posed},
                    record_crystals);
    }

private:
    const GpuScene& scene_;
    PipelineLayoutHandle layout_;
    ScenePipeline pipeline_;
    std::vector<CrystalItem> items_;
};

// KHR_materials_volume: colour c remains after distance d, so absorption = -ln(c) / d; the
// distance defaults to infinity (no absorption).
glm::vec3 volume_absorption(const ParamReader& reader)
{
    const glm::vec3 c = reader.rgb("attenuationColor", glm::vec3(1.0f), Range{1e-6, 1.0});
    const float distance =
        reader.has("attenuationDistance") ? reader.number("attenuationDistance", 1.0f, Range{1e-6, 1e9}) : INFINITY;
    return -glm::log(c) / distance;
}

}  // namespace

CrystalParams read_crystal_params(const ParamReader& reader)
{
    CrystalParams p;
    p.ior = reader.number("ior", p.ior, Range{1.0001, 4.0});
    p.facetSize = reader.number("facetSize", p.facetSize, Range{0.0, 1000.0});
    p.roughness = reader.number("roughness", p.roughness, Range{0.02, 1.0});
    if (reader.has("sphereRadius")) p.sphereRadius = reader.number("sphereRadius", 1.0f, Range{1e-6, 1e6});
    p.segments = reader.whole("bounces", p.segments, 0, CRYSTAL_MAX_SEGMENTS);
    const bool volume = reader.has("attenuationColor") || reader.has("attenuationDistance");
    if (reader.has("absorption") && volume)
        reader.fail("absorption", "give either 'absorption' or 'attenuationColor'/'attenuationDistance', not both");
    p.absorption = volume ? volume_absorption(reader) : reader.rgb("absorption", glm::vec3(0.0f), Range{0.0, 1e6});
    reader.reject_unknown();
    return p;
}

namespace {

struct VolumeArea {
    double volume = 0.0, area = 0.0;
};

// Volume (divergence theorem, about `centre`) and surface area of a closed mesh in world space.
VolumeArea volume_and_area(const Object& object, glm::vec3 centre)
{
    const MeshData& mesh = *object.mesh;
    VolumeArea out;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        glm::dvec3 p[3];
        for (int k = 0; k < 3; ++k)
            p[k] = glm::dvec3(
                glm::vec3(object.transform * glm::vec4(mesh.vertices[mesh.indices[t + k]].position, 1.0f)) - centre);
        out.volume += glm::dot(p[0], glm::cross(p[1], p[2])) / 6.0;
        out.area += 0.5 * glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
    }
    out.volume = std::abs(out.volume);
    return out;
}

}  // namespace

Sphere crystal_sphere(const GpuObject& object, const CrystalParams& params, CrystalFit fit)
{
    const Sphere rest = world_bounding_sphere(*object.object);
    Sphere s{rest.center, 0.0f};
    if (params.sphereRadius) {
        s.radius = *params.sphereRadius;
        return s;
    }
    if (fit != CrystalFit::FarthestVertex) {
        const VolumeArea m = volume_and_area(*object.object, s.center);
        if (m.volume > 0.0 && m.area > 0.0) {
            s.radius = fit == CrystalFit::EqualVolume ? float(std::cbrt(3.0 * m.volume / (4.0 * M_PI)))
                                                      : float(3.0 * m.volume / m.area);
            return s;
        }
    }
    const glm::mat4& model = object.object->transform;
    for (const Vertex& v : object.object->mesh->vertices)
        s.radius = std::max(s.radius, glm::length(glm::vec3(model * glm::vec4(v.position, 1.0f)) - s.center));
    if (s.radius <= 0.0f) s.radius = rest.radius;
    return s;
}

const Option& fresnel_option()
{
    static const Option option{
        .name = "fresnel",
        .help = "crystal Fresnel: schlick (the talk's) or exact (unpolarized dielectric)",
        .kind = OptionKind::Choice,
        .choices = {"schlick", "exact"},
        .defaultValue = "schlick",
        .sweep = {{"schlick", "exact"}, {"crystal"}},
    };
    return option;
}

const TechniqueInfo& crystal_technique()
{
    static const TechniqueInfo info{
        .name = "crystal",
        .material = "crystal",
        .readParams = [](const ParamReader& reader) { read_crystal_params(reader); },
        .options = {&fresnel_option()},
        .benchGroups = {{"crystal", "crystals"}},
        .create = [](const TechniqueSetup& setup) -> std::unique_ptr<Technique> {
            return std::make_unique<CrystalPass>(setup);
        },
    };
    return info;
}

}  // namespace medusa
