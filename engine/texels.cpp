#include "texels.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include <glm/gtc/packing.hpp>

namespace medusa {

namespace {
float srgb_to_linear(float v)
{
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}
}  // namespace

ImageData decode_texels(const void* data, const ImageDesc& desc, const std::string& name)
{
    ImageData out;
    out.name = name;
    out.width = static_cast<int>(desc.width);
    out.height = static_cast<int>(desc.height);
    const size_t count = size_t(desc.width) * desc.height;
    const auto* bytes = static_cast<const uint8_t*>(data);
    auto half = [&](size_t offset) {
        uint16_t h;
        std::memcpy(&h, bytes + offset, 2);
        return glm::unpackHalf1x16(h);
    };
    auto f32 = [&](size_t offset) {
        float f;
        std::memcpy(&f, bytes + offset, 4);
        return f;
    };
    switch (desc.format) {
    case VK_FORMAT_R16G16B16A16_SFLOAT:
        out.channels = 4;
        for (size_t i = 0; i < count * 4; ++i) out.pixels.push_back(half(i * 2));
        break;
    case VK_FORMAT_R16G16_SFLOAT:
        out.channels = 3;
        for (size_t i = 0; i < count; ++i) {
            out.pixels.push_back(half(i * 4));
            out.pixels.push_back(half(i * 4 + 2));
            out.pixels.push_back(0.0f);
        }
        break;
    case VK_FORMAT_R16_SFLOAT:
        out.channels = 1;
        for (size_t i = 0; i < count; ++i) out.pixels.push_back(half(i * 2));
        break;
    case VK_FORMAT_R32_SFLOAT:
    case VK_FORMAT_D32_SFLOAT:
        out.channels = 1;
        for (size_t i = 0; i < count; ++i) out.pixels.push_back(f32(i * 4));
        break;
    case VK_FORMAT_R32_UINT:  // ids (the skin's triangles): exact as floats up to 2^24
        out.channels = 1;
        for (size_t i = 0; i < count; ++i) {
            uint32_t u;
            std::memcpy(&u, bytes + i * 4, 4);
            out.pixels.push_back(static_cast<float>(u));
        }
        break;
    case VK_FORMAT_R32G32B32A32_SFLOAT:
        out.channels = 4;
        for (size_t i = 0; i < count * 4; ++i) out.pixels.push_back(f32(i * 4));
        break;
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_SRGB: {
        out.channels = 4;
        const bool srgb = desc.format == VK_FORMAT_R8G8B8A8_SRGB || desc.format == VK_FORMAT_B8G8R8A8_SRGB;
        const bool bgr = desc.format == VK_FORMAT_B8G8R8A8_UNORM || desc.format == VK_FORMAT_B8G8R8A8_SRGB;
        for (size_t i = 0; i < count; ++i)
            for (int c = 0; c < 4; ++c) {
                const int src = (bgr && c < 3) ? 2 - c : c;
                float v = bytes[i * 4 + src] / 255.0f;
                out.pixels.push_back(srgb && c < 3 ? srgb_to_linear(v) : v);
            }
        break;
    }
    default: throw std::logic_error("dump: unsupported format of image " + name);
    }
    return out;
}

}  // namespace medusa
