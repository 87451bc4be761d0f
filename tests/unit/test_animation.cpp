// Keyframed tracks (step, linear, smooth, slerp, glTF CUBICSPLINE), node and scene transforms, the
// pose of an object at a time (travelling wave, glTF clips looping, scene keys winning), its
// bounding sphere, and the scene file's "animation" with its errors.
#include <doctest/doctest.h>

#include "test_util.h"

#include <cmath>
#include <memory>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/animation.h"
#include "engine/scene.h"
#include "engine/technique.h"
#include "engine/timeline.h"
#include "passes/registry.h"

using namespace medusa;
using namespace medusa::test;

namespace {

Track scalar_track(Interpolation interpolation, std::vector<float> times, std::vector<float> values)
{
    Track track;
    track.width = 1;
    track.interpolation = interpolation;
    track.times = std::move(times);
    track.values = std::move(values);
    return track;
}

glm::quat as_quat(const std::vector<float>& xyzw)
{
    return glm::quat(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
}

glm::vec3 apply(const glm::mat4& m, glm::vec3 p)
{
    return glm::vec3(m * glm::vec4(p, 1.0f));
}

bool near(glm::vec3 a, glm::vec3 b, float tolerance = 1e-5f)
{
    return glm::length(a - b) < tolerance;
}

// A cube of half-size 1 with two morph targets; the second moves one vertex by 0.5.
std::shared_ptr<MeshData> morph_cube(float waveAngularSpeed)
{
    auto mesh = std::make_shared<MeshData>();
    mesh->vertices.resize(3);
    mesh->boundsMin = glm::vec3(-1.0f);
    mesh->boundsMax = glm::vec3(1.0f);
    mesh->targets = {{"a", {glm::vec3(0.1f, 0, 0), glm::vec3(0), glm::vec3(0)}, {}},
                     {"b", {glm::vec3(0), glm::vec3(0, 0.5f, 0), glm::vec3(0, 0.3f, 0)}, {}}};
    mesh->defaultWeights = {0.25f};  // shorter than targets: the missing one is 0
    mesh->waveAngularSpeed = waveAngularSpeed;
    return mesh;
}

Scene parse(const std::string& objects)
{
    return parse_scene(R"({"shots": [{"name": "a", "position": [0, 0, 5], "target": [0, 0, 0]}], "objects": [)" +
                           objects + "]}",
                       "scenes/x.json", scene_schema(technique_registry()));
}

std::string error_of(const std::string& objects)
{
    return message_of([&] { parse(objects); });
}

// A sphere object with `animation` (JSON text).
std::string animated_sphere(const std::string& animation)
{
    return R"({"name": "s", "mesh": {"generator": "sphere", "params": {"segments": 8, "rings": 4}},
               "transform": {"translation": [1, 0, 0]}, "animation": )" +
           animation + "}";
}

// A small bust (whose generator gives it the morph targets jawOpen, smile and browRaise).
std::string animated_bust(const std::string& animation)
{
    return R"({"name": "bust", "mesh": {"generator": "bust", "params": {"segments": 16, "rings": 12}}, "animation": )" +
           animation + "}";
}

}  // namespace

TEST_CASE("Track::sample: step and linear, holding outside the keys")
{
    const Track step = scalar_track(Interpolation::Step, {0, 1, 2}, {1, 2, 4});
    CHECK(step.sample(-1.0)[0] == 1.0f);
    CHECK(step.sample(0.5)[0] == 1.0f);
    CHECK(step.sample(1.0)[0] == 2.0f);
    CHECK(step.sample(1.99)[0] == 2.0f);
    CHECK(step.sample(2.0)[0] == 4.0f);
    CHECK(step.sample(9.0)[0] == 4.0f);
    const Track linear = scalar_track(Interpolation::Linear, {0, 1, 3}, {1, 2, 6});
    CHECK(linear.sample(0.5)[0] == doctest::Approx(1.5));
    CHECK(linear.sample(2.0)[0] == doctest::Approx(4.0));
    CHECK(linear.sample(3.0)[0] == 6.0f);
    CHECK(linear.sample(-2.0)[0] == 1.0f);
    CHECK(scalar_track(Interpolation::Linear, {2}, {7}).sample(0.0)[0] == 7.0f);
}

