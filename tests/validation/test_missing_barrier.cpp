// Synchronization validation must catch a barrier the graph would have derived and did not record:
// here the one between a render pass drawing into an attachment and a transfer reading it. (This
// layer version, 1.3.239, misses hazards on dynamic-rendering attachments, which is why the graph
// builds VkRenderPass objects. It was also seen not to flag two consecutive render passes on one
// attachment without a barrier, so the test uses a hazard it does see.) A separate binary: it
// expects validation messages.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <cstdlib>
#include <fstream>

#include "engine/context.h"
#include "engine/frame_graph.h"
#include "engine/pipeline.h"
#include "engine/shader.h"

using namespace medusa;

namespace {

struct Draw {
    VkPipeline pipeline;
};

void record_draw(PassContext& ctx, const Draw& draw)
{
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.pipeline);
    vkCmdDraw(ctx.cmd, 3, 1, 0, 0);
}

// Two render passes drawing a full-screen triangle into one image, then a copy of it to a buffer;
// the graph derives every barrier, unless `dropBarrier` removes the one before the copy.
void run(Context& context, bool dropBarrier)
{
    FrameGraph graph(context);
    const PipelineLayoutHandle layout = create_pipeline_layout(context, {});
    const PipelineHandle pipeline = create_graphics_pipeline(
        context,
        fullscreen_pipeline_desc("test-solid.frag", layout,
                                 graph.compatible_render_pass({VK_FORMAT_R16G16B16A16_SFLOAT}, VK_FORMAT_UNDEFINED)));

    graph.begin_frame();
    if (dropBarrier) graph.inject_missing_barrier("copy");
    ImageDesc image;
    image.format = VK_FORMAT_R16G16B16A16_SFLOAT;
    image.width = image.height = 64;
    const ImageRef target = graph.create("target", image);
    graph.add_pass("first-write").color(target, LoadOp::Clear).record(Draw{pipeline}, record_draw);
    graph.add_pass("second-write").color(target, LoadOp::Load).record(Draw{pipeline}, record_draw);
    Buffer out(context, 64 * 64 * 8, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
    graph.add_pass("copy").transfer_src(target).record(ImageCopy{target, out.get()}, record_image_copy);
    context.submit_and_wait([&](VkCommandBuffer cmd) { graph.execute(cmd); });
}

// The test's shaders: the repository's full-screen triangle and a constant colour.
void prepare_shaders()
{
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "medusa-validation-test-glsl";
    std::filesystem::create_directories(dir / "common");
    std::filesystem::copy_file(std::filesystem::path(MEDUSA_GLSL_DIR) / "common/fullscreen.vert",
                               dir / "common/fullscreen.vert", std::filesystem::copy_options::overwrite_existing);
    std::ofstream(dir / "test-solid.frag") << "#version 460\nlayout(location = 0) out vec4 color;\n"
                                              "void main() { color = vec4(1.0, 0.5, 0.25, 1.0); }\n";
    setenv("MEDUSA_GLSL_DIR", dir.c_str(), 1);
}

}  // namespace

TEST_CASE("validation: with derived barriers no message; with one missing, a read-after-write hazard")
{
    prepare_shaders();
    ContextOptions options;
    options.validation = true;
    options.quiet = true;
    Context context(options);

    run(context, false);
    CHECK(Context::validation_messages() == 0u);

    run(context, true);
    const std::vector<std::string> messages = Context::validation_message_texts();
    REQUIRE(!messages.empty());
    bool hazard = false;
    for (const std::string& m : messages)
        hazard = hazard || m.find("SYNC-HAZARD-READ-AFTER-WRITE") != std::string::npos;
    CHECK(hazard);
}
