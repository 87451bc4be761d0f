// The sequence: shot lookup at its boundaries, the camera's monotone cubic (through the keys, C1,
// no overshoot), cuts between shots, and the scene file's "sequence" with its errors.
#include <doctest/doctest.h>

#include "test_util.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/scene.h"
#include "engine/technique.h"
#include "engine/timeline.h"
#include "passes/registry.h"

using namespace medusa;
using namespace medusa::test;

namespace {

// Non-uniform times; the values rise, turn, hold and fall.
const std::vector<double> kTimes = {0.0, 0.4, 1.5, 1.9, 3.0, 4.2, 5.0};
const std::vector<float> kValues = {0.0f, 1.0f, 1.2f, -0.5f, -0.5f, 2.0f, 1.0f};

// One-sided second-order differences: f' at t from the samples on one side only. The curve's
// values are floats, so h stays large enough for their rounding not to show.
double derivative_left(double t, double h = 1e-3)
{
    const auto f = [](double x) { return double(monotone_cubic(kTimes, kValues, x)); };
    return (3 * f(t) - 4 * f(t - h) + f(t - 2 * h)) / (2 * h);
}
double derivative_right(double t, double h = 1e-3)
{
    const auto f = [](double x) { return double(monotone_cubic(kTimes, kValues, x)); };
    return (-3 * f(t) + 4 * f(t + h) - f(t + 2 * h)) / (2 * h);
}

CameraKey key(double time, glm::vec3 position, glm::vec3 target, float fov = 40.0f)
{
    CameraKey k;
    k.time = time;
    k.position = position;
    k.target = target;
    k.fovYDegrees = fov;
    return k;
}

SequenceShot shot(const std::string& name, double start, double duration, std::vector<CameraKey> keys)
{
    SequenceShot s;
    s.name = name;
    s.start = start;
    s.duration = duration;
    s.keys = std::move(keys);
    return s;
}

// Two shots: a push-in along -Z towards a fixed target (0-5 s), then a still close-up (5-8 s).
Sequence push_in_then_close()
{
    const glm::vec3 target(0.0f, 0.3f, 0.0f);
    Sequence sequence;
    sequence.shots.push_back(shot("push-in", 0.0, 5.0,
                                  {key(0.0, {0.0f, 0.3f, 3.0f}, target, 40.0f), key(1.0, {0.0f, 0.3f, 2.6f}, target),
                                   key(4.5, {0.0f, 0.3f, 0.2f}, target, 25.0f)}));
    sequence.shots.push_back(shot("close", 5.0, 3.0, {key(0.0, {1.0f, 1.0f, 1.0f}, {0.0f, 0.5f, 0.0f}, 30.0f)}));
    return sequence;
}

Scene parse(const std::string& text)
{
    return parse_scene(text, "scenes/x.json", scene_schema(technique_registry()));
}

// A scene with still shots "wide" and "close" and the given "sequence" shots.
std::string with_sequence(const std::string& shots)
{
    return R"({"shots": [{"name": "wide", "position": [0, 1, 4], "target": [0, 0, 0], "fov": 35},
                         {"name": "close", "position": [0, 0.3, 0.6], "target": [0, 0.3, 0]}],
               "sequence": {"shots": [)" +
           shots + "]}}";
}

std::string error_of(const std::string& shots)
{
    return message_of([&] { parse(with_sequence(shots)); });
}

}  // namespace

TEST_CASE("monotone_cubic passes through every key and holds outside them")
{
    for (size_t i = 0; i < kTimes.size(); ++i) CHECK(monotone_cubic(kTimes, kValues, kTimes[i]) == kValues[i]);
    CHECK(monotone_cubic(kTimes, kValues, -1.0) == kValues.front());
    CHECK(monotone_cubic(kTimes, kValues, 9.0) == kValues.back());
    CHECK(monotone_cubic({2.0}, {7.0f}, 0.0) == 7.0f);
    CHECK(monotone_cubic({2.0}, {7.0f}, 5.0) == 7.0f);
}

TEST_CASE("monotone_cubic stays within the two keys of each interval")
{
    for (size_t i = 0; i + 1 < kTimes.size(); ++i) {
        const float lo = std::min(kValues[i], kValues[i + 1]), hi = std::max(kValues[i], kValues[i + 1]);
        for (int s = 0; s <= 200; ++s) {
            const double t = kTimes[i] + (kTimes[i + 1] - kTimes[i]) * s / 200.0;
            const float v = monotone_cubic(kTimes, kValues, t);
            INFO("t = " << t);
            CHECK(v >= lo - 1e-6f);
            CHECK(v <= hi + 1e-6f);
        }
    }
    // A flat interval stays flat (no ringing after the fall into it).
    CHECK(monotone_cubic(kTimes, kValues, 2.5) == doctest::Approx(-0.5).epsilon(1e-6));
}

