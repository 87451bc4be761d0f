// Procedural textures for the default scene: skin albedo, pores, a scar, boa scales, a checker.
// Deterministic: noise comes from an integer hash of lattice coordinates (procedural_common.h).
#include "procedural.h"

#include <functional>
#include <memory>

#include "parallel.h"
#include "procedural_common.h"

namespace medusa {
namespace {

using namespace procedural;

// ---------------------------------------------------------------------------------------------
// Textures.

std::shared_ptr<ImageData> new_image(const std::string& name, Params& p, int channels)
{
    glm::dvec2 size = p.pair("size", {512.0, 512.0}, 1.0, 8192.0);
    auto image = std::make_shared<ImageData>();
    image->name = name;
    image->width = int(size.x);
    image->height = int(size.y);
    image->channels = channels;
    image->pixels.assign(size_t(image->width) * size_t(image->height) * size_t(channels), 0.0f);
    return image;
}

// Calls fn(u, v, out) for each pixel centre; out points at the pixel's channels.
// Every pixel from `fn` (clamped to [0, 1]), rows shared among the cores: `fn` only reads what it
// captures, and each pixel depends on its own (u, v) alone, so the result is the same on any count.
void fill(ImageData& image, const std::function<void(double, double, float*)>& fn)
{
    parallel_rows(
        image.height,
        [&](int y) {
            for (int x = 0; x < image.width; ++x) {
                float* out = &image.pixels[(size_t(y) * size_t(image.width) + size_t(x)) * size_t(image.channels)];
                fn((x + 0.5) / image.width, (y + 0.5) / image.height, out);
                for (int c = 0; c < image.channels; ++c) out[c] = std::clamp(out[c], 0.0f, 1.0f);
            }
        },
        1);
}

std::shared_ptr<ImageData> make_skin_albedo(Params& p)
{
    auto image = new_image("skin-albedo", p, 3);
    glm::dvec3 colour = p.vec3("color", {0.55, 0.36, 0.28}, 0.0, 1.0);
    double mottling = p.number("mottling", 0.15, 0.0, 1.0);
    auto seed = uint32_t(p.integer("seed", 1, 0, 1 << 30));
    p.finish();
    fill(*image, [&](double u, double v, float* out) {
        double broad = fbm(u, v, 6, 5, seed) - 0.5;
        double blotch = fbm(u, v, 24, 3, seed + 7u) - 0.5;
        glm::dvec3 c = colour * (1.0 + 1.2 * mottling * broad);
        c.r *= 1.0 + 0.6 * mottling * blotch;  // redder and paler patches
        c.g *= 1.0 - 0.3 * mottling * blotch;
        for (int i = 0; i < 3; ++i) out[i] = float(c[i]);
    });
    return image;
}

// Squared distance (in cell units) to the nearest jittered feature point of a tileable grid.
double worley(double u, double v, int cells, uint32_t seed)
{
    double x = u * cells, y = v * cells;
    int ix = int(std::floor(x)), iy = int(std::floor(y));
    double best = 1e30;
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            int cx = ix + dx, cy = iy + dy;
            double jx = hash01(wrap(cx, cells), wrap(cy, cells), seed);
            double jy = hash01(wrap(cx, cells), wrap(cy, cells), seed + 1u);
            double ddx = cx + 0.15 + 0.7 * jx - x, ddy = cy + 0.15 + 0.7 * jy - y;
            best = std::min(best, ddx * ddx + ddy * ddy);
        }
    }
    return best;
}

std::shared_ptr<ImageData> make_pores(Params& p)
{
    auto image = new_image("pores", p, 1);
    int density = p.integer("density", 128, 1, 4096);
    double depth = p.number("depth", 0.35, 0.0, 1.0);
    auto seed = uint32_t(p.integer("seed", 3, 0, 1 << 30));
    p.finish();
    fill(*image, [&](double u, double v, float* out) {
        double pit = std::exp(-worley(u, v, density, seed) / (2.0 * 0.18 * 0.18));
        double grain = fbm(u, v, density / 2 > 0 ? density / 2 : 1, 2, seed + 11u) - 0.5;
        out[0] = float(0.6 + 0.25 * grain - depth * pit);
    });
    return image;
}

