// Crystals against the closed forms of docs/techniques.md section 4: the white furnace of a smooth
// sphere, the absorbing sphere, total internal reflection at the exit, and exact Fresnel against
// Schlick. The crystal pass renders alone into cleared targets with a uniform white cube map; the
// boundary terms are evaluated by glsl/crystal/crystal.glsl itself through a compute probe.
#include <cmath>

#include "harness.h"

#include "engine/procedural.h"
#include "engine/params.h"
#include "passes/crystal/crystal.h"

using namespace medusa;
using namespace medusa::test;

namespace {

constexpr uint32_t kSize = 128;
constexpr double kDeg = M_PI / 180.0;
constexpr double kHalfTolerance = 1e-3;  // RGBA16F rounding near 1 (ulp 9.8e-4 above 1) and float error

double f0_of(double n)
{
    return std::pow((1.0 - n) / (1.0 + n), 2.0);
}

double schlick(double cosOutside, double n)
{
    const double f0 = f0_of(n);
    return f0 + (1.0 - f0) * std::pow(1.0 - cosOutside, 5.0);
}

double exact_fresnel(double cosOutside, double n)
{
    const double cosInside = std::sqrt(1.0 - (1.0 - cosOutside * cosOutside) / (n * n));
    const double rs = (cosOutside - n * cosInside) / (cosOutside + n * cosInside);
    const double rp = (n * cosOutside - cosInside) / (n * cosOutside + cosInside);
    return 0.5 * (rs * rs + rp * rp);
}

double reflectance(double theta, double n, bool exact)
{
    return exact ? exact_fresnel(std::cos(theta), n) : schlick(std::cos(theta), n);
}

std::shared_ptr<ImageData> white_face()
{
    auto face = std::make_shared<ImageData>();
    face->name = "white";
    face->width = face->height = 4;
    face->pixels.assign(4 * 4 * 4, 1.0f);
    return face;
}

// A unit sphere crystal at the origin in a uniform white environment, no lights.
Scene sphere_scene(const nlohmann::json& params)
{
    Scene scene;
    scene.shots.push_back(Shot{});
    scene.environment.kind = EnvironmentKind::CubeFaces;
    for (auto& face : scene.environment.faces) face = white_face();
    scene.environment.intensity = 1.0f;
    Object crystal;
    crystal.name = "test-crystal";
    static const auto mesh = generate_mesh("sphere", {{"radius", 1.0}, {"segments", 256}, {"rings", 128}}, "test");
    crystal.mesh = mesh;
    crystal.material.type = "crystal";
    crystal.material.params = params;
    scene.objects.push_back(crystal);
    return scene;
}

Camera test_camera()
{
    Camera camera;
    camera.position = glm::vec3(0.0f, 0.0f, 3.0f);
    camera.fovYDegrees = 42.0f;
    return camera;
}

ImageDesc target_desc(VkFormat format, uint32_t size)
{
    ImageDesc desc;
    desc.format = format;
    desc.width = desc.height = size;
    return desc;
}

// Cleared targets and the crystal pass alone, one frame per entry of `exactFresnel` from one
// pass object: the Fresnel form is a per-frame switch.
std::vector<ImageData> render_hdr(const Scene& scene, const std::vector<bool>& exactFresnel)
{
    GpuScene gpuScene(gpu(), scene);
    FrameGraph graph(gpu());
    const std::unique_ptr<Technique> pass =
        crystal_technique().create(TechniqueSetup{gpu(), graph, gpuScene, VK_FORMAT_R8G8B8A8_SRGB});
    const Camera camera = test_camera();
    FrameUniforms u{};
    u.view = camera.view();
    u.proj = camera.projection(1.0f);
    u.viewProj = u.proj * u.view;
    u.invViewProj = glm::inverse(u.viewProj);
    u.cameraPosition = camera.position;
    u.viewportWidth = u.viewportHeight = float(kSize);
    u.environmentIntensity = 1.0f;
    u.environmentMips = float(gpuScene.environment().desc().mipLevels);
    gpuScene.write_frame(u);  // no lights, no shadow

    std::vector<ImageData> frames;
    for (bool exact : exactFresnel) {
        frames.push_back(run_frame(graph, [&](FrameGraph& g) {
            FrameView frame;
            frame.scene = &gpuScene;
            frame.camera = camera;
            frame.width = frame.height = kSize;
            frame.hdr = g.create("hdr", target_desc(kHdrFormat, kSize));
            frame.depth = g.create("depth", target_desc(kDepthFormat, kSize));
            frame.shadowMap = g.create("shadow-map", target_desc(kDepthFormat, 16));
            frame.options = OptionValues({&fresnel_option()});
            frame.options.set(fresnel_option(), exact ? "exact" : "schlick");
            g.add_pass("clear").color(frame.hdr, LoadOp::Clear).depth(frame.depth, LoadOp::Clear, 1.0f);
            g.add_pass("clear-shadow").depth(frame.shadowMap, LoadOp::Clear, 1.0f);
            pass->declare(g, frame);
            return std::vector<ImageRef>{frame.hdr};
        })[0]);
    }
    return frames;
}

// Angle of incidence on the unit sphere of the ray through pixel (x, y)'s centre; < 0 on a miss.
double incidence(int x, int y)
{
    const Camera camera = test_camera();
    const double t = std::tan(camera.fovYDegrees * 0.5 * kDeg);
    const double u = ((x + 0.5) / kSize * 2.0 - 1.0) * t, v = ((y + 0.5) / kSize * 2.0 - 1.0) * t;
    const glm::dvec3 d = glm::normalize(glm::dvec3(u, v, -1.0));
    const glm::dvec3 o(camera.position);
    const double b = glm::dot(o, d), c = glm::dot(o, o) - 1.0;
    if (b * b - c < 0.0) return -1.0;
    const glm::dvec3 p = o + (-b - std::sqrt(b * b - c)) * d;
    return std::acos(std::clamp(-glm::dot(d, p), -1.0, 1.0));
}

// Energy returned by a non-absorbing smooth sphere hit at theta after N segments.
double furnace(double theta, double n, int segments, bool exact)
{
    const double R = reflectance(theta, n, exact);
    return 1.0 - (1.0 - R) * std::pow(R, segments);
}

// R + (1 - R)^2 tau sum_{k<N} (R tau)^k for a sphere of radius 1 hit at theta.
double absorbing(double theta, double n, double a, int segments)
{
    const double R = schlick(std::cos(theta), n);
    const double cosInside = std::sqrt(1.0 - std::pow(std::sin(theta) / n, 2.0));
    const double tau = std::exp(-a * 2.0 * cosInside);
    double sum = 0.0;
    for (int k = 0; k < segments; ++k) sum += std::pow(R * tau, k);
    return R + (1.0 - R) * (1.0 - R) * tau * sum;
}

struct ProbeDispatch {
    VkPipeline pipeline;
    VkPipelineLayout layout;
    VkDescriptorSetLayout setLayout;
    ImageRef image;
    uint32_t width;
    glsl::CrystalProbePush push;
};

void record_probe(PassContext& ctx, const ProbeDispatch& probe)
{
    const VkDescriptorSet set = ctx.allocate_set(probe.setLayout);
    DescriptorWriter(set)
        .storage_image(CRYSTAL_PROBE_BINDING_RESULT, ctx.view(probe.image))
        .update(ctx.context.device());
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, probe.pipeline);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, probe.layout, 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(ctx.cmd, probe.layout, VK_SHADER_STAGE_ALL, 0, sizeof probe.push, &probe.push);
    vkCmdDispatch(ctx.cmd, (probe.width + 63) / 64, 2, 1);
}

