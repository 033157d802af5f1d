// Evolution speed-up from worker threads, THREADS 1 vs 2, with the wall times, the ratio and
// whether the results agree:
//  1. a CPU-bound synthetic experiment (every evaluation costs the same);
//  2. the thesis's construction experiment with 4 robots, its real trials (ABORT when all 10
//     blocks are built in, so trial lengths differ widely): the pool's largest-first ordering
//     is what keeps the second thread busy to the end of each generation.
// Usage: bench_evolve_threads [work-per-trial (default 100000)] [generations (default 6)]
//                             [construction generations (default 12; 0 = skip)]

#include "core/control/random.h"
#include "core/control/registry.h"
#include "core/evolve/evolution.h"
#include "core/evolve/trialevaluator.h"

#include <QCoreApplication>
#include <QFile>
#include <QTemporaryDir>

#include <chrono>
#include <cmath>
#include <cstdio>

using namespace bebal;

namespace {

/// A trial that only burns CPU: a seeded random walk scored against the genes.
class BusyEvaluator : public Evaluator {
public:
    explicit BusyEvaluator(int work) : m_work(work) {}
    Evaluation evaluate(std::span<const double> genes, std::uint64_t seed) const override
    {
        Random rng(seed);
        double x = 0;
        for (int i = 0; i < m_work; ++i)
            x += std::sin(x + rng.uniform()) * 1e-3;
        double f = 100 + std::fmod(std::abs(x), 1.0);
        for (double g : genes)
            f -= (g - 1) * (g - 1);
        return Evaluation{std::max(f, 0.0), false, {}, 0, 0};
    }

private:
    int m_work;
};

struct Result {
    double seconds = 0;
    QByteArray fitness; ///< results.csv without the time column
};

Result runWith(int threads, int work, int generations, const QString& folder)
{
    ExperimentFile s;
    s.populationSize = 16;
    s.generations = generations;
    s.trials = 2;
    s.threads = threads;
    s.seed = 2009;
    s.genes = {QStringLiteral("X"), QStringLiteral("Y")};
    s.geneRanges = {{-5, 5}, {-5, 5}};
    s.logFolder = folder;
    const VarFile vars = *VarFile::parse(QStringLiteral("X 0\nY 0\n"), QStringLiteral("bench.var"));
    auto evo = Evolution::create(s, vars, std::make_shared<BusyEvaluator>(work));
    if (!evo) {
        std::fprintf(stderr, "%s\n", qPrintable(evo.error()));
        std::exit(1);
    }
    const auto start = std::chrono::steady_clock::now();
    if (!evo->run()) {
        std::fprintf(stderr, "run failed\n");
        std::exit(1);
    }
    Result r;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    QFile f(evo->runDirectory() + QStringLiteral("/results.csv"));
    if (f.open(QIODevice::ReadOnly)) {
        for (const QByteArray& line : f.readAll().split('\n'))
            r.fitness += line.left(line.lastIndexOf(',')) + '\n';
    }
    return r;
}

/// The construction experiment (4 robots) for `generations` generations on `threads` threads.
Result runConstruction(int threads, int generations, const QString& folder)
{
    const QString exp = QStringLiteral(BEBAL_SOURCE_DIR "/examples/construction/construction-4.exp");
    auto loaded = loadExperiment(exp, Registry::createDefault());
    if (!loaded) {
        for (const Diagnostic& d : loaded.error())
            std::fprintf(stderr, "%s\n", qPrintable(d.toString()));
        std::exit(1);
    }
    loaded->settings.logFolder = folder;
    loaded->settings.threads = threads;
    loaded->settings.generations = generations;
    auto evaluator = TrialEvaluator::create(*loaded);
    if (!evaluator) {
        std::fprintf(stderr, "cannot evaluate %s\n", qPrintable(exp));
        std::exit(1);
    }
    auto evo = Evolution::create(loaded->settings, loaded->run.variables, *evaluator);
    if (!evo) {
        std::fprintf(stderr, "%s\n", qPrintable(evo.error()));
        std::exit(1);
    }
    const auto start = std::chrono::steady_clock::now();
    if (!evo->run()) {
        std::fprintf(stderr, "run failed\n");
        std::exit(1);
    }
    Result r;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    QFile f(evo->runDirectory() + QStringLiteral("/results.csv"));
    if (f.open(QIODevice::ReadOnly)) {
        for (const QByteArray& line : f.readAll().split('\n'))
            r.fitness += line.left(line.lastIndexOf(',')) + '\n';
    }
    return r;
}

} // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments();
    const int work = args.size() > 1 ? args[1].toInt() : 100000;
    const int generations = args.size() > 2 ? args[2].toInt() : 6;
    QTemporaryDir tmp;
    const Result one = runWith(1, work, generations, tmp.path());
    const Result two = runWith(2, work, generations, tmp.path());
    const int jobs = 16 * 2 * generations;
    std::printf("evolve-threads: %d generations x 16 individuals x 2 trials = %d evaluations\n", generations, jobs);
    std::printf("  1 thread : %8.3f s  (%.3f ms per evaluation)\n", one.seconds, 1000 * one.seconds / jobs);
    std::printf("  2 threads: %8.3f s  (%.3f ms per evaluation)\n", two.seconds, 1000 * two.seconds / jobs);
    std::printf("  speed-up : %8.2fx\n", one.seconds / two.seconds);
    std::printf("  results identical: %s\n", one.fitness == two.fitness ? "yes" : "NO");
    bool same = one.fitness == two.fitness;

    const int constructionGenerations = args.size() > 3 ? args[3].toInt() : 12;
    if (constructionGenerations > 0) {
        const Result c1 = runConstruction(1, constructionGenerations, tmp.path());
        const Result c2 = runConstruction(2, constructionGenerations, tmp.path());
        std::printf("construction, 4 robots (real trials, early aborts): %d generations x 12 individuals\n", constructionGenerations);
        std::printf("  1 thread : %8.3f s\n", c1.seconds);
        std::printf("  2 threads: %8.3f s\n", c2.seconds);
        std::printf("  speed-up : %8.2fx (goal >= 1.9x)\n", c1.seconds / c2.seconds);
        std::printf("  results identical: %s\n", c1.fitness == c2.fitness && !c1.fitness.isEmpty() ? "yes" : "NO");
        same = same && c1.fitness == c2.fitness && !c1.fitness.isEmpty();
    }
    return same ? 0 : 1;
}
