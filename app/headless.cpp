#include "app.h"

#include <cstdio>

#include "engine/vk_check.h"

namespace medusa::app {

std::optional<float> parse_detail_scale(const std::string& text)
{
    if (text == "auto") return std::nullopt;
    size_t used = 0;
    float value = 0.0f;
    try {
        value = std::stof(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || !(value > 0.0f && value <= 1.0f))
        throw InputError("--detail-scale: '" + text + "' is neither 'auto' nor a number in (0, 1]");
    return value;
}

FrameOptions frame_options(const CommonOptions& options)
{
    FrameOptions frame;
    frame.detailScale = parse_detail_scale(options.detailScale);
    frame.bumpForm = options.bumpForm;
    frame.exactFresnel = options.exactFresnel;
    frame.skinSeamMask = options.skinSeamMask;
    return frame;
}

Headless::Headless(const CommonOptions& options, uint32_t width, uint32_t height)
    : scene_(load_scene(options.scene)), width_(width), height_(height)
{
    const size_t shot = find_shot(scene_, options.shot);
    camera = Camera::from_shot(scene_.shots[shot]);
    frameOptions = frame_options(options);
    frameOptions.shotDetailScale = scene_.shots[shot].skinDetailScale;

    ContextOptions contextOptions;
    contextOptions.validation = options.validation;
    contextOptions.deviceName = options.device;
    context_ = std::make_unique<Context>(contextOptions);
    gpuScene_ = std::make_unique<GpuScene>(*context_, scene_);
    graph_ = std::make_unique<FrameGraph>(*context_);
    renderer_ = std::make_unique<Renderer>(*context_, *graph_, *gpuScene_, VK_FORMAT_R8G8B8A8_SRGB);

    ImageDesc desc;
    desc.format = VK_FORMAT_R8G8B8A8_SRGB;
    desc.width = width;
    desc.height = height;
    desc.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    output_ = std::make_unique<Image>(*context_, desc, "output");
    readback_ =
        std::make_unique<Buffer>(*context_, VkDeviceSize(width) * height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);

    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = context_->queue_family();
    VkCommandPool pool;
    VK_CHECK(vkCreateCommandPool(context_->device(), &poolInfo, nullptr, &pool));
    pool_ = CommandPoolHandle(context_->device(), pool);
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = pool;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    VK_CHECK(vkAllocateCommandBuffers(context_->device(), &alloc, &cmd_));
    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fence;
    VK_CHECK(vkCreateFence(context_->device(), &fenceInfo, nullptr, &fence));
    fence_ = FenceHandle(context_->device(), fence);
}

Headless::~Headless()
{
    if (context_) vkDeviceWaitIdle(context_->device());
}

Headless::FrameResult Headless::render(bool dumpPasses)
{
    graph_->begin_frame();
    graph_->set_dump(dumpPasses);
    const ImageRef output = graph_->import(*output_, ImportOptions{true});
    renderer_->build_frame(*graph_, camera, width_, height_, output, frameOptions);
    graph_->add_pass("readback").transfer_src(output).record([this, output](PassContext& ctx) {
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {width_, height_, 1};
        vkCmdCopyImageToBuffer(ctx.cmd, ctx.image(output), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_->get(), 1,
                               &region);
    });

    VK_CHECK(vkResetCommandBuffer(cmd_, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd_, &begin));
    graph_->execute(cmd_);
    VK_CHECK(vkEndCommandBuffer(cmd_));

    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd_;
    const VkFence fence = fence_;
    VK_CHECK(vkResetFences(context_->device(), 1, &fence));
    const auto start = std::chrono::steady_clock::now();
    VK_CHECK(vkQueueSubmit(context_->queue(), 1, &submit, fence));
    VK_CHECK(vkWaitForFences(context_->device(), 1, &fence, VK_TRUE, UINT64_MAX));
    const auto end = std::chrono::steady_clock::now();

    FrameResult result;
    result.passes = graph_->read_timings();
    result.wallMs = std::chrono::duration<double, std::milli>(end - start).count();
    return result;
}

ImageData Headless::pixels(bool linear) const
{
    ImageData image;
    image.name = "frame";
    image.width = static_cast<int>(width_);
    image.height = static_cast<int>(height_);
    image.channels = 4;
    const auto* bytes = static_cast<const uint8_t*>(readback_->mapped());
    image.pixels.resize(size_t(width_) * height_ * 4);
    for (size_t i = 0; i < image.pixels.size(); ++i) {
        float v = bytes[i] / 255.0f;
        if (linear && i % 4 != 3) v = v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
        image.pixels[i] = v;
    }
    return image;
}

int finish(int code, bool validation)
{
    if (!validation) return code;
    const uint32_t messages = Context::validation_messages();
    if (messages > 0) {
        std::fprintf(stderr, "medusa: validation reported %u message(s)\n", messages);
        return code == kOk ? kValidation : code;
    }
    return code;
}

}  // namespace medusa::app
