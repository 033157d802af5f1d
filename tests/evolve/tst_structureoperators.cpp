// The operators on structure genes (docs/experiments.md "Evolving the structure"): order
// crossover, swap and insert mutation of rank vectors, uniform crossover and flips of switches,
// and breeding with structure genes. Statistical, as tst_geneticoperators.
#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/evolve/geneticoperators.h"
#include "core/evolve/trialevaluator.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <tuple>

using namespace bebal;

namespace {

/// True if `count` successes in `n` trials are within 5 standard deviations of n·p.
bool withinFiveSd(int count, int n, double p)
{
    const double mean = n * p;
    return std::abs(count - mean) <= 5 * std::sqrt(n * p * (1 - p)) + 1e-9;
}

/// True if `ranks` is a permutation of 0 … k-1.
bool isPermutation(const Genome& ranks)
{
    Genome sorted = ranks;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 0; i < sorted.size(); ++i)
        if (sorted[i] != static_cast<double>(i))
            return false;
    return true;
}

/// The behaviours in priority order (slot → behaviour) of a rank vector.
std::vector<int> sequence(const Genome& ranks)
{
    std::vector<int> s(ranks.size());
    for (std::size_t b = 0; b < ranks.size(); ++b)
        s[static_cast<std::size_t>(ranks[b])] = static_cast<int>(b);
    return s;
}

Genome ranksFromSequence(const std::vector<int>& s)
{
    Genome ranks(s.size());
    for (std::size_t slot = 0; slot < s.size(); ++slot)
        ranks[static_cast<std::size_t>(s[slot])] = static_cast<double>(slot);
    return ranks;
}

/// An experiment of `numeric` genes in [0, 10] with `order` ORDER_GENES and `switches` SWITCH_GENES.
ExperimentFile settings(int numeric, int order, int switches)
{
    ExperimentFile s;
    for (int i = 0; i < numeric; ++i) {
        s.genes << QStringLiteral("VAR_%1").arg(i);
        s.geneRanges << GeneRange{0, 10};
    }
    for (int i = 0; i < order; ++i)
        s.orderGenes << QStringLiteral("b%1").arg(i);
    for (int i = 0; i < switches; ++i)
        s.switchGenes << QStringLiteral("c%1").arg(i);
    s.populationSize = 10;
    s.numElite = 1;
    s.structureMutationRate = 0.3;
    return s;
}

} // namespace

