// Procedural meshes and textures: geometry is well formed, normals point out, UVs stay in their
// charts, and everything is deterministic.
#include <doctest/doctest.h>

#include "test_util.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>

#include "procedural.h"

using namespace medusa;
using namespace medusa::test;
using nlohmann::json;

namespace {

// Checks that hold for every generated mesh; UVs must lie in [0, uvMax].
void check_well_formed(const MeshData& mesh, float uvMax = 1.0f)
{
    INFO("mesh: " << mesh.name);
    REQUIRE(!mesh.vertices.empty());
    REQUIRE(!mesh.indices.empty());
    REQUIRE(mesh.indices.size() % 3 == 0);
    for (uint32_t i : mesh.indices) REQUIRE(i < mesh.vertices.size());
    size_t badNormal = 0, badTangent = 0, badUv = 0, badBounds = 0;
    for (const Vertex& v : mesh.vertices) {
        if (std::abs(glm::length(v.normal) - 1.0f) > 1e-3f) ++badNormal;
        if (std::abs(glm::length(glm::vec3(v.tangent)) - 1.0f) > 1e-3f ||
            std::abs(glm::dot(glm::vec3(v.tangent), v.normal)) > 1e-3f || std::abs(v.tangent.w) != 1.0f)
            ++badTangent;
        if (v.uv.x < 0.0f || v.uv.y < 0.0f || v.uv.x > uvMax || v.uv.y > uvMax) ++badUv;
        if (glm::any(glm::lessThan(v.position, mesh.boundsMin)) ||
            glm::any(glm::greaterThan(v.position, mesh.boundsMax)))
            ++badBounds;
    }
    CHECK(badNormal == 0);
    CHECK(badTangent == 0);
    CHECK(badUv == 0);
    CHECK(badBounds == 0);
    // Counter-clockwise winding: each triangle's geometric normal agrees with its vertex normals.
    size_t wrongWinding = 0;
    for (size_t t = 0; t < mesh.indices.size(); t += 3) {
        const Vertex &a = mesh.vertices[mesh.indices[t]], &b = mesh.vertices[mesh.indices[t + 1]],
                     &c = mesh.vertices[mesh.indices[t + 2]];
        glm::vec3 g = glm::cross(b.position - a.position, c.position - a.position);
        if (glm::dot(g, a.normal + b.normal + c.normal) <= 0.0f) ++wrongWinding;
    }
    CHECK(wrongWinding == 0);
}

// Positive for a closed mesh wound outwards.
double signed_volume(const MeshData& mesh)
{
    double volume = 0.0;
    for (size_t t = 0; t < mesh.indices.size(); t += 3) {
        glm::dvec3 a(mesh.vertices[mesh.indices[t]].position), b(mesh.vertices[mesh.indices[t + 1]].position),
            c(mesh.vertices[mesh.indices[t + 2]].position);
        volume += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    return volume;
}

// Connected groups of vertices joined by triangles.
std::vector<std::vector<uint32_t>> components(const MeshData& mesh)
{
    std::vector<uint32_t> parent(mesh.vertices.size());
    std::iota(parent.begin(), parent.end(), 0u);
    auto root = [&](uint32_t i) {
        while (parent[i] != i) i = parent[i] = parent[parent[i]];
        return i;
    };
    for (size_t t = 0; t < mesh.indices.size(); t += 3)
        for (int k = 1; k < 3; ++k) parent[root(mesh.indices[t + size_t(k)])] = root(mesh.indices[t]);
    std::map<uint32_t, std::vector<uint32_t>> groups;
    for (uint32_t i = 0; i < mesh.vertices.size(); ++i) groups[root(i)].push_back(i);
    std::vector<std::vector<uint32_t>> out;
    for (auto& [r, g] : groups) out.push_back(std::move(g));
    return out;
}

}  // namespace

TEST_CASE("sphere: well formed, outward, radius honoured")
{
    auto mesh = generate_mesh("sphere", {{"radius", 2.0}, {"segments", 16}, {"rings", 8}}, "test");
    check_well_formed(*mesh);
    CHECK(mesh->vertices.size() == 17 * 7 + 2 * 16);  // one vertex per pole triangle
    for (const Vertex& v : mesh->vertices) {
        CHECK(glm::length(v.position) == doctest::Approx(2.0f).epsilon(1e-4));
        CHECK(glm::dot(v.normal, v.position) > 0.0f);
    }
    CHECK(signed_volume(*mesh) > 0.0);
    CHECK(mesh->boundsMax.y == doctest::Approx(2.0f));
    // Texture orientation as on an image seen from outside: u to the right, v down, so w = +1.
    for (const Vertex& v : mesh->vertices) CHECK(v.tangent.w == 1.0f);
}

TEST_CASE("plane facing +Y and +Z, floor")
{
    auto y = generate_mesh("plane", {{"size", {2.0, 4.0}}, {"subdivisions", 3}}, "test");
    check_well_formed(*y);
    for (const Vertex& v : y->vertices) {
        CHECK(v.normal.y == doctest::Approx(1.0f));
        CHECK(v.uv.x == doctest::Approx(v.position.x / 2.0f + 0.5f));
        CHECK(v.uv.y == doctest::Approx(v.position.z / 4.0f + 0.5f));
    }
    auto z = generate_mesh("plane", {{"facing", "z"}, {"size", 2.0}}, "test");
    check_well_formed(*z);
    for (const Vertex& v : z->vertices) {
        CHECK(v.normal.z == doctest::Approx(1.0f));
        CHECK(v.uv.x == doctest::Approx(v.position.x / 2.0f + 0.5f));
        CHECK(v.uv.y == doctest::Approx(0.5f - v.position.y / 2.0f));
    }
    auto floor = generate_mesh("floor", json::object(), "test");
    check_well_formed(*floor, 10.0f);  // tiled 10 times by default
    CHECK(floor->boundsMax.x == doctest::Approx(10.0f));
    CHECK(floor->boundsMin.y == 0.0f);
    CHECK(floor->boundsMax.y == 0.0f);
}

TEST_CASE("bust: head-sized, outward, two separate UV charts")
{
    auto mesh = generate_mesh("bust", json::object(), "test");
    check_well_formed(*mesh);
    CHECK(mesh->boundsMin.y == doctest::Approx(0.0f));
    CHECK(mesh->boundsMax.y > 0.40f);
    CHECK(mesh->boundsMax.y < 0.50f);
    auto parts = components(*mesh);
    REQUIRE(parts.size() == 2);
    // Their UV rectangles do not overlap.
    std::vector<std::pair<glm::vec2, glm::vec2>> boxes;
    for (const auto& part : parts) {
        glm::vec2 lo(1e9f), hi(-1e9f);
        for (uint32_t i : part) {
            lo = glm::min(lo, mesh->vertices[i].uv);
            hi = glm::max(hi, mesh->vertices[i].uv);
        }
        boxes.push_back({lo, hi});
        CHECK((hi.x - lo.x) > 0.9f);  // charts use the width of the square
    }
    bool overlap = boxes[0].first.y < boxes[1].second.y && boxes[1].first.y < boxes[0].second.y;
    CHECK_FALSE(overlap);
    // The head (the part reaching highest): ~0.18 m wide, normals pointing away from its centre.
    const auto& head = mesh->vertices[parts[0][0]].uv.y < 0.5f ? parts[0] : parts[1];
    glm::vec3 lo(1e9f), hi(-1e9f), centre(0.0f);
    for (uint32_t i : head) {
        lo = glm::min(lo, mesh->vertices[i].position);
        hi = glm::max(hi, mesh->vertices[i].position);
        centre += mesh->vertices[i].position / float(head.size());
    }
    CHECK(hi.x - lo.x > 0.15f);
    CHECK(hi.x - lo.x < 0.21f);
    CHECK(hi.z > 0.1f);  // the nose points to +Z
    size_t inward = 0;
    for (uint32_t i : head)
        if (glm::dot(mesh->vertices[i].normal, mesh->vertices[i].position - centre) <= 0.0f) ++inward;
    CHECK(inward == 0);
}

TEST_CASE("snake: closed, outward, u along the body, tangent along the body")
{
    auto mesh = generate_mesh("snake", json::object(), "test");
    check_well_formed(*mesh);
    CHECK(signed_volume(*mesh) > 0.0);
    float uMin = 1.0f, uMax = 0.0f;
    for (const Vertex& v : mesh->vertices) uMin = std::min(uMin, v.uv.x), uMax = std::max(uMax, v.uv.x);
    CHECK(uMin == 0.0f);
    CHECK(uMax == 1.0f);
    // A straight snake along X: its tangents point along X away from the tips.
    auto straight = generate_mesh("snake", {{"amplitude", 0.0}, {"length", 1.0}, {"segments", 64}}, "test");
    check_well_formed(*straight);
    size_t off = 0;
    for (const Vertex& v : straight->vertices)
        if (v.uv.x > 0.1f && v.uv.x < 0.9f && std::abs(v.tangent.x) < 0.99f) ++off;
    CHECK(off == 0);
    CHECK(straight->boundsMax.x - straight->boundsMin.x == doctest::Approx(1.0f).epsilon(0.01));
    CHECK(straight->boundsMin.y == doctest::Approx(0.0f).epsilon(0.001));  // lies on the floor
    auto helix = generate_mesh("snake", {{"path", "helix"}, {"coilRadius", 0.3}, {"rise", 0.1}}, "test");
    check_well_formed(*helix);
    CHECK(signed_volume(*helix) > 0.0);
    CHECK(helix->boundsMax.x == doctest::Approx(0.35f).epsilon(0.05));
}

namespace {

// The largest offset of `target` over the vertices for which `in(position, uv)` holds.
template <typename Region>
float largest_offset(const MeshData& mesh, const MorphTarget& target, Region in)
{
    float largest = 0.0f;
    for (size_t i = 0; i < mesh.vertices.size(); ++i)
        if (in(mesh.vertices[i].position, mesh.vertices[i].uv))
            largest = std::max(largest, glm::length(target.positions[i]));
    return largest;
}

// Whether every triangle keeps its orientation with the target at full weight.
bool no_triangle_flips(const MeshData& mesh, const MorphTarget& target)
{
    for (size_t t = 0; t < mesh.indices.size(); t += 3) {
        glm::vec3 rest[3], moved[3];
        for (int k = 0; k < 3; ++k) {
            const uint32_t i = mesh.indices[t + size_t(k)];
            rest[k] = mesh.vertices[i].position;
            moved[k] = rest[k] + target.positions[i];  // base + 1 * offset
        }
        if (glm::dot(glm::cross(rest[1] - rest[0], rest[2] - rest[0]),
                     glm::cross(moved[1] - moved[0], moved[2] - moved[0])) <= 0.0f)
            return false;
    }
    return true;
}

}  // namespace

TEST_CASE("bust: jawOpen, smile and browRaise move the mouth, cheeks and brow by millimetres, never the crown")
{
    auto mesh = generate_mesh("bust", json::object(), "test");
    REQUIRE(mesh->targets.size() == 3);
    CHECK(mesh->defaultWeights == std::vector<float>{0, 0, 0});
    for (const MorphTarget& target : mesh->targets) {
        INFO("target " << target.name);
        REQUIRE(target.positions.size() == mesh->vertices.size());
        REQUIRE(target.normals.size() == mesh->vertices.size());
        // The crown and back of the head, and the whole neck and shoulders chart, stay exactly put.
        size_t moved = 0;
        for (size_t i = 0; i < mesh->vertices.size(); ++i) {
            const Vertex& v = mesh->vertices[i];
            const bool crown = v.position.y > 0.40f && v.position.z < 0.0f;
            if ((crown || v.uv.y >= 0.70f) && target.positions[i] != glm::vec3(0.0f)) ++moved;
        }
        CHECK(moved == 0);
        CHECK(no_triangle_flips(*mesh, target));
        CHECK(largest_offset(*mesh, target, [](glm::vec3, glm::vec2) { return true; }) < 0.015f);
    }
    const MorphTarget &jaw = mesh->targets[0], &smile = mesh->targets[1], &brow = mesh->targets[2];
    CHECK(jaw.name == "jawOpen");
    CHECK(smile.name == "smile");
    CHECK(brow.name == "browRaise");
    auto front = [](glm::vec3 p, float x0, float x1, float y0, float y1) {
        return std::abs(p.x) >= x0 && std::abs(p.x) <= x1 && p.y >= y0 && p.y <= y1 && p.z > 0.06f;
    };
    // jawOpen: every vertex of the lower lip and chin on the midline goes down by 5 mm or more;
    // the upper lip, nose and everything above stay.
    size_t lowerFace = 0, stuck = 0;
    for (size_t i = 0; i < mesh->vertices.size(); ++i) {
        const glm::vec3 p = mesh->vertices[i].position;
        if (!front(p, 0.0f, 0.002f, 0.245f, 0.278f) || mesh->vertices[i].uv.y >= 0.70f) continue;
        ++lowerFace;
        if (glm::length(jaw.positions[i]) < 0.005f || jaw.positions[i].y > -0.004f) ++stuck;
    }
    CHECK(lowerFace > 3);
    CHECK(stuck == 0);
    CHECK(largest_offset(*mesh, jaw, [&](glm::vec3 p, glm::vec2) { return front(p, 0.0f, 0.03f, 0.30f, 1.0f); }) ==
          0.0f);
    // smile: the mouth corners move by a few mm; the midline does not move.
    const float corners = largest_offset(
        *mesh, smile, [&](glm::vec3 p, glm::vec2 uv) { return front(p, 0.01f, 0.035f, 0.27f, 0.30f) && uv.y < 0.70f; });
    CHECK(corners > 0.002f);
    CHECK(corners < 0.006f);
    CHECK(largest_offset(*mesh, smile, [&](glm::vec3 p, glm::vec2) { return std::abs(p.x) < 0.002f; }) == 0.0f);
    // browRaise: the brow goes up 4-7 mm; the mouth and chin stay.
    float browUp = 0.0f;
    for (size_t i = 0; i < mesh->vertices.size(); ++i)
        if (front(mesh->vertices[i].position, 0.0f, 0.04f, 0.34f, 0.36f) && mesh->vertices[i].uv.y < 0.70f)
            browUp = std::max(browUp, brow.positions[i].y);
    CHECK(browUp > 0.004f);
    CHECK(browUp < 0.007f);
    CHECK(largest_offset(*mesh, brow, [&](glm::vec3 p, glm::vec2) { return p.y < 0.30f; }) == 0.0f);
}

TEST_CASE("snake slither: base + wavePhase0 is the snake without slither, waveQuarter the wave a quarter on")
{
    const double waves = 2.0, length = 1.2, amplitude = 0.08, slither = 0.5;
    auto mesh = generate_mesh("snake", {{"slither", slither}}, "test");
    auto still = generate_mesh("snake", json::object(), "test");
    check_well_formed(*mesh);
    REQUIRE(mesh->targets.size() == 2);
    CHECK(mesh->targets[0].name == "wavePhase0");
    CHECK(mesh->targets[1].name == "waveQuarter");
    CHECK(mesh->defaultWeights == std::vector<float>{1, 0});
    CHECK(mesh->waveAngularSpeed == doctest::Approx(2.0 * 3.14159265358979 * waves / length * slither));
    REQUIRE(mesh->vertices.size() == still->vertices.size());
    CHECK(mesh->indices == still->indices);
    const MorphTarget &phase0 = mesh->targets[0], &quarter = mesh->targets[1];
    // At the default weights {1, 0}: today's snake, vertex for vertex.
    float position = 0.0f, normal = 0.0f;
    for (size_t i = 0; i < mesh->vertices.size(); ++i) {
        const Vertex &v = mesh->vertices[i], &w = still->vertices[i];
        CHECK(v.uv == w.uv);
        position = std::max(position, glm::length(v.position + 1.0f * phase0.positions[i] - w.position));
        normal = std::max(normal, glm::length(v.normal + 1.0f * phase0.normals[i] - w.normal));
    }
    CHECK(position < 1e-6f);
    CHECK(normal < 1e-5f);
    // Each ring's centre (the mean of its vertices) is the centreline: the targets move it sideways
    // (z) by A sin(phi) and A cos(phi), phi growing from the head (u = 0) to the tail.
    std::map<float, std::pair<glm::dvec3, glm::dvec3>> rings;
    std::map<float, int> counts;
    for (size_t i = 0; i < mesh->vertices.size(); ++i) {
        const glm::vec2 uv = mesh->vertices[i].uv;
        if (uv.y == 1.0f || uv.x < 0.01f || uv.x > 0.99f) continue;  // the seam's copy, the tips
        rings[uv.x].first += glm::dvec3(phase0.positions[i]);
        rings[uv.x].second += glm::dvec3(quarter.positions[i]);
        ++counts[uv.x];
    }
    const double kTwoPi = 2.0 * 3.14159265358979;
    double previous = 0.0, travelled = 0.0;
    size_t off = 0;
    for (auto& [u, sums] : rings) {
        const glm::dvec3 c0 = sums.first / double(counts[u]), c1 = sums.second / double(counts[u]);
        if (std::abs(std::hypot(c0.z, c1.z) - amplitude) > 1e-5 || std::abs(c0.x) + std::abs(c1.x) > 1e-5 ||
            std::abs(c0.y) + std::abs(c1.y) > 1e-5)
            ++off;
        const double phi = std::atan2(c0.z, c1.z);  // A sin(phi), A cos(phi)
        const double step = std::remainder(phi - previous, kTwoPi);
        if (u != rings.begin()->first) {
            if (step <= 0.0) ++off;
            travelled += step;
        }
        previous = phi;
    }
    CHECK(rings.size() > 200);
    CHECK(off == 0);
    CHECK(travelled > 1.5 * kTwoPi);  // about 2 waves along the body

    // The helix too; no wave without slither, amplitude or waves.
    auto helix = generate_mesh("snake", {{"path", "helix"}, {"rise", 0.1}, {"slither", 0.3}}, "test");
    auto helixStill = generate_mesh("snake", {{"path", "helix"}, {"rise", 0.1}}, "test");
    REQUIRE(helix->targets.size() == 2);
    position = 0.0f;
    for (size_t i = 0; i < helix->vertices.size(); ++i)
        position = std::max(position, glm::length(helix->vertices[i].position + helix->targets[0].positions[i] -
                                                  helixStill->vertices[i].position));
    CHECK(position < 1e-6f);
    CHECK(still->targets.empty());
    CHECK(still->waveAngularSpeed == 0.0f);
    CHECK(generate_mesh("snake", {{"slither", 1.0}, {"amplitude", 0.0}}, "test")->targets.empty());
    CHECK(generate_mesh("snake", {{"slither", 1.0}, {"waves", 0.0}}, "test")->targets.empty());
    const std::string msg = message_of([] { generate_mesh("snake", {{"slither", 200}}, "s.json: objects[1].mesh"); });
    CHECK(contains(msg, "s.json: objects[1].mesh.params.slither: expected a number in [0, 100], got 200"));
}

TEST_CASE("crystal: faceted, convex and outward")
{
    auto mesh = generate_mesh("crystal", {{"radius", 0.15}, {"facets", 6}}, "test");
    check_well_formed(*mesh);
    CHECK(mesh->indices.size() == 6 * (2 + 1 + 1) * 3);
    CHECK(signed_volume(*mesh) > 0.0);
    for (size_t t = 0; t < mesh->indices.size(); t += 3) {
        const Vertex &a = mesh->vertices[mesh->indices[t]], &b = mesh->vertices[mesh->indices[t + 1]],
                     &c = mesh->vertices[mesh->indices[t + 2]];
        CHECK(glm::length(a.normal - b.normal) < 1e-6f);  // flat shaded
        CHECK(glm::length(a.normal - c.normal) < 1e-6f);
        CHECK(glm::dot(a.normal, (a.position + b.position + c.position) / 3.0f) > 0.0f);
    }
}

TEST_CASE("mesh generator errors name the generator and the parameter")
{
    std::string msg = message_of([] { generate_mesh("teapot", json::object(), "s.json: objects[3].mesh"); });
    CHECK(msg.find("teapot") != std::string::npos);
    CHECK(msg.find("objects[3].mesh") != std::string::npos);
    msg = message_of([] { generate_mesh("sphere", {{"radus", 1.0}}, "s.json: objects[0].mesh"); });
    CHECK(msg.find("objects[0].mesh.params.radus") != std::string::npos);
    msg = message_of([] { generate_mesh("sphere", {{"segments", "many"}}, "w"); });
    CHECK(msg.find("segments") != std::string::npos);
    CHECK(msg.find("expected a whole number in [3, ") != std::string::npos);
    CHECK_THROWS_AS(generate_mesh("sphere", {{"radius", -1.0}}, "w"), InputError);
    CHECK_THROWS_AS(generate_mesh("sphere", json::array(), "w"), InputError);
}

TEST_CASE("textures: deterministic, in [0,1], right shape")
{
    struct Case {
        const char* name;
        int channels;
    };
    for (Case c : {Case{"skin-albedo", 3}, Case{"pores", 1}, Case{"scar", 1}, Case{"scales", 1}, Case{"checker", 3}}) {
        INFO("texture: " << c.name);
        auto a = generate_texture(c.name, {{"size", 64}}, "test");
        auto b = generate_texture(c.name, {{"size", 64}}, "test");
        CHECK(a->width == 64);
        CHECK(a->height == 64);
        CHECK(a->channels == c.channels);
        REQUIRE(a->pixels.size() == size_t(64 * 64 * c.channels));
        CHECK(a->pixels == b->pixels);
        float lo = *std::min_element(a->pixels.begin(), a->pixels.end());
        float hi = *std::max_element(a->pixels.begin(), a->pixels.end());
        CHECK(lo >= 0.0f);
        CHECK(hi <= 1.0f);
        CHECK(hi > lo);  // not flat
    }
    auto def = generate_texture("pores", json::object(), "test");
    CHECK(def->width == 512);
    CHECK(def->height == 512);
    auto wide = generate_texture("scales", {{"size", {256, 32}}, {"columns", 32}, {"rows", 4}}, "test");
    CHECK(wide->width == 256);
    CHECK(wide->height == 32);
}

TEST_CASE("skin albedo is a warm skin tone")
{
    auto skin = generate_texture("skin-albedo", {{"size", 128}}, "test");
    glm::dvec3 mean(0.0);
    for (size_t i = 0; i < skin->pixels.size(); i += 3)
        mean += glm::dvec3(skin->pixels[i], skin->pixels[i + 1], skin->pixels[i + 2]) / double(128 * 128);
    CHECK(mean.r == doctest::Approx(0.55).epsilon(0.05));
    CHECK(mean.g == doctest::Approx(0.36).epsilon(0.05));
    CHECK(mean.b == doctest::Approx(0.28).epsilon(0.05));
}

TEST_CASE("scales tile: the left and right edges match as well as neighbouring columns do")
{
    auto s = generate_texture("scales", {{"size", 128}, {"columns", 8}, {"rows", 8}}, "test");
    double seam = 0.0, inner = 0.0;
    for (int y = 0; y < 128; ++y) {
        seam += std::abs(s->pixels[size_t(y * 128 + 127)] - s->pixels[size_t(y * 128)]);
        inner += std::abs(s->pixels[size_t(y * 128 + 64)] - s->pixels[size_t(y * 128 + 63)]);
    }
    CHECK(seam <= inner * 1.5 + 1e-6);
}

TEST_CASE("texture generator errors name the generator")
{
    std::string msg =
        message_of([] { generate_texture("marble", json::object(), "s.json: objects[1].material.baseColorTexture"); });
    CHECK(msg.find("marble") != std::string::npos);
    CHECK(msg.find("objects[1].material.baseColorTexture") != std::string::npos);
    CHECK_THROWS_AS(generate_texture("scales", {{"columns", 7}}, "w"), InputError);
    CHECK_THROWS_AS(generate_texture("checker", {{"squares", 8}, {"colour", {1, 0, 0}}}, "w"), InputError);
}

TEST_CASE("compute_tangents: w follows glTF (bitangent towards decreasing v)")
{
    MeshData mesh;
    // A quad in XY facing +Z; u along +X, v along -Y (image-like): non-mirrored, w = +1.
    mesh.vertices = {{{0, 0, 0}, {0, 0, 1}, {0, 1}, {}},
                     {{1, 0, 0}, {0, 0, 1}, {1, 1}, {}},
                     {{1, 1, 0}, {0, 0, 1}, {1, 0}, {}},
                     {{0, 1, 0}, {0, 0, 1}, {0, 0}, {}}};
    mesh.indices = {0, 1, 2, 0, 2, 3};
    compute_tangents(mesh);
    for (const Vertex& v : mesh.vertices) {
        CHECK(v.tangent.x == doctest::Approx(1.0f));
        CHECK(v.tangent.w == 1.0f);
    }
    CHECK(mesh.boundsMax == glm::vec3(1, 1, 0));
    // Mirror v: w flips.
    for (Vertex& v : mesh.vertices) v.uv.y = 1.0f - v.uv.y;
    compute_tangents(mesh);
    for (const Vertex& v : mesh.vertices) CHECK(v.tangent.w == -1.0f);
}
