// Skin (texture-space diffusion): the blur chain against the profile's variances, the seam mask,
// the stretch map of known mappings, the projected-sphere coverage, detail scales, energy, the
// reuse of one set of targets, and whole frames of the demo scenes (docs/techniques.md section 1).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "skin_frame.h"

#include "engine/msaa.h"
#include "engine/renderer.h"
#include "passes/base/forward.h"
#include "passes/base/shadow.h"
#include "passes/bump/bump.h"
#include "passes/registry.h"
#include "passes/skin/detail_scale.h"
#include "passes/skin/skin.h"
#include "passes/skin/skin_blur_pass.h"
#include "passes/skin/skin_profile.h"
#include "../head_asset.h"

using namespace medusa;
using namespace medusa::test;

namespace {

const char* kSky = R"("environment": {"type": "sky", "zenith": [0,0,0], "horizon": [0,0,0], "ground": [0,0,0],
                                      "sunIntensity": 0, "intensity": 0})";

std::string scene_json(const std::string& objects, const std::string& lights)
{
    return std::string(
               R"({"shots": [{"name": "a", "position": [0, 0, 5], "target": [0, 0, 0], "fov": 40}], "lights": [)") +
           lights + "], " + kSky + R"(, "objects": [)" + objects + "]}";
}

Scene parse(const std::string& json)
{
    return parse_test_scene(json, "test-skin.json");
}

// A rectangle of the bound colour attachment cleared inside the pass (no barrier: a draw-time op).
struct RectFill {
    glm::ivec4 rect;  // x, y, width, height
    glm::vec4 value;
};

void record_fills(PassContext& ctx, const std::vector<RectFill>& fills)
{
    for (const RectFill& fill : fills) {
        VkClearAttachment a{VK_IMAGE_ASPECT_COLOR_BIT, 0, {}};
        std::memcpy(a.clearValue.color.float32, &fill.value, sizeof fill.value);
        const VkClearRect r{{{fill.rect.x, fill.rect.y}, {uint32_t(fill.rect.z), uint32_t(fill.rect.w)}}, 0, 1};
        vkCmdClearAttachments(ctx.cmd, 1, &a, 1, &r);
    }
}

struct Spread {
    double x = 0.0, y = 0.0;
};
// Standard deviation (texels) of channel 0 along x and y, from the second moments of the marginals.
Spread spread(const ImageData& image, int texels)
{
    double sum = 0.0, mx = 0.0, my = 0.0;
    for (int y = 0; y < texels; ++y)
        for (int x = 0; x < texels; ++x) {
            const double v = texel(image, x, y, 0);
            sum += v;
            mx += v * x;
            my += v * y;
        }
    mx /= sum;
    my /= sum;
    double vx = 0.0, vy = 0.0;
    for (int y = 0; y < texels; ++y)
        for (int x = 0; x < texels; ++x) {
            const double v = texel(image, x, y, 0);
            vx += v * (x - mx) * (x - mx);
            vy += v * (y - my) * (y - my);
        }
    return {std::sqrt(vx / sum), std::sqrt(vy / sum)};
}

// Runs the blur chain on an injected irradiance with a uniform stretch (UV units per world unit
// along u and v; `stretchFills` overwrite parts of it) and mmPerUnit 1; returns the six blurs.
std::vector<ImageData> blur_chain(GpuScene& scene, uint32_t size, uint32_t texels, glm::vec2 stretch, KernelKind kind,
                                  const std::vector<RectFill>& inject, SurfaceStretch surfaceStretch = {},
                                  const std::vector<RectFill>& stretchFills = {})
{
    FrameGraph graph(gpu());
    SkinBlurPass blur(gpu(), graph, scene);
    return run_frame(graph, [&](FrameGraph& g) {
        ImageDesc d;
        d.width = d.height = size;
        const ImageRef irradiance = g.create("skin/irradiance/test", d);
        d.format = VK_FORMAT_R16G16_SFLOAT;
        const ImageRef stretchMap = g.create("skin/stretch/test", d);
        g.add_pass("inject").color(irradiance, LoadOp::Clear, glm::vec4(0.0f)).record(inject, record_fills);
        g.add_pass("stretch")
            .color(stretchMap, LoadOp::Clear, glm::vec4(stretch, 0.0f, 0.0f))
            .record(stretchFills, record_fills);
        const SkinBlurPass::Chain chain =
            blur.add(g, irradiance, stretchMap, "test", 1.0f, surfaceStretch, size, texels, kind);
        return std::vector<ImageRef>(chain.blurs.begin(), chain.blurs.end());
    });
}

const char* kPlaneSkin = R"({"name": "plane", "mesh": {"generator": "plane", "params": {"size": [2, 1], "facing": "z"}},
    "material": {"type": "skin", "mmPerUnit": 1})";

}  // namespace

TEST_CASE("skin: the blur chain reproduces the profile's variances (point spread, both kernels, two scales)")
{
    Scene s = parse(scene_json(std::string(kPlaneSkin) + "}", ""));
    GpuScene scene(gpu(), s);
    constexpr uint32_t kSize = 512;
    // Stretch 25/512 UV per mm (mmPerUnit 1) puts sigma_1 = 0.08 mm on exactly 2 texels at scale 1.
    const float stretch = 25.0f / 512.0f;
    for (KernelKind kind : {KernelKind::ExactGaussian, KernelKind::Reference7Tap})
        for (uint32_t texels : {kSize, kSize / 2}) {
            const int c = int(texels / 2);
            const auto blurs = blur_chain(scene, kSize, texels, glm::vec2(stretch), kind,
                                          {{{0, 0, int(texels), int(texels)}, glm::vec4(0, 0, 0, 1)},
                                           {{c, c, 1, 1}, glm::vec4(1000.0f, 1000.0f, 1000.0f, 1.0f)}});
            const double texelsPerMm = stretch * texels;
            for (int i = texels == kSize ? 0 : 1; i < 6; ++i) {
                const Spread got = spread(blurs[i], int(texels));
                const double want = std::sqrt(kSkinVariances[i]) * texelsPerMm;
                INFO("kernel " << int(kind) << " texels " << texels << " blur " << i + 1 << ": sigma x " << got.x
                               << " y " << got.y << " want " << want);
                CHECK(std::abs(got.x / want - 1.0) < 0.03);
                CHECK(std::abs(got.y / want - 1.0) < 0.03);
            }
        }
    EXPECT_NO_VALIDATION();
}

