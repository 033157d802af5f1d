#include "core/experiment/livetrace.h"

#include <algorithm>

namespace bebal {

void writeExpressionValues(const TrialMetrics& metrics, std::span<const double> variables, std::vector<double>& out)
{
    constexpr auto metricCount = static_cast<size_t>(TrialMetrics::kCount);
    out.resize(metricCount + variables.size());
    metrics.writeValues(out.data());
    std::copy(variables.begin(), variables.end(), out.begin() + static_cast<std::ptrdiff_t>(metricCount));
}

void TimelineDelta::applyTo(BehaviourTimeline& timeline) const
{
    if (restart)
        timeline.reset(robots);
    if (truncateTo >= 0)
        timeline.truncate(truncateTo);
    timeline.setBehaviourNames(names);
    for (const Added& a : added)
        timeline.append(a.robot, a.run);
    timeline.setCycles(cycles);
}

} // namespace bebal
