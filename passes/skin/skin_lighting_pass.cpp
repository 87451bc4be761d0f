#include "skin_lighting_pass.h"

#include <optional>

#include "skin_profile.h"

namespace medusa {

namespace {

struct LightingDraw {
    SkinSurfaceDraw surface;
    const GutterMesh* gutter;
};

void draw_gutter(PassContext& ctx, const LightingDraw& draw)
{
    draw.surface.scene->bind_material(ctx.cmd, *draw.surface.object, draw.surface.layout, draw.surface.footprint);
    const Buffer& copies = draw.gutter->morphed() ? draw.gutter->deformed : draw.gutter->vertices;
    const VkBuffer buffers[] = {copies.get(), draw.gutter->texspace.get()};
    const VkDeviceSize offsets[] = {0, 0};
    vkCmdBindVertexBuffers(ctx.cmd, 0, 2, buffers, offsets);
    vkCmdDraw(ctx.cmd, draw.gutter->vertexCount, 1, 0, 0);
}

void record_lighting(PassContext& ctx, const LightingDraw& draw)
{
    DescriptorWriter writer = skin_set_writer(ctx, draw.surface);
    writer.update(ctx.context.device());
    bind_skin_surface(ctx, draw.surface, writer.set());
    if (draw.gutter && draw.gutter->vertexCount > 0) draw_gutter(ctx, draw);
    // The mesh lands at its own uv: binding 1 is its vertex buffer again.
    const VkBuffer own = draw.surface.object->mesh->vertices.get();
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(ctx.cmd, 1, 1, &own, &offset);
    draw.surface.scene->draw(ctx.cmd, *draw.surface.object, draw.surface.layout, draw.surface.footprint);
}

Buffer vertex_buffer(Context& context, const std::vector<Vertex>& vertices)
{
    Buffer buffer(context, vertices.size() * sizeof(Vertex), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, true);
    buffer.write(vertices.data(), vertices.size() * sizeof(Vertex));
    return buffer;
}

}  // namespace

GutterMesh upload_gutter(Context& context, const SeamGutter& gutter, bool morphed)
{
    GutterMesh mesh;
    mesh.vertexCount = uint32_t(gutter.vertices.size());
    if (mesh.vertexCount == 0) return mesh;
    std::vector<Vertex> texspace(gutter.texspace.size());
    for (size_t i = 0; i < texspace.size(); ++i) texspace[i].uv = gutter.texspace[i];
    mesh.vertices = vertex_buffer(context, gutter.vertices);
    mesh.texspace = vertex_buffer(context, texspace);
    if (morphed) {
        mesh.source =
            Buffer(context, gutter.source.size() * sizeof(uint32_t), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
        mesh.source.write(gutter.source.data(), gutter.source.size() * sizeof(uint32_t));
        mesh.deformed = Buffer(context, mesh.vertices.size(),
                               VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                   VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                               false);
    }
    return mesh;
}

SkinLightingPass::SkinLightingPass(Context& context, FrameGraph& graph, const GpuScene& scene, const SkinShared& shared)
    : SkinSurfacePass(context, scene, shared, SKIN_BINDING_RHOD + 1)
{
    GraphicsPipelineDesc desc;
    desc.vertexShader = "skin/skin_texspace.vert";
    desc.fragmentShader = "skin/skin_lighting.frag";
    desc.secondUvStream = true;  // where each vertex lands in texture space
    desc.layout = layout_;
    desc.renderPass = graph.compatible_render_pass({kHdrFormat, VK_FORMAT_R16G16_SFLOAT}, VK_FORMAT_UNDEFINED);
    desc.colorAttachments = 2;
    desc.depthTest = desc.depthWrite = false;
    desc.cull = VK_CULL_MODE_NONE;  // UV charts may be mirrored
    pipeline_ = create_graphics_pipeline(context, desc);
}

SkinLightingPass::Output SkinLightingPass::add(FrameGraph& graph, const FrameView& frame, const GpuObject& object,
                                               const std::string& surface, const FacialMaps& facial,
                                               const SkinPush& push, uint32_t size, const GutterMesh* gutter)
{
    ImageDesc desc;
    desc.format = kHdrFormat;
    desc.width = desc.height = size;
    Output out;
    out.irradiance = graph.create("skin/irradiance/" + surface, desc);
    desc.format = VK_FORMAT_R16G16_SFLOAT;
    out.stretch = graph.create("skin/stretch/" + surface, desc);
    const bool morphedCopies = gutter && gutter->vertexCount > 0 && gutter->morphed() && object.weights;
    std::optional<BufferRef> copies;
    if (morphedCopies) {
        copies = graph.import_buffer("skin/seam-copies/" + surface, gutter->deformed.get());
        scene_.deformer().declare(graph, "skin-seam-morph/" + surface,
                                  DeformJob{object.mesh, object.weights->get(), gutter->source.get(),
                                            gutter->vertexCount, *copies, kSkinTextureSpaceGroup});
    }
    PassBuilder pass = graph.add_pass("skin-light/" + surface);
    if (copies) pass.vertex_input(*copies);
    pass.group(kSkinTextureSpaceGroup)
        .render_area(push.texels, push.texels)                  // skinDetailScale: the used sub-rectangle only
        .color(out.irradiance, LoadOp::Clear, glm::vec4(0.0f))  // alpha 0: not covered
        .color(out.stretch, LoadOp::Clear, glm::vec4(0.0f));
    declare_skin_inputs(pass, frame, facial);
    pass.record(LightingDraw{surface_draw(pipeline_, frame, object, facial, push, TextureFootprint::Isotropic), gutter},
                record_lighting);
    return out;
}

}  // namespace medusa
