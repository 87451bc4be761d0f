#include "gpu_scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/gtc/matrix_inverse.hpp>

#include "vk_check.h"

namespace medusa {

namespace {

constexpr int kSkyFaceSize = 256;

// Direction through texel (x, y) of cube face `face`, in Vulkan's cube-map convention.
glm::vec3 cube_direction(int face, int x, int y, int size)
{
    const float u = 2.0f * (x + 0.5f) / size - 1.0f;
    const float v = 2.0f * (y + 0.5f) / size - 1.0f;
    switch (face) {
    case 0: return glm::normalize(glm::vec3(1.0f, -v, -u));
    case 1: return glm::normalize(glm::vec3(-1.0f, -v, u));
    case 2: return glm::normalize(glm::vec3(u, 1.0f, v));
    case 3: return glm::normalize(glm::vec3(u, -1.0f, -v));
    case 4: return glm::normalize(glm::vec3(u, -v, 1.0f));
    default: return glm::normalize(glm::vec3(-u, -v, -1.0f));
    }
}

glm::vec3 sky_radiance(const Environment& env, glm::vec3 d)
{
    glm::vec3 color;
    if (d.y >= 0.0f)
        color = glm::mix(env.horizonColor, env.zenithColor, std::pow(d.y, 0.45f));
    else
        color = glm::mix(env.horizonColor, env.groundColor, std::min(1.0f, -d.y * 4.0f));
    const float sun = std::max(0.0f, glm::dot(d, env.sunDirection));
    color += glm::vec3(1.0f, 0.92f, 0.8f) * env.sunIntensity * (std::pow(sun, 2000.0f) + 0.02f * std::pow(sun, 16.0f));
    return color * env.intensity;
}

glm::vec3 equirect_radiance(const ImageData& image, glm::vec3 d)
{
    const float u = 0.5f + std::atan2(d.x, -d.z) / (2.0f * float(M_PI));
    const float v = std::acos(std::clamp(d.y, -1.0f, 1.0f)) / float(M_PI);
    const int x = std::clamp(int(u * image.width), 0, image.width - 1);
    const int y = std::clamp(int(v * image.height), 0, image.height - 1);
    const float* p = &image.pixels[(size_t(y) * image.width + x) * image.channels];
    return image.channels >= 3 ? glm::vec3(p[0], p[1], p[2]) : glm::vec3(p[0]);
}

// The nine real SH basis functions of order <= 2 at unit direction d.
std::array<float, 9> sh_basis(glm::vec3 d)
{
    return {0.282095f,
            0.488603f * d.y,
            0.488603f * d.z,
            0.488603f * d.x,
            1.092548f * d.x * d.y,
            1.092548f * d.y * d.z,
            0.315392f * (3.0f * d.z * d.z - 1.0f),
            1.092548f * d.x * d.z,
            0.546274f * (d.x * d.x - d.y * d.y)};
}

// Projects six cube faces onto SH and convolves with the clamped cosine, so that evaluating the
// result at n gives the irradiance E(n). A cheap diffuse ambient: one cube lookup at the top mip
// costs as much as a whole lighting loop on lavapipe.
std::array<glm::vec3, 9> project_irradiance_sh(const std::array<const ImageData*, 6>& faces)
{
    std::array<glm::dvec3, 9> sum{};
    for (int f = 0; f < 6; ++f) {
        const ImageData& face = *faces[f];
        const int size = face.width;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const float u = 2.0f * (x + 0.5f) / size - 1.0f, v = 2.0f * (y + 0.5f) / size - 1.0f;
                const double solidAngle = 4.0 / (double(size) * size * std::pow(1.0 + u * u + v * v, 1.5));
                const float* p = &face.pixels[(size_t(y) * size + x) * face.channels];
                const glm::dvec3 radiance = face.channels >= 3 ? glm::dvec3(p[0], p[1], p[2]) : glm::dvec3(p[0]);
                const std::array<float, 9> y9 = sh_basis(cube_direction(f, x, y, size));
                for (int i = 0; i < 9; ++i) sum[i] += radiance * double(y9[i]) * solidAngle;
            }
    }
    const double band[9] = {M_PI,       2.0 * M_PI / 3.0, 2.0 * M_PI / 3.0, 2.0 * M_PI / 3.0, M_PI / 4.0,
                            M_PI / 4.0, M_PI / 4.0,       M_PI / 4.0,       M_PI / 4.0};
    std::array<glm::vec3, 9> out;
    for (int i = 0; i < 9; ++i) out[i] = glm::vec3(sum[i] * band[i]);
    return out;
}

ImageData solid(const std::string& name, glm::vec4 value)
{
    ImageData image;
    image.name = name;
    image.width = image.height = 4;
    image.channels = 4;
    for (int i = 0; i < 16; ++i) image.pixels.insert(image.pixels.end(), {value.r, value.g, value.b, value.a});
    return image;
}

}  // namespace

