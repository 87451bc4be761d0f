#include "seam_gutter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <map>
#include <set>
#include <unordered_map>

namespace medusa {

namespace {

constexpr double kSameUv = 1e-6;  // UVs closer than this are one UV vertex

// One triangle's side of a mesh edge: its endpoints in the order of their welded ids, and the
// triangle's third vertex.
struct EdgeSide {
    uint32_t triangle;
    uint32_t a, b, c;  // vertex indices
};

struct MeshTopology {
    std::vector<std::vector<uint32_t>> neighbours;  // per triangle, across edges not cut in UV
    std::vector<std::pair<EdgeSide, EdgeSide>> seams;
};

// Vertices at the same position (to 1e-6 of the mesh's size) get one id.
std::vector<uint32_t> weld_positions(const MeshData& mesh)
{
    const glm::dvec3 lo(mesh.boundsMin), hi(mesh.boundsMax);
    const double cell = std::max(1e-6 * glm::length(hi - lo), 1e-30);
    std::map<std::array<long long, 3>, uint32_t> ids;
    std::vector<uint32_t> weld(mesh.vertices.size());
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const glm::dvec3 q = glm::round((glm::dvec3(mesh.vertices[i].position) - lo) / cell);
        const std::array<long long, 3> key{(long long)q.x, (long long)q.y, (long long)q.z};
        weld[i] = ids.emplace(key, uint32_t(ids.size())).first->second;
    }
    return weld;
}

bool same_uv(const MeshData& mesh, uint32_t i, uint32_t j)
{
    return glm::length(glm::dvec2(mesh.vertices[i].uv) - glm::dvec2(mesh.vertices[j].uv)) <= kSameUv;
}

std::unordered_map<uint64_t, std::vector<EdgeSide>> edge_sides(const MeshData& mesh, const std::vector<uint32_t>& weld)
{
    std::unordered_map<uint64_t, std::vector<EdgeSide>> sides;
    const uint32_t triangles = uint32_t(mesh.indices.size() / 3);
    for (uint32_t t = 0; t < triangles; ++t) {
        const uint32_t* v = &mesh.indices[3 * t];
        for (int e = 0; e < 3; ++e) {
            uint32_t a = v[e], b = v[(e + 1) % 3];
            if (weld[a] == weld[b]) continue;  // collapsed
            if (weld[a] > weld[b]) std::swap(a, b);
            sides[(uint64_t(weld[a]) << 32) | weld[b]].push_back({t, a, b, v[(e + 2) % 3]});
        }
    }
    return sides;
}

// Edges with two sides: joined (same UVs at both ends), or a seam (different UVs at both ends).
// An edge whose UVs differ at one end only is a cut around that end, a cone point (a pole), whose
// UVs are arbitrary: seams that end there get no copies (their neighbours' copies reach past it).
MeshTopology mesh_topology(const MeshData& mesh)
{
    MeshTopology topology;
    topology.neighbours.resize(mesh.indices.size() / 3);
    const std::vector<uint32_t> weld = weld_positions(mesh);
    std::vector<std::pair<EdgeSide, EdgeSide>> seams;
    std::vector<bool> cone(mesh.vertices.size(), false);  // by weld id
    for (const auto& [key, sides] : edge_sides(mesh, weld)) {
        if (sides.size() != 2) continue;  // a border, or non-manifold
        const EdgeSide &s = sides[0], &t = sides[1];
        const bool sameA = same_uv(mesh, s.a, t.a), sameB = same_uv(mesh, s.b, t.b);
        if (sameA && sameB) {
            topology.neighbours[s.triangle].push_back(t.triangle);
            topology.neighbours[t.triangle].push_back(s.triangle);
        } else if (!sameA && !sameB) {
            seams.push_back({s, t});
        } else {
            cone[weld[sameA ? s.b : s.a]] = true;
        }
    }
    for (const auto& seam : seams)
        if (!cone[weld[seam.first.a]] && !cone[weld[seam.first.b]]) topology.seams.push_back(seam);
    return topology;
}

// 2D points as complex numbers.
glm::dvec2 mul(glm::dvec2 p, glm::dvec2 q)
{
    return {p.x * q.x - p.y * q.y, p.x * q.y + p.y * q.x};
}
glm::dvec2 div(glm::dvec2 p, glm::dvec2 q)
{
    return mul(p, glm::dvec2(q.x, -q.y)) / glm::dot(q, q);
}
glm::dvec2 conj(glm::dvec2 p)
{
    return {p.x, -p.y};
}
double side_of(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p)
{
    const glm::dvec2 d = b - a, q = p - a;
    return d.x * q.y - d.y * q.x;
}

// z -> near + alpha (z - far), or with z - far conjugated (the charts mirrored).
struct Unfolding {
    glm::dvec2 far, nearOrigin, alpha;
    bool reflect = false;
    glm::dvec2 apply(glm::dvec2 z) const
    {
        const glm::dvec2 d = z - far;
        return nearOrigin + mul(alpha, reflect ? conj(d) : d);
    }
};

glm::dvec2 uv_of(const MeshData& mesh, uint32_t i)
{
    return glm::dvec2(mesh.vertices[i].uv);
}

// The similarity taking the far side's UV edge onto the near side's that puts the far triangle on
// the other side of the edge from the near one; false where either UV edge is degenerate.
bool unfolding(const MeshData& mesh, const EdgeSide& near, const EdgeSide& far, Unfolding& out)
{
    const glm::dvec2 a1 = uv_of(mesh, near.a), b1 = uv_of(mesh, near.b), c1 = uv_of(mesh, near.c);
    const glm::dvec2 a2 = uv_of(mesh, far.a), b2 = uv_of(mesh, far.b);
    if (glm::length(b1 - a1) <= kSameUv || glm::length(b2 - a2) <= kSameUv) return false;
    for (bool reflect : {false, true}) {
        out = {a2, a1, div(b1 - a1, reflect ? conj(b2 - a2) : b2 - a2), reflect};
        const double nearSide = side_of(a1, b1, c1), farSide = side_of(a1, b1, out.apply(uv_of(mesh, far.c)));
        if (nearSide * farSide < 0.0) return true;
    }
    return false;
}

// The largest UV length per world length over directions in the triangle (its UV Jacobian's
// largest singular value); 0 where the triangle is degenerate.
double uv_per_world(const MeshData& mesh, const glm::dmat3& model, uint32_t triangle)
{
    const uint32_t* v = &mesh.indices[3 * triangle];
    const glm::dvec3 p0(mesh.vertices[v[0]].position);
    const glm::dvec3 e1 = model * (glm::dvec3(mesh.vertices[v[1]].position) - p0);
    const glm::dvec3 e2 = model * (glm::dvec3(mesh.vertices[v[2]].position) - p0);
    const glm::dvec2 d1 = uv_of(mesh, v[1]) - uv_of(mesh, v[0]), d2 = uv_of(mesh, v[2]) - uv_of(mesh, v[0]);
    const double l1 = glm::length(e1);
    if (l1 <= 0.0) return 0.0;
    const glm::dvec3 x = e1 / l1, yRaw = e2 - glm::dot(e2, x) * x;
    const double ly = glm::length(yRaw);
    if (ly <= 1e-12 * l1) return 0.0;
    // Local coordinates (l1, 0) and (e2.x, ly); J maps them to d1, d2.
    const glm::dmat2 world(glm::dvec2(l1, 0.0), glm::dvec2(glm::dot(e2, x), ly));
    const glm::dmat2 uv(d1, d2);
    const glm::dmat2 J = uv * glm::inverse(world);
    const glm::dmat2 JtJ = glm::transpose(J) * J;
    const double tr = JtJ[0][0] + JtJ[1][1], det = glm::determinant(JtJ);
    return std::sqrt(0.5 * (tr + std::sqrt(std::max(tr * tr - 4.0 * det, 0.0))));
}

double distance_to_segment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b)
{
    const glm::dvec2 d = b - a;
    const double t = std::clamp(glm::dot(p - a, d) / glm::dot(d, d), 0.0, 1.0);
    return glm::length(p - (a + t * d));
}

