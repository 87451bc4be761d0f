// glTF loading: small files written here (JSON with a base64 buffer, or .glb), good and broken.
#include <doctest/doctest.h>

#include "test_util.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <unistd.h>

#include "image_io.h"
#include "scene.h"
#include "../head_asset.h"

namespace fs = std::filesystem;
using namespace medusa;
using namespace medusa::test;
using nlohmann::json;

namespace {

std::string base64(const std::vector<uint8_t>& data)
{
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < data.size(); i += 3) {
        uint32_t n = uint32_t(data[i]) << 16;
        if (i + 1 < data.size()) n |= uint32_t(data[i + 1]) << 8;
        if (i + 2 < data.size()) n |= data[i + 2];
        out += table[(n >> 18) & 63];
        out += table[(n >> 12) & 63];
        out += i + 1 < data.size() ? table[(n >> 6) & 63] : '=';
        out += i + 2 < data.size() ? table[n & 63] : '=';
    }
    return out;
}

std::vector<uint8_t> read_bytes(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

constexpr int kFloat = 5126, kUShort = 5123;

// Builds a glTF document with one binary buffer.
struct GltfBuilder {
    std::vector<uint8_t> bin;
    json doc = {{"asset", {{"version", "2.0"}}}, {"bufferViews", json::array()}, {"accessors", json::array()}};

    template <typename T>
    int view(const std::vector<T>& data, int stride = 0)
    {
        while (bin.size() % 4) bin.push_back(0);
        json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", data.size() * sizeof(T)}};
        if (stride) v["byteStride"] = stride;
        const auto* bytes = reinterpret_cast<const uint8_t*>(data.data());
        bin.insert(bin.end(), bytes, bytes + data.size() * sizeof(T));
        doc["bufferViews"].push_back(v);
        return int(doc["bufferViews"].size()) - 1;
    }
    int accessor(int view, int componentType, int count, const char* type, size_t offset = 0, bool normalized = false)
    {
        json a = {{"bufferView", view},
                  {"componentType", componentType},
                  {"count", count},
                  {"type", type},
                  {"byteOffset", offset}};
        if (normalized) a["normalized"] = true;
        doc["accessors"].push_back(a);
        return int(doc["accessors"].size()) - 1;
    }
    // One mesh with one primitive, on one node.
    void mesh(const json& attributes, int indices, const json& node = json::object())
    {
        json prim = {{"attributes", attributes}, {"mode", 4}};
        if (indices >= 0) prim["indices"] = indices;
        if (doc.contains("materials")) prim["material"] = 0;
        doc["meshes"] = json::array({{{"name", "tri"}, {"primitives", json::array({prim})}}});
        json n = node;
        n["mesh"] = 0;
        doc["nodes"] = json::array({n});
        doc["scenes"] = json::array({{{"nodes", json::array({0})}}});
        doc["scene"] = 0;
    }
    std::string gltf() const
    {
        json d = doc;
        d["buffers"] =
            json::array({{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}});
        return d.dump(1);
    }
    std::vector<uint8_t> glb() const
    {
        json d = doc;
        d["buffers"] = json::array({{{"byteLength", bin.size()}}});
        std::string text = d.dump();
        while (text.size() % 4) text += ' ';
        std::vector<uint8_t> body = bin;
        while (body.size() % 4) body.push_back(0);
        std::vector<uint8_t> out;
        auto u32 = [&](uint32_t v) {
            for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
        };
        u32(0x46546C67);  // "glTF"
        u32(2);
        u32(uint32_t(12 + 8 + text.size() + 8 + body.size()));
        u32(uint32_t(text.size()));
        u32(0x4E4F534A);  // "JSON"
        out.insert(out.end(), text.begin(), text.end());
        u32(uint32_t(body.size()));
        u32(0x004E4942);  // "BIN"
        out.insert(out.end(), body.begin(), body.end());
        return out;
    }
};

// A right triangle in the XY plane facing +Z, UVs laid like an image (v down).
GltfBuilder triangle(bool normals = true, bool uvs = true)
{
    GltfBuilder b;
    json attributes;
    int p = b.view(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
    attributes["POSITION"] = b.accessor(p, kFloat, 3, "VEC3");
    b.doc["accessors"][0]["min"] = {0, 0, 0};
    b.doc["accessors"][0]["max"] = {1, 1, 0};
    if (normals)
        attributes["NORMAL"] = b.accessor(b.view(std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1}), kFloat, 3, "VEC3");
    if (uvs) attributes["TEXCOORD_0"] = b.accessor(b.view(std::vector<float>{0, 1, 1, 1, 0, 0}), kFloat, 3, "VEC2");
    int indices = b.accessor(b.view(std::vector<uint16_t>{0, 1, 2}), kUShort, 3, "SCALAR");
    b.mesh(attributes, indices);
    return b;
}

fs::path write_text(const fs::path& file, const std::string& text)
{
    std::ofstream(file, std::ios::binary) << text;
    return file;
}

}  // namespace

