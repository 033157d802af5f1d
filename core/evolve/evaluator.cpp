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
    return out;
}

} // namespace bebal
