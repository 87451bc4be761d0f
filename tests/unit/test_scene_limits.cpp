// Hostile scene files: nesting, numbers out of range, long values, and the geometry that must stay
// well defined (a camera looking straight down, a mirrored object).
#include <doctest/doctest.h>

#include "test_util.h"

#include <cmath>
#include <string>

#include <glm/gtc/matrix_inverse.hpp>

#include "engine/camera.h"
#include "engine/json_limits.h"
#include "engine/params.h"
#include "engine/scene.h"
#include "passes/registry.h"

using namespace medusa;
using namespace medusa::test;

namespace {

std::string error_of(const std::string& text)
{
    return message_of([&] { parse_scene(text, "scenes/x.json", scene_schema(technique_registry())); });
}

std::string nested(int depth)
{
    return std::string(size_t(depth), '[') + "1" + std::string(size_t(depth), ']');
}

std::string shot_at(const std::string& position)
{
    return R"({"shots": [{"name": "a", "position": )" + position + R"(, "target": [0, 0, 0]}]})";
}

}  // namespace

TEST_CASE("JSON nested deeper than 64 levels is rejected with the line, column and key path")
{
    CHECK_NOTHROW(check_json_limits(nested(kMaxJsonDepth), "x.json"));
    const std::string msg = message_of([] { check_json_limits(nested(kMaxJsonDepth + 1), "x.json"); });
    CHECK(msg == "x.json:1:65: [0][0][0][0][0][0][0][0][0][0]...: nested deeper than 64 levels");
    const std::string deep = error_of(shot_at(nested(100000)));
    CHECK(contains(deep, "scenes/x.json:1:"));
    CHECK(contains(deep, ": shots[0].position[0][0]"));
    CHECK(contains(deep, "nested deeper than 64 levels"));
    CHECK(contains(message_of([] { check_json_limits("{\"\": " + nested(kMaxJsonDepth), "x.json"); }),
                   "x.json:1:69: [0][0][0][0][0][0][0][0][0]...: nested"));
    // Brackets in strings and comments do not count.
    CHECK_NOTHROW(check_json_limits("{\"a\": \"" + std::string(100, '[') + "\" /* [[[[ */}", "x.json"));
}

TEST_CASE("a number literal a double cannot hold is reported with its line and column")
{
    const std::string msg = error_of("{\"shots\": [{\"name\": \"a\",\n \"position\": [0, 0, 3], \"target\": [0, 0, 0], "
                                     "\"fov\": 1e400}]}");
    CHECK(msg == "scenes/x.json:2:53: shots[0].fov: number out of range: 1e400");
    CHECK_NOTHROW(check_json_limits("[1e-400, 1e308, -1e308, 18446744073709551616]", "x.json"));
}

TEST_CASE("numbers that reach the GPU are finite and bounded")
{
    CHECK(contains(error_of(shot_at("[0, 0, 1e38]")),
                   "shots[0].position: expected an array of 3 numbers in [-1e+06, 1e+06], got [0, 0, 1e+38]"));
    CHECK(contains(error_of(R"({"shots": [{"name": "a", "position": [0,0,3], "target": [0,0,0]}],
        "lights": [{"type": "directional", "direction": [0, -1, 0], "intensity": 1e300}]})"),
                   "lights[0].intensity: expected a number in [0, 1e+06], got 1e+300"));
}

TEST_CASE("integers are reported as written")
{
    const std::string msg = error_of(R"({"shots": [{"name": "a", "position": [0,0,3], "target": [0,0,0]}],
        "objects": [{"name": "x", "mesh": {"generator": "sphere", "params": {"segments": 18446744073709551615}}}]})");
    CHECK(contains(msg, "objects[0].mesh.params.segments: expected a whole number in [3, "));
    CHECK(contains(msg, "got 18446744073709551615"));
}

