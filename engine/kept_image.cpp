#include "kept_image.h"

namespace medusa {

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
