#include "bump_sets.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

#include "engine/vk_check.h"

namespace medusa {

namespace {

ImageData flat_slopes()
{
    ImageData image;
    image.name = "flat-slopes";
    image.width = image.height = 1;
    image.channels = 2;
    image.pixels = {0.0f, 0.0f};
    return image;
}

ImageData flat_height()
{
    ImageData image;
    image.name = "flat-height";
    image.width = image.height = 1;
    image.channels = 1;
    image.pixels = {0.0f};
    return image;
}

// (worldA A + worldB B) / (worldA + worldB): two height maps of one size as one, in [0, 1] like
// each of them, displacing worldA + worldB per unit. Filtering is linear, so the one map filters to
// the sum of the two filtered maps (up to the 16-bit rounding) with half the texture taps.
ImageData summed_heights(const ImageData& a, float worldA, const ImageData& b, float worldB)
{
    ImageData out;
    out.name = a.name + " + " + b.name;
    out.width = a.width;
    out.height = a.height;
    out.channels = 1;
    out.pixels.resize(size_t(a.width) * a.height);
    const float total = worldA + worldB;
    for (size_t i = 0; i < out.pixels.size(); ++i)
        out.pixels[i] = (worldA * a.pixels[i * a.channels] + worldB * b.pixels[i * b.channels]) / total;
    return out;
}

bool summable(const std::vector<std::shared_ptr<ImageData>>& maps, const BumpUniforms& u)
{
    return maps.size() == 2 && maps[0]->width == maps[1]->width && maps[0]->height == maps[1]->height &&
           u.height0 + u.height1 > 0.0f;
}

VkDeviceSize mip_chain_texels(const ImageData& image)
{
    VkDeviceSize total = 0;
    for (int w = image.width, h = image.height;; w = std::max(1, w / 2), h = std::max(1, h / 2)) {
        total += VkDeviceSize(w) * h;
        if (w == 1 && h == 1) break;
    }
    return total;
}

}  // namespace

ImageData slope_map_from_height(const ImageData& height, float heightWorld)
{
    ImageData out;
    out.name = height.name + " (slope map)";
    out.width = height.width;
    out.height = height.height;
    out.channels = 2;
    out.pixels.resize(size_t(out.width) * out.height * 2);
    const int w = height.width, h = height.height, c = height.channels;
    auto at = [&](int x, int y) { return height.pixels[(size_t((y + h) % h) * w + size_t((x + w) % w)) * c]; };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            // Forward differences per UV unit (the map tiles, as the repeat sampler does): the
            // slope of the bilinear height between this texel and the next, which lies half a
            // texel along u (for the first channel) or v (the second) from this texel's centre.
            const float du = (at(x + 1, y) - at(x, y)) * float(w);
            const float dv = (at(x, y + 1) - at(x, y)) * float(h);
            float* p = &out.pixels[(size_t(y) * w + x) * 2];
            p[0] = -heightWorld * du;
            p[1] = heightWorld * dv;
        }
    return out;
}

glm::vec2 measure_uv_world_size(const Object& object)
{
    const MeshData& mesh = *object.mesh;
    const glm::mat3 m(object.transform);
    glm::dvec2 sum(0.0);
    double area = 0.0;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const Vertex& a = mesh.vertices[mesh.indices[t]];
        const Vertex& b = mesh.vertices[mesh.indices[t + 1]];
        const Vertex& c = mesh.vertices[mesh.indices[t + 2]];
        const glm::vec3 e1 = m * (b.position - a.position), e2 = m * (c.position - a.position);
        const glm::vec2 d1 = b.uv - a.uv, d2 = c.uv - a.uv;
        const float det = d1.x * d2.y - d2.x * d1.y;
        const float triArea = glm::length(glm::cross(e1, e2));
        if (std::abs(det) < 1e-20f || triArea <= 0.0f) continue;
        const glm::vec3 dPdu = (e1 * d2.y - e2 * d1.y) / det, dPdv = (e2 * d1.x - e1 * d2.x) / det;
        sum += glm::dvec2(glm::length(dPdu), glm::length(dPdv)) * double(triArea);
        area += triArea;
    }
    return area > 0.0 ? glm::vec2(sum / area) : glm::vec2(1.0f);
}

BumpUniforms read_bump_params(const ParamReader& reader, float defaultHeight)
{
    const Object& object = reader.object();
    const size_t count = object.material.displacementTextures.size();
    const Range positive{0.0, 1e3, true};
    const std::vector<float> heights =
        reader.numbers("bumpHeight", std::max<size_t>(count, 1), defaultHeight, positive);
    BumpUniforms u{};
    u.height0 = heights[0];
    u.height1 = count > 1 ? heights[1] : 0.0f;
    u.mapCount = uint32_t(std::min<size_t>(count, 2));
    glm::vec2 uvWorld(1.0f);
    if (reader.has("uvScale")) {
        const bool pair = object.material.params["uvScale"].is_array();
        const std::vector<float> s = reader.numbers("uvScale", pair ? 2 : 1, 1.0f, Range{0.0, 1e6, true});
        uvWorld = pair ? glm::vec2(s[0], s[1]) : glm::vec2(s[0]);
    } else if (object.mesh) {
        uvWorld = measure_uv_world_size(object);
    }
    u.uvWorldU = uvWorld.x;
    u.uvWorldV = uvWorld.y;
    return u;
}