// Each triangle's chart: the connected parts of the mesh across edges not cut in UV.
std::vector<uint32_t> chart_ids(const MeshTopology& topology)
{
    std::vector<uint32_t> chart(topology.neighbours.size(), UINT32_MAX);
    uint32_t next = 0;
    for (uint32_t start = 0; start < chart.size(); ++start) {
        if (chart[start] != UINT32_MAX) continue;
        std::vector<uint32_t> stack{start};
        chart[start] = next;
        while (!stack.empty()) {
            const uint32_t t = stack.back();
            stack.pop_back();
            for (uint32_t n : topology.neighbours[t])
                if (chart[n] == UINT32_MAX) stack.push_back(n), chart[n] = next;
        }
        ++next;
    }
    return chart;
}

struct GutterBuilder {
    const MeshData& mesh;
    const MeshTopology& topology;
    const std::vector<uint32_t> chart;
    size_t maxTriangles;
    SeamGutter gutter;

    // A copy and its distance from the seam edge it continues (its centroid's, in UV units).
    struct Copy {
        double distance;
        uint32_t triangle;
        Unfolding unfolding;
    };
    std::vector<Copy> copies;
    // One copy of a triangle beside each chart, from the seam edge nearest it: the edges along one
    // seam unfold its far side almost alike (exactly alike on a periodic chart), and copying it
    // from each of them would multiply the copies by the seam's length in edges.
    std::map<std::pair<uint32_t, uint32_t>, size_t> copyOf;  // (triangle, near chart) -> copies[i]