// Runs glsl/crystal/crystal_probe.comp: `width` angles from 0 to 90 degrees, row 0 Schlick, row 1
// exact.
ImageData probe(float ior, int segments, uint32_t width = 901)
{
    Context& context = gpu();
    DescriptorSetLayoutHandle setLayout =
        create_set_layout(context, {storage_image_binding(CRYSTAL_PROBE_BINDING_RESULT)});
    PipelineLayoutHandle layout = create_pipeline_layout(context, {setLayout}, sizeof(glsl::CrystalProbePush));
    PipelineHandle pipeline = create_compute_pipeline(context, "crystal/crystal_probe.comp", layout);
    FrameGraph graph(context);
    return run_frame(graph, [&](FrameGraph& g) {
        ImageDesc desc;
        desc.format = VK_FORMAT_R32G32B32A32_SFLOAT;
        desc.width = width;
        desc.height = 2;
        const ImageRef image = g.create("probe", desc);
        // A clear first, so that the texels the dispatch leaves alone are defined too.
        g.add_pass("crystal-probe-clear").color(image, LoadOp::Clear);
        ProbeDispatch dispatch{pipeline, layout, setLayout, image, width, {}};
        dispatch.push.ior = ior;
        dispatch.push.segments = uint32_t(segments);
        g.add_pass("crystal-probe").storage_write(image).record(dispatch, record_probe);
        return std::vector<ImageRef>{image};
    })[0];
}