class TestStructureOperators : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void layoutFollowsTheKeys()
    {
        ExperimentFile s = settings(2, 3, 1);
        s.orderMutation = u"insert"_qs;
        const GenomeLayout l = genomeLayout(s);
        QCOMPARE(l.numeric, std::size_t(2));
        QCOMPARE(l.order, std::size_t(3));
        QCOMPARE(l.switches, std::size_t(1));
        QVERIFY(l.insertMutation);
        QVERIFY(l.hasStructure());
        QVERIFY(!genomeLayout(settings(2, 0, 0)).hasStructure());
        QCOMPARE(s.genomeNames(), (QStringList{u"VAR_0"_qs, u"VAR_1"_qs, u"rank:b0"_qs, u"rank:b1"_qs, u"rank:b2"_qs, u"on:c0"_qs}));
        QCOMPARE(settings(2, 0, 0).genomeNames(), (QStringList{u"VAR_0"_qs, u"VAR_1"_qs}));
    }
    void orderCrossoverGivesPermutationsKeepingASegment()
    {
        Random rng(7);
        int segmentKept = 0;
        for (int n = 0; n < 2000; ++n) {
            const Genome a = randomRanks(6, rng), b = randomRanks(6, rng);
            const auto [x, y] = orderCrossover(a, b, rng);
            QVERIFY(isPermutation(x));
            QVERIFY(isPermutation(y));
            // every behaviour of x comes from a's slot or keeps b's relative order: at least one
            // slot of a is kept (the segment is never empty)
            const std::vector<int> sa = sequence(a), sx = sequence(x);
            for (std::size_t i = 0; i < sa.size(); ++i)
                if (sa[i] == sx[i]) {
                    ++segmentKept;
                    break;
                }
        }
        QCOMPARE(segmentKept, 2000);
    }
    void orderCrossoverFillsInTheOtherParentsOrder()
    {
        // a = 0 1 2 3 4 5, b = 5 4 3 2 1 0 (as sequences). The cut points are the first two
        // draws (i ≤ j): x keeps a's slots i … j; from slot j+1 on (wrapping) it takes the other
        // behaviours in the order b has them from its slot j+1 on (wrapping).
        const std::vector<int> sa{0, 1, 2, 3, 4, 5}, sb{5, 4, 3, 2, 1, 0};
        Random rng(3);
        std::set<std::pair<std::size_t, std::size_t>> cuts;
        for (int n = 0; n < 400; ++n) {
            Random copy = rng;
            std::size_t i = copy.below(6), j = copy.below(6);
            if (i > j)
                std::swap(i, j);
            cuts.insert({i, j});
            const auto [x, y] = orderCrossover(ranksFromSequence(sa), ranksFromSequence(sb), rng);
            for (const auto& [child, keep, fill] : {std::tuple{x, sa, sb}, std::tuple{y, sb, sa}}) {
                const std::vector<int> sc = sequence(child);
                for (std::size_t p = i; p <= j; ++p)
                    QCOMPARE(sc[p], keep[p]);
                std::vector<int> expected;
                for (std::size_t k = 1; k <= 6; ++k) {
                    const int v = fill[(j + k) % 6];
                    if (std::find(keep.begin() + static_cast<std::ptrdiff_t>(i), keep.begin() + static_cast<std::ptrdiff_t>(j + 1), v)
                        == keep.begin() + static_cast<std::ptrdiff_t>(j + 1))
                        expected.push_back(v);
                }
                for (std::size_t k = 0; k < expected.size(); ++k)
                    QCOMPARE(sc[(j + 1 + k) % 6], expected[k]);
            }
        }
        QCOMPARE(cuts.size(), std::size_t(21)); // every pair of cut points occurs
    }
    void swapExchangesExactlyTwoRanksUniformly()
    {
        Random rng(11);
        std::map<std::pair<int, int>, int> pairs;
        const int n = 15000;
        for (int t = 0; t < n; ++t) {
            Genome r{0, 1, 2, 3};
            swapMutate(r, rng);
            QVERIFY(isPermutation(r));
            std::vector<int> moved;
            for (int b = 0; b < 4; ++b)
                if (r[static_cast<std::size_t>(b)] != b)
                    moved.push_back(b);
            QCOMPARE(moved.size(), std::size_t(2));
            ++pairs[{moved[0], moved[1]}];
        }
        QCOMPARE(pairs.size(), std::size_t(6));
        for (const auto& [pair, count] : pairs)
            QVERIFY2(withinFiveSd(count, n, 1.0 / 6), qPrintable(QString::number(count)));
        Genome one{0};
        swapMutate(one, rng);
        QCOMPARE(one, Genome{0});
    }
    void insertMovesOneBehaviourToAnotherSlot()
    {
        Random rng(5);
        std::map<std::vector<int>, int> results;
        const int n = 24000;
        for (int t = 0; t < n; ++t) {
            Genome r = ranksFromSequence({0, 1, 2, 3});
            insertMutate(r, rng);
            QVERIFY(isPermutation(r));
            ++results[sequence(r)];
        }
        // 4 × 3 (from, to) moves; the moves of a neighbour by one slot coincide with a swap of
        // the two, so they give 3 + 6 = 9 distinct orders: each adjacent swap twice as likely
        QCOMPARE(results.size(), std::size_t(9));
        for (const auto& [order, count] : results) {
            int displaced = 0;
            for (std::size_t slot = 0; slot < 4; ++slot)
                displaced += order[slot] != static_cast<int>(slot);
            const double p = displaced == 2 ? 2.0 / 12 : 1.0 / 12;
            QVERIFY2(withinFiveSd(count, n, p), qPrintable(QStringLiteral("%1 displaced, %2 times").arg(displaced).arg(count)));
        }
    }
    void randomRanksAreUniform()
    {
        Random rng(9);
        std::map<Genome, int> seen;
        const int n = 12000;
        for (int t = 0; t < n; ++t) {
            const Genome r = randomRanks(3, rng);
            QVERIFY(isPermutation(r));
            ++seen[r];
        }
        QCOMPARE(seen.size(), std::size_t(6));
        for (const auto& [r, count] : seen)
            QVERIFY(withinFiveSd(count, n, 1.0 / 6));
    }
    void switchesFlipAtTheirRateAndCrossUniformly()
    {
        Random rng(13);
        int flips = 0, exchanged = 0;
        const int n = 4000;
        for (int t = 0; t < n; ++t) {
            Genome bits{1, 1, 1, 1, 1};
            flipMutate(bits, 0.2, rng);
            flips += static_cast<int>(std::count(bits.begin(), bits.end(), 0.0));
            const auto [x, y] = uniformCrossover(Genome{1, 1, 1, 1, 1}, Genome{0, 0, 0, 0, 0}, rng);
            exchanged += static_cast<int>(std::count(x.begin(), x.end(), 0.0));
            for (std::size_t i = 0; i < 5; ++i)
                QCOMPARE(x[i] + y[i], 1.0);
        }
        QVERIFY(withinFiveSd(flips, 5 * n, 0.2));
        QVERIFY(withinFiveSd(exchanged, 5 * n, 0.5));
    }
    void initialStructureStartsFromTheFile()
    {
        const ExperimentFile s = settings(1, 4, 2);
        Population p(50, Genome{5.0});
        Random rng(1);
        appendInitialStructure(p, genomeLayout(s), rng);
        QCOMPARE(p[0], (Genome{5, 0, 1, 2, 3, 1, 1}));
        std::set<Genome> orders;
        int off = 0;
        for (const Genome& g : p) {
            QCOMPARE(g.size(), std::size_t(7));
            QCOMPARE(g[0], 5.0);
            QVERIFY(isPermutation(Genome(g.begin() + 1, g.begin() + 5)));
            orders.insert(Genome(g.begin() + 1, g.begin() + 5));
            off += (g[5] == 0) + (g[6] == 0);
        }
        QVERIFY(orders.size() >= 12); // random orders: most of the 24 appear among 49
        QVERIFY(withinFiveSd(off, 98, 0.3));
    }
    void breedingWithStructureKeepsTheNumericDrawsAndValidStructures()
    {
        const ExperimentFile plain = settings(3, 0, 0);
        const ExperimentFile structured = settings(3, 4, 2);
        Random init(2);
        Population numeric = initialPopulation(Genome{1, 2, 3}, 10, std::vector<GeneRange>(3, GeneRange{0, 10}), 0.1, init);
        Population full = numeric;
        Random structureInit(4);
        appendInitialStructure(full, genomeLayout(structured), structureInit);
        std::vector<double> fitness(10);
        std::iota(fitness.begin(), fitness.end(), 0.0);
        Random a(77), b(77);
        const Population next = breed(numeric, fitness, plain, a);
        const Population nextFull = breed(full, fitness, structured, b);
        QCOMPARE(nextFull.size(), next.size());
        std::set<Genome> structures;
        for (std::size_t i = 0; i < next.size(); ++i) {
            QCOMPARE(Genome(nextFull[i].begin(), nextFull[i].begin() + 3), next[i]); // the numeric genes are unchanged
            const Genome order(nextFull[i].begin() + 3, nextFull[i].begin() + 7);
            QVERIFY(isPermutation(order));
            for (std::size_t k = 7; k < 9; ++k)
                QVERIFY(nextFull[i][k] == 0 || nextFull[i][k] == 1);
            structures.insert(Genome(nextFull[i].begin() + 3, nextFull[i].end()));
        }
        QCOMPARE(nextFull[0], full[9]); // the elite, structure and all
        QVERIFY(structures.size() >= 3);
        // the same generator state breeds the same generation
        Random c(77);
        QCOMPARE(breed(full, fitness, structured, c), nextFull);
    }
    void eachGenomeRunsItsOwnStructure()
    {
        auto exp = ExperimentFile::load(QStringLiteral(BEBAL_SOURCE_DIR "/examples/gripper/gripper.exp"));
        QVERIFY(exp);
        exp->orderGenes = {u"approach_block"_qs, u"avoid_left"_qs, u"wander"_qs};
        exp->switchGenes = {u"grab/2"_qs};
        auto loaded = loadExperiment(*exp, Registry::createDefault());
        QVERIFY2(loaded, loaded ? "" : qPrintable(loaded.error().front().toString()));
        auto evaluator = TrialEvaluator::create(*loaded);
        QVERIFY(evaluator);
        const auto base = loaded->run.setup;
        // the file's structure: the same candidates; a genome without structure genes: the setup itself
        QCOMPARE((*evaluator)->setupFor(Genome{3000})->program.get(), base->program.get());
        QCOMPARE((*evaluator)->setupFor(Genome{3000, 0, 1, 2, 1})->program->candidates, base->program->candidates);
        // wander, avoid_left, approach_block in their slots (1, 2, 5); grab's second condition off
        const auto changed = (*evaluator)->setupFor(Genome{3000, 2, 1, 0, 0});
        const Program& p = *changed->program;
        QCOMPARE(p.behaviours[static_cast<std::size_t>(p.candidates[1])].name, u"wander"_qs);
        QCOMPARE(p.behaviours[static_cast<std::size_t>(p.candidates[2])].name, u"avoid_left"_qs);
        QCOMPARE(p.behaviours[static_cast<std::size_t>(p.candidates[5])].name, u"approach_block"_qs);
        QCOMPARE(p.behaviours[0].conditions.size(), std::size_t(1));
        QCOMPARE(base->program->behaviours[0].conditions.size(), std::size_t(2));
        // and the trial runs it: wander before approach_block never reaches the block in time
        const Evaluation a = (*evaluator)->evaluate(Genome{3000, 0, 1, 2, 1}, 5);
        const Evaluation b = (*evaluator)->evaluate(Genome{3000, 2, 1, 0, 0}, 5);
        QCOMPARE((*evaluator)->evaluate(Genome{3000, 2, 1, 0, 0}, 5).fitness, b.fitness);
        QVERIFY(!a.failed && !b.failed);
        QVERIFY(a.fitness != b.fitness);
    }
};

QTEST_GUILESS_MAIN(TestStructureOperators)
#include "tst_structureoperators.moc"
