#include "resources.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <glm/gtc/packing.hpp>

#include "vk_check.h"

namespace medusa {

Buffer::Buffer(Context& context, VkDeviceSize size, VkBufferUsageFlags usage, bool hostVisible)
    : allocator_(&context.allocator()), size_(size)
{
    if (size == 0) throw std::logic_error("Buffer: size 0 (VkBufferCreateInfo::size must be greater than 0)");
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    VkBuffer raw;
    VK_CHECK(vkCreateBuffer(context.device(), &info, nullptr, &raw));
    buffer_ = BufferHandle(context.device(), raw);
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(context.device(), raw, &req);
    const VkMemoryPropertyFlags props = hostVisible
                                            ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                                            : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
    allocation_ = allocator_->allocate(req, props);
    if (hostVisible && !allocation_.mapped) throw std::runtime_error("no host-visible memory for a buffer");
    VK_CHECK(vkBindBufferMemory(context.device(), raw, allocation_.memory, allocation_.offset));
}

Buffer::~Buffer()
{
    buffer_.reset();
    if (allocator_) allocator_->free(allocation_);
}

Buffer::Buffer(Buffer&& other) noexcept
    : allocator_(std::exchange(other.allocator_, nullptr)), buffer_(std::move(other.buffer_)),
      allocation_(std::exchange(other.allocation_, Allocation{})), size_(other.size_)
{
}

Buffer& Buffer::operator=(Buffer&& other) noexcept
{
    if (this != &other) {
        buffer_.reset();
        if (allocator_) allocator_->free(allocation_);
        allocator_ = std::exchange(other.allocator_, nullptr);
        buffer_ = std::move(other.buffer_);
        allocation_ = std::exchange(other.allocation_, Allocation{});
        size_ = other.size_;
    }
    return *this;
}

void Buffer::write(const void* data, VkDeviceSize bytes, VkDeviceSize offset)
{
    if (!allocation_.mapped || offset + bytes > size_) throw std::logic_error("Buffer::write out of range or unmapped");
    if (bytes == 0) return;  // memcpy from a possibly null pointer is undefined even for 0 bytes
    std::memcpy(static_cast<char*>(allocation_.mapped) + offset, data, bytes);
}

bool is_depth_format(VkFormat format)
{
    return format == VK_FORMAT_D32_SFLOAT || format == VK_FORMAT_D16_UNORM || format == VK_FORMAT_D24_UNORM_S8_UINT ||
           format == VK_FORMAT_D32_SFLOAT_S8_UINT;
}

VkImageAspectFlags aspect_of(VkFormat format)
{
    return is_depth_format(format) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
}

uint32_t bytes_per_texel(VkFormat format)
{
    switch (format) {
    case VK_FORMAT_R8_UNORM: return 1;
    case VK_FORMAT_R16_UNORM:
    case VK_FORMAT_R16_SFLOAT:
    case VK_FORMAT_D16_UNORM: return 2;
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_SRGB:
    case VK_FORMAT_R16G16_SFLOAT:
    case VK_FORMAT_R32_SFLOAT:
    case VK_FORMAT_R32_UINT:
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_B10G11R11_UFLOAT_PACK32: return 4;
    case VK_FORMAT_R16G16B16A16_SFLOAT:
    case VK_FORMAT_R32G32_SFLOAT: return 8;
    case VK_FORMAT_R32G32B32A32_SFLOAT: return 16;
    default: throw std::logic_error("bytes_per_texel: unsupported format " + std::to_string(format));
    }
}

Image::Image(Context& context, const ImageDesc& desc, const std::string& name)
    : allocator_(&context.allocator()), desc_(desc), name_(name)
{
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.flags = desc.cube ? VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT : 0;
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = desc.format;
    info.extent = {desc.width, desc.height, 1};
    info.mipLevels = desc.mipLevels;
    info.arrayLayers = desc.layers;
    info.samples = desc.samples;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = desc.usage;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImage raw;
    VK_CHECK(vkCreateImage(context.device(), &info, nullptr, &raw));
    image_ = ImageHandle(context.device(), raw);
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(context.device(), raw, &req);
    allocation_ = allocator_->allocate(req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    VK_CHECK(vkBindImageMemory(context.device(), raw, allocation_.memory, allocation_.offset));

    VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    viewInfo.image = raw;
    viewInfo.viewType =
        desc.cube ? VK_IMAGE_VIEW_TYPE_CUBE : (desc.layers > 1 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D);
    viewInfo.format = desc.format;
    viewInfo.subresourceRange = {aspect_of(desc.format), 0, desc.mipLevels, 0, desc.layers};
    VkImageView view;
    VK_CHECK(vkCreateImageView(context.device(), &viewInfo, nullptr, &view));
    view_ = ImageViewHandle(context.device(), view);
}

Image::~Image()
{
    view_.reset();
    image_.reset();
    if (allocator_) allocator_->free(allocation_);
}

Image::Image(Image&& other) noexcept
    : allocator_(std::exchange(other.allocator_, nullptr)), image_(std::move(other.image_)),
      view_(std::move(other.view_)), allocation_(std::exchange(other.allocation_, Allocation{})), desc_(other.desc_),
      name_(std::move(other.name_))
{
}

Image& Image::operator=(Image&& other) noexcept
{
    if (this != &other) {
        view_.reset();
        image_.reset();
        if (allocator_) allocator_->free(allocation_);
        allocator_ = std::exchange(other.allocator_, nullptr);
        image_ = std::move(other.image_);
        view_ = std::move(other.view_);
        allocation_ = std::exchange(other.allocation_, Allocation{});
        desc_ = other.desc_;
        name_ = std::move(other.name_);
    }
    return *this;
}

namespace {

uint32_t mip_count(uint32_t width, uint32_t height)
{
    return 1 + static_cast<uint32_t>(std::floor(std::log2(std::max(width, height))));
}

// Converts linear float pixels (1-4 channels) into the texel bytes of `format`.
std::vector<uint8_t> encode_pixels(const ImageData& image, VkFormat format)
{
    const size_t count = static_cast<size_t>(image.width) * image.height;
    const uint32_t texel = bytes_per_texel(format);
    std::vector<uint8_t> out(count * texel);
    auto channel = [&](size_t i, int c) -> float {
        if (c < image.channels) return image.pixels[i * image.channels + c];
        if (c == 3) return 1.0f;
        return image.channels == 1 ? image.pixels[i * image.channels] : 0.0f;
    };
    auto to_srgb = [](float v) {
        v = std::clamp(v, 0.0f, 1.0f);
        return v <= 0.0031308f ? v * 12.92f : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
    };
    for (size_t i = 0; i < count; ++i) {
        switch (format) {
        case VK_FORMAT_R8G8B8A8_UNORM:
        case VK_FORMAT_R8G8B8A8_SRGB:
            for (int c = 0; c < 4; ++c) {
                float v = channel(i, c);
                if (format == VK_FORMAT_R8G8B8A8_SRGB && c < 3) v = to_srgb(v);
                out[i * 4 + c] = static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
            }
            break;
        case VK_FORMAT_R16_UNORM: {
            const uint16_t v = static_cast<uint16_t>(std::lround(std::clamp(channel(i, 0), 0.0f, 1.0f) * 65535.0f));
            std::memcpy(&out[i * 2], &v, 2);
            break;
        }
        case VK_FORMAT_R32_SFLOAT: {
            const float v = channel(i, 0);
            std::memcpy(&out[i * 4], &v, 4);
            break;
        }
        case VK_FORMAT_R16G16B16A16_SFLOAT:
            for (int c = 0; c < 4; ++c) {
                const uint16_t h = glm::packHalf1x16(channel(i, c));
                std::memcpy(&out[i * 8 + c * 2], &h, 2);
            }
            break;
        case VK_FORMAT_R16G16_SFLOAT:
            for (int c = 0; c < 2; ++c) {
                const uint16_t h = glm::packHalf1x16(channel(i, c));
                std::memcpy(&out[i * 4 + c * 2], &h, 2);
            }
            break;
        default: throw std::logic_error("upload_texture: unsupported format");
        }
    }
    return out;
}

void barrier(VkCommandBuffer cmd, VkImage image, VkImageSubresourceRange range, VkImageLayout from, VkImageLayout to,
             VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
             VkAccessFlags2 dstAccess)
{
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = srcStage;
    b.srcAccessMask = srcAccess;
    b.dstStageMask = dstStage;
    b.dstAccessMask = dstAccess;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = range;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = 1;
    dep.pImageMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd, &dep);
}

// Copies staged layers into mip 0, builds the mip chain by blits and leaves every level in
// SHADER_READ_ONLY_OPTIMAL. Upload-time barriers live here, outside the frame's passes.
void record_upload(VkCommandBuffer cmd, const Image& image, VkBuffer staging, VkDeviceSize layerBytes)
{
    const ImageDesc& d = image.desc();
    const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, d.mipLevels, 0, d.layers};
    barrier(cmd, image.get(), all, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
            VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    std::vector<VkBufferImageCopy> copies;
    for (uint32_t layer = 0; layer < d.layers; ++layer) {
        VkBufferImageCopy copy{};
        copy.bufferOffset = layer * layerBytes;
        copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, layer, 1};
        copy.imageExtent = {d.width, d.height, 1};
        copies.push_back(copy);
    }
    vkCmdCopyBufferToImage(cmd, staging, image.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           static_cast<uint32_t>(copies.size()), copies.data());
    int32_t w = static_cast<int32_t>(d.width), h = static_cast<int32_t>(d.height);
    for (uint32_t level = 1; level < d.mipLevels; ++level) {
        const VkImageSubresourceRange src{VK_IMAGE_ASPECT_COLOR_BIT, level - 1, 1, 0, d.layers};
        barrier(cmd, image.get(), src, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                VK_ACCESS_2_TRANSFER_READ_BIT);
        VkImageBlit blit{};
        blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level - 1, 0, d.layers};
        blit.srcOffsets[1] = {w, h, 1};
        w = std::max(1, w / 2);
        h = std::max(1, h / 2);
        blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, d.layers};
        blit.dstOffsets[1] = {w, h, 1};
        vkCmdBlitImage(cmd, image.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image.get(),
                       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
        barrier(cmd, image.get(), src, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                VK_PIPELINE_STAGE_2_TRANSFER_BIT, 0, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    }
    const VkImageSubresourceRange last{VK_IMAGE_ASPECT_COLOR_BIT, d.mipLevels - 1, 1, 0, d.layers};
    barrier(cmd, image.get(), last, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
            VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
            VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
}

}  // namespace

Image upload_texture(Context& context, const ImageData& pixels, VkFormat format, bool mipmapped)
{
    if (pixels.width <= 0 || pixels.height <= 0 ||
        pixels.pixels.size() != size_t(pixels.width) * pixels.height * pixels.channels)
        throw std::logic_error("upload_texture: inconsistent image '" + pixels.name + "'");
    ImageDesc desc;
    desc.format = format;
    desc.width = static_cast<uint32_t>(pixels.width);
    desc.height = static_cast<uint32_t>(pixels.height);
    desc.mipLevels = mipmapped ? mip_count(desc.width, desc.height) : 1;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    Image image(context, desc, pixels.name);
    const std::vector<uint8_t> bytes = encode_pixels(pixels, format);
    Buffer staging(context, bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
    staging.write(bytes.data(), bytes.size());
    context.submit_and_wait([&](VkCommandBuffer cmd) { record_upload(cmd, image, staging.get(), bytes.size()); });
    return image;
}

Image upload_cube(Context& context, const std::array<const ImageData*, 6>& faces)
{
    const int size = faces[0]->width;
    std::vector<uint8_t> bytes;
    for (const ImageData* face : faces) {
        if (face->width != size || face->height != size)
            throw InputError(face->name + ": cube map faces must be square and of one size (" + std::to_string(size) +
                             ")");
        const std::vector<uint8_t> faceBytes = encode_pixels(*face, VK_FORMAT_R16G16B16A16_SFLOAT);
        bytes.insert(bytes.end(), faceBytes.begin(), faceBytes.end());
    }
    ImageDesc desc;
    desc.format = VK_FORMAT_R16G16B16A16_SFLOAT;
    desc.width = desc.height = static_cast<uint32_t>(size);
    desc.mipLevels = mip_count(desc.width, desc.height);
    desc.layers = 6;
    desc.cube = true;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    Image image(context, desc, "environment");
    Buffer staging(context, bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
    staging.write(bytes.data(), bytes.size());
    context.submit_and_wait([&](VkCommandBuffer cmd) { record_upload(cmd, image, staging.get(), bytes.size() / 6); });
    return image;
}

SamplerHandle create_sampler(Context& context, SamplerKind kind)
{
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = info.minFilter = kind == SamplerKind::NearestClamp ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
    info.mipmapMode =
        kind == SamplerKind::NearestClamp ? VK_SAMPLER_MIPMAP_MODE_NEAREST : VK_SAMPLER_MIPMAP_MODE_LINEAR;
    const bool repeat = kind == SamplerKind::LinearRepeat || kind == SamplerKind::TrilinearAnisoRepeat;
    info.addressModeU = info.addressModeV = info.addressModeW =
        repeat ? VK_SAMPLER_ADDRESS_MODE_REPEAT : VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    info.maxLod = VK_LOD_CLAMP_NONE;
    if (kind == SamplerKind::TrilinearAnisoRepeat) {
        info.anisotropyEnable = VK_TRUE;
        info.maxAnisotropy = std::min(8.0f, context.properties().limits.maxSamplerAnisotropy);
    }
    if (kind == SamplerKind::ShadowCompare) {
        info.compareEnable = VK_TRUE;
        info.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
        info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
        info.borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE;
        info.maxLod = 0.0f;
    }
    if (kind == SamplerKind::NearestClamp) info.maxLod = 0.0f;
    VkSampler sampler;
    VK_CHECK(vkCreateSampler(context.device(), &info, nullptr, &sampler));
    return SamplerHandle(context.device(), sampler);
}

}  // namespace medusa