// Variance (texels^2) of channel 0 along x and y, from the second moments of the marginals.
glm::dvec2 variance(const ImageData& image, int texels)
{
    const Spread s = spread(image, texels);
    return glm::dvec2(s.x * s.x, s.y * s.y);
}

TEST_CASE("skin: each blur step adds the profile's variance at 0.1, 0.5 and 2 mm texels, along u and v")
{
    // A point of irradiance blurred on a patch whose texels are `texelMm` along u and twice that
    // along v at scale 1 (a 2:1 stretch), and 4 times larger at scale 0.25. Each step must add
    // v_i - v_(i-1) within 5% or 0.05 texel^2, whichever is larger (sub-texel steps included).
    Scene s = parse(scene_json(std::string(kPlaneSkin) + "}", ""));
    GpuScene scene(gpu(), s);
    constexpr uint32_t kSize = 512;
    for (float texelMm : {0.1f, 0.5f, 2.0f})
        for (uint32_t texels : {kSize, kSize / 4}) {
            const glm::vec2 stretch = glm::vec2(1.0f, 0.5f) / (texelMm * float(kSize));  // UV per mm
            const int c = int(texels / 2);
            const auto blurs = blur_chain(scene, kSize, texels, stretch, KernelKind::ExactGaussian,
                                          {{{0, 0, int(texels), int(texels)}, glm::vec4(0, 0, 0, 1)},
                                           {{c, c, 1, 1}, glm::vec4(1000.0f, 1000.0f, 1000.0f, 1.0f)}},
                                          {std::max(stretch.x, stretch.y), std::max(stretch.x, stretch.y)});
            const glm::dvec2 texelsPerMm = glm::dvec2(stretch) * double(texels);
            glm::dvec2 before(0.0);
            for (int i = 0; i < 6; ++i) {
                const glm::dvec2 now = variance(blurs[i], int(texels));
                const glm::dvec2 added = now - before;
                const glm::dvec2 want = double(skin_step_variance(i)) * texelsPerMm * texelsPerMm;
                INFO("texel " << texelMm << " mm, texels " << texels << ", blur " << i + 1 << ": added " << added.x
                              << " / " << added.y << " texel^2, profile " << want.x << " / " << want.y);
                CHECK(std::abs(added.x - want.x) <= std::max(0.05 * want.x, 0.05));
                CHECK(std::abs(added.y - want.y) <= std::max(0.05 * want.y, 0.05));
                before = now;
            }
        }
    EXPECT_NO_VALIDATION();
}

TEST_CASE("skin: the blur that skips the outer taps of narrow texels gives the same blurs")
{
    // Texels 0.5 mm along u and 1 mm along v on the left half, 4 times smaller on the right: every
    // step has narrow and wide texels, side by side. A typical stretch of 1e-6 picks the skipping
    // form for every step, 0 the plain form (a densest stretch of 0: both run blur 1).
    Scene s = parse(scene_json(std::string(kPlaneSkin) + "}", ""));
    GpuScene scene(gpu(), s);
    constexpr uint32_t kSize = 128;
    const glm::vec2 coarse = glm::vec2(1.0f, 0.5f) / (0.5f * float(kSize)), fine = 4.0f * coarse;
    std::vector<RectFill> inject{{{0, 0, int(kSize), int(kSize)}, glm::vec4(0, 0, 0, 1)}};
    for (int i = 0; i < 40; ++i)  // points of irradiance scattered over both halves
        inject.push_back({{(i * 37) % int(kSize), (i * 61) % int(kSize), 1, 1}, glm::vec4(100.0f, 50.0f, 25.0f, 1.0f)});
    const std::vector<RectFill> halves{{{int(kSize) / 2, 0, int(kSize) / 2, int(kSize)}, glm::vec4(fine, 0, 0)}};
    const auto plain = blur_chain(scene, kSize, kSize, coarse, KernelKind::ExactGaussian, inject, {}, halves);
    const auto skipping =
        blur_chain(scene, kSize, kSize, coarse, KernelKind::ExactGaussian, inject, {0.0f, 1e-6f}, halves);
    for (int i = 0; i < 6; ++i) {
        float worst = 0.0f, largest = 0.0f;
        for (size_t k = 0; k < plain[i].pixels.size(); ++k) {
            worst = std::max(worst, std::abs(plain[i].pixels[k] - skipping[i].pixels[k]));
            largest = std::max(largest, std::abs(plain[i].pixels[k]));
        }
        INFO("blur " << i + 1 << ": largest difference " << worst << " of values up to " << largest);
        CHECK(largest > 0.0f);
        CHECK(worst <= 1e-6f * largest);
    }
    EXPECT_NO_VALIDATION();
}

