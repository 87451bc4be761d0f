// Buffers, images and samplers with their memory; texture uploads through a staging buffer.
#pragma once

#include <cstdint>
#include <string>

#include <vulkan/vulkan.h>

#include "context.h"
#include "handle.h"
#include "scene.h"

namespace medusa {

class Buffer {
public:
    Buffer() = default;
    Buffer(Context& context, VkDeviceSize size, VkBufferUsageFlags usage, bool hostVisible);
    ~Buffer();
    Buffer(Buffer&& other) noexcept;
    Buffer& operator=(Buffer&& other) noexcept;

    VkBuffer get() const { return buffer_; }
    VkDeviceSize size() const { return size_; }
    void* mapped() const { return allocation_.mapped; }
    void write(const void* data, VkDeviceSize bytes, VkDeviceSize offset = 0);

private:
    Allocator* allocator_ = nullptr;
    BufferHandle buffer_;
    Allocation allocation_;
    VkDeviceSize size_ = 0;
};

struct ImageDesc {
    VkFormat format = VK_FORMAT_R16G16B16A16_SFLOAT;
    uint32_t width = 1;
    uint32_t height = 1;
    uint32_t mipLevels = 1;
    uint32_t layers = 1;
    bool cube = false;
    VkImageUsageFlags usage = 0;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;  // > 1: a multisampled attachment (--msaa)
    bool operator==(const ImageDesc&) const = default;
};

bool is_depth_format(VkFormat format);
bool is_uint_format(VkFormat format);  // an unsigned integer colour format (sampled through a usampler)
VkImageAspectFlags aspect_of(VkFormat format);
uint32_t bytes_per_texel(VkFormat format);

class Image {
public:
    Image() = default;
    Image(Context& context, const ImageDesc& desc, const std::string& name);
    ~Image();
    Image(Image&& other) noexcept;
    Image& operator=(Image&& other) noexcept;

    VkImage get() const { return image_; }
    VkImageView view() const { return view_; }  // all mips and layers (a cube view for cube maps)
    const ImageDesc& desc() const { return desc_; }
    const std::string& name() const { return name_; }
    VkDeviceSize bytes() const { return allocation_.size; }

private:
    Allocator* allocator_ = nullptr;
    ImageHandle image_;
    ImageViewHandle view_;
    Allocation allocation_;
    ImageDesc desc_;
    std::string name_;
};

// One image memory barrier (synchronization2), outside the frame graph: uploads, tests.
void image_barrier(VkCommandBuffer cmd, VkImage image, VkImageSubresourceRange range, VkImageLayout from,
                   VkImageLayout to, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

// The next mip level of linear float pixels, as vkCmdBlitImage with VK_FILTER_LINEAR makes it:
// max(1, size / 2) a side, each texel the bilinear sample of `level` at the texel's centre,
// clamped to the edge (for an even size, the mean of a 2x2 box).
ImageData next_mip(const ImageData& level);

// Creates a sampled image from CPU pixels, with a full mip chain when `mipmapped` (each level
// next_mip() of the one above, filtered in linear float before encoding), and leaves it in
// SHADER_READ_ONLY_OPTIMAL, visible to every later shader read. `format` must be one of
// R8G8B8A8_UNORM/SRGB, R16_UNORM, R16G16B16A16_SFLOAT, R32_SFLOAT.
Image upload_texture(Context& context, const ImageData& pixels, VkFormat format, bool mipmapped);

// A cube map from six faces of equal square size (+X, -X, +Y, -Y, +Z, -Z), RGBA16F with mips.
Image upload_cube(Context& context, const std::array<const ImageData*, 6>& faces);

// Samplers used throughout.
enum class SamplerKind { LinearClamp, LinearRepeat, NearestClamp, TrilinearAnisoRepeat, ShadowCompare };
SamplerHandle create_sampler(Context& context, SamplerKind kind);

}  // namespace medusa
