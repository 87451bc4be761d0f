// skinDetailScale math (passes/skin/detail_scale.h) and the skin tables and parameters
// (passes/skin/skin_profile.h).
#include <cmath>

#include <doctest/doctest.h>

#include "engine/options.h"
#include "passes/skin/detail_scale.h"
#include "passes/skin/skin.h"
#include "passes/skin/skin_profile.h"

using namespace medusa;

TEST_CASE("skin: projected sphere radius follows r / sqrt(d^2 - r^2) * (H/2) / tan(fov/2)")
{
    const float fov = glm::radians(40.0f);
    CHECK(projected_sphere_radius_px(1.0f, 5.0f, fov, 256) ==
          doctest::Approx(1.0 / std::sqrt(24.0) * 128.0 / std::tan(0.5 * fov)).epsilon(1e-5));
    CHECK(std::isinf(projected_sphere_radius_px(1.0f, 0.5f, fov, 256)));  // inside the sphere
    // Far away it falls off as 1 / d.
    CHECK(projected_sphere_radius_px(1.0f, 200.0f, fov, 720) * 2.0f ==
          doctest::Approx(projected_sphere_radius_px(1.0f, 100.0f, fov, 720)).epsilon(1e-3));
}

TEST_CASE("skin: the detail scale is clamp(2 radius_px / 1024, 1/8, 1) and the shot and override win")
{
    CHECK(detail_scale_for_radius(256.0f) == doctest::Approx(0.5f));
    CHECK(detail_scale_for_radius(1000.0f) == 1.0f);
    CHECK(detail_scale_for_radius(10.0f) == kMinDetailScale);
    CHECK(detail_texels(0.5f, 1024) == 512u);
    CHECK(detail_texels(1e-6f, 1024) == 1u);
    Camera camera;
    camera.position = glm::vec3(0.0f, 0.0f, 5.0f);
    const std::vector<Sphere> skin = {Sphere{glm::vec3(0.0f), 1.0f}};
    const float r = projected_sphere_radius_px(1.0f, 5.0f, glm::radians(camera.fovYDegrees), 720);
    // The option's value: its default (auto), under the shot's skinDetailScale, under --detail-scale.
    const Option& option = detail_scale_option();
    OptionValues values({&option});
    const nlohmann::json shot = {{"skinDetailScale", 0.25}};
    CHECK(choose_detail_scale(values.scale(option), skin, camera, 720) == doctest::Approx(2.0f * r / 1024.0f));
    values.set_from_shot(shot);
    CHECK(choose_detail_scale(values.scale(option), skin, camera, 720) == 0.25f);
    values.set(option, "0.75");
    values.set_from_shot(shot);
    CHECK(choose_detail_scale(values.scale(option), skin, camera, 720) == 0.75f);
    CHECK(choose_detail_scale(std::nullopt, {}, camera, 720) == 1.0f);
}

TEST_CASE("skin: blur kernels have the stated variances and the profile's weights sum to 1")
{
    CHECK(kernel_variance(blur_kernel(KernelKind::Reference7Tap).weights) == doctest::Approx(1.0789).epsilon(1e-3));
    CHECK(kernel_variance(blur_kernel(KernelKind::ExactGaussian).weights) == doctest::Approx(0.99593).epsilon(1e-4));
    for (KernelKind kind : {KernelKind::ExactGaussian, KernelKind::Reference7Tap}) {
        const BlurKernel k = blur_kernel(kind);
        CHECK(kernel_variance(k.weights) * k.spacingScale * k.spacingScale == doctest::Approx(1.0).epsilon(1e-5));
    }
    glm::vec3 sum(0.0f);
    float variance = 0.0f;
    for (int i = 0; i < 6; ++i) {
        sum += kSkinWeights[i];
        variance += skin_step_variance(i);
    }
    CHECK(sum.r == doctest::Approx(1.0f).epsilon(1e-3));
    CHECK(sum.g == doctest::Approx(1.0f).epsilon(1e-3));
    CHECK(sum.b == doctest::Approx(1.0f).epsilon(1e-3));
    CHECK(variance == doctest::Approx(kSkinVariances[5]));
    CHECK(std::sqrt(skin_step_variance(5)) == doctest::Approx(2.3281).epsilon(1e-3));
}