TEST_CASE("skin: a uniform irradiance stays uniform inside a chart; without the mask the edge darkens")
{
    Scene s = parse(scene_json(std::string(kPlaneSkin) + "}", ""));
    GpuScene scene(gpu(), s);
    constexpr uint32_t kSize = 256;
    // The chart: covered, irradiance 1.
    const auto blurs = blur_chain(scene, kSize, kSize, glm::vec2(10.0f / 256.0f), KernelKind::ExactGaussian,
                                  {{{0, 32, 128, 192}, glm::vec4(1.0f)}});
    double worstMasked = 0.0, edgePlain = 1.0;
    for (int y = 32; y < 224; ++y)
        for (int x = 0; x < 128; ++x) {
            const float a = texel(blurs[5], x, y, 3), r = texel(blurs[5], x, y, 0);
            worstMasked = std::max(worstMasked, std::abs(r / a - 1.0));
            if (x == 127 && y == 128) edgePlain = r;
        }
    CHECK(worstMasked < 0.01);
    CHECK(edgePlain < 0.8);  // blurring the empty texels as black would darken the seam
    EXPECT_NO_VALIDATION();
}

TEST_CASE("skin: the stretch map of a 2:1 plane and of a sphere")
{
    constexpr uint32_t kSize = 128;
    const std::string light = R"({"type": "directional", "direction": [0, 0, -1], "intensity": 1, "shadow": true})";
    {
        SkinFrame f(parse(scene_json(std::string(kPlaneSkin) + "}", light)), kSize);
        const auto images = f.render(Camera{}, 32, 32, 1.0f, {"skin/stretch/plane"});
        for (int y = 8; y < 120; y += 7)
            for (int x = 8; x < 120; x += 7) {
                CHECK(texel(images[2], x, y, 0) == doctest::Approx(0.5).epsilon(0.01));  // 1 / 2 world units
                CHECK(texel(images[2], x, y, 1) == doctest::Approx(1.0).epsilon(0.01));
            }
    }
    {
        SkinFrame f(parse(scene_json(R"({"name": "ball", "mesh": {"generator": "sphere",
            "params": {"radius": 1, "segments": 128, "rings": 128}}, "material": {"type": "skin", "mmPerUnit": 1}})",
                                     light)),
                    kSize);
        // 128 x 128 quads on 128^2 texels: triangles of half a texel, rebuilt per texel from their ids.
        const auto images =
            f.render(Camera{}, 32, 32, 1.0f, {"skin/stretch/ball", "skin/irradiance/ball", "skin/triangles/ball"});
        for (int y = 40; y < 88; y += 5)
            for (int x = 4; x < 124; x += 9) {
                const double v = (y + 0.5) / kSize;
                CHECK(texel(images[2], x, y, 0) ==
                      doctest::Approx(1.0 / (2.0 * M_PI * std::sin(M_PI * v))).epsilon(0.03));
                CHECK(texel(images[2], x, y, 1) == doctest::Approx(1.0 / M_PI).epsilon(0.03));
            }
        // No holes inside the chart, and the lighting covers exactly the texels that have a triangle.
        int holes = 0, mismatched = 0;
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                const bool covered = texel(images[4], int(x), int(y), 0) != 0.0f;
                const bool inside = x >= 6 && x < kSize - 6 && y >= 6 && y < kSize - 6;
                if (inside && !covered) ++holes;
                if (covered != (texel(images[3], int(x), int(y), 3) == 1.0f)) ++mismatched;
            }
        CHECK(holes == 0);
        CHECK(mismatched == 0);
    }
    EXPECT_NO_VALIDATION();
}

TEST_CASE("skin: a sphere's projected radius on screen matches the closed form within a pixel")
{
    Scene s =
        parse(scene_json(R"({"name": "ball", "mesh": {"generator": "sphere", "params": {"radius": 1, "segments": 256,
        "rings": 128}}, "material": {"type": "standard"}})",
                         ""));
    SkinFrame f(std::move(s), 64);
    for (float distance : {4.0f, 7.0f}) {
        Camera camera;
        camera.position = glm::vec3(0.0f, 0.0f, distance);
        const auto images = f.render(camera, 256, 256, 1.0f);
        double covered = 0.0;
        for (float d : images[1].pixels) covered += d < 1.0f ? 1.0 : 0.0;
        const double measured = std::sqrt(covered / M_PI);
        const double expected = projected_sphere_radius_px(1.0f, distance, glm::radians(camera.fovYDegrees), 256);
        INFO("distance " << distance << ": measured " << measured << " px, formula " << expected << " px");
        CHECK(std::abs(measured - expected) < 1.0);
    }
    EXPECT_NO_VALIDATION();
}

TEST_CASE("skin: a white non-absorbing skin under a uniform light returns no more light than it receives")
{
    // A plane facing +Z lit at normal incidence with irradiance 1; the exitance is the integral
    // of the rendered radiance over view directions (it is isotropic in azimuth).
    Scene s =
        parse(scene_json(R"({"name": "plane", "mesh": {"generator": "plane", "params": {"size": [8, 8], "facing": "z"}},
        "material": {"type": "skin", "baseColor": [1, 1, 1], "mmPerUnit": 100, "rhoS": 0.18, "roughness": 0.3}})",
                         R"({"type": "directional", "direction": [0, 0, -1], "intensity": 1, "shadow": true})"));
    SkinFrame f(std::move(s), 64);
    constexpr int kAngles = 12;
    double exitance = 0.0, normalRadiance = 0.0;
    for (int k = 0; k < kAngles; ++k) {
        const double theta = (k + 0.5) * 0.5 * M_PI / kAngles;
        Camera camera;
        camera.position = glm::vec3(float(std::sin(theta)), 0.0f, float(std::cos(theta))) * 3.0f;
        const auto images = f.render(camera, 16, 16, 1.0f);
        const double L = texel(images[0], 8, 8, 0);
        if (k == 0) normalRadiance = L;
        exitance += 2.0 * M_PI * L * std::cos(theta) * std::sin(theta) * (0.5 * M_PI / kAngles);
    }
    INFO("exitance " << exitance << " for irradiance 1; radiance at normal view " << normalRadiance);
    CHECK(exitance <= 1.0 + 0.01);
    CHECK(exitance > 0.85);  // what is lost is the light the specular lobe sends back inside
    EXPECT_NO_VALIDATION();
}

