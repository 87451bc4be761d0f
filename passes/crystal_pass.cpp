#include "crystal_pass.h"

#include <algorithm>
#include <cmath>

namespace medusa {

namespace {

// Matches `Push` in glsl/crystal.frag.
struct CrystalPush {
    glm::vec4 sphere;      // xyz centre, w radius
    glm::vec4 absorption;  // rgb per unit, w ior
    glm::vec4 shape;       // x facet size, y segments, z exact Fresnel, w highlight exponent
};

class ParamReader {
public:
    ParamReader(const Object& object, const std::string& where) : object_(object), where_(where) {}

    [[noreturn]] void fail(const std::string& key, const std::string& what) const
    {
        throw InputError(where_ + ": object '" + object_.name + "': crystal material '" + key + "': " + what);
    }
    const nlohmann::json* find(const std::string& key) const
    {
        const auto& params = object_.material.params;
        auto it = params.find(key);
        return it == params.end() ? nullptr : &*it;
    }
    float number(const std::string& key, float fallback, double lo, double hi) const
    {
        const nlohmann::json* j = find(key);
        if (!j) return fallback;
        if (!j->is_number()) fail(key, "expected a number");
        const double v = j->get<double>();
        if (!std::isfinite(v) || v < lo || v > hi)
            fail(key, std::to_string(v) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
        return float(v);
    }
    glm::vec3 rgb(const std::string& key, glm::vec3 fallback, double lo, double hi) const
    {
        const nlohmann::json* j = find(key);
        if (!j) return fallback;
        if (!j->is_array() || j->size() != 3) fail(key, "expected [r, g, b]");
        glm::vec3 out;
        for (int c = 0; c < 3; ++c) {
            const nlohmann::json& e = (*j)[size_t(c)];
            if (!e.is_number()) fail(key, "expected [r, g, b] numbers");
            const double v = e.get<double>();
            if (!std::isfinite(v) || v < lo || v > hi)
                fail(key, "component " + std::to_string(v) + " is outside [" + std::to_string(lo) + ", " +
                              std::to_string(hi) + "]");
            out[c] = float(v);
        }
        return out;
    }

private:
    const Object& object_;
    const std::string& where_;
};

}  // namespace

CrystalParams crystal_params(const Object& object, const std::string& where)
{
    static const std::vector<std::string> known = {"ior",     "absorption", "attenuationColor", "attenuationDistance",
                                                   "bounces", "facetSize",  "sphereRadius",     "roughness"};
    const ParamReader r(object, where);
    for (const auto& [key, value] : object.material.params.items())
        if (std::find(known.begin(), known.end(), key) == known.end()) r.fail(key, "unknown key");

    CrystalParams p;
    p.ior = r.number("ior", p.ior, 1.0001, 4.0);
    p.facetSize = r.number("facetSize", p.facetSize, 0.0, 1000.0);
    p.roughness = r.number("roughness", p.roughness, 0.02, 1.0);
    if (r.find("sphereRadius")) p.sphereRadius = r.number("sphereRadius", 1.0f, 1e-6, 1e6);
    if (const nlohmann::json* b = r.find("bounces")) {
        if (!b->is_number_integer()) r.fail("bounces", "expected an integer");
        const auto n = b->get<long long>();
        if (n < 0 || n > CrystalParams::kMaxSegments)
            r.fail("bounces",
                   std::to_string(n) + " is outside [0, " + std::to_string(CrystalParams::kMaxSegments) + "]");
        p.segments = int(n);
    }
    const bool volume = r.find("attenuationColor") || r.find("attenuationDistance");
    if (r.find("absorption") && volume)
        r.fail("absorption", "give either 'absorption' or 'attenuationColor'/'attenuationDistance', not both");
    p.absorption = r.rgb("absorption", glm::vec3(0.0f), 0.0, 1e6);
    if (volume) {
        // KHR_materials_volume: colour c remains after distance d, so absorp = -ln(c) / d; the
        // distance defaults to infinity (no absorption).
        const glm::vec3 c = r.rgb("attenuationColor", glm::vec3(1.0f), 1e-6, 1.0);
        const nlohmann::json* d = r.find("attenuationDistance");
        const float distance = d ? r.number("attenuationDistance", 1.0f, 1e-6, 1e30) : INFINITY;
        p.absorption = -glm::log(c) / distance;
    }
    return p;
}

Sphere crystal_sphere(const GpuObject& object, const CrystalParams& params)
{
    Sphere s{object.bounds.center, 0.0f};
    if (params.sphereRadius) {
        s.radius = *params.sphereRadius;
        return s;
    }
    const glm::mat4& model = object.object->transform;
    for (const Vertex& v : object.object->mesh->vertices)
        s.radius = std::max(s.radius, glm::length(glm::vec3(model * glm::vec4(v.position, 1.0f)) - s.center));
    if (s.radius <= 0.0f) s.radius = object.bounds.radius;
    return s;
}

CrystalPass::CrystalPass(Context& context, FrameGraph& graph, const GpuScene& scene)
{
    const std::string where = scene.scene().file.empty() ? "scene" : scene.scene().file.string();
    for (const GpuObject* object : scene.objects_of(MaterialType::Crystal)) {
        const CrystalParams params = crystal_params(*object->object, where);
        items_.push_back({object, params, crystal_sphere(*object, params)});
    }
    if (items_.empty()) return;
    layout_ = create_pipeline_layout(context, {scene.frame_layout(), scene.material_layout()}, sizeof(CrystalPush));
    pipeline_ = create_graphics_pipeline(context, scene_pipeline_desc(graph, "crystal.frag", layout_));
}

void CrystalPass::add(FrameGraph& graph, const FrameView& frame)
{
    if (items_.empty()) return;
    add_scene_pass(graph, frame, "crystal").record([this, &frame](PassContext& ctx) {
        vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
        const VkDescriptorSet set = frame.scene.frame_set(ctx, frame.shadowMap);
        vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set, 0, nullptr);
        for (const Item& item : items_) {
            const float r4 = std::pow(item.params.roughness, 4.0f);
            const CrystalPush push{glm::vec4(item.sphere.center, item.sphere.radius),
                                   glm::vec4(item.params.absorption, item.params.ior),
                                   glm::vec4(item.params.facetSize, float(item.params.segments),
                                             frame.options.exactFresnel ? 1.0f : 0.0f, 2.0f / r4 - 2.0f)};
            vkCmdPushConstants(ctx.cmd, layout_, VK_SHADER_STAGE_ALL, 0, sizeof push, &push);
            frame.scene.draw(ctx.cmd, *item.object, layout_);
        }
    });
}

}  // namespace medusa
