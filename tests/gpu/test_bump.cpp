// Bump mapping on the GPU against the closed forms of docs/techniques.md section 2: a plane facing an
// orthographic camera, uv = xy / L with L = 1, each pixel's bumped world normal read back.
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <glm/gtc/constants.hpp>

#include "engine/frame_uniforms.h"
#include "engine/image_io.h"
#include "engine/procedural.h"
#include "engine/renderer.h"
#include "harness.h"
#include "passes/bump/bump_probe.h"
#include "passes/registry.h"
#include "passes/skin/skin_profile.h"

using namespace medusa;
using namespace medusa::test;

namespace {

constexpr BumpForm kForms[] = {BumpForm::ScreenSpace, BumpForm::SurfaceGradient, BumpForm::NormalMap};

const std::string& form_name(BumpForm form)
{
    return bump_form_name(form);
}

std::shared_ptr<ImageData> height_map(int width, int height, const std::function<float(float u, float v)>& h)
{
    auto image = std::make_shared<ImageData>();
    image->name = "test-height";
    image->width = width;
    image->height = height;
    image->channels = 1;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) image->pixels.push_back(h((x + 0.5f) / width, (y + 0.5f) / height));
    return image;
}

// A unit plane in z = 0 facing +z: u = x + 0.5 (or 0.5 - x when mirrored), v = 0.5 - y.
Scene plane_scene(std::vector<std::shared_ptr<ImageData>> heights, std::vector<float> bumpHeights,
                  bool mirrored = false)
{
    Scene scene;
    scene.file = "bump-test";
    scene.shots.push_back(Shot{});
    Object object;
    object.name = "plane";
    auto mesh = generate_mesh("plane", {{"facing", "z"}}, "bump-test");
    if (mirrored) {
        for (Vertex& v : mesh->vertices) v.uv.x = 1.0f - v.uv.x;
        compute_tangents(*mesh);
    }
    object.mesh = mesh;
    object.material.displacementTextures = std::move(heights);
    object.material.params["bumpHeight"] = bumpHeights;
    scene.objects.push_back(object);
    return scene;
}

// Renders the plane over the whole `size` x `size` target and returns the world normals.
ImageData probe(const Scene& scene, BumpForm form, uint32_t size)
{
    GpuScene gpuScene(gpu(), scene);
    FrameGraph graph(gpu());
    BumpProbePass pass(gpu(), graph, gpuScene, 0.0f);
    FrameUniforms u{};
    u.viewProj = glm::mat4(1.0f);
    u.viewProj[0][0] = 2.0f;   // x in [-0.5, 0.5] -> [-1, 1]
    u.viewProj[1][1] = -2.0f;  // y up -> Vulkan's y down
    u.viewProj[2][2] = 0.0f;
    u.viewProj[3][2] = 0.5f;
    u.cameraPosition = glm::vec4(0.0f, 0.0f, 5.0f, 1.0f);
    u.viewportWidth = u.viewportHeight = float(size);
    gpuScene.write_frame(u);
    return run_frame(graph, [&](FrameGraph& g) { return std::vector<ImageRef>{pass.add(g, form, size, size)}; })[0];
}

glm::vec3 normal_at(const ImageData& image, int x, int y)
{
    return glm::vec3(texel(image, x, y, 0), texel(image, x, y, 1), texel(image, x, y, 2));
}

double angle_degrees(glm::vec3 a, glm::vec3 b)
{
    const double c = glm::dot(glm::normalize(a), glm::normalize(b));
    return glm::degrees(std::acos(std::clamp(c, -1.0, 1.0)));
}

// Largest angle between the probe's normals and `expected` over pixels at least `border` from the edge.
double max_angle(const ImageData& image, glm::vec3 expected, int border)
{
    double worst = 0.0;
    for (int y = border; y < image.height - border; ++y)
        for (int x = border; x < image.width - border; ++x)
            worst = std::max(worst, angle_degrees(normal_at(image, x, y), expected));
    return worst;
}

}  // namespace

