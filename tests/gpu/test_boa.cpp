// Rainbow boa scales against docs/techniques.md section 3: the grating terms of glsl/boa/boa.frag over a
// sweep of view angles (a flat patch, N = z, T = x, everything in the xz-plane), and the parameter
// validation.
#include <cmath>

#include <glm/gtc/constants.hpp>

#include "harness.h"
#include "engine/params.h"
#include "passes/boa/boa_probe.h"

using namespace medusa;
using namespace medusa::test;

namespace {

// A port of glsl/boa/wavelength.glsl (Wyman, Sloan, Shirley 2013 fit, XYZ -> linear sRGB, clamped).
double lobe(double x, double mu, double below, double above)
{
    const double t = (x - mu) / (x < mu ? below : above);
    return std::exp(-0.5 * t * t);
}
glm::dvec3 wavelength_to_rgb(double nm)
{
    const double X =
        1.056 * lobe(nm, 599.8, 37.9, 31.0) + 0.362 * lobe(nm, 442.0, 16.0, 26.7) - 0.065 * lobe(nm, 501.1, 20.4, 26.2);
    const double Y = 0.821 * lobe(nm, 568.8, 46.9, 40.5) + 0.286 * lobe(nm, 530.9, 16.3, 31.1);
    const double Z = 1.217 * lobe(nm, 437.0, 11.8, 36.0) + 0.681 * lobe(nm, 459.0, 26.0, 13.8);
    return glm::max(glm::dvec3(3.2406 * X - 1.5372 * Y - 0.4986 * Z, -0.9689 * X + 1.8758 * Y + 0.0415 * Z,
                               0.0557 * X - 0.2040 * Y + 1.0570 * Z),
                    glm::dvec3(0.0));
}

// The wavelength (nm) where channel `c` of the fit peaks, to 0.01 nm.
double peak_wavelength(int c)
{
    double best = 380.0, value = -1.0;
    for (double nm = 380.0; nm <= 780.0; nm += 0.01)
        if (wavelength_to_rgb(nm)[c] > value) value = wavelength_to_rgb(nm)[c], best = nm;
    return best;
}

std::vector<ImageData> sweep(const BoaPush& params, float lightAngle, float first, float last, uint32_t columns)
{
    FrameGraph graph(gpu());
    BoaProbe probe(gpu(), graph);
    return run_frame(graph, [&](FrameGraph& g) {
        return std::vector<ImageRef>{probe.add(g, params, lightAngle, first, last, columns)};
    });
}

// The material's defaults, as read from a boa material without keys.
BoaPush default_params()
{
    Object object;
    object.name = "defaults";
    object.material.type = "boa";
    return read_boa_params(ParamReader("test", object));
}

Scene boa_scene(const nlohmann::json& params)
{
    Scene scene;
    scene.file = "boa-test.json";
    Object object;
    object.name = "snake-7";
    object.material.type = "boa";
    object.material.params = params;
    scene.objects.push_back(object);
    return scene;
}

}  // namespace

TEST_CASE("boa: with L = V = N only the order-0 highlight remains")
{
    BoaPush params = default_params();
    params.orders = 5;
    const ImageData terms = sweep(params, 0.0f, -0.2f, 0.2f, 5)[0];  // column 2: V = N = L
    for (int c = 0; c < 3; ++c) CHECK(texel(terms, 2, 0, c) == 0.0f);
    CHECK(texel(terms, 2, 0, 3) == doctest::Approx(1.0f));
    // Off the mirror direction the diffraction term is not zero (so the check above can fail).
    const ImageData tilted = sweep(params, glm::radians(-30.0f), glm::radians(60.0f), glm::radians(60.0f), 1)[0];
    CHECK(texel(tilted, 0, 0, 0) + texel(tilted, 0, 0, 1) + texel(tilted, 0, 0, 2) > 0.1f);
    EXPECT_NO_VALIDATION();
}

TEST_CASE("boa: each channel peaks at the view angle of the grating equation")
{
    // Light at theta_l, view swept over a window where T.(L+V) = sin(theta_l) + sin(theta_v) > 0:
    // order n of wavelength lambda lands at sin(theta_v) = n lambda / d - sin(theta_l).
    const double d = 1600.0;
    struct Case {
        int orders, order, channel;
        double light, from, to;
    };
    // Windows of theta_v (degrees) where only `order` reaches the visible range (380-780 nm).
    const Case cases[] = {{1, 1, 0, -20.0, 36.0, 65.0},
                          {1, 1, 1, -20.0, 36.0, 65.0},
                          {1, 1, 2, -20.0, 36.0, 65.0},
                          {2, 2, 1, 0.0, 30.0, 60.0},
                          {2, 2, 0, 0.0, 30.0, 60.0}};
    for (const Case& k : cases) {
        const float lightAngle = glm::radians(float(k.light));
        CAPTURE(k.channel);
        CAPTURE(k.order);
        BoaPush params = default_params();
        params.spacingNm = float(d);
        params.orders = k.orders;
        const uint32_t columns = uint32_t((k.to - k.from) * 20.0) + 1;  // 0.05 degree steps
        const ImageData terms =
            sweep(params, lightAngle, glm::radians(float(k.from)), glm::radians(float(k.to)), columns)[0];
        int best = 0;
        for (int x = 1; x < int(columns); ++x)
            if (texel(terms, x, 0, k.channel) > texel(terms, best, 0, k.channel)) best = x;
        const double measured = k.from + (k.to - k.from) * best / double(columns - 1);
        const double lambda = peak_wavelength(k.channel);
        const double expected = glm::degrees(std::asin(k.order * lambda / d - std::sin(double(lightAngle))));
        MESSAGE("channel ", k.channel, " order ", k.order, ": peak ", lambda, " nm, expected ", expected,
                " deg, measured ", measured, " deg");
        CHECK(std::abs(measured - expected) < 1.0);
    }
    EXPECT_NO_VALIDATION();
}

TEST_CASE("boa: bad material parameters name the object and the key")
{
    const auto message = [](const nlohmann::json& params) {
        const Scene scene = boa_scene(params);
        try {
            read_boa_params(ParamReader(scene.file.string(), scene.objects[0]));
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    for (const auto& [params, key] :
         std::vector<std::pair<nlohmann::json, std::string>>{{{{"gratingSpacingNm", 50}}, "gratingSpacingNm"},
                                                             {{{"gratingSpacingNm", "wide"}}, "gratingSpacingNm"},
                                                             {{{"orders", 2.5}}, "orders"},
                                                             {{{"orders", 0}}, "orders"},
                                                             {{{"diffractionStrength", -1}}, "diffractionStrength"},
                                                             {{{"gratingSpasing", 1600}}, "gratingSpasing"}}) {
        const std::string what = message(params);
        CAPTURE(what);
        CHECK(what.find("snake-7") != std::string::npos);
        CHECK(what.find("material." + key) != std::string::npos);
    }
    const Scene good = boa_scene({{"gratingSpacingNm", 1200}, {"orders", 4}, {"roughness", 0.25}});
    const BoaPush p = read_boa_params(ParamReader(good.file.string(), good.objects[0]));
    CHECK(p.spacingNm == 1200.0f);
    CHECK(p.orders == 4);
    CHECK(p.sharpness == doctest::Approx(4.0f));
}
