#pragma once

#include "core/evolve/evaluator.h"
#include "core/experiment/experimentloader.h"
#include "core/experiment/trialfunctionvalues.h"

#include <QStringList>
#include <expected>
#include <functional>
#include <memory>
#include <mutex>
#include <unordered_map>

namespace bebal {

class FitnessBreakdown;
class FitnessExpression;
class Registry;
class Trial;

/// C++ alternatives to the FITNESS / ABORT expressions (SPEC §7): both receive the trial's
/// metrics and the live variable values (Program::variableNames order). Thread-safe required.
using FitnessFunction = std::function<double(const TrialMetrics& metrics, std::span<const double> variables)>;
using AbortFunction = std::function<bool(const TrialMetrics& metrics, std::span<const double> variables)>;

/// Evaluates a genome by running one trial of the experiment (Evaluator for the GA).
class TrialEvaluator : public Evaluator {
public:
    /// Uses the experiment's FITNESS / ABORT expressions; `fitness` / `abort`, if given, take
    /// precedence (the C++ API). Fails if there is no fitness at all.
    [[nodiscard]] static std::expected<std::shared_ptr<TrialEvaluator>, Diagnostics>
    create(const LoadedExperiment& experiment, FitnessFunction fitness = {}, AbortFunction abort = {});
    ~TrialEvaluator() override;

    [[nodiscard]] Evaluation evaluate(std::span<const double> genes, std::uint64_t seed) const override;
    /// The robot whose control cycle the trial with `seed` is in, the simulated time, and the
    /// custom behaviours its controller may be running (they are what can fail to return).
    [[nodiscard]] QString activity(std::uint64_t seed) const override;
    /// Runs a trial and returns its metrics too (for `bebal replay`); `afterStep`, if given,
    /// sees the trial after every step (movement logs).
    [[nodiscard]] Evaluation evaluate(std::span<const double> genes, std::uint64_t seed, TrialMetrics* metrics,
                                      const std::function<void(const Trial&)>& afterStep = {}) const;
    /// The setup every trial runs (shared, read-only).
    [[nodiscard]] const TrialSetup& setup() const { return *m_setup; }
    /// The variable values a genome gives (the .var values with the genes applied).
    [[nodiscard]] std::vector<double> variablesFor(std::span<const double> genes) const;
    /// The setup a genome's trials run: setup() itself, or with structure genes
    /// (ORDER_GENES, SWITCH_GENES) a copy whose program has the genome's structure.
    [[nodiscard]] std::shared_ptr<const TrialSetup> setupFor(std::span<const double> genes) const;

private:
    TrialEvaluator() = default;
    std::shared_ptr<const TrialSetup> m_setup;
    std::vector<int> m_geneVariables;
    ControllerStructure m_structure;
    std::vector<double> m_baseValues;
    std::unique_ptr<FitnessExpression> m_fitnessExpression; ///< prototype, cloned per trial
    std::unique_ptr<FitnessExpression> m_abortExpression;
    std::unique_ptr<FitnessBreakdown> m_breakdown; ///< of m_fitnessExpression; prototype, cloned per trial
    /// The plugins' fitness functions and abort conditions the expressions read (their values
    /// follow the metrics and the variables).
    TrialFunctionValues m_fitnessFunctions;
    TrialFunctionValues m_abortFunctions;
    std::size_t m_functionCount = 0;
    FitnessFunction m_fitness;
    AbortFunction m_abort;
    mutable std::mutex m_runningMutex;
    mutable std::unordered_multimap<std::uint64_t, const Trial*> m_running; ///< guarded by m_runningMutex
};

} // namespace bebal
