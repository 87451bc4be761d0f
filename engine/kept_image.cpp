#include "kept_image.h"

namespace medusa {

const Option& keep_option()
{
    static const Option option{
        .name = "keep-across-frames",
        .help = "keep the images that depend only on what did not change since the frame before (the skin's facial "
                "maps, triangle ids and geometry, the key light's map of the casters that stand still) or draw them "
                "again in every frame (off)",
        .kind = OptionKind::Toggle,
        .defaultValue = "on",
        .sweep = {{"on", "off"}, {}},  // every pass: the kept passes belong to several groups
    };
    return option;
}

bool keeps_across_frames(const OptionValues& options)
{
    return options.toggle(keep_option());
}

Image kept_image(Context& context, VkFormat format, uint32_t size, const std::string& name)
{
    ImageDesc desc;
    desc.format = format;
    desc.width = desc.height = size;
    desc.usage =
        VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
        (is_depth_format(format) ? VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT : VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT);
    return Image(context, desc, name);
}

ImageRef import_kept_image(FrameGraph& graph, const Image& image, bool current)
{
    ImportOptions options;
    options.discard = !current;
    options.listed = true;
    return graph.import(image, options);
}

}  // namespace medusa
