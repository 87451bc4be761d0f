// Seam copies (passes/skin/seam_gutter.h): which edges are seams, where the far side's triangles
// land, mirrored charts, reach and bounds.
#include <doctest/doctest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/procedural.h"
#include "passes/skin/seam_gutter.h"

using namespace medusa;

namespace {

// Two unit squares side by side in the plane z = 0, each its own UV chart: A (x in [0, 1]) with
// uv = 0.25 p + 0.1, and B (x in [1, 2]) placed at u in [0.6, 0.85], mirrored in u or not. They share
// the 3D edge x = 1, cut in UV.
MeshData two_charts(bool mirrored)
{
    MeshData mesh;
    mesh.name = "two charts";
    auto vertex = [](glm::vec3 p, glm::vec2 uv) { return Vertex{p, {0, 0, 1}, uv, {1, 0, 0, 1}}; };
    for (int y = 0; y <= 1; ++y)
        for (int x = 0; x <= 1; ++x) {
            const glm::vec3 p(float(x), float(y), 0.0f);
            mesh.vertices.push_back(vertex(p, 0.25f * glm::vec2(p) + 0.1f));
        }
    for (int y = 0; y <= 1; ++y)
        for (int x = 1; x <= 2; ++x) {
            const glm::vec3 p(float(x), float(y), 0.0f);
            const float u = mirrored ? 0.85f - 0.25f * (p.x - 1.0f) : 0.6f + 0.25f * (p.x - 1.0f);
            mesh.vertices.push_back(vertex(p, {u, 0.1f + 0.25f * p.y}));
        }
    mesh.indices = {0, 1, 3, 0, 3, 2, 4, 5, 7, 4, 7, 6};
    compute_bounds(mesh);
    return mesh;
}

// A's parametrization continued to any point of the plane, and B's.
glm::vec2 chart_a(glm::vec3 p)
{
    return 0.25f * glm::vec2(p) + 0.1f;
}
glm::vec2 chart_b(glm::vec3 p, bool mirrored)
{
    return {mirrored ? 0.85f - 0.25f * (p.x - 1.0f) : 0.6f + 0.25f * (p.x - 1.0f), 0.1f + 0.25f * p.y};
}

}  // namespace

TEST_CASE("seam gutter: the far chart lands where the near chart's parametrization continues, mirrored or not")
{
    for (bool mirrored : {false, true}) {
        INFO("mirrored " << mirrored);
        const MeshData mesh = two_charts(mirrored);
        const SeamGutter gutter = build_seam_gutter(mesh, glm::mat4(1.0f), 2.0f);
        CHECK(gutter.seamEdges == 1);
        REQUIRE(gutter.source.size() == 12);  // both triangles of each side, copied beside the other
        REQUIRE(gutter.texspace.size() == gutter.source.size());
        int besideA = 0, besideB = 0;
        for (size_t i = 0; i < gutter.source.size(); ++i) {
            const Vertex& v = mesh.vertices[gutter.source[i]];
            const glm::vec3 p = v.position;
            const glm::vec2 t = gutter.texspace[i];
            if (glm::length(v.uv - chart_b(p, mirrored)) < 1e-6f) {
                CHECK(glm::length(t - chart_a(p)) < 1e-6f);  // one of B's, placed in A's parametrization
                ++besideA;
            } else {
                CHECK(glm::length(v.uv - chart_a(p)) < 1e-6f);
                CHECK(glm::length(t - chart_b(p, mirrored)) < 1e-6f);
                ++besideB;
            }
        }
        CHECK(besideA == 6);
        CHECK(besideB == 6);
        // Mirrored, A's copies continue B's u past 0.85 to 1.1; otherwise all stay inside the square.
        CHECK(gutter.overflow == doctest::Approx(mirrored ? 0.1 : 0.0));
    }
}

TEST_CASE("seam gutter: a sphere's u seam gets the other side of the sphere one period over; its poles get none")
{
    const int segments = 32, rings = 16;
    const auto sphere = generate_mesh("sphere", {{"radius", 1.0}, {"segments", segments}, {"rings", rings}}, "test");
    const float reach = 0.3f;  // world units: 2.4 columns of the sphere at the equator
    const SeamGutter gutter = build_seam_gutter(*sphere, glm::mat4(1.0f), reach, 0.1f);
    // One per ring but the two at the poles: the pole fans' cuts make the poles cone points.
    CHECK(gutter.seamEdges == size_t(rings - 2));
    REQUIRE(!gutter.source.empty());
    float reachedLeft = 0.0f, reachedRight = 0.0f;
    for (size_t i = 0; i < gutter.source.size(); ++i) {
        const glm::vec2 uv = sphere->vertices[gutter.source[i]].uv, t = gutter.texspace[i];
        CHECK(std::abs(std::abs(t.x - uv.x) - 1.0f) < 1e-5f);  // shifted by one period in u ...
        CHECK(t.y == doctest::Approx(uv.y).epsilon(1e-6));     // ... and not in v
        CHECK((t.x >= 1.0f - 1e-6f || t.x <= 1e-6f));          // beyond the chart's edge
        reachedLeft = std::max(reachedLeft, -t.x);
        reachedRight = std::max(reachedRight, t.x - 1.0f);
    }
    // Reach is measured with the largest UV-per-world stretch of the triangle at the seam (along v
    // at the equator: 1/pi per unit), so the copies cover at least reach / (2 pi) in u.
    const float needed = reach / (2.0f * float(M_PI));
    CHECK(reachedLeft >= needed);
    CHECK(reachedRight >= needed);
    CHECK(gutter.overflow == doctest::Approx(std::max(reachedLeft, reachedRight)));
    CHECK(gutter.overflow <= 0.1f + 1.0f / segments);  // maxReachUv, plus the last column that crossed it
    CHECK(texture_space_border(gutter.overflow) == kMaxTextureSpaceBorder);
}

TEST_CASE("seam gutter: no seams, no copies; the copies stop at their reach and at the triangle budget")
{
    const auto plane = generate_mesh("plane", {{"size", {2.0, 2.0}}, {"subdivisions", 8}}, "test");
    const SeamGutter none = build_seam_gutter(*plane, glm::mat4(1.0f), 1.0f);
    CHECK(none.seamEdges == 0);
    CHECK(none.source.empty());
    CHECK(texture_space_border(none.overflow) == 0.0f);

    const auto sphere = generate_mesh("sphere", {{"radius", 1.0}, {"segments", 64}, {"rings", 32}}, "test");
    const SeamGutter near = build_seam_gutter(*sphere, glm::mat4(1.0f), 0.05f);
    const SeamGutter far = build_seam_gutter(*sphere, glm::mat4(1.0f), 0.2f);
    CHECK(near.source.size() < far.source.size());
    // World reach scales with the object's transform: half the size, half the UV reach.
    const SeamGutter scaled = build_seam_gutter(*sphere, glm::scale(glm::mat4(1.0f), glm::vec3(4.0f)), 0.8f);
    CHECK(scaled.source.size() == far.source.size());
    const SeamGutter capped = build_seam_gutter(*sphere, glm::mat4(1.0f), 0.2f, 0.1f, 10);
    CHECK(capped.source.size() == 3 * 10);
}

TEST_CASE("seam gutter: texture space keeps a border only as wide as the copies need, at most 1/32")
{
    CHECK(texture_space_border(0.0f) == 0.0f);
    CHECK(texture_space_border(0.01f) == 0.01f);
    CHECK(texture_space_border(0.5f) == kMaxTextureSpaceBorder);
    CHECK(texspace_of({0.0f, 1.0f}, 0.25f) == glm::vec2(0.25f, 0.75f));
}
