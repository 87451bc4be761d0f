// A technique is everything one rendering method brings, in one place: the material type it
// shades and the reader of that material's keys, its run-time options, the bench groups its
// passes belong to, and the object that adds its passes to each frame. The renderer, the scene
// parser, the command line, the overlay and the bench only see this interface; the list of
// techniques (passes/registry.cpp) decides which exist and in what order a frame declares them.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "frame_view.h"
#include "options.h"
#include "params.h"
#include "scene.h"

namespace medusa {

// What a technique gets when a renderer is built: the device, the graph (for render passes
// compatible with its passes), the scene on the GPU and the format of the display image.
struct TechniqueSetup {
    Context& context;
    FrameGraph& graph;
    const GpuScene& scene;
    VkFormat outputFormat;
};

struct ReportLine {
    std::string name;   // "skinDetailScale"
    std::string value;  // "0.389"
};

class Technique {
public:
    virtual ~Technique() = default;
    // Adds the technique's passes for `frame` (in the order they run).
    virtual void declare(FrameGraph& graph, const FrameView& frame) = 0;
    // What the last frame used, for the overlay and the bench (after the frame was executed).
    virtual std::vector<ReportLine> report(const FrameGraph&) const { return {}; }
};

// A named set of a technique's passes whose GPU times the bench and the overlay total. A pass
// says its group with PassBuilder::group(); a technique with one group need not.
struct BenchGroup {
    std::string id;     // "skin.texture-space"
    std::string label;  // "skin texture space"
};

struct TechniqueInfo {
    std::string name;      // "skin"
    std::string material;  // the material type it shades, or "" for none
    // Reads every key of a material of that type (and so validates it); ends with
    // reader.reject_unknown(). Called by the scene parser for every such object.
    std::function<void(const ParamReader&)> readParams;
    std::vector<const Option*> options;
    std::vector<BenchGroup> benchGroups;
    // Builds the per-renderer object; empty for a technique that only declares options (or
    // only a material read by others).
    std::function<std::unique_ptr<Technique>(const TechniqueSetup&)> create;
    // Declared after the MSAA resolve: its passes read FrameView::hdr with one sample per pixel
    // (tone mapping). The others draw into the multisampled targets.
    bool afterResolve = false;
};

using TechniqueList = std::vector<const TechniqueInfo*>;

// The scene format's additions from `techniques`: their material types (with their readers) and
// the options a shot may set.
SceneSchema scene_schema(const TechniqueList& techniques);
// The renderer's own entry, listed beside the techniques where options and bench groups are: the
// frame-wide options (--msaa) and the bench group of its one pass (the MSAA resolve). It has no
// material and creates nothing; it is not in the technique registry.
const TechniqueInfo& frame_info();
// The frame's options, then every option of every technique in registry order.
std::vector<const Option*> all_options(const TechniqueList& techniques);
// The technique (or frame_info()) that declares the bench group `id`, or nullptr.
const TechniqueInfo* technique_of_group(const TechniqueList& techniques, const std::string& id);

}  // namespace medusa