double probe_angle(const ImageData& image, int x)
{
    return 90.0 * x / (image.width - 1);
}

// Every crystal pixel of a white-furnace render matches 1 - (1 - R) R^N at its angle.
void check_furnace(const ImageData& hdr, int segments, bool exact)
{
    const double n = 1.5;
    int checked = 0, failed = 0;
    double worst = 0.0;
    for (int y = 0; y < int(kSize); ++y)
        for (int x = 0; x < int(kSize); ++x) {
            const double theta = incidence(x, y);
            if (theta < 0.0 || theta > 80.0 * kDeg) continue;
            // The tessellated sphere's normals and positions are within a fraction of a degree.
            const double lo = furnace(std::max(0.0, theta - 0.3 * kDeg), n, segments, exact);
            const double hi = furnace(theta + 0.3 * kDeg, n, segments, exact);
            const double expected = furnace(theta, n, segments, exact);
            const double tolerance = std::abs(hi - lo) * 0.5 + kHalfTolerance;
            for (int c = 0; c < 3; ++c) {
                const double error = std::abs(texel(hdr, x, y, c) - expected);
                worst = std::max(worst, error - tolerance);
                if (error > tolerance) ++failed;
            }
            ++checked;
        }
    INFO("segments " << segments << (exact ? " exact" : " Schlick") << ", worst excess " << worst);
    CHECK(checked > 8000);  // the disc covers most of the 128x128 frame
    CHECK(failed == 0);
}

}  // namespace

TEST_CASE("crystal: a smooth non-absorbing sphere in a white furnace returns 1 - (1 - R) R^N")
{
    for (int segments : {1, 2, 6}) {
        const auto frames =
            render_hdr(sphere_scene({{"ior", 1.5}, {"bounces", segments}, {"facetSize", 0}}), {false, true});
        check_furnace(frames[0], segments, false);
        check_furnace(frames[1], segments, true);
    }
    EXPECT_NO_VALIDATION();
}

TEST_CASE("crystal: the absorbing sphere follows R + (1 - R)^2 tau sum (R tau)^k at the centre")
{
    // Per channel a = 0.5 (the docs/techniques.md case, limit 0.3841), 1.0 and 0.25 per unit.
    const glm::dvec3 a(0.5, 1.0, 0.25);
    const int cx = kSize / 2, cy = kSize / 2;
    const double theta = incidence(cx, cy);
    CHECK(absorbing(0.0, 1.5, 0.5, 100) == doctest::Approx(0.3841).epsilon(1e-4));
    for (int segments : {1, 2, 6}) {
        const ImageData hdr = render_hdr(
            sphere_scene({{"ior", 1.5}, {"bounces", segments}, {"absorption", {a.r, a.g, a.b}}}), {false})[0];
        for (int c = 0; c < 3; ++c) {
            INFO("segments " << segments << " channel " << c);
            CHECK(std::abs(texel(hdr, cx, cy, c) - absorbing(theta, 1.5, a[c], segments)) < kHalfTolerance);
        }
    }
    // glTF's KHR_materials_volume form of a = 0.5: colour e^-1 left after 2 units.
    const double c = std::exp(-1.0);
    const ImageData hdr = render_hdr(
        sphere_scene({{"bounces", 6}, {"attenuationColor", {c, c, c}}, {"attenuationDistance", 2.0}}), {false})[0];
    CHECK(std::abs(texel(hdr, cx, cy, 0) - 0.3841) < kHalfTolerance);
    EXPECT_NO_VALIDATION();
}

