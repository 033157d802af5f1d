#pragma once

// The two versions save_child writes over and over (tst_killsave kills it mid-save): large
// enough that each save takes milliseconds, different enough that any mix of them shows.

#include "core/evolve/checkpoint.h"
#include "core/evolve/evaluator.h"

#include <QStringList>

#include <vector>

namespace bebal::reliability {

constexpr int kSaveIndividuals = 200;
constexpr int kSaveGenes = 20;
constexpr int kSaveGeneration = 5; ///< the NNNN.gen written (0005.gen)
constexpr int kSaveHistory = 150; ///< rows of results.csv, generations of the checkpoint

inline QStringList saveGeneNames()
{
    QStringList names;
    for (int g = 0; g < kSaveGenes; ++g)
        names << QStringLiteral("VAR_GENE_%1").arg(g);
    return names;
}

/// A value that depends on the version, so that version 0 and 1 differ everywhere.
inline double saveValue(int version, int i, int j) { return (version + 1) * 0.001 * (i + 1) + j * 1.0 / 7.0; }

inline Population savePopulation(int version)
{
    Population p(kSaveIndividuals, Genome(kSaveGenes));
    for (int i = 0; i < kSaveIndividuals; ++i)
        for (int j = 0; j < kSaveGenes; ++j)
            p[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = saveValue(version, i, j);
    return p;
}

inline std::vector<Evaluation> saveEvaluations(int version)
{
    std::vector<Evaluation> e(kSaveIndividuals);
    for (int i = 0; i < kSaveIndividuals; ++i) {
        e[static_cast<std::size_t>(i)].fitness = saveValue(version, i, 3) * 10;
        e[static_cast<std::size_t>(i)].wallMs = 1.5 + version;
    }
    return e;
}

inline GenerationStats saveStats(int version, int generation)
{
    GenerationStats s;
    s.generation = generation;
    s.minFitness = version;
    s.avgFitness = generation * 0.5 + version;
    s.maxFitness = generation + version * 0.25;
    s.timeSeconds = 0.125;
    s.bestIndividual = version;
    s.best = Genome(kSaveGenes, version + 0.5);
    return s;
}

inline std::vector<GenerationStats> saveHistory(int version)
{
    std::vector<GenerationStats> h;
    for (int g = 1; g <= kSaveHistory; ++g)
        h.push_back(saveStats(version, g));
    return h;
}

inline BestIndividual saveBest(int version)
{
    return {kSaveGeneration, version, 100.0 + version, savePopulation(version).front()};
}

inline Checkpoint saveCheckpoint(int version)
{
    Checkpoint c;
    c.experiment = QStringLiteral("/nowhere/version-%1.exp").arg(version);
    c.settings = {{u"POPULATION_SIZE"_qs, QString::number(kSaveIndividuals)}, {u"SEED"_qs, u"1"_qs}};
    c.geneNames = saveGeneNames();
    c.generation = kSaveHistory + version;
    c.population = savePopulation(version);
    for (int i = 0; i < kSaveIndividuals; ++i)
        c.fitness.push_back(saveValue(version, i, 3) * 10);
    c.failed.assign(c.fitness.size(), false); // as Checkpoint::load() reads it back
    c.history = saveHistory(version);
    for (int g = kSaveHistory + 1; g <= c.generation; ++g)
        c.history.push_back(saveStats(version, g));
    c.best = saveBest(version);
    return c;
}

/// The .var best.var is written from: every gene, and a constant.
inline QString saveVarText()
{
    QString text = QStringLiteral("# genes for the kill-during-save check\nVAR_CONSTANT 42\n");
    for (const QString& name : saveGeneNames())
        text += name + QStringLiteral(" 0\n");
    return text;
}

} // namespace bebal::reliability
