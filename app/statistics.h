// The one definition of the medians and percentiles the bench, its copy reference and the demo
// overlay report: linear interpolation between the two nearest ranks.
#pragma once

#include <algorithm>
#include <utility>
#include <vector>

namespace medusa::app {

inline double percentile(std::vector<double> values, double p)
{
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const double index = p * double(values.size() - 1);
    const size_t lo = static_cast<size_t>(index);
    const size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (values[hi] - values[lo]) * (index - double(lo));
}

inline double median(std::vector<double> values)
{
    return percentile(std::move(values), 0.5);
}

}  // namespace medusa::app
