// Scene files: every field parsed, the default scene loads, and every kind of mistake is reported
// with the file and the line or key path.
#include <doctest/doctest.h>

#include "test_util.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "engine/image_io.h"
#include "engine/params.h"
#include "engine/scene.h"
#include "passes/registry.h"

namespace fs = std::filesystem;
using namespace medusa;
using namespace medusa::test;

namespace {

// The scene format of the registered techniques (their material types, readers and shot options).
Scene parse_scene(const std::string& text, const fs::path& file)
{
    return medusa::parse_scene(text, file, scene_schema(technique_registry()));
}

Scene load_scene(const fs::path& file)
{
    return medusa::load_scene(file, scene_schema(technique_registry()));
}

// The same format without the techniques' readers: what the parser alone carries.
Scene parse_scene_without_readers(const std::string& text, const fs::path& file)
{
    SceneSchema schema = scene_schema(technique_registry());
    for (MaterialSchema& material : schema.materials) material.validate = nullptr;
    return medusa::parse_scene(text, file, schema);
}

void write_png(const fs::path& file, float value, int channels = 3)
{
    ImageData image;
    image.width = image.height = 2;
    image.channels = channels;
    image.pixels.assign(size_t(4 * channels), value);
    write_image(file, image);
}

const char* kMinimal = R"({"shots": [{"name": "a", "position": [0, 0, 5], "target": [0, 0, 0]}]})";

// A minimal scene with `objects` spliced in.
std::string with_objects(const std::string& objects)
{
    return R"({"shots": [{"name": "a", "position": [0, 0, 5], "target": [0, 0, 0]}], "objects": [)" + objects + "]}";
}

std::string error_of(const std::string& text, const fs::path& file = "scenes/x.json")
{
    return message_of([&] { parse_scene(text, file); });
}

}  // namespace

