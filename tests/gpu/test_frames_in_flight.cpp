// Frames in flight (the demo's --frames-in-flight 2): a frame is declared and recorded in one
// frame slot while the frame of the other slot has not run yet. What the host writes for a frame
// (frame uniforms, the animated object's uniforms, the bust's morph weights, descriptor sets)
// must then be the slot's own: frame A, recorded first and submitted after frame B was declared,
// must come out as A rendered alone.
#include "skin_frame.h"

#include "engine/frame_commands.h"

namespace medusa::test {
namespace {

constexpr uint32_t kSize = 64;

// The bust opens its jaw (morph weights), the ball moves (object uniforms), and the two frames
// are seen from different cameras (frame uniforms).
const char* kScene = R"({
  "shots": [{"name": "left", "position": [-0.3, 0.4, 0.7], "target": [0, 0.3, 0]},
            {"name": "right", "position": [0.35, 0.3, 0.6], "target": [0, 0.3, 0]}],
  "lights": [{"type": "directional", "direction": [0, -0.3, -1], "intensity": 3, "shadow": true}],
  "objects": [{"name": "bust", "mesh": {"generator": "bust"},
               "material": {"type": "skin", "mmPerUnit": 1000},
               "animation": {"weights": {"keys": [[0, {"jawOpen": 0}], [1, {"jawOpen": 1}]]}}},
              {"name": "ball", "mesh": {"generator": "sphere", "params": {"radius": 0.05}},
               "material": {"type": "standard", "baseColor": [0.9, 0.2, 0.1]},
               "animation": {"translation": {"keys": [[0, [-0.15, 0.3, 0.1]], [1, [0.15, 0.45, 0.1]]]}}}]
})";

struct Frames {
    Scene scene = parse_test_scene(kScene, "in-flight.json");
    GpuScene gpuScene{gpu(), scene};
    FrameGraph graph{gpu(), kMaxFramesInFlight};
    Renderer renderer{gpu(), graph, gpuScene, VK_FORMAT_R8G8B8A8_SRGB, technique_registry()};

    Frames() { dynamic_cast<SkinTechnique&>(*renderer.technique("skin")).set_texture_size(256); }

    // Declares and records frame (shot, time) in `slot` into `commands`, its pixels copied into
    // `readback`; nothing is submitted.
    void record(uint32_t slot, size_t shot, double time, FrameCommands& commands, Buffer& readback)
    {
        graph.begin_frame(slot);
        ImageDesc desc;
        desc.format = VK_FORMAT_R8G8B8A8_SRGB;
        desc.width = desc.height = kSize;
        const ImageRef output = graph.create("output", desc);
        OptionValues options(all_options(technique_registry()));
        options.set(msaa_option(), "1");
        renderer.build_frame(
            graph, FrameRequest{Camera::from_shot(scene.shots[shot]), kSize, kSize, output, options, "", time});
        graph.add_pass("test-readback")
            .transfer_src(output)
            .record(ImageCopy{output, readback.get()}, record_image_copy);
        graph.execute(commands.begin());
        commands.end();
    }
};

Buffer readback_buffer()
{
    return Buffer(gpu(), VkDeviceSize(kSize) * kSize * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
}

std::vector<uint8_t> bytes_of(const Buffer& buffer)
{
    const auto* bytes = static_cast<const uint8_t*>(buffer.mapped());
    return std::vector<uint8_t>(bytes, bytes + buffer.size());
}

size_t differing_pixels(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b)
{
    size_t count = 0;
    for (size_t i = 0; i + 3 < a.size(); i += 4)
        count += a[i] != b[i] || a[i + 1] != b[i + 1] || a[i + 2] != b[i + 2] ? 1 : 0;
    return count;
}

}  // namespace

TEST_CASE("frames in flight: a frame recorded before the next one is declared renders as if alone")
{
    Frames frames;
    FrameCommands commandsA(gpu()), commandsB(gpu());
    Buffer readbackA = readback_buffer(), readbackB = readback_buffer();

    // Each frame alone, submitted before the other is declared.
    frames.record(0, 0, 0.0, commandsA, readbackA);
    commandsA.submit(VkSubmitInfo{VK_STRUCTURE_TYPE_SUBMIT_INFO});
    commandsA.wait();
    const std::vector<uint8_t> aloneA = bytes_of(readbackA);
    frames.record(1, 1, 1.0, commandsB, readbackB);
    commandsB.submit(VkSubmitInfo{VK_STRUCTURE_TYPE_SUBMIT_INFO});
    commandsB.wait();
    const std::vector<uint8_t> aloneB = bytes_of(readbackB);
    const size_t apart = differing_pixels(aloneA, aloneB);
    MESSAGE("the two frames differ in " << apart << " of " << kSize * kSize << " pixels");
    REQUIRE(apart > kSize * kSize / 4);

    // Both declared and recorded before either runs.
    frames.record(0, 0, 0.0, commandsA, readbackA);
    frames.record(1, 1, 1.0, commandsB, readbackB);
    commandsA.submit(VkSubmitInfo{VK_STRUCTURE_TYPE_SUBMIT_INFO});
    commandsB.submit(VkSubmitInfo{VK_STRUCTURE_TYPE_SUBMIT_INFO});
    commandsA.wait();
    commandsB.wait();
    const size_t wrongA = differing_pixels(bytes_of(readbackA), aloneA);
    const size_t wrongB = differing_pixels(bytes_of(readbackB), aloneB);
    MESSAGE("in flight together, frame A differs from A alone in " << wrongA << " pixels, B from B alone in "
                                                                   << wrongB);
    CHECK(wrongA == 0);
    CHECK(wrongB == 0);
    CHECK(frames.graph.read_timings(0).size() == frames.graph.read_timings(1).size());
    CHECK_FALSE(frames.graph.read_timings(0).empty());
    EXPECT_NO_VALIDATION();
}

TEST_CASE("frames in flight: a frame slot outside the graph's is an error")
{
    FrameGraph graph(gpu(), 2);
    CHECK_THROWS_AS(graph.begin_frame(2), std::logic_error);
    CHECK_THROWS_AS(FrameGraph(gpu(), 0), std::logic_error);
    CHECK_THROWS_AS(FrameGraph(gpu(), kMaxFramesInFlight + 1), std::logic_error);
    EXPECT_NO_VALIDATION();
}

}  // namespace medusa::test
