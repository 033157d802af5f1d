#include "core/evolve/geneticoperators.h"

#include <QtGlobal>

#include <algorithm>
#include <numeric>
#include <tuple>

namespace bebal {

namespace {

constexpr std::uint64_t kBreedingSalt = 0xB1EED;

std::span<const GeneRange> rangesOf(const ExperimentFile& settings)
{
    return {settings.geneRanges.constData(), static_cast<std::size_t>(settings.geneRanges.size())};
}

} // namespace

std::uint64_t breedingSeed(std::uint64_t seed, int generation)
{
    return Random::mix(seed, static_cast<std::uint64_t>(generation - 1), kBreedingSalt);
}

std::uint64_t trialSeed(std::uint64_t seed, int generation, int individual, int trial)
{
    return Random::mix(seed, static_cast<std::uint64_t>(generation - 1), static_cast<std::uint64_t>(individual),
                       static_cast<std::uint64_t>(trial));
}

Population initialPopulation(const Genome& initial, int size, std::span<const GeneRange> ranges, double creep,
                             Random& rng)
{
    Population population;
    population.reserve(static_cast<std::size_t>(std::max(size, 0)));
    for (int i = 0; i < size; ++i) {
        Genome g = initial;
        if (i > 0)
            creepMutate(g, ranges, 1.0, creep, rng);
        population.push_back(std::move(g));
    }
    return population;
}

std::size_t tournamentSelect(std::span<const double> fitness, int size, double p, Random& rng)
{
    Q_ASSERT(!fitness.empty());
    const std::size_t n = fitness.size();
    const std::size_t picks = std::clamp<std::size_t>(static_cast<std::size_t>(std::max(size, 1)), 1, n);
    // Partial Fisher–Yates: the first `picks` entries become distinct random individuals.
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    for (std::size_t k = 0; k < picks; ++k)
        std::swap(order[k], order[k + rng.below(n - k)]);

    std::size_t winner = order[0];
    for (std::size_t k = 1; k < picks; ++k) {
        const std::size_t challenger = order[k];
        const bool challengerFitter = fitness[challenger] > fitness[winner];
        const std::size_t fitter = challengerFitter ? challenger : winner;
        const std::size_t weaker = challengerFitter ? winner : challenger;
        winner = rng.uniform() < p ? fitter : weaker;
    }
    return winner;
}

std::pair<Genome, Genome> crossoverAt(const Genome& a, const Genome& b, std::size_t point)
{
    Q_ASSERT(a.size() == b.size() && point <= a.size());
    Genome first(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(point));
    first.insert(first.end(), b.begin() + static_cast<std::ptrdiff_t>(point), b.end());
    Genome second(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(point));
    second.insert(second.end(), a.begin() + static_cast<std::ptrdiff_t>(point), a.end());
    return {std::move(first), std::move(second)};
}

std::pair<Genome, Genome> crossover(const Genome& a, const Genome& b, double rate, Random& rng)
{
    Q_ASSERT(a.size() == b.size());
    const bool cross = rng.uniform() < rate;
    if (!cross || a.size() < 2)
        return {a, b};
    const std::size_t point = 1 + static_cast<std::size_t>(rng.below(a.size() - 1));
    return crossoverAt(a, b, point);
}

void creepMutate(Genome& genome, std::span<const GeneRange> ranges, double rate, double creep, Random& rng)
{
    Q_ASSERT(genome.size() == ranges.size());
    for (std::size_t i = 0; i < genome.size() && i < ranges.size(); ++i) {
        if (!(rng.uniform() < rate))
            continue;
        const GeneRange& r = ranges[i];
        // Halves first: max − min overflows for ranges near ±DBL_MAX, and an infinite step
        // times a zero draw would make NaN. Here the product is finite and the sum at worst
        // ±inf, which the clamp brings back into the range.
        const double halfStep = creep * (0.5 * r.max - 0.5 * r.min);
        const double offset = 2.0 * ((2.0 * rng.uniform() - 1.0) * halfStep);
        genome[i] = std::min(std::max(genome[i] + offset, r.min), r.max);
    }
}

std::vector<std::size_t> rankByFitness(std::span<const double> fitness)
{
    std::vector<std::size_t> order(fitness.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return fitness[a] > fitness[b]; });
    return order;
}

