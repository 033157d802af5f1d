#pragma once

#include <QString>

#include <cstdint>
#include <span>
#include <vector>

namespace bebal {

/// The outcome of one trial of one individual (or, combined, of all its trials).
struct Evaluation {
    double fitness = 0;  ///< finite (of any sign) when !failed; NaN or inf fails the individual
    bool failed = false; ///< the trial could not be run or scored: the flag, not the fitness, says so (fitness is then 0 and means nothing)
    QString failure;     ///< why, for run.log (lower-case start, no trailing period)
    double simTime = 0;  ///< seconds of simulated time the trial ran (informational)
    double wallMs = 0;   ///< wall time of the evaluate() call in ms; measured and set by EvaluatorPool
    /// The trial's metrics in FitnessExpression::metricNames() order (combined: the mean over the
    /// trials); empty when the evaluator does not report them (an MPI worker, a custom Evaluator).
    std::vector<double> metrics;
    /// The FITNESS expression's breakdown (FitnessBreakdown::parts() order; combined: the mean
    /// over the trials); empty when unknown. Informational: never logged, never bred on.
    std::vector<double> terms;
};

/// Scores a genome: one trial of an experiment (SPEC §8). The GA engine knows nothing else
/// about what is being evolved.
class Evaluator {
public:
    virtual ~Evaluator() = default;

    /// Runs one trial of the genome `genes` (in GENES order) and scores it.
    /// Thread-safe: called concurrently from the pool's worker threads, with distinct arguments.
    /// `seed` is derived from SEED, generation, individual and trial; the result must depend only
    /// on `genes` and `seed` (this is what makes a run identical for any THREADS).
    /// An exception thrown here is caught at the worker boundary and fails the trial.
    [[nodiscard]] virtual Evaluation evaluate(std::span<const double> genes, std::uint64_t seed) const = 0;
    /// What the evaluation running with `seed` is doing, for a watchdog's message about a trial
    /// that does not return ("robot 'r1' is in its control cycle at 2.3 s …"), or an empty
    /// string if the evaluator cannot tell. Called from another thread while evaluate() runs.
    [[nodiscard]] virtual QString activity(std::uint64_t seed) const
    {
        Q_UNUSED(seed);
        return {};
    }
};

/// Folds the trials of one individual into its evaluation: fitness = mean over the trials,
/// wallMs and simTime = sums; metrics and terms = means when every trial has them (same
/// length), else empty. A negative fitness counts like any other. Any failed trial, or
/// a trial fitness that is NaN or infinite, fails the individual: `failed` set, fitness 0 (which
/// means nothing then), and `failure` names the first bad trial, e.g. "trial 1: fitness is nan".
/// An empty span is a failure ("no trials").
[[nodiscard]] Evaluation combineTrials(std::span<const Evaluation> trials);

} // namespace bebal
