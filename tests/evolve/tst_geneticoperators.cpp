#include "core/evolve/geneticoperators.h"

#include <QTest>

#include <cmath>
#include <set>

using namespace bebal;

namespace {

/// True if `count` successes in `n` trials are within 5 standard deviations of n·p.
bool binomialOk(int count, int n, double p)
{
    const double mean = n * p;
    const double sd = std::sqrt(n * p * (1 - p));
    return std::abs(count - mean) <= 5 * sd + 1e-9;
}

std::vector<GeneRange> ranges(std::size_t n, double min, double max) { return std::vector<GeneRange>(n, GeneRange{min, max}); }

} // namespace

class TestGeneticOperators : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void seedsAreDerivedFromRandomMix()
    {
        // Generations are numbered from 1; their 0-based index goes into the mix (the seeds of
        // the runs made when generations were numbered from 0).
        QCOMPARE(breedingSeed(42, 3), Random::mix(42, 2, 0xB1EED));
        QCOMPARE(breedingSeed(42, 1), Random::mix(42, 0, 0xB1EED));
        QCOMPARE(trialSeed(42, 3, 5, 1), Random::mix(42, 2, 5, 1));
        QCOMPARE(trialSeed(42, 1, 0, 0), Random::mix(42, 0, 0, 0));
        QVERIFY(trialSeed(42, 3, 5, 1) != trialSeed(42, 3, 5, 0));
        QVERIFY(trialSeed(42, 3, 5, 1) != trialSeed(42, 2, 5, 1));
    }
    void tournamentWithPOneNeverPicksTheWorse()
    {
        const std::vector<double> fitness{3.0, 7.0};
        Random rng(1);
        for (int i = 0; i < 10000; ++i)
            QCOMPARE(tournamentSelect(fitness, 2, 1.0, rng), std::size_t{1});
        const std::vector<double> reversed{7.0, 3.0};
        for (int i = 0; i < 10000; ++i)
            QCOMPARE(tournamentSelect(reversed, 2, 1.0, rng), std::size_t{0});
    }
    void tournamentWithPZeroAlwaysPicksTheWorse()
    {
        const std::vector<double> fitness{3.0, 7.0};
        Random rng(2);
        for (int i = 0; i < 1000; ++i)
            QCOMPARE(tournamentSelect(fitness, 2, 0.0, rng), std::size_t{0});
    }
    void tournamentWithPHalfPicksEachAboutHalf()
    {
        const std::vector<double> fitness{3.0, 7.0};
        Random rng(3);
        int better = 0;
        for (int i = 0; i < 10000; ++i)
            better += tournamentSelect(fitness, 2, 0.5, rng) == 1 ? 1 : 0;
        QVERIFY2(binomialOk(better, 10000, 0.5), qPrintable(QString::number(better)));
    }
    void tournamentOfSizeOneIsUniform()
    {
        const std::vector<double> fitness{1, 2, 3, 4};
        Random rng(4);
        std::vector<int> counts(4);
        for (int i = 0; i < 8000; ++i)
            ++counts[tournamentSelect(fitness, 1, 1.0, rng)];
        for (int c : counts)
            QVERIFY2(binomialOk(c, 8000, 0.25), qPrintable(QString::number(c)));
    }
    void fullTournamentWithPOnePicksTheBest()
    {
        // Size = population: every individual takes part, so the best always wins.
        const std::vector<double> fitness{5, 9, 1, 9, 2};
        Random rng(5);
        for (int i = 0; i < 1000; ++i) {
            const std::size_t w = tournamentSelect(fitness, 5, 1.0, rng);
            QVERIFY(w == 1 || w == 3);
        }
        // Larger sizes are clamped to the population.
        QVERIFY(fitness[tournamentSelect(fitness, 50, 1.0, rng)] == 9.0);
    }
    void tournamentOfThreeMatchesItsDistribution()
    {
        // Population {0,1,2} by fitness, size 2, p = 1: the worst wins only if never picked
        // against a better one, i.e. never; the best wins whenever it is one of the two picks (2/3).
        const std::vector<double> fitness{0, 1, 2};
        Random rng(6);
        std::vector<int> counts(3);
        for (int i = 0; i < 9000; ++i)
            ++counts[tournamentSelect(fitness, 2, 1.0, rng)];
        QCOMPARE(counts[0], 0);
        QVERIFY2(binomialOk(counts[2], 9000, 2.0 / 3.0), qPrintable(QString::number(counts[2])));
    }
    void crossoverSplitsOnlyBetweenGenes()
    {
        const Genome a{1, 2, 3, 4, 5};
        const Genome b{-1, -2, -3, -4, -5};
        Random rng(7);
        std::set<std::size_t> points;
        int crossed = 0;
        for (int i = 0; i < 4000; ++i) {
            const auto [c, d] = crossover(a, b, 1.0, rng);
            QCOMPARE(c.size(), a.size());
            // Find the split: c starts with a's genes, then b's, at one point.
            std::size_t point = 0;
            while (point < c.size() && c[point] == a[point])
                ++point;
            QVERIFY2(point >= 1 && point <= a.size() - 1, qPrintable(QString::number(point)));
            for (std::size_t k = 0; k < c.size(); ++k) {
                QCOMPARE(c[k], k < point ? a[k] : b[k]);
                QCOMPARE(d[k], k < point ? b[k] : a[k]);
            }
            points.insert(point);
            ++crossed;
        }
        QCOMPARE(points, (std::set<std::size_t>{1, 2, 3, 4}));
        QCOMPARE(crossed, 4000);
    }
    void crossoverHappensAtItsRate()
    {
        const Genome a{1, 2, 3};
        const Genome b{4, 5, 6};
        Random rng(8);
        int crossed = 0;
        for (int i = 0; i < 10000; ++i) {
            const auto [c, d] = crossover(a, b, 0.3, rng);
            if (c != a) {
                ++crossed;
                QVERIFY(d != b);
            } else {
                QCOMPARE(d, b);
            }
        }
        QVERIFY2(binomialOk(crossed, 10000, 0.3), qPrintable(QString::number(crossed)));
    }
    void singleGeneNeverCrosses()
    {
        Random rng(9);
        for (int i = 0; i < 1000; ++i) {
            const auto [c, d] = crossover(Genome{1}, Genome{2}, 1.0, rng);
            QCOMPARE(c, Genome{1});
            QCOMPARE(d, Genome{2});
        }
    }
    void crossoverAtGivesTheDocumentedChildren()
    {
        const auto [c, d] = crossoverAt({1, 2, 3, 4}, {5, 6, 7, 8}, 1);
        QCOMPARE(c, (Genome{1, 6, 7, 8}));
        QCOMPARE(d, (Genome{5, 2, 3, 4}));
    }
    void creepStaysInRangeAndMovesAtItsRate()
    {
        const auto r = ranges(4, -1, 3);
        Random rng(10);
        int moved = 0;
        const int rounds = 5000;
        for (int i = 0; i < rounds; ++i) {
            Genome g{1, 1, 1, 1}; // mid-range: a step of at most 0.1 × 4 never reaches a bound
            creepMutate(g, r, 0.25, 0.1, rng);
            for (double v : g) {
                QVERIFY(v >= 0.6 && v <= 1.4);
                moved += v != 1.0 ? 1 : 0;
            }
        }
        QVERIFY2(binomialOk(moved, rounds * 4, 0.25), qPrintable(QString::number(moved)));
    }
    void creepIsClampedAtTheBounds()
    {
        const auto r = ranges(2, 0, 10);
        Random rng(11);
        bool sawMin = false;
        bool sawMax = false;
        for (int i = 0; i < 2000; ++i) {
            Genome g{0.5, 9.5};
            creepMutate(g, r, 1.0, 1.0, rng); // steps up to the whole range
            QVERIFY(g[0] >= 0 && g[0] <= 10 && g[1] >= 0 && g[1] <= 10);
            sawMin = sawMin || g[0] == 0.0;
            sawMax = sawMax || g[1] == 10.0;
        }
        QVERIFY(sawMin && sawMax);
        // Ranges at the limits of double neither overflow nor make NaN.
        const double big = std::numeric_limits<double>::max();
        const std::vector<GeneRange> huge{{-big, big}};
        for (int i = 0; i < 100; ++i) {
            Genome g{0};
            creepMutate(g, huge, 1.0, 1.0, rng);
            QVERIFY(std::isfinite(g[0]));
        }
    }
    void initialPopulationKeepsTheFirstAndMutatesTheRest()
    {
        const Genome initial{0.5, 20.0, -3.0}; // the second value lies outside its range
        const std::vector<GeneRange> r{{0, 1}, {0, 10}, {-5, 5}};
        Random rng(12);
        const Population p = initialPopulation(initial, 50, r, 0.1, rng);
        QCOMPARE(p.size(), std::size_t{50});
        QCOMPARE(p[0], initial);
        int changedGenes = 0;
        for (std::size_t i = 1; i < p.size(); ++i) {
            for (std::size_t k = 0; k < 3; ++k) {
                QVERIFY(p[i][k] >= r[k].min && p[i][k] <= r[k].max);
                changedGenes += p[i][k] != initial[k] ? 1 : 0;
            }
            QCOMPARE(p[i][1], 10.0); // mutated from 20 by at most 1, clamped to 10
        }
        QCOMPARE(changedGenes, 49 * 3); // rate 1: every gene of every copy moves
    }
    void rankingBreaksTiesByIndex()
    {
        QCOMPARE(rankByFitness(std::vector<double>{2, 5, 5, 1, 5}), (std::vector<std::size_t>{1, 2, 4, 0, 3}));
    }
    void breedingKeepsTheEliteUnchanged()
    {
        ExperimentFile s;
        s.populationSize = 7;
        s.numElite = 3;
        s.genes = {u"A"_qs, u"B"_qs};
        s.geneRanges = {{0, 100}, {0, 100}};
        s.mutationRate = 1.0;
        s.crossoverRate = 1.0;
        const Population parents{{1, 1}, {2, 2}, {3, 3}, {4, 4}, {5, 5}, {6, 6}, {7, 7}};
        const std::vector<double> fitness{10, 70, 30, 70, 5, 60, 0};
        Random rng(13);
        const Population next = breed(parents, fitness, s, rng);
        QCOMPARE(next.size(), std::size_t{7});
        QCOMPARE(next[0], parents[1]);
        QCOMPARE(next[1], parents[3]);
        QCOMPARE(next[2], parents[5]);
        for (std::size_t i = 3; i < next.size(); ++i) {
            for (double g : next[i])
                QVERIFY(g >= 0 && g <= 100);
        }
        // Same seed, same next generation; an odd number of free slots drops one child.
        Random again(13);
        QCOMPARE(breed(parents, fitness, s, again), next);
        s.numElite = 0;
        Random other(13);
        QCOMPARE(breed(parents, fitness, s, other).size(), std::size_t{7});
    }
};

QTEST_GUILESS_MAIN(TestGeneticOperators)
#include "tst_geneticoperators.moc"