TEST_CASE("a scene with every field parses to the right values")
{
    TempDir dir("full");
    write_png(dir.path / "normal.png", 0.5f);
    write_png(dir.path / "bumps.png", 0.25f, 3);
    const std::string text = R"({
      "shots": [
        {"name": "wide", "position": [1, 2, 3], "target": [0, 1, 0], "fov": 35},
        {"name": "close", "position": [0, 0, 1], "target": [0, 0, 0], "skinDetailScale": 0.5}
      ],
      "lights": [
        {"type": "directional", "direction": [0, -2, 0], "color": [1, 0.5, 0.25], "intensity": 4, "shadow": true},
        {"type": "spot", "position": [1, 1, 1], "direction": [-1, -1, -1], "cone": 20, "color": [0.5, 0.5, 1], "intensity": 10}
      ],
      "environment": {"type": "sky", "zenith": [0.1, 0.2, 0.3], "horizon": [0.4, 0.5, 0.6], "ground": [0.7, 0.8, 0.9],
                      "sunDirection": [0, 0, 3], "sunIntensity": 12, "intensity": 0.5},
      "objects": [
        {"name": "head", "mesh": {"generator": "sphere", "params": {"radius": 0.5, "segments": 8, "rings": 4}},
         "transform": {"translation": [1, 0, 0], "rotation": [0, 90, 0], "scale": 2},
         "castsShadow": false,
         "material": {"type": "skin", "baseColor": [0.9, 0.8, 0.7], "roughness": 0.35, "specular": 0.03,
                      "baseColorTexture": {"generator": "skin-albedo", "params": {"size": 16}},
                      "normalTexture": "normal.png",
                      "displacement": ["bumps.png", {"generator": "pores", "params": {"size": 8}}],
                      "mmPerUnit": 1000, "mixRatio": 0.5, "profile": {"any": ["thing"]}}},
        {"name": "plain", "mesh": {"generator": "plane"}, "transform": {"scale": [1, 2, 3]}}
      ]
    })";
    // "profile" is no skin key: the parser carries technique parameters as written.
    Scene scene = parse_scene_without_readers(text, dir.path / "s.json");
    CHECK(scene.file == dir.path / "s.json");
    REQUIRE(scene.shots.size() == 2);
    CHECK(scene.shots[0].name == "wide");
    CHECK(scene.shots[0].position == glm::vec3(1, 2, 3));
    CHECK(scene.shots[0].target == glm::vec3(0, 1, 0));
    CHECK(scene.shots[0].fovYDegrees == 35.0f);
    CHECK_FALSE(scene.shots[0].options.contains("skinDetailScale"));
    CHECK(scene.shots[1].fovYDegrees == 40.0f);  // default
    CHECK(scene.shots[1].options["skinDetailScale"] == 0.5);

    REQUIRE(scene.lights.size() == 2);
    CHECK(scene.lights[0].type == LightType::Directional);
    CHECK(scene.lights[0].direction == glm::vec3(0, -1, 0));  // normalized
    CHECK(scene.lights[0].color == glm::vec3(1, 0.5f, 0.25f));
    CHECK(scene.lights[0].intensity == 4.0f);
    CHECK(scene.lights[0].castsShadow);
    CHECK(scene.lights[1].type == LightType::Spot);
    CHECK(scene.lights[1].position == glm::vec3(1, 1, 1));
    CHECK(scene.lights[1].direction.x == doctest::Approx(-1.0 / std::sqrt(3.0)));
    CHECK(scene.lights[1].coneDegrees == 20.0f);
    CHECK_FALSE(scene.lights[1].castsShadow);

    CHECK(scene.environment.kind == EnvironmentKind::Sky);
    CHECK(scene.environment.zenithColor == glm::vec3(0.1f, 0.2f, 0.3f));
    CHECK(scene.environment.horizonColor == glm::vec3(0.4f, 0.5f, 0.6f));
    CHECK(scene.environment.groundColor == glm::vec3(0.7f, 0.8f, 0.9f));
    CHECK(scene.environment.sunDirection == glm::vec3(0, 0, 1));
    CHECK(scene.environment.sunIntensity == 12.0f);
    CHECK(scene.environment.intensity == 0.5f);

    REQUIRE(scene.objects.size() == 2);
    const Object& head = scene.objects[0];
    CHECK(head.name == "head");
    REQUIRE(head.mesh);
    CHECK(head.mesh->boundsMax.y == doctest::Approx(0.5f));
    CHECK_FALSE(head.castsShadow);
    // T * R * S: (1, 0, 0) scaled to (2, 0, 0), turned 90 degrees about Y to (0, 0, -2), moved by (1, 0, 0).
    glm::vec4 p = head.transform * glm::vec4(1, 0, 0, 1);
    CHECK(p.x == doctest::Approx(1.0f));
    CHECK(p.y == doctest::Approx(0.0f).epsilon(1e-6));
    CHECK(p.z == doctest::Approx(-2.0f));
    const Material& m = head.material;
    CHECK(m.type == "skin");
    CHECK(m.baseColor == glm::vec3(0.9f, 0.8f, 0.7f));
    CHECK(m.roughness == 0.35f);
    CHECK(m.specular == 0.03f);
    REQUIRE(m.baseColorTexture);
    CHECK(m.baseColorTexture->width == 16);
    REQUIRE(m.normalTexture);
    CHECK_FALSE(m.normalTexture->srgb);  // normal maps are not sRGB-decoded
    CHECK(m.normalTexture->pixels[0] == doctest::Approx(128 / 255.0));
    REQUIRE(m.displacementTextures.size() == 2);
    CHECK(m.displacementTextures[0]->channels == 1);  // first channel of an RGB file
    CHECK(m.displacementTextures[0]->pixels[0] == doctest::Approx(64 / 255.0));
    CHECK(m.displacementTextures[1]->width == 8);
    CHECK(m.params["mmPerUnit"] == 1000);
    CHECK(m.params["mixRatio"] == 0.5);
    CHECK(m.params["profile"]["any"][0] == "thing");
    CHECK(m.params["roughness"] == 0.35);  // also kept for the technique
    CHECK_FALSE(m.params.contains("type"));
    CHECK_FALSE(m.params.contains("baseColorTexture"));
    const Object& plain = scene.objects[1];
    CHECK(plain.castsShadow);
    CHECK(plain.material.type == "standard");
    CHECK(glm::vec3(plain.transform * glm::vec4(1, 1, 1, 1)) == glm::vec3(1, 2, 3));
}