TEST_CASE("monotone_cubic on monotone keys is monotone, even with very uneven steps")
{
    const std::vector<double> times = {0.0, 0.1, 3.0, 3.2, 10.0};
    const std::vector<float> values = {0.0f, 0.05f, 5.0f, 5.01f, 10.0f};
    float previous = monotone_cubic(times, values, 0.0);
    for (int s = 1; s <= 2000; ++s) {
        const float v = monotone_cubic(times, values, 10.0 * s / 2000.0);
        CHECK(v >= previous);
        previous = v;
    }
}

TEST_CASE("monotone_cubic has a continuous first derivative at every key")
{
    for (size_t i = 1; i + 1 < kTimes.size(); ++i) {
        INFO("key " << i << " at t = " << kTimes[i] << ": " << derivative_left(kTimes[i]) << " against "
                    << derivative_right(kTimes[i]));
        CHECK(std::abs(derivative_left(kTimes[i]) - derivative_right(kTimes[i])) < 5e-3);
    }
    // The first and last keys join the holds outside them with slope 0.
    CHECK(std::abs(derivative_right(kTimes.front())) < 5e-3);
    CHECK(std::abs(derivative_left(kTimes.back())) < 5e-3);
    // A key between a rise and a further rise keeps a slope: the curve does not stop at every key.
    CHECK(derivative_right(kTimes[1]) > 0.1);
}

TEST_CASE("shot_at at the boundaries of the shots")
{
    Sequence sequence = push_in_then_close();
    sequence.shots.push_back(shot("far", 8.0, 2.0, {key(0.0, {0, 0, 9}, {0, 0, 0})}));
    CHECK(shot_at(sequence, -3.0) == 0);
    CHECK(shot_at(sequence, 0.0) == 0);
    CHECK(shot_at(sequence, std::nextafter(5.0, 0.0)) == 0);
    CHECK(shot_at(sequence, 5.0) == 1);
    CHECK(shot_at(sequence, 7.9) == 1);
    CHECK(shot_at(sequence, 8.0) == 2);
    CHECK(shot_at(sequence, 10.0) == 2);  // the exact end: the last shot
    CHECK(shot_at(sequence, 1e4) == 2);
    CHECK(sequence.duration() == 10.0);
}

TEST_CASE("sequence_camera passes through the keys and cuts between shots")
{
    const Sequence sequence = push_in_then_close();
    const CameraPose atKey = sequence_camera(sequence, 1.0);
    CHECK(atKey.position == glm::vec3(0.0f, 0.3f, 2.6f));
    CHECK(atKey.fovYDegrees == 40.0f);
    const CameraPose last = sequence_camera(sequence, 4.5);
    CHECK(last.position == glm::vec3(0.0f, 0.3f, 0.2f));
    CHECK(last.fovYDegrees == 25.0f);
    // After its last key, the push-in holds it until the cut.
    const CameraPose beforeCut = sequence_camera(sequence, std::nextafter(5.0, 0.0));
    CHECK(beforeCut.position == last.position);
    CHECK(beforeCut.target == last.target);
    const CameraPose afterCut = sequence_camera(sequence, 5.0);
    CHECK(afterCut.position == glm::vec3(1.0f, 1.0f, 1.0f));
    CHECK(afterCut.target == glm::vec3(0.0f, 0.5f, 0.0f));
    CHECK(afterCut.fovYDegrees == 30.0f);
    CHECK(sequence_camera(sequence, 100.0).position == afterCut.position);
    CHECK(sequence_camera(sequence, -1.0).position == glm::vec3(0.0f, 0.3f, 3.0f));
}

TEST_CASE("a push-in moves steadily towards its target and never passes it")
{
    const Sequence sequence = push_in_then_close();
    float previousZ = sequence_camera(sequence, 0.0).position.z;
    for (int s = 1; s <= 1000; ++s) {
        const CameraPose pose = sequence_camera(sequence, 4.5 * s / 1000.0);
        INFO("t = " << 4.5 * s / 1000.0);
        CHECK(pose.position.z <= previousZ);
        CHECK(pose.position.z >= 0.2f - 1e-6f);  // the last key: never closer than it
        CHECK(pose.target.z == 0.0f);
        CHECK(pose.fovYDegrees >= 25.0f - 1e-4f);
        CHECK(pose.fovYDegrees <= 40.0f + 1e-4f);
        previousZ = pose.position.z;
    }
}

