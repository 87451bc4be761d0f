// Procedural meshes for the default scene (the textures: procedural_textures.cpp). Everything is
// deterministic: noise comes from an integer hash of lattice coordinates, never from rand().
//
// Meshes are built from parametric patches P(u, v), u and v in [0, 1], parametrized so that seen
// from outside u runs to the right and v runs down (the way an image lies on the surface). With
// that convention cross(dP/dv, dP/du) is the outward normal and every patch winds the same way.
#include "procedural.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/gtc/constants.hpp>

#include "procedural_common.h"

namespace medusa {
namespace {

using namespace procedural;
using json = nlohmann::json;

// ---------------------------------------------------------------------------------------------
// Mesh building.

using Surface = std::function<glm::dvec3(double u, double v)>;

struct Chart {
    glm::dvec2 origin{0.0};
    glm::dvec2 size{1.0};
};

// Outward normal of a patch by central differences; where the patch degenerates (a pole, a tip)
// the normal is taken a little way inside the parameter domain.
glm::dvec3 surface_normal(const Surface& f, double u, double v)
{
    const double h = 1e-5;
    for (double nudge : {0.0, 1e-3, 1e-2}) {
        double uu = u + (0.5 - u) * nudge * 2.0, vv = v + (0.5 - v) * nudge * 2.0;
        double u0 = std::max(uu - h, 0.0), u1 = std::min(uu + h, 1.0);
        double v0 = std::max(vv - h, 0.0), v1 = std::min(vv + h, 1.0);
        glm::dvec3 pu = (f(u1, vv) - f(u0, vv)) / (u1 - u0);
        glm::dvec3 pv = (f(uu, v1) - f(uu, v0)) / (v1 - v0);
        glm::dvec3 n = glm::cross(pv, pu);
        double scale = glm::dot(pu, pu) + glm::dot(pv, pv);
        if (glm::dot(n, n) > 1e-10 * scale * scale && scale > 0.0) return glm::normalize(n);
    }
    return {0.0, 1.0, 0.0};
}

// Appends an (nu x nv)-quad grid of the patch, its UVs mapped into `chart`.
void add_patch(MeshData& mesh, const Surface& f, int nu, int nv, const Chart& chart)
{
    const auto base = uint32_t(mesh.vertices.size());
    for (int j = 0; j <= nv; ++j) {
        for (int i = 0; i <= nu; ++i) {
            double u = double(i) / nu, v = double(j) / nv;
            Vertex vert;
            vert.position = glm::vec3(f(u, v));
            vert.normal = glm::vec3(surface_normal(f, u, v));
            vert.uv = glm::vec2(chart.origin + glm::dvec2(u, v) * chart.size);
            mesh.vertices.push_back(vert);
        }
    }
    auto index = [&](int i, int j) { return base + uint32_t(j * (nu + 1) + i); };
    auto add_triangle = [&](uint32_t a, uint32_t b, uint32_t c) {
        const glm::vec3& pa = mesh.vertices[a].position;
        glm::vec3 n = glm::cross(mesh.vertices[b].position - pa, mesh.vertices[c].position - pa);
        if (glm::dot(n, n) < 1e-24f) return;  // collapsed at a pole or tip
        mesh.indices.insert(mesh.indices.end(), {a, b, c});
    };
    for (int j = 0; j < nv; ++j) {
        for (int i = 0; i < nu; ++i) {
            uint32_t a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1), d = index(i, j + 1);
            add_triangle(a, c, b);  // normal along cross(dP/dv, dP/du): outward
            add_triangle(a, d, c);
        }
    }
}

// Unit direction on a sphere: u = azimuth (u = 0.5 faces +Z, increasing towards +X), v = polar
// angle from +Y.
glm::dvec3 sphere_direction(double u, double v)
{
    double phi = 2.0 * kPi * (u - 0.5), theta = kPi * v;
    return {std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi)};
}

glm::vec3 unit_or_zero(glm::vec3 v)
{
    float len = glm::length(v);
    return len > 0.0f && std::isfinite(len) ? v / len : glm::vec3(0.0f);
}