TEST_CASE("Track::sample: smooth is the monotone cubic of each component")
{
    Track smooth;
    smooth.width = 2;
    smooth.interpolation = Interpolation::Smooth;
    smooth.times = {0, 0.5, 2, 3};
    smooth.values = {0, 10, 1, 9, 0.2f, 4, 3, 4};  // (x, y) per key
    for (double t : {0.0, 0.3, 0.5, 1.1, 2.0, 2.7, 3.0}) {
        const std::vector<float> v = smooth.sample(t);
        CHECK(v[0] == monotone_cubic({0, 0.5, 2, 3}, {0, 1, 0.2f, 3}, t));
        CHECK(v[1] == monotone_cubic({0, 0.5, 2, 3}, {10, 9, 4, 4}, t));
    }
    CHECK(smooth.sample(0.5)[0] == 1.0f);
    CHECK(smooth.sample(1.0)[0] <= 1.0f);  // no overshoot past the key at 0.5
    CHECK(smooth.sample(1.0)[0] >= 0.2f);
}

TEST_CASE("Track::sample: quaternions slerp and come out normalized")
{
    const float s45 = std::sin(glm::radians(45.0f)), c45 = std::cos(glm::radians(45.0f));
    Track rotation;
    rotation.width = 4;
    rotation.quaternion = true;
    rotation.times = {0, 2};
    rotation.values = {0, 0, 0, 1, 0, s45, 0, c45};  // identity, then 90 degrees about +Y
    const glm::quat half = as_quat(rotation.sample(1.0));
    const glm::quat expected = glm::angleAxis(glm::radians(45.0f), glm::vec3(0, 1, 0));
    CHECK(std::abs(glm::dot(half, expected)) == doctest::Approx(1.0).epsilon(1e-6));
    CHECK(near(half * glm::vec3(1, 0, 0), expected * glm::vec3(1, 0, 0)));
    // The same end rotation written as its negative: still the short way round.
    rotation.values = {0, 0, 0, 1, 0, -s45, 0, -c45};
    CHECK(near(as_quat(rotation.sample(1.0)) * glm::vec3(1, 0, 0), expected * glm::vec3(1, 0, 0)));
    // Step keys that are not unit length come out normalized.
    rotation.interpolation = Interpolation::Step;
    rotation.values = {0, 0, 0, 2, 0, 3, 0, 4};
    CHECK(glm::length(as_quat(rotation.sample(1.5))) == doctest::Approx(1.0));
    CHECK(rotation.sample(2.0)[1] == doctest::Approx(0.6));
}

TEST_CASE("Track::sample: glTF CUBICSPLINE is Hermite with tangents scaled by the key interval")
{
    // Keys at 1 s and 3 s: (in-tangent, value, out-tangent) = (9, 1, 2) and (-1, 5, 9).
    const Track spline = scalar_track(Interpolation::CubicSpline, {1, 3}, {9, 1, 2, -1, 5, 9});
    // u = 0.5, dt = 2: 0.5 * 1 + 0.125 * 2 * 2 + 0.5 * 5 - 0.125 * 2 * -1 = 3.75
    CHECK(spline.sample(2.0)[0] == doctest::Approx(3.75));
    // u = 0.25: 0.84375 * 1 + 0.140625 * 2 * 2 + 0.15625 * 5 - 0.046875 * 2 * -1 = 2.28125
    CHECK(spline.sample(1.5)[0] == doctest::Approx(2.28125));
    CHECK(spline.sample(0.0)[0] == 1.0f);  // the value, not a tangent, holds outside
    CHECK(spline.sample(3.0)[0] == 5.0f);
    CHECK(spline.sample(4.0)[0] == 5.0f);
}

