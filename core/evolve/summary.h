#pragma once

#include "core/evolve/statistics.h"

#include <QString>
#include <QStringList>
#include <array>
#include <expected>
#include <vector>

namespace bebal {

/// min/avg/max fitness of one generation, or their means over some generations.
struct FitnessTriple {
    double min = 0;
    double avg = 0;
    double max = 0;
    friend bool operator==(const FitnessTriple&, const FitnessTriple&) = default;
};

/// A run's fitness per generation, as its results.csv holds it (generation 1 first).
struct RunFitness {
    QString folder;                     ///< the run folder, as given
    std::vector<FitnessTriple> perGeneration;

    /// Reads `folder/results.csv` (header generation,min_fitness,avg_fitness,max_fitness,time;
    /// generations 1, 2, … in order). A message naming the file, line and what is wrong, with a
    /// hint, if the folder is not a run folder or the file is damaged or has no generation.
    [[nodiscard]] static std::expected<RunFitness, QString> read(const QString& folder);
    /// Means of min, avg and max over the first `n` generations (all if the run has fewer).
    [[nodiscard]] FitnessTriple firstGenerations(int n = 10) const;
    /// … over the last `n` generations.
    [[nodiscard]] FitnessTriple lastGenerations(int n = 10) const;
};

/// A mean and the sample standard deviation (n − 1; 0 for a single value).
struct MeanSd {
    double mean = 0;
    double sd = 0;
};
[[nodiscard]] MeanSd meanSd(const std::vector<double>& values);

/// One setting's runs summarised across runs, in the shape of thesis Table 6.1: the per-run
/// means over the first and the last 10 generations of min/avg/max fitness, then mean ± sd of
/// those across the runs; and per generation the mean ± sd across runs (the band chart).
struct SettingSummary {
    QString label;
    int runs = 0;
    int generations = 0;
    std::array<MeanSd, 3> first{}; ///< min, avg, max over the first 10 generations
    std::array<MeanSd, 3> last{};  ///< … the last 10
    /// Per row (min, avg, max): the mean change from the first to the last 10 generations over
    /// the runs, with its 95 % confidence interval (paired: each run's own change) …
    std::array<stats::MeanChange, 3> change{};
    /// … and the Mann–Whitney U test of the runs' last-10 values against their first-10 values.
    std::array<stats::MannWhitney, 3> test{};
    std::vector<std::array<MeanSd, 3>> perGeneration; ///< min, avg, max per generation

    /// Refused (a message with a hint) if the runs have different numbers of generations:
    /// they are then not runs of one setting (or some are not finished).
    [[nodiscard]] static std::expected<SettingSummary, QString> of(const QString& label, const std::vector<RunFitness>& runs);
};

/// The table bebal summarize prints: per setting three rows (min, avg, max), columns
/// "first 10 gen." and "last 10 gen.", each "mean ± sd", then the change with its 95 %
/// confidence interval and the Mann–Whitney p-value, plus the number of runs.
[[nodiscard]] QString summaryTable(const std::vector<SettingSummary>& summaries);

} // namespace bebal
