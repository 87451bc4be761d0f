#include "copy_reference.h"

#include <algorithm>
#include <map>

#include "engine/pipeline.h"
#include "statistics.h"

namespace medusa::app {

namespace {

std::string format_name(VkFormat format)
{
    switch (format) {
    case VK_FORMAT_R8G8B8A8_UNORM: return "RGBA8";
    case VK_FORMAT_R8G8B8A8_SRGB: return "RGBA8-sRGB";
    case VK_FORMAT_B8G8R8A8_SRGB: return "BGRA8-sRGB";
    case VK_FORMAT_B8G8R8A8_UNORM: return "BGRA8";
    case VK_FORMAT_R16_SFLOAT: return "R16F";
    case VK_FORMAT_R16G16_SFLOAT: return "RG16F";
    case VK_FORMAT_R16G16B16A16_SFLOAT: return "RGBA16F";
    case VK_FORMAT_R32_SFLOAT: return "R32F";
    case VK_FORMAT_R32_UINT: return "R32UI";
    case VK_FORMAT_R32G32_SFLOAT: return "RG32F";
    case VK_FORMAT_R32G32B32A32_SFLOAT: return "RGBA32F";
    case VK_FORMAT_D32_SFLOAT: return "D32";
    case VK_FORMAT_D24_UNORM_S8_UINT: return "D24S8";
    case VK_FORMAT_D16_UNORM: return "D16";
    default: return "format " + std::to_string(int(format));
    }
}

// Depth targets are timed against a copy into a one-channel float image of their size: a full-
// screen depth write would measure the depth unit rather than the pass's shading. An integer
// target (the skin's triangle ids) against the float format of its size: the copy shader is float.
VkFormat copy_format(VkFormat format)
{
    return is_depth_format(format) || is_uint_format(format) ? VK_FORMAT_R32_SFLOAT : format;
}

struct CopyDraw {
    VkPipeline pipeline;
    VkPipelineLayout layout;
    VkDescriptorSetLayout setLayout;
    VkSampler sampler;
    ImageRef source;
};

void record_copy(PassContext& ctx, const CopyDraw& draw)
{
    const VkDescriptorSet set = ctx.allocate_set(draw.setLayout);
    DescriptorWriter(set).image(0, ctx.view(draw.source), draw.sampler).update(ctx.context.device());
    draw_fullscreen(ctx.cmd, draw.pipeline, draw.layout, set);
}

ImageDesc copy_image_desc(const PassTarget& target, VkFormat format, VkSampleCountFlagBits samples)
{
    ImageDesc desc;
    desc.format = format;
    desc.width = target.width;
    desc.height = target.height;
    desc.samples = samples;
    return desc;
}

}  // namespace

std::vector<CopyReference> measure_copies(Context& context, const std::vector<PassTarget>& targets, int frames)
{
    std::vector<PassTarget> distinct;
    for (const PassTarget& t : targets)
        if (t.valid() && std::find(distinct.begin(), distinct.end(), t) == distinct.end()) distinct.push_back(t);
    std::sort(distinct.begin(), distinct.end());

    FrameGraph graph(context);
    DescriptorSetLayoutHandle setLayout = create_set_layout(context, {sampler_binding(0)});
    PipelineLayoutHandle layout = create_pipeline_layout(context, {setLayout});
    SamplerHandle sampler = create_sampler(context, SamplerKind::NearestClamp);
    std::map<std::pair<VkFormat, VkSampleCountFlagBits>, PipelineHandle> pipelines;
    for (const PassTarget& t : distinct) {
        const auto key = std::make_pair(copy_format(t.format), t.samples);
        if (pipelines.count(key)) continue;
        GraphicsPipelineDesc desc = fullscreen_pipeline_desc(
            "common/copy.frag", layout, graph.compatible_render_pass({key.first}, VK_FORMAT_UNDEFINED, key.second));
        desc.samples = key.second;
        pipelines[key] = create_graphics_pipeline(context, desc);
    }

    std::vector<std::vector<double>> ms(distinct.size());
    for (int frame = 0; frame < frames + 1; ++frame) {  // the first frame warms up
        graph.begin_frame();
        for (size_t i = 0; i < distinct.size(); ++i) {
            const PassTarget& t = distinct[i];
            const VkFormat format = copy_format(t.format);
            const std::string name = "copy-" + std::to_string(i);
            const ImageRef source = graph.create(name + "-source", copy_image_desc(t, format, VK_SAMPLE_COUNT_1_BIT));
            const ImageRef target = graph.create(name + "-target", copy_image_desc(t, format, t.samples));
            graph.add_pass(name + "-fill").color(source, LoadOp::Clear, glm::vec4(0.25f));
            CopyDraw draw{pipelines.at({format, t.samples}), layout, setLayout, sampler, source};
            graph.add_pass(name).sample(source).color(target, LoadOp::DontCare).record(draw, record_copy);
        }
        context.submit_and_wait([&](VkCommandBuffer cmd) { graph.execute(cmd); });
        const std::vector<PassTiming> timings = graph.read_timings();
        if (frame == 0) continue;
        for (const PassTiming& timing : timings)
            for (size_t i = 0; i < distinct.size(); ++i)
                if (timing.name == "copy-" + std::to_string(i)) ms[i].push_back(timing.gpuMs);
    }

    std::vector<CopyReference> copies;
    for (size_t i = 0; i < distinct.size(); ++i)
        copies.push_back({distinct[i], copy_format(distinct[i].format), median(ms[i])});
    return copies;
}

const CopyReference* copy_for(const std::vector<CopyReference>& copies, const PassTarget& target)
{
    for (const CopyReference& copy : copies)
        if (copy.target == target) return &copy;
    return nullptr;
}

std::string describe(const PassTarget& target)
{
    if (!target.valid()) return "-";
    std::string text =
        std::to_string(target.width) + "x" + std::to_string(target.height) + " " + format_name(target.format);
    if (target.samples != VK_SAMPLE_COUNT_1_BIT) text += " x" + std::to_string(int(target.samples));
    return text;
}

}  // namespace medusa::app
