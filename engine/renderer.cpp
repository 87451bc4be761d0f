#include "renderer.h"

#include <stdexcept>

#include "frame_uniforms.h"
#include "msaa.h"
#include "vk_check.h"

namespace medusa {

Renderer::Renderer(Context& context, FrameGraph& graph, GpuScene& scene, VkFormat outputFormat,
                   const TechniqueList& techniques)
    : context_(context), scene_(scene), outputFormat_(outputFormat), list_(techniques)
{
    const TechniqueSetup setup{context, graph, scene, outputFormat};
    for (const TechniqueInfo* info : techniques)
        if (info->create) entries_.push_back({info, info->create(setup)});
}

Renderer::~Renderer() = default;

void Renderer::build_frame(FrameGraph& graph, const FrameRequest& request)
{
    scene_.use_frame_slot(graph.frame_slot());
    scene_.set_time(request.time);
    scene_.write_frame(make_frame_uniforms(scene_, request.camera, request.width, request.height));

    ImageDesc shadowDesc;
    shadowDesc.format = kDepthFormat;
    shadowDesc.width = shadowDesc.height = kShadowMapSize;
    FrameView frame;
    frame.samples = msaa_samples(request.options, context_);
    ImageDesc hdrDesc;
    hdrDesc.format = kHdrFormat;
    hdrDesc.width = request.width;
    hdrDesc.height = request.height;
    hdrDesc.samples = frame.samples;
    ImageDesc depthDesc = hdrDesc;
    depthDesc.format = kDepthFormat;
    const bool multisampled = frame.samples != VK_SAMPLE_COUNT_1_BIT;

    frame.scene = &scene_;
    frame.camera = request.camera;
    frame.width = request.width;
    frame.height = request.height;
    frame.shadowMap = graph.create("shadow-map", shadowDesc);
    // Cleared by whichever technique draws into them first (technique_registry's order).
    VkClearValue black{}, far{};
    far.depthStencil.depth = 1.0f;
    frame.hdr = graph.create_cleared(multisampled ? "hdr/msaa" : "hdr", hdrDesc, black);
    frame.depth = graph.create_cleared(multisampled ? "depth/msaa" : "depth", depthDesc, far);
    frame.output = request.output;
    frame.options = request.options;
    frame.time = request.time;
    const size_t firstMorph = graph.passes().size();
    frame.geometry = scene_.declare_deformation(graph);
    label_passes(graph, firstMorph, frame_info());

    declare(graph, frame, false);
    if (multisampled) {
        const size_t firstPass = graph.passes().size();
        frame.hdr = add_msaa_resolve(graph, frame.hdr, "hdr");
        label_passes(graph, firstPass, frame_info());
        frame.samples = VK_SAMPLE_COUNT_1_BIT;
        frame.depth = {};  // not resolved: nothing after the scene passes reads depth
    }
    // Looked up once every image the viewer may show exists (the techniques create theirs).
    if (!request.showImage.empty()) frame.shownImage = graph.find(request.showImage);
    declare(graph, frame, true);
}

void Renderer::declare(FrameGraph& graph, const FrameView& frame, bool afterResolve) const
{
    for (const Entry& entry : entries_) {
        if (entry.info->afterResolve != afterResolve) continue;
        const size_t firstPass = graph.passes().size();
        entry.technique->declare(graph, frame);
        label_passes(graph, firstPass, *entry.info);
    }
}

// Every pass a technique declares counts towards one of its bench groups: a pass that names none
// gets the technique's only group; naming another technique's group is a programming error.
void Renderer::label_passes(FrameGraph& graph, size_t firstPass, const TechniqueInfo& info) const
{
    for (size_t p = firstPass; p < graph.passes().size(); ++p) {
        PassDecl& pass = graph.pass(p);
        pass.technique = info.name;
        if (pass.group.empty() && info.benchGroups.size() == 1) pass.group = info.benchGroups[0].id;
        bool known = false;
        for (const BenchGroup& group : info.benchGroups) known |= group.id == pass.group;
        if (!known)
            throw std::logic_error("pass '" + pass.name + "' of technique '" + info.name + "' is in bench group '" +
                                   pass.group + "', which the technique does not declare");
    }
}

Technique* Renderer::technique(const std::string& name) const
{
    for (const Entry& entry : entries_)
        if (entry.info->name == name) return entry.technique.get();
    return nullptr;
}

std::vector<TechniqueReport> Renderer::report(const FrameGraph& graph) const
{
    std::vector<TechniqueReport> reports;
    for (const Entry& entry : entries_) {
        std::vector<ReportLine> lines = entry.technique->report(graph);
        if (!lines.empty()) reports.push_back({entry.info->name, std::move(lines)});
    }
    return reports;
}

ReloadResult reload_shaders(Context& context, FrameGraph& graph, GpuScene& scene, std::unique_ptr<Renderer>& renderer)
{
    VK_CHECK(vkDeviceWaitIdle(context.device()));
    try {
        renderer = std::make_unique<Renderer>(context, graph, scene, renderer->output_format(), renderer->techniques());
    } catch (const InputError& e) {  // ShaderError: a source that does not compile or cannot be read
        return {false, e.what()};
    }
    return {};
}

}  // namespace medusa
