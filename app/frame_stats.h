// The demo overlay's timings: the GPU time of the last frames (for a plot), and every pass and
// bench group of the frame as the median over the last frames, so the numbers hold still.
#pragma once

#include <deque>
#include <map>
#include <string>
#include <vector>

#include "engine/frame_graph.h"

namespace medusa::app {

class FrameStats {
public:
    static constexpr size_t kHistoryFrames = 120;  // the plot's length
    static constexpr size_t kMedianFrames = 30;    // the window of every median

    struct Pass {
        std::string name;
        double ms = 0.0;
    };
    // A bench group (technique and group label), the sum of its passes' medians, and the passes.
    struct Group {
        std::string label;
        double ms = 0.0;
        std::vector<Pass> passes;
    };

    // One frame: its pass timings and the CPU time spent declaring and recording it.
    void add(const std::vector<PassTiming>& passes, double cpuMs);
    // The GPU total of the last frames, oldest first.
    const std::vector<float>& gpu_history() const { return gpuHistory_; }
    double gpu_ms() const { return median_of("frame/gpu"); }
    double cpu_ms() const { return median_of("frame/cpu"); }
    // The last frame's groups in the order their first pass ran.
    std::vector<Group> groups() const;

private:
    void add_sample(std::map<std::string, std::deque<double>>& next, const std::string& key, double value);
    double median_of(const std::string& key) const;

    std::vector<float> gpuHistory_;
    std::vector<PassTiming> lastFrame_;
    std::map<std::string, std::deque<double>> samples_;  // by key: the last kMedianFrames values
};

}  // namespace medusa::app
