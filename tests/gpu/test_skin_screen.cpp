// The screen method of the skin (docs/skin.md, "Screen-space diffusion"): its kernel's variance
// measured on screen in millimetres, and follow-surface at a silhouette. Its sphere against the
// CPU reference is in test_skin_reference.cpp.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "skin_frame.h"

#include "passes/skin/skin_screen_kernel.h"

using namespace medusa;
using namespace medusa::test;

namespace {

// The hdr target and the depth with `method` and the default taps.
std::vector<ImageData> render_method(SkinFrame& frame, uint32_t width, uint32_t height, const std::string& method)
{
    return frame.render(Camera::from_shot(frame.scene.shots[0]), width, height, {{&skin_method_option(), method}});
}

SkinFrame scene_frame(const std::string& json)
{
    return SkinFrame(parse_test_scene(json, "test-skin-screen.json"));
}

const char* kBlackSky = R"("environment": {"type": "sky", "zenith": [0,0,0], "horizon": [0,0,0], "ground": [0,0,0],
                                           "sunIntensity": 0, "intensity": 0})";

// ---- The kernel's variance on screen ------------------------------------------------------------

constexpr uint32_t kPlaneFrame = 2048;
constexpr double kPlaneMm = 40.0;  // the plane's side; mmPerUnit 1000
constexpr double kFovDegrees = 40.0;
// The camera's distance at which the plane fills 90% of the frame's height.
const double kPlaneDistance = 0.001 * kPlaneMm / 0.9 / (2.0 * std::tan(0.5 * kFovDegrees * M_PI / 180.0));
const double kMmPerPixel = 1000.0 * 2.0 * kPlaneDistance * std::tan(0.5 * kFovDegrees * M_PI / 180.0) / kPlaneFrame;

// A 40 mm skin plane facing the camera, albedo a 2x2 checker of 1 and 0.001 (so one vertical and one
// horizontal edge through its centre), all of it applied before the diffusion (mixRatio 1: the
// composite multiplies by albedo^0), lit head-on, specular off.
std::string checker_plane_scene()
{
    return R"({"shots": [{"name": "a", "position": [0, 0, )" + std::to_string(kPlaneDistance) +
           R"(], "target": [0, 0, 0], "fov": )" + std::to_string(kFovDegrees) + R"(}],
        "lights": [{"type": "directional", "direction": [0, 0, -1], "intensity": 1, "shadow": false}], )" +
           kBlackSky + R"(,
        "objects": [{"name": "patch", "mesh": {"generator": "plane", "params": {"facing": "z", "size": )" +
           std::to_string(0.001 * kPlaneMm) + R"(}},
        "material": {"type": "skin", "rhoS": 0, "mixRatio": 1, "mmPerUnit": 1000,
                     "baseColorTexture": {"generator": "checker", "params": {"size": 1024, "squares": 2,
                                          "colorA": [1, 1, 1], "colorB": [0.001, 0.001, 0.001]}}}}]})";
}

// The variance (mm^2) of the diffusion across an edge, along the line of pixels from (x0, y0) in
// steps of (dx, dy), over +-halfWidth pixels. The radiance is normalized to T = 1 on the bright
// side and 0 on the dark one (each side's far end); the edge is where T crosses 0.5. The kernel is
// symmetric, so its variance is twice the second moment of -dT/dx beyond the edge, on the dark
// side: there the values are small and 16-bit floats keep them to 1e-3 of themselves (on the
// bright side a tail of 1e-3 of the step is one rounding step of the target, and weighted by x^2
// at 6 mm it would move green's variance by half).
double edge_variance(const ImageData& hdr, int channel, int x0, int y0, int dx, int dy, int halfWidth)
{
    std::vector<double> r;
    for (int k = -halfWidth; k <= halfWidth; ++k) r.push_back(texel(hdr, x0 + k * dx, y0 + k * dy, channel));
    const double bright = std::max(r.front(), r.back()), dark = std::min(r.front(), r.back());
    const bool darkAfter = r.back() < r.front();
    std::vector<double> t;
    for (size_t i = 0; i < r.size(); ++i) {
        const double ti = (r[darkAfter ? i : r.size() - 1 - i] - dark) / (bright - dark);
        t.push_back(ti);  // now bright first, dark last
    }
    double edge = 0.0;
    for (size_t i = 0; i + 1 < t.size(); ++i)
        if (t[i] >= 0.5 && t[i + 1] < 0.5) {
            edge = double(i) + (t[i] - 0.5) / (t[i] - t[i + 1]);
            break;
        }
    double moment = 0.0;
    for (size_t i = 0; i + 1 < t.size(); ++i) {
        const double mid = double(i) + 0.5 - edge;
        if (mid > 0.0) moment += (t[i] - t[i + 1]) * mid * mid;
    }
    return 2.0 * moment * kMmPerPixel * kMmPerPixel;
}

