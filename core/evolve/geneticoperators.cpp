#include "core/evolve/geneticoperators.h"

#include <QtGlobal>

#include <algorithm>
#include <numeric>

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

Population breed(const Population& parents, std::span<const double> fitness, const ExperimentFile& settings,
                 Random& rng)
{
    Q_ASSERT(parents.size() == fitness.size() && !parents.empty());
    const auto size = static_cast<std::size_t>(std::max(settings.populationSize, 1));
    const std::span<const GeneRange> ranges = rangesOf(settings);
    Population next;
    next.reserve(size);

    const std::vector<std::size_t> ranked = rankByFitness(fitness);
    const std::size_t elite = std::min({static_cast<std::size_t>(std::max(settings.numElite, 0)), size, ranked.size()});
    for (std::size_t k = 0; k < elite; ++k)
        next.push_back(parents[ranked[k]]);

    while (next.size() < size) {
        const std::size_t a = tournamentSelect(fitness, settings.tournamentSize, settings.tournamentP, rng);
        const std::size_t b = tournamentSelect(fitness, settings.tournamentSize, settings.tournamentP, rng);
        auto [first, second] = crossover(parents[a], parents[b], settings.crossoverRate, rng);
        creepMutate(first, ranges, settings.mutationRate, settings.creep, rng);
        next.push_back(std::move(first));
        if (next.size() < size) {
            creepMutate(second, ranges, settings.mutationRate, settings.creep, rng);
            next.push_back(std::move(second));
        }
    }
    return next;
}

} // namespace bebal
