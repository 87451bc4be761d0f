#include "resources.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <glm/gtc/packing.hpp>

#include "parallel.h"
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

bool is_uint_format(VkFormat format)
{
    return format == VK_FORMAT_R8_UINT || format == VK_FORMAT_R16_UINT || format == VK_FORMAT_R32_UINT ||
           format == VK_FORMAT_R32G32_UINT || format == VK_FORMAT_R32G32B32A32_UINT;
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

// The 8-bit sRGB code of a linear value in [0, 1], rounded to nearest: code k covers the linear
// values from the decoded (k - 0.5) / 255 up to the decoded (k + 0.5) / 255. A search in that
// table instead of a pow() per channel: the pow took most of a texture upload's time.
uint8_t linear_to_srgb8(float v)
{
    static const std::array<float, 255> upper = [] {
        std::array<float, 255> t{};
        for (int k = 0; k < 255; ++k) {
            const double c = (k + 0.5) / 255.0;
            t[k] = float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
        }
        return t;
    }();
    if (!(v > 0.0f)) return 0;  // negative, zero or not a number
    return uint8_t(std::upper_bound(upper.begin(), upper.end(), v) - upper.begin());
}

// Rounds a value clamped to [0, 1] to the nearest of `steps` + 1 codes; not-a-number gives 0.
uint32_t unorm(float v, float steps)
{
    return v > 0.0f ? static_cast<uint32_t>(std::min(v, 1.0f) * steps + 0.5f) : 0;
}

void encode_texel(const ImageData& image, VkFormat format, size_t i, uint8_t* out)
{
    auto channel = [&](int c) -> float {
        if (c < image.channels) return image.pixels[i * image.channels + c];
        if (c == 3) return 1.0f;
        return image.channels == 1 ? image.pixels[i * image.channels] : 0.0f;
    };
    switch (format) {
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
        for (int c = 0; c < 4; ++c)
            out[c] = format == VK_FORMAT_R8G8B8A8_SRGB && c < 3 ? linear_to_srgb8(channel(c))
                                                                : static_cast<uint8_t>(unorm(channel(c), 255.0f));
        break;
    case VK_FORMAT_R16_UNORM: {
        const auto v = static_cast<uint16_t>(unorm(channel(0), 65535.0f));
        std::memcpy(out, &v, 2);
        break;
    }
    case VK_FORMAT_R32_SFLOAT: {
        const float v = channel(0);
        std::memcpy(out, &v, 4);
        break;
    }
    case VK_FORMAT_R16G16B16A16_SFLOAT:
    case VK_FORMAT_R16G16_SFLOAT:
        for (int c = 0; c < (format == VK_FORMAT_R16G16_SFLOAT ? 2 : 4); ++c) {
            const uint16_t h = glm::packHalf1x16(channel(c));
            std::memcpy(out + c * 2, &h, 2);
        }
        break;
    default: break;
    }
}

// Converts linear float pixels (1-4 channels) into the texel bytes of `format` at `out`
// (bytes_per_texel(format) a pixel), rows shared among the cores.
void encode_pixels(const ImageData& image, VkFormat format, uint8_t* out)
{
    constexpr VkFormat kFormats[] = {VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_R8G8B8A8_SRGB,       VK_FORMAT_R16_UNORM,
                                     VK_FORMAT_R32_SFLOAT,     VK_FORMAT_R16G16B16A16_SFLOAT, VK_FORMAT_R16G16_SFLOAT};
    if (std::find(std::begin(kFormats), std::end(kFormats), format) == std::end(kFormats))
        throw std::logic_error("upload_texture: unsupported format");
    const size_t texel = bytes_per_texel(format), width = size_t(image.width);
    parallel_rows(image.height, [&](int y) {
        for (size_t i = size_t(y) * width; i < size_t(y + 1) * width; ++i)
            encode_texel(image, format, i, out + i * texel);
    });
}

// Where each mip level starts in the staging buffer: level by level, a level's layers one after
// another, as one copy region per level reads them; the last entry is the total size.
std::vector<VkDeviceSize> level_offsets(const ImageDesc& desc)
{
    std::vector<VkDeviceSize> offsets{0};
    for (uint32_t level = 0; level < desc.mipLevels; ++level) {
        const VkDeviceSize texels =
            VkDeviceSize(std::max(1u, desc.width >> level)) * std::max(1u, desc.height >> level);
        offsets.push_back(offsets.back() + texels * bytes_per_texel(desc.format) * desc.layers);
    }
    return offsets;
}

// Encodes every mip level of every layer straight into the mapped staging memory.
void stage_mip_chain(const std::vector<const ImageData*>& layers, const ImageDesc& desc,
                     const std::vector<VkDeviceSize>& offsets, uint8_t* staging)
{
    std::vector<ImageData> smaller(layers.size());
    for (uint32_t level = 0; level < desc.mipLevels; ++level) {
        const VkDeviceSize layerBytes = (offsets[level + 1] - offsets[level]) / desc.layers;
        for (size_t i = 0; i < layers.size(); ++i) {
            if (level > 0) smaller[i] = next_mip(level == 1 ? *layers[i] : smaller[i]);
            encode_pixels(level == 0 ? *layers[i] : smaller[i], desc.format, staging + offsets[level] + i * layerBytes);
        }
    }
}

// Copies every staged level into the image and leaves it in SHADER_READ_ONLY_OPTIMAL.
// Upload-time barriers live here, outside the frame's passes.
void record_upload(VkCommandBuffer cmd, const Image& image, VkBuffer staging, const std::vector<VkDeviceSize>& offsets)
{
    const ImageDesc& d = image.desc();
    const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, d.mipLevels, 0, d.layers};
    image_barrier(cmd, image.get(), all, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                  VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    std::vector<VkBufferImageCopy> copies;
    for (uint32_t level = 0; level < d.mipLevels; ++level) {
        VkBufferImageCopy copy{};
        copy.bufferOffset = offsets[level];
        copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, d.layers};
        copy.imageExtent = {std::max(1u, d.width >> level), std::max(1u, d.height >> level), 1};
        copies.push_back(copy);
    }
    vkCmdCopyBufferToImage(cmd, staging, image.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           static_cast<uint32_t>(copies.size()), copies.data());
    image_barrier(cmd, image.get(), all, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                  VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
}

// Makes the image, stages its mip chain and waits for the copy.
Image upload_layers(Context& context, const ImageDesc& desc, const std::string& name,
                    const std::vector<const ImageData*>& layers)
{
    Image image(context, desc, name);
    const std::vector<VkDeviceSize> offsets = level_offsets(desc);
    Buffer staging(context, offsets.back(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
    auto* mapped = static_cast<uint8_t*>(staging.mapped());
    if (!mapped) throw std::logic_error("upload: staging buffer for '" + name + "' is not host-visible");
    stage_mip_chain(layers, desc, offsets, mapped);
    context.submit_and_wait([&](VkCommandBuffer cmd) { record_upload(cmd, image, staging.get(), offsets); });
    return image;
}

}  // namespace

void image_barrier(VkCommandBuffer cmd, VkImage image, VkImageSubresourceRange range, VkImageLayout from,
                   VkImageLayout to, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess)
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

// Made on the CPU rather than by blits: lavapipe compiles a blit shader with LLVM on the first
// blit of a format, which cost 0.1-0.4 s of every start-up.
ImageData next_mip(const ImageData& level)
{
    ImageData out;
    out.name = level.name;
    out.channels = level.channels;
    out.width = std::max(1, level.width / 2);
    out.height = std::max(1, level.height / 2);
    out.pixels.resize(size_t(out.width) * out.height * out.channels);
    struct Tap {
        int lo, hi;
        float t;
    };
    auto tap = [](int dst, int dstSize, int srcSize) {
        const float x = (float(dst) + 0.5f) * float(srcSize) / float(dstSize) - 0.5f;
        const int lo = std::clamp(int(std::floor(x)), 0, srcSize - 1);
        return Tap{lo, std::min(lo + 1, srcSize - 1), std::clamp(x - float(lo), 0.0f, 1.0f)};
    };
    std::vector<Tap> columns(out.width);
    for (int x = 0; x < out.width; ++x) columns[x] = tap(x, out.width, level.width);
    const size_t c = size_t(level.channels), srcRow = size_t(level.width) * c;
    parallel_rows(out.height, [&](int y) {
        const Tap row = tap(y, out.height, level.height);
        const float* r0 = &level.pixels[size_t(row.lo) * srcRow];
        const float* r1 = &level.pixels[size_t(row.hi) * srcRow];
        float* dst = &out.pixels[size_t(y) * out.width * c];
        for (const Tap& col : columns) {
            const size_t lo = size_t(col.lo) * c, hi = size_t(col.hi) * c;
            for (size_t ch = 0; ch < c; ++ch) {
                const float top = r0[lo + ch] + col.t * (r0[hi + ch] - r0[lo + ch]);
                const float bottom = r1[lo + ch] + col.t * (r1[hi + ch] - r1[lo + ch]);
                *dst++ = top + row.t * (bottom - top);
            }
        }
    });
    return out;
}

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
    return upload_layers(context, desc, pixels.name, {&pixels});
}

Image upload_cube(Context& context, const std::array<const ImageData*, 6>& faces)
{
    const int size = faces[0]->width;
    for (const ImageData* face : faces) {
        if (face->width != size || face->height != size)
            throw InputError(face->name + ": cube map faces must be square and of one size (" + std::to_string(size) +
                             ")");
    }
    ImageDesc desc;
    desc.format = VK_FORMAT_R16G16B16A16_SFLOAT;
    desc.width = desc.height = static_cast<uint32_t>(size);
    desc.mipLevels = mip_count(desc.width, desc.height);
    desc.layers = 6;
    desc.cube = true;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    return upload_layers(context, desc, "environment", {faces.begin(), faces.end()});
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