// ---- Follow-surface --------------------------------------------------------------------------------

// A 70 mm sphere 0.3 m in front of a white wall, both lit from the front left: skin or plain.
std::string sphere_before_wall_scene(const std::string& sphereMaterial)
{
    return R"({"shots": [{"name": "a", "position": [0, 0, 0.5], "target": [0, 0, 0], "fov": 30}],
        "lights": [{"type": "directional", "direction": [0.5, -0.3, -0.8], "intensity": 3, "shadow": false}], )" +
           std::string(kBlackSky) + R"(,
        "objects": [{"name": "wall", "mesh": {"generator": "plane", "params": {"facing": "z", "size": 2}},
                     "transform": {"translation": [0, 0, -0.3]},
                     "material": {"type": "standard", "baseColor": [1, 1, 1], "roughness": 0.9}},
                    {"name": "ball", "mesh": {"generator": "sphere", "params": {"radius": 0.07, "segments": 96, "rings": 48}},
                     "material": )" +
           sphereMaterial + "}]}";
}

}  // namespace

TEST_CASE("skin screen method: the diffusion's variance across an edge, in millimetres on screen, is the profile's "
          "within 3% along x and along y")
{
    SkinFrame renderer = scene_frame(checker_plane_scene());
    const std::vector<ImageData> frame = render_method(renderer, kPlaneFrame, kPlaneFrame, "screen");
    const ImageData& hdr = frame[0];
    const glm::dvec3 target = profile_line_variance();
    // 12 mm either side of the edge (the kernel reaches 8.2 mm), 10 mm from the other edge and from
    // the plane's border; five lines each, averaged.
    const int half = int(12.0 / kMmPerPixel), centre = int(kPlaneFrame / 2), away = centre - int(10.0 / kMmPerPixel);
    for (int c = 0; c < 3; ++c) {
        double alongX = 0.0, alongY = 0.0;
        for (int line = -2; line <= 2; ++line) {
            alongX += edge_variance(hdr, c, centre, away + line, 1, 0, half) / 5.0;  // the vertical edge
            alongY += edge_variance(hdr, c, away + line, centre, 0, 1, half) / 5.0;  // the horizontal one
        }
        MESSAGE("channel " << std::string(1, "RGB"[c]) << ": variance across the edge along x " << alongX
                           << " mm^2, along y " << alongY << " mm^2, profile " << target[c] << " mm^2 (pixels "
                           << kMmPerPixel << " mm)");
        CHECK(std::abs(alongX / target[c] - 1.0) < 0.03);
        CHECK(std::abs(alongY / target[c] - 1.0) < 0.03);
    }
    EXPECT_NO_VALIDATION();
}

TEST_CASE("skin screen method: follow-surface: a skin sphere before a bright wall leaves the wall's pixels beside "
          "its silhouette as a plain sphere does")
{
    const uint32_t size = 256;
    SkinFrame skin =
        scene_frame(sphere_before_wall_scene(R"({"type": "skin", "baseColor": [0.9, 0.6, 0.5], "mmPerUnit": 1000})"));
    SkinFrame plain = scene_frame(sphere_before_wall_scene(R"({"type": "standard", "baseColor": [0.9, 0.6, 0.5]})"));
    const std::vector<ImageData> screen = render_method(skin, size, size, "screen");
    const std::vector<ImageData> texture = render_method(skin, size, size, "texture");
    const std::vector<ImageData> reference = render_method(plain, size, size, "texture");
    const ImageData& depth = reference[1];
    auto is_sphere = [&](int x, int y) { return texel(depth, x, y, 0) < texel(depth, 0, 0, 0) - 1e-4f; };
    int beside = 0;
    double worstScreen = 0.0, worstTexture = 0.0;
    for (int y = 1; y + 1 < int(size); ++y)
        for (int x = 1; x + 1 < int(size); ++x) {
            if (is_sphere(x, y)) continue;
            bool adjacent = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) adjacent = adjacent || is_sphere(x + dx, y + dy);
            if (!adjacent) continue;
            ++beside;
            for (int c = 0; c < 3; ++c) {
                const double wall = texel(reference[0], x, y, c);
                worstScreen = std::max(worstScreen, std::abs(texel(screen[0], x, y, c) - wall) / wall);
                worstTexture = std::max(worstTexture, std::abs(texel(texture[0], x, y, c) - wall) / wall);
            }
        }
    MESSAGE(beside << " wall pixels beside the silhouette: largest relative difference from the plain sphere's frame "
                   << worstScreen << " (screen method), " << worstTexture << " (texture method)");
    CHECK(beside > 300);
    CHECK(worstScreen <= 1.0 / 255.0);
    CHECK(worstTexture <= 1.0 / 255.0);
    EXPECT_NO_VALIDATION();
}
