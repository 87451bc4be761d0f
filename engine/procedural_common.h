// What the procedural generators share (procedural.cpp: meshes, procedural_textures.cpp:
// textures): strict parameter reading, and the small maths and hashed-lattice noise they are
// built from. Internal to engine/.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "params.h"

namespace medusa::procedural {

using json = nlohmann::json;
constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------------------------------------
// Parameter reading: every key must be known, every value the right type and in range.

class Params {
public:
    Params(const json& params, std::string where) : params_(params), where_(std::move(where))
    {
        if (!params_.is_null() && !params_.is_object()) {
            throw InputError(where_ + ".params: expected an object");
        }
    }

    double number(const char* key, double fallback, double lo, double hi)
    {
        const json* v = find(key);
        if (!v) return fallback;
        return in_range(key, *v, lo, hi, "a number");
    }

    int integer(const char* key, int fallback, int lo, int hi)
    {
        const json* v = find(key);
        if (!v) return fallback;
        if (!v->is_number_integer())
            fail(key, "expected a whole number in " + describe(lo, hi) + ", got " + abbreviated(*v));
        return int(in_range(key, *v, lo, hi, "a whole number"));
    }

    // A number (both components) or a two-element array.
    glm::dvec2 pair(const char* key, glm::dvec2 fallback, double lo, double hi)
    {
        const json* v = find(key);
        if (!v) return fallback;
        if (v->is_number()) {
            double x = in_range(key, *v, lo, hi, "a number");
            return {x, x};
        }
        return glm::dvec2(vec<2>(key, *v, lo, hi));
    }

    glm::dvec3 vec3(const char* key, glm::dvec3 fallback, double lo, double hi)
    {
        const json* v = find(key);
        if (!v) return fallback;
        return vec<3>(key, *v, lo, hi);
    }

    std::string choice(const char* key, const std::string& fallback, const std::vector<std::string>& allowed)
    {
        const json* v = find(key);
        if (!v) return fallback;
        if (!v->is_string()) fail(key, "expected a string, got " + abbreviated(*v));
        std::string s = v->get<std::string>();
        if (std::find(allowed.begin(), allowed.end(), s) == allowed.end()) {
            std::string list;
            for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
            fail(key, "unknown value '" + shortened(s) + "' (expected " + list + ")");
        }
        return s;
    }

    // Call after reading every parameter: rejects keys nobody asked for.
    void finish() const
    {
        if (!params_.is_object()) return;
        for (const auto& [key, value] : params_.items()) {
            if (!used_.count(key)) {
                std::string list;
                for (const auto& u : asked_) list += (list.empty() ? "" : ", ") + u;
                fail(shortened(key).c_str(), "unknown parameter (expected " + (list.empty() ? "none" : list) + ")");
            }
        }
    }

    [[noreturn]] void fail(const char* key, const std::string& why) const
    {
        throw InputError(where_ + ".params." + key + ": " + why);
    }

private:
    const json* find(const char* key)
    {
        asked_.push_back(key);
        used_.insert(key);
        if (!params_.is_object()) return nullptr;
        auto it = params_.find(key);
        return it == params_.end() ? nullptr : &*it;
    }

    static std::string describe(double lo, double hi) { return Range{lo, hi}.describe(); }

    // The number `v` (an integer as written, never through int64), finite and in [lo, hi].
    double in_range(const char* key, const json& v, double lo, double hi, const std::string& what) const
    {
        if (!v.is_number() || !Range{lo, hi}.contains(v.get<double>()))
            fail(key, "expected " + what + " in " + describe(lo, hi) + ", got " + abbreviated(v));
        return v.get<double>();
    }

    template <int N>
    glm::vec<N, double> vec(const char* key, const json& v, double lo, double hi) const
    {
        const std::string what = "an array of " + std::to_string(N) + " numbers";
        if (!v.is_array() || v.size() != N) fail(key, "expected " + what + ", got " + abbreviated(v));
        glm::vec<N, double> r;
        for (int i = 0; i < N; ++i) r[i] = in_range(key, v[size_t(i)], lo, hi, what);
        return r;
    }

    const json& params_;
    std::string where_;
    std::set<std::string> used_;
    std::vector<std::string> asked_;
};

// ---------------------------------------------------------------------------------------------
// Small maths helpers.

inline double smoothstep(double e0, double e1, double x)
{
    double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

inline double gauss(double x, double sigma)
{
    return std::exp(-x * x / (2.0 * sigma * sigma));
}

inline uint32_t hash3(uint32_t x, uint32_t y, uint32_t seed)
{
    uint32_t h = x * 0x8da6b343u ^ y * 0xd8163841u ^ seed * 0xcb1ab31fu;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return h;
}

inline double hash01(int x, int y, uint32_t seed)
{
    return hash3(uint32_t(x), uint32_t(y), seed) / 4294967295.0;
}

inline int wrap(int i, int period)
{
    return ((i % period) + period) % period;
}

// Value noise on a lattice with `period` cells per unit, tileable over [0, 1]^2.
inline double value_noise(double u, double v, int period, uint32_t seed)
{
    double x = u * period, y = v * period;
    int ix = int(std::floor(x)), iy = int(std::floor(y));
    double fx = x - ix, fy = y - iy;
    fx = fx * fx * (3.0 - 2.0 * fx);
    fy = fy * fy * (3.0 - 2.0 * fy);
    auto at = [&](int dx, int dy) { return hash01(wrap(ix + dx, period), wrap(iy + dy, period), seed); };
    double a = at(0, 0) + (at(1, 0) - at(0, 0)) * fx;
    double b = at(0, 1) + (at(1, 1) - at(0, 1)) * fx;
    return a + (b - a) * fy;
}

// Fractal sum of value noise, result in [0, 1].
inline double fbm(double u, double v, int period, int octaves, uint32_t seed)
{
    double sum = 0.0, amp = 0.5, norm = 0.0;
    for (int o = 0; o < octaves; ++o) {
        sum += amp * value_noise(u, v, period << o, seed + uint32_t(o) * 101u);
        norm += amp;
        amp *= 0.5;
    }
    return sum / norm;
}

}  // namespace medusa::procedural