TEST_CASE("cube and equirect environments load their images")
{
    TempDir dir("env");
    const char* faces[] = {"px.png", "nx.png", "py.png", "ny.png", "pz.png", "nz.png"};
    for (const char* f : faces) write_png(dir.path / f, 0.5f);
    ImageData hdr;
    hdr.width = 4;
    hdr.height = 2;
    hdr.channels = 3;
    hdr.pixels.assign(24, 5.0f);
    write_image(dir.path / "sky.exr", hdr);
    Scene cube = parse_scene(R"({"shots": [{"name": "a", "position": [0,0,1], "target": [0,0,0]}],
        "environment": {"type": "cube", "faces": ["px.png","nx.png","py.png","ny.png","pz.png","nz.png"], "intensity": 2}})",
                             dir.path / "c.json");
    CHECK(cube.environment.kind == EnvironmentKind::CubeFaces);
    CHECK(cube.environment.intensity == 2.0f);
    for (const auto& face : cube.environment.faces) {
        REQUIRE(face);
        CHECK(face->srgb);
        CHECK(face->pixels[0] == doctest::Approx(0.2158).epsilon(0.001));
    }
    Scene equirect = parse_scene(R"({"shots": [{"name": "a", "position": [0,0,1], "target": [0,0,0]}],
        "environment": {"type": "equirect", "image": "sky.exr"}})",
                                 dir.path / "e.json");
    CHECK(equirect.environment.kind == EnvironmentKind::Equirect);
    REQUIRE(equirect.environment.equirect);
    CHECK(equirect.environment.equirect->pixels[0] == doctest::Approx(5.0f));
    std::string msg = error_of(R"({"shots": [{"name": "a", "position": [0,0,1], "target": [0,0,0]}],
        "environment": {"type": "cube", "faces": ["px.png","nx.png","py.png","ny.png","pz.png","gone.png"]}})",
                               dir.path / "c.json");
    CHECK(contains(msg, "environment.faces[5]"));
    CHECK(contains(msg, (dir.path / "gone.png").string()));
    CHECK(contains(error_of(R"({"shots": [{"name": "a", "position": [0,0,1], "target": [0,0,0]}],
        "environment": {"type": "cube", "faces": ["px.png"]}})",
                            dir.path / "c.json"),
                   "expected 6 images"));
}

TEST_CASE("the default scene scenes/medusa.json loads")
{
    const fs::path file = fs::path(MEDUSA_TEST_DATA_DIR) / "../../scenes/medusa.json";
    Scene scene = load_scene(file);
    REQUIRE(scene.shots.size() == 3);
    CHECK(scene.shots[0].name == "wide");
    CHECK_FALSE(scene.shots[0].options.contains("skinDetailScale"));
    CHECK(scene.shots[find_shot(scene, "closeup")].options["skinDetailScale"] == 1.0);
    CHECK(scene.shots[find_shot(scene, "far")].options["skinDetailScale"] == 0.25);
    int skin = 0, boa = 0, crystal = 0;
    for (const Object& o : scene.objects) {
        skin += o.material.type == "skin";
        boa += o.material.type == "boa";
        crystal += o.material.type == "crystal";
        if (o.material.type == "skin") {
            CHECK(o.material.baseColorTexture);
            CHECK(!o.material.displacementTextures.empty());
            CHECK(o.material.params["mmPerUnit"] == 1000);
        }
    }
    CHECK(skin >= 2);
    CHECK(boa == 3);
    CHECK(crystal >= 2);
    REQUIRE(scene.lights.size() == 2);
    CHECK(scene.lights[0].castsShadow);
    CHECK_FALSE(scene.lights[1].castsShadow);
    // The "wide" camera sees every object: the corners of each object's box project inside a
    // 16:9 frame with the 40-degree vertical field of view (the floor extends past the frame).
    const Shot& wide = scene.shots[0];
    const glm::vec3 forward = glm::normalize(wide.target - wide.position);
    const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
    const glm::vec3 up = glm::cross(right, forward);
    const float tanY = std::tan(glm::radians(wide.fovYDegrees / 2.0f)), tanX = tanY * 16.0f / 9.0f;
    for (const Object& o : scene.objects) {
        if (o.name == "floor") continue;
        INFO("object " << o.name);
        for (int corner = 0; corner < 8; ++corner) {
            glm::vec3 local(corner & 1 ? o.mesh->boundsMax.x : o.mesh->boundsMin.x,
                            corner & 2 ? o.mesh->boundsMax.y : o.mesh->boundsMin.y,
                            corner & 4 ? o.mesh->boundsMax.z : o.mesh->boundsMin.z);
            glm::vec3 d = glm::vec3(o.transform * glm::vec4(local, 1.0f)) - wide.position;
            float z = glm::dot(d, forward);
            CHECK(z > 0.0f);
            CHECK(std::abs(glm::dot(d, right)) < z * tanX);
            CHECK(std::abs(glm::dot(d, up)) < z * tanY);
        }
    }
    // The bust is in the middle of the frame.
    const Object& bust =
        *std::find_if(scene.objects.begin(), scene.objects.end(), [](const Object& o) { return o.name == "bust"; });
    const glm::vec3 b = world_bounding_sphere(bust).center - wide.position;
    CHECK(std::abs(glm::dot(b, right)) < 0.05f * glm::dot(b, forward));
}