std::shared_ptr<ImageData> make_scar(Params& p)
{
    auto image = new_image("scar", p, 1);
    glm::dvec2 from = p.pair("from", {0.555, 0.30}, 0.0, 1.0);
    glm::dvec2 to = p.pair("to", {0.585, 0.42}, 0.0, 1.0);
    double width = p.number("width", 0.006, 1e-5, 1.0);
    double bend = p.number("bend", 0.08, -1.0, 1.0);
    p.finish();
    // The ridge follows a gently bent curve; its height fades towards both ends.
    const glm::dvec2 dir = to - from, perp(-dir.y, dir.x);
    std::vector<glm::dvec2> curve;
    for (int i = 0; i <= 64; ++i) {
        double t = i / 64.0;
        curve.push_back(from + dir * t + perp * (bend * std::sin(kPi * t)));
    }
    fill(*image, [&](double u, double v, float* out) {
        double best = 1e30, bestT = 0.0;
        for (size_t i = 0; i + 1 < curve.size(); ++i) {
            glm::dvec2 a = curve[i], ab = curve[i + 1] - a;
            double t = std::clamp(glm::dot(glm::dvec2(u, v) - a, ab) / std::max(glm::dot(ab, ab), 1e-30), 0.0, 1.0);
            double d = glm::length(glm::dvec2(u, v) - (a + ab * t));
            if (d < best) best = d, bestT = (double(i) + t) / double(curve.size() - 1);
        }
        out[0] = float(std::sqrt(std::sin(kPi * bestT)) * gauss(best, width));
    });
    return image;
}

// Overlapping scales in offset columns (u runs along the body): each scale is a dome that rises
// towards its free edge at +u. Tileable because the column count is even.
std::shared_ptr<ImageData> make_scales(Params& p)
{
    auto image = new_image("scales", p, 1);
    int columns = p.integer("columns", 16, 2, 4096);
    int rows = p.integer("rows", 8, 1, 4096);
    p.finish();
    if (columns % 2 != 0) p.fail("columns", "must be even so that the pattern tiles");
    fill(*image, [&](double u, double v, float* out) {
        double x = u * columns, y = v * rows;
        double best = 1e30, along = 0.0;
        for (int i = int(std::floor(x)) - 1; i <= int(std::floor(x)) + 1; ++i) {
            double shift = (wrap(i, 2) == 1) ? 0.5 : 0.0;
            for (int j = int(std::floor(y - shift)) - 1; j <= int(std::floor(y - shift)) + 1; ++j) {
                double dx = x - (i + 0.5), dy = y - (j + 0.5 + shift);
                double d = dx * dx + dy * dy;
                if (d < best) best = d, along = dx;
            }
        }
        double dome = std::max(0.0, 1.0 - best / 0.5);
        out[0] = float(std::sqrt(dome) * (0.55 + 0.45 * std::clamp(along + 0.5, 0.0, 1.0)));
    });
    return image;
}

std::shared_ptr<ImageData> make_checker(Params& p)
{
    auto image = new_image("checker", p, 3);
    int squares = p.integer("squares", 8, 1, 4096);
    glm::dvec3 a = p.vec3("colorA", {0.8, 0.8, 0.8}, 0.0, 1.0);
    glm::dvec3 b = p.vec3("colorB", {0.2, 0.2, 0.2}, 0.0, 1.0);
    p.finish();
    fill(*image, [&](double u, double v, float* out) {
        bool odd = (int(std::floor(u * squares)) + int(std::floor(v * squares))) % 2 != 0;
        for (int i = 0; i < 3; ++i) out[i] = float(odd ? b[i] : a[i]);
    });
    return image;
}

}  // namespace

std::string procedural_texture_build()
{
    return __DATE__ " " __TIME__;
}

std::shared_ptr<ImageData> generate_texture(const std::string& generator, const json& params, const std::string& where)
{
    Params p(params, where);
    if (generator == "skin-albedo") return make_skin_albedo(p);
    if (generator == "pores") return make_pores(p);
    if (generator == "scar") return make_scar(p);
    if (generator == "scales") return make_scales(p);
    if (generator == "checker") return make_checker(p);
    throw InputError(where + ": unknown texture generator '" + shortened(generator) +
                     "' (expected skin-albedo, pores, scar, scales, checker)");
}

}  // namespace medusa
