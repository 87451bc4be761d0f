// A scene on the GPU with the techniques a skin frame needs (shadow, standard, bump, skin), and
// frames of it rendered at one sample per pixel and read back: the skin tests' common fixture.
#pragma once

#include <algorithm>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "harness.h"

#include "engine/msaa.h"
#include "engine/renderer.h"
#include "passes/base/forward.h"
#include "passes/base/shadow.h"
#include "passes/bump/bump.h"
#include "passes/registry.h"
#include "passes/skin/skin.h"
#include "passes/skin/detail_scale.h"
#include "passes/skin/skin_profile.h"

namespace medusa::test {

inline Scene parse_test_scene(const std::string& json, const std::string& name)
{
    return parse_scene(json, name, scene_schema(technique_registry()));
}

using OptionSettings = std::vector<std::pair<const Option*, std::string>>;

struct SkinFrame {
    Scene scene;
    std::unique_ptr<GpuScene> gpuScene;
    std::unique_ptr<FrameGraph> graph;
    std::unique_ptr<Renderer> renderer;
    const TechniqueList techniques = {&shadow_technique(), &standard_technique(), &bump_technique(), &skin_technique()};
    double time = 0.0;  // the sequence time frames are rendered at (animated objects)

    explicit SkinFrame(Scene s, uint32_t textureSize = kSkinTextureSize) : scene(std::move(s))
    {
        gpuScene = std::make_unique<GpuScene>(gpu(), scene);
        graph = std::make_unique<FrameGraph>(gpu());
        renderer = std::make_unique<Renderer>(gpu(), *graph, *gpuScene, VK_FORMAT_R8G8B8A8_SRGB, techniques);
        skin().set_texture_size(textureSize);
    }
    SkinTechnique& skin() { return dynamic_cast<SkinTechnique&>(*renderer->technique("skin")); }
    // How many passes of the last frame have this name.
    long passes_named(const std::string& name) const
    {
        return std::count_if(graph->passes().begin(), graph->passes().end(),
                             [&](const PassDecl& p) { return p.name == name; });
    }

    // One frame with `settings` over the defaults (one sample per pixel, so that the depth can be
    // read back); returns hdr, depth, then the images named `extra`.
    std::vector<ImageData> render(const Camera& camera, uint32_t w, uint32_t h, const OptionSettings& settings,
                                  const std::vector<std::string>& extra = {})
    {
        return run_frame(*graph, [&](FrameGraph& g) {
            FrameRequest request{camera, w, h, {}, OptionValues(all_options(techniques)), ""};
            request.options.set(msaa_option(), "1");
            request.time = time;
            for (const auto& [option, value] : settings) request.options.set(*option, value);
            renderer->build_frame(g, request);
            std::vector<ImageRef> out{g.find("hdr"), g.find("depth")};
            for (const std::string& name : extra) out.push_back(g.find(name));
            return out;
        });
    }
    std::vector<ImageData> render(const Camera& camera, uint32_t w, uint32_t h, float detailScale,
                                  const std::vector<std::string>& extra = {})
    {
        return render(camera, w, h, {{&detail_scale_option(), std::to_string(detailScale)}}, extra);
    }
};

}  // namespace medusa::test