TEST_CASE("malformed JSON names the file and the line")
{
    const std::string text =
        "{\n  \"shots\": [\n    {\"name\": \"a\",\n     \"position\": [0, 0, 5] \"target\": [0, 0, 0]}\n  ]\n}\n";
    const std::string msg = error_of(text, "scenes/broken.json");
    CHECK(contains(msg, "scenes/broken.json"));
    CHECK(contains(msg, "line 4"));
    CHECK(contains(msg, "scenes/broken.json:4:"));
    CHECK(contains(error_of("{\"shots\": [", "e.json"), "line 1"));
    CHECK(contains(error_of("\n\n\n", "e.json"), "line 4"));
}

TEST_CASE("unknown material type names the key path")
{
    const std::string msg = error_of(with_objects(R"({"name": "a", "mesh": {"generator": "sphere"}},
        {"name": "b", "mesh": {"generator": "sphere"}},
        {"name": "c", "mesh": {"generator": "sphere"}, "material": {"type": "foo"}})"));
    CHECK(
        msg ==
        "scenes/x.json: objects[2].material.type: unknown material type 'foo' (expected skin, boa, crystal, standard)");
}

TEST_CASE("wrong types name the key")
{
    CHECK(contains(error_of(R"({"shots": [{"name": "a", "position": [0,0,5], "target": [0,0,0], "fov": "wide"}]})"),
                   "scenes/x.json: shots[0].fov: expected a number, got string"));
    CHECK(contains(error_of(R"({"shots": [{"name": "a", "position": [0,0], "target": [0,0,0]}]})"),
                   "shots[0].position: expected an array of 3 numbers"));
    CHECK(contains(error_of(R"({"shots": {"name": "a"}})"), "shots: expected an array"));
    CHECK(contains(error_of(with_objects(R"({"name": "a", "mesh": {"generator": "sphere"}, "castsShadow": 1})")),
                   "objects[0].castsShadow: expected true or false"));
    CHECK(contains(
        error_of(with_objects(
            R"({"name": "a", "mesh": {"generator": "sphere"}, "material": {"type": "skin", "displacement": "x.png"}})")),
        "objects[0].material.displacement: expected an array"));
    CHECK(contains(
        error_of(with_objects(R"({"name": "a", "mesh": {"generator": "sphere", "params": {"radius": "big"}}})")),
        "objects[0].mesh.params.radius: expected a number"));
    CHECK(contains(error_of(with_objects(R"({"name": "a", "mesh": {"generator": "cube"}})")),
                   "objects[0].mesh: unknown mesh generator 'cube'"));
}

TEST_CASE("unknown and missing keys are errors")
{
    CHECK(contains(error_of(R"({"shots": [{"name": "a", "position": [0,0,5], "target": [0,0,0], "fovv": 30}]})"),
                   "shots[0].fovv: unknown key"));
    CHECK(contains(error_of(R"({"shots": [{"name": "a", "position": [0,0,5], "target": [0,0,0]}], "light": []})"),
                   "scenes/x.json: light: unknown key"));
    CHECK(contains(error_of(R"({"shots": [{"name": "a", "target": [0,0,0]}]})"),
                   "shots[0].position: missing required key"));
    CHECK(contains(error_of(R"({"objects": []})"), "shots: missing required key"));
    CHECK(contains(error_of(R"({"shots": []})"), "shots: needs at least one shot"));
    CHECK(contains(error_of(R"({"shots": [{"name": "a", "position": [0,0,5], "target": [0,0,0]}],
        "lights": [{"type": "directional", "direction": [0,-1,0], "cone": 10}]})"),
                   "lights[0].cone: unknown key"));
    CHECK(contains(error_of(R"({"shots": [{"name": "a", "position": [0,0,5], "target": [0,0,0]}],
        "lights": [{"type": "spot", "direction": [0,-1,0]}]})"),
                   "lights[0].position: missing required key"));
    CHECK(contains(
        error_of(with_objects(
            R"({"name": "a", "mesh": {"generator": "sphere"}, "material": {"type": "standard", "roughnes": 0.5}})")),
        "objects[0].material.roughnes: unknown key"));
    CHECK(contains(
        error_of(with_objects(R"({"name": "a", "mesh": {"generator": "sphere"}, "transform": {"rotate": [0,0,0]}})")),
        "objects[0].transform.rotate: unknown key"));
    CHECK(contains(error_of(with_objects(R"({"mesh": {"generator": "sphere"}})")),
                   "objects[0].name: missing required key"));
    CHECK(contains(
        error_of(with_objects(
            R"({"name": "a", "mesh": {"generator": "sphere"}}, {"name": "a", "mesh": {"generator": "plane"}})")),
        "objects[1].name: duplicate object name 'a'"));
}