TEST_CASE("NodeTransform::matrix is T * R * S, or the node's matrix")
{
    NodeTransform node;
    node.translation = {1, 2, 3};
    node.rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1));
    node.scale = {2, 1, 1};
    CHECK(near(apply(node.matrix(0.0), {1, 0, 0}), {1, 4, 3}));  // scaled to (2,0,0), turned to (0,2,0)
    Track move;
    move.times = {0, 2};
    move.values = {0, 0, 0, 4, 0, 0};
    node.translationTrack = move;
    CHECK(near(apply(node.matrix(1.0), {1, 0, 0}), {2, 2, 0}));
    node.hasMatrix = true;
    node.restMatrix = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 7));
    CHECK(node.matrix(1.0) == node.restMatrix);
}

TEST_CASE("ObjectAnimation::scene_matrix: T * Rz * Ry * Rx * S with the keys in place of the rest values")
{
    ObjectAnimation a;
    a.translation = {0, 0, 5};
    a.rotationDegrees = {90, 0, 90};
    a.scale = {2, 2, 2};
    // (0, 1, 0) scaled to (0, 2, 0), about X to (0, 0, 2), about Z stays, then moved to (0, 0, 7).
    CHECK(near(apply(a.scene_matrix(0.0), {0, 1, 0}), {0, 0, 7}));
    // (1, 0, 0) scaled to (2, 0, 0), about X stays, about Z to (0, 2, 0).
    CHECK(near(apply(a.scene_matrix(0.0), {1, 0, 0}), {0, 2, 5}));
    Track turn;
    turn.times = {0, 1};
    turn.values = {0, 0, 0, 0, 180, 0};
    a.rotationTrack = turn;  // replaces (90, 0, 90) entirely
    CHECK(near(apply(a.scene_matrix(0.0), {1, 0, 0}), {2, 0, 5}));
    CHECK(near(apply(a.scene_matrix(0.5), {1, 0, 0}), {0, 0, 3}));  // 90 degrees about Y: +X to -Z
}

TEST_CASE("pose_at: a travelling wave drives the first two weights; scene keys win")
{
    Object o;
    o.mesh = morph_cube(2.0f);
    o.transform = glm::translate(glm::mat4(1.0f), glm::vec3(3, 0, 0));
    const ObjectPose rest = pose_at(o, 0.3);
    CHECK(rest.transform == o.transform);
    REQUIRE(rest.weights.size() == 2);
    CHECK(rest.weights[0] == doctest::Approx(std::cos(0.6)));
    CHECK(rest.weights[1] == doctest::Approx(-std::sin(0.6)));
    CHECK(pose_at(o, 0.0).weights == std::vector<float>{1.0f, -0.0f});

    o.mesh = morph_cube(0.0f);
    CHECK(pose_at(o, 5.0).weights == std::vector<float>{0.25f, 0.0f});  // defaults, the missing one 0

    auto animation = std::make_shared<ObjectAnimation>();
    animation->translation = {3, 0, 0};
    Track weights;
    weights.width = 2;
    weights.times = {1, 2};
    weights.values = {0, 0, 1, -1};
    animation->weightsTrack = weights;
    o.mesh = morph_cube(2.0f);
    o.animation = animation;
    const ObjectPose keyed = pose_at(o, 1.5);
    CHECK(keyed.weights == std::vector<float>{0.5f, -0.5f});
    CHECK(near(apply(keyed.transform, {0, 0, 0}), {3, 0, 0}));
}

TEST_CASE("pose_at: a glTF clip loops, the scene's keys run on sequence time")
{
    NodeTransform node;
    Track swing;
    swing.times = {0, 2};
    swing.values = {0, 0, 0, 0, 2, 0};
    node.translationTrack = swing;
    auto animation = std::make_shared<ObjectAnimation>();
    animation->nodes = {node};
    animation->gltfClipDuration = 2.0;
    Track rise;
    rise.times = {0, 10};
    rise.values = {0, 0, 0, 10, 0, 0};
    animation->translationTrack = rise;
    Track gltfWeights;
    gltfWeights.width = 2;
    gltfWeights.times = {0, 2};
    gltfWeights.values = {0, 0, 1, 1};
    animation->gltfWeightsTrack = gltfWeights;
    Object o;
    o.mesh = morph_cube(0.0f);
    o.animation = animation;
    // t = 5: the clip is at 1 s (node at y = 1), the scene's translation at x = 5.
    const ObjectPose pose = pose_at(o, 5.0);
    CHECK(near(apply(pose.transform, {0, 0, 0}), {5, 1, 0}));
    CHECK(pose.weights == std::vector<float>{0.5f, 0.5f});
    CHECK(near(apply(pose_at(o, 2.5).transform, {0, 0, 0}), {2.5f, 0.5f, 0}));
}

