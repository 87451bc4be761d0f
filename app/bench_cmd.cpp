// medusa bench: per-pass GPU times (median and 95th percentile from timestamps), the frame's wall
// time (submit to fence) as a cross-check, each technique's bench groups, and every option's
// declared variants (Option::sweep) measured side by side in this one run.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "app.h"
#include "copy_reference.h"
#include "statistics.h"
#include "engine/params.h"
#include "passes/registry.h"

namespace medusa::app {

namespace {

struct PassStats {
    PassTiming pass;  // name, group and technique (gpuMs unused)
    std::vector<double> ms;
    double median() const { return percentile(ms, 0.5); }
};

struct RunStats {
    std::vector<PassStats> passes;  // in execution order
    std::vector<double> frameMs;
    std::vector<TechniqueReport> reports;  // of the last frame

    // Sum of the median times of the passes in `groups` (of every pass when `groups` is empty).
    double group_total(const std::vector<std::string>& groups) const
    {
        double total = 0.0;
        for (const PassStats& p : passes)
            if (groups.empty() || std::find(groups.begin(), groups.end(), p.pass.group) != groups.end())
                total += p.median();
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
            if (stats.passes.size() <= p) stats.passes.push_back({frame.passes[p], {}});
            stats.passes[p].ms.push_back(frame.passes[p].gpuMs);
        }
    }
    stats.reports = headless.report();
    return stats;
}

nlohmann::json reports_json(const std::vector<TechniqueReport>& reports)
{
    nlohmann::json out = nlohmann::json::object();
    for (const TechniqueReport& report : reports)
        for (const ReportLine& line : report.lines) out[report.technique][line.name] = line.value;
    return out;
}

std::string reports_text(const std::vector<TechniqueReport>& reports, const std::string& technique)
{
    std::string text;
    for (const TechniqueReport& report : reports)
        if (report.technique == technique)
            for (const ReportLine& line : report.lines)
                text += (text.empty() ? "" : ", ") + line.name + " " + line.value;
    return text;
}

// A pass's median over its copy reference's, or 0 where it has none.
double copies_of(const PassStats& p, const std::vector<CopyReference>& copies)
{
    const CopyReference* copy = copy_for(copies, p.pass.target);
    return copy && copy->ms > 0.0 ? p.median() / copy->ms : 0.0;
}

nlohmann::json print_passes(const RunStats& run, const std::vector<CopyReference>& copies)
{
    std::printf("%-32s %-20s %12s %12s %8s  %s\n", "pass", "group", "median ms", "p95 ms", "copies", "target");
    nlohmann::json passes = nlohmann::json::array();
    double total = 0.0;
    for (const PassStats& p : run.passes) {
        const double median = p.median(), p95 = percentile(p.ms, 0.95), ratio = copies_of(p, copies);
        total += median;
        char ratioText[16] = "-";
        if (ratio > 0.0) std::snprintf(ratioText, sizeof ratioText, "%.2f", ratio);
        std::printf("%-32s %-20s %12.3f %12.3f %8s  %s\n", p.pass.name.c_str(), p.pass.group.c_str(), median, p95,
                    ratioText, describe(p.pass.target).c_str());
        nlohmann::json entry = {
            {"name", p.pass.name},     {"group", p.pass.group}, {"technique", p.pass.technique},
            {"gpu_ms_median", median}, {"gpu_ms_p95", p95},     {"target", describe(p.pass.target)}};
        if (ratio > 0.0) entry["copies"] = ratio;
        passes.push_back(entry);
    }
    std::printf("%-53s %12.3f\n", "sum of pass medians", total);
    std::printf("%-53s %12.3f %12.3f   (submit to fence)\n", "frame wall time", percentile(run.frameMs, 0.5),
                percentile(run.frameMs, 0.95));
    return passes;
}

nlohmann::json print_copies(const std::vector<CopyReference>& copies)
{
    std::printf("\n%-32s %12s   (a full-screen copy pass of each target the frame uses)\n", "copy reference",
                "median ms");
    nlohmann::json out = nlohmann::json::array();
    for (const CopyReference& copy : copies) {
        std::printf("%-32s %12.3f\n", describe(copy.target).c_str(), copy.ms);
        out.push_back({{"target", describe(copy.target)},
                       {"width", copy.target.width},
                       {"height", copy.target.height},
                       {"samples", int(copy.target.samples)},
                       {"gpu_ms_median", copy.ms}});
    }
    return out;
}

std::vector<PassTarget> targets_of(const RunStats& run)
{
    std::vector<PassTarget> targets;
    for (const PassStats& p : run.passes) targets.push_back(p.pass.target);
    return targets;
}

// The frame's own entry (its options and the MSAA resolve's group), then every technique.
TechniqueList bench_entries()
{
    TechniqueList entries{&frame_info()};
    for (const TechniqueInfo* info : technique_registry()) entries.push_back(info);
    return entries;
}

nlohmann::json print_groups(const RunStats& run)
{
    std::printf("\n%-32s %-20s %12s\n", "technique", "bench group", "median ms");
    nlohmann::json groups = nlohmann::json::array();
    for (const TechniqueInfo* info : bench_entries())
        for (const BenchGroup& group : info->benchGroups) {
            const double ms = run.group_total({group.id});
            std::printf("%-32s %-20s %12.3f\n", info->name.c_str(), group.id.c_str(), ms);
            groups.push_back({{"technique", info->name}, {"id", group.id}, {"label", group.label}, {"gpu_ms", ms}});
        }
    for (const TechniqueReport& report : run.reports)
        for (const ReportLine& line : report.lines)
            std::printf("%-32s %s: %s\n", report.technique.c_str(), line.name.c_str(), line.value.c_str());
    return groups;
}

std::string join(const std::vector<std::string>& items)
{
    std::string out;
    for (const std::string& item : items) out += (out.empty() ? "" : ", ") + item;
    return out;
}

// Every value of `option`'s sweep in turn (the other options as in `base`), as a ratio to the
// first value on the total of the sweep's pass groups.
nlohmann::json sweep(Headless& headless, const OptionValues& base, const TechniqueInfo& info, const Option& option,
                     int frames)
{
    const std::string groups = option.sweep.groups.empty() ? "every pass" : join(option.sweep.groups);
    std::printf("\n--%s (%d frames each): %s, ratio to %s\n", option.name.c_str(), frames, groups.c_str(),
                option.sweep.values.front().c_str());
    nlohmann::json variants = nlohmann::json::array();
    double baseline = 0.0;
    for (const std::string& value : option.sweep.values) {
        headless.options = base;
        headless.options.set(option, value);
        const RunStats run = measure(headless, frames, 1);
        const double ms = run.group_total(option.sweep.groups);
        if (variants.empty()) baseline = ms;
        const double ratio = baseline > 0.0 ? ms / baseline : 0.0;
        const double frameMs = percentile(run.frameMs, 0.5);
        std::printf("  %-18s %10.3f ms   x%.3f   frame %.1f ms   %s\n", value.c_str(), ms, ratio, frameMs,
                    reports_text(run.reports, info.name).c_str());
        variants.push_back({{"value", value},
                            {"gpu_ms", ms},
                            {"ratio", ratio},
                            {"frame_ms_median", frameMs},
                            {"reports", reports_json(run.reports)}});
    }
    headless.options = base;
    return {{"option", option.name}, {"technique", info.name}, {"groups", option.sweep.groups}, {"variants", variants}};
}

}  // namespace