GenomeLayout genomeLayout(const ExperimentFile& settings)
{
    return GenomeLayout{static_cast<std::size_t>(settings.genes.size()), static_cast<std::size_t>(settings.orderGenes.size()),
                        static_cast<std::size_t>(settings.switchGenes.size()), settings.orderMutation == u"insert",
                        settings.structureMutationRate};
}

namespace {

/// Ranks (behaviour → slot) to the sequence they encode (slot → behaviour), and back.
std::vector<std::size_t> sequenceOf(const Genome& ranks)
{
    std::vector<std::size_t> k(ranks.size());
    std::iota(k.begin(), k.end(), std::size_t{0});
    std::stable_sort(k.begin(), k.end(), [&](std::size_t a, std::size_t b) { return ranks[a] < ranks[b]; });
    return k;
}

Genome ranksOf(const std::vector<std::size_t>& sequence)
{
    Genome ranks(sequence.size());
    for (std::size_t slot = 0; slot < sequence.size(); ++slot)
        ranks[sequence[slot]] = static_cast<double>(slot);
    return ranks;
}

std::vector<std::size_t> oxChild(const std::vector<std::size_t>& keep, const std::vector<std::size_t>& fill, std::size_t i, std::size_t j)
{
    const std::size_t k = keep.size();
    std::vector<std::size_t> child(k);
    std::vector<bool> used(k, false);
    for (std::size_t p = i; p <= j; ++p) {
        child[p] = keep[p];
        used[keep[p]] = true;
    }
    std::size_t slot = (j + 1) % k;
    for (std::size_t n = 0; n < k; ++n) {
        const std::size_t b = fill[(j + 1 + n) % k];
        if (used[b])
            continue;
        child[slot] = b;
        used[b] = true;
        slot = (slot + 1) % k;
    }
    return child;
}

Genome slice(const Genome& g, std::size_t from, std::size_t count)
{
    return Genome(g.begin() + static_cast<std::ptrdiff_t>(from), g.begin() + static_cast<std::ptrdiff_t>(from + count));
}

void mutateOrder(Genome& ranks, const GenomeLayout& layout, Random& rng)
{
    if (rng.uniform() >= layout.structureRate)
        return;
    if (layout.insertMutation)
        insertMutate(ranks, rng);
    else
        swapMutate(ranks, rng);
}

/// Crosses and mutates the structure parts of two children made from parents `a` and `b`.
void breedStructure(const Genome& a, const Genome& b, Genome& first, Genome& second, const GenomeLayout& layout,
                    double crossoverRate, Random& rng)
{
    const std::size_t at = layout.numeric;
    Genome orderA = slice(a, at, layout.order), orderB = slice(b, at, layout.order);
    Genome bitsA = slice(a, at + layout.order, layout.switches), bitsB = slice(b, at + layout.order, layout.switches);
    if (rng.uniform() < crossoverRate) {
        if (layout.order >= 2)
            std::tie(orderA, orderB) = orderCrossover(orderA, orderB, rng);
        if (layout.switches > 0)
            std::tie(bitsA, bitsB) = uniformCrossover(bitsA, bitsB, rng);
    }
    mutateOrder(orderA, layout, rng);
    mutateOrder(orderB, layout, rng);
    flipMutate(bitsA, layout.structureRate, rng);
    flipMutate(bitsB, layout.structureRate, rng);
    first.resize(at);
    second.resize(at);
    first.insert(first.end(), orderA.begin(), orderA.end());
    first.insert(first.end(), bitsA.begin(), bitsA.end());
    second.insert(second.end(), orderB.begin(), orderB.end());
    second.insert(second.end(), bitsB.begin(), bitsB.end());
}

constexpr std::uint64_t kStructureSalt = 0x57A6C7;

} // namespace

std::pair<Genome, Genome> orderCrossover(const Genome& a, const Genome& b, Random& rng)
{
    Q_ASSERT(a.size() == b.size());
    const std::size_t k = a.size();
    if (k < 2)
        return {a, b};
    std::size_t i = rng.below(k);
    std::size_t j = rng.below(k);
    if (i > j)
        std::swap(i, j);
    const std::vector<std::size_t> sa = sequenceOf(a), sb = sequenceOf(b);
    return {ranksOf(oxChild(sa, sb, i, j)), ranksOf(oxChild(sb, sa, i, j))};
}