// Drops vertices no triangle uses (the extra copies at collapsed poles and tips).
void remove_unused_vertices(MeshData& mesh)
{
    std::vector<uint32_t> remap(mesh.vertices.size(), UINT32_MAX);
    std::vector<Vertex> kept;
    for (uint32_t& i : mesh.indices) {
        if (remap[i] == UINT32_MAX) {
            remap[i] = uint32_t(kept.size());
            kept.push_back(mesh.vertices[i]);
        }
        i = remap[i];
    }
    mesh.vertices = std::move(kept);
}

std::shared_ptr<MeshData> finish_mesh(std::shared_ptr<MeshData> mesh)
{
    remove_unused_vertices(*mesh);
    compute_tangents(*mesh);
    return mesh;
}

std::shared_ptr<MeshData> make_sphere(Params& p)
{
    double radius = p.number("radius", 1.0, 1e-6, 1e6);
    int segments = p.integer("segments", 64, 3, 4096);
    int rings = p.integer("rings", 32, 2, 4096);
    p.finish();
    auto mesh = std::make_shared<MeshData>();
    mesh->name = "sphere";
    add_patch(*mesh, [&](double u, double v) { return radius * sphere_direction(u, v); }, segments, rings, {});
    return finish_mesh(mesh);
}

// A plane facing +Y (uv = xz / size + 0.5) or +Z (uv = (x / w + 0.5, 0.5 - y / h)).
std::shared_ptr<MeshData> make_plane(Params& p, const char* name, glm::dvec2 defaultSize, double defaultRepeat)
{
    glm::dvec2 size = p.pair("size", defaultSize, 1e-6, 1e6);
    int subdivisions = p.integer("subdivisions", 1, 1, 4096);
    double repeat = defaultRepeat > 0.0 ? p.number("uvRepeat", defaultRepeat, 1e-3, 1e4) : 1.0;
    std::string facing = defaultRepeat > 0.0 ? "y" : p.choice("facing", "y", {"y", "z"});
    p.finish();
    auto mesh = std::make_shared<MeshData>();
    mesh->name = name;
    Surface f = [&](double u, double v) {
        if (facing == "z") return glm::dvec3((u - 0.5) * size.x, (0.5 - v) * size.y, 0.0);
        return glm::dvec3((u - 0.5) * size.x, 0.0, (v - 0.5) * size.y);
    };
    add_patch(*mesh, f, subdivisions, subdivisions, {{0.0, 0.0}, {repeat, repeat}});
    return finish_mesh(mesh);
}

// --- bust ------------------------------------------------------------------------------------

constexpr double kHeadCenterY = 0.335;

// Skull: an ellipsoid with a jaw, nose, brow, eye sockets, lips, chin, cheekbones and ears pushed
// in or out along the radial direction. The face looks towards +Z.
glm::dvec3 head_surface(double u, double v)
{
    glm::dvec3 d = sphere_direction(u, v);
    double x = d.x, y = d.y, z = d.z;
    double front = smoothstep(-0.1, 0.6, z);
    double rx = 0.082 * (1.0 - 0.16 * smoothstep(-0.1, -0.8, y));  // narrower jaw
    double ry = 0.118;
    double rz = 0.098 * (1.0 + 0.06 * smoothstep(0.3, -0.3, z));  // fuller back of the skull
    double bump = 0.0;
    bump += 0.010 * gauss(x, 0.07) * gauss(y + 0.08, 0.12);  // nose ridge
    bump += 0.020 * gauss(x, 0.09) * gauss(y + 0.22, 0.07);  // nose tip
    bump += 0.006 * (gauss(x - 0.1, 0.05) + gauss(x + 0.1, 0.05)) * gauss(y + 0.25, 0.05);
    bump += 0.008 * gauss(y - 0.13, 0.06) * gauss(x, 0.35);                               // brow
    bump -= 0.010 * (gauss(x - 0.3, 0.1) + gauss(x + 0.3, 0.1)) * gauss(y - 0.03, 0.07);  // eyes
    bump += 0.006 * gauss(x, 0.18) * gauss(y + 0.45, 0.05);                               // lips
    bump += 0.012 * gauss(x, 0.2) * gauss(y + 0.66, 0.1);                                 // chin
    bump += 0.005 * (gauss(x - 0.45, 0.15) + gauss(x + 0.45, 0.15)) * gauss(y + 0.05, 0.12);
    bump *= front;
    bump += 0.014 * gauss(y, 0.12) * gauss(z + 0.05, 0.1) * smoothstep(0.8, 0.98, std::abs(x));  // ears
    glm::dvec3 p = glm::dvec3(rx * x, ry * y, rz * z) + d * bump;
    return p + glm::dvec3(0.0, kHeadCenterY, 0.01);
}