GpuScene::GpuScene(Context& context, const Scene& scene) : context_(context), scene_(scene), deformer_(context)
{
    for (int kind = 0; kind <= static_cast<int>(SamplerKind::ShadowCompare); ++kind)
        samplers_.push_back(create_sampler(context, static_cast<SamplerKind>(kind)));
    create_layouts();
    white_ = upload_texture(context, solid("white", glm::vec4(1.0f)), VK_FORMAT_R8G8B8A8_UNORM, false);
    flatNormal_ = upload_texture(context, solid("flat-normal", glm::vec4(0.5f, 0.5f, 1.0f, 1.0f)),
                                 VK_FORMAT_R8G8B8A8_UNORM, false);
    upload_environment();
    create_dummy_depth();

    const VkDeviceSize alignment = context.properties().limits.minUniformBufferOffsetAlignment;
    objectStride_ = (sizeof(ObjectUniforms) + alignment - 1) / alignment * alignment;
    objectBuffer_ =
        Buffer(context, kMaxFramesInFlight * std::max<VkDeviceSize>(1, scene.objects.size()) * objectStride_,
               VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true);
    for (Buffer& frame : frameBuffers_)
        frame = Buffer(context, sizeof(FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true);

    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& object = scene.objects[i];
        auto found = meshOf_.find(object.mesh.get());
        if (found == meshOf_.end()) found = meshOf_.emplace(object.mesh.get(), upload_mesh(*object.mesh)).first;

        GpuObject gpu;
        gpu.object = &object;
        gpu.mesh = found->second;
        for (uint32_t slot = 0; slot < kMaxFramesInFlight; ++slot) {
            write_object_uniforms(i, object.transform, slot);
            const VkDeviceSize offset = object_uniform_offset(i, slot);
            gpu.materialSets[slot] = create_material_set(object, offset, sampler(SamplerKind::TrilinearAnisoRepeat));
            gpu.trilinearMaterialSets[slot] = create_material_set(object, offset, sampler(SamplerKind::LinearRepeat));
        }
        if (gpu.mesh->targetCount > 0) add_deformation(gpu);
        objects_.push_back(std::move(gpu));
    }
    set_time(0.0);
}

