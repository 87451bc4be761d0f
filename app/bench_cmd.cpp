// medusa bench: per-pass GPU times (median and 95th percentile from timestamps), the frame's wall
// time (submit to fence) as a cross-check, and side-by-side sweeps of the techniques' variants.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "app.h"

namespace medusa::app {

namespace {

double percentile(std::vector<double> values, double p)
{
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const double index = p * double(values.size() - 1);
    const size_t lo = static_cast<size_t>(index);
    const size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (values[hi] - values[lo]) * (index - double(lo));
}

struct PassStats {
    std::string name;
    std::vector<double> ms;
};

struct RunStats {
    std::vector<PassStats> passes;  // in execution order
    std::vector<double> frameMs;
    double median_of(const std::string& name) const
    {
        for (const PassStats& p : passes)
            if (p.name == name) return percentile(p.ms, 0.5);
        return 0.0;
    }
    // Sum over passes whose name satisfies `match` of their median times.
    template <typename Match>
    double median_sum(Match match) const
    {
        double total = 0.0;
        for (const PassStats& p : passes)
            if (match(p.name)) total += percentile(p.ms, 0.5);
        return total;
    }
};

RunStats measure(Headless& headless, int frames, int warmup)
{
    for (int i = 0; i < warmup; ++i) headless.render();
    RunStats stats;
    for (int i = 0; i < frames; ++i) {
        const Headless::FrameResult frame = headless.render();
        stats.frameMs.push_back(frame.wallMs);
        for (size_t p = 0; p < frame.passes.size(); ++p) {
            if (stats.passes.size() <= p) stats.passes.push_back({frame.passes[p].name, {}});
            stats.passes[p].ms.push_back(frame.passes[p].gpuMs);
        }
    }
    return stats;
}

bool is_texture_space_skin_pass(const std::string& name)
{
    return name.rfind("skin-", 0) == 0 && name.rfind("skin-composite", 0) != 0;
}

bool uses_bump(const std::string& name)
{
    return name == "forward" || name == "boa" || name.rfind("skin-composite", 0) == 0;
}

const char* bump_form_name(BumpForm form)
{
    switch (form) {
    case BumpForm::ScreenSpace: return "screen-space";
    case BumpForm::SurfaceGradient: return "surface-gradient";
    case BumpForm::NormalMap: return "normal-map";
    }
    return "?";
}

}  // namespace

int run_bench(const CommonOptions& common, uint32_t width, uint32_t height, int frames, int warmup,
              const std::string& json)
{
    if (!json.empty()) {  // fail before measuring, and without creating the file
        const std::filesystem::path folder = std::filesystem::absolute(json).parent_path();
        if (!std::filesystem::is_directory(folder) || access(folder.c_str(), W_OK) != 0)
            throw InputError(json + ": --json folder " + folder.string() + " does not exist or is not writable");
    }
    Headless headless(common, width, height);
    const FrameOptions base = headless.frameOptions;
    const RunStats main = measure(headless, frames, warmup);

    std::printf("\nmedusa bench: %s, %ux%u, %d frames after %d warm-up\n\n", headless.context().device_name().c_str(),
                width, height, frames, warmup);
    std::printf("%-32s %12s %12s\n", "pass", "median ms", "p95 ms");
    nlohmann::json passes = nlohmann::json::array();
    double gpuTotal = 0.0;
    for (const PassStats& p : main.passes) {
        const double median = percentile(p.ms, 0.5), p95 = percentile(p.ms, 0.95);
        gpuTotal += median;
        std::printf("%-32s %12.3f %12.3f\n", p.name.c_str(), median, p95);
        passes.push_back({{"name", p.name}, {"gpu_ms_median", median}, {"gpu_ms_p95", p95}});
    }
    const double frameMedian = percentile(main.frameMs, 0.5);
    std::printf("%-32s %12.3f\n", "sum of pass medians", gpuTotal);
    std::printf("%-32s %12.3f %12.3f   (submit to fence)\n", "frame wall time", frameMedian,
                percentile(main.frameMs, 0.95));
    const double skinBytes = double(headless.graph().transient_bytes_with_prefix("skin"));
    const size_t skinSurfaces = std::count_if(headless.scene().objects.begin(), headless.scene().objects.end(),
                                              [](const Object& o) { return o.material.type == MaterialType::Skin; });
    std::printf("%-32s %12.1f MiB for %zu skin surface(s) (all transient targets: %.1f MiB)\n",
                "skin texture-space targets", skinBytes / (1 << 20), skinSurfaces,
                double(headless.graph().transient_bytes()) / (1 << 20));

    // Variant sweeps, each measured in this run so the ratios compare like with like.
    const int sweepFrames = std::max(3, frames / 3);
    nlohmann::json detail = nlohmann::json::array();
    std::printf("\nskinDetailScale sweep (%d frames each): texture-space skin passes, ratio to scale 1\n", sweepFrames);
    double scaleOne = 0.0;
    for (const std::optional<float> scale : {std::optional<float>(1.0f), std::optional<float>(0.5f),
                                             std::optional<float>(0.25f), std::optional<float>()}) {
        headless.frameOptions = base;
        headless.frameOptions.detailScale = scale;
        if (!scale) headless.frameOptions.shotDetailScale.reset();
        const RunStats run = measure(headless, sweepFrames, 1);
        const double ms = run.median_sum(is_texture_space_skin_pass);
        if (scale && *scale == 1.0f) scaleOne = ms;
        const std::string label = scale ? std::to_string(*scale).substr(0, 4) : "auto";
        const float used = headless.detail_scale();
        const double ratio = scaleOne > 0.0 ? ms / scaleOne : 0.0;
        std::printf("  scale %-6s (%.3f) %10.3f ms   x%.3f   frame %.1f ms\n", label.c_str(), used, ms, ratio,
                    percentile(run.frameMs, 0.5));
        detail.push_back({{"scale", label},
                          {"scale_used", used},
                          {"texture_space_ms", ms},
                          {"ratio_to_scale_1", ratio},
                          {"frame_ms_median", percentile(run.frameMs, 0.5)}});
    }

    nlohmann::json bump = nlohmann::json::array();
    std::printf("\nbump forms (%d frames each): passes that bump (forward, skin composite, boa)\n", sweepFrames);
    double screenSpace = 0.0;
    for (BumpForm form : {BumpForm::ScreenSpace, BumpForm::SurfaceGradient, BumpForm::NormalMap}) {
        headless.frameOptions = base;
        headless.frameOptions.bumpForm = form;
        const RunStats run = measure(headless, sweepFrames, 1);
        const double ms = run.median_sum(uses_bump);
        if (form == BumpForm::ScreenSpace) screenSpace = ms;
        std::printf("  %-18s %10.3f ms   x%.3f   (boa %.3f ms)\n", bump_form_name(form), ms,
                    screenSpace > 0 ? ms / screenSpace : 0.0, run.median_of("boa"));
        bump.push_back({{"form", bump_form_name(form)},
                        {"bumped_passes_ms", ms},
                        {"boa_ms", run.median_of("boa")},
                        {"ratio_to_screen_space", screenSpace > 0 ? ms / screenSpace : 0.0}});
    }

    nlohmann::json fresnel = nlohmann::json::array();
    std::printf("\ncrystal Fresnel (%d frames each)\n", sweepFrames);
    double schlick = 0.0;
    for (bool exact : {false, true}) {
        headless.frameOptions = base;
        headless.frameOptions.exactFresnel = exact;
        const RunStats run = measure(headless, sweepFrames, 1);
        const double ms = run.median_of("crystal");
        if (!exact) schlick = ms;
        std::printf("  %-18s %10.3f ms   x%.3f\n", exact ? "exact" : "schlick", ms, schlick > 0 ? ms / schlick : 0.0);
        fresnel.push_back({{"fresnel", exact ? "exact" : "schlick"},
                           {"crystal_ms", ms},
                           {"ratio_to_schlick", schlick > 0 ? ms / schlick : 0.0}});
    }

    if (!json.empty()) {
        const nlohmann::json out = {{"device", headless.context().device_name()},
                                    {"width", width},
                                    {"height", height},
                                    {"frames", frames},
                                    {"passes", passes},
                                    {"frame_ms_median", frameMedian},
                                    {"skin_texture_space_bytes", skinBytes},
                                    {"skin_surfaces", skinSurfaces},
                                    {"detail_scale_sweep", detail},
                                    {"bump_forms", bump},
                                    {"fresnel_forms", fresnel}};
        const std::string temp = json + ".tmp";
        {
            std::ofstream file(temp);
            file << out.dump(2) << "\n";
            if (!file) throw InputError(json + ": cannot write the --json file");
        }
        std::filesystem::rename(temp, json);
        std::printf("\nmedusa: wrote %s\n", json.c_str());
    }
    return kOk;
}

}  // namespace medusa::app