TEST_CASE("a scene's sequence parses to the expected shots and keys")
{
    const Scene scene = parse(with_sequence(R"(
        {"name": "push-in", "duration": 4, "keys": [{"time": 0, "shot": "wide"},
                                                      {"time": 3.5, "position": [0, 0.3, 1], "target": [0, 0.3, 0], "fov": 28}]},
        {"name": "wide", "start": 4, "duration": 2.5, "skinDetailScale": 0.5,
         "keys": [{"time": 1, "position": [1, 2, 3], "target": [0, 0, 0]}]})"));
    REQUIRE(scene.sequence.shots.size() == 2);
    const SequenceShot& a = scene.sequence.shots[0];
    CHECK(a.name == "push-in");
    CHECK(a.start == 0.0);
    CHECK(a.duration == 4.0);
    REQUIRE(a.keys.size() == 2);
    CHECK(a.keys[0].position == glm::vec3(0, 1, 4));  // the still shot "wide"
    CHECK(a.keys[0].target == glm::vec3(0, 0, 0));
    CHECK(a.keys[0].fovYDegrees == 35.0f);
    CHECK(a.keys[1].time == 3.5);
    CHECK(a.keys[1].position == glm::vec3(0, 0.3f, 1));
    CHECK(a.keys[1].fovYDegrees == 28.0f);
    CHECK(a.options.empty());
    const SequenceShot& b = scene.sequence.shots[1];
    CHECK(b.name == "wide");  // sequence shot names are separate from the still shots'
    CHECK(b.start == 4.0);
    CHECK(b.keys[0].fovYDegrees == 40.0f);  // default
    CHECK(b.options["skinDetailScale"] == 0.5);
    CHECK(scene.sequence.duration() == 6.5);
    CHECK(parse(with_sequence(R"({"name": "a", "duration": 1, "keys": [{"time": 0, "shot": "close"}]})"))
              .sequence.shots.size() == 1);
    CHECK(parse(R"({"shots": [{"name": "a", "position": [0, 0, 5], "target": [0, 0, 0]}]})").sequence.empty());
}

TEST_CASE("a sequence's shots must follow one another without overlaps or gaps")
{
    const std::string first = R"({"name": "one", "duration": 4, "keys": [{"time": 0, "shot": "wide"}]}, )";
    CHECK(contains(
        error_of(first + R"({"name": "two", "start": 3, "duration": 1, "keys": [{"time": 0, "shot": "wide"}]})"),
        "scenes/x.json: sequence.shots[1].start: overlaps shot 'one' (which ends at 4)"));
    CHECK(contains(
        error_of(first + R"({"name": "two", "start": 5, "duration": 1, "keys": [{"time": 0, "shot": "wide"}]})"),
        "sequence.shots[1].start: leaves a gap after shot 'one' (which ends at 4)"));
    CHECK(contains(error_of(R"({"name": "one", "start": 1, "duration": 4, "keys": [{"time": 0, "shot": "wide"}]})"),
                   "sequence.shots[0].start: the first shot starts at 0, got 1"));
    CHECK(contains(error_of(first + R"({"name": "one", "duration": 1, "keys": [{"time": 0, "shot": "wide"}]})"),
                   "sequence.shots[1].name: duplicate sequence shot name 'one'"));
}

TEST_CASE("a sequence's durations and keys are checked")
{
    CHECK(contains(error_of(R"({"name": "a", "duration": -2, "keys": [{"time": 0, "shot": "wide"}]})"),
                   "sequence.shots[0].duration: negative or zero duration: -2"));
    CHECK(contains(error_of(R"({"name": "a", "duration": 0, "keys": [{"time": 0, "shot": "wide"}]})"),
                   "sequence.shots[0].duration: negative or zero duration"));
    CHECK(contains(error_of(R"({"name": "a", "duration": 6e4, "keys": [{"time": 0, "shot": "wide"}]},
                               {"name": "b", "duration": 6e4, "keys": [{"time": 0, "shot": "wide"}]})"),
                   "sequence.shots[1].duration: the sequence would last 120000 s, more than the limit of 100000 s"));
    CHECK(contains(
        error_of(R"({"name": "a", "duration": 2, "keys": [{"time": 0, "shot": "wide"}, {"time": 2, "shot": "close"},
                                                                     {"time": 1, "shot": "wide"}]})"),
        "sequence.shots[0].keys[2].time: key times must increase strictly: 1 after 2"));
    CHECK(contains(
        error_of(
            R"({"name": "a", "duration": 2, "keys": [{"time": 1, "shot": "wide"}, {"time": 1, "shot": "close"}]})"),
        "sequence.shots[0].keys[1].time: key times must increase strictly: 1 after 1"));
    CHECK(contains(error_of(R"({"name": "a", "duration": 2, "keys": [{"time": 2.5, "shot": "wide"}]})"),
                   "sequence.shots[0].keys[0].time: key time 2.5 is past the end of the shot (duration 2)"));
    CHECK(contains(error_of(R"({"name": "a", "duration": 2, "keys": [{"time": -1, "shot": "wide"}]})"),
                   "sequence.shots[0].keys[0].time: expected a number in [0, 100000], got -1"));
    CHECK(contains(error_of(R"({"name": "a", "duration": 2, "keys": []})"),
                   "sequence.shots[0].keys: needs at least one key"));
    CHECK(contains(message_of([] {
                       parse(R"({"shots": [{"name": "a", "position": [0, 0, 5], "target": [0, 0, 0]}],
                                 "sequence": {"shots": []}})");
                   }),
                   "sequence.shots: needs at least one shot"));
}