TEST_CASE("posed_bounding_sphere grows by the weighted largest offsets")
{
    Object o;
    o.mesh = morph_cube(0.0f);
    o.transform = glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)), glm::vec3(2.0f));
    ObjectPose pose;
    pose.transform = o.transform;
    pose.weights = {0.0f, 0.0f};
    CHECK(posed_bounding_sphere(o, pose).radius == doctest::Approx(world_bounding_sphere(o).radius));
    pose.weights = {1.0f, -2.0f};  // 1 * 0.1 + 2 * 0.5 on the half-diagonal sqrt(3), then scaled by 2
    const Sphere s = posed_bounding_sphere(o, pose);
    CHECK(s.radius == doctest::Approx(2.0 * (std::sqrt(3.0) + 1.1)));
    CHECK(near(s.center, {0, 1, 0}));
    pose.transform = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 4));
    CHECK(near(posed_bounding_sphere(o, pose).center, {0, 0, 4}));
}

TEST_CASE("a scene object's animation keys: rest values, tracks and interpolations")
{
    const Scene scene = parse(R"({"name": "s", "mesh": {"generator": "sphere", "params": {"segments": 8, "rings": 4}},
        "transform": {"translation": [1, 0, 0], "rotation": [0, 30, 0], "scale": 2},
        "animation": {"translation": {"keys": [[0, [1, 0, 0]], [2, [1, 2, 0]]]},
                      "rotation": {"keys": [[0, [0, 30, 0]], [1, [0, 60, 0]], [3, [0, 90, 0]]], "interpolation": "smooth"},
                      "scale": {"keys": [[1, 2], [2, [1, 2, 3]]], "interpolation": "step"}}},
        {"name": "still", "mesh": {"generator": "sphere"}, "transform": {"translation": [0, 1, 0]}})");
    REQUIRE(scene.objects.size() == 2);
    const Object& s = scene.objects[0];
    REQUIRE(s.animation);
    CHECK(s.animation->translation == glm::vec3(1, 0, 0));
    CHECK(s.animation->rotationDegrees == glm::vec3(0, 30, 0));
    CHECK(s.animation->scale == glm::vec3(2));
    REQUIRE(s.animation->translationTrack);
    CHECK(s.animation->translationTrack->interpolation == Interpolation::Linear);
    CHECK(s.animation->translationTrack->times == std::vector<float>{0, 2});
    CHECK(s.animation->translationTrack->values == std::vector<float>{1, 0, 0, 1, 2, 0});
    CHECK(s.animation->rotationTrack->interpolation == Interpolation::Smooth);
    CHECK(s.animation->scaleTrack->interpolation == Interpolation::Step);
    CHECK(s.animation->scaleTrack->values == std::vector<float>{2, 2, 2, 1, 2, 3});
    CHECK_FALSE(s.animation->weightsTrack);
    // The rest transform is the pose at rest; the keys move it.
    CHECK(pose_at(s, 0.0).transform == s.transform);
    CHECK(near(apply(pose_at(s, 1.0).transform, {0, 0, 0}), {1, 1, 0}));
    CHECK(near(apply(pose_at(s, 1.0).transform, {1, 0, 0}),
               {1 + 2 * std::cos(glm::radians(60.0f)), 1, -2 * std::sin(glm::radians(60.0f))}));
    CHECK_FALSE(scene.objects[1].animation);  // a transform alone animates nothing
}