TEST_CASE("skin: two skin surfaces use the same texture-space bytes as one")
{
    const std::string light = R"({"type": "directional", "direction": [0, -1, -1], "intensity": 1, "shadow": true})";
    auto ball = [](const char* name, float x) {
        return std::string(R"({"name": ")") + name + R"(", "mesh": {"generator": "sphere", "params": {"radius": 0.5}},
            "transform": {"translation": [)" +
               std::to_string(x) + R"(, 0, 0]}, "material": {"type": "skin"}})";
    };
    SkinFrame one(parse(scene_json(ball("a", 0.0f), light)), 128);
    one.render(Camera{}, 32, 32, 1.0f);
    const VkDeviceSize bytesOne = one.skin().texture_space_bytes(*one.graph);
    SkinFrame two(parse(scene_json(ball("a", -1.0f) + "," + ball("b", 1.0f), light)), 128);
    two.render(Camera{}, 32, 32, 1.0f);
    const VkDeviceSize bytesTwo = two.skin().texture_space_bytes(*two.graph);
    CHECK(bytesOne > 0);
    CHECK(bytesTwo == bytesOne);
    // Every pool image holding surface a's targets also holds surface b's.
    size_t shared = 0;
    for (const auto& names : two.graph->aliasing_report()) {
        bool a = false, b = false;
        for (const std::string& n : names) {
            a |= n.rfind("skin/", 0) == 0 && n.size() > 2 && n.substr(n.size() - 2) == "/a";
            b |= n.rfind("skin/", 0) == 0 && n.size() > 2 && n.substr(n.size() - 2) == "/b";
        }
        CHECK(a == b);
        shared += a && b ? 1 : 0;
    }
    CHECK(shared >= 7);  // the irradiance, the temp, blurs 2-6 (blur 1 is the irradiance here)
    // Outside the shared targets, each surface keeps its own facial maps (D32 and R16F), triangle
    // ids (R32_UINT) and geometry (RGBA32F position, RGBA16F normals and albedo, RG16F stretch),
    // 128^2 each.
    CHECK(one.skin().kept_bytes() >= 128 * 128 * (4 + 2 + 4 + 16 + 8 + 8 + 4));
    CHECK(two.skin().kept_bytes() == 2 * one.skin().kept_bytes());
    EXPECT_NO_VALIDATION();
}

namespace {

// The top-left `texels` x `texels` of a texture-space target: what a frame at that many used texels
// writes (the rest keeps what an earlier frame left there).
std::vector<float> used_texels(const ImageData& image, int texels)
{
    std::vector<float> out;
    for (int y = 0; y < texels; ++y) {
        const auto row = image.pixels.begin() + size_t(y) * image.width * image.channels;
        out.insert(out.end(), row, row + size_t(texels) * image.channels);
    }
    return out;
}

}  // namespace

TEST_CASE("skin: the facial maps and the surface geometry are drawn again only when the pose or the used texels change")
{
    // The bust turning (its transform changes with time, and with it its bounds and the light's
    // frustum fitted to them) and smiling then frowning (its morph
    // weights change; their magnitude does not, so neither do its bounds nor the light's frustum
    // fitted to them): each frame must equal a fresh renderer's frame of the same time and scale.
    // The geometry pass (surface points, normals, albedo, stretch) has the same key, and the
    // surface's pipeline besides (its bump form: the next test).
    const std::string light =
        R"({"type": "directional", "direction": [0.5, -0.7, -0.5], "intensity": 3, "shadow": true})";
    const std::string turning = R"({"name": "a", "mesh": {"generator": "bust"}, "material": {"type": "skin"},
        "animation": {"rotation": {"keys": [[0, [0, 0, 0]], [2, [0, 60, 0]]]}}})";
    const std::string smiling = R"({"name": "a", "mesh": {"generator": "bust"}, "material": {"type": "skin"},
        "animation": {"weights": {"keys": [[0, {"smile": 0.8}], [1, {"smile": -0.8}]]}}})";
    Camera camera;
    camera.position = glm::vec3(0.0f, 0.25f, 1.6f);
    camera.target = glm::vec3(0.0f, 0.23f, 0.0f);
    for (const std::string& object : {turning, smiling}) {
        const std::string scene = scene_json(object, light);
        SkinFrame frame(parse(scene), 128);
        // Both passes of the frame, or neither.
        auto facial_passes = [&] {
            const long facial = frame.passes_named("skin-shadow/a");
            CHECK(frame.passes_named("skin-geometry/a") == facial);
            return facial;
        };
        auto fresh_hdr = [&](double time, float scale) {
            SkinFrame fresh(parse(scene), 128);
            fresh.time = time;
            return fresh.render(camera, 64, 64, scale)[0].pixels;
        };
        INFO(object);
        const auto first = frame.render(camera, 64, 64, 1.0f);
        CHECK(facial_passes() == 1);
        CHECK(frame.render(camera, 64, 64, 1.0f)[0].pixels == first[0].pixels);
        CHECK(facial_passes() == 0);
        frame.time = 1.0;
        const auto later = frame.render(camera, 64, 64, 1.0f);
        CHECK(facial_passes() == 1);
        CHECK(later[0].pixels != first[0].pixels);
        CHECK(later[0].pixels == fresh_hdr(1.0, 1.0f));
        const auto smaller = frame.render(camera, 64, 64, 0.5f);
        CHECK(facial_passes() == 1);
        CHECK(smaller[0].pixels == fresh_hdr(1.0, 0.5f));
    }
    EXPECT_NO_VALIDATION();
}

