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

/// The next generation from `parents` and their fitness (SPEC §8): copies of the NUM_ELITE
/// fittest (rankByFitness order) unchanged first; then, pair by pair, two tournament winners
/// (TOURNAMENT_SIZE, TOURNAMENT_P) are crossed (CROSSOVER_RATE) and both children
/// creep-mutated (MUTATION_RATE, CREEP, GENE_RANGES) and appended, the second child only if
/// there is room. Returns POPULATION_SIZE genomes.
[[nodiscard]] Population breed(const Population& parents, std::span<const double> fitness,
                               const ExperimentFile& settings, Random& rng);

} // namespace bebal