BumpSets::BumpSets(Context& context, const GpuScene& scene, const std::vector<const GpuObject*>& objects,
                   float defaultHeight)
    : context_(context)
{
    constexpr VkShaderStageFlags stages = VK_SHADER_STAGE_FRAGMENT_BIT;
    layout_ = create_set_layout(
        context, {uniform_binding(BUMP_BINDING_UNIFORMS, stages), sampler_binding(BUMP_BINDING_NORMAL0, stages),
                  sampler_binding(BUMP_BINDING_NORMAL1, stages), sampler_binding(BUMP_BINDING_HEIGHT0, stages),
                  sampler_binding(BUMP_BINDING_HEIGHT1, stages)});
    const uint32_t slots = uint32_t(std::max<size_t>(1, objects.size()));
    const uint32_t sets = 2 * slots;  // one per texture filter
    pool_ = create_descriptor_pool(
        context, sets,
        {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, sets}, {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, sets * 4}});

    const VkDeviceSize alignment = context.properties().limits.minUniformBufferOffsetAlignment;
    const VkDeviceSize stride = (sizeof(BumpUniforms) + alignment - 1) / alignment * alignment;
    uniformBuffer_ = Buffer(context, slots * stride, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true);
    flatSlopes_ = upload_texture(context, flat_slopes(), VK_FORMAT_R16G16_SFLOAT, false);
    flatHeight_ = upload_texture(context, flat_height(), VK_FORMAT_R16_UNORM, false);

    const std::pair<TextureFilter, VkSampler> filters[] = {
        {TextureFilter::Anisotropic, scene.sampler(SamplerKind::TrilinearAnisoRepeat)},
        {TextureFilter::Trilinear, scene.sampler(SamplerKind::LinearRepeat)}};
    const std::string file = scene.scene().file.string();
    Uploads uploads;
    for (size_t i = 0; i < objects.size(); ++i) {
        const GpuObject& object = *objects[i];
        BumpUniforms u = read_bump_params(ParamReader(file, *object.object), defaultHeight);
        const std::array<MapImages, 2> maps = upload_maps(object.object->material.displacementTextures, u, uploads);
        const VkDeviceSize offset = i * stride;
        uniformBuffer_.write(&u, sizeof u, offset);
        for (const auto& [filter, sampler] : filters) {
            const VkDescriptorSet set = allocate_descriptor_set(context.device(), pool_, layout_);
            DescriptorWriter(set)
                .buffer(BUMP_BINDING_UNIFORMS, uniformBuffer_.get(), offset, sizeof(BumpUniforms))
                .image(BUMP_BINDING_NORMAL0, maps[0].slopes->view(), sampler)
                .image(BUMP_BINDING_NORMAL1, maps[1].slopes->view(), sampler)
                .image(BUMP_BINDING_HEIGHT0, maps[0].height->view(), sampler)
                .image(BUMP_BINDING_HEIGHT1, maps[1].height->view(), sampler)
                .update(context.device());
            sets_[{&object, filter}] = set;
        }
        uniforms_[&object] = u;
    }
}

std::array<BumpSets::MapImages, 2> BumpSets::upload_maps(const std::vector<std::shared_ptr<ImageData>>& maps,
                                                         BumpUniforms& u, Uploads& uploads)
{
    std::array<MapImages, 2> images{MapImages{&flatHeight_, &flatSlopes_}, MapImages{&flatHeight_, &flatSlopes_}};
    if (summable(maps, u)) {
        const float world = u.height0 + u.height1;
        auto& summed = uploads.summed[{maps[0].get(), maps[1].get(), u.height0, u.height1}];
        if (!summed) summed = std::make_unique<ImageData>(summed_heights(*maps[0], u.height0, *maps[1], u.height1));
        images[0] = {&height_image(*summed, uploads), &slope_image(*summed, world, uploads)};
        u.height0 = world;
        u.height1 = 0.0f;
        u.mapCount = 1;
        return images;
    }
    for (size_t m = 0; m < std::min<size_t>(maps.size(), 2); ++m)
        images[m] = {&height_image(*maps[m], uploads), &slope_image(*maps[m], m == 0 ? u.height0 : u.height1, uploads)};
    return images;
}

const Image& BumpSets::height_image(const ImageData& height, Uploads& uploads)
{
    const Image*& image = uploads.heights[&height];
    if (!image) {
        maps_.push_back(std::make_unique<Image>(upload_texture(context_, height, VK_FORMAT_R16_UNORM, true)));
        heightBytes_ += 2 * mip_chain_texels(height);
        image = maps_.back().get();
    }
    return *image;
}

const Image& BumpSets::slope_image(const ImageData& height, float heightWorld, Uploads& uploads)
{
    const Image*& image = uploads.slopes[{&height, heightWorld}];
    if (!image) {
        maps_.push_back(std::make_unique<Image>(
            upload_texture(context_, slope_map_from_height(height, heightWorld), VK_FORMAT_R16G16_SFLOAT, true)));
        normalBytes_ += 4 * mip_chain_texels(height);
        image = maps_.back().get();
    }
    return *image;
}

}  // namespace medusa