    void emit(uint32_t triangle, uint32_t nearChart, const Unfolding& f, double distance)
    {
        const auto [it, added] = copyOf.emplace(std::pair{triangle, nearChart}, copies.size());
        if (added)
            copies.push_back({distance, triangle, f});
        else if (distance < copies[it->second].distance)
            copies[it->second] = {distance, triangle, f};
    }

    // Farthest first: where the copies of two chart edges meet in the space between the charts, each
    // texel keeps the copy nearest its own seam (painter's order, per triangle).
    SeamGutter finish()
    {
        std::stable_sort(copies.begin(), copies.end(),
                         [](const Copy& p, const Copy& q) { return p.distance > q.distance; });
        for (const Copy& copy : copies)
            for (int k = 0; k < 3; ++k) {
                const uint32_t i = mesh.indices[3 * copy.triangle + k];
                const glm::dvec2 t = copy.unfolding.apply(uv_of(mesh, i));
                gutter.source.push_back(i);
                gutter.texspace.push_back(glm::vec2(t));
                const double outside = std::max({-t.x, t.x - 1.0, -t.y, t.y - 1.0, 0.0});
                gutter.overflow = std::max(gutter.overflow, float(outside));
            }
        return std::move(gutter);
    }

    // The far side's triangles, breadth first from the one at the seam, while they come within
    // `reachUv` of the near UV edge.
    void unfold_far_side(const EdgeSide& near, const EdgeSide& far, const Unfolding& f, double reachUv)
    {
        const glm::dvec2 a1 = uv_of(mesh, near.a), b1 = uv_of(mesh, near.b);
        std::deque<uint32_t> queue{far.triangle};
        std::set<uint32_t> seen{far.triangle};
        while (!queue.empty() && copies.size() < maxTriangles) {
            const uint32_t t = queue.front();
            queue.pop_front();
            double nearest = INFINITY;
            glm::dvec2 centroid(0.0);
            for (int k = 0; k < 3; ++k) {
                const glm::dvec2 p = f.apply(uv_of(mesh, mesh.indices[3 * t + k]));
                nearest = std::min(nearest, distance_to_segment(p, a1, b1));
                centroid += p / 3.0;
            }
            if (nearest > reachUv) continue;
            emit(t, chart[near.triangle], f, distance_to_segment(centroid, a1, b1));
            for (uint32_t n : topology.neighbours[t])
                if (seen.insert(n).second) queue.push_back(n);
        }
    }
};

}  // namespace

SeamGutter build_seam_gutter(const MeshData& mesh, const glm::mat4& model, float reachWorld, float maxReachUv,
                             size_t maxTriangles)
{
    const MeshTopology topology = mesh_topology(mesh);
    GutterBuilder builder{mesh, topology, chart_ids(topology), maxTriangles, {}, {}, {}};
    const glm::dmat3 linear(model);
    for (const auto& [s, t] : topology.seams) {
        ++builder.gutter.seamEdges;
        for (const auto& [near, far] : {std::pair{s, t}, std::pair{t, s}}) {
            Unfolding f;
            if (!unfolding(mesh, near, far, f)) continue;
            const double reachUv = std::min(double(maxReachUv), reachWorld * uv_per_world(mesh, linear, near.triangle));
            builder.unfold_far_side(near, far, f, reachUv);
        }
    }
    return builder.finish();
}

float texture_space_border(float overflow)
{
    return std::clamp(overflow, 0.0f, kMaxTextureSpaceBorder);
}

}  // namespace medusa
