#pragma once

// Test-only evaluators and settings shared by the evolve tests and evolve_child.

#include "core/control/random.h"
#include "core/evolve/evaluator.h"
#include "core/formats/experimentfile.h"
#include "core/formats/varfile.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

namespace bebal::test {

/// fitness = 100 − Σ (g − 3)² + U(−1, 1) drawn from Random(seed), floored at 0 — plus an
/// optional seed-dependent sleep in [0, maxDelayMicros) so that jobs finish out of order,
/// and an optional fixed sleep (to make a run slow enough to kill). The delay never changes
/// the result.
class QuadraticEvaluator : public Evaluator {
public:
    explicit QuadraticEvaluator(int maxDelayMicros = 0, int fixedDelayMicros = 0)
        : m_maxDelayMicros(maxDelayMicros), m_fixedDelayMicros(fixedDelayMicros)
    {
    }
    Evaluation evaluate(std::span<const double> genes, std::uint64_t seed) const override
    {
        Random rng(seed);
        double f = 100;
        for (double g : genes)
            f -= (g - 3) * (g - 3);
        f += rng.uniform(-1, 1);
        const int delay = m_fixedDelayMicros + (m_maxDelayMicros > 0 ? static_cast<int>(rng.below(static_cast<std::uint64_t>(m_maxDelayMicros))) : 0);
        if (delay > 0)
            std::this_thread::sleep_for(std::chrono::microseconds(delay));
        Evaluation e;
        e.fitness = std::max(f, 0.0);
        e.simTime = 1;
        return e;
    }

private:
    int m_maxDelayMicros;
    int m_fixedDelayMicros;
};

/// QuadraticEvaluator, except: a first gene above 5 gives NaN, a first gene below -5 throws,
/// a second gene above 6 reports a failure, and a second gene below -6 gives a negative fitness.
class FaultyEvaluator : public QuadraticEvaluator {
public:
    Evaluation evaluate(std::span<const double> genes, std::uint64_t seed) const override
    {
        if (genes[0] > 5)
            return Evaluation{std::numeric_limits<double>::quiet_NaN(), false, {}, 0, 0, {}, {}};
        if (genes[0] < -5)
            throw std::runtime_error("robot left the world");
        if (genes[1] > 6)
            return Evaluation{0, true, QStringLiteral("world file missing"), 0, 0, {}, {}};
        if (genes[1] < -6)
            return Evaluation{-2.5, false, {}, 0, 0, {}, {}};
        return QuadraticEvaluator::evaluate(genes, seed);
    }
};

/// Three genes over [-10, 10], population 12, 8 generations, 2 trials, seed 42.
inline ExperimentFile quadraticSettings(const QString& logFolder)
{
    ExperimentFile e;
    e.crossoverRate = 0.8;
    e.mutationRate = 0.5;
    e.numElite = 2;
    e.populationSize = 12;
    e.tournamentSize = 2;
    e.tournamentP = 0.9;
    e.creep = 0.2;
    e.generations = 8;
    e.trials = 2;
    e.seed = 42;
    e.threads = 1;
    e.genes = {QStringLiteral("A"), QStringLiteral("B"), QStringLiteral("C")};
    e.geneRanges = {{-10, 10}, {-10, 10}, {-10, 10}};
    e.logFolder = logFolder;
    return e;
}

/// The .var the quadratic settings evolve: a comment, the genes and one other variable.
inline VarFile quadraticVars()
{
    return *VarFile::parse(QStringLiteral("# start values\nA 0\nB 1\nOTHER 5 # not a gene\nC -2\n"),
                           QStringLiteral("q.var"));
}

} // namespace bebal::test