// Neck and shoulders: a surface of revolution with an elliptic section, from y = 0.30 (inside the
// head) down to the base at y = 0. u goes around, v goes down.
glm::dvec3 shoulders_surface(double u, double v)
{
    double phi = 2.0 * kPi * (u - 0.5);
    double y = 0.30 * (1.0 - v);
    double s = smoothstep(0.07, 0.19, y);
    double a = 0.19 + (0.052 - 0.19) * s;
    double b = 0.105 + (0.05 - 0.105) * s;
    return {a * std::sin(phi), y, b * std::cos(phi) - 0.012};
}

std::shared_ptr<MeshData> make_bust(Params& p)
{
    int segments = p.integer("segments", 128, 8, 2048);
    int rings = p.integer("rings", 96, 6, 2048);
    p.finish();
    auto mesh = std::make_shared<MeshData>();
    mesh->name = "bust";
    // Two UV charts with a gap between them: the head above, neck and shoulders below.
    add_patch(*mesh, head_surface, segments, rings, {{0.01, 0.01}, {0.98, 0.66}});
    add_patch(*mesh, shoulders_surface, segments, std::max(2, rings / 3), {{0.01, 0.70}, {0.98, 0.29}});
    return finish_mesh(mesh);
}

// --- snake -----------------------------------------------------------------------------------

struct SnakePath {
    std::string shape;
    double length, radius, waves, amplitude, coilRadius, rise;

    // Centreline at parameter s in [0, 1] (not arclength), before scaling.
    glm::dvec3 raw(double s) const
    {
        double y = radius + rise * (1.0 - s) * (1.0 - s);  // the head (s = 0) raised, the tail on the floor
        double wave = amplitude * std::sin(2.0 * kPi * waves * s);
        if (shape == "helix") {
            double r = coilRadius + wave;
            double angle = s * length / coilRadius;
            return {r * std::sin(angle), y, r * std::cos(angle)};
        }
        return {(s - 0.5) * length, y, wave};
    }
};

// Maps arclength fraction to path parameter so that u is proportional to distance along the body.
class ArclengthTable {
public:
    explicit ArclengthTable(const std::function<glm::dvec3(double)>& c, int n = 4096) : s_(n + 1), len_(n + 1)
    {
        for (int i = 0; i <= n; ++i) {
            s_[size_t(i)] = double(i) / n;
            len_[size_t(i)] = i == 0 ? 0.0 : len_[size_t(i) - 1] + glm::length(c(s_[size_t(i)]) - c(s_[size_t(i) - 1]));
        }
    }
    double total() const { return len_.back(); }
    double param(double fraction) const
    {
        double target = fraction * total();
        auto it = std::lower_bound(len_.begin(), len_.end(), target);
        if (it == len_.begin()) return 0.0;
        if (it == len_.end()) return 1.0;
        size_t i = size_t(it - len_.begin());
        double t = (target - len_[i - 1]) / std::max(len_[i] - len_[i - 1], 1e-300);
        return s_[i - 1] + t * (s_[i] - s_[i - 1]);
    }

private:
    std::vector<double> s_, len_;
};

