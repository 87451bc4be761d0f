#include "skin_geometry_pass.h"

#include "skin_profile.h"

namespace medusa {

namespace {

constexpr VkFormat kPositionFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkFormat kNormalsFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkFormat kAlbedoFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkFormat kStretchFormat = VK_FORMAT_R16G16_SFLOAT;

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

struct GeometryDraw {
    SkinSurfaceDraw surface;
    VkDescriptorSetLayout triangleSetLayout;
    ImageRef triangles;
    const GutterMesh* gutter;  // may be null
};

// Set 4: the triangle ids and the vertices they index. Without seam copies, the copies' bindings
// hold the mesh's indices and vertices, which no texel reads.
VkDescriptorSet triangle_set(PassContext& ctx, const GeometryDraw& draw)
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

// The shader reads sets 1 (the object and its textures), 2 (bump) and 4, not the frame's or the
// facial maps.
void record_geometry(PassContext& ctx, const GeometryDraw& draw)
{
    const SkinSurfaceDraw& surface = draw.surface;
    const VkDescriptorSet triangles = triangle_set(ctx, draw);
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, surface.pipeline);
    surface.scene->bind_material(ctx.cmd, *surface.object, surface.layout, kSkinTextureFilter);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, surface.layout, BUMP_SET, 1, &surface.bumpSet, 0,
                            nullptr);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, surface.layout, SKIN_TRIANGLE_SET, 1, &triangles,
                            0, nullptr);
    vkCmdPushConstants(ctx.cmd, surface.layout, VK_SHADER_STAGE_ALL, 0, sizeof surface.push, &surface.push);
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
    // Drawn as vertices by the triangle pass, read as storage by the geometry pass.
    mesh.texspace = Buffer(context, texspace.size() * sizeof(Vertex),
                           VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
    mesh.texspace.write(texspace.data(), texspace.size() * sizeof(Vertex));
    mesh.source = Buffer(context, gutter.source.size() * sizeof(uint32_t), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
    mesh.source.write(gutter.source.data(), gutter.source.size() * sizeof(uint32_t));
    return mesh;
}

SkinGeometryPass::SkinGeometryPass(Context& context, FrameGraph& graph, const GpuScene& scene, const SkinShared& shared)
    : SkinSurfacePass(context, scene, shared, SKIN_BINDING_RHOD + 1), context_(context)
{
    constexpr VkShaderStageFlags fragment = VK_SHADER_STAGE_FRAGMENT_BIT;
    triangleSetLayout_ =
        create_set_layout(context, {sampler_binding(SKIN_TRIANGLE_BINDING_IDS),
                                    storage_buffer_binding(SKIN_TRIANGLE_BINDING_VERTICES, fragment),
                                    storage_buffer_binding(SKIN_TRIANGLE_BINDING_INDICES, fragment),
                                    storage_buffer_binding(SKIN_TRIANGLE_BINDING_COPY_SOURCE, fragment),
                                    storage_buffer_binding(SKIN_TRIANGLE_BINDING_COPY_TEXSPACE, fragment)});
    geometryLayout_ = create_pipeline_layout(
        context, {scene.frame_layout(), scene.material_layout(), shared.bump.layout(), setLayout_, triangleSetLayout_},
        sizeof(SkinPush));

    GraphicsPipelineDesc triangles;
    triangles.vertexShader = "skin/skin_texspace.vert";
    triangles.fragmentShader = "skin/skin_triangles.frag";
    triangles.vertexAttributes = kVertexUv;  // where the vertex lands
    triangles.layout = geometryLayout_;
    triangles.renderPass = graph.compatible_render_pass({VK_FORMAT_R32_UINT}, VK_FORMAT_UNDEFINED);
    triangles.depthTest = triangles.depthWrite = false;
    triangles.cull = VK_CULL_MODE_NONE;  // UV charts may be mirrored
    trianglePipeline_ = create_graphics_pipeline(context, triangles);

    GraphicsPipelineDesc geometry = fullscreen_pipeline_desc(
        "skin/skin_geometry.frag", geometryLayout_,
        graph.compatible_render_pass({kPositionFormat, kNormalsFormat, kAlbedoFormat, kStretchFormat},
                                     VK_FORMAT_UNDEFINED));
    geometry.colorAttachments = 4;
    geometry.defines = scene.light_defines();  // skin_common.glsl declares the lighting too
    geometryPipelines_ = PipelineVariants(context, geometry);
    geometryPipelines_.check(surface_check_defines());
}

SkinGeometryPass::Cache& SkinGeometryPass::cache(const GpuObject& object, const std::string& surface, uint32_t size)
{
    Cache& cache = caches_[&object];
    if (cache.triangles.get() != VK_NULL_HANDLE) return cache;
    cache.triangles = kept_image(context_, VK_FORMAT_R32_UINT, size, "skin/triangles/" + surface);
    cache.position = kept_image(context_, kPositionFormat, size, "skin/position/" + surface);
    cache.normals = kept_image(context_, kNormalsFormat, size, "skin/normals/" + surface);
    cache.albedo = kept_image(context_, kAlbedoFormat, size, "skin/albedo/" + surface);
    cache.stretch = kept_image(context_, kStretchFormat, size, "skin/stretch/" + surface);
    return cache;
}

SurfaceGeometry SkinGeometryPass::add(FrameGraph& graph, const FrameView& frame, const GpuObject& object,
                                      const std::string& surface, const SkinPush& push, uint32_t size,
                                      const GutterMesh* gutter)
{
    Cache& kept = cache(object, surface, size);
    const bool keep = keeps_across_frames(frame.options);
    const ImageRef triangles = import_triangles(graph, kept, object, surface, push, gutter, keep);
    const VkPipeline pipeline = geometryPipelines_.get(surface_defines(frame, object));
    const GeometryKey key{kept.trianglesDrawn, object.transform, object.poseWeights, pipeline};
    const bool current = keep && kept.geometryDrawn == key;
    const SurfaceGeometry out{
        import_kept_image(graph, kept.position, current), import_kept_image(graph, kept.normals, current),
        import_kept_image(graph, kept.albedo, current), import_kept_image(graph, kept.stretch, current)};
    if (current) return out;
    kept.geometryDrawn = key;
    PassBuilder pass = graph.add_pass("skin-geometry/" + surface);
    pass.group(kSkinTextureSpaceGroup)
        .render_area(push.texels, push.texels)
        .color(out.position, LoadOp::Clear, glm::vec4(0.0f))  // alpha 0: not covered
        .color(out.normals, LoadOp::Clear, glm::vec4(0.0f))
        .color(out.albedo, LoadOp::Clear, glm::vec4(0.0f))
        .color(out.stretch, LoadOp::Clear, glm::vec4(0.0f))
        .sample(triangles);
    if (const std::optional<BufferRef> vertices = deformed_vertices(frame, object))
        pass.fragment_storage_read(*vertices);
    SkinSurfaceDraw draw = surface_draw(pipeline, frame, object, FacialMaps{}, push);
    draw.layout = geometryLayout_;
    pass.record(GeometryDraw{draw, triangleSetLayout_, triangles, gutter}, record_geometry);
    return out;
}

ImageRef SkinGeometryPass::import_triangles(FrameGraph& graph, Cache& cache, const GpuObject& object,
                                            const std::string& surface, const SkinPush& push, const GutterMesh* gutter,
                                            bool keep)
{
    const TriangleKey key{push.texels, push.texspaceBorder, gutter};
    const bool current = keep && cache.trianglesDrawn == key;
    const ImageRef triangles = import_kept_image(graph, cache.triangles, current);
    if (current) return triangles;
    graph.add_pass("skin-triangles/" + surface)
        .group(kSkinTextureSpaceGroup)
        .render_area(push.texels, push.texels)             // skinDetailScale: the used sub-rectangle only
        .color(triangles, LoadOp::Clear, glm::vec4(0.0f))  // 0: no triangle
        .record(TriangleDraw{trianglePipeline_, geometryLayout_, push, object.mesh, gutter}, record_triangles);
    cache.trianglesDrawn = key;
    return triangles;
}

VkDeviceSize SkinGeometryPass::kept_bytes() const
{
    VkDeviceSize bytes = 0;
    for (const auto& [object, cache] : caches_)
        for (const Image* image : {&cache.triangles, &cache.position, &cache.normals, &cache.albedo, &cache.stretch})
            bytes += image->bytes();
    return bytes;
}

}  // namespace medusa
