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

template <typename T>
std::vector<T> gathered(const std::vector<T>& values, const std::vector<uint32_t>& from)
{
    if (values.empty()) return {};
    std::vector<T> out;
    out.reserve(from.size());
    for (uint32_t i : from) out.push_back(values[i]);
    return out;
}

// Drops vertices no triangle uses (the extra copies at collapsed poles and tips), and their
// morph-target offsets with them.
void remove_unused_vertices(MeshData& mesh)
{
    std::vector<uint32_t> remap(mesh.vertices.size(), UINT32_MAX);
    std::vector<uint32_t> kept;  // old index of each kept vertex, in the new order
    for (uint32_t& i : mesh.indices) {
        if (remap[i] == UINT32_MAX) {
            remap[i] = uint32_t(kept.size());
            kept.push_back(i);
        }
        i = remap[i];
    }
    mesh.vertices = gathered(mesh.vertices, kept);
    for (MorphTarget& target : mesh.targets) {
        target.positions = gathered(target.positions, kept);
        target.normals = gathered(target.normals, kept);
    }
}

// The offsets that take `rest`'s vertices to `shape`'s: both built by the same add_patch calls,
// so that vertex i of one is vertex i of the other.
MorphTarget morph_target(const char* name, const MeshData& rest, const MeshData& shape)
{
    MorphTarget target{name, {}, {}};
    for (size_t i = 0; i < rest.vertices.size(); ++i) {
        target.positions.push_back(shape.vertices[i].position - rest.vertices[i].position);
        target.normals.push_back(shape.vertices[i].normal - rest.vertices[i].normal);
    }
    return target;
}

// Each target's tangent offsets: the tangents of the mesh at the target's full weight, generated
// like the rest mesh's, minus those. The snake's diffraction follows its tangent closely, so the
// moving wave must turn the tangents with the body.
void add_target_tangents(MeshData& mesh)
{
    for (MorphTarget& target : mesh.targets) {
        MeshData shape;
        shape.vertices = mesh.vertices;
        shape.indices = mesh.indices;
        for (size_t i = 0; i < shape.vertices.size(); ++i) {
            shape.vertices[i].position += target.positions[i];
            shape.vertices[i].normal = glm::normalize(shape.vertices[i].normal + target.normals[i]);
        }
        compute_tangents(shape);
        target.tangents.resize(mesh.vertices.size());
        for (size_t i = 0; i < shape.vertices.size(); ++i)
            target.tangents[i] = glm::vec3(shape.vertices[i].tangent) - glm::vec3(mesh.vertices[i].tangent);
    }
}