TEST_CASE("a scene object's weights keys name the bust's morph targets")
{
    const Scene scene = parse(animated_bust(
        R"({"weights": {"keys": [[0, {}], [1, {"smile": 0.5, "jawOpen": 1}], [2, {"browRaise": -0.5}]], "interpolation": "smooth"}})"));
    const Object& bust = scene.objects.at(0);
    REQUIRE(bust.mesh->targets.size() >= 3);
    REQUIRE(bust.animation);
    REQUIRE(bust.animation->weightsTrack);
    const Track& w = *bust.animation->weightsTrack;
    const size_t n = bust.mesh->targets.size();
    CHECK(w.width == int(n));
    CHECK(w.interpolation == Interpolation::Smooth);
    std::vector<float> at1(n, 0.0f), at2(n, 0.0f);
    for (size_t k = 0; k < n; ++k) {
        const std::string& name = bust.mesh->targets[k].name;
        at1[k] = name == "smile" ? 0.5f : name == "jawOpen" ? 1.0f : 0.0f;
        at2[k] = name == "browRaise" ? -0.5f : 0.0f;
    }
    CHECK(pose_at(bust, 0.0).weights == std::vector<float>(n, 0.0f));
    CHECK(pose_at(bust, 1.0).weights == at1);
    CHECK(pose_at(bust, 2.0).weights == at2);
    CHECK(contains(
        error_of(animated_bust(R"({"weights": {"keys": [[0, {"grin": 1}]]}})")),
        "objects[0].animation.weights.keys[0][1].grin: unknown morph target 'grin' (the mesh of 'bust' has: "));
    CHECK(contains(error_of(animated_bust(R"({"weights": {"keys": [[0, {"smile": 11}]]}})")),
                   "objects[0].animation.weights.keys[0][1].smile: expected a number in [-10, 10], got 11"));
}

TEST_CASE("a scene object's animation errors name the key")
{
    CHECK(contains(error_of(animated_sphere(R"({"weights": {"keys": [[0, {"smile": 1}]]}})")),
                   "scenes/x.json: objects[0].animation.weights: mesh has no morph targets (object 's')"));
    CHECK(contains(error_of(animated_sphere(R"({"translation": {"keys": [[1, [0, 0, 0]], [0.5, [1, 0, 0]]]}})")),
                   "objects[0].animation.translation.keys[1][0]: key times must increase strictly: 0.5 after 1"));
    CHECK(contains(error_of(animated_sphere(R"({"translation": {"keys": [[1, [0, 0, 0]], [1, [1, 0, 0]]]}})")),
                   "objects[0].animation.translation.keys[1][0]: key times must increase strictly: 1 after 1"));
    CHECK(contains(error_of(animated_sphere(R"({"rotation": {"keys": [[0, [0, 0, 0]]], "interpolation": "cubic"}})")),
                   "objects[0].animation.rotation.interpolation: unknown interpolation 'cubic' (expected linear, "
                   "smooth, step)"));
    CHECK(contains(error_of(animated_sphere(R"({"translation": {"keys": []}})")),
                   "objects[0].animation.translation.keys: needs at least one key"));
    CHECK(contains(error_of(animated_sphere(R"({"translation": {"keys": [[-1, [0, 0, 0]]]}})")),
                   "objects[0].animation.translation.keys[0][0]: expected a number in [0, 100000], got -1"));
    CHECK(contains(error_of(animated_sphere(R"({"translation": {"keys": [[0, [0, 0]]]}})")),
                   "objects[0].animation.translation.keys[0][1]: expected an array of 3 numbers"));
    CHECK(contains(error_of(animated_sphere(R"({"translation": {"keys": [[0, [0, 0, 0], 1]]}})")),
                   "objects[0].animation.translation.keys[0]: expected [time, value]"));
    CHECK(contains(error_of(animated_sphere(R"({"scale": {"keys": [[0, -1]]}})")),
                   "objects[0].animation.scale.keys[0][1]: expected a number in [1e-06, 1e+06], got -1"));
    CHECK(contains(error_of(animated_sphere(R"({"translate": {"keys": [[0, [0, 0, 0]]]}})")),
                   "objects[0].animation.translate: unknown key"));
    CHECK(contains(error_of(R"({"name": "m", "mesh": {"generator": "sphere"}, "transform": {"scale": [-1, 1, 1]},
                                "animation": {"scale": {"keys": [[0, 1]]}}})"),
                   "objects[0].animation.scale: cannot animate the scale of a mirroring transform"));
}