std::shared_ptr<MeshData> make_snake(Params& p)
{
    SnakePath path;
    path.shape = p.choice("path", "sine", {"sine", "helix"});
    path.length = p.number("length", 1.2, 1e-3, 1e3);
    path.radius = p.number("radius", 0.03, 1e-4, 10.0);
    path.waves = p.number("waves", 2.0, 0.0, 1000.0);
    path.amplitude = p.number("amplitude", path.shape == "helix" ? 0.02 : 0.08, 0.0, 100.0);
    path.coilRadius = p.number("coilRadius", 0.25, 1e-3, 100.0);
    path.rise = p.number("rise", 0.0, 0.0, 100.0);
    int segments = p.integer("segments", 256, 4, 16384);
    int sides = p.integer("sides", 24, 3, 1024);
    p.finish();

    auto centre = [&](double s) { return path.raw(s); };
    ArclengthTable table(centre);
    const double total = table.total(), R = path.radius;

    Surface f = [&](double u, double v) {
        double s = table.param(u);
        double ds = 1e-4;
        glm::dvec3 t = glm::normalize(centre(std::min(s + ds, 1.0)) - centre(std::max(s - ds, 0.0)));
        glm::dvec3 side = glm::normalize(glm::cross(t, glm::dvec3(0.0, 1.0, 0.0)));
        glm::dvec3 up = glm::cross(side, t);
        double x = u * total;  // distance from the head tip
        double headShape = gauss(x - 2.5 * R, 1.3 * R);
        double k = 1.0 + 0.22 * headShape;
        double cap = 1.6 * R;
        if (x < cap) k *= std::sqrt(std::max(0.0, 1.0 - (1.0 - x / cap) * (1.0 - x / cap)));
        k *= std::pow(1.0 - smoothstep(0.45, 1.0, u), 0.8);      // tapered tail, a point at u = 1
        double flat = 1.0 - 0.25 * gauss(x - 2.5 * R, 2.0 * R);  // flatter head
        double alpha = 2.0 * kPi * v + kPi;                      // the seam runs along the belly
        return centre(s) + R * k * (std::cos(alpha) * flat * up + std::sin(alpha) * side);
    };
    auto mesh = std::make_shared<MeshData>();
    mesh->name = "snake";
    add_patch(*mesh, f, segments, sides, {});
    return finish_mesh(mesh);
}

// --- crystal ---------------------------------------------------------------------------------

// A prism with a pyramid on each end, flat shaded: every face has its own vertices.
std::shared_ptr<MeshData> make_crystal(Params& p)
{
    double radius = p.number("radius", 0.15, 1e-5, 1e4);
    int facets = p.integer("facets", 8, 3, 256);
    double height = p.number("height", 4.0 * radius, 1e-5, 1e5);
    p.finish();

    const double prismHalf = 0.2 * height, tipY = 0.5 * height;
    auto ring = [&](int k, double y) {
        double a = 2.0 * kPi * double(k % facets) / facets;
        return glm::vec3(float(radius * std::sin(a)), float(y), float(radius * std::cos(a)));
    };
    auto mesh = std::make_shared<MeshData>();
    mesh->name = "crystal";
    // One flat face; the polygon's vertices in order, with their UVs; wound outwards.
    auto add_face = [&](std::vector<glm::vec3> pos, std::vector<glm::vec2> uv) {
        glm::vec3 n = glm::normalize(glm::cross(pos[1] - pos[0], pos[2] - pos[0]));
        glm::vec3 c(0.0f);
        for (const auto& q : pos) c += q / float(pos.size());
        if (glm::dot(n, c) < 0.0f) {
            std::reverse(pos.begin(), pos.end());
            std::reverse(uv.begin(), uv.end());
            n = -n;
        }
        auto base = uint32_t(mesh->vertices.size());
        for (size_t i = 0; i < pos.size(); ++i) mesh->vertices.push_back({pos[i], n, uv[i], {}});
        for (uint32_t i = 1; i + 1 < pos.size(); ++i)
            mesh->indices.insert(mesh->indices.end(), {base, base + i, base + i + 1});
    };
    const glm::vec3 top(0.0f, float(tipY), 0.0f), bottom(0.0f, float(-tipY), 0.0f);
    for (int k = 0; k < facets; ++k) {
        float u0 = 0.01f + 0.98f * float(k) / float(facets), u1 = 0.01f + 0.98f * float(k + 1) / float(facets);
        float um = 0.5f * (u0 + u1);
        add_face({ring(k, prismHalf), ring(k + 1, prismHalf), ring(k + 1, -prismHalf), ring(k, -prismHalf)},
                 {{u0, 0.34f}, {u1, 0.34f}, {u1, 0.66f}, {u0, 0.66f}});
        add_face({top, ring(k + 1, prismHalf), ring(k, prismHalf)}, {{um, 0.02f}, {u1, 0.32f}, {u0, 0.32f}});
        add_face({bottom, ring(k, -prismHalf), ring(k + 1, -prismHalf)}, {{um, 0.98f}, {u0, 0.68f}, {u1, 0.68f}});
    }
    return finish_mesh(mesh);
}

}  // namespace

