// medusa bench --sequence: for each shot of the scene's sequence, frames at evenly spaced times
// inside it, the median frame time and the median of the skin's texture-space passes, and the
// same frames with skinDetailScale forced to 1: what the shot's scale saved.
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "app.h"
#include "statistics.h"
#include "passes/skin/skin.h"
#include "passes/skin/skin_profile.h"

namespace medusa::app {
namespace {

struct TimedFrame {
    double frameMs = 0.0;
    double textureSpaceMs = 0.0;
    std::string detailScale;  // the skin's report of the frame
};

TimedFrame timed_frame(Headless& headless)
{
    const Headless::FrameResult frame = headless.render();
    TimedFrame out;
    out.frameMs = frame.wallMs;
    for (const PassTiming& pass : frame.passes)
        if (pass.group == kSkinTextureSpaceGroup) out.textureSpaceMs += pass.gpuMs;
    for (const TechniqueReport& report : headless.report())
        for (const ReportLine& line : report.lines)
            if (line.name == "skinDetailScale") out.detailScale = line.value;
    return out;
}

struct ShotRow {
    std::string name, detailScale;
    double frameMs = 0.0, textureSpaceMs = 0.0, frameMsAtOne = 0.0, textureSpaceMsAtOne = 0.0;
};

// The shot's frames as the sequence sets them, then again at skinDetailScale 1 (the command
// line's --detail-scale, when given, holds for both).
ShotRow measure_shot(Headless& headless, const SequenceShot& shot, int frames, bool forceOne)
{
    std::vector<double> frameMs, texMs, frameOne, texOne;
    ShotRow row;
    row.name = shot.name;
    for (int j = 0; j < frames; ++j) {
        const double t = shot.start + (j + 0.5) / frames * shot.duration;
        headless.set_sequence_time(t);
        headless.render();  // warm-up: the first frame at a new scale allocates targets
        const TimedFrame asSet = timed_frame(headless);
        frameMs.push_back(asSet.frameMs);
        texMs.push_back(asSet.textureSpaceMs);
        row.detailScale = asSet.detailScale;
        const OptionValues asSetOptions = headless.options;
        if (forceOne) headless.options.set(detail_scale_option(), "1");  // explicit: until restored
        const TimedFrame one = timed_frame(headless);
        headless.options = asSetOptions;
        frameOne.push_back(one.frameMs);
        texOne.push_back(one.textureSpaceMs);
    }
    row.frameMs = percentile(frameMs, 0.5);
    row.textureSpaceMs = percentile(texMs, 0.5);
    row.frameMsAtOne = percentile(frameOne, 0.5);
    row.textureSpaceMsAtOne = percentile(texOne, 0.5);
    return row;
}

nlohmann::json print_row(const ShotRow& r)
{
    const double saved = r.textureSpaceMsAtOne > 0.0 ? 1.0 - r.textureSpaceMs / r.textureSpaceMsAtOne : 0.0;
    std::printf("%-16s %-22s %10.1f %12.1f %12.1f %12.1f %8.0f%%\n", r.name.c_str(), r.detailScale.c_str(), r.frameMs,
                r.textureSpaceMs, r.frameMsAtOne, r.textureSpaceMsAtOne, 100.0 * saved);
    return {{"shot", r.name},
            {"skinDetailScale", r.detailScale},
            {"frame_ms_median", r.frameMs},
            {"texture_space_ms_median", r.textureSpaceMs},
            {"frame_ms_median_at_scale_1", r.frameMsAtOne},
            {"texture_space_ms_median_at_scale_1", r.textureSpaceMsAtOne},
            {"texture_space_saved", saved}};
}

}  // namespace

int run_bench_sequence(const CommonOptions& common, uint32_t width, uint32_t height, int frames,
                       const std::string& json)
{
    check_json_folder(json);
    Headless headless(common, width, height);
    check_sequence_time(headless.scene(), 0.0, "--sequence");
    const bool forceOne = common.techniqueOptions.count(detail_scale_option().name) == 0;
    std::printf("medusa bench --sequence: %s, %ux%u, %d frames a shot (each also at skinDetailScale 1)\n\n",
                headless.context().device_name().c_str(), width, height, frames);
    std::printf("%-16s %-22s %10s %12s %12s %12s %9s\n", "shot", "skinDetailScale", "frame ms", "tex-space ms",
                "frame ms @1", "tex ms @1", "saved");
    nlohmann::json shots = nlohmann::json::array();
    for (const SequenceShot& shot : headless.scene().sequence.shots)
        shots.push_back(print_row(measure_shot(headless, shot, frames, forceOne)));
    if (!json.empty()) {
        const nlohmann::json out = {{"device", headless.context().device_name()},
                                    {"width", width},
                                    {"height", height},
                                    {"frames_per_shot", frames},
                                    {"shots", shots}};
        write_json_file(json, out);
    }
    return kOk;
}

}  // namespace medusa::app
