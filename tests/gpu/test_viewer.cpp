// The demo's image viewer: the tone-mapping pass shows any image the frame lists
// (FrameGraph::written_image_names) instead of the scene, whatever its format.
#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include "harness.h"

#include "engine/renderer.h"
#include "passes/registry.h"

using namespace medusa;
using namespace medusa::test;

namespace {

// The default scene with every technique, rendered at 64x36 into an sRGB output.
struct ViewerFrame {
    Scene scene =
        load_scene(std::filesystem::path(MEDUSA_SOURCE_DIR) / "scenes/medusa.json", scene_schema(technique_registry()));
    GpuScene gpuScene{gpu(), scene};
    FrameGraph graph{gpu()};
    Renderer renderer{gpu(), graph, gpuScene, VK_FORMAT_R8G8B8A8_SRGB, technique_registry()};

    // Declares a frame that shows `image` ("" for the scene); `inspect` sees the declared graph.
    ImageData show(const std::string& image, const std::function<void(FrameGraph&)>& inspect = {})
    {
        return run_frame(graph, [&](FrameGraph& g) {
            ImageDesc desc;
            desc.format = VK_FORMAT_R8G8B8A8_SRGB;
            desc.width = 64;
            desc.height = 36;
            const ImageRef output = g.create("output", desc);
            renderer.build_frame(g, FrameRequest{Camera::from_shot(scene.shots[0]), 64, 36, output,
                                                 OptionValues(all_options(technique_registry())), image});
            if (inspect) inspect(g);
            return std::vector<ImageRef>{output};
        })[0];
    }
};

}  // namespace

TEST_CASE("viewer: the tone mapping samples a texture-space image the skin technique creates")
{
    ViewerFrame frame;
    frame.show("skin/irradiance/bust", [](FrameGraph& g) {
        const PassDecl& tonemap = g.passes().back();
        REQUIRE(tonemap.name == "tonemap");
        bool shown = false;
        for (const ImageUse& use : tonemap.uses) shown |= use.image.index == g.find("skin/irradiance/bust").index;
        CHECK(shown);
    });
    EXPECT_NO_VALIDATION();
}

TEST_CASE("viewer: an image of every format the default frame lists is shown, without a validation message")
{
    ViewerFrame frame;
    frame.show("");
    std::map<VkFormat, std::string> oneOfEach;
    for (const std::string& name :
         frame.graph.written_image_names())  // the output is this test's (the demo's is imported)
        if (name != "output") oneOfEach.try_emplace(frame.graph.desc(frame.graph.find(name)).format, name);
    // The HDR targets, the skin's stretch and entry maps, depth, and the triangle ids at least.
    CHECK(oneOfEach.size() >= 5);
    CHECK(oneOfEach.count(VK_FORMAT_R32_UINT) == 1);
    CHECK(oneOfEach.count(VK_FORMAT_D32_SFLOAT) == 1);
    for (const auto& [format, name] : oneOfEach) {
        INFO(name << " (VkFormat " << int(format) << ")");
        const ImageData shown = frame.show(name);
        bool lit = false;
        for (float v : shown.pixels) lit |= v > 0.0f;
        CHECK(lit);
        CHECK(Context::validation_messages() == 0u);
    }
    EXPECT_NO_VALIDATION();
}
