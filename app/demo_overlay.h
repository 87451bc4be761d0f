// The demo's Dear ImGui overlay: the device, the shot, the sequence (scrubber, play/pause, the
// playing shot), what the techniques report, a widget per technique option (generated from the
// options' declarations), the image viewer, shader reload and the frame's times (a plot of the
// last frames, each bench group a tree of its passes).
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "demo_window.h"
#include "frame_stats.h"
#include "engine/frame_graph.h"
#include "engine/renderer.h"

namespace medusa::app {

// The demo's sequence clock. The demo only chooses the time: the frame at time t depends on t
// alone (with the sequence's camera).
struct Playback {
    double time = 0.0;
    double duration = 0.0;  // 0: the scene has no sequence (time stays 0)
    bool playing = true;
    bool sequenceCamera = true;  // false: the free orbit camera
    // While playing: `seconds` later, looping at the end.
    void advance(double seconds)
    {
        if (playing && duration > 0.0) time = std::fmod(time + seconds, duration);
    }
    // Pauses at t (clamped to the sequence).
    void seek(double t)
    {
        playing = false;
        time = std::clamp(t, 0.0, duration);
    }
};

// What the overlay's Sequence section shows besides the clock.
struct SequenceLabels {
    std::string shot;         // the playing shot: "2: closeup"
    std::string detailScale;  // the playing shot's skinDetailScale, or "auto"
};

// What the overlay shows and edits.
struct OverlayState {
    std::string shotLabel;
    Playback* playback = nullptr;  // edited by the scrubber (seeks) and the play button; null: no sequence
    SequenceLabels sequence;
    bool sequenceCameraRequested = false;  // set by the overlay's "sequence camera (C)" button
    OptionValues* options = nullptr;       // edited: a changed widget sets its option explicitly
    std::vector<std::string> imageNames;   // images of the last frame the viewer can show
    int shownImage = 0;                    // 0 = the final frame, else imageNames[shownImage - 1]
    FrameStats stats;                      // the timings of the last frames
    uint32_t framesInFlight = 1;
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