TEST_CASE("bump: a constant height gives exactly the unperturbed normal")
{
    const Scene scene = plane_scene({height_map(64, 64, [](float, float) { return 0.5f; })}, {0.3f});
    for (BumpForm form : kForms) {
        CAPTURE(form_name(form));
        const ImageData n = probe(scene, form, 32);
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 32; ++x) {
                CHECK(texel(n, x, y, 0) == 0.0f);
                CHECK(texel(n, x, y, 1) == 0.0f);
                CHECK(texel(n, x, y, 2) == doctest::Approx(1.0f).epsilon(1e-6));
            }
    }
    EXPECT_NO_VALIDATION();
}

TEST_CASE("bump: a linear ramp gives normalize(-s/L, 0, 1)")
{
    const float s = 0.3f;
    const Scene scene = plane_scene({height_map(256, 256, [](float u, float) { return u; })}, {s});
    const glm::vec3 expected = glm::normalize(glm::vec3(-s, 0.0f, 1.0f));
    for (BumpForm form : kForms) {
        CAPTURE(form_name(form));
        const double tolerance = 0.1;
        const double angle = max_angle(probe(scene, form, 64), expected, 4);
        MESSAGE(form_name(form), ": max angle ", angle, " degrees");
        CHECK(angle < tolerance);
    }
    EXPECT_NO_VALIDATION();
}

TEST_CASE("bump: two displacement maps add (ramps along u and v), summed into one map or not")
{
    const float s0 = 0.2f, s1 = 0.35f;
    // Maps of one size are summed into one height map (one set of taps); of two sizes they stay two.
    for (const auto& [secondSize, maps] : {std::pair{256, 1u}, std::pair{128, 2u}}) {
        CAPTURE(secondSize);
        const Scene scene = plane_scene({height_map(256, 256, [](float u, float) { return u; }),
                                         height_map(secondSize, secondSize, [](float, float v) { return v; })},
                                        {s0, s1});
        {
            GpuScene gpuScene(gpu(), scene);
            const BumpSets sets(gpu(), gpuScene, {&gpuScene.objects()[0]}, 0.0f);
            CHECK(sets.uniforms(gpuScene.objects()[0]).mapCount == maps);
        }
        // v runs down the screen (world -y), so the second ramp tilts the normal towards +y.
        const glm::vec3 expected = glm::normalize(glm::vec3(-s0, s1, 1.0f));
        for (BumpForm form : kForms) {
            CAPTURE(form_name(form));
            CHECK(max_angle(probe(scene, form, 64), expected, 4) < 0.1);
        }
    }
    EXPECT_NO_VALIDATION();
}

TEST_CASE("bump: a mirrored UV island is not inverted")
{
    const float s = 0.3f;
    const Scene scene = plane_scene({height_map(256, 256, [](float u, float) { return u; })}, {s}, true);
    // u = 0.5 - x: the height falls along +x, so the normal leans towards +x.
    const glm::vec3 expected = glm::normalize(glm::vec3(s, 0.0f, 1.0f));
    for (BumpForm form : kForms) {
        CAPTURE(form_name(form));
        const ImageData n = probe(scene, form, 64);
        CHECK(normal_at(n, 32, 32).z > 0.9f);
        CHECK(max_angle(n, expected, 4) < 0.1);
    }
    EXPECT_NO_VALIDATION();
}

