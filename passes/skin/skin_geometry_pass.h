// Where each texel of a skin surface's texture space lies on the surface, in two passes over the
// used sub-rectangle. The surface keeps the products of both across frames, and each pass runs
// only in a frame where what it was drawn from changed:
// - "skin-triangles/<surface>": the mesh rasterized at its UVs, writing only which triangle covers
//   each texel ("skin/triangles/<surface>", R32_UINT). The surface's seam copies (seam_gutter.h)
//   are drawn first, so the mesh wins where they overlap a chart. The ids depend only on where the
//   UVs land (the used texels, the texture-space border, the seam copies), not on the view or the
//   morph.
// - "skin-geometry/<surface>": a full-screen pass that rebuilds each covered texel's surface point
//   from its triangle: "skin/position/<surface>" (RGBA32F, world; alpha 1 on covered texels),
//   "skin/normals/<surface>" (RGBA16F: the interpolated and the bumped shading normal,
//   octahedral), "skin/albedo/<surface>" (RGBA16F) and "skin/stretch/<surface>" (RG16F:
//   texture-space units per world unit along u and v). They depend on the pose (transform and
//   morph weights), the used texels and the surface's pipeline (its bump form), not on the view or
//   the lights.
// The lighting (skin_lighting_pass.h) reads them every frame. Lighting while rasterizing cost
// lavapipe twice as much: it shades every 4x4 block a triangle touches, and the bust's triangles
// cover a few texels each (docs/skin.md, "Lighting texture space once per texel").
#pragma once

#include <map>
#include <vector>

#include "seam_gutter.h"
#include "skin_surface.h"

namespace medusa {

// A surface's seam copies on the GPU, three vertices a triangle: a Vertex stream whose uv is each
// copy vertex's texture-space position, and the mesh vertex each copy vertex is (the geometry pass
// reads that vertex from the mesh's own, possibly morphed, vertices).
struct GutterMesh {
    Buffer texspace;
    Buffer source;
    uint32_t vertexCount = 0;
};
GutterMesh upload_gutter(Context& context, const SeamGutter& gutter);

// The geometry pass's products, this frame's imports of the surface's kept images.
struct SurfaceGeometry {
    ImageRef position, normals, albedo, stretch;
};

class SkinGeometryPass : SkinSurfacePass {
public:
    SkinGeometryPass(Context& context, FrameGraph& graph, const GpuScene& scene, const SkinShared& shared);

    // Declares "skin-triangles/<surface>" and "skin-geometry/<surface>" where they must be drawn
    // again; `gutter` may be null (no seams, or --seam-gutter off).
    SurfaceGeometry add(FrameGraph& graph, const FrameView& frame, const GpuObject& object, const std::string& surface,
                        const SkinPush& push, uint32_t size, const GutterMesh* gutter);

    // Bytes of the surfaces' kept images (triangle ids and geometry, five per surface).
    VkDeviceSize kept_bytes() const;

private:
    // What a surface's triangle ids were drawn with; texels 0: not drawn yet.
    struct TriangleKey {
        uint32_t texels = 0;
        float border = 0.0f;
        const GutterMesh* gutter = nullptr;
        bool operator==(const TriangleKey&) const = default;
    };
    // What its geometry was drawn with: the ids' key, the pose and the pipeline.
    struct GeometryKey {
        TriangleKey triangles;
        glm::mat4 transform{0.0f};
        std::vector<float> weights;
        VkPipeline pipeline = VK_NULL_HANDLE;
        bool operator==(const GeometryKey&) const = default;
    };
    struct Cache {
        Image triangles, position, normals, albedo, stretch;
        TriangleKey trianglesDrawn;
        GeometryKey geometryDrawn;
    };
    Cache& cache(const GpuObject& object, const std::string& surface, uint32_t size);
    ImageRef import_triangles(FrameGraph& graph, Cache& cache, const GpuObject& object, const std::string& surface,
                              const SkinPush& push, const GutterMesh* gutter, bool keep);

    Context& context_;
    std::map<const GpuObject*, Cache> caches_;
    DescriptorSetLayoutHandle triangleSetLayout_;
    PipelineLayoutHandle geometryLayout_;
    PipelineHandle trianglePipeline_;
    PipelineVariants geometryPipelines_;  // one per bump form and map count
};

}  // namespace medusa