void check_json_folder(const std::string& json)
{
    if (json.empty()) return;
    const std::filesystem::path folder = std::filesystem::absolute(json).parent_path();
    if (!std::filesystem::is_directory(folder) || access(folder.c_str(), W_OK) != 0)
        throw InputError(json + ": --json folder " + folder.string() + " does not exist or is not writable");
}

void write_json_file(const std::string& file, const nlohmann::json& out)
{
    const std::string temp = file + ".tmp";
    {
        std::ofstream stream(temp);
        stream << out.dump(2) << "\n";
        if (!stream) throw InputError(file + ": cannot write the --json file");
    }
    std::filesystem::rename(temp, file);
    std::printf("\nmedusa: wrote %s\n", file.c_str());
}

std::vector<std::string> bench_sweep_names()
{
    std::vector<std::string> names;
    for (const TechniqueInfo* info : bench_entries())
        for (const Option* option : info->options)
            if (!option->sweep.values.empty()) names.push_back(option->name);
    return names;
}

std::vector<std::string> parse_sweeps(const std::string& text)
{
    const std::vector<std::string> known = bench_sweep_names();
    if (text == "all") return known;
    if (text == "none") return {};
    std::vector<std::string> chosen;
    std::stringstream list(text);
    for (std::string item; std::getline(list, item, ',');) {
        if (std::find(known.begin(), known.end(), item) == known.end())
            throw InputError("unknown sweep '" + shortened(item) + "' (expected all, none or a list of " + join(known) +
                             ")");
        chosen.push_back(item);
    }
    return chosen;
}

int run_bench(const CommonOptions& common, uint32_t width, uint32_t height, int frames, int warmup,
              const std::string& json, const std::string& sweeps)
{
    check_json_folder(json);
    Headless headless(common, width, height);
    const OptionValues base = headless.options;
    const RunStats main = measure(headless, frames, warmup);
    const std::vector<CopyReference> copies = measure_copies(headless.context(), targets_of(main), frames);

    std::printf("\nmedusa bench: %s, %ux%u, %d frames after %d warm-up\n\n", headless.context().device_name().c_str(),
                width, height, frames, warmup);
    nlohmann::json out = {{"device", headless.context().device_name()},
                          {"width", width},
                          {"height", height},
                          {"frames", frames},
                          {"passes", print_passes(main, copies)},
                          {"frame_ms_median", percentile(main.frameMs, 0.5)},
                          {"frame_ms_p95", percentile(main.frameMs, 0.95)},
                          {"transient_bytes", headless.graph().transient_bytes()},
                          {"groups", print_groups(main)},
                          {"reports", reports_json(main.reports)}};
    out["copy_reference"] = print_copies(copies);

    const std::vector<std::string> chosen = parse_sweeps(sweeps);
    const int sweepFrames = std::max(3, frames / 3);
    nlohmann::json swept = nlohmann::json::array();
    for (const TechniqueInfo* info : bench_entries())
        for (const Option* option : info->options)
            if (!option->sweep.values.empty() && std::count(chosen.begin(), chosen.end(), option->name) > 0)
                swept.push_back(sweep(headless, base, *info, *option, sweepFrames));
    out["sweeps"] = swept;
    if (!json.empty()) write_json_file(json, out);
    return kOk;
}

}  // namespace medusa::app
