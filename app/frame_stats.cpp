#include "frame_stats.h"

#include <algorithm>

#include "passes/registry.h"
#include "statistics.h"

namespace medusa::app {

namespace {

std::string pass_key(const PassTiming& pass)
{
    return "pass/" + pass.group + "/" + pass.name;
}

// "skin: skin texture space" for a technique's bench group; passes outside the techniques
// (the overlay, a screenshot) are "other".
std::string group_label(const PassTiming& pass)
{
    if (pass.group.empty()) return "other";
    const TechniqueInfo* info = technique_of_group(technique_registry(), pass.group);
    if (!info) return pass.group;
    for (const BenchGroup& group : info->benchGroups)
        if (group.id == pass.group) return info->name == group.label ? group.label : info->name + ": " + group.label;
    return pass.group;
}

}  // namespace

void FrameStats::add(const std::vector<PassTiming>& passes, double cpuMs)
{
    std::map<std::string, std::deque<double>> next;  // only the keys of this frame stay
    double gpuMs = 0.0;
    for (const PassTiming& pass : passes) {
        add_sample(next, pass_key(pass), pass.gpuMs);
        gpuMs += pass.gpuMs;
    }
    add_sample(next, "frame/gpu", gpuMs);
    add_sample(next, "frame/cpu", cpuMs);
    samples_ = std::move(next);
    lastFrame_ = passes;
    gpuHistory_.push_back(float(gpuMs));
    if (gpuHistory_.size() > kHistoryFrames) gpuHistory_.erase(gpuHistory_.begin());
}

void FrameStats::add_sample(std::map<std::string, std::deque<double>>& next, const std::string& key, double value)
{
    std::deque<double>& values = next[key];
    if (values.empty()) {
        const auto old = samples_.find(key);
        if (old != samples_.end()) values = std::move(old->second);
    }
    values.push_back(value);
    if (values.size() > kMedianFrames) values.pop_front();
}

double FrameStats::median_of(const std::string& key) const
{
    const auto found = samples_.find(key);
    return found == samples_.end() ? 0.0 : median({found->second.begin(), found->second.end()});
}

std::vector<FrameStats::Group> FrameStats::groups() const
{
    std::vector<Group> groups;
    for (const PassTiming& pass : lastFrame_) {
        const std::string label = group_label(pass);
        auto group = std::find_if(groups.begin(), groups.end(), [&](const Group& g) { return g.label == label; });
        if (group == groups.end()) group = groups.insert(groups.end(), Group{label, 0.0, {}});
        const double ms = median_of(pass_key(pass));
        group->passes.push_back({pass.name, ms});
        group->ms += ms;
    }
    return groups;
}

}  // namespace medusa::app