GpuMesh* GpuScene::upload_mesh(const MeshData& data)
{
    if (data.vertices.empty() || data.indices.empty())  // loaders leave empty primitives out
        throw std::logic_error("GpuScene: mesh '" + data.name + "' is empty");
    auto mesh = std::make_unique<GpuMesh>();
    constexpr VkBufferUsageFlags vertexUsage = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    mesh->vertices = Buffer(context_, data.vertices.size() * sizeof(Vertex), vertexUsage, true);
    mesh->vertices.write(data.vertices.data(), data.vertices.size() * sizeof(Vertex));
    mesh->indices = Buffer(context_, data.indices.size() * sizeof(uint32_t),
                           VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
    mesh->indices.write(data.indices.data(), data.indices.size() * sizeof(uint32_t));
    mesh->indexCount = static_cast<uint32_t>(data.indices.size());
    mesh->vertexCount = static_cast<uint32_t>(data.vertices.size());
    if (!data.targets.empty()) {
        std::vector<glm::vec4> offsets;
        offsets.reserve(data.targets.size() * data.vertices.size() * 3);
        for (const MorphTarget& target : data.targets)
            for (size_t v = 0; v < data.vertices.size(); ++v) {
                offsets.emplace_back(target.positions[v], 0.0f);
                offsets.emplace_back(target.normals.empty() ? glm::vec3(0.0f) : target.normals[v], 0.0f);
                offsets.emplace_back(target.tangents.empty() ? glm::vec3(0.0f) : target.tangents[v], 0.0f);
            }
        mesh->targets = Buffer(context_, offsets.size() * sizeof(glm::vec4), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
        mesh->targets.write(offsets.data(), offsets.size() * sizeof(glm::vec4));
        mesh->targetCount = static_cast<uint32_t>(data.targets.size());
        mesh->largestOffsets = largest_offsets(data);
    }
    meshes_.push_back(std::move(mesh));
    return meshes_.back().get();
}

void GpuScene::add_deformation(GpuObject& gpu)
{
    for (std::unique_ptr<Buffer>& weights : gpu.weights)
        weights = std::make_unique<Buffer>(context_, gpu.mesh->targetCount * sizeof(float),
                                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
    deformed_.push_back(std::make_unique<Buffer>(
        context_, gpu.mesh->vertices.size(),
        VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
        false));
    gpu.deformed = deformed_.back().get();
}

VkDeviceSize GpuScene::object_uniform_offset(size_t index, uint32_t slot) const
{
    return (VkDeviceSize(slot) * scene_.objects.size() + index) * objectStride_;
}

uint32_t GpuScene::light_count() const
{
    return uint32_t(std::min<size_t>(MAX_LIGHTS, scene_.lights.size()));
}

std::vector<std::string> material_defines(const GpuObject& object)
{
    const Material& material = object.object->material;
    return {material.baseColorTexture ? "MATERIAL_BASE_COLOR_MAP=1" : "MATERIAL_BASE_COLOR_MAP=0",
            material.normalTexture ? "MATERIAL_NORMAL_MAP=1" : "MATERIAL_NORMAL_MAP=0"};
}

void GpuScene::write_object_uniforms(size_t index, const glm::mat4& transform, uint32_t slot)
{
    const Material& material = scene_.objects[index].material;
    ObjectUniforms u{};
    u.model = transform;
    u.normalMatrix = glm::mat4(glm::inverseTranspose(glm::mat3(transform)));
    u.baseColor = material.baseColor;
    u.roughness = material.roughness;
    u.specularF0 = material.specular;
    objectBuffer_.write(&u, sizeof u, object_uniform_offset(index, slot));
}

void GpuScene::use_frame_slot(uint32_t slot)
{
    if (slot >= kMaxFramesInFlight)
        throw std::logic_error("GpuScene: frame slot " + std::to_string(slot) + " of " +
                               std::to_string(kMaxFramesInFlight));
    slot_ = slot;
}

void GpuScene::set_time(double t)
{
    time_ = t;
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (size_t i = 0; i < objects_.size(); ++i) {
        GpuObject& gpu = objects_[i];
        const ObjectPose pose = pose_at(*gpu.object, t);
        if (gpu.object->animation) write_object_uniforms(i, pose.transform, slot_);
        gpu.transform = pose.transform;
        if (gpu.deformed) {
            std::vector<float> weights(gpu.mesh->targetCount, 0.0f);
            std::copy_n(pose.weights.begin(), std::min(pose.weights.size(), weights.size()), weights.begin());
            gpu.weights[slot_]->write(weights.data(), weights.size() * sizeof(float));
            gpu.poseWeights = std::move(weights);
        }
        gpu.bounds = posed_bounding_sphere(*gpu.object, pose, gpu.mesh->largestOffsets);
        lo = glm::min(lo, gpu.bounds.center - glm::vec3(gpu.bounds.radius));
        hi = glm::max(hi, gpu.bounds.center + glm::vec3(gpu.bounds.radius));
    }
    if (!objects_.empty()) bounds_ = Sphere{(lo + hi) * 0.5f, glm::length(hi - lo) * 0.5f};
}

std::vector<DeformedGeometry> GpuScene::declare_deformation(FrameGraph& graph) const
{
    std::vector<DeformedGeometry> deformed;
    for (const GpuObject& gpu : objects_) {
        if (!gpu.deformed) continue;
        const std::string name = "morph/" + gpu.object->name;
        const BufferRef output = graph.import_buffer(name, gpu.deformed->get());
        deformer_.declare(graph, name, DeformJob{gpu.mesh, weights(gpu), output, kMorphGroup});
        deformed.push_back({&gpu, output});
    }
    return deformed;
}

void GpuScene::create_layouts()
{
    constexpr VkShaderStageFlags all =
        VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;
    frameLayout_ = create_set_layout(
        context_, {uniform_binding(FRAME_BINDING_UNIFORMS, all), sampler_binding(FRAME_BINDING_SHADOW_MAP, all),
                   sampler_binding(FRAME_BINDING_ENVIRONMENT, all), sampler_binding(FRAME_BINDING_SHADOW_DEPTH, all)});
    materialLayout_ = create_set_layout(context_, {uniform_binding(MATERIAL_BINDING_UNIFORMS, all),
                                                   sampler_binding(MATERIAL_BINDING_BASE_COLOR, all),
                                                   sampler_binding(MATERIAL_BINDING_NORMAL, all)});
    constexpr uint32_t kMaterialSamplers = 2;
    // Both filters, in every frame slot.
    const uint32_t sets = 2 * kMaxFramesInFlight * static_cast<uint32_t>(std::max<size_t>(1, scene_.objects.size()));
    materialPool_ = create_descriptor_pool(context_, sets,
                                           {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, sets},
                                            {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, sets * kMaterialSamplers}});
}

void GpuScene::upload_environment()
{
    const Environment& env = scene_.environment;
    if (env.kind == EnvironmentKind::CubeFaces) {
        std::array<const ImageData*, 6> faces{};
        for (int f = 0; f < 6; ++f) faces[f] = env.faces[f].get();
        environment_ = upload_cube(context_, faces);
        irradianceSH_ = project_irradiance_sh(faces);
        return;
    }
    std::array<ImageData, 6> faces;
    for (int f = 0; f < 6; ++f) {
        ImageData& face = faces[f];
        face.name = "environment face " + std::to_string(f);
        face.width = face.height = kSkyFaceSize;
        face.channels = 4;
        face.pixels.reserve(size_t(kSkyFaceSize) * kSkyFaceSize * 4);
        for (int y = 0; y < kSkyFaceSize; ++y)
            for (int x = 0; x < kSkyFaceSize; ++x) {
                const glm::vec3 d = cube_direction(f, x, y, kSkyFaceSize);
                const glm::vec3 c = env.kind == EnvironmentKind::Sky
                                        ? sky_radiance(env, d)
                                        : equirect_radiance(*env.equirect, d) * env.intensity;
                face.pixels.insert(face.pixels.end(), {c.r, c.g, c.b, 1.0f});
            }
    }
    const std::array<const ImageData*, 6> facePointers{&faces[0], &faces[1], &faces[2],
                                                       &faces[3], &faces[4], &faces[5]};
    environment_ = upload_cube(context_, facePointers);
    irradianceSH_ = project_irradiance_sh(facePointers);
}

const Image& GpuScene::texture_for(const ImageData* data, VkFormat format, const Image& fallback)
{
    if (!data) return fallback;
    auto found = textureOf_.find(data);
    if (found != textureOf_.end()) return *found->second;
    textures_.push_back(std::make_unique<Image>(upload_texture(context_, *data, format, true)));
    textureOf_[data] = textures_.back().get();
    return *textures_.back();
}

VkDescriptorSet GpuScene::create_material_set(const Object& object, VkDeviceSize uniformOffset, VkSampler filtered)
{
    const Material& m = object.material;
    const Image& base = texture_for(m.baseColorTexture.get(), VK_FORMAT_R8G8B8A8_SRGB, white_);
    const Image& normal = texture_for(m.normalTexture.get(), VK_FORMAT_R8G8B8A8_UNORM, flatNormal_);

    const VkDescriptorSet set = allocate_descriptor_set(context_.device(), materialPool_, materialLayout_);
    DescriptorWriter(set)
        .buffer(MATERIAL_BINDING_UNIFORMS, objectBuffer_.get(), uniformOffset, sizeof(ObjectUniforms))
        .image(MATERIAL_BINDING_BASE_COLOR, base.view(), filtered)
        .image(MATERIAL_BINDING_NORMAL, normal.view(), filtered)
        .update(context_.device());
    return set;
}

std::vector<const GpuObject*> GpuScene::objects_of(const std::string& materialType) const
{
    std::vector<const GpuObject*> out;
    for (const GpuObject& o : objects_)
        if (o.object->material.type == materialType) out.push_back(&o);
    return out;
}

VkDescriptorSet GpuScene::frame_set(const PassContext& ctx, ImageRef shadowMap) const
{
    const VkDescriptorSet set = ctx.allocate_set(frameLayout_);
    DescriptorWriter(set)
        .buffer(FRAME_BINDING_UNIFORMS, frameBuffers_[slot_].get(), 0, sizeof(FrameUniforms))
        .image(FRAME_BINDING_SHADOW_MAP, ctx.view(shadowMap), sampler(SamplerKind::ShadowCompare))
        .image(FRAME_BINDING_ENVIRONMENT, environment_.view(), sampler(SamplerKind::LinearClamp))
        .image(FRAME_BINDING_SHADOW_DEPTH, ctx.view(shadowMap), sampler(SamplerKind::NearestClamp))
        .update(context_.device());
    return set;
}

VkDescriptorSet GpuScene::frame_set_without_shadow(const PassContext& ctx) const
{
    const VkDescriptorSet set = ctx.allocate_set(frameLayout_);
    DescriptorWriter(set)
        .buffer(FRAME_BINDING_UNIFORMS, frameBuffers_[slot_].get(), 0, sizeof(FrameUniforms))
        .image(FRAME_BINDING_SHADOW_MAP, dummyDepth_.view(), sampler(SamplerKind::ShadowCompare))
        .image(FRAME_BINDING_ENVIRONMENT, environment_.view(), sampler(SamplerKind::LinearClamp))
        .image(FRAME_BINDING_SHADOW_DEPTH, dummyDepth_.view(), sampler(SamplerKind::NearestClamp))
        .update(context_.device());
    return set;
}

void GpuScene::create_dummy_depth()
{
    ImageDesc desc;
    desc.format = VK_FORMAT_D32_SFLOAT;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    dummyDepth_ = Image(context_, desc, "dummy-depth");
    context_.submit_and_wait([&](VkCommandBuffer cmd) {
        const VkImageSubresourceRange depth{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
        image_barrier(cmd, dummyDepth_.get(), depth, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                      VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
        const VkClearDepthStencilValue one{1.0f, 0};
        vkCmdClearDepthStencilImage(cmd, dummyDepth_.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &one, 1, &depth);
        image_barrier(cmd, dummyDepth_.get(), depth, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                      VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                      VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    });
}

void GpuScene::bind_material(VkCommandBuffer cmd, const GpuObject& object, VkPipelineLayout layout,
                             TextureFilter filter) const
{
    const VkDescriptorSet materialSet =
        filter == TextureFilter::Trilinear ? object.trilinearMaterialSets[slot_] : object.materialSets[slot_];
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, MATERIAL_SET, 1, &materialSet, 0, nullptr);
}

void GpuScene::draw(VkCommandBuffer cmd, const GpuObject& object, VkPipelineLayout layout, TextureFilter filter) const
{
    const VkDeviceSize offset = 0;
    const VkBuffer vertices = object.vertex_buffer();
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertices, &offset);
    vkCmdBindIndexBuffer(cmd, object.mesh->indices.get(), 0, VK_INDEX_TYPE_UINT32);
    bind_material(cmd, object, layout, filter);
    vkCmdDrawIndexed(cmd, object.mesh->indexCount, 1, 0, 0, 0);
}

}  // namespace medusa
