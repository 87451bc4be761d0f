// Texture space across UV seams (docs/skin.md, "Seams: stitched by a gutter"). Where a mesh edge
// is cut in UV (its two triangles share the edge's 3D endpoints but neither endpoint's UV), the
// surface on the far side is copied into the empty texels beside the near side's chart edge:
// the far triangles within reach of the edge, unfolded by the 2D similarity (a reflection where the
// charts are mirrored) that maps the far UV edge onto the near one. The lighting pass draws those
// copies before the mesh, so the gutter holds the far side's irradiance and stretch, and the blur
// taps that leave a chart read the surface that continues across the seam.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "engine/scene.h"

namespace medusa {

// The most a gutter may reach outside the [0, 1]^2 UV square: texture space keeps a border that
// wide (at most 1/32 a side) for charts that touch the square's edge.
constexpr float kMaxTextureSpaceBorder = 1.0f / 32.0f;

struct SeamGutter {
    // Three per triangle: the mesh vertex each copy vertex is (the far side's, with its own uv for
    // the material; it moves with the mesh's morph targets) ...
    std::vector<uint32_t> source;
    // ... and where it lands in texture space, in UV units (outside [0, 1] beside the square's edge).
    std::vector<glm::vec2> texspace;
    size_t seamEdges = 0;   // edges cut in UV that have a far side (each edge counted once)
    float overflow = 0.0f;  // how far the copies reach outside [0, 1]^2, in UV units
};

// The gutter of every seam of `mesh` (placed in the world by `model`), reaching `reachWorld` world
// units from each seam edge (measured with the near triangle's largest UV-per-world stretch) and at
// most `maxReachUv` in UV. At most `maxTriangles` copies in all, the nearest first.
SeamGutter build_seam_gutter(const MeshData& mesh, const glm::mat4& model, float reachWorld, float maxReachUv = 0.1f,
                             size_t maxTriangles = 1u << 20);

// The border texture space keeps around the UV square for a gutter that reaches `overflow` outside it.
float texture_space_border(float overflow);
// Where uv lands in texture space with that border: border + uv (1 - 2 border).
inline glm::vec2 texspace_of(glm::vec2 uv, float border)
{
    return glm::vec2(border) + uv * (1.0f - 2.0f * border);
}

}  // namespace medusa
