#pragma once

#include "core/control/random.h"
#include "core/formats/experimentfile.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace bebal {

/// A chromosome: the GENES' values, in GENES order (thesis §2.5.1).
using Genome = std::vector<double>;
/// One generation's genomes, indexed by individual.
using Population = std::vector<Genome>;

// The genetic operators of thesis §2.5 / SPEC §8, as pure functions. Every random draw comes
// from the Random passed in, so a caller that seeds it the same way gets the same result.

/// The seed of the Random that makes generation `generation`'s population (generations are
/// numbered from 1: the initial population for generation 1, breeding from generation - 1
/// otherwise): Random::mix(seed, generation - 1, 0xB1EED). The generation's 0-based index
/// goes into the mix, so a SEED gives the same run it gave before generations were numbered
/// from 1. Deriving it per generation, instead of carrying one stream through the run, makes
/// a run resumable from its population alone and independent of evaluation order.
[[nodiscard]] std::uint64_t breedingSeed(std::uint64_t seed, int generation);
/// The seed of one trial of individual `individual` (0-based) of generation `generation`
/// (1-based), trial `trial` (0-based): Random::mix(seed, generation - 1, individual, trial).
[[nodiscard]] std::uint64_t trialSeed(std::uint64_t seed, int generation, int individual, int trial);

/// Thesis §2.5.2: `size` copies of `initial`. The first is unchanged; every other copy is
/// creep-mutated on every gene (creepMutate with rate 1), so it lies within `ranges`
/// even if `initial` does not. `ranges.size()` must equal `initial.size()`.
[[nodiscard]] Population initialPopulation(const Genome& initial, int size, std::span<const GeneRange> ranges,
                                           double creep, Random& rng);

/// Thesis §2.5.4 tournament selection; returns the winner's index into `fitness`.
/// Picks min(size, n) distinct individuals at random (size < 1 counts as 1), then holds a
/// series of duels: the first pick is the current winner; each further pick challenges it, and
/// with probability `p` the fitter of the two (the current winner on a tie) goes on, otherwise
/// the other one. Draws: one per pick, one per duel.
[[nodiscard]] std::size_t tournamentSelect(std::span<const double> fitness, int size, double p, Random& rng);

/// Thesis §2.5.6 single-point crossover. With probability `rate` (one draw) and n >= 2 genes,
/// picks a point in [1, n-1] (a second draw) and returns crossoverAt(a, b, point); otherwise
/// returns copies of a and b. n == 1 never crosses.
[[nodiscard]] std::pair<Genome, Genome> crossover(const Genome& a, const Genome& b, double rate, Random& rng);
/// Children of a and b swapped after gene `point`: {a[0,point) + b[point,n), b[0,point) + a[point,n)}.
[[nodiscard]] std::pair<Genome, Genome> crossoverAt(const Genome& a, const Genome& b, std::size_t point);

/// Thesis §2.5.7 creep mutation: each gene i, with probability `rate` (one draw per gene),
/// gets U(-d, d) added (a second draw), d = creep × (max_i − min_i), and is clamped to
/// [min_i, max_i]. Genes not drawn for mutation are left as they are (not clamped).
void creepMutate(Genome& genome, std::span<const GeneRange> ranges, double rate, double creep, Random& rng);

/// Individual indices, fittest first; equal fitness keeps the lower index first.
[[nodiscard]] std::vector<std::size_t> rankByFitness(std::span<const double> fitness);

/// Where a genome's genes are (docs/experiments.md "Evolving the structure"): the `numeric`
/// GENES first, then `order` ranks (ORDER_GENES: a permutation of 0 … order-1, one rank per
/// behaviour, 0 = highest priority), then `switches` bits (SWITCH_GENES: 1 on, 0 off).
struct GenomeLayout {
    std::size_t numeric = 0;  ///< GENES
    std::size_t order = 0;    ///< ORDER_GENES
    std::size_t switches = 0; ///< SWITCH_GENES
    bool insertMutation = false; ///< ORDER_MUTATION insert (else swap)
    double structureRate = 0.1;  ///< STRUCTURE_MUTATION_RATE
    /// Any structure genes at all.
    [[nodiscard]] bool hasStructure() const { return order + switches > 0; }
};
/// The layout an experiment's genomes have.
[[nodiscard]] GenomeLayout genomeLayout(const ExperimentFile& settings);

/// Order crossover (OX) of two rank vectors of the same length k ≥ 2 (each a permutation of
/// 0 … k-1). Works on the sequences they encode (behaviour by priority): two cut points
/// 0 ≤ i ≤ j < k are drawn (two draws); child 1 keeps a's sequence in [i, j] and takes the
/// other behaviours in b's sequence order, starting after j and wrapping around; child 2 the
/// same with a and b exchanged. Both children are permutations.
[[nodiscard]] std::pair<Genome, Genome> orderCrossover(const Genome& a, const Genome& b, Random& rng);
/// Swap mutation: two distinct behaviours (two draws) exchange their ranks. k < 2: no change.
void swapMutate(Genome& ranks, Random& rng);
/// Insert mutation: one behaviour (a draw) is taken out of the sequence and put back at
/// another position (a draw); the ones between shift by one. k < 2: no change.
void insertMutate(Genome& ranks, Random& rng);
/// Uniform crossover of bit vectors: each position (one draw each) is exchanged with probability 0.5.
[[nodiscard]] std::pair<Genome, Genome> uniformCrossover(const Genome& a, const Genome& b, Random& rng);
/// Each bit flips with probability `rate` (one draw per bit).
void flipMutate(Genome& bits, double rate, Random& rng);
/// A uniformly random permutation of 0 … k-1 as ranks (Fisher–Yates, k-1 draws).
[[nodiscard]] Genome randomRanks(std::size_t k, Random& rng);

/// Appends the structure genes to an initial population of numeric genomes: individual 0 gets
/// the file's structure (ranks 0 … order-1, every switch on); every other one a random order
/// (randomRanks) and the switches of the file flipped with the layout's structure rate.
/// Draws come from `rng` only, so the numeric genes are those initialPopulation() gave.
void appendInitialStructure(Population& population, const GenomeLayout& layout, Random& rng);

/// The next generation from `parents` and their fitness (SPEC §8): copies of the NUM_ELITE
/// fittest (rankByFitness order) unchanged first; then, pair by pair, two tournament winners
/// (TOURNAMENT_SIZE, TOURNAMENT_P) are crossed (CROSSOVER_RATE) and both children
/// creep-mutated (MUTATION_RATE, CREEP, GENE_RANGES) and appended, the second child only if
/// there is room. Returns POPULATION_SIZE genomes. With structure genes (genomeLayout()), the
/// numeric operators see the GENES part only, drawing from `rng` exactly as without them; each
/// pair's structure is then crossed (CROSSOVER_RATE: orderCrossover, uniformCrossover) and
/// mutated (STRUCTURE_MUTATION_RATE: one swap or insert move per child, flipMutate) with draws
/// from a second generator seeded from `rng`'s state (rng itself is not advanced by it).
[[nodiscard]] Population breed(const Population& parents, std::span<const double> fitness,
                               const ExperimentFile& settings, Random& rng);

} // namespace bebal