std::shared_ptr<MeshData> generate_mesh(const std::string& generator, const json& params, const std::string& where)
{
    Params p(params, where);
    if (generator == "sphere") return make_sphere(p);
    if (generator == "plane") return make_plane(p, "plane", {1.0, 1.0}, 0.0);
    if (generator == "floor") return make_plane(p, "floor", {20.0, 20.0}, 10.0);
    if (generator == "bust") return make_bust(p);
    if (generator == "snake") return make_snake(p);
    if (generator == "crystal") return make_crystal(p);
    throw InputError(where + ": unknown mesh generator '" + shortened(generator) +
                     "' (expected bust, snake, crystal, floor, sphere, plane)");
}

void compute_bounds(MeshData& mesh)
{
    if (mesh.vertices.empty()) {
        mesh.boundsMin = mesh.boundsMax = glm::vec3(0.0f);
        return;
    }
    mesh.boundsMin = mesh.boundsMax = mesh.vertices[0].position;
    for (const auto& v : mesh.vertices) {
        mesh.boundsMin = glm::min(mesh.boundsMin, v.position);
        mesh.boundsMax = glm::max(mesh.boundsMax, v.position);
    }
}

// Tangent = dP/du per vertex, accumulated over its triangles (area weighted), made orthogonal to
// the normal. w follows glTF: bitangent = cross(normal, tangent) * w points the way the normal
// map's +Y (up in the image) points on the surface, i.e. towards decreasing v.
void compute_tangents(MeshData& mesh)
{
    std::vector<glm::vec3> dpdu(mesh.vertices.size(), glm::vec3(0.0f));
    std::vector<glm::vec3> dpdv(mesh.vertices.size(), glm::vec3(0.0f));
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
        if (i0 >= mesh.vertices.size() || i1 >= mesh.vertices.size() || i2 >= mesh.vertices.size()) continue;
        const Vertex &a = mesh.vertices[i0], &b = mesh.vertices[i1], &c = mesh.vertices[i2];
        glm::vec3 e1 = b.position - a.position, e2 = c.position - a.position;
        glm::vec2 d1 = b.uv - a.uv, d2 = c.uv - a.uv;
        float det = d1.x * d2.y - d2.x * d1.y;
        if (std::abs(det) < 1e-20f) continue;
        // Directions of dP/du and dP/dv, weighted by the triangle's area (not by its UV size).
        float area = glm::length(glm::cross(e1, e2));
        glm::vec3 su = unit_or_zero((e1 * d2.y - e2 * d1.y) / det) * area;
        glm::vec3 sv = unit_or_zero((e2 * d1.x - e1 * d2.x) / det) * area;
        for (uint32_t i : {i0, i1, i2}) {
            dpdu[i] += su;
            dpdv[i] += sv;
        }
    }
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        Vertex& v = mesh.vertices[i];
        glm::vec3 n = v.normal;
        glm::vec3 t = dpdu[i] - n * glm::dot(n, dpdu[i]);
        if (glm::dot(t, t) < 1e-20f) {
            // No usable UV gradient: any unit vector perpendicular to the normal.
            glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
            t = glm::cross(axis, n);
        }
        t = glm::normalize(t);
        float w = glm::dot(glm::cross(n, t), dpdv[i]) > 0.0f ? -1.0f : 1.0f;
        v.tangent = glm::vec4(t, w);
    }
    compute_bounds(mesh);
}

}  // namespace medusa
