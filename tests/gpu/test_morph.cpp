// Morph targets on the GPU (engine/morph_deformer.h): the deformed vertices against the CPU sum,
// and the stretch map of the bust following its jaw.
#include <cmath>

#include "skin_frame.h"

#include "engine/morph_deformer.h"

namespace medusa::test {
namespace {

// A strip of four vertices with two targets: one moves every vertex, one tilts the normals.
std::shared_ptr<MeshData> strip_with_targets()
{
    auto mesh = std::make_shared<MeshData>();
    mesh->name = "strip";
    for (int i = 0; i < 4; ++i) {
        Vertex v;
        v.position = glm::vec3(float(i % 2), float(i / 2), 0.0f);
        v.normal = glm::vec3(0.0f, 0.0f, 1.0f);
        v.uv = glm::vec2(float(i % 2), float(i / 2));
        v.tangent = glm::vec4(1.0f, 0.0f, 0.0f, 1.0f);
        mesh->vertices.push_back(v);
    }
    mesh->indices = {0, 1, 2, 2, 1, 3};
    MorphTarget lift{"lift", {}, {}}, tilt{"tilt", {}, {}};
    for (int i = 0; i < 4; ++i) {
        lift.positions.push_back(glm::vec3(0.01f * float(i), 0.0f, 0.02f + 0.005f * float(i)));
        lift.normals.push_back(glm::vec3(0.0f));
        lift.tangents.push_back(glm::vec3(0.0f, 0.1f * float(i), 0.0f));
        tilt.positions.push_back(glm::vec3(0.0f, -0.03f, 0.0f));
        tilt.normals.push_back(glm::vec3(0.5f * float(i), 0.0f, 0.0f));
    }
    mesh->targets = {lift, tilt};
    mesh->defaultWeights = {0.75f, -0.5f};
    mesh->boundsMin = glm::vec3(0.0f);
    mesh->boundsMax = glm::vec3(1.0f, 1.0f, 0.0f);
    return mesh;
}

Scene strip_scene()
{
    Scene scene;
    scene.file = "morph-test";
    scene.shots.push_back(Shot{});
    Object object;
    object.name = "strip";
    object.mesh = strip_with_targets();
    scene.objects.push_back(object);
    return scene;
}

// What the GPU must write for mesh vertex v: base + sum w_k offset_k, the normal renormalized and
// the tangent made orthogonal to it again.
Vertex expected_vertex(const MeshData& mesh, size_t v)
{
    Vertex out = mesh.vertices[v];
    glm::vec3 normal = out.normal, tangent = glm::vec3(out.tangent);
    for (size_t k = 0; k < mesh.targets.size(); ++k) {
        const MorphTarget& target = mesh.targets[k];
        out.position += mesh.defaultWeights[k] * target.positions[v];
        normal += mesh.defaultWeights[k] * target.normals[v];
        if (!target.tangents.empty()) tangent += mesh.defaultWeights[k] * target.tangents[v];
    }
    out.normal = glm::normalize(normal);
    const glm::vec3 t = tangent - out.normal * glm::dot(out.normal, tangent);
    out.tangent = glm::vec4(glm::normalize(t), out.tangent.w);
    return out;
}

void check_vertex(const Vertex& got, const Vertex& want)
{
    for (int c = 0; c < 3; ++c) {
        CHECK(got.position[c] == doctest::Approx(want.position[c]).epsilon(1e-6));
        CHECK(got.normal[c] == doctest::Approx(want.normal[c]).epsilon(1e-5));
        CHECK(got.tangent[c] == doctest::Approx(want.tangent[c]).epsilon(1e-5));
    }
    CHECK(got.uv == want.uv);
    CHECK(got.tangent.w == want.tangent.w);
}

struct BufferCopy {
    BufferRef from;
    VkBuffer to;
    VkDeviceSize bytes;
};

void record_buffer_copy(PassContext& ctx, const BufferCopy& copy)
{
    const VkBufferCopy region{0, 0, copy.bytes};
    vkCmdCopyBuffer(ctx.cmd, ctx.buffer(copy.from), copy.to, 1, &region);
}

// One frame of `gpuScene`'s morph passes; returns the first object's deformed vertices.
std::vector<Vertex> morph_frame(GpuScene& gpuScene, FrameGraph& graph, size_t vertices)
{
    Buffer readback(gpu(), vertices * sizeof(Vertex), VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
    graph.begin_frame();
    gpuScene.set_time(0.0);
    const std::vector<DeformedGeometry> deformed = gpuScene.declare_deformation(graph);
    REQUIRE(!deformed.empty());
    graph.add_pass("test-readback")
        .transfer_src(deformed[0].vertices)
        .record(BufferCopy{deformed[0].vertices, readback.get(), readback.size()}, record_buffer_copy);
    gpu().submit_and_wait([&](VkCommandBuffer cmd) { graph.execute(cmd); });
    const auto* got = static_cast<const Vertex*>(readback.mapped());
    return std::vector<Vertex>(got, got + vertices);
}

}  // namespace

TEST_CASE("morph: the GPU writes each vertex as base + sum of weight x offset, normals renormalized")
{
    const Scene scene = strip_scene();
    GpuScene gpuScene(gpu(), scene);
    FrameGraph graph(gpu());
    morph_frame(gpuScene, graph, 4);
    const std::vector<Vertex> got = morph_frame(gpuScene, graph, 4);  // this write follows the last frame's read
    for (size_t v = 0; v < 4; ++v) check_vertex(got[v], expected_vertex(*scene.objects[0].mesh, v));
    EXPECT_NO_VALIDATION();
}

TEST_CASE("morph: a glTF triangle with one target: the GPU moves each vertex by weight x offset")
{
    Scene scene;
    scene.file = "morph-gltf-test";
    scene.shots.push_back(Shot{});
    scene.objects = load_gltf(std::string(MEDUSA_TEST_DATA_DIR) + "/morph_triangle.gltf");
    REQUIRE(scene.objects.size() == 1);
    const MeshData& mesh = *scene.objects[0].mesh;
    REQUIRE(mesh.targets.size() == 1);
    REQUIRE(mesh.defaultWeights == std::vector<float>{0.25f});
    GpuScene gpuScene(gpu(), scene);
    FrameGraph graph(gpu());
    const std::vector<Vertex> got = morph_frame(gpuScene, graph, 3);
    // The file's offsets: vertex 1 up 0.5 in z, vertex 2 by (0.1, 0.2, 0); a quarter of each.
    CHECK(got[0].position == glm::vec3(0.0f, 0.0f, 0.0f));
    CHECK(got[1].position.z == doctest::Approx(0.125f));
    CHECK(glm::length(got[2].position - glm::vec3(0.025f, 1.05f, 0.0f)) < 1e-6f);
    for (size_t v = 0; v < 3; ++v) check_vertex(got[v], expected_vertex(mesh, v));
    EXPECT_NO_VALIDATION();
}

TEST_CASE("morph: a pass that reads a buffer no earlier pass of the frame wrote is an error")
{
    FrameGraph graph(gpu());
    Buffer buffer(gpu(), 64, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, false);
    graph.begin_frame();
    const BufferRef ref = graph.import_buffer("never-written", buffer.get());
    graph.add_pass("reader").vertex_input(ref);
    CHECK_THROWS_WITH_AS(gpu().submit_and_wait([&](VkCommandBuffer cmd) { graph.execute(cmd); }),
                         doctest::Contains("before any pass of the frame wrote it"), std::logic_error);
}

namespace {

const char* kJawScene = R"({
  "shots": [{"name": "front", "position": [0, 0.34, 0.6], "target": [0, 0.33, 0]}],
  "lights": [{"type": "directional", "direction": [0, -0.3, -1], "intensity": 3, "shadow": true}],
  "objects": [{"name": "bust", "mesh": {"generator": "bust"},
               "material": {"type": "skin", "mmPerUnit": 1000},
               "animation": {"weights": {"keys": [[0, {"jawOpen": 0}], [1, {"jawOpen": 1}]]}}}]
})";

// Mean |a - b| (or |a| when b is null) of the two stretch channels over the texels whose uv lies
// in [u0, u1] x [v0, v1] (uv of the head chart; the texture-space border moves them in).
double mean_difference(const ImageData& a, const ImageData* b, float border, glm::vec4 box)
{
    double sum = 0.0;
    int count = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const glm::vec2 t((x + 0.5f) / a.width, (y + 0.5f) / a.height);
            const glm::vec2 uv = (t - glm::vec2(border)) / (1.0f - 2.0f * border);
            if (uv.x < box.x || uv.x > box.y || uv.y < box.z || uv.y > box.w) continue;
            for (int c = 0; c < 2; ++c) sum += std::abs(texel(a, x, y, c) - (b ? texel(*b, x, y, c) : 0.0f));
            ++count;
        }
    REQUIRE(count > 0);
    return sum / count;
}

}  // namespace

