// The standard material against its closed form: a white floor lit from straight above by one
// directional light, with the environment and the shadow off, seen from nearly straight above. At
// the image centre the view is within 3 degrees of the light, so the Fresnel term is below 1e-14 and
// the pixel is Lambert alone: E / pi * dot(N, L), with N the shading normal.
#include <cmath>
#include <cstdio>
#include <string>

#include "skin_frame.h"

using namespace medusa;
using namespace medusa::test;

namespace {

constexpr float kIntensity = 2.0f;

// The scene's floor, with `normalTexture` (a JSON value, or empty for none) as its normal map.
std::string floor_scene(const std::string& normalTexture)
{
    const std::string normal = normalTexture.empty() ? "" : ", \"normalTexture\": " + normalTexture;
    return R"({"shots": [{"name": "a", "position": [0, 3, 0.3], "target": [0, 0, 0], "fov": 30}],
        "environment": {"type": "sky", "zenith": [0,0,0], "horizon": [0,0,0], "ground": [0,0,0], "sunIntensity": 0},
        "lights": [{"type": "directional", "direction": [0, -1, 0], "color": [1, 1, 1], "intensity": )" +
           std::to_string(kIntensity) + R"(, "shadow": false}],
        "objects": [{"name": "floor", "mesh": {"generator": "floor", "params": {"size": 4}},
                     "material": {"type": "standard", "baseColor": [1, 1, 1], "roughness": 1, "specular": 0)" +
           normal + "}}]}";
}

// The mean red of the 8x8 pixels at the centre of a 64x64 render of `json`'s HDR target (the
// skin tests' fixture: its techniques include the standard material).
float centre_radiance(const std::string& json)
{
    SkinFrame frame(parse_test_scene(json, "standard-test.json"));
    const int size = 64;
    const ImageData hdr = frame.render(Camera::from_shot(frame.scene.shots[0]), size, size, OptionSettings{})[0];
    double sum = 0.0;
    for (int y = size / 2 - 4; y < size / 2 + 4; ++y)
        for (int x = size / 2 - 4; x < size / 2 + 4; ++x) sum += texel(hdr, x, y, 0);
    return float(sum / 64.0);
}

}  // namespace

TEST_CASE("standard: a floor lit from above is E / pi, and its normal map tilts it to E / pi cos(tilt)")
{
    // A constant normal map tilted 40 degrees along the tangent, as the 8-bit texels it is stored in.
    const double tilt = 40.0 * M_PI / 180.0;
    const double r = std::round((0.5 + 0.5 * std::sin(tilt)) * 255.0) / 255.0, g = 128.0 / 255.0,
                 b = std::round((0.5 + 0.5 * std::cos(tilt)) * 255.0) / 255.0;
    char colour[96];
    std::snprintf(colour, sizeof colour, "[%.9f, %.9f, %.9f]", r, g, b);
    const std::string normalMap = R"({"generator": "checker", "params": {"squares": 1, "size": 4, "colorA": )" +
                                  std::string(colour) + R"(, "colorB": )" + colour + "}}";
    const double tx = 2.0 * r - 1.0, ty = 2.0 * g - 1.0, tz = 2.0 * b - 1.0;
    const double cosTilt = tz / std::sqrt(tx * tx + ty * ty + tz * tz);

    const float plain = centre_radiance(floor_scene("")), mapped = centre_radiance(floor_scene(normalMap));
    MESSAGE("plain " << plain << ", normal-mapped " << mapped << ", expected " << kIntensity / M_PI << " and "
                     << kIntensity / M_PI * cosTilt);
    CHECK(plain == doctest::Approx(kIntensity / M_PI).epsilon(0.005));
    CHECK(mapped == doctest::Approx(kIntensity / M_PI * cosTilt).epsilon(0.005));
    EXPECT_NO_VALIDATION();
}
