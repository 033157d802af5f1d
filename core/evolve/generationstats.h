#pragma once

#include "core/evolve/geneticoperators.h"

namespace bebal {

// Two plain records of a run's progress, shared by Evolution, RunLog and Checkpoint.
// Generations are numbered from 1 (thesis §5.7: 0001.gen is the first), individuals from 0
// (the row of NNNN.gen, as the thesis's "i ∈ 0 …"), everywhere.

/// What one evaluated generation came to: a row of results.csv plus its best individual.
struct GenerationStats {
    int generation = 1;      ///< 1-based: 1 is the initial population
    double minFitness = 0;   ///< over all individuals, failed ones counting as 0
    double avgFitness = 0; ///< mean fitness of the generation
    double maxFitness = 0; ///< best fitness of the generation
    double timeSeconds = 0;  ///< summed wall time of the generation's evaluations (all trials), s
    int bestIndividual = 0;  ///< 0-based index of the fittest (lowest index on a tie)
    Genome best;             ///< its genes
    int failures = 0;        ///< individuals that failed (fitness set to 0)
    friend bool operator==(const GenerationStats&, const GenerationStats&) = default;
};

/// The fittest individual of a run so far (the first to reach that fitness wins ties).
struct BestIndividual {
    int generation = 0;  ///< 1-based; 0 until a generation has been evaluated
    int individual = -1; ///< 0-based; -1 until a generation has been evaluated
    double fitness = 0; ///< its fitness
    Genome genes; ///< its genes, GENES order
    friend bool operator==(const BestIndividual&, const BestIndividual&) = default;
};

} // namespace bebal
