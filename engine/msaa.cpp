#include "msaa.h"

#include "scene.h"

namespace medusa {

const Option& msaa_option()
{
    static const Option option{
        .name = "msaa",
        .help = "samples per pixel of the screen-space passes (forward, skin composite, boa, crystal, sky), resolved "
                "before tone mapping; 8 where the device has it",
        .kind = OptionKind::Choice,
        .choices = {"1", "4", "8"},
        .defaultValue = "4",
        .sweep = {{"1", "4"}, {}},
    };
    return option;
}

VkSampleCountFlagBits msaa_samples(const OptionValues& options, const Context& context)
{
    const int samples = std::stoi(options.text(msaa_option()));
    const VkPhysicalDeviceLimits& limits = context.properties().limits;
    const VkSampleCountFlags supported = limits.framebufferColorSampleCounts & limits.framebufferDepthSampleCounts;
    if (!(supported & VkSampleCountFlags(samples))) {
        std::string counts;
        for (int n : {1, 2, 4, 8, 16, 32, 64})
            if (supported & VkSampleCountFlags(n)) counts += (counts.empty() ? "" : ", ") + std::to_string(n);
        throw InputError("--msaa " + std::to_string(samples) + ": " + context.device_name() +
                         " supports colour and depth attachments with " + counts + " samples");
    }
    return VkSampleCountFlagBits(samples);
}

ImageRef add_msaa_resolve(FrameGraph& graph, ImageRef source, const std::string& name)
{
    ImageDesc desc = graph.desc(source);
    desc.samples = VK_SAMPLE_COUNT_1_BIT;
    const ImageRef target = graph.create(name, desc);
    graph.add_pass("msaa-resolve")
        .transfer_src(source)
        .transfer_dst(target)
        .group(kMsaaResolveGroup)
        .record(ImageResolve{source, target}, record_image_resolve);
    return target;
}

}  // namespace medusa
