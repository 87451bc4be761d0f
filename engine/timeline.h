// The sequence: timed shots laid end to end, each with camera keys interpolated smoothly inside
// the shot, cuts between shots, and the technique options a shot sets (skinDetailScale).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace medusa {

struct CameraKey {
    double time = 0.0;  // seconds from the start of its shot
    glm::vec3 position{0.0f};
    glm::vec3 target{0.0f};
    float fovYDegrees = 40.0f;
};

struct SequenceShot {
    std::string name;
    double start = 0.0;           // seconds from the start of the sequence
    double duration = 0.0;        // > 0
    std::vector<CameraKey> keys;  // at least one, strictly increasing times in [0, duration]
    // Technique options the shot sets, by their shot key, as Shot::options.
    nlohmann::json options = nlohmann::json::object();
};

struct Sequence {
    std::vector<SequenceShot> shots;  // consecutive: each starts where the previous one ends
    bool empty() const { return shots.empty(); }
    double duration() const { return shots.empty() ? 0.0 : shots.back().start + shots.back().duration; }
};

// The shot playing at t: the one with start <= t < start + duration; t before 0 gives the first
// shot, t at or past the end the last. The sequence must not be empty.
size_t shot_at(const Sequence& sequence, double t);

struct CameraPose {
    glm::vec3 position{0.0f};
    glm::vec3 target{0.0f};
    float fovYDegrees = 40.0f;
};

// The camera at t: the playing shot's keys interpolated at t - start by monotone cubic Hermite
// curves (Steffen's slopes, one curve per component of position, target and fov): they pass
// through every key, have a continuous first derivative inside the shot and never leave the
// range of the two keys around t, so a move does not overshoot its keys. Before the first key
// and after the last the nearest key holds. Between shots the camera cuts.
CameraPose sequence_camera(const Sequence& sequence, double t);

// Steffen's monotone cubic through (times[i], values[i]) at t (clamped to the ends). Used for
// camera keys and Interpolation::Smooth tracks.
float monotone_cubic(const std::vector<double>& times, const std::vector<float>& values, double t);

}  // namespace medusa
