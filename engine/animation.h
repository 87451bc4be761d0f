// What moves over a sequence's time: keyframed tracks, the glTF node chain of an object, and the
// pose (transform and morph-target weights) of an object at a time t. Nothing here touches
// Vulkan; GpuScene::set_time() uploads the poses.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace medusa {

enum class Interpolation {
    Step,         // the value of the last key at or before t
    Linear,       // straight lines between keys (quaternions: slerp)
    Smooth,       // monotone cubic (Steffen): through every key, C1, no overshoot between keys
    CubicSpline,  // glTF's CUBICSPLINE: Hermite with the file's in- and out-tangents
};

// One animated value of `width` floats over time. Outside [times.front(), times.back()] the
// first or last key's value holds.
struct Track {
    std::vector<float> times;   // seconds, strictly increasing, at least one
    std::vector<float> values;  // times.size() * width; CubicSpline: 3 * width per key (in-tangent, value, out-tangent)
    int width = 3;
    Interpolation interpolation = Interpolation::Linear;
    bool quaternion = false;  // xyzw rotation (width 4): slerp for Linear, normalized after CubicSpline
    std::vector<float> sample(double t) const;
    double duration() const { return times.empty() ? 0.0 : double(times.back()); }
};

// One glTF node's local transform: its rest TRS (or matrix) and the channels that animate it.
struct NodeTransform {
    glm::mat4 restMatrix{1.0f};  // used when the node gives a matrix (such nodes cannot be animated)
    bool hasMatrix = false;
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
    std::optional<Track> translationTrack, rotationTrack, scaleTrack;
    glm::mat4 matrix(double t) const;
};

// How an object moves. Its transform at t is scene(t) * node[0](t) * ... * node[n-1](t), where
// scene(t) is the scene file's "transform" (T * Rz * Ry * Rx * S) with the scene's keys in place of
// the rest values they animate, and the nodes are the glTF chain from a root down to the mesh's
// node (empty for a generated mesh).
struct ObjectAnimation {
    glm::vec3 translation{0.0f};
    glm::vec3 rotationDegrees{0.0f};
    glm::vec3 scale{1.0f};
    std::optional<Track> translationTrack, rotationTrack, scaleTrack;  // the scene's keys (rotation in degrees)
    std::vector<NodeTransform> nodes;
    double gltfClipDuration = 0.0;  // the glTF's animation loops with this period (0: not animated)
    // Morph-target weights: the scene's keys (one value per target) win over the glTF's channel.
    std::optional<Track> weightsTrack;
    std::optional<Track> gltfWeightsTrack;
    glm::mat4 scene_matrix(double t) const;
};

struct ObjectPose {
    glm::mat4 transform{1.0f};
    std::vector<float> weights;  // one per morph target of the object's mesh
};

struct Object;
// The object at sequence time t (seconds). An object without animation is at rest: its transform
// and its mesh's default weights. A mesh with a travelling wave (MeshData::waveAngularSpeed)
// drives its first two weights with cos(w t) and -sin(w t) unless the scene keys them.
ObjectPose pose_at(const Object& object, double t);

}  // namespace medusa
