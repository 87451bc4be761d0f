// The sequence's clock: which shot plays at t, and the camera its keys give there.
#include "timeline.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace medusa {
namespace {

double sign(double x)
{
    return double((x > 0.0) - (x < 0.0));
}

// Steffen's slope at interior key i: the smallest of the two secant slopes and half the slope of
// the parabola through keys i-1, i, i+1, zero where the data turn. Keeping it within twice either
// secant is what keeps the cubic on each interval between its two keys.
double steffen_slope(const std::vector<double>& x, const std::vector<float>& y, size_t i)
{
    const double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
    const double s0 = (double(y[i]) - y[i - 1]) / h0, s1 = (double(y[i + 1]) - y[i]) / h1;
    const double parabola = (s0 * h1 + s1 * h0) / (h0 + h1);
    return (sign(s0) + sign(s1)) * std::min({std::abs(s0), std::abs(s1), 0.5 * std::abs(parabola)});
}

// Zero at the first and last key: the value holds outside the keys, so the curve joins those
// holds with a continuous first derivative (a camera move eases in and out).
double slope_at(const std::vector<double>& x, const std::vector<float>& y, size_t i)
{
    return i == 0 || i + 1 == x.size() ? 0.0 : steffen_slope(x, y, i);
}

}  // namespace

size_t shot_at(const Sequence& sequence, double t)
{
    assert(!sequence.empty());
    const auto& shots = sequence.shots;
    const auto later = std::upper_bound(shots.begin(), shots.end(), t,
                                        [](double time, const SequenceShot& shot) { return time < shot.start; });
    return later == shots.begin() ? 0 : size_t(later - shots.begin()) - 1;
}

float monotone_cubic(const std::vector<double>& times, const std::vector<float>& values, double t)
{
    assert(!times.empty() && times.size() == values.size());
    if (!(t > times.front())) return values.front();
    if (t >= times.back()) return values.back();
    const size_t i = size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
    const double h = times[i + 1] - times[i], u = (t - times[i]) / h;
    const double d0 = slope_at(times, values, i) * h, d1 = slope_at(times, values, i + 1) * h;
    const double u2 = u * u, u3 = u2 * u;
    return float((2 * u3 - 3 * u2 + 1) * values[i] + (u3 - 2 * u2 + u) * d0 + (3 * u2 - 2 * u3) * values[i + 1] +
                 (u3 - u2) * d1);
}

CameraPose sequence_camera(const Sequence& sequence, double t)
{
    const SequenceShot& shot = sequence.shots[shot_at(sequence, t)];
    const double local = t - shot.start;
    std::vector<double> times;
    for (const CameraKey& key : shot.keys) times.push_back(key.time);
    std::vector<float> values(times.size());
    const auto curve = [&](auto component) {
        for (size_t k = 0; k < shot.keys.size(); ++k) values[k] = component(shot.keys[k]);
        return monotone_cubic(times, values, local);
    };
    CameraPose pose;
    for (int c = 0; c < 3; ++c) {
        pose.position[c] = curve([c](const CameraKey& key) { return key.position[c]; });
        pose.target[c] = curve([c](const CameraKey& key) { return key.target[c]; });
    }
    pose.fovYDegrees = curve([](const CameraKey& key) { return key.fovYDegrees; });
    return pose;
}

}  // namespace medusa