TEST_CASE(
    "skin: the surface geometry is drawn again when the bump form or the seam copies change, the facial maps are not")
{
    const std::string scene =
        scene_json(R"({"name": "a", "mesh": {"generator": "bust"}, "material": {"type": "skin",
        "displacement": [{"generator": "pores", "params": {"size": 256, "density": 32}}]}})",
                   R"({"type": "directional", "direction": [0.5, -0.7, -0.5], "intensity": 3, "shadow": true})");
    Camera camera;
    camera.position = glm::vec3(0.0f, 0.25f, 1.6f);
    camera.target = glm::vec3(0.0f, 0.23f, 0.0f);
    const std::vector<std::string> irradiance = {"skin/irradiance/a"};
    auto settings = [](const char* form, const char* gutter = "on") {
        return OptionSettings{
            {&detail_scale_option(), "1"}, {&bump_form_option(), form}, {&seam_gutter_option(), gutter}};
    };
    auto fresh_irradiance = [&](const OptionSettings& options) {
        SkinFrame fresh(parse(scene), 128);
        return fresh.render(camera, 64, 64, options, irradiance)[2].pixels;
    };
    SkinFrame frame(parse(scene), 128);
    const auto screen = frame.render(camera, 64, 64, settings("screen-space"), irradiance);
    const auto normalMap = frame.render(camera, 64, 64, settings("normal-map"), irradiance);
    CHECK(frame.passes_named("skin-geometry/a") == 1);
    CHECK(frame.passes_named("skin-shadow/a") == 0);
    CHECK(normalMap[2].pixels != screen[2].pixels);
    CHECK(normalMap[2].pixels == fresh_irradiance(settings("normal-map")));
    // Without the seam copies the triangle ids change, and with them the geometry.
    const auto uncopied = frame.render(camera, 64, 64, settings("normal-map", "off"), irradiance);
    CHECK(frame.passes_named("skin-triangles/a") == 1);
    CHECK(frame.passes_named("skin-geometry/a") == 1);
    CHECK(frame.passes_named("skin-shadow/a") == 0);
    CHECK(uncopied[2].pixels == fresh_irradiance(settings("normal-map", "off")));
    EXPECT_NO_VALIDATION();
}

TEST_CASE("skin: the triangle ids are drawn again only when the used texels change")
{
    const std::string scene = scene_json(
        R"({"name": "a", "mesh": {"generator": "sphere", "params": {"radius": 0.5}}, "material": {"type": "skin"}})",
        R"({"type": "directional", "direction": [0, -1, -1], "intensity": 1, "shadow": true})");
    SkinFrame frame(parse(scene), 128);
    auto triangle_passes = [&] { return frame.passes_named("skin-triangles/a"); };
    const std::vector<std::string> irradiance = {"skin/irradiance/a"};
    const auto full = frame.render(Camera{}, 32, 32, 1.0f, irradiance);
    CHECK(triangle_passes() == 1);
    const auto again = frame.render(Camera{}, 32, 32, 1.0f, irradiance);
    CHECK(triangle_passes() == 0);
    CHECK(again[2].pixels == full[2].pixels);
    // Kept from the frame before, the ids and facial maps are still among the images the demo's
    // viewer lists.
    const std::vector<std::string> listed = frame.graph->written_image_names();
    for (const char* name : {"skin/triangles/a", "skin/shadow/a", "skin/entry/a"})
        CHECK(std::find(listed.begin(), listed.end(), name) != listed.end());
    const auto half = frame.render(Camera{}, 32, 32, 0.5f, irradiance);
    CHECK(triangle_passes() == 1);
    SkinFrame fresh(parse(scene), 128);
    const auto halfFresh = fresh.render(Camera{}, 32, 32, 0.5f, irradiance);
    CHECK(used_texels(half[2], 64) == used_texels(halfFresh[2], 64));
    const auto back = frame.render(Camera{}, 32, 32, 1.0f, irradiance);
    CHECK(triangle_passes() == 1);
    CHECK(back[2].pixels == full[2].pixels);
    EXPECT_NO_VALIDATION();
}

namespace {

// Mean of the covered (depth < 1) pixels' colour, and how many there are.
glm::dvec3 covered_mean(const std::vector<ImageData>& images, size_t& count)
{
    glm::dvec3 sum(0.0);
    count = 0;
    for (size_t i = 0; i < images[1].pixels.size(); ++i)
        if (images[1].pixels[i] < 1.0f) {
            sum += glm::dvec3(images[0].pixels[i * 4], images[0].pixels[i * 4 + 1], images[0].pixels[i * 4 + 2]);
            ++count;
        }
    return count ? sum / double(count) : sum;
}

// Checks that at least 1/`fraction` of a 96x64 frame is covered and that it is red-dominated
// (r > 0.02, r > g); returns the covered mean.
glm::dvec3 check_skin_coloured(const std::vector<ImageData>& images, int fraction)
{
    size_t count = 0;
    const glm::dvec3 mean = covered_mean(images, count);
    INFO("covered " << count << " px, mean " << mean.r << " " << mean.g << " " << mean.b);
    CHECK(count > size_t(96 * 64 / fraction));
    CHECK(mean.r > 0.02);
    CHECK(mean.r > mean.g);
    return mean;
}

Camera shot_camera(const Scene& scene, const std::string& name)
{
    return Camera::from_shot(scene.shots[find_shot(scene, name)]);
}

}  // namespace

TEST_CASE("skin: the skin demo bust renders skin-coloured, and scales 0.5 and 1 agree where it is small")
{
    SkinFrame f(load_scene(std::filesystem::path(MEDUSA_SOURCE_DIR) / "scenes/skin-demo.json",
                           scene_schema(technique_registry())),
                256);
    const glm::dvec3 mean = check_skin_coloured(f.render(shot_camera(f.scene, "closeup"), 96, 64, 1.0f), 4);
    CHECK(mean.g > mean.b);

    const Camera far = shot_camera(f.scene, "far");
    const auto full = f.render(far, 160, 90, 1.0f);
    const auto half = f.render(far, 160, 90, 0.5f);
    double diff = 0.0, total = 0.0;
    for (size_t i = 0; i < full[1].pixels.size(); ++i)
        if (full[1].pixels[i] < 1.0f)
            for (int c = 0; c < 3; ++c) {
                diff += std::abs(full[0].pixels[i * 4 + c] - half[0].pixels[i * 4 + c]);
                total += full[0].pixels[i * 4 + c];
            }
    MESSAGE("mean relative difference between scales 1 and 0.5: " << diff / total);
    CHECK(total > 0.0);
    CHECK(diff / total < 0.03);
    EXPECT_NO_VALIDATION();
}