TEST_CASE("a sequence's camera keys: still shots by name, or a position and target")
{
    CHECK(contains(error_of(R"({"name": "a", "duration": 2, "keys": [{"time": 0, "shot": "closeup"}]})"),
                   "sequence.shots[0].keys[0].shot: unknown still shot 'closeup' (shots: 'wide', 'close')"));
    CHECK(contains(
        error_of(R"({"name": "a", "duration": 2, "keys": [{"time": 0, "shot": "wide", "position": [0, 0, 1]}]})"),
        "sequence.shots[0].keys[0]: give either 'shot' or 'position' and 'target'"));
    CHECK(contains(
        error_of(R"({"name": "a", "duration": 2, "keys": [{"time": 0, "position": [0, 0, 1], "target": [0, 0, 1]}]})"),
        "sequence.shots[0].keys[0].target: must differ from position"));
    CHECK(contains(error_of(R"({"name": "a", "duration": 2, "keys": [{"time": 0, "position": [0, 0, 1]}]})"),
                   "sequence.shots[0].keys[0].target: missing required key"));
    CHECK(contains(
        error_of(R"({"name": "a", "duration": 2, "keys": [{"time": 0, "shot": "wide"}], "skinDetailScale": 2})"),
        "sequence.shots[0].skinDetailScale: must be in (0, 1]"));
    CHECK(contains(error_of(R"({"name": "a", "duration": 2, "keys": [{"time": 0, "shot": "wide"}], "fov": 30})"),
                   "sequence.shots[0].fov: unknown key"));
}

TEST_CASE("the default scene's sequence: its shots, and every animated object at rest at t = 0")
{
    const Scene scene =
        load_scene(std::string(MEDUSA_TEST_DATA_DIR) + "/../../scenes/medusa.json", scene_schema(technique_registry()));
    CHECK(scene.sequence.shots.size() >= 5);
    CHECK(scene.sequence.duration() >= 20.0);
    int animated = 0;
    for (const Object& o : scene.objects) {
        INFO("object " << o.name);
        const ObjectPose rest = pose_at(o, 0.0);
        CHECK(rest.transform == o.transform);  // the still shots render the rest pose
        // The mesh's default weights: 0 for the bust's face, {1, 0} for a slithering snake's wave.
        REQUIRE(rest.weights.size() == o.mesh->defaultWeights.size());
        for (size_t k = 0; k < rest.weights.size(); ++k) CHECK(rest.weights[k] == o.mesh->defaultWeights[k]);
        animated += o.animation != nullptr;
    }
    CHECK(animated >= 4);  // the bust's face and the three crystals
    // In the closeup the face moves: some weight of the bust is well away from 0.
    const size_t closeup = 2;
    REQUIRE(scene.sequence.shots[closeup].name == "closeup");
    const auto bust =
        std::find_if(scene.objects.begin(), scene.objects.end(), [](const Object& o) { return o.name == "bust"; });
    REQUIRE(bust != scene.objects.end());
    float largest = 0.0f;
    const SequenceShot& shot = scene.sequence.shots[closeup];
    for (double t = shot.start; t < shot.start + shot.duration; t += 0.1)
        for (float w : pose_at(*bust, t).weights) largest = std::max(largest, std::abs(w));
    CHECK(largest > 0.5f);
    CHECK(shot.options["skinDetailScale"] == 1.0);
}