TEST_CASE("crystal: beyond the critical angle the exit transmits nothing and all continues inside")
{
    const float n = 2.42f;  // diamond: critical angle 24.41 degrees
    const double critical = std::asin(1.0 / n) / kDeg;
    const ImageData p = probe(n, 1);
    int tir = 0;
    for (int row = 0; row < 2; ++row)
        for (int x = 0; x < p.width; ++x) {
            const double angle = probe_angle(p, x);
            const float transmitted = texel(p, x, row, 1), continuing = texel(p, x, row, 2);
            INFO("row " << row << " inside angle " << angle);
            if (angle > critical + 0.05) {
                CHECK(transmitted == 0.0f);
                CHECK(continuing == 1.0f);
                ++tir;
            } else if (angle < critical - 0.05) {
                CHECK(transmitted > 0.0f);
                CHECK(transmitted + continuing == doctest::Approx(1.0).epsilon(1e-6));
            }
        }
    CHECK(tir > 1000);
    // 23.9 degrees inside (78.6 outside): exact 0.3996, Schlick with the outside angle 0.449; with
    // the inside cosine Schlick would give 0.172.
    const int x239 = 239;
    REQUIRE(probe_angle(p, x239) == doctest::Approx(23.9));
    const double outside = std::asin(n * std::sin(23.9 * kDeg));
    CHECK(texel(p, x239, 1, 2) == doctest::Approx(exact_fresnel(std::cos(outside), n)).epsilon(1e-4));
    CHECK(texel(p, x239, 1, 2) == doctest::Approx(0.3996).epsilon(1e-3));
    CHECK(texel(p, x239, 0, 2) == doctest::Approx(schlick(std::cos(outside), n)).epsilon(1e-4));
    EXPECT_NO_VALIDATION();
}

TEST_CASE("crystal: exact minus Schlick entering from air reaches the docs/techniques.md maxima")
{
    struct Case {
        float n;
        double maxDifference, atDegrees;
    };
    // Near grazing Schlick is above exact; docs/techniques.md gives the size of the difference.
    for (const Case& k : {Case{1.5f, 0.036, 85.0}, Case{2.42f, 0.076, 84.5}, Case{1.33f, 0.060, 83.8}}) {
        const ImageData p = probe(k.n, 1);
        double worst = 0.0, at = 0.0;
        for (int x = 0; x < p.width; ++x) {
            const double angle = probe_angle(p, x);
            const double schlickF = texel(p, x, 0, 0), exactF = texel(p, x, 1, 0);
            if (angle < 89.9) {
                INFO("n " << k.n << " angle " << angle);
                CHECK(schlickF == doctest::Approx(schlick(std::cos(angle * kDeg), k.n)).epsilon(1e-4));
                CHECK(exactF == doctest::Approx(exact_fresnel(std::cos(angle * kDeg), k.n)).epsilon(1e-4));
            }
            if (std::abs(exactF - schlickF) > std::abs(worst)) {
                worst = exactF - schlickF;
                at = angle;
            }
        }
        INFO("n " << k.n << ": exact - Schlick " << worst << " at " << at << " degrees");
        CHECK(worst < 0.0);
        CHECK(std::abs(worst) == doctest::Approx(k.maxDifference).epsilon(0.02));
        CHECK(std::abs(at - k.atDegrees) < 0.5);
    }
    EXPECT_NO_VALIDATION();
}

TEST_CASE("crystal: the traced loop keeps 1 - (1 - R) R^N of a white furnace at every angle")
{
    for (int segments : {1, 6}) {
        const ImageData p = probe(1.5f, segments, 91);
        for (int row = 0; row < 2; ++row)
            for (int x = 0; x <= 85; ++x) {
                const double angle = probe_angle(p, x);
                INFO("segments " << segments << " row " << row << " angle " << angle);
                CHECK(texel(p, x, row, 3) ==
                      doctest::Approx(furnace(angle * kDeg, 1.5, segments, row == 1)).epsilon(1e-5));
            }
    }
    EXPECT_NO_VALIDATION();
}

