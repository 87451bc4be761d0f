// Texture-space lighting of one skin surface, in two passes over the used sub-rectangle:
// - "skin-triangles/<surface>": the mesh rasterized at its UVs, writing only which triangle covers
//   each texel ("skin/triangles/<surface>", R32_UINT). The surface's seam copies (seam_gutter.h)
//   are drawn first, so the mesh wins where they overlap a chart. The ids depend only on where the
//   UVs land, not on the view or the morph: each surface keeps its own image of them across
//   frames, and the pass runs only in a frame whose used texels, texture-space border or seam
//   copies differ from those it was last drawn with.
// - "skin-light/<surface>": a full-screen pass that rebuilds each covered texel's surface point
//   from its triangle and lights it, into "skin/irradiance/<surface>" (RGBA16F: irradiance from
//   every light, shadowed by the facial shadow map, times 1 - rho_s rhodTex(N.L), times the
//   pre-scatter albedo; alpha 1 on covered texels) and "skin/stretch/<surface>" (RG16F:
//   texture-space units per world unit along u and v).
// Lighting while rasterizing cost lavapipe twice as much: it shades every 4x4 block a triangle
// touches, and the bust's triangles cover a few texels each (docs/skin.md, "Lighting texture
// space once per texel").
#pragma once

#include <map>

#include "seam_gutter.h"
#include "skin_surface.h"

namespace medusa {

// A surface's seam copies on the GPU, three vertices a triangle: a Vertex stream whose uv is each
// copy vertex's texture-space position, and the mesh vertex each copy vertex is (the lighting pass
// reads that vertex from the mesh's own, possibly morphed, vertices).
struct GutterMesh {
    Buffer texspace;
    Buffer source;
    uint32_t vertexCount = 0;
};
GutterMesh upload_gutter(Context& context, const SeamGutter& gutter);

class SkinLightingPass : SkinSurfacePass {
public:
    SkinLightingPass(Context& context, FrameGraph& graph, const GpuScene& scene, const SkinShared& shared);

    struct Output {
        ImageRef irradiance, stretch;
    };
    // Declares "skin-triangles/<surface>" and "skin-light/<surface>"; `facial` holds the surface's facial maps (cleared
    // ones when the scene has no key light, push.facialShadowPresent = 0); `gutter` may be null (no seams, or
    // --seam-gutter off).
    Output add(FrameGraph& graph, const FrameView& frame, const GpuObject& object, const std::string& surface,
               const FacialMaps& facial, const SkinPush& push, uint32_t size, const GutterMesh* gutter);

    // Bytes of the surfaces' triangle-id images (kept across frames, one per surface).
    VkDeviceSize triangle_cache_bytes() const;

private:
    // What a surface's triangle ids were drawn with; texels 0: not drawn yet.
    struct TriangleKey {
        uint32_t texels = 0;
        float border = 0.0f;
        const GutterMesh* gutter = nullptr;
        bool operator==(const TriangleKey&) const = default;
    };
    struct TriangleCache {
        Image image;
        TriangleKey drawn;
    };
    ImageRef import_triangles(FrameGraph& graph, const GpuObject& object, const std::string& surface,
                              const SkinPush& push, uint32_t size, const GutterMesh* gutter);

    Context& context_;
    std::map<const GpuObject*, TriangleCache> triangleCaches_;
    DescriptorSetLayoutHandle triangleSetLayout_;
    PipelineLayoutHandle lightingLayout_;
    PipelineHandle trianglePipeline_;
    PipelineVariants lightingPipelines_;  // one per bump form and map count
};

}  // namespace medusa