std::shared_ptr<MeshData> finish_mesh(std::shared_ptr<MeshData> mesh)
{
    remove_unused_vertices(*mesh);
    compute_tangents(*mesh);
    add_target_tangents(*mesh);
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

// The bust's blend shapes. Each moves the head surface by an offset that is exactly zero outside
// its region (smoothstep and bump weights, not Gaussians), so the crown and the back of the head
// never move; the shoulders do not move either.

// 1 at t = 0, falling smoothly to exactly 0 at |t| >= radius.
double bump(double t, double radius)
{
    return 1.0 - smoothstep(0.0, radius, std::abs(t));
}

// jawOpen: the lower face turns down about a hinge in front of the ears, by up to kJawAngle; the
// weight blends from the upper lip (0) to the lower lip (1), the line rising towards the hinge on
// the sides of the face so that the cheeks stretch rather than tear.
constexpr double kJawAngle = 0.12;  // radians: about 12 mm at the lower lip, 13 mm at the chin
const glm::dvec3 kJawHinge(0.0, kHeadCenterY - 0.010, 0.018);

double jaw_weight(const glm::dvec3& d)
{
    const double side = smoothstep(0.3, 0.9, std::abs(d.x));
    const double line = -0.45 + 0.30 * side, width = 0.03 + 0.12 * side;
    return smoothstep(line + width, line - width, d.y) * smoothstep(-0.35, 0.2, d.z);
}

glm::dvec3 jaw_open_surface(double u, double v)
{
    const glm::dvec3 p = head_surface(u, v);
    const double w = jaw_weight(sphere_direction(u, v));
    if (w == 0.0) return p;
    const double a = kJawAngle * w;  // turning the front (+Z) down (-Y) about the X axis
    const glm::dvec3 r = p - kJawHinge;
    return kJawHinge + glm::dvec3(r.x, r.y * std::cos(a) - r.z * std::sin(a), r.z * std::cos(a) + r.y * std::sin(a));
}

// smile: the mouth corners go up, back and a little apart (about 4.5 mm), the cheeks above them
// bulge outwards by up to 2.5 mm.
glm::dvec3 smile_surface(double u, double v)
{
    const glm::dvec3 d = sphere_direction(u, v);
    const double front = smoothstep(-0.1, 0.6, d.z), ax = std::abs(d.x);
    const double corner = bump(ax - 0.28, 0.16) * bump(d.y + 0.45, 0.12) * front;
    const double cheek = bump(ax - 0.42, 0.2) * bump(d.y + 0.28, 0.16) * front;
    const glm::dvec3 offset = corner * glm::dvec3(std::copysign(0.0015, d.x), 0.0035, -0.0025) + cheek * 0.0025 * d;
    return head_surface(u, v) + offset;
}

// browRaise: the skin of the brow slides up over the skull by about 5 mm (the brow ridge's bulge
// with it), less towards the top of the forehead and the eyelids.
glm::dvec3 brow_raise_surface(double u, double v)
{
    const glm::dvec3 d = sphere_direction(u, v);
    const double w = smoothstep(-0.12, 0.1, d.y) * (1.0 - smoothstep(0.15, 0.75, d.y)) *
                     (1.0 - smoothstep(0.45, 0.8, std::abs(d.x))) * smoothstep(0.2, 0.6, d.z);
    return head_surface(u, v - 0.014 * w);  // v runs down from the crown
}

const Chart kHeadChart{{0.01, 0.01}, {0.98, 0.66}};
const Chart kShouldersChart{{0.01, 0.70}, {0.98, 0.29}};

// Two UV charts with a gap between them: the head above, neck and shoulders below.
void add_bust_patches(MeshData& mesh, const Surface& head, int segments, int rings)
{
    add_patch(mesh, head, segments, rings, kHeadChart);
    add_patch(mesh, shoulders_surface, segments, std::max(2, rings / 3), kShouldersChart);
}

std::shared_ptr<MeshData> make_bust(Params& p)
{
    int segments = p.integer("segments", 128, 8, 2048);
    int rings = p.integer("rings", 96, 6, 2048);
    p.finish();
    auto mesh = std::make_shared<MeshData>();
    mesh->name = "bust";
    add_bust_patches(*mesh, head_surface, segments, rings);
    const std::pair<const char*, Surface> shapes[] = {
        {"jawOpen", jaw_open_surface}, {"smile", smile_surface}, {"browRaise", brow_raise_surface}};
    for (const auto& [name, head] : shapes) {
        MeshData shape;
        add_bust_patches(shape, head, segments, rings);
        mesh->targets.push_back(morph_target(name, *mesh, shape));
    }
    mesh->defaultWeights.assign(mesh->targets.size(), 0.0f);
    return finish_mesh(mesh);
}

// --- snake -----------------------------------------------------------------------------------

struct SnakePath {
    std::string shape;
    double length, radius, waves, amplitude, coilRadius, rise;
    bool quarter = false;  // the wave a quarter period on: cos in place of sin

    // Centreline at parameter s in [0, 1] (not arclength), before scaling.
    glm::dvec3 raw(double s) const
    {
        double y = radius + rise * (1.0 - s) * (1.0 - s);  // the head (s = 0) raised, the tail on the floor
        const double phase = 2.0 * kPi * waves * s;
        double wave = amplitude * (quarter ? std::cos(phase) : std::sin(phase));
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

// The body around `path`'s centreline. u maps to the path parameter through `table`, the rest
// path's arclength, so that bodies with other waves built with the same table have corresponding
// vertices; head shape and taper follow u alone.
Surface snake_body(const SnakePath& path, const ArclengthTable& table)
{
    return [&path, &table](double u, double v) {
        auto centre = [&](double s) { return path.raw(s); };
        const double R = path.radius;
        double s = table.param(u);
        double ds = 1e-4;
        glm::dvec3 t = glm::normalize(centre(std::min(s + ds, 1.0)) - centre(std::max(s - ds, 0.0)));
        glm::dvec3 side = glm::normalize(glm::cross(t, glm::dvec3(0.0, 1.0, 0.0)));
        glm::dvec3 up = glm::cross(side, t);
        double x = u * table.total();  // distance from the head tip
        double headShape = gauss(x - 2.5 * R, 1.3 * R);
        double k = 1.0 + 0.22 * headShape;
        double cap = 1.6 * R;
        if (x < cap) k *= std::sqrt(std::max(0.0, 1.0 - (1.0 - x / cap) * (1.0 - x / cap)));
        k *= std::pow(1.0 - smoothstep(0.45, 1.0, u), 0.8);      // tapered tail, a point at u = 1
        double flat = 1.0 - 0.25 * gauss(x - 2.5 * R, 2.0 * R);  // flatter head
        double alpha = 2.0 * kPi * v + kPi;                      // the seam runs along the belly
        return centre(s) + R * k * (std::cos(alpha) * flat * up + std::sin(alpha) * side);
    };
}

// The slither: `mesh` (the body with its wave at phase 0) becomes the body without a wave, and
// targets 0 and 1 take it to the wave at phase 0 and a quarter period on. Weights cos(w t) and
// -sin(w t) then give the wave sin(k s) cos(w t) - cos(k s) sin(w t) = sin(k s - w t), k = 2 pi
// waves: with w > 0 its crests move towards larger s, from the head (s = 0) to the tail, as a
// slithering snake's do. The blend is exact for the centreline; the body's cross-sections, which
// turn with it, are blended linearly between the two shapes.
void add_travelling_wave(MeshData& mesh, const SnakePath& path, const ArclengthTable& table, int segments, int sides,
                         double slither)
{
    SnakePath straight = path, quarter = path;
    straight.amplitude = 0.0;
    quarter.quarter = true;
    MeshData base, shifted;
    add_patch(base, snake_body(straight, table), segments, sides, {});
    add_patch(shifted, snake_body(quarter, table), segments, sides, {});
    mesh.targets = {morph_target("wavePhase0", base, mesh), morph_target("waveQuarter", base, shifted)};
    mesh.vertices = std::move(base.vertices);  // the indices stay the wavy body's
    mesh.defaultWeights = {1.0f, 0.0f};
    mesh.waveAngularSpeed = float(2.0 * kPi * path.waves / path.length * slither);
}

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
    double slither = p.number("slither", 0.0, 0.0, 100.0);  // metres per second
    int segments = p.integer("segments", 256, 4, 16384);
    int sides = p.integer("sides", 24, 3, 1024);
    p.finish();

    ArclengthTable table([&](double s) { return path.raw(s); });
    auto mesh = std::make_shared<MeshData>();
    mesh->name = "snake";
    add_patch(*mesh, snake_body(path, table), segments, sides, {});
    if (slither > 0.0 && path.amplitude > 0.0 && path.waves > 0.0)
        add_travelling_wave(*mesh, path, table, segments, sides, slither);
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
