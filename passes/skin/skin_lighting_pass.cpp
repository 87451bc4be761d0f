#include "skin_lighting_pass.h"

#include "skin_profile.h"

namespace medusa {

namespace {

struct TriangleDraw {
    VkPipeline pipeline;
    VkPipelineLayout layout;
    SkinPush push;
    const GpuMesh* mesh;
    const GutterMesh* gutter;  // may be null
};

void record_triangles(PassContext& ctx, const TriangleDraw& draw)
{
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.pipeline);
    vkCmdPushConstants(ctx.cmd, draw.layout, VK_SHADER_STAGE_ALL, 0, sizeof draw.push, &draw.push);
    const VkDeviceSize offset = 0;
    if (draw.gutter && draw.gutter->vertexCount > 0) {
        const VkBuffer texspace = draw.gutter->texspace.get();
        vkCmdBindVertexBuffers(ctx.cmd, 0, 1, &texspace, &offset);
        vkCmdDraw(ctx.cmd, draw.gutter->vertexCount, 1, 0, 1);  // instance 1 marks the seam copies
    }
    // The rest vertices' uv: morph targets do not move texture space.
    const VkBuffer own = draw.mesh->vertices.get();
    vkCmdBindVertexBuffers(ctx.cmd, 0, 1, &own, &offset);
    vkCmdBindIndexBuffer(ctx.cmd, draw.mesh->indices.get(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(ctx.cmd, draw.mesh->indexCount, 1, 0, 0, 0);
}

struct LightingDraw {
    SkinSurfaceDraw surface;
    VkDescriptorSetLayout triangleSetLayout;
    ImageRef triangles;
    const GutterMesh* gutter;  // may be null
};

// Set 4: the triangle ids and the vertices they index. Without seam copies, the copies' bindings
// hold the mesh's indices and vertices, which no texel reads.
VkDescriptorSet triangle_set(PassContext& ctx, const LightingDraw& draw)
{
    const GpuObject& object = *draw.surface.object;
    VkBuffer copySource = object.mesh->indices.get(), copyTexspace = object.vertex_buffer();
    if (draw.gutter && draw.gutter->vertexCount > 0) {
        copySource = draw.gutter->source.get();
        copyTexspace = draw.gutter->texspace.get();
    }
    DescriptorWriter writer(ctx.allocate_set(draw.triangleSetLayout));
    writer.image(SKIN_TRIANGLE_BINDING_IDS, ctx.view(draw.triangles), draw.surface.tables.nearest)
        .storage_buffer(SKIN_TRIANGLE_BINDING_VERTICES, object.vertex_buffer())
        .storage_buffer(SKIN_TRIANGLE_BINDING_INDICES, object.mesh->indices.get())
        .storage_buffer(SKIN_TRIANGLE_BINDING_COPY_SOURCE, copySource)
        .storage_buffer(SKIN_TRIANGLE_BINDING_COPY_TEXSPACE, copyTexspace);
    writer.update(ctx.context.device());
    return writer.set();
}

void record_lighting(PassContext& ctx, const LightingDraw& draw)
{
    DescriptorWriter skinSet = skin_set_writer(ctx, draw.surface);
    skinSet.update(ctx.context.device());
    const VkDescriptorSet triangles = triangle_set(ctx, draw);
    bind_skin_surface(ctx, draw.surface, skinSet.set());
    draw.surface.scene->bind_material(ctx.cmd, *draw.surface.object, draw.surface.layout, kSkinTextureFilter);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.surface.layout, SKIN_TRIANGLE_SET, 1,
                            &triangles, 0, nullptr);
    vkCmdDraw(ctx.cmd, 3, 1, 0, 0);
}

}  // namespace

GutterMesh upload_gutter(Context& context, const SeamGutter& gutter)
{
    GutterMesh mesh;
    mesh.vertexCount = uint32_t(gutter.source.size());
    if (mesh.vertexCount == 0) return mesh;
    std::vector<Vertex> texspace(gutter.texspace.size());
    for (size_t i = 0; i < texspace.size(); ++i) texspace[i].uv = gutter.texspace[i];
    // Drawn as vertices by the triangle pass, read as storage by the lighting pass.
    mesh.texspace = Buffer(context, texspace.size() * sizeof(Vertex),
                           VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
    mesh.texspace.write(texspace.data(), texspace.size() * sizeof(Vertex));
    mesh.source = Buffer(context, gutter.source.size() * sizeof(uint32_t), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
    mesh.source.write(gutter.source.data(), gutter.source.size() * sizeof(uint32_t));
    return mesh;
}

SkinLightingPass::SkinLightingPass(Context& context, FrameGraph& graph, const GpuScene& scene, const SkinShared& shared)
    : SkinSurfacePass(context, scene, shared, SKIN_BINDING_RHOD + 1), context_(context)
{
    constexpr VkShaderStageFlags fragment = VK_SHADER_STAGE_FRAGMENT_BIT;
    triangleSetLayout_ =
        create_set_layout(context, {sampler_binding(SKIN_TRIANGLE_BINDING_IDS),
                                    storage_buffer_binding(SKIN_TRIANGLE_BINDING_VERTICES, fragment),
                                    storage_buffer_binding(SKIN_TRIANGLE_BINDING_INDICES, fragment),
                                    storage_buffer_binding(SKIN_TRIANGLE_BINDING_COPY_SOURCE, fragment),
                                    storage_buffer_binding(SKIN_TRIANGLE_BINDING_COPY_TEXSPACE, fragment)});
    lightingLayout_ = create_pipeline_layout(
        context, {scene.frame_layout(), scene.material_layout(), shared.bump.layout(), setLayout_, triangleSetLayout_},
        sizeof(SkinPush));

    GraphicsPipelineDesc triangles;
    triangles.vertexShader = "skin/skin_texspace.vert";
    triangles.fragmentShader = "skin/skin_triangles.frag";
    triangles.vertexAttributes = kVertexUv;  // where the vertex lands
    triangles.layout = lightingLayout_;
    triangles.renderPass = graph.compatible_render_pass({VK_FORMAT_R32_UINT}, VK_FORMAT_UNDEFINED);
    triangles.depthTest = triangles.depthWrite = false;
    triangles.cull = VK_CULL_MODE_NONE;  // UV charts may be mirrored
    trianglePipeline_ = create_graphics_pipeline(context, triangles);

    GraphicsPipelineDesc lighting = fullscreen_pipeline_desc(
        "skin/skin_lighting.frag", lightingLayout_,
        graph.compatible_render_pass({kHdrFormat, VK_FORMAT_R16G16_SFLOAT}, VK_FORMAT_UNDEFINED));
    lighting.colorAttachments = 2;
    lighting.defines = scene.light_defines();
    lightingPipelines_ = PipelineVariants(context, lighting);
    lightingPipelines_.check(surface_check_defines());
}

SkinLightingPass::Output SkinLightingPass::add(FrameGraph& graph, const FrameView& frame, const GpuObject& object,
                                               const std::string& surface, const FacialMaps& facial,
                                               const SkinPush& push, uint32_t size, const GutterMesh* gutter)
{
    const ImageRef triangles = import_triangles(graph, object, surface, push, size, gutter);
    Output out;

    ImageDesc desc;
    desc.width = desc.height = size;
    desc.format = kHdrFormat;
    out.irradiance = graph.create("skin/irradiance/" + surface, desc);
    desc.format = VK_FORMAT_R16G16_SFLOAT;
    out.stretch = graph.create("skin/stretch/" + surface, desc);
    PassBuilder pass = graph.add_pass("skin-light/" + surface);
    pass.group(kSkinTextureSpaceGroup)
        .render_area(push.texels, push.texels)
        .color(out.irradiance, LoadOp::Clear, glm::vec4(0.0f))  // alpha 0: not covered
        .color(out.stretch, LoadOp::Clear, glm::vec4(0.0f))
        .sample(triangles);
    declare_skin_maps(pass, frame, facial);
    if (const std::optional<BufferRef> vertices = deformed_vertices(frame, object))
        pass.fragment_storage_read(*vertices);
    SkinSurfaceDraw draw =
        surface_draw(lightingPipelines_.get(surface_defines(frame, object)), frame, object, facial, push);
    draw.layout = lightingLayout_;
    pass.record(LightingDraw{draw, triangleSetLayout_, triangles, gutter}, record_lighting);
    return out;
}

ImageRef SkinLightingPass::import_triangles(FrameGraph& graph, const GpuObject& object, const std::string& surface,
                                            const SkinPush& push, uint32_t size, const GutterMesh* gutter)
{
    TriangleCache& cache = triangleCaches_[&object];
    if (cache.image.get() == VK_NULL_HANDLE)
        cache.image = kept_image(context_, VK_FORMAT_R32_UINT, size, "skin/triangles/" + surface);
    const TriangleKey key{push.texels, push.texspaceBorder, gutter};
    const bool current = cache.drawn == key;
    const ImageRef triangles = import_kept_image(graph, cache.image, current);
    if (current) return triangles;
    graph.add_pass("skin-triangles/" + surface)
        .group(kSkinTextureSpaceGroup)
        .render_area(push.texels, push.texels)             // skinDetailScale: the used sub-rectangle only
        .color(triangles, LoadOp::Clear, glm::vec4(0.0f))  // 0: no triangle
        .record(TriangleDraw{trianglePipeline_, lightingLayout_, push, object.mesh, gutter}, record_triangles);
    cache.drawn = key;
    return triangles;
}

VkDeviceSize SkinLightingPass::triangle_cache_bytes() const
{
    VkDeviceSize bytes = 0;
    for (const auto& [object, cache] : triangleCaches_) bytes += cache.image.bytes();
    return bytes;
}

}  // namespace medusa