TEST_CASE("skin: the Lee Perry-Smith head renders skin-coloured")
{
    if (lee_perry_smith_glb().empty()) {
        MESSAGE(lee_perry_smith_absent());
        return;
    }
    SkinFrame f(load_scene(std::filesystem::path(MEDUSA_SOURCE_DIR) / "scenes/lee-perry-smith.json",
                           scene_schema(technique_registry())),
                256);
    const glm::dvec3 mean = check_skin_coloured(f.render(shot_camera(f.scene, "front"), 96, 64, 1.0f), 8);
    CHECK(mean.r > mean.b);  // the blue fill light and sky tint the shadows: red dominates, not g > b
    EXPECT_NO_VALIDATION();
}

namespace {

// Radiance of the row through the middle of an HDR frame, channel `c`.
std::vector<float> middle_row(const ImageData& hdr, int c)
{
    std::vector<float> row;
    for (int x = 0; x < hdr.width; ++x) row.push_back(texel(hdr, x, hdr.height / 2, c));
    return row;
}

std::string translucent_ball(float radius, float mmPerUnit, float translucency)
{
    return R"({"name": "ball", "mesh": {"generator": "sphere", "params": {"radius": )" + std::to_string(radius) +
           R"(, "segments": 128, "rings": 64}}, "material": {"type": "skin", "baseColor": [1, 1, 1], "rhoS": 0,
           "mmPerUnit": )" +
           std::to_string(mmPerUnit) + R"(, "translucency": )" + std::to_string(translucency) + "}}";
}

}  // namespace

TEST_CASE("skin: translucency adds no light along the terminator of a head-sized sphere")
{
    // A 100 mm sphere lit from +x, seen from +z: the terminator is the middle column. A chord
    // through it 3 degrees past the terminator is already 10 mm long, which lets through 1e-4 of
    // the light (docs/techniques.md section 1): what translucency adds on the shadowed half must
    // be a small fraction of the lit side's radiance.
    const std::string light = R"({"type": "directional", "direction": [-1, 0, 0], "intensity": 1, "shadow": true})";
    Camera camera;
    camera.position = glm::vec3(0.0f, 0.0f, 0.5f);
    std::vector<float> with, without;
    for (float translucency : {1.0f, 0.0f}) {
        SkinFrame f(parse(scene_json(translucent_ball(0.1f, 1000.0f, translucency), light)), 512);
        (translucency > 0.0f ? with : without) = middle_row(f.render(camera, 128, 128, 1.0f)[0], 0);
    }
    const float lit = *std::max_element(without.begin(), without.end());
    float added = 0.0f;
    for (int x = 0; x < 64; ++x) added = std::max(added, with[size_t(x)] - without[size_t(x)]);  // the shadowed half
    MESSAGE("largest light translucency adds on the shadowed half: " << added << " against " << lit << " lit");
    CHECK(lit > 0.1f);
    CHECK(added < 0.01f * lit);  // 0 here; 2.1% when N.L was taken at the exit point
    EXPECT_NO_VALIDATION();
}

TEST_CASE("skin: a millimetre-thin ball lit from behind lets red light through")
{
    // Radius 1 mm (mmPerUnit 1), lit from behind: the side the camera sees is in shadow, 2 mm of
    // skin at most from the lit side. exp(-d^2 / 2v) keeps the wide, red Gaussians.
    const std::string light = R"({"type": "directional", "direction": [0, 0, 1], "intensity": 1, "shadow": true})";
    Camera camera;
    camera.position = glm::vec3(0.0f, 0.0f, 6.0f);
    camera.fovYDegrees = 25.0f;
    glm::vec3 centre[2];
    for (float translucency : {1.0f, 0.0f}) {
        SkinFrame f(parse(scene_json(translucent_ball(1.0f, 1.0f, translucency), light)), 256);
        const ImageData hdr = f.render(camera, 64, 64, 1.0f)[0];
        centre[translucency > 0.0f ? 0 : 1] =
            glm::vec3(texel(hdr, 32, 32, 0), texel(hdr, 32, 32, 1), texel(hdr, 32, 32, 2));
    }
    MESSAGE("centre radiance with translucency (" << centre[0].r << ", " << centre[0].g << ", " << centre[0].b
                                                  << "), without (" << centre[1].r << ", " << centre[1].g << ", "
                                                  << centre[1].b << ")");
    CHECK(centre[0].r > centre[1].r + 0.01f);
    CHECK(centre[0].r > 2.0f * centre[0].g);
    EXPECT_NO_VALIDATION();
}

namespace {

// The luminance of the HDR frame over a window at the centre of the closeup shot (the face),
// rendered with the whole renderer.
double face_luminance(const Scene& scene)
{
    GpuScene gpuScene(gpu(), scene);
    FrameGraph graph(gpu());
    Renderer renderer(gpu(), graph, gpuScene, VK_FORMAT_R8G8B8A8_SRGB, technique_registry());
    const Camera camera = Camera::from_shot(scene.shots[find_shot(scene, "closeup")]);
    const ImageData hdr = run_frame(graph, [&](FrameGraph& g) {
        ImageDesc desc;
        desc.format = VK_FORMAT_R8G8B8A8_SRGB;
        desc.width = 160;
        desc.height = 90;
        FrameRequest request{camera, 160, 90, g.create("output", desc), OptionValues(all_options(technique_registry())),
                             ""};
        renderer.build_frame(g, request);
        return std::vector<ImageRef>{g.find("hdr")};
    })[0];
    double sum = 0.0;
    int count = 0;
    for (int y = 40; y < 50; ++y)
        for (int x = 70; x < 90; ++x, ++count)
            sum += 0.2126 * texel(hdr, x, y, 0) + 0.7152 * texel(hdr, x, y, 1) + 0.0722 * texel(hdr, x, y, 2);
    return sum / count;
}

}  // namespace