TEST_CASE("crystal: bad material parameters name the object and the key")
{
    const std::vector<std::pair<nlohmann::json, std::string>> bad = {
        {{{"ior", 0.5}}, "ior"},
        {{{"ior", "glass"}}, "ior"},
        {{{"bounces", 7}}, "bounces"},
        {{{"bounces", 2.5}}, "bounces"},
        {{{"absorption", {-1.0, 0.0, 0.0}}}, "absorption"},
        {{{"absorption", {1.0, 0.0}}}, "absorption"},
        {{{"facetSize", -2.0}}, "facetSize"},
        {{{"sphereRadius", 0.0}}, "sphereRadius"},
        {{{"attenuationColor", {0.0, 0.5, 0.5}}}, "attenuationColor"},
        {{{"attenuationDistance", -1.0}}, "attenuationDistance"},
        {{{"absorption", {1.0, 1.0, 1.0}}, {"attenuationColor", {0.5, 0.5, 0.5}}}, "absorption"},
        {{{"iorr", 1.5}}, "iorr"},
    };
    for (const auto& [params, key] : bad) {
        const Scene scene = sphere_scene(params);
        INFO(params.dump());
        std::string message;
        try {
            read_crystal_params(ParamReader("scene", scene.objects[0]));
        } catch (const InputError& e) {
            message = e.what();
        }
        CHECK(message.find("'test-crystal'") != std::string::npos);
        CHECK(message.find("material." + key + ":") != std::string::npos);
    }
    // The pass validates every crystal when it is created.
    const Scene scene = sphere_scene({{"ior", -1.0}});
    GpuScene gpuScene(gpu(), scene);
    FrameGraph graph(gpu());
    CHECK_THROWS_AS(crystal_technique().create(TechniqueSetup{gpu(), graph, gpuScene, VK_FORMAT_R8G8B8A8_SRGB}),
                    InputError);

    const double c = std::exp(-1.0);
    const Scene volume = sphere_scene({{"attenuationColor", {c, 1.0, c * c}}, {"attenuationDistance", 2.0}});
    const CrystalParams p = read_crystal_params(ParamReader("s", volume.objects[0]));
    CHECK(p.absorption.r == doctest::Approx(0.5));
    CHECK(p.absorption.g == doctest::Approx(0.0));
    CHECK(p.absorption.b == doctest::Approx(1.0));
    EXPECT_NO_VALIDATION();
}

namespace {

// An exact trace of a faceted (convex, closed) crystal in a uniform white environment with the
// shader's light transport (docs/crystal.md): exact Fresnel at the entry, then up to `segments`
// internal segments against the mesh's own faces instead of a sphere, absorbed on the way; at
// each exit the transmitted part leaves (white), the rest reflects on; what is still inside at the
// end is dropped.
struct Facet {
    glm::dvec3 a, b, c, n;  // n outward
};

std::vector<Facet> facets_of(const MeshData& mesh)
{
    std::vector<Facet> out;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const glm::dvec3 a(mesh.vertices[mesh.indices[t]].position), b(mesh.vertices[mesh.indices[t + 1]].position),
            c(mesh.vertices[mesh.indices[t + 2]].position);
        out.push_back({a, b, c, glm::normalize(glm::cross(b - a, c - a))});
    }
    return out;
}

// Nearest hit of the ray with a facet the ray meets from the side `entering` says; t < 0: none.
double hit(const std::vector<Facet>& facets, glm::dvec3 o, glm::dvec3 d, bool entering, const Facet*& which)
{
    double best = -1.0;
    for (const Facet& f : facets) {
        const double dn = glm::dot(d, f.n);
        if (entering ? dn >= 0.0 : dn <= 0.0) continue;
        const glm::dvec3 e1 = f.b - f.a, e2 = f.c - f.a, p = glm::cross(d, e2);
        const double det = glm::dot(e1, p);
        if (std::abs(det) < 1e-14) continue;
        const glm::dvec3 s = o - f.a;
        const double u = glm::dot(s, p) / det;
        const glm::dvec3 q = glm::cross(s, e1);
        const double v = glm::dot(d, q) / det, t = glm::dot(e2, q) / det;
        if (u < -1e-9 || v < -1e-9 || u + v > 1.0 + 1e-9 || t <= 1e-9) continue;
        if (best < 0.0 || t < best) best = t, which = &f;
    }
    return best;
}

glm::dvec3 trace_facets(const std::vector<Facet>& facets, glm::dvec3 o, glm::dvec3 d, double n, glm::dvec3 a,
                        int segments, bool& covered)
{
    const Facet* f = nullptr;
    const double t0 = hit(facets, o, d, true, f);
    covered = t0 > 0.0;
    if (!covered) return glm::dvec3(0.0);
    const double cosV = -glm::dot(d, f->n);
    const glm::dvec3 inside = glm::refract(d, f->n, 1.0 / n);
    const double cosInside = -glm::dot(inside, f->n);
    double rs = (cosV - n * cosInside) / (cosV + n * cosInside), rp = (n * cosV - cosInside) / (n * cosV + cosInside);
    const double F0 = 0.5 * (rs * rs + rp * rp);
    glm::dvec3 result(F0), throughput(1.0 - F0), p = o + t0 * d, dir = inside;
    for (int k = 0; k < segments; ++k) {
        const double t = hit(facets, p, dir, false, f);
        if (t < 0.0) break;
        p += t * dir;
        throughput *= glm::exp(-t * a);
        const double c = glm::dot(dir, f->n);
        const double sinOut2 = n * n * (1.0 - c * c);
        double reflected = 1.0;
        if (sinOut2 < 1.0) {
            const double cosOut = std::sqrt(1.0 - sinOut2);
            rs = (cosOut - n * c) / (cosOut + n * c), rp = (n * cosOut - c) / (n * cosOut + c);
            reflected = 0.5 * (rs * rs + rp * rp);
        }
        result += throughput * (1.0 - reflected);
        throughput *= reflected;
        dir = glm::reflect(dir, f->n);
    }
    return result;
}

}  // namespace

