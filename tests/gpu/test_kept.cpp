// --keep-across-frames (engine/kept_image.h): with it off, every image a technique keeps across
// frames is drawn again in every frame, and the frame is the same as with it on.
#include <string>

#include "skin_frame.h"

#include "engine/kept_image.h"

using namespace medusa;
using namespace medusa::test;

namespace {

const char* kScene = R"({"shots": [{"name": "a", "position": [0, 0.6, 1.6], "target": [0, 0.2, 0], "fov": 45}],
    "environment": {"type": "sky", "zenith": [0,0,0], "horizon": [0,0,0], "ground": [0,0,0], "sunIntensity": 0},
    "lights": [{"type": "directional", "direction": [0.5, -0.7, -0.5], "intensity": 3, "shadow": true}],
    "objects": [
      {"name": "floor", "mesh": {"generator": "floor", "params": {"size": 4}}, "material": {"type": "standard"}},
      {"name": "bust", "mesh": {"generator": "bust"}, "material": {"type": "skin"}}]})";

// The kept passes of the last frame, in this order.
const std::vector<std::string> kKeptPasses = {"skin-shadow/bust", "skin-triangles/bust", "skin-geometry/bust",
                                              "shadow-still"};

std::vector<long> kept_passes(const SkinFrame& frame)
{
    std::vector<long> counts;
    for (const std::string& name : kKeptPasses) counts.push_back(frame.passes_named(name));
    return counts;
}

}  // namespace

TEST_CASE("kept images: with --keep-across-frames off every kept pass runs in every frame, and the frame is the same")
{
    SkinFrame frame(parse_test_scene(kScene, "kept-test.json"), 128);
    const Camera camera = Camera::from_shot(frame.scene.shots[0]);
    auto render = [&](const char* keep) {
        return frame.render(camera, 64, 48, OptionSettings{{&keep_option(), keep}})[0].pixels;
    };
    const std::vector<float> first = render("on");
    CHECK(kept_passes(frame) == std::vector<long>{1, 1, 1, 1});
    CHECK(render("on") == first);
    CHECK(kept_passes(frame) == std::vector<long>{0, 0, 0, 0});
    CHECK(frame.passes_named("shadow-copy") == 1);
    for (int i = 0; i < 2; ++i) {
        CHECK(render("off") == first);
        // The key light's map: every caster in one pass, no kept map and no copy.
        CHECK(kept_passes(frame) == std::vector<long>{1, 1, 1, 0});
        CHECK(frame.passes_named("shadow") == 1);
        CHECK(frame.passes_named("shadow-copy") == 0);
    }
    // Back on: what the last frames drew is current.
    CHECK(render("on") == first);
    CHECK(kept_passes(frame) == std::vector<long>{0, 0, 0, 0});
    EXPECT_NO_VALIDATION();
}
