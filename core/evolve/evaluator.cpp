#include "core/evolve/evaluator.h"

#include <cmath>

namespace bebal {

namespace {

/// Why a single trial's result cannot count, or an empty string if it can.
QString problemOf(const Evaluation& e)
{
    if (e.failed)
        return e.failure.isEmpty() ? QStringLiteral("failed") : e.failure;
    if (std::isnan(e.fitness))
        return QStringLiteral("fitness is nan");
    if (std::isinf(e.fitness))
        return e.fitness > 0 ? QStringLiteral("fitness is inf") : QStringLiteral("fitness is -inf");
    return {};
}

/// The element-wise mean of `field` over the trials (summed in trial order), or empty if a
/// trial lacks it or the lengths differ.
std::vector<double> meanOf(std::span<const Evaluation> trials, std::vector<double> Evaluation::* field)
{
    const size_t n = (trials.front().*field).size();
    if (n == 0)
        return {};
    std::vector<double> sum(n, 0.0);
    for (const Evaluation& e : trials) {
        if ((e.*field).size() != n)
            return {};
        for (size_t i = 0; i < n; ++i)
            sum[i] += (e.*field)[i];
    }
    for (double& v : sum)
        v /= static_cast<double>(trials.size());
    return sum;
}

} // namespace

Evaluation combineTrials(std::span<const Evaluation> trials)
{
    Evaluation out;
    if (trials.empty()) {
        out.failed = true;
        out.failure = QStringLiteral("no trials");
        return out;
    }
    double sum = 0;
    for (std::size_t t = 0; t < trials.size(); ++t) {
        const Evaluation& e = trials[t];
        out.wallMs += e.wallMs;
        out.simTime += e.simTime;
        sum += e.fitness;
        if (out.failed)
            continue;
        if (const QString problem = problemOf(e); !problem.isEmpty()) {
            out.failed = true;
            out.failure = trials.size() == 1 ? problem : QStringLiteral("trial %1: %2").arg(t).arg(problem);
        }
    }
    // Summing in trial order and dividing once keeps the mean bit-identical whatever order the
    // trials finished in.
    out.fitness = out.failed ? 0.0 : sum / static_cast<double>(trials.size());
    if (!std::isfinite(out.fitness)) {
        out.failed = true;
        out.failure = QStringLiteral("the mean fitness overflows");
        out.fitness = 0;
    }
    out.metrics = meanOf(trials, &Evaluation::metrics);
    out.terms = meanOf(trials, &Evaluation::terms);
    return out;
}

} // namespace bebal