TEST_CASE("bump: a sine height matches the three-tap closed form (box-filtered slope, half-pixel shift)")
{
    // h = 0.5 + 0.5 sin(2 pi f u) on a 128-texel map seen at one texel per pixel (LOD 0, taps on
    // texel centres): the taps see h itself, so the estimate must be
    // pi f cos(2 pi f (u + D/2)) sinc(pi f D) with D = 1/128. f = 4 (32 texels a period) because
    // lavapipe's anisotropic filter blurs by about 0.65 texel even at LOD 0 (12% at 8 texels a
    // period, 0.8% here); the half-pixel shift (10% of the peak) is what tells the forms apart.
    const int size = 128;
    const float f = 4.0f, D = 1.0f / size, pi = glm::pi<float>();
    const float s = 0.5f / (pi * f);  // peak world slope 0.5
    const Scene scene = plane_scene(
        {height_map(size, size, [&](float u, float) { return 0.5f + 0.5f * std::sin(2.0f * pi * f * u); })}, {s});
    const float sinc = std::sin(pi * f * D) / (pi * f * D);
    const float peak = s * pi * f;
    for (BumpForm form : {BumpForm::ScreenSpace, BumpForm::SurfaceGradient}) {
        CAPTURE(form_name(form));
        const ImageData n = probe(scene, form, size);
        float worst = 0.0f, worstNaive = 0.0f;
        for (int x = 0; x < size; ++x) {
            const float u = (x + 0.5f) * D;
            const glm::vec3 normal = normal_at(n, x, size / 2);
            const float slope = -normal.x / normal.z;  // world dh/dx
            const float expected = s * pi * f * std::cos(2.0f * pi * f * (u + 0.5f * D)) * sinc;
            const float naive = s * pi * f * std::cos(2.0f * pi * f * u);  // the exact derivative
            worst = std::max(worst, std::abs(slope - expected) / peak);
            worstNaive = std::max(worstNaive, std::abs(slope - naive) / peak);
        }
        MESSAGE(form_name(form), ": error vs closed form ", worst, ", vs exact derivative ", worstNaive);
        CHECK(worst < 0.02f);
        CHECK(worstNaive > 0.05f);  // the half-pixel shift is really there
    }
    EXPECT_NO_VALIDATION();
}

// The boa demo with each form through the whole renderer. The forms approximate one surface, so
// the frames must agree on average; MEDUSA_DOC_IMAGES=dir also writes them (docs/images) and
// prints the boa pass's median GPU time per form.
TEST_CASE("bump: the three forms shade the boa demo alike")
{
    const char* docDir = std::getenv("MEDUSA_DOC_IMAGES");
    const uint32_t width = docDir ? 640 : 160, height = docDir ? 360 : 90;
    const Scene scene =
        load_scene(std::string(MEDUSA_SOURCE_DIR) + "/scenes/boa-demo.json", scene_schema(technique_registry()));
    GpuScene gpuScene(gpu(), scene);
    FrameGraph graph(gpu());
    Renderer renderer(gpu(), graph, gpuScene, VK_FORMAT_R8G8B8A8_SRGB, technique_registry());
    const Camera camera = Camera::from_shot(scene.shots[find_shot(scene, "closeup")]);
    std::vector<glm::dvec3> means;
    for (BumpForm form : kForms) {
        OptionValues options(all_options(technique_registry()));
        options.set(bump_form_option(), form_name(form));
        std::vector<double> boaMs;
        ImageData image;
        for (int frame = 0; frame < (docDir ? 7 : 1); ++frame) {
            image = run_frame(graph, [&](FrameGraph& g) {
                ImageDesc desc;
                desc.format = VK_FORMAT_R8G8B8A8_SRGB;
                desc.width = width;
                desc.height = height;
                const ImageRef output = g.create("output", desc);
                renderer.build_frame(g, FrameRequest{camera, width, height, output, options, ""});
                return std::vector<ImageRef>{output};
            })[0];
            for (const PassTiming& t : graph.read_timings())
                if (t.name == "boa") boaMs.push_back(t.gpuMs);
        }
        glm::dvec3 mean(0.0);
        for (size_t i = 0; i < image.pixels.size(); i += 4)
            mean += glm::dvec3(image.pixels[i], image.pixels[i + 1], image.pixels[i + 2]);
        means.push_back(mean / double(image.pixels.size() / 4));
        if (docDir) {
            std::sort(boaMs.begin(), boaMs.end());
            MESSAGE(form_name(form), ": boa pass median ", boaMs[boaMs.size() / 2], " ms on ", gpu().device_name());
            for (float& p : image.pixels) p = p <= 0.0031308f ? 12.92f * p : 1.055f * std::pow(p, 1.0f / 2.4f) - 0.055f;
            write_image(std::string(docDir) + "/bump-" + form_name(form) + ".png", image);
        }
    }
    for (size_t f = 1; f < means.size(); ++f)
        for (int c = 0; c < 3; ++c) CHECK(means[f][c] == doctest::Approx(means[0][c]).epsilon(0.03));
    EXPECT_NO_VALIDATION();
}

