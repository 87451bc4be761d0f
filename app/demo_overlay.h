// The demo's Dear ImGui overlay: the device, the shot, what the techniques report, a widget per
// technique option (generated from the options' declarations), the image viewer, shader reload
// and the frame's times (a plot of the last frames, each bench group a tree of its passes).
#pragma once

#include <string>
#include <vector>

#include "demo_window.h"
#include "frame_stats.h"
#include "engine/frame_graph.h"
#include "engine/renderer.h"

namespace medusa::app {

// What the overlay shows and edits.
struct OverlayState {
    std::string shotLabel;
    OptionValues* options = nullptr;       // edited: a changed widget sets its option explicitly
    std::vector<std::string> imageNames;   // images of the last frame the viewer can show
    int shownImage = 0;                    // 0 = the final frame, else imageNames[shownImage - 1]
    FrameStats stats;                      // the timings of the last frames
    std::vector<TechniqueReport> reports;  // of the last frame
    bool reloadRequested = false;          // set by the overlay's reload button
    std::string reloadError;               // the last reload's compile error, until one succeeds
};

class Overlay {
public:
    // Dear ImGui's Vulkan backend draws inside the graph's overlay pass, whose render pass is
    // compatible with `renderPass`.
    Overlay(Context& context, const Window& window, VkRenderPass renderPass, uint32_t imageCount);
    ~Overlay();
    Overlay(const Overlay&) = delete;
    Overlay& operator=(const Overlay&) = delete;

    // Starts the overlay's frame; the input of this frame is read after it.
    void begin_frame();
    // Builds this frame's panel (after the input, before the frame's draw).
    void build(OverlayState& state, const std::string& deviceName);
    // Whether the overlay takes the mouse or keyboard this frame (so the camera does not).
    bool wants_mouse() const;
    bool wants_keyboard() const;
    float mouse_wheel() const;
    // Records the overlay's draw data (inside the overlay pass).
    static void record(VkCommandBuffer cmd);

private:
    DescriptorPoolHandle pool_;
};

}  // namespace medusa::app