TEST_CASE("a triangle with normals and UVs loads, tangents generated")
{
    TempDir dir("triangle");
    GltfBuilder b = triangle();
    b.doc["materials"] = json::array(
        {{{"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 0.25, 1.0, 1.0}}, {"roughnessFactor", 0.3}}}}});
    b.mesh(b.doc["meshes"][0]["primitives"][0]["attributes"], 3);
    auto objects = load_gltf(write_text(dir.path / "tri.gltf", b.gltf()));
    REQUIRE(objects.size() == 1);
    const Object& o = objects[0];
    CHECK(o.name == "tri");
    REQUIRE(o.mesh);
    REQUIRE(o.mesh->vertices.size() == 3);
    CHECK(o.mesh->indices == std::vector<uint32_t>{0, 1, 2});
    CHECK(o.mesh->vertices[1].position == glm::vec3(1, 0, 0));
    CHECK(o.mesh->vertices[2].normal == glm::vec3(0, 0, 1));
    CHECK(o.mesh->vertices[0].uv == glm::vec2(0, 1));  // kept as glTF gives it, not flipped
    CHECK(o.mesh->vertices[2].uv == glm::vec2(0, 0));
    for (const Vertex& v : o.mesh->vertices) {
        CHECK(v.tangent.x == doctest::Approx(1.0f));
        CHECK(v.tangent.y == doctest::Approx(0.0f).epsilon(1e-6));
        CHECK(v.tangent.w == 1.0f);
    }
    CHECK(o.mesh->boundsMax == glm::vec3(1, 1, 0));
    CHECK(o.transform == glm::mat4(1.0f));
    CHECK(o.material.baseColor == glm::vec3(0.5f, 0.25f, 1.0f));
    CHECK(o.material.roughness == doctest::Approx(0.3f));
    CHECK_FALSE(o.material.baseColorTexture);
}

TEST_CASE("interleaved attributes (byteStride), normalized UVs, no indices, given tangents")
{
    TempDir dir("interleaved");
    GltfBuilder b;
    // position xyz + normal xyz per vertex, 24-byte stride
    int pn = b.view(std::vector<float>{0, 0, 0, 0, 0, 1, 2, 0, 0, 0, 0, 1, 0, 2, 0, 0, 0, 1}, 24);
    int uv = b.view(std::vector<uint16_t>{0, 65535, 65535, 65535, 0, 0});
    int tangent = b.view(std::vector<float>{0, 1, 0, -1, 0, 1, 0, -1, 0, 1, 0, -1});
    json attributes = {{"POSITION", b.accessor(pn, kFloat, 3, "VEC3", 0)},
                       {"NORMAL", b.accessor(pn, kFloat, 3, "VEC3", 12)},
                       {"TEXCOORD_0", b.accessor(uv, kUShort, 3, "VEC2", 0, true)},
                       {"TANGENT", b.accessor(tangent, kFloat, 3, "VEC4")}};
    b.mesh(attributes, -1);
    auto objects = load_gltf(write_text(dir.path / "i.gltf", b.gltf()));
    REQUIRE(objects.size() == 1);
    const MeshData& m = *objects[0].mesh;
    CHECK(m.indices == std::vector<uint32_t>{0, 1, 2});
    CHECK(m.vertices[1].position == glm::vec3(2, 0, 0));
    CHECK(m.vertices[2].position == glm::vec3(0, 2, 0));
    CHECK(m.vertices[1].normal == glm::vec3(0, 0, 1));
    CHECK(m.vertices[1].uv == glm::vec2(1, 1));
    CHECK(m.vertices[0].tangent == glm::vec4(0, 1, 0, -1));  // given tangents are kept
}

TEST_CASE("node transforms are applied down the hierarchy")
{
    TempDir dir("nodes");
    GltfBuilder b = triangle();
    b.doc["nodes"] = json::array({{{"translation", {1, 2, 3}}, {"scale", {2, 2, 2}}, {"children", {1}}},
                                  {{"mesh", 0}, {"rotation", {0, 0.7071068, 0, 0.7071068}}}});
    auto objects = load_gltf(write_text(dir.path / "n.gltf", b.gltf()));
    REQUIRE(objects.size() == 1);
    // (1,0,0) rotated 90 degrees about Y -> (0,0,-1), scaled by 2, moved by (1,2,3).
    glm::vec4 p = objects[0].transform * glm::vec4(1, 0, 0, 1);
    CHECK(p.x == doctest::Approx(1.0f));
    CHECK(p.y == doctest::Approx(2.0f));
    CHECK(p.z == doctest::Approx(1.0f));
    Sphere s = world_bounding_sphere(objects[0]);
    CHECK(s.radius == doctest::Approx(std::sqrt(2.0f)));  // half diagonal sqrt(2)/2, scale 2
}

TEST_CASE("a primitive without NORMAL or TEXCOORD_0 fails naming the file and the attribute")
{
    TempDir dir("missing-attributes");
    const fs::path noNormal = write_text(dir.path / "no-normal.gltf", triangle(false, true).gltf());
    std::string msg = message_of([&] { load_gltf(noNormal); });
    CHECK(contains(msg, noNormal.string()));
    CHECK(contains(msg, "mesh 'tri' primitive 0 has no NORMAL attribute (required)"));
    const fs::path noUv = write_text(dir.path / "no-uv.gltf", triangle(true, false).gltf());
    msg = message_of([&] { load_gltf(noUv); });
    CHECK(contains(msg, noUv.string()));
    CHECK(contains(msg, "TEXCOORD_0"));
}

TEST_CASE("a .glb loads; a truncated one fails naming the file")
{
    TempDir dir("glb");
    std::vector<uint8_t> glb = triangle().glb();
    const fs::path good = dir.path / "tri.glb";
    std::ofstream(good, std::ios::binary).write(reinterpret_cast<const char*>(glb.data()), long(glb.size()));
    auto objects = load_gltf(good);
    REQUIRE(objects.size() == 1);
    CHECK(objects[0].mesh->vertices.size() == 3);
    const fs::path cut = dir.path / "cut.glb";
    std::ofstream(cut, std::ios::binary).write(reinterpret_cast<const char*>(glb.data()), long(glb.size() / 2));
    std::string msg = message_of([&] { load_gltf(cut); });
    CHECK(contains(msg, cut.string()));
    const fs::path missing = dir.path / "missing.glb";
    msg = message_of([&] { load_gltf(missing); });
    CHECK(contains(msg, missing.string()));
    CHECK(contains(msg, "not found"));
}

TEST_CASE("textures: embedded PNG decoded as sRGB, a text file or a missing file as texture fails naming it")
{
    TempDir dir("textures");
    // A 2x1 PNG: sRGB 128 and 255.
    ImageData png;
    png.width = 2;
    png.height = 1;
    png.channels = 3;
    png.pixels = {128 / 255.0f, 128 / 255.0f, 128 / 255.0f, 1, 1, 1};
    write_image(dir.path / "t.png", png);
    GltfBuilder b = triangle();
    b.doc["images"] = json::array({{{"uri", "data:image/png;base64," + base64(read_bytes(dir.path / "t.png"))}}});
    b.doc["textures"] = json::array({{{"source", 0}}});
    b.doc["materials"] = json::array(
        {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}, {"normalTexture", {{"index", 0}}}}});
    b.mesh(b.doc["meshes"][0]["primitives"][0]["attributes"], 3);
    auto objects = load_gltf(write_text(dir.path / "embedded.gltf", b.gltf()));
    REQUIRE(objects.size() == 1);
    auto colour = objects[0].material.baseColorTexture;
    auto normal = objects[0].material.normalTexture;
    REQUIRE(colour);
    REQUIRE(normal);
    CHECK(colour->width == 2);
    CHECK(colour->srgb);
    CHECK(colour->pixels[0] == doctest::Approx(0.2158).epsilon(0.001));
    CHECK_FALSE(normal->srgb);
    CHECK(normal->pixels[0] == doctest::Approx(128 / 255.0));

    // The same image by uri loads too.
    b.doc["images"] = json::array({{{"uri", "t.png"}}});
    objects = load_gltf(write_text(dir.path / "by-uri.gltf", b.gltf()));
    REQUIRE(objects[0].material.baseColorTexture);
    CHECK(objects[0].material.baseColorTexture->pixels[3] == doctest::Approx(1.0f));

    write_text(dir.path / "notes.png", "not an image at all\n");
    b.doc["images"] = json::array({{{"uri", "notes.png"}}});
    const fs::path bad = write_text(dir.path / "text-texture.gltf", b.gltf());
    std::string msg = message_of([&] { load_gltf(bad); });
    CHECK(contains(msg, "notes.png"));

    b.doc["images"] = json::array({{{"uri", "gone.png"}}});
    const fs::path gone = write_text(dir.path / "missing-texture.gltf", b.gltf());
    msg = message_of([&] { load_gltf(gone); });
    CHECK(contains(msg, (dir.path / "gone.png").string()));
}

TEST_CASE("KHR_materials_ior and KHR_materials_volume go into params")
{
    TempDir dir("ior");
    GltfBuilder b = triangle();
    b.doc["extensionsUsed"] = {"KHR_materials_ior", "KHR_materials_volume"};
    b.doc["materials"] = json::array(
        {{{"extensions",
           {{"KHR_materials_ior", {{"ior", 2.4}}},
            {"KHR_materials_volume", {{"attenuationColor", {0.5, 0.8, 1.0}}, {"attenuationDistance", 0.25}}}}}}});
    b.mesh(b.doc["meshes"][0]["primitives"][0]["attributes"], 3);
    auto objects = load_gltf(write_text(dir.path / "ior.gltf", b.gltf()));
    const json& params = objects[0].material.params;
    CHECK(params["ior"].get<double>() == doctest::Approx(2.4));
    CHECK(params["attenuationColor"][1].get<double>() == doctest::Approx(0.8));
    CHECK(params["attenuationDistance"].get<double>() == doctest::Approx(0.25));
}

TEST_CASE("non-triangle primitives are rejected")
{
    TempDir dir("lines");
    GltfBuilder b = triangle();
    b.doc["meshes"][0]["primitives"][0]["mode"] = 1;
    std::string msg = message_of([&] { load_gltf(write_text(dir.path / "lines.gltf", b.gltf())); });
    CHECK(contains(msg, "only triangles"));
}

TEST_CASE("LeePerrySmith.glb loads")
{
    const fs::path file = lee_perry_smith_glb();
    if (file.empty()) {
        MESSAGE(lee_perry_smith_absent());
        return;
    }
    auto objects = load_gltf(file);
    REQUIRE(!objects.empty());
    size_t vertices = 0, triangles = 0;
    for (const Object& o : objects) {
        vertices += o.mesh->vertices.size();
        triangles += o.mesh->indices.size() / 3;
        for (const Vertex& v : o.mesh->vertices) REQUIRE(std::abs(glm::length(glm::vec3(v.tangent)) - 1.0f) < 1e-3f);
    }
    MESSAGE("LeePerrySmith.glb: " << objects.size() << " primitives, " << vertices << " vertices, " << triangles
                                  << " triangles");
    CHECK(vertices == 9279);
    CHECK(triangles == 17684);
}

TEST_CASE("an empty primitive is skipped and the others load; a file of empty primitives fails")
{
    TempDir dir("empty-primitive");
    GltfBuilder b = triangle();
    json empty = b.doc["meshes"][0]["primitives"][0];
    const int none = b.accessor(0, kFloat, 0, "VEC3");
    empty["attributes"] = {{"POSITION", none}, {"NORMAL", none}, {"TEXCOORD_0", b.accessor(2, kFloat, 0, "VEC2")}};
    empty.erase("indices");
    b.doc["meshes"][0]["primitives"].push_back(empty);
    const auto objects = load_gltf(write_text(dir.path / "mixed.gltf", b.gltf()));
    REQUIRE(objects.size() == 1);
    CHECK(objects[0].mesh->indices.size() == 3);

    b.doc["meshes"][0]["primitives"].erase(0);
    const fs::path onlyEmpty = write_text(dir.path / "empty.gltf", b.gltf());
    const std::string msg = message_of([&] { load_gltf(onlyEmpty); });
    CHECK(contains(msg, onlyEmpty.string()));
    CHECK(contains(msg, "every primitive is empty (1 skipped)"));
}

TEST_CASE("an accessor claiming more elements than its bufferView holds fails before allocating")
{
    TempDir dir("huge-count");
    GltfBuilder b = triangle();
    b.doc["accessors"][0]["count"] = 1000000000000LL;  // 12 TB: would be std::bad_alloc if allocated first
    const fs::path file = write_text(dir.path / "huge.gltf", b.gltf());
    const std::string msg = message_of([&] { load_gltf(file); });
    CHECK(contains(msg, file.string()));
    CHECK(contains(msg, "mesh 'tri' primitive 0 POSITION: accessor 0 claims 1000000000000 elements of 12 bytes"));
    CHECK(contains(msg, "bufferView 0 holds 36"));
}

TEST_CASE("a buffer uri leaving the glTF's folder is refused although the file exists")
{
    TempDir dir("confined");
    GltfBuilder b = triangle();
    fs::create_directories(dir.path / "sub");
    std::ofstream(dir.path / "data.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(b.bin.data()), long(b.bin.size()));
    json d = json::parse(b.gltf());
    d["buffers"][0]["uri"] = "../data.bin";
    const fs::path file = write_text(dir.path / "sub" / "tri.gltf", d.dump());
    std::string msg = message_of([&] { load_gltf(file); });
    CHECK(contains(msg, file.string() + ": uri '../data.bin' leaves the glTF's folder; references are confined to it"));

    // The same buffer beside the glTF loads.
    fs::copy_file(dir.path / "data.bin", dir.path / "sub" / "data.bin");
    d["buffers"][0]["uri"] = "data.bin";
    CHECK(load_gltf(write_text(dir.path / "sub" / "tri.gltf", d.dump())).size() == 1);
}

TEST_CASE("a buffer uri through a link out of the glTF's folder is refused")
{
    TempDir dir("confined-link");
    GltfBuilder b = triangle();
    fs::create_directories(dir.path / "sub");
    std::ofstream(dir.path / "data.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(b.bin.data()), long(b.bin.size()));
    fs::create_symlink(dir.path / "data.bin", dir.path / "sub" / "link.bin");
    json d = json::parse(b.gltf());
    d["buffers"][0]["uri"] = "link.bin";
    const fs::path file = write_text(dir.path / "sub" / "tri.gltf", d.dump());
    const std::string msg = message_of([&] { load_gltf(file); });
    CHECK(contains(msg, file.string() + ": uri 'link.bin' resolves outside the glTF's folder (through a link)"));
}

namespace {

// The triangle (node 1, under a translated node 0) with one morph target that lifts vertex 1 by
// 0.5 in z and moves vertex 2 by (0.1, 0.2, 0); mesh weights and target names given.
GltfBuilder morphing_triangle()
{
    GltfBuilder b = triangle();
    const int offsets = b.accessor(b.view(std::vector<float>{0, 0, 0, 0, 0, 0.5f, 0.1f, 0.2f, 0}), kFloat, 3, "VEC3");
    const int normals = b.accessor(b.view(std::vector<float>{0, 0, 0, 0, -0.5f, 0, 0, 0, 0}), kFloat, 3, "VEC3");
    json& mesh = b.doc["meshes"][0];
    mesh["primitives"][0]["targets"] = json::array({{{"POSITION", offsets}, {"NORMAL", normals}}});
    mesh["weights"] = {0.25};
    mesh["extras"] = {{"targetNames", {"lift"}}};
    b.doc["nodes"] = json::array({{{"translation", {1, 0, 0}}, {"children", {1}}}, {{"mesh", 0}}});
    return b;
}

// Animation 0: the weight of node 1's target 0 -> 1 -> 0 over 0, 1, 2 s (LINEAR); node 1's
// translation in two STEP keys at 0 and 3 s.
void add_animation(GltfBuilder& b)
{
    const int times = b.accessor(b.view(std::vector<float>{0, 1, 2}), kFloat, 3, "SCALAR");
    const int weights = b.accessor(b.view(std::vector<float>{0, 1, 0}), kFloat, 3, "SCALAR");
    const int stepTimes = b.accessor(b.view(std::vector<float>{0, 3}), kFloat, 2, "SCALAR");
    const int moves = b.accessor(b.view(std::vector<float>{0, 0, 0, 0, 2, 0}), kFloat, 2, "VEC3");
    b.doc["animations"] = json::array({{{"channels",
                                         {{{"sampler", 0}, {"target", {{"node", 1}, {"path", "weights"}}}},
                                          {{"sampler", 1}, {"target", {{"node", 1}, {"path", "translation"}}}}}},
                                        {"samplers",
                                         {{{"input", times}, {"output", weights}},
                                          {{"input", stepTimes}, {"output", moves}, {"interpolation", "STEP"}}}}}});
}

}  // namespace

TEST_CASE("glTF morph targets: offsets, mesh weights and target names; base + weight * offset moves the vertices")
{
    TempDir dir("morph");
    auto objects = load_gltf(write_text(dir.path / "morph.gltf", morphing_triangle().gltf()));
    REQUIRE(objects.size() == 1);
    const MeshData& mesh = *objects[0].mesh;
    REQUIRE(mesh.targets.size() == 1);
    const MorphTarget& target = mesh.targets[0];
    CHECK(target.name == "lift");
    CHECK(target.positions == std::vector<glm::vec3>{{0, 0, 0}, {0, 0, 0.5f}, {0.1f, 0.2f, 0}});
    CHECK(target.normals == std::vector<glm::vec3>{{0, 0, 0}, {0, -0.5f, 0}, {0, 0, 0}});
    CHECK(mesh.defaultWeights == std::vector<float>{0.25f});
    CHECK(mesh.vertices[1].position == glm::vec3(1, 0, 0));  // the rest vertices are the file's
    // The deformed mesh at the default weight: each vertex moved by a quarter of its offset.
    std::vector<glm::vec3> moved;
    for (size_t i = 0; i < mesh.vertices.size(); ++i)
        moved.push_back(mesh.vertices[i].position + mesh.defaultWeights[0] * target.positions[i]);
    CHECK(moved[0] == glm::vec3(0, 0, 0));
    CHECK(moved[1] == glm::vec3(1, 0, 0.125f));
    CHECK(glm::length(moved[2] - glm::vec3(0.025f, 1.05f, 0)) < 1e-6f);
    // Targets alone give the object an animation (the node chain, no clip); the rest transform
    // stays the node's world matrix.
    REQUIRE(objects[0].animation);
    CHECK(objects[0].animation->nodes.size() == 2);
    CHECK(objects[0].animation->gltfClipDuration == 0.0);
    CHECK_FALSE(objects[0].animation->gltfWeightsTrack);
    CHECK(objects[0].transform == glm::translate(glm::mat4(1.0f), glm::vec3(1, 0, 0)));

    // Without names and weights: "target0" and weight 0.
    GltfBuilder plain = morphing_triangle();
    plain.doc["meshes"][0].erase("weights");
    plain.doc["meshes"][0].erase("extras");
    objects = load_gltf(write_text(dir.path / "plain.gltf", plain.gltf()));
    CHECK(objects[0].mesh->targets[0].name == "target0");
    CHECK(objects[0].mesh->defaultWeights == std::vector<float>{0.0f});
    // A file without targets or animations: no animation.
    CHECK_FALSE(load_gltf(write_text(dir.path / "tri.gltf", triangle().gltf()))[0].animation);
}

TEST_CASE("glTF sparse morph target: the listed offsets over zeros")
{
    TempDir dir("sparse");
    GltfBuilder b = triangle();
    const int indices = b.view(std::vector<uint16_t>{2, 0});
    const int values = b.view(std::vector<float>{0, 0, 1});
    b.doc["accessors"].push_back({{"componentType", kFloat},
                                  {"count", 3},
                                  {"type", "VEC3"},
                                  {"sparse",
                                   {{"count", 1},
                                    {"indices", {{"bufferView", indices}, {"componentType", kUShort}}},
                                    {"values", {{"bufferView", values}}}}}});
    b.doc["meshes"][0]["primitives"][0]["targets"] = json::array({{{"POSITION", 4}}});
    auto objects = load_gltf(write_text(dir.path / "sparse.gltf", b.gltf()));
    const MorphTarget& target = objects[0].mesh->targets.at(0);
    CHECK(target.positions == std::vector<glm::vec3>{{0, 0, 0}, {0, 0, 0}, {0, 0, 1}});
    CHECK(target.normals.empty());
}

TEST_CASE("glTF animation 0: weights and translation channels become tracks on the node chain")
{
    TempDir dir("animation");
    GltfBuilder b = morphing_triangle();
    add_animation(b);
    auto objects = load_gltf(write_text(dir.path / "anim.gltf", b.gltf()));
    REQUIRE(objects.size() == 1);
    REQUIRE(objects[0].animation);
    const ObjectAnimation& animation = *objects[0].animation;
    CHECK(animation.gltfClipDuration == 3.0);  // the latest key of any channel
    REQUIRE(animation.nodes.size() == 2);      // root, then the mesh's node
    CHECK(animation.nodes[0].translation == glm::vec3(1, 0, 0));
    CHECK_FALSE(animation.nodes[0].translationTrack);
    const NodeTransform& node = animation.nodes[1];
    REQUIRE(node.translationTrack);
    CHECK(node.translationTrack->times == std::vector<float>{0, 3});
    CHECK(node.translationTrack->values == std::vector<float>{0, 0, 0, 0, 2, 0});
    CHECK(node.translationTrack->width == 3);
    CHECK(node.translationTrack->interpolation == Interpolation::Step);
    CHECK_FALSE(node.rotationTrack);
    REQUIRE(animation.gltfWeightsTrack);
    CHECK(animation.gltfWeightsTrack->times == std::vector<float>{0, 1, 2});
    CHECK(animation.gltfWeightsTrack->values == std::vector<float>{0, 1, 0});
    CHECK(animation.gltfWeightsTrack->width == 1);
    CHECK(animation.gltfWeightsTrack->interpolation == Interpolation::Linear);
    CHECK(objects[0].transform == glm::translate(glm::mat4(1.0f), glm::vec3(1, 0, 0)));  // at rest
    // Posed halfway up the weight ramp: weight 0.5, the translation's first key still holding.
    const ObjectPose pose = pose_at(objects[0], 0.5);
    REQUIRE(pose.weights.size() == 1);
    CHECK(pose.weights[0] == doctest::Approx(0.5f));
    CHECK(glm::vec3(pose.transform[3]) == glm::vec3(1, 0, 0));
    CHECK(glm::vec3(pose_at(objects[0], 3.5).transform[3]) == glm::vec3(1, 0, 0));  // the clip loops

    // A rotation channel: width 4, quaternion (xyzw), keys normalized.
    const int times = b.accessor(b.view(std::vector<float>{0, 1}), kFloat, 2, "SCALAR");
    const int turns = b.accessor(b.view(std::vector<float>{0, 0, 0, 2, 0, 0, 1, 1}), kFloat, 2, "VEC4");
    b.doc["animations"][0]["samplers"].push_back({{"input", times}, {"output", turns}});
    b.doc["animations"][0]["channels"].push_back({{"sampler", 2}, {"target", {{"node", 0}, {"path", "rotation"}}}});
    objects = load_gltf(write_text(dir.path / "turn.gltf", b.gltf()));
    const std::optional<Track>& rotation = objects[0].animation->nodes[0].rotationTrack;
    REQUIRE(rotation);
    CHECK(rotation->width == 4);
    CHECK(rotation->quaternion);
    CHECK(rotation->values[3] == 1.0f);
    CHECK(rotation->values[6] == doctest::Approx(std::sqrt(0.5f)));
}

TEST_CASE("glTF morph target and animation errors name the file, the mesh or channel and the problem")
{
    TempDir dir("morph-errors");
    auto message = [&](const GltfBuilder& b, const std::string& name) {
        const fs::path file = write_text(dir.path / name, b.gltf());
        const std::string msg = message_of([&] { load_gltf(file); });
        CHECK(contains(msg, file.string() + ": "));
        return msg;
    };
    GltfBuilder b = morphing_triangle();
    b.doc["accessors"][4]["count"] = 2;  // the target's POSITION offsets: 2 of 3 vertices
    CHECK(contains(message(b, "count.gltf"),
                   "mesh 'tri' primitive 0 target 0 POSITION: accessor 4 has 2 elements, but the primitive has 3 "
                   "vertices"));

    b = morphing_triangle();
    b.doc["meshes"][0]["extras"]["targetNames"] = {"a", "b"};
    CHECK(contains(message(b, "names.gltf"), "mesh 'tri' extras.targetNames: expected an array of 1 names"));

    b = morphing_triangle();
    add_animation(b);
    const int backwards = b.accessor(b.view(std::vector<float>{0, 2, 1}), kFloat, 3, "SCALAR");
    b.doc["animations"][0]["samplers"][0]["input"] = backwards;
    CHECK(contains(message(b, "backwards.gltf"),
                   "animation 0 channel 0 (node 1 weights) sampler 0 input: key times are not strictly increasing "
                   "(key 2 at 1.000000 s, key 1 at 2.000000 s)"));

    b = morphing_triangle();
    add_animation(b);
    b.doc["nodes"][1]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    CHECK(contains(message(b, "matrix.gltf"), "animation 0 channel 1 (node 1 translation): the node gives a matrix"));

    b = morphing_triangle();
    add_animation(b);
    b.doc["animations"][0]["samplers"][1]["interpolation"] = "CUBICSPLINE";  // needs 3 elements per key
    CHECK(contains(message(b, "cubic.gltf"), "sampler 1 output: 2 elements for 2 keys (expected 6)"));
}
