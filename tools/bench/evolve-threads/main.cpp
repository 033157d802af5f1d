// Evolution speed-up from worker threads, THREADS 1 vs 2, with the wall times, the ratio and
// whether the results agree:
//  1. a CPU-bound synthetic experiment (every evaluation costs the same);
//  2. the thesis's construction experiment with 4 robots, its real trials (ABORT when all 10
//     blocks are built in, so trial lengths differ widely): the pool's largest-first ordering
//     is what keeps the second thread busy to the end of each generation.
// For the construction runs it also prints where the second thread's time goes (trial-length
// spread, idle time at each generation's barrier, serial time between generations) and the
// machine's own ceiling: two independent 1-thread runs side by side, whose speed-up is what any
// scheduling could reach on this machine (shared caches, memory bandwidth, the VM's cores).
// Usage: bench_evolve_threads [work-per-trial (default 100000)] [generations (default 6)]
//                             [construction generations (default 12; 0 = skip)]

#include "core/control/random.h"
#include "core/control/registry.h"
#include "core/evolve/evolution.h"
#include "core/evolve/trialevaluator.h"

#include <QCoreApplication>
#include <QFile>
#include <QTemporaryDir>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <thread>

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
        return Evaluation{std::max(f, 0.0), false, {}, 0, 0, {}, {}};
    }

private:
    int m_work;
};

struct Result {
    double seconds = 0;
    QByteArray fitness; ///< results.csv without the time column
    struct Span {
        double start, end; ///< seconds since the run started
    };
    std::vector<Span> trials; ///< every evaluation's wall-clock span
};

using Clock = std::chrono::steady_clock;

/// Passes evaluations through, recording when each started and ended.
class TimedEvaluator : public Evaluator {
public:
    TimedEvaluator(std::shared_ptr<const Evaluator> inner, Clock::time_point origin) : m_inner(std::move(inner)), m_origin(origin) {}
    Evaluation evaluate(std::span<const double> genes, std::uint64_t seed) const override
    {
        const double start = since();
        Evaluation e = m_inner->evaluate(genes, seed);
        const double end = since();
        const std::lock_guard lock(m_mutex);
        m_spans.push_back(Result::Span{start, end});
        return e;
    }
    QString activity(std::uint64_t seed) const override { return m_inner->activity(seed); }
    std::vector<Result::Span> spans() const
    {
        const std::lock_guard lock(m_mutex);
        return m_spans;
    }

private:
    double since() const { return std::chrono::duration<double>(Clock::now() - m_origin).count(); }
    std::shared_ptr<const Evaluator> m_inner;
    Clock::time_point m_origin;
    mutable std::mutex m_mutex;
    mutable std::vector<Result::Span> m_spans;
};

/// Where `threads` workers' time went in a run. Evaluations that overlap in time form a group
/// (with 2 threads, a generation's batch up to its barrier); "idle with work running" is worker
/// time lost inside groups (the barrier wait: one worker done, the other still on a trial),
/// "nothing running" the wall time between groups (breeding, logs, checkpoints, thread hand-off).
void printBreakdown(const Result& r, int threads)
{
    std::vector<Result::Span> t = r.trials;
    std::sort(t.begin(), t.end(), [](const Result::Span& a, const Result::Span& b) { return a.start < b.start; });
    double busy = 0, spans = 0, idle = 0, sum2 = 0;
    for (size_t i = 0; i < t.size();) {
        const double first = t[i].start;
        double last = t[i].end, work = 0;
        size_t j = i;
        for (; j < t.size() && (j == i || t[j].start < last); ++j) {
            last = std::max(last, t[j].end);
            const double d = t[j].end - t[j].start;
            work += d;
            sum2 += d * d;
        }
        busy += work;
        spans += last - first;
        idle += threads * (last - first) - work;
        i = j;
    }
    const double n = static_cast<double>(t.size()), mean = n > 0 ? busy / n : 0;
    const double sd = n > 1 ? std::sqrt(std::max(0.0, sum2 / n - mean * mean)) : 0;
    std::printf("    %d thread(s): %zu trials, %.1f ms mean, s.d. %.1f ms (%.0f %%); workers busy %.2f s of %.2f s (%.0f %%), "
                "idle with work running %.2f s, nothing running %.3f s\n",
                threads, t.size(), 1000 * mean, 1000 * sd, mean > 0 ? 100 * sd / mean : 0, busy, threads * r.seconds,
                r.seconds > 0 ? 100 * busy / (threads * r.seconds) : 0, idle, r.seconds - spans);
}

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
    const auto start = Clock::now();
    auto timed = std::make_shared<TimedEvaluator>(*evaluator, start);
    auto evo = Evolution::create(loaded->settings, loaded->run.variables, timed);
    if (!evo) {
        std::fprintf(stderr, "%s\n", qPrintable(evo.error()));
        std::exit(1);
    }
    if (!evo->run()) {
        std::fprintf(stderr, "run failed\n");
        std::exit(1);
    }
    Result r;
    r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    r.trials = timed->spans();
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
        printBreakdown(c1, 1);
        printBreakdown(c2, 2);
        // The machine's ceiling: the same 1-thread run twice at once, in separate folders.
        QTemporaryDir tmpA, tmpB;
        Result a, b;
        const auto start = Clock::now();
        std::thread other([&] { b = runConstruction(1, constructionGenerations, tmpB.path()); });
        a = runConstruction(1, constructionGenerations, tmpA.path());
        other.join();
        const double both = std::chrono::duration<double>(Clock::now() - start).count();
        std::printf("  machine ceiling: two 1-thread runs side by side take %.3f s (%.3f and %.3f s each): %.2fx of one run's work\n",
                    both, a.seconds, b.seconds, 2 * c1.seconds / both);
        std::printf("  pool efficiency: %.0f %% of the ceiling\n", 100 * (c1.seconds / c2.seconds) / (2 * c1.seconds / both));
        same = same && a.fitness == c1.fitness && b.fitness == c1.fitness;
    }
    return same ? 0 : 1;
}