TEST_CASE("abbreviated() shows a bounded prefix of a long value")
{
    nlohmann::json big = nlohmann::json::array();
    for (int i = 0; i < 100000; ++i) big.push_back(i);
    const std::string text = abbreviated(big);
    CHECK(text.size() < 80);
    CHECK(contains(text, "[0, 1, 2, "));
    CHECK(contains(text, "more)]"));
    CHECK(abbreviated(nlohmann::json(std::string(100000, 'a'))).size() < 100);
    CHECK(abbreviated(nlohmann::json::parse("[[[[[[1]]]]]]")) == "[[[[[...]]]]]");
    CHECK(abbreviated(nlohmann::json::parse(R"({"a": 1})")) == R"({"a": 1})");
    CHECK(abbreviated(nlohmann::json(18446744073709551615ull)) == "18446744073709551615");
}

TEST_CASE("a camera looking straight down or up has a finite view that looks where asked")
{
    for (const float sign : {-1.0f, 1.0f}) {
        Shot shot;
        shot.position = glm::vec3(1.0f, 2.0f, 3.0f);
        shot.target = shot.position + glm::vec3(0.0f, 5.0f * sign, 0.0f);
        const glm::mat4 view = Camera::from_shot(shot).view();
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) REQUIRE(std::isfinite(view[c][r]));
        const glm::vec3 target = glm::vec3(view * glm::vec4(shot.target, 1.0f));
        CHECK(target.x == doctest::Approx(0.0f).epsilon(1e-5));
        CHECK(target.y == doctest::Approx(0.0f).epsilon(1e-5));
        CHECK(target.z == doctest::Approx(-5.0f));
        // Looking down, the top of the image is -Z; looking up, +Z.
        const glm::vec3 ahead = glm::vec3(view * glm::vec4(shot.target + glm::vec3(0, 0, sign), 1.0f));
        CHECK(ahead.y > 0.5f);
    }
}

TEST_CASE("a mirrored object's triangles still face outward and its bitangents follow the mirror")
{
    const Scene scene = parse_scene(R"({"shots": [{"name": "a", "position": [0,0,3], "target": [0,0,0]}],
        "objects": [{"name": "m", "mesh": {"generator": "sphere", "params": {"segments": 16, "rings": 8}},
                     "transform": {"scale": [-1, 1, 1], "rotation": [10, 20, 30]}},
                    {"name": "plain", "mesh": {"generator": "sphere", "params": {"segments": 16, "rings": 8}},
                     "transform": {"rotation": [10, 20, 30]}}]})",
                                    "scenes/x.json", scene_schema(technique_registry()));
    REQUIRE(scene.objects.size() == 2);
    const Object& mirrored = scene.objects[0];
    const Object& plain = scene.objects[1];
    CHECK(mirrored.mesh != plain.mesh);
    const glm::mat4 M = mirrored.transform;
    const glm::mat3 N = glm::inverseTranspose(glm::mat3(M));
    const MeshData& mesh = *mirrored.mesh;
    size_t outward = 0, triangles = 0;
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        const Vertex& a = mesh.vertices[mesh.indices[i]];
        const Vertex& b = mesh.vertices[mesh.indices[i + 1]];
        const Vertex& c = mesh.vertices[mesh.indices[i + 2]];
        const glm::vec3 pa(M * glm::vec4(a.position, 1)), pb(M * glm::vec4(b.position, 1)),
            pc(M * glm::vec4(c.position, 1));
        const glm::vec3 winding = glm::cross(pb - pa, pc - pa);
        if (glm::length(winding) < 1e-7f) continue;  // degenerate at the poles
        ++triangles;
        if (glm::dot(winding, N * (a.normal + b.normal + c.normal)) > 0.0f) ++outward;
    }
    CHECK(triangles > 100);
    CHECK(outward == triangles);
    // The shader's bitangent cross(N n, M t) * w is the mirror of the object-space bitangent.
    for (size_t i = 0; i < mesh.vertices.size(); i += 7) {
        const Vertex& v = mesh.vertices[i];
        const glm::vec3 t = glm::mat3(M) * glm::vec3(v.tangent);
        const glm::vec3 shaded = glm::cross(glm::normalize(N * v.normal), t) * v.tangent.w;
        const Vertex& original = plain.mesh->vertices[i];
        const glm::vec3 wanted =
            glm::mat3(M) * (glm::cross(original.normal, glm::vec3(original.tangent)) * original.tangent.w);
        if (glm::length(wanted) < 1e-4f) continue;
        CHECK(glm::dot(shaded, wanted) > 0.0f);
    }
}