TEST_CASE("morph: the bust's stretch map with the jaw open differs around the mouth, not on the crown")
{
    SkinFrame frame(parse_test_scene(kJawScene, "jaw.json"), 512);
    const Camera camera = Camera::from_shot(frame.scene.shots[0]);
    const std::vector<std::string> stretchMap = {"skin/stretch/bust"};
    frame.time = 0.0;
    const ImageData neutral = frame.render(camera, 64, 64, 1.0f, stretchMap)[2];
    frame.time = 1.0;
    const ImageData open = frame.render(camera, 64, 64, 1.0f, stretchMap)[2];
    const float border = frame.skin().surface_border(0);
    // The head chart: uv.x = 0.01 + 0.98 u (u = 0.5 faces +Z), uv.y = 0.01 + 0.66 v (v from the
    // crown down); the lips at v ~ 0.65, the crown above v = 0.15.
    const glm::vec4 mouthBox{0.40f, 0.60f, 0.40f, 0.52f}, crownBox{0.01f, 0.99f, 0.012f, 0.10f};
    const double stretch = mean_difference(neutral, nullptr, border, mouthBox);
    const double mouth = mean_difference(neutral, &open, border, mouthBox);
    const double crown = mean_difference(neutral, &open, border, crownBox);
    MESSAGE("mean stretch around the mouth " << stretch << " per unit; mean |difference|: mouth " << mouth << ", crown "
                                             << crown);
    CHECK(mouth > 0.03 * stretch);
    CHECK(crown == 0.0);
    EXPECT_NO_VALIDATION();
}

}  // namespace medusa::test