TEST_CASE("skin: the blur's spacing table gives every sigma from 1 to 48 texels its variance within 0.5%")
{
    // Steps of 1/300 texel, between the table's entries (1/64 texel apart) and past its end (33
    // texels): the spacing the shader interpolates, filtering included, realizes sigma^2 to
    // within 0.5%, and the fixed point the table holds to within 0.1%. The table's worst case
    // (0.45%, the reference kernel) is just above sigma = 1, where all three tap pairs cross a
    // texel at once, a kink in the spacing.
    for (KernelKind kind : {KernelKind::ExactGaussian, KernelKind::Reference7Tap}) {
        const BlurKernel kernel = blur_kernel(kind);
        const std::vector<float> table = blur_spacing_table(kernel);
        REQUIRE(table.size() == size_t(SKIN_BLUR_SPACING_ENTRIES));
        double worstTable = 0.0, worstFixedPoint = 0.0;
        for (double sigma = 1.0; sigma <= 48.0; sigma += 1.0 / 300.0) {
            const double want = sigma * sigma;
            const double tableSpacing = blur_table_spacing(kernel, table, sigma);
            const double exactSpacing = blur_tap_spacing(kernel, sigma);
            worstTable = std::max(worstTable, std::abs(blur_realized_variance(kernel, tableSpacing) / want - 1.0));
            worstFixedPoint =
                std::max(worstFixedPoint, std::abs(blur_realized_variance(kernel, exactSpacing) / want - 1.0));
        }
        MESSAGE("kernel " << int(kind) << ": worst variance error, table " << worstTable << ", fixed point "
                          << worstFixedPoint);
        CHECK(worstTable < 0.005);
        CHECK(worstFixedPoint < 0.001);
    }
}

TEST_CASE("skin: Beckmann and rhodTex")
{
    CHECK(beckmann(1.0, 0.3) == doctest::Approx(1.0 / 0.09));
    // P without 1/pi integrates (N.H weighted) to pi over the hemisphere.
    double integral = 0.0;
    const int n = 4096;
    for (int i = 0; i < n; ++i) {
        const double t = (i + 0.5) * 0.5 * M_PI / n;
        integral += beckmann(std::cos(t), 0.3) * std::cos(t) * std::sin(t) * 2.0 * M_PI * 0.5 * M_PI / n;
    }
    CHECK(integral == doctest::Approx(M_PI).epsilon(1e-3));
    // rho_s * rhodTex stays below 1 (the energy factor stays positive) and rises towards grazing.
    for (double m : {0.1, 0.3, 1.0}) {
        CHECK(0.18 * skin_rhod(0.02, m) < 1.0);
        CHECK(skin_rhod(0.1, m) > skin_rhod(1.0, m));
    }
    CHECK(skin_rhod(1.0, 0.3) > 0.028 * 2.0);  // at least F0 times most of pi
}

TEST_CASE("skin: bad material parameters name the object and key")
{
    Object object;
    object.name = "bust";
    object.material.type = "skin";
    const ParamReader reader("x.json", object);
    CHECK(read_skin_params(reader).mixRatio == 0.5f);
    object.material.params["mmPerUnit"] = -1.0;
    CHECK_THROWS_WITH_AS(read_skin_params(reader), doctest::Contains("'bust': material.mmPerUnit"), InputError);
    object.material.params = nlohmann::json::object();
    object.material.params["translucency"] = "lots";
    CHECK_THROWS_WITH_AS(read_skin_params(reader), doctest::Contains("material.translucency"), InputError);
    object.material.params = nlohmann::json::object();
    object.material.params["roughness"] = 0.0;
    CHECK_THROWS_WITH_AS(read_skin_params(reader), doctest::Contains("material.roughness"), InputError);
}