void swapMutate(Genome& ranks, Random& rng)
{
    const std::size_t k = ranks.size();
    if (k < 2)
        return;
    const std::size_t p = rng.below(k);
    const std::size_t q = (p + 1 + rng.below(k - 1)) % k; // any position but p
    std::swap(ranks[p], ranks[q]);
}

void insertMutate(Genome& ranks, Random& rng)
{
    const std::size_t k = ranks.size();
    if (k < 2)
        return;
    std::vector<std::size_t> sequence = sequenceOf(ranks);
    const std::size_t from = rng.below(k);
    const std::size_t to = (from + 1 + rng.below(k - 1)) % k; // any other slot
    const std::size_t moved = sequence[from];
    sequence.erase(sequence.begin() + static_cast<std::ptrdiff_t>(from));
    sequence.insert(sequence.begin() + static_cast<std::ptrdiff_t>(to), moved);
    ranks = ranksOf(sequence);
}

std::pair<Genome, Genome> uniformCrossover(const Genome& a, const Genome& b, Random& rng)
{
    Q_ASSERT(a.size() == b.size());
    Genome x = a, y = b;
    for (std::size_t i = 0; i < x.size(); ++i)
        if (rng.uniform() < 0.5)
            std::swap(x[i], y[i]);
    return {x, y};
}

void flipMutate(Genome& bits, double rate, Random& rng)
{
    for (double& bit : bits)
        if (rng.uniform() < rate)
            bit = bit >= 0.5 ? 0.0 : 1.0;
}

Genome randomRanks(std::size_t k, Random& rng)
{
    std::vector<std::size_t> sequence(k);
    std::iota(sequence.begin(), sequence.end(), std::size_t{0});
    for (std::size_t i = k; i > 1; --i)
        std::swap(sequence[i - 1], sequence[rng.below(i)]);
    return ranksOf(sequence);
}

void appendInitialStructure(Population& population, const GenomeLayout& layout, Random& rng)
{
    for (std::size_t n = 0; n < population.size(); ++n) {
        Genome ranks(layout.order);
        std::iota(ranks.begin(), ranks.end(), 0.0);
        Genome bits(layout.switches, 1.0);
        if (n > 0) {
            ranks = randomRanks(layout.order, rng);
            flipMutate(bits, layout.structureRate, rng);
        }
        population[n].resize(layout.numeric);
        population[n].insert(population[n].end(), ranks.begin(), ranks.end());
        population[n].insert(population[n].end(), bits.begin(), bits.end());
    }
}

Population breed(const Population& parents, std::span<const double> fitness, const ExperimentFile& settings,
                 Random& rng)
{
    Q_ASSERT(parents.size() == fitness.size() && !parents.empty());
    const auto size = static_cast<std::size_t>(std::max(settings.populationSize, 1));
    const std::span<const GeneRange> ranges = rangesOf(settings);
    const GenomeLayout layout = genomeLayout(settings);
    // A second stream for the structure, so that the numeric genes draw exactly what they draw
    // without structure genes.
    Random structureRng(Random::mix(Random(rng).next(), kStructureSalt));
    Population next;
    next.reserve(size);

    const std::vector<std::size_t> ranked = rankByFitness(fitness);
    const std::size_t elite = std::min({static_cast<std::size_t>(std::max(settings.numElite, 0)), size, ranked.size()});
    for (std::size_t k = 0; k < elite; ++k)
        next.push_back(parents[ranked[k]]);

    while (next.size() < size) {
        const std::size_t a = tournamentSelect(fitness, settings.tournamentSize, settings.tournamentP, rng);
        const std::size_t b = tournamentSelect(fitness, settings.tournamentSize, settings.tournamentP, rng);
        auto [first, second] = layout.hasStructure()
            ? crossover(slice(parents[a], 0, layout.numeric), slice(parents[b], 0, layout.numeric), settings.crossoverRate, rng)
            : crossover(parents[a], parents[b], settings.crossoverRate, rng);
        creepMutate(first, ranges, settings.mutationRate, settings.creep, rng);
        const bool both = next.size() + 1 < size;
        if (both)
            creepMutate(second, ranges, settings.mutationRate, settings.creep, rng);
        if (layout.hasStructure())
            breedStructure(parents[a], parents[b], first, second, layout, settings.crossoverRate, structureRng);
        next.push_back(std::move(first));
        if (both)
            next.push_back(std::move(second));
    }
    return next;
}

} // namespace bebal
