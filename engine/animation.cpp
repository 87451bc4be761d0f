// Keyframed tracks and the pose of an object at a sequence time.
#include "animation.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "scene.h"
#include "timeline.h"

namespace medusa {
namespace {

glm::quat as_quat(const std::vector<float>& xyzw)
{
    return glm::quat(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
}

std::vector<float> as_xyzw(const glm::quat& q)
{
    return {q.x, q.y, q.z, q.w};
}

std::vector<float> normalized(const std::vector<float>& xyzw)
{
    return as_xyzw(glm::normalize(as_quat(xyzw)));
}

// glTF's CUBICSPLINE between keys k and k+1 at u in [0, 1]: the tangents are per second, so they
// scale by the key interval.
std::vector<float> cubic_spline(const Track& track, size_t k, double u)
{
    const size_t w = size_t(track.width), stride = 3 * w;
    const double dt = double(track.times[k + 1]) - track.times[k];
    const double u2 = u * u, u3 = u2 * u;
    const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = 3 * u2 - 2 * u3, h11 = u3 - u2;
    const float* a = &track.values[k * stride];
    const float* b = &track.values[(k + 1) * stride];
    std::vector<float> out(w);
    for (size_t c = 0; c < w; ++c)
        out[c] = float(h00 * a[w + c] + h10 * dt * a[2 * w + c] + h01 * b[w + c] + h11 * dt * b[c]);
    return out;
}

std::vector<float> smooth(const Track& track, double t)
{
    const std::vector<double> times(track.times.begin(), track.times.end());
    std::vector<float> out(size_t(track.width)), component(times.size());
    for (size_t c = 0; c < out.size(); ++c) {
        for (size_t k = 0; k < times.size(); ++k) component[k] = track.values[k * out.size() + c];
        out[c] = monotone_cubic(times, component, t);
    }
    return out;
}

std::vector<float> linear(const Track& track, size_t k, double u)
{
    const size_t w = size_t(track.width);
    const std::vector<float> a(track.values.begin() + long(k * w), track.values.begin() + long((k + 1) * w));
    const std::vector<float> b(track.values.begin() + long((k + 1) * w), track.values.begin() + long((k + 2) * w));
    if (track.quaternion) return as_xyzw(glm::slerp(as_quat(a), as_quat(b), float(u)));
    std::vector<float> out(w);
    for (size_t c = 0; c < w; ++c) out[c] = float(a[c] + (double(b[c]) - a[c]) * u);
    return out;
}

// The value of key k (CubicSpline keys hold in-tangent, value, out-tangent).
std::vector<float> key_value(const Track& track, size_t k)
{
    const size_t w = size_t(track.width);
    const size_t first = track.interpolation == Interpolation::CubicSpline ? (3 * k + 1) * w : k * w;
    return {track.values.begin() + long(first), track.values.begin() + long(first + w)};
}

glm::vec3 as_vec3(const std::vector<float>& v)
{
    return {v[0], v[1], v[2]};
}

// The glTF clip's time for sequence time t: clips loop.
double clip_time(const ObjectAnimation& animation, double t)
{
    if (animation.gltfClipDuration <= 0.0) return t;
    const double tc = std::fmod(t, animation.gltfClipDuration);
    return tc < 0.0 ? tc + animation.gltfClipDuration : tc;
}

// Copies `values` over the front of `weights` (a track narrower or wider than the mesh's targets
// sets only the weights both have).
void overwrite(std::vector<float>& weights, const std::vector<float>& values)
{
    std::copy_n(values.begin(), std::min(values.size(), weights.size()), weights.begin());
}

std::vector<float> weights_at(const Object& object, double t)
{
    if (!object.mesh) return {};
    const MeshData& mesh = *object.mesh;
    std::vector<float> weights(mesh.targets.size(), 0.0f);
    overwrite(weights, mesh.defaultWeights);
    if (mesh.waveAngularSpeed != 0.0f && weights.size() >= 2) {
        weights[0] = float(std::cos(double(mesh.waveAngularSpeed) * t));
        weights[1] = float(-std::sin(double(mesh.waveAngularSpeed) * t));
    }
    if (!object.animation) return weights;
    if (object.animation->gltfWeightsTrack)
        overwrite(weights, object.animation->gltfWeightsTrack->sample(clip_time(*object.animation, t)));
    if (object.animation->weightsTrack) overwrite(weights, object.animation->weightsTrack->sample(t));
    return weights;
}

}  // namespace

std::vector<float> Track::sample(double t) const
{
    if (times.empty()) return std::vector<float>(size_t(width), 0.0f);
    std::vector<float> out;
    if (!(t > times.front())) {
        out = key_value(*this, 0);
    } else if (t >= times.back()) {
        out = key_value(*this, times.size() - 1);
    } else {
        const size_t k = size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
        const double u = (t - times[k]) / (double(times[k + 1]) - times[k]);
        switch (interpolation) {
        case Interpolation::Step: out = key_value(*this, k); break;
        case Interpolation::Linear: out = linear(*this, k, u); break;
        case Interpolation::Smooth: out = smooth(*this, t); break;
        case Interpolation::CubicSpline: out = cubic_spline(*this, k, u); break;
        }
    }
    return quaternion ? normalized(out) : out;
}

glm::mat4 NodeTransform::matrix(double t) const
{
    if (hasMatrix) return restMatrix;
    const glm::vec3 T = translationTrack ? as_vec3(translationTrack->sample(t)) : translation;
    const glm::quat R = rotationTrack ? as_quat(rotationTrack->sample(t)) : rotation;
    const glm::vec3 S = scaleTrack ? as_vec3(scaleTrack->sample(t)) : scale;
    return glm::translate(glm::mat4(1.0f), T) * glm::mat4_cast(R) * glm::scale(glm::mat4(1.0f), S);
}

// The same operations in the same order as the scene parser's rest transform, so that an
// animation without keys gives exactly the object's rest matrix.
glm::mat4 ObjectAnimation::scene_matrix(double t) const
{
    const glm::vec3 T = translationTrack ? as_vec3(translationTrack->sample(t)) : translation;
    const glm::vec3 r = glm::radians(rotationTrack ? as_vec3(rotationTrack->sample(t)) : rotationDegrees);
    const glm::vec3 S = scaleTrack ? as_vec3(scaleTrack->sample(t)) : scale;
    glm::mat4 m = glm::translate(glm::mat4(1.0f), T);
    m = glm::rotate(m, r.z, glm::vec3(0, 0, 1));
    m = glm::rotate(m, r.y, glm::vec3(0, 1, 0));
    m = glm::rotate(m, r.x, glm::vec3(1, 0, 0));
    return glm::scale(m, S);
}

ObjectPose pose_at(const Object& object, double t)
{
    ObjectPose pose;
    pose.weights = weights_at(object, t);
    if (!object.animation) {
        pose.transform = object.transform;
        return pose;
    }
    const double tc = clip_time(*object.animation, t);
    pose.transform = object.animation->scene_matrix(t);
    for (const NodeTransform& node : object.animation->nodes) pose.transform = pose.transform * node.matrix(tc);
    return pose;
}

}  // namespace medusa