TEST_CASE("skinDetailScale must be in (0, 1]")
{
    for (const char* bad : {"0", "1.5", "-0.2"}) {
        const std::string msg = error_of(
            std::string(R"({"shots": [{"name": "a", "position": [0,0,5], "target": [0,0,0], "skinDetailScale": )") +
            bad + "}]}");
        CHECK(contains(msg, "shots[0].skinDetailScale: must be in (0, 1]"));
    }
    CHECK_NOTHROW(parse_scene(
        R"({"shots": [{"name": "a", "position": [0,0,5], "target": [0,0,0], "skinDetailScale": 1}]})", "x.json"));
}

TEST_CASE("missing files are named")
{
    TempDir dir("missing");
    const fs::path scene = dir.path / "nothing.json";
    std::string msg = message_of([&] { load_scene(scene); });
    CHECK(contains(msg, scene.string()));
    CHECK(contains(msg, "not found"));
    msg = error_of(with_objects(R"({"name": "head", "mesh": {"gltf": "models/head.glb"}})"), dir.path / "s.json");
    CHECK(contains(msg, "objects[0].mesh.gltf"));
    CHECK(contains(msg, (dir.path / "models/head.glb").string()));
    msg = error_of(
        with_objects(
            R"({"name": "a", "mesh": {"generator": "sphere"}, "material": {"type": "skin", "baseColorTexture": "albedo.png"}})"),
        dir.path / "s.json");
    CHECK(contains(msg, "objects[0].material.baseColorTexture"));
    CHECK(contains(msg, (dir.path / "albedo.png").string()));
}

TEST_CASE("a glTF object: one Object per primitive, transforms multiplied, material overridden but textures kept")
{
    const fs::path data = MEDUSA_TEST_DATA_DIR;
    Scene scene = parse_scene(
        with_objects(R"({"name": "tri", "mesh": {"gltf": "triangle.gltf"}, "transform": {"translation": [5, 0, 0]}},
        {"name": "tri2", "mesh": {"gltf": "triangle.gltf"}, "material": {"type": "crystal", "ior": 1.7}})"),
        data / "s.json");
    REQUIRE(scene.objects.size() == 2);
    CHECK(scene.objects[0].name == "tri/triangle");
    CHECK(glm::vec3(scene.objects[0].transform[3]) == glm::vec3(5, 1, 0));  // scene translation * node translation
    CHECK(scene.objects[0].material.type == "standard");
    CHECK(scene.objects[0].material.baseColor.x == doctest::Approx(0.8f));  // the glTF's own colour
    CHECK(scene.objects[1].material.type == "crystal");
    CHECK(scene.objects[1].material.params["ior"] == 1.7);
    CHECK(scene.objects[1].material.baseColor.x == doctest::Approx(0.8f));  // not given: kept
    CHECK(scene.objects[0].mesh == scene.objects[1].mesh);                  // loaded once
}