TEST_CASE("crystal: the fitted sphere against an exact trace of the faceted crystal")
{
    // The default crystal (8 facets, a prism with a pyramid at each end, twice as tall as wide),
    // absorbing, exact Fresnel, 6 segments, white environment: the rendered mean colour over its
    // pixels with each sphere fit against a CPU trace of the faceted mesh itself.
    const glm::dvec3 absorption(0.4, 1.0, 2.5);
    const double ior = 1.5;
    Scene scene =
        sphere_scene({{"ior", ior}, {"absorption", {absorption.r, absorption.g, absorption.b}}, {"bounces", 6}});
    scene.objects[0].mesh = generate_mesh("crystal", {{"radius", 0.5}}, "test");
    const std::vector<Facet> facets = facets_of(*scene.objects[0].mesh);
    const Camera camera = test_camera();
    const double t = std::tan(camera.fovYDegrees * 0.5 * kDeg);
    glm::dvec3 exact(0.0);
    int covered = 0;
    std::vector<bool> mask(size_t(kSize) * kSize, false);
    for (int y = 0; y < int(kSize); ++y)
        for (int x = 0; x < int(kSize); ++x) {
            const glm::dvec3 d = glm::normalize(
                glm::dvec3(((x + 0.5) / kSize * 2.0 - 1.0) * t, -((y + 0.5) / kSize * 2.0 - 1.0) * t, -1.0));
            bool hitIt = false;
            const glm::dvec3 c = trace_facets(facets, glm::dvec3(camera.position), d, ior, absorption, 6, hitIt);
            if (!hitIt) continue;
            exact += c;
            ++covered;
            mask[size_t(y) * kSize + x] = true;
        }
    exact /= double(covered);
    GpuScene probe(gpu(), scene);
    double error[3] = {0, 0, 0};
    const CrystalFit fits[] = {CrystalFit::FarthestVertex, CrystalFit::EqualVolume, CrystalFit::EqualMeanChord};
    for (int k = 0; k < 3; ++k) {
        const float radius = crystal_sphere(probe.objects()[0], CrystalParams{}, fits[k]).radius;
        Scene fitted = scene;
        fitted.objects[0].material.params["sphereRadius"] = radius;
        const ImageData hdr = render_hdr(fitted, {true})[0];
        glm::dvec3 mean(0.0);
        int agreeing = 0;
        for (int i = 0; i < int(kSize * kSize); ++i) {
            if (!mask[size_t(i)]) continue;
            agreeing += hdr.pixels[size_t(i) * 4 + 3] > 0.5f ? 1 : 0;
            mean += glm::dvec3(hdr.pixels[size_t(i) * 4], hdr.pixels[size_t(i) * 4 + 1], hdr.pixels[size_t(i) * 4 + 2]);
        }
        mean /= double(covered);
        error[k] = glm::length(mean - exact) / glm::length(exact);
        MESSAGE("fit " << k << ": radius " << radius << ", mean colour (" << mean.r << ", " << mean.g << ", " << mean.b
                       << ") against the exact trace (" << exact.r << ", " << exact.g << ", " << exact.b
                       << "): relative error " << error[k] << " (" << agreeing << " of " << covered
                       << " traced pixels covered)");
        CHECK(agreeing > covered * 99 / 100);
    }
    // The bounding sphere is 13% off (darker and more saturated: longer chords); the spheres of
    // equal volume and equal mean chord are further off still (docs/crystal.md).
    CHECK(error[int(kCrystalFit)] <= std::min(error[1], error[2]));
    CHECK(error[int(kCrystalFit)] < 0.15);
    EXPECT_NO_VALIDATION();
}