TEST_CASE("skin: the default scene lights the face 4:1, key to fill and ambient")
{
    const Scene scene =
        load_scene(std::filesystem::path(MEDUSA_SOURCE_DIR) / "scenes/medusa.json", scene_schema(technique_registry()));
    Scene keyOnly = scene, noKey = scene;
    keyOnly.environment.intensity = 0.0f;
    keyOnly.environment.sunIntensity = 0.0f;
    keyOnly.lights.resize(1);
    REQUIRE(noKey.lights[0].castsShadow);
    noKey.lights[0].intensity = 0.0f;
    const double key = face_luminance(keyOnly), rest = face_luminance(noKey), all = face_luminance(scene);
    MESSAGE("face luminance: key " << key << ", fill and ambient " << rest << " (" << key / rest << ":1), all " << all);
    CHECK(key >= 4.0 * rest);
    EXPECT_NO_VALIDATION();
}

namespace {

// The default scene's bust alone, lit by the key light only, with a white untextured, unbumped skin
// and no specular: what is left across a shadow edge is the diffusion profile (and the shadow
// map's own filter).
Scene default_bust_key_only()
{
    Scene scene =
        load_scene(std::filesystem::path(MEDUSA_SOURCE_DIR) / "scenes/medusa.json", scene_schema(technique_registry()));
    std::erase_if(scene.objects, [](const Object& o) { return o.name != "bust"; });
    REQUIRE(scene.objects.size() == 1);
    Material& material = scene.objects[0].material;
    material.baseColorTexture = nullptr;
    material.displacementTextures.clear();
    material.params["rhoS"] = 0.0;
    scene.lights.resize(1);
    scene.environment.intensity = 0.0f;
    return scene;
}

glm::vec3 unproject(const Camera& camera, int w, int h, double x, double y, float depth)
{
    const glm::mat4 inverse = glm::inverse(camera.projection(float(w) / float(h)) * camera.view());
    const glm::vec4 p =
        inverse * glm::vec4(2.0f * float(x + 0.5) / w - 1.0f, 2.0f * float(y + 0.5) / h - 1.0f, depth, 1.0f);
    return glm::vec3(p) / p.w;
}

// Where, in pixels along the row from x0, channel c first crosses `fraction` of the way from its
// value at x0 to its value at x1; linear between pixels.
double crossing(const ImageData& image, int y, int x0, int x1, int c, double fraction)
{
    const double from = texel(image, x0, y, c), to = texel(image, x1, y, c);
    const double level = from + fraction * (to - from);
    for (int x = x0; x < x1; ++x) {
        const double a = texel(image, x, y, c), b = texel(image, x + 1, y, c);
        if ((a - level) * (b - level) <= 0.0 && a != b) return x + (a - level) / (a - b);
    }
    return x1;
}

// 10%-90% width (mm) of channel c's profile across a straight shadow edge whose own penumbra is a
// Gaussian of variance edgeVariance: sum_i w_i Phi(x / sqrt(v_i + edgeVariance)).
double profile_edge_width(int c, double edgeVariance)
{
    auto edge = [&](double x) {
        double sum = 0.0;
        for (int i = 0; i < SKIN_GAUSSIANS; ++i)
            sum += kSkinWeights[i][c] * 0.5 * std::erfc(-x / std::sqrt(2.0 * (kSkinVariances[i] + edgeVariance)));
        return sum / (kSkinWeights[0][c] + kSkinWeights[1][c] + kSkinWeights[2][c] + kSkinWeights[3][c] +
                      kSkinWeights[4][c] + kSkinWeights[5][c]);
    };
    auto solve = [&](double level) {
        double lo = -50.0, hi = 50.0;
        for (int k = 0; k < 60; ++k) (edge(0.5 * (lo + hi)) < level ? lo : hi) = 0.5 * (lo + hi);
        return lo;
    };
    return solve(0.9) - solve(0.1);
}

// Penumbra widths (mm on the surface, across the edge) of the shadow the chin casts on the neck in
// the closeup: the frame divided by the same frame without the shadow (which leaves the shadow
// term, diffused), then along rows of pixels the 10% and 90% crossings of each channel, measured
// perpendicular to the edge (its direction from the green 50% crossings of neighbouring rows).
// Returns the median over the rows, per channel.
glm::dvec3 neck_penumbra_widths(int w, int h)
{
    const Scene scene = default_bust_key_only();
    Scene unshadowed = scene;
    unshadowed.lights[0].castsShadow = false;
    const Camera camera = Camera::from_shot(scene.shots[find_shot(scene, "closeup")]);
    const std::vector<ImageData> frame = SkinFrame(scene, 1024).render(camera, w, h, 1.0f);
    const ImageData open = SkinFrame(unshadowed, 1024).render(camera, w, h, 1.0f)[0];
    const ImageData& depth = frame[1];
    ImageData ratio = frame[0];
    for (size_t i = 0; i < ratio.pixels.size(); ++i)
        ratio.pixels[i] = open.pixels[i] > 1e-4f ? ratio.pixels[i] / open.pixels[i] : 0.0f;
    auto world = [&](int y, double x) {
        const int xi = int(x);
        const glm::vec3 a = unproject(camera, w, h, xi, y, texel(depth, xi, y, 0));
        const glm::vec3 b = unproject(camera, w, h, xi + 1, y, texel(depth, xi + 1, y, 0));
        return glm::mix(a, b, float(x - xi));
    };
    // The edge crosses the neck from the jaw (upper left) to the collar; rows in the lower part of
    // the frame, each scanned from just inside the neck's left silhouette.
    const int halfWindow = w / 32;
    std::vector<std::array<glm::vec3, 7>> rows;  // green 50% crossing, then 10% and 90% per channel
    for (int y = h * 5 / 6; y < h * 99 / 100; y += h / 108) {
        int x0 = w * 3 / 8;
        while (x0 < w / 2 && texel(depth, x0, y, 0) >= 1.0f) ++x0;
        x0 += w / 240;
        int x = x0;
        while (x < w * 3 / 4 && texel(ratio, x, y, 1) >= 0.5f) ++x;
        REQUIRE(x < w * 3 / 4);
        x0 = std::max(x0, x - halfWindow);
        const int x1 = x + halfWindow;
        std::array<glm::vec3, 7> p;
        p[0] = world(y, crossing(ratio, y, x0, x1, 1, 0.5));
        for (int c = 0; c < 3; ++c) {
            p[1 + 2 * c] = world(y, crossing(ratio, y, x0, x1, c, 0.1));
            p[2 + 2 * c] = world(y, crossing(ratio, y, x0, x1, c, 0.9));
        }
        rows.push_back(p);
    }
    std::array<std::vector<double>, 3> widths;
    for (size_t i = 1; i + 1 < rows.size(); ++i) {
        const glm::vec3 along = glm::normalize(rows[i + 1][0] - rows[i - 1][0]);
        for (int c = 0; c < 3; ++c) {
            const glm::vec3 v = rows[i][2 + 2 * c] - rows[i][1 + 2 * c];
            widths[c].push_back(glm::length(v - glm::dot(v, along) * along) * 1000.0);
        }
    }
    glm::dvec3 median;
    for (int c = 0; c < 3; ++c) {
        std::sort(widths[c].begin(), widths[c].end());
        median[c] = widths[c][widths[c].size() / 2];
    }
    return median;
}

}  // namespace

