// GPU test harness: a validated lavapipe context, a frame graph, and a way to run declared passes
// and read images back. Every test ends with EXPECT_NO_VALIDATION().
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include <doctest/doctest.h>

#include "engine/context.h"
#include "engine/frame_graph.h"
#include "engine/gpu_scene.h"
#include "engine/resources.h"
#include "engine/texels.h"
#include "engine/vk_check.h"

namespace medusa::test {

inline ContextOptions validated_options()
{
    ContextOptions o;
    o.validation = true;
    o.quiet = true;
    return o;
}

// One context for the whole test binary (instance creation with validation costs ~0.3 s).
inline Context& gpu()
{
    static Context context(validated_options());
    return context;
}

// Runs `declare` (which adds passes to the graph) as one frame and returns the images listed in
// `readback` as linear float pixels.
inline std::vector<ImageData> run_frame(FrameGraph& graph,
                                        const std::function<std::vector<ImageRef>(FrameGraph&)>& declare)
{
    Context& context = gpu();
    graph.begin_frame();
    const std::vector<ImageRef> images = declare(graph);
    std::vector<std::unique_ptr<Buffer>> buffers;
    std::vector<ImageDesc> descs;
    for (ImageRef image : images) {
        REQUIRE_MESSAGE(image.valid(), "run_frame: an image to read back is not in this frame");
        const ImageDesc& d = graph.desc(image);
        descs.push_back(d);
        buffers.push_back(std::make_unique<Buffer>(context,
                                                   VkDeviceSize(d.width) * d.height * bytes_per_texel(d.format),
                                                   VK_BUFFER_USAGE_TRANSFER_DST_BIT, true));
        graph.add_pass("test-readback")
            .transfer_src(image)
            .record(ImageCopy{image, buffers.back()->get()}, record_image_copy);
    }
    context.submit_and_wait([&](VkCommandBuffer cmd) { graph.execute(cmd); });
    std::vector<ImageData> out;
    for (size_t i = 0; i < images.size(); ++i) out.push_back(decode_texels(buffers[i]->mapped(), descs[i], "readback"));
    return out;
}

inline float texel(const ImageData& image, int x, int y, int c)
{
    return image.pixels[(size_t(y) * image.width + x) * image.channels + c];
}

}  // namespace medusa::test

#define EXPECT_NO_VALIDATION() CHECK(::medusa::Context::validation_messages() == 0u)
