// The key light's shadow map keeps the casters that stand still across frames
// (passes/base/shadow.h): every frame's map must equal the map a fresh renderer draws of the same
// time, with every caster in one pass, whichever casters moved.
#include <string>

#include "skin_frame.h"

using namespace medusa;
using namespace medusa::test;

namespace {

const char* kLight = R"({"type": "directional", "direction": [0.5, -0.7, -0.5], "intensity": 3, "shadow": true})";
const char* kFloor =
    R"({"name": "floor", "mesh": {"generator": "floor", "params": {"size": 4}}, "material": {"type": "standard"}})";
const char* kBall = R"({"name": "ball", "mesh": {"generator": "sphere", "params": {"radius": 0.2}},
    "transform": {"translation": [-0.5, 0.2, 0]}, "material": {"type": "standard"}})";
// Turns about its own centre: its bounding sphere, and so the light's frustum, stay put.
const char* kTurningCrystal = R"({"name": "crystal", "mesh": {"generator": "crystal", "params": {"radius": 0.3}},
    "transform": {"translation": [0.5, 0.3, 0], "rotation": [0, 0, 60]}, "material": {"type": "standard"},
    "animation": {"rotation": {"keys": [[0, [0, 0, 60]], [4, [0, 180, 60]]]}}})";
// Flies off: the scene's bounds, and so the light's frustum, grow with it.
const char* kLeavingBall = R"({"name": "leaving", "mesh": {"generator": "sphere", "params": {"radius": 0.2}},
    "material": {"type": "standard"},
    "animation": {"translation": {"keys": [[0, [0, 0.2, 0]], [4, [6, 0.2, 0]]]}}})";

std::string scene_json(const std::string& objects)
{
    return std::string(R"({"shots": [{"name": "a", "position": [0, 2, 3], "target": [0, 0, 0], "fov": 50}],
        "environment": {"type": "sky", "zenith": [0,0,0], "horizon": [0,0,0], "ground": [0,0,0], "sunIntensity": 0},
        "lights": [)") +
           kLight + R"(], "objects": [)" + objects + "]}";
}

struct ShadowFrames {
    std::string json;
    SkinFrame frame;
    explicit ShadowFrames(std::string scene) : json(std::move(scene)), frame(parse_test_scene(json, "shadow-test.json"))
    {
    }

    std::vector<float> map_at(SkinFrame& f, double time)
    {
        f.time = time;
        return f.render(Camera::from_shot(f.scene.shots[0]), 32, 32, OptionSettings{}, {"shadow-map"})[2].pixels;
    }
    std::vector<float> map_at(double time) { return map_at(frame, time); }
    std::vector<float> fresh_map_at(double time)
    {
        SkinFrame fresh(parse_test_scene(json, "shadow-test.json"));
        return map_at(fresh, time);
    }
    // The passes of the last frame: shadow-still, shadow-copy, shadow.
    std::array<long, 3> passes() const
    {
        return {frame.passes_named("shadow-still"), frame.passes_named("shadow-copy"), frame.passes_named("shadow")};
    }
};

using Passes = std::array<long, 3>;

}  // namespace

TEST_CASE("shadow: the casters that stand still are drawn once, and every frame's map is the map of all casters")
{
    ShadowFrames s(scene_json(std::string(kFloor) + "," + kBall + "," + kTurningCrystal));
    const std::vector<float> first = s.map_at(0.0);
    CHECK(s.passes() == Passes{1, 1, 0});  // the first frame: every caster counts as still
    CHECK(first == s.fresh_map_at(0.0));
    CHECK(s.map_at(0.0) == first);
    CHECK(s.passes() == Passes{0, 1, 0});
    // The crystal turns: the still casters without it are drawn again once, and it over them.
    const std::vector<float> turned = s.map_at(1.0);
    CHECK(s.passes() == Passes{1, 1, 1});
    CHECK(turned != first);
    CHECK(turned == s.fresh_map_at(1.0));
    CHECK(s.map_at(2.0) == s.fresh_map_at(2.0));
    CHECK(s.passes() == Passes{0, 1, 1});
    // It stops: it joins the still casters.
    CHECK(s.map_at(2.0) == s.fresh_map_at(2.0));
    CHECK(s.passes() == Passes{1, 1, 0});
    const std::vector<std::string> listed = s.frame.graph->written_image_names();
    CHECK(std::find(listed.begin(), listed.end(), "shadow-map/still") != listed.end());
    EXPECT_NO_VALIDATION();
}

TEST_CASE("shadow: with no caster standing still the map is drawn whole; a new light frustum redraws the still casters")
{
    SUBCASE("every caster moves")
    {
        ShadowFrames s(scene_json(kTurningCrystal));
        s.map_at(0.0);
        CHECK(s.map_at(1.0) == s.fresh_map_at(1.0));
        CHECK(s.passes() == Passes{0, 0, 1});
    }
    SUBCASE("a caster leaves the scene's bounds")
    {
        ShadowFrames s(scene_json(std::string(kBall) + "," + kLeavingBall));
        s.map_at(0.0);
        s.map_at(1.0);
        // The ball stood still in both frames, but the light's frustum grew.
        CHECK(s.map_at(2.0) == s.fresh_map_at(2.0));
        CHECK(s.passes() == Passes{1, 1, 1});
    }
    EXPECT_NO_VALIDATION();
}
