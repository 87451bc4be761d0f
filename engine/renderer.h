// Builds each frame from the registered techniques: writes the frame uniforms, creates the
// frame's shared targets (shadow map, HDR, depth; the last two with --msaa samples per pixel) and
// lets every technique declare its passes, in the list's order; then resolves the HDR target to
// one sample per pixel, the image named "hdr", for the techniques that come after the resolve
// (tone mapping). One core for the three entry points; they differ only in the output image and
// what they do with it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "technique.h"

namespace medusa {

// What one frame is asked for.
struct FrameRequest {
    Camera camera;
    uint32_t width = 0;
    uint32_t height = 0;
    ImageRef output;        // the display image, in the renderer's output format
    OptionValues options;   // every technique's options
    std::string showImage;  // the demo's viewer: show this graph image instead of the frame ("" = none)
    double time = 0.0;      // sequence time: where every animated object is (GpuScene::set_time)
};

struct TechniqueReport {
    std::string technique;
    std::vector<ReportLine> lines;
};

class Renderer {
public:
    // Creates every technique of `techniques` for `scene` (the ones with passes).
    Renderer(Context& context, FrameGraph& graph, GpuScene& scene, VkFormat outputFormat,
             const TechniqueList& techniques);
    ~Renderer();

    // Declares every pass of one frame into `graph` (after its begin_frame()).
    void build_frame(FrameGraph& graph, const FrameRequest& request);
    // What each technique reports of the last frame (after it was executed).
    std::vector<TechniqueReport> report(const FrameGraph& graph) const;
    const TechniqueList& techniques() const { return list_; }
    // The renderer's object of the technique named `name` (nullptr when it has none): for tests
    // and tools that need a technique's own switches.
    Technique* technique(const std::string& name) const;
    VkFormat output_format() const { return outputFormat_; }

private:
    struct Entry {
        const TechniqueInfo* info;
        std::unique_ptr<Technique> technique;
    };
    void declare(FrameGraph& graph, const FrameView& frame, bool afterResolve) const;
    void label_passes(FrameGraph& graph, size_t firstPass, const TechniqueInfo& info) const;

    Context& context_;
    GpuScene& scene_;
    VkFormat outputFormat_;
    TechniqueList list_;
    std::vector<Entry> entries_;
};

// The outcome of reload_shaders(): `message` is the compile error ("file:line: ...") when it failed.
struct ReloadResult {
    bool ok = true;
    std::string message;
};

// Shader hot reload: waits for the device, then creates a new renderer like `renderer` (its
// techniques compile every shader from disk and build their pipelines in their constructors) and
// replaces `renderer` with it. On a compile error `renderer` is kept, pipelines and all.
ReloadResult reload_shaders(Context& context, FrameGraph& graph, GpuScene& scene, std::unique_ptr<Renderer>& renderer);

}  // namespace medusa