TEST_CASE("load_scene on a glTF file frames it with a default shot, key light and sky")
{
    Scene scene = load_scene(fs::path(MEDUSA_TEST_DATA_DIR) / "triangle.gltf");
    REQUIRE(scene.objects.size() == 1);
    REQUIRE(scene.shots.size() == 1);
    CHECK(scene.shots[0].name == "default");
    const Sphere s = world_bounding_sphere(scene.objects[0]);
    CHECK(scene.shots[0].target == s.center);
    CHECK(scene.shots[0].position.z > s.center.z);
    CHECK(glm::length(scene.shots[0].position - s.center) * std::sin(glm::radians(scene.shots[0].fovYDegrees / 2)) ==
          doctest::Approx(s.radius));
    REQUIRE(scene.lights.size() == 1);
    CHECK(scene.lights[0].castsShadow);
    CHECK(scene.lights[0].direction.y < 0.0f);
    CHECK(scene.environment.kind == EnvironmentKind::Sky);
}

TEST_CASE("find_shot by name, by index, and a bad one")
{
    Scene scene = parse_scene(R"({"shots": [{"name": "wide", "position": [0,0,5], "target": [0,0,0]},
                                            {"name": "close", "position": [0,0,1], "target": [0,0,0]}]})",
                              "s.json");
    CHECK(find_shot(scene, "close") == 1);
    CHECK(find_shot(scene, "0") == 0);
    CHECK(find_shot(scene, "1") == 1);
    const std::string msg = message_of([&] { find_shot(scene, "2"); });
    CHECK(contains(msg, "'wide'"));
    CHECK(contains(msg, "'close'"));
    CHECK_THROWS_AS(find_shot(scene, "closeup"), InputError);
    CHECK_THROWS_AS(find_shot(scene, "-1"), InputError);
}

TEST_CASE("world_bounding_sphere of a scaled, translated sphere")
{
    Scene scene = parse_scene(with_objects(R"({"name": "s", "mesh": {"generator": "sphere", "params": {"radius": 1}},
        "transform": {"translation": [1, 2, 3], "scale": [1, 3, 2]}})"),
                              "s.json");
    const Sphere s = world_bounding_sphere(scene.objects[0]);
    CHECK(s.center.x == doctest::Approx(1.0f));
    CHECK(s.center.y == doctest::Approx(2.0f));
    CHECK(s.center.z == doctest::Approx(3.0f));
    CHECK(s.radius == doctest::Approx(std::sqrt(3.0f) * 3.0f).epsilon(1e-3));  // half diagonal * largest scale
}

TEST_CASE("parse_scene of kMinimal has defaults")
{
    Scene scene = parse_scene(kMinimal, "m.json");
    CHECK(scene.lights.empty());
    CHECK(scene.objects.empty());
    CHECK(scene.environment.kind == EnvironmentKind::Sky);
}

TEST_CASE("$ASSETS/ paths: MEDUSA_ASSETS, then ../assets, then ../../shared/assets from the scene")
{
    TempDir dir("assets");
    const fs::path scene = dir.path / "repo" / "scenes" / "s.json";
    const std::string text = with_objects(R"({"name": "t", "mesh": {"gltf": "$ASSETS/t/triangle.gltf"}})");
    unsetenv("MEDUSA_ASSETS");
    std::string msg = error_of(text, scene);
    CHECK(contains(msg, "objects[0].mesh.gltf"));
    CHECK(contains(msg, (dir.path / "repo" / "assets" / "t" / "triangle.gltf").string()));
    CHECK(contains(msg, (dir.path / "shared" / "assets" / "t" / "triangle.gltf").string()));

    const fs::path source = fs::path(MEDUSA_TEST_DATA_DIR) / "triangle.gltf";
    for (const fs::path& folder : {dir.path / "shared" / "assets" / "t", dir.path / "repo" / "assets" / "t"}) {
        fs::create_directories(folder);
        fs::copy_file(source, folder / "triangle.gltf");
        CHECK(parse_scene(text, scene).objects.size() == 1);
    }
    setenv("MEDUSA_ASSETS", (dir.path / "elsewhere").c_str(), 1);
    msg = error_of(text, scene);
    unsetenv("MEDUSA_ASSETS");
    CHECK(msg == "(no InputError thrown)");  // MEDUSA_ASSETS lacks it: ../assets still has it
}