// Blue's profile is nearly a delta (10%-90% 0.32 mm), so its width is the shadow's own penumbra;
// red and green must widen it as their profiles say.
TEST_CASE("skin: across the default scene's neck shadow red spreads 2.5 mm, green and blue 1 mm, as the profile says")
{
    const glm::dvec3 width = neck_penumbra_widths(1920, 1080);
    double lo = 0.0, hi = 4.0;  // the shadow penumbra's variance (mm^2) that gives blue's width
    for (int k = 0; k < 40; ++k) (profile_edge_width(2, 0.5 * (lo + hi)) < width.b ? lo : hi) = 0.5 * (lo + hi);
    const double redExpected = profile_edge_width(0, lo), greenExpected = profile_edge_width(1, lo);
    MESSAGE("neck penumbra 10%-90%: red " << width.r << " mm (profile " << redExpected << "), green " << width.g
                                          << " mm (profile " << greenExpected << "), blue " << width.b
                                          << " mm (shadow penumbra sigma " << std::sqrt(lo) << " mm)");
    CHECK(width.r > 2.0 * width.g);
    CHECK(width.r == doctest::Approx(redExpected).epsilon(0.15));
    CHECK(width.g == doctest::Approx(greenExpected).epsilon(0.15));
    EXPECT_NO_VALIDATION();
}

TEST_CASE("skin: each surface gets the skinDetailScale of its own projected sphere; an explicit value sets all")
{
    const Scene scene =
        load_scene(std::filesystem::path(MEDUSA_SOURCE_DIR) / "scenes/medusa.json", scene_schema(technique_registry()));
    GpuScene gpuScene(gpu(), scene);
    FrameGraph graph(gpu());
    Renderer renderer(gpu(), graph, gpuScene, VK_FORMAT_R8G8B8A8_SRGB, technique_registry());
    const auto& skin = dynamic_cast<const SkinTechnique&>(*renderer.technique("skin"));
    const Camera camera = Camera::from_shot(scene.shots[find_shot(scene, "wide")]);
    auto declare = [&](const std::string& scale) {  // declared only: the choice is made there
        graph.begin_frame();
        OptionValues options(all_options(technique_registry()));
        options.set(detail_scale_option(), scale);
        ImageDesc desc;
        desc.format = VK_FORMAT_R8G8B8A8_SRGB;
        desc.width = 1280;
        desc.height = 720;
        renderer.build_frame(graph, FrameRequest{camera, 1280, 720, graph.create("output", desc), options, ""});
    };
    auto light_pass_texels = [&](const std::string& surface) {
        for (const PassDecl& pass : graph.passes())
            if (pass.name == "skin-light/" + surface) return pass.area.width;
        return 0u;
    };

    declare("auto");
    for (const GpuObject* object : gpuScene.objects_of("skin")) {
        const std::string& name = object->object->name;
        const float radiusPx =
            projected_sphere_radius_px(object->bounds.radius, glm::distance(camera.position, object->bounds.center),
                                       glm::radians(camera.fovYDegrees), 720);
        const float expected = detail_scale_for_radius(radiusPx);
        MESSAGE(name << ": " << 2.0f * radiusPx << " px across, skinDetailScale " << skin.last_detail_scale(name));
        CHECK(skin.last_detail_scale(name) == doctest::Approx(expected));
        CHECK(light_pass_texels(name) == detail_texels(expected, kSkinTextureSize));
    }
    CHECK(skin.last_detail_scale("skin-orb") < 0.5f * skin.last_detail_scale("bust"));

    declare("0.5");
    CHECK(skin.last_detail_scale("bust") == 0.5f);
    CHECK(skin.last_detail_scale("skin-orb") == 0.5f);
    CHECK(light_pass_texels("skin-orb") == 512u);
}
