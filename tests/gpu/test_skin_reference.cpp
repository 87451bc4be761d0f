// Skin end to end against a CPU reference (docs/skin.md, "End-to-end: a sphere against a CPU
// reference"): a 70 mm white sphere lit by one directional light, specular off. The reference is
// the irradiance convolved over the sphere's surface with the profile R(r) = sum_i w_i G(v_i, r),
// r the chord between the two points (GPU Gems 3 ch. 14's assumption), divided by pi as the
// composite does. The rendered radiance across the terminator must match it per channel.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "skin_frame.h"

#include "passes/skin/detail_scale.h"

using namespace medusa;
using namespace medusa::test;

namespace {

constexpr double kRadius = 0.07;       // world units: head-sized, like scenes/medusa.json's skin-orb
constexpr double kMmPerUnit = 1000.0;  // so texels are real sizes: 0.43 x 0.21 mm at the equator at 1024^2
constexpr double kRadiusMm = kRadius * kMmPerUnit;
constexpr double kLightIntensity = 2.0;
constexpr uint32_t kFrame = 257;       // odd: the middle row's pixel centres pass through the sphere's centre
constexpr double kDiameterPx = 200.0;  // the sphere on screen
constexpr int kRowsEachSide = 8;       // rows compared on either side of the middle row (a great circle)
constexpr double kMinFacing = 0.5;     // N.V of the compared pixels: away from the silhouette
// The relative error is taken where the reference is at least this fraction of the channel's lit
// peak: from 0.5 mm (red) and 0.7 mm (green, blue) on the lit side of the terminator, where red's
// scattered light still adds 38% to the unscattered irradiance. Nearer the terminator, green's and
// blue's light (0.12% and 0.08% of the peak at it) comes from profiles narrower than a texel (sigma
// sqrt(sum_i w_i v_i) 0.26 and 0.16 mm against texels of 0.43 x 0.21 mm at scale 1), and is what the
// bilinear lookup between texels makes it.
constexpr double kLitFraction = 0.01;
// The shadow side is reported from 1 mm past the terminator, where the reference is at least 1e-4
// of the peak (16-bit floats keep 3 digits there).
constexpr double kShadowFrom = -1.0;
constexpr double kShadowFloor = 1e-4;
constexpr int kIntervals = 2000;  // Simpson intervals per Gaussian (converged: see the first test)

// The light is tilted 10 degrees in the image, so the rows cross the terminator at different
// sub-pixel and sub-texel offsets; the sphere is turned 45 degrees about the view axis, so the
// terminator crosses the UV grid diagonally (both stretch directions count). The u seam is at the
// back (-z): seen from the front it is out of view, seen from behind it crosses the terminator.
std::string sphere_scene()
{
    const char* sky = R"("environment": {"type": "sky", "zenith": [0,0,0], "horizon": [0,0,0], "ground": [0,0,0],
                                         "sunIntensity": 0, "intensity": 0})";
    return R"({"shots": [{"name": "a", "position": [0, 0, 1], "target": [0, 0, 0], "fov": 40}],
        "lights": [{"type": "directional", "direction": [-0.984808, -0.173648, 0], "intensity": )" +
           std::to_string(kLightIntensity) + R"(, "shadow": false}], )" + sky + R"(,
        "objects": [{"name": "ball", "mesh": {"generator": "sphere", "params": {"radius": )" +
           std::to_string(kRadius) + R"(, "segments": 128, "rings": 64}},
        "transform": {"rotation": [0, 0, 45]},
        "material": {"type": "skin", "baseColor": [1, 1, 1], "rhoS": 0, "mmPerUnit": )" +
           std::to_string(kMmPerUnit) + "}}]}";
}

// ---- The CPU reference --------------------------------------------------------------------------

// int_0^2pi max(a + b cos(beta), 0) d(beta) for b >= 0: the irradiance max(N.L, 0) around a circle.
double azimuthal_integral(double a, double b)
{
    if (a >= b) return 2.0 * M_PI * a;
    if (a <= -b) return 0.0;
    const double beta0 = std::acos(-a / b);
    return 2.0 * (a * beta0 + b * std::sin(beta0));
}

// int G(v, |p - q|) max(N_q.L, 0) dA_q over the sphere, for a point p whose normal makes the angle
// theta with the light. Around p, the circle of chord radius r has polar angle alpha with
// cos(alpha) = 1 - r^2 / 2R^2, area element r dr d(beta) exactly, and N.L = cos(alpha) cos(theta)
// + sin(alpha) sin(theta) cos(beta): the azimuth is analytic, and with r = t sigma the radial
// integral is (1 / 2pi) int_0^12 e^(-t^2/2) t H dt (Simpson; the Gaussian is e^-72 at t = 12).
double gaussian_exitance_quadrature(double v, double theta, int intervals)
{
    const double sigma = std::sqrt(v), tMax = std::min(12.0, 2.0 * kRadiusMm / sigma);
    const double h = tMax / intervals, c = std::cos(theta), s = std::abs(std::sin(theta));
    double sum = 0.0;
    for (int k = 0; k <= intervals; ++k) {
        const double t = k * h, r = t * sigma;
        const double cosAlpha = 1.0 - r * r / (2.0 * kRadiusMm * kRadiusMm);
        const double sinAlpha = std::sqrt(std::max(0.0, 1.0 - cosAlpha * cosAlpha));
        const double f = std::exp(-0.5 * t * t) * t * azimuthal_integral(cosAlpha * c, sinAlpha * s);
        sum += f * (k == 0 || k == intervals ? 1.0 : (k % 2 ? 4.0 : 2.0));
    }
    return sum * h / 3.0 / (2.0 * M_PI);
}

// Where the disc r <= 12 sigma lies wholly on the lit side, max(N.L, 0) = N.L is linear in the
// normal and the integral is exactly cos(theta) (1 - v / R^2); wholly in the shadow it is 0.
double gaussian_exitance(double v, double theta, int intervals)
{
    const double alphaMax = 2.0 * std::asin(std::min(1.0, 6.0 * std::sqrt(v) / kRadiusMm));
    if (theta + alphaMax <= 0.5 * M_PI) return std::cos(theta) * (1.0 - v / (kRadiusMm * kRadiusMm));
    if (theta - alphaMax >= 0.5 * M_PI) return 0.0;
    return gaussian_exitance_quadrature(v, theta, intervals);
}

// The radiance the composite outputs for white albedo, rhoS 0 and a white light, per channel:
// sum_i w_i (blur_i of E) / pi with E = intensity max(N.L, 0).
glm::dvec3 reference_radiance(double theta, int intervals = kIntervals)
{
    glm::dvec3 sum(0.0);
    for (int i = 0; i < SKIN_GAUSSIANS; ++i)
        sum += glm::dvec3(kSkinWeights[i]) * gaussian_exitance(kSkinVariances[i], theta, intervals);
    return kLightIntensity * sum / M_PI;
}

double arc_from_terminator_mm(double theta)
{
    return (0.5 * M_PI - theta) * kRadiusMm;
}

// ---- The render ---------------------------------------------------------------------------------

struct RenderedFrame {
    ImageData hdr, depth;
    float detailScale = 0.0f;
};

struct SphereRenderer {
    SkinFrame frame{parse_test_scene(sphere_scene(), "test-skin-reference.json")};

    glm::dvec3 to_light() const { return -glm::normalize(glm::dvec3(frame.scene.lights[0].direction)); }
    const Sphere& bounds() const { return frame.gpuScene->objects_of("skin")[0]->bounds; }

    // detailScale: "auto" or a number; seamGutter: "on" or "off"; method: "texture" or "screen"; taps:
    // the screen method's.
    RenderedFrame render(const Camera& camera, const std::string& detailScale, const std::string& seamGutter = "on",
                         const std::string& method = "texture", const std::string& taps = "17")
    {
        const std::vector<ImageData> images = frame.render(camera, kFrame, kFrame,
                                                           {{&detail_scale_option(), detailScale},
                                                            {&seam_gutter_option(), seamGutter},
                                                            {&skin_method_option(), method},
                                                            {&sss_samples_option(), taps}});
        return {images[0], images[1], frame.skin().last_detail_scale()};
    }
};

// One renderer for every test here: creating its pipelines takes over a second on lavapipe.
SphereRenderer& sphere_renderer()
{
    static SphereRenderer renderer;
    return renderer;
}

// In front (side +1) or behind (-1), on the z axis at the distance that makes the sphere
// kDiameterPx across (projected_sphere_radius_px solved for the distance).
Camera camera_facing_sphere(float side)
{
    Camera camera;
    const double focalPx = 0.5 * kFrame / std::tan(0.5 * glm::radians(double(camera.fovYDegrees)));
    camera.position = glm::vec3(0.0f, 0.0f, side * float(kRadius * std::hypot(1.0, focalPx / (0.5 * kDiameterPx))));
    return camera;
}

struct Sample {
    double arcMm;  // along the surface from the terminator, positive towards the light
    glm::dvec3 reference, rendered;
};

// Every pixel of the rows around the middle one that faces the camera, unprojected from the depth
// buffer. The facet point is projected radially onto the sphere: the renderer interpolates positions
// and normals with the same weights, so its normal there is the sphere's at that projection.
std::vector<Sample> terminator_samples(const RenderedFrame& frame, const Camera& camera, glm::dvec3 toLight)
{
    const glm::dmat4 inverse = glm::inverse(glm::dmat4(camera.projection(1.0f) * camera.view()));
    std::vector<Sample> samples;
    for (int y = int(kFrame / 2) - kRowsEachSide; y <= int(kFrame / 2) + kRowsEachSide; ++y)
        for (int x = 0; x < int(kFrame); ++x) {
            const float depth = texel(frame.depth, x, y, 0);
            if (depth >= 1.0f) continue;
            const glm::dvec4 clip(2.0 * (x + 0.5) / kFrame - 1.0, 2.0 * (y + 0.5) / kFrame - 1.0, depth, 1.0);
            const glm::dvec4 world = inverse * clip;
            const glm::dvec3 p = glm::dvec3(world) / world.w;
            const glm::dvec3 n = glm::normalize(p);  // the sphere is centred at the origin
            if (glm::dot(n, glm::normalize(glm::dvec3(camera.position) - p)) < kMinFacing) continue;
            const double theta = std::acos(glm::clamp(glm::dot(n, toLight), -1.0, 1.0));
            Sample s{arc_from_terminator_mm(theta), {}, {}};
            s.reference = reference_radiance(theta);
            for (int c = 0; c < 3; ++c) s.rendered[c] = texel(frame.hdr, x, y, c);
            samples.push_back(s);
        }
    return samples;
}

// ---- The comparison -----------------------------------------------------------------------------

struct ChannelErrors {
    double worstLit = 0.0, meanLit = 0.0;  // |relative error| where the reference >= kLitFraction of the peak
    int lit = 0;
    double worstOfPeak = 0.0;  // max |error| / peak over every sample
    double worstShadow = 0.0;  // max |relative error| from kShadowFrom into the shadow, reference >= kShadowFloor peak
    int shadow = 0;
};

ChannelErrors channel_errors(const std::vector<Sample>& samples, int c, double peak)
{
    ChannelErrors e;
    for (const Sample& s : samples) {
        const double error = std::abs(s.rendered[c] - s.reference[c]), relative = error / s.reference[c];
        e.worstOfPeak = std::max(e.worstOfPeak, error / peak);
        if (s.reference[c] >= kLitFraction * peak) {
            e.worstLit = std::max(e.worstLit, relative);
            e.meanLit += relative;
            ++e.lit;
        } else if (s.arcMm <= kShadowFrom && s.reference[c] >= kShadowFloor * peak) {
            e.worstShadow = std::max(e.worstShadow, relative);
            ++e.shadow;
        }
    }
    e.meanLit /= std::max(e.lit, 1);
    return e;
}

enum class ShadowSide { Checked, Reported };

// The metric: per channel, |render - reference| <= tolerance x reference wherever the reference is
// at least 1% of the channel's lit peak, and <= tolerance x peak everywhere (the shadow side
// included). From 1 mm into the shadow, where only red's light reaches (green's and blue's
// reference is below 1e-4 of the peak there), red's relative error is checked or only reported.
void check_against_reference(const RenderedFrame& frame, const SphereRenderer& renderer, const Camera& camera,
                             double tolerance, ShadowSide shadowSide)
{
    const std::vector<Sample> samples = terminator_samples(frame, camera, renderer.to_light());
    const auto nearTerminator =
        std::count_if(samples.begin(), samples.end(), [](const Sample& s) { return std::abs(s.arcMm) < 2.0; });
    CHECK(nearTerminator >= 4 * (2 * kRowsEachSide + 1));  // the rows cross the terminator
    for (int c = 0; c < 3; ++c) {
        const double peak = reference_radiance(0.0)[c];
        const ChannelErrors e = channel_errors(samples, c, peak);
        MESSAGE("scale " << frame.detailScale << ", channel " << std::string(1, "RGB"[c])
                         << ": relative error where the reference >= " << 100 * kLitFraction << "% of the peak: max "
                         << 100 * e.worstLit << "%, mean " << 100 * e.meanLit << "% (" << e.lit << " px); max |error| "
                         << 100 * e.worstOfPeak << "% of the peak (" << samples.size()
                         << " px); shadow side from 1 mm: max relative " << 100 * e.worstShadow << "% (" << e.shadow
                         << " px)");
        CHECK(e.lit > 1000);
        CHECK(e.worstLit <= tolerance);
        CHECK(e.worstOfPeak <= tolerance);
        if (shadowSide == ShadowSide::Checked && e.shadow > 0) CHECK(e.worstShadow <= tolerance);
    }
    if (shadowSide == ShadowSide::Checked) CHECK(channel_errors(samples, 0, reference_radiance(0.0).r).shadow > 50);
}

}  // namespace

TEST_CASE("skin reference: the CPU reference meets its closed forms and has converged")
{
    for (int i = 0; i < SKIN_GAUSSIANS; ++i) {
        const double v = kSkinVariances[i], sigma = std::sqrt(v);
        // Lit all around: cos(theta) (1 - v / R^2), which also says the profile integrates to 1 over
        // the sphere (by chord, sum_i w_i (1 - exp(-2R^2 / v_i)); no renormalization is needed).
        CHECK(gaussian_exitance_quadrature(v, 0.3, kIntervals) ==
              doctest::Approx(std::cos(0.3) * (1.0 - v / (kRadiusMm * kRadiusMm))).epsilon(1e-9));
        // At the terminator: sigma / (sqrt(2 pi) R) to first order in sigma / R.
        CHECK(gaussian_exitance_quadrature(v, 0.5 * M_PI, kIntervals) ==
              doctest::Approx(sigma / (std::sqrt(2.0 * M_PI) * kRadiusMm)).epsilon(1e-3));
    }
    // Converged across the terminator: 4x the intervals changes no channel by 1e-6 of its peak.
    const glm::dvec3 peak = reference_radiance(0.0);
    double worst = 0.0;
    for (double arcMm = -8.0; arcMm <= 8.0; arcMm += 0.05) {
        const double theta = 0.5 * M_PI - arcMm / kRadiusMm;
        const glm::dvec3 change =
            glm::abs(reference_radiance(theta, 4 * kIntervals) - reference_radiance(theta)) / peak;
        worst = std::max({worst, change.r, change.g, change.b});
    }
    MESSAGE("reference: largest change from " << kIntervals << " to " << 4 * kIntervals << " intervals: " << worst
                                              << " of the peak");
    CHECK(worst < 1e-6);
}

TEST_CASE("skin reference: a 70 mm sphere's radiance across the terminator matches the CPU reference at scale 1 "
          "and at the automatic scale for 200 px")
{
    SphereRenderer& renderer = sphere_renderer();
    const Camera camera = camera_facing_sphere(1.0f);
    const RenderedFrame full = renderer.render(camera, "1");
    const RenderedFrame automatic = renderer.render(camera, "auto");
    // The automatic choice is made from the mesh's bounding sphere, whose radius is half its box's
    // diagonal: sqrt(3) x 70 mm for a sphere.
    const float chosen = automatic_detail_scale({renderer.bounds()}, camera, kFrame);
    const float ofRadius = detail_scale_for_radius(projected_sphere_radius_px(
        float(kRadius), glm::length(camera.position), glm::radians(camera.fovYDegrees), kFrame));
    MESSAGE("automatic skinDetailScale " << automatic.detailScale << " (bounding radius " << renderer.bounds().radius
                                         << "); from the sphere's own radius it would be " << ofRadius);
    CHECK(full.detailScale == 1.0f);
    CHECK(automatic.detailScale == chosen);
    CHECK(ofRadius == doctest::Approx(kDiameterPx / kSkinTextureSize).epsilon(0.01));  // 200 px across
    check_against_reference(full, renderer, camera, 0.05, ShadowSide::Checked);
    // At this scale texels are 1.16 x 0.58 mm at the equator, as wide as red's profile (sigma 1.18
    // mm): red past the terminator is up to 13% too bright, so it is reported (docs/skin.md).
    check_against_reference(automatic, renderer, camera, 0.10, ShadowSide::Reported);
    EXPECT_NO_VALIDATION();
}

// From behind, the u seam crosses the terminator at the centre: the diffusion must cross it. The
// seam copies (passes/skin/seam_gutter.h) do that; without them the blur's taps stop at the chart's
// edge, and the same comparison fails by far (docs/skin.md gives both).
TEST_CASE("skin reference: the same across the sphere's u seam, and not without the seam copies")
{
    SphereRenderer& renderer = sphere_renderer();
    const Camera camera = camera_facing_sphere(-1.0f);
    check_against_reference(renderer.render(camera, "1"), renderer, camera, 0.05, ShadowSide::Checked);
    check_against_reference(renderer.render(camera, "auto"), renderer, camera, 0.10, ShadowSide::Reported);

    const RenderedFrame cut = renderer.render(camera, "1", "off");
    const std::vector<Sample> samples = terminator_samples(cut, camera, renderer.to_light());
    const double redPeak = reference_radiance(0.0).r;
    const ChannelErrors red = channel_errors(samples, 0, redPeak);
    MESSAGE("seam copies off, scale 1, red: max relative error " << 100 * red.worstLit << "% in the 1% band, "
                                                                 << 100 * red.worstShadow << "% on the shadow side");
    CHECK(red.worstLit > 0.2);
    CHECK(red.worstShadow > 0.5);
    EXPECT_NO_VALIDATION();
}

// The screen method (docs/skin.md, "Screen-space diffusion") against the same reference, from the
// front and across the seam (which it does not see): within 10%, with each of its sample counts.
TEST_CASE("skin reference: the screen method's sphere matches the CPU reference within 10%")
{
    SphereRenderer& renderer = sphere_renderer();
    for (const char* taps : {"11", "17", "25"}) {
        MESSAGE("screen method, " << std::string(taps) << " taps");
        for (float side : {1.0f, -1.0f}) {
            const Camera camera = camera_facing_sphere(side);
            check_against_reference(renderer.render(camera, "1", "on", "screen", taps), renderer, camera, 0.10,
                                    ShadowSide::Reported);
        }
    }
    EXPECT_NO_VALIDATION();
}
