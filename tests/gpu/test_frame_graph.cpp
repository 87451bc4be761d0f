// The scheduler on the real driver: clears land, aliasing shares images, and a frame with
// derived barriers passes synchronization validation.
#include "harness.h"

using namespace medusa;
using namespace medusa::test;

namespace {
ImageDesc color_desc(uint32_t size)
{
    ImageDesc d;
    d.format = VK_FORMAT_R16G16B16A16_SFLOAT;
    d.width = d.height = size;
    return d;
}
}  // namespace

TEST_CASE("frame graph: a cleared attachment reads back its clear colour")
{
    FrameGraph graph(gpu());
    const auto images = run_frame(graph, [](FrameGraph& g) {
        const ImageRef target = g.create("target", color_desc(16));
        g.add_pass("clear").color(target, LoadOp::Clear, glm::vec4(0.25f, 0.5f, 1.0f, 1.0f));
        return std::vector<ImageRef>{target};
    });
    CHECK(texel(images[0], 3, 7, 0) == doctest::Approx(0.25f));
    CHECK(texel(images[0], 3, 7, 1) == doctest::Approx(0.5f));
    CHECK(texel(images[0], 15, 15, 2) == doctest::Approx(1.0f));
    EXPECT_NO_VALIDATION();
}

TEST_CASE("frame graph: a create_cleared image is cleared by its first attachment use only")
{
    VkClearValue quarter{};
    quarter.color = {{0.25f, 0.25f, 0.25f, 1.0f}};
    FrameGraph graph(gpu());
    const auto images = run_frame(graph, [&](FrameGraph& g) {
        const ImageRef loaded = g.create_cleared("loaded-first", color_desc(16), quarter);
        g.add_pass("first-load").color(loaded, LoadOp::Load);
        g.add_pass("second-load").color(loaded, LoadOp::Load);
        // A declared clear is kept, and the Load after it does not clear again.
        const ImageRef cleared = g.create_cleared("cleared-first", color_desc(16), quarter);
        g.add_pass("first-clear").color(cleared, LoadOp::Clear, glm::vec4(0.75f));
        g.add_pass("then-load").color(cleared, LoadOp::Load);
        return std::vector<ImageRef>{loaded, cleared};
    });
    CHECK(texel(images[0], 5, 9, 0) == doctest::Approx(0.25f));
    CHECK(texel(images[1], 5, 9, 0) == doctest::Approx(0.75f));
    EXPECT_NO_VALIDATION();

    graph.begin_frame();
    const ImageRef sampledFirst = graph.create_cleared("sampled-first", color_desc(8), quarter);
    const ImageRef out = graph.create("out", color_desc(8));
    graph.add_pass("reader").sample(sampledFirst).color(out, LoadOp::Clear);
    CHECK_THROWS_WITH_AS(gpu().submit_and_wait([&](VkCommandBuffer cmd) { graph.execute(cmd); }),
                         doctest::Contains("sampled-first"), std::logic_error);
}

TEST_CASE("frame graph: transients of one shape with disjoint lifetimes share one image")
{
    FrameGraph graph(gpu());
    std::vector<std::vector<std::string>> report;
    run_frame(graph, [](FrameGraph& g) {
        const ImageRef a = g.create("a", color_desc(32));
        const ImageRef b = g.create("b", color_desc(32));
        const ImageRef c = g.create("c", color_desc(32));
        const ImageRef out = g.create("out", color_desc(8));
        g.add_pass("write-a").color(a, LoadOp::Clear, glm::vec4(1.0f));
        g.add_pass("a-to-b").sample(a).color(b, LoadOp::Clear);  // a and b overlap here
        g.add_pass("b-to-out").sample(b).color(out, LoadOp::Clear);
        g.add_pass("write-c").color(c, LoadOp::Clear);  // a is dead: c may take its image
        return std::vector<ImageRef>{c};
    });
    report = graph.aliasing_report();
    size_t shared = 0;
    for (const auto& names : report)
        if (names.size() == 2) {
            ++shared;
            CHECK(names[0] == "a");
            CHECK(names[1] == "c");
        }
    CHECK(shared == 1);
    CHECK(graph.transient_images() == 3);  // {a, c}, b, out
    EXPECT_NO_VALIDATION();
}

TEST_CASE("frame graph: a read of an image nothing wrote is an error")
{
    FrameGraph graph(gpu());
    graph.begin_frame();
    const ImageRef a = graph.create("never-written", color_desc(8));
    const ImageRef out = graph.create("out", color_desc(8));
    graph.add_pass("reader").sample(a).color(out, LoadOp::Clear);
    CHECK_THROWS_WITH_AS(gpu().submit_and_wait([&](VkCommandBuffer cmd) { graph.execute(cmd); }),
                         doctest::Contains("never-written"), std::logic_error);
}

namespace {

struct Peek {
    ImageRef image;
};

void record_peek(PassContext& ctx, const Peek& peek)
{
    ctx.view(peek.image);
}

}  // namespace

TEST_CASE("frame graph: a pass asking for an image it did not declare is an error naming both")
{
    FrameGraph graph(gpu());
    graph.begin_frame();
    const ImageRef hidden = graph.create("undeclared-image", color_desc(8));
    const ImageRef out = graph.create("out", color_desc(8));
    graph.add_pass("write-hidden").color(hidden, LoadOp::Clear);
    graph.add_pass("peeker").color(out, LoadOp::Clear).record(Peek{hidden}, record_peek);
    graph.add_pass("read-hidden").sample(hidden).color(out, LoadOp::Load);
    std::string message;
    try {
        gpu().submit_and_wait([&](VkCommandBuffer cmd) { graph.execute(cmd); });
    } catch (const std::logic_error& e) {
        message = e.what();
    }
    CHECK(message.find("'peeker'") != std::string::npos);
    CHECK(message.find("'undeclared-image'") != std::string::npos);
    // The same access from a pass that declared the image is fine.
    graph.begin_frame();
    const ImageRef declared = graph.create("declared", color_desc(8));
    graph.add_pass("writer").color(declared, LoadOp::Clear);
    graph.add_pass("reader")
        .sample(declared)
        .color(graph.create("out", color_desc(8)), LoadOp::Clear)
        .record(Peek{declared}, record_peek);
    CHECK_NOTHROW(gpu().submit_and_wait([&](VkCommandBuffer cmd) { graph.execute(cmd); }));
    EXPECT_NO_VALIDATION();
}