namespace {

// Mean angle (degrees) between `bumped` and `plain` normals over the covered pixels of the
// central window (a quarter of the frame each way).
double mean_bump_angle(const ImageData& bumped, const ImageData& plain)
{
    double sum = 0.0;
    int count = 0;
    for (int y = bumped.height * 3 / 8; y < bumped.height * 5 / 8; ++y)
        for (int x = bumped.width * 3 / 8; x < bumped.width * 5 / 8; ++x) {
            if (texel(plain, x, y, 3) < 0.5f) continue;  // not covered
            sum += angle_degrees(normal_at(bumped, x, y), normal_at(plain, x, y));
            ++count;
        }
    return count ? sum / count : 0.0;
}

// The probe's normals of `scene` seen by `camera` (perspective, 96x96), with the skin's default
// bump height.
ImageData probe_view(const Scene& scene, BumpForm form, const Camera& camera)
{
    GpuScene gpuScene(gpu(), scene);
    FrameGraph graph(gpu());
    BumpProbePass pass(gpu(), graph, gpuScene, kSkinDefaultBumpHeight);
    gpuScene.write_frame(make_frame_uniforms(gpuScene, camera, 96, 96));
    return run_frame(graph, [&](FrameGraph& g) { return std::vector<ImageRef>{pass.add(g, form, 96, 96)}; })[0];
}

Camera look(glm::vec3 position, glm::vec3 target, float fov)
{
    Camera camera;
    camera.position = position;
    camera.target = target;
    camera.fovYDegrees = fov;
    return camera;
}

}  // namespace

TEST_CASE("bump: the three forms bump the bust's face, crown and shoulders alike")
{
    // The bust's UV chart stretches differently over its parts (|dP/dv| on the face is 0.59x the
    // mean over the mesh): a form that converts heights with one UV-to-world scale per object
    // bumps the face, crown and shoulders by different amounts from the local forms. The
    // screen-space form must match the surface gradient everywhere. The normal-map form (a slope
    // map, interpolated between texels) matches where a pixel covers a texel or more: on the face
    // and on the shoulder seen from further away (docs/bump.md says where it does not).
    const Scene bust =
        load_scene(std::string(MEDUSA_SOURCE_DIR) + "/scenes/skin-demo.json", scene_schema(technique_registry()));
    Scene smooth = bust;
    smooth.objects[0].material.displacementTextures.clear();
    const struct {
        const char* name;
        Camera camera;
        bool normalMapToo;
    } regions[] = {{"face", look({0.0f, 0.33f, 0.5f}, {0.0f, 0.33f, 0.0f}, 8.0f), true},
                   {"crown", look({0.0f, 0.95f, 0.08f}, {0.0f, 0.44f, 0.0f}, 8.0f), false},
                   {"shoulder", look({0.16f, 0.2f, 0.6f}, {0.16f, 0.1f, 0.0f}, 8.0f), false},
                   {"shoulder, wider view", look({0.16f, 0.2f, 0.6f}, {0.16f, 0.1f, 0.0f}, 24.0f), true}};
    for (const auto& region : regions) {
        CAPTURE(region.name);
        const ImageData plain = probe_view(smooth, BumpForm::ScreenSpace, region.camera);
        const double gradient = mean_bump_angle(probe_view(bust, BumpForm::SurfaceGradient, region.camera), plain);
        const double screen = mean_bump_angle(probe_view(bust, BumpForm::ScreenSpace, region.camera), plain);
        const double normalMap = mean_bump_angle(probe_view(bust, BumpForm::NormalMap, region.camera), plain);
        MESSAGE(std::string(region.name) << ": mean bump angle, surface gradient " << gradient << " deg, screen-space "
                                         << screen << " (x" << screen / gradient << "), normal map " << normalMap
                                         << " (x" << normalMap / gradient << ")");
        CHECK(gradient > 0.2);
        CHECK(screen == doctest::Approx(gradient).epsilon(0.05));
        if (region.normalMapToo) CHECK(normalMap == doctest::Approx(gradient).epsilon(0.05));
    }
    EXPECT_NO_VALIDATION();
}
