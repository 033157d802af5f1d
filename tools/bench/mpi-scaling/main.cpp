// The MPI scaling model from measured figures (issue 13 item 5; docs/cluster.md, "Scaling").
//
//   mpirun -np N bench_mpi_scaling measure [--threads T] [--jobs J]
//       (N ≥ 2) measures, between real MPI ranks: the one-way latency of a job-sized and a
//       result-sized message (MPI ping-pong), the end-to-end round trip of one evaluation through
//       MpiMaster (one job in flight, a trivial evaluator), and the master's throughput: the
//       individuals per second rank 0 hands out and gets back when evaluations cost nothing
//       (N - 1 workers × T threads, J jobs). Prints one "measured" line.
//   bench_mpi_scaling model [--measured FILE] [--samples N]
//       (no MPI launch) measures the construction experiments' trial times (1, 2 and 4 robots;
//       a population of 100 evolved for 3 generations on one thread, so the times come from
//       real, evolving genomes with their early aborts) and the GA's own time per generation,
//       reads the "measured" lines of FILE, and prints the predicted parallel efficiency at 10,
//       100 and 1,000 cores with its assumptions.
// tools/bench/mpi-scaling/run runs both (under the build lock).

#include "core/control/random.h"
#include "core/control/registry.h"
#include "core/evolve/evaluatorpool.h"
#include "core/evolve/evolution.h"
#include "core/evolve/mpievaluator.h"
#include "core/evolve/mpisession.h"
#include "core/evolve/trialevaluator.h"

#include <QCoreApplication>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <queue>

using namespace bebal;

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

constexpr int kGenes = 7; // the construction experiments' genes

/// Costs nothing: what is left is the master's and the wire's share.
class TrivialEvaluator : public Evaluator {
public:
    Evaluation evaluate(std::span<const double> genes, std::uint64_t seed) const override
    {
        return Evaluation{genes.empty() ? 0.0 : genes[0] + static_cast<double>(seed % 7), false, {}, 0, 0};
    }
};

/// Job message bytes for one job (MpiMaster's layout: count, then id, seed, gene count, genes).
int jobBytes(int jobs) { return 4 + jobs * (8 + 8 + 4 + 8 * kGenes); }
/// Result message bytes for one result without failure text.
int resultBytes(int results) { return 4 + results * (8 + 8 + 8 + 1 + 1 + 4 + 4); }

double pingPong(int rank, int bytesOut, int bytesBack, int rounds)
{
    std::vector<char> buffer(static_cast<std::size_t>(std::max(bytesOut, bytesBack)));
    MPI_Barrier(MPI_COMM_WORLD);
    const auto start = Clock::now();
    for (int i = 0; i < rounds; ++i) {
        if (rank == 0) {
            MPI_Send(buffer.data(), bytesOut, MPI_BYTE, 1, 99, MPI_COMM_WORLD);
            MPI_Recv(buffer.data(), bytesBack, MPI_BYTE, 1, 99, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        } else if (rank == 1) {
            MPI_Recv(buffer.data(), bytesOut, MPI_BYTE, 0, 99, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            MPI_Send(buffer.data(), bytesBack, MPI_BYTE, 0, 99, MPI_COMM_WORLD);
        }
    }
    const double s = secondsSince(start);
    MPI_Barrier(MPI_COMM_WORLD);
    return s / rounds / 2; // one way
}

/// Rank 0: evaluates `jobs` trivial jobs through a master with `inFlight` per worker thread on a
/// pool of `poolThreads` (0 = the master's slots). Returns seconds per job.
double throughMaster(const MpiSession& session, int inFlight, int poolThreads, int jobs, MpiMaster::Traffic* traffic)
{
    MpiMaster::announce(session, {QStringLiteral("go")});
    auto master = MpiMaster::start(session, QString(), inFlight);
    if (!master) {
        std::fprintf(stderr, "%s\n", qPrintable(master.error()));
        MPI_Abort(MPI_COMM_WORLD, 1);
    }
    std::vector<std::vector<double>> genomes(static_cast<std::size_t>(jobs), std::vector<double>(kGenes, 0.5));
    std::vector<EvaluatorPool::Job> work;
    for (int i = 0; i < jobs; ++i)
        work.push_back({genomes[static_cast<std::size_t>(i)], static_cast<std::uint64_t>(i)});
    std::vector<Evaluation> results(work.size());
    EvaluatorPool pool((*master)->evaluator(), poolThreads > 0 ? poolThreads : (*master)->slots());
    // One warm-up batch (connections, first allocations), then the timed one.
    std::vector<Evaluation> warm(std::min<std::size_t>(work.size(), 200));
    pool.run(std::span(work).first(warm.size()), warm);
    const auto start = Clock::now();
    pool.run(work, results);
    const double s = secondsSince(start) / jobs;
    if (traffic)
        *traffic = (*master)->traffic();
    return s;
}

int measure(const QStringList& args)
{
    int threads = 2, jobs = 20000;
    for (qsizetype i = 0; i + 1 < args.size(); ++i) {
        if (args[i] == u"--threads"_qs)
            threads = args[i + 1].toInt();
        if (args[i] == u"--jobs"_qs)
            jobs = args[i + 1].toInt();
    }
    MpiSession session;
    if (session.size() < 2) {
        std::fprintf(stderr, "bench_mpi_scaling measure: run it under mpirun -np N with N >= 2\n");
        return 2;
    }
    const double jobLatency = pingPong(session.rank(), jobBytes(1), resultBytes(1), 5000);
    const double batchLatency = pingPong(session.rank(), jobBytes(64), resultBytes(64), 2000);
    if (session.rank() > 0) {
        const auto trivial = std::make_shared<TrivialEvaluator>();
        for (int round = 0; round < 2; ++round) {
            if (MpiMaster::awaitSetup(session).isEmpty())
                return 1;
            serveEvaluations(session, trivial, round == 0 ? 1 : threads, QString(), QString());
        }
        return 0;
    }
    const double roundTrip = throughMaster(session, 1, 1, 2000, nullptr);
    MpiMaster::Traffic t;
    const double perJob = throughMaster(session, 2, 0, jobs, &t);
    std::printf("measured np=%d workers=%d threads_per_worker=%d job_bytes=%d result_bytes=%d latency_us=%.2f "
                "batch64_latency_us=%.2f roundtrip_us=%.1f throughput_per_s=%.0f jobs_per_message=%.2f "
                "results_per_message=%.2f\n",
                session.size(), session.size() - 1, threads, jobBytes(1), resultBytes(1), jobLatency * 1e6, batchLatency * 1e6,
                roundTrip * 1e6, 1.0 / perJob, t.jobs / std::max(1.0, t.messagesSent - (session.size() - 1)),
                t.jobs / std::max(1.0, t.messagesReceived));
    return 0;
}

struct Distribution {
    QString name;
    std::vector<double> ms; ///< per trial
    double gaMsPerGeneration = 0;
    [[nodiscard]] double mean() const { return std::accumulate(ms.begin(), ms.end(), 0.0) / static_cast<double>(ms.size()); }
    [[nodiscard]] double quantile(double q) const
    {
        std::vector<double> v = ms;
        std::sort(v.begin(), v.end());
        return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
    }
};

Distribution trialTimes(const char* experiment, int population, int generations, const QString& folder)
{
    Distribution d;
    d.name = QString::fromLatin1(experiment);
    auto loaded = loadExperiment(QStringLiteral(BEBAL_SOURCE_DIR "/examples/construction/") + d.name, Registry::createDefault());
    if (!loaded) {
        std::fprintf(stderr, "cannot load %s\n", experiment);
        std::exit(1);
    }
    loaded->settings.populationSize = population;
    loaded->settings.generations = generations;
    loaded->settings.threads = 1;
    loaded->settings.logFolder = folder + u'/' + d.name;
    auto evaluator = TrialEvaluator::create(*loaded);
    auto evo = Evolution::create(loaded->settings, loaded->run.variables, *evaluator, loaded->run.inputFiles);
    if (!evaluator || !evo) {
        std::fprintf(stderr, "cannot evolve %s\n", experiment);
        std::exit(1);
    }
    std::mutex m;
    double trialMs = 0;
    evo->setOnIndividual([&](int, int, const Evaluation& e) {
        std::lock_guard lock(m);
        d.ms.push_back(e.wallMs / loaded->settings.trials);
        trialMs += e.wallMs;
    });
    const auto start = Clock::now();
    if (!evo->run()) {
        std::fprintf(stderr, "run of %s failed\n", experiment);
        std::exit(1);
    }
    const double wallMs = secondsSince(start) * 1000;
    d.gaMsPerGeneration = std::max(0.0, (wallMs - trialMs) / generations);
    return d;
}

struct Figures {
    double latencyS = 5e-6;   ///< one way, one job
    double roundTripS = 50e-6; ///< one evaluation end to end, trivial
    double throughput = 1e4;  ///< jobs/s the master sustains
};

/// One evolve run on `cores` worker threads through the master: seconds, and the serial seconds.
std::pair<double, double> simulateRun(const Distribution& d, const Figures& f, int population, int generations, int cores,
                                      Random& rng)
{
    double parallel = 0, serial = 0;
    const double service = 1.0 / f.throughput;
    for (int g = 0; g < generations; ++g) {
        std::priority_queue<double, std::vector<double>, std::greater<>> free;
        for (int c = 0; c < cores; ++c)
            free.push(0);
        double end = 0;
        for (int k = 0; k < population; ++k) {
            const double t = d.ms[rng.below(d.ms.size())] / 1000;
            serial += t;
            const double core = free.top();
            free.pop();
            // The master hands out one job per service time; a job reaches its worker after the
            // round trip's first half, its result comes back after the second.
            const double start = std::max(core, (k + 1) * service + f.roundTripS / 2);
            free.push(start + t);
            end = std::max(end, start + t + f.roundTripS / 2);
        }
        parallel += end + d.gaMsPerGeneration / 1000;
        serial += d.gaMsPerGeneration / 1000;
    }
    return {parallel, serial};
}

/// A sweep of `runs` such runs over `cores`: one rank per run with cores/runs threads each (at
/// least 1; runs queue for ranks when there are fewer cores than runs). Threads inside a run
/// share its generations as the local pool does (no master, no wire).
std::pair<double, double> simulateSweep(const Distribution& d, int runs, int population, int generations, int cores, Random& rng)
{
    const int ranks = std::min(runs, cores);
    const int threadsPerRun = std::max(1, cores / runs);
    std::priority_queue<double, std::vector<double>, std::greater<>> free;
    for (int r = 0; r < ranks; ++r)
        free.push(0);
    Figures local;
    local.roundTripS = 0;
    local.throughput = 1e12;
    double serial = 0, end = 0;
    for (int r = 0; r < runs; ++r) {
        const auto [p, s] = simulateRun(d, local, population, generations, threadsPerRun, rng);
        serial += s;
        const double at = free.top();
        free.pop();
        free.push(at + p);
        end = std::max(end, at + p);
    }
    return {end, serial};
}

int model(const QStringList& args)
{
    QString measuredFile;
    int samples = 3;
    for (qsizetype i = 0; i + 1 < args.size(); ++i) {
        if (args[i] == u"--measured"_qs)
            measuredFile = args[i + 1];
        if (args[i] == u"--samples"_qs)
            samples = args[i + 1].toInt();
    }
    Figures f;
    QString measuredText;
    if (!measuredFile.isEmpty()) {
        QFile file(measuredFile);
        if (!file.open(QIODevice::ReadOnly)) {
            std::fprintf(stderr, "cannot read %s\n", qPrintable(measuredFile));
            return 2;
        }
        // The slowest master (lowest throughput) and the longest round trip of all lines: the
        // conservative figures.
        double throughput = 0, roundTrip = 0, latency = 0;
        for (const QString& line : QString::fromUtf8(file.readAll()).split(u'\n', Qt::SkipEmptyParts)) {
            if (!line.startsWith(u"measured"_qs))
                continue;
            measuredText += u"  "_qs + line + u'\n';
            auto value = [&](const char* key) {
                const auto m = QRegularExpression(QStringLiteral("%1=([0-9.]+)").arg(QLatin1String(key))).match(line);
                return m.hasMatch() ? m.captured(1).toDouble() : 0.0;
            };
            const double tp = value("throughput_per_s");
            throughput = throughput == 0 ? tp : std::min(throughput, tp);
            roundTrip = std::max(roundTrip, value("roundtrip_us") * 1e-6);
            latency = std::max(latency, value("latency_us") * 1e-6);
        }
        if (throughput > 0) {
            f.throughput = throughput;
            f.roundTripS = roundTrip;
            f.latencyS = latency;
        }
    }
    QTemporaryDir tmp;
    std::vector<Distribution> dists;
    for (const char* e : {"construction-1.exp", "construction-2.exp", "construction-4.exp"})
        dists.push_back(trialTimes(e, 100, samples, tmp.path()));

    std::printf("MPI scaling model (bench_mpi_scaling; docs/cluster.md)\n\n");
    std::printf("measured here:\n%s", qPrintable(measuredText));
    std::printf("  => master: %.0f individuals/s (the lowest measured), round trip %.0f us, one-way latency %.1f us\n",
                f.throughput, f.roundTripS * 1e6, f.latencyS * 1e6);
    std::printf("\ntrial wall time on one core (population 100, %d generations evolved, %zu trials each):\n", samples, dists[0].ms.size());
    std::printf("  %-20s %8s %8s %8s %8s %8s %12s\n", "experiment", "mean ms", "p10", "p50", "p90", "max", "GA ms/gen");
    for (const Distribution& d : dists)
        std::printf("  %-20s %8.2f %8.2f %8.2f %8.2f %8.2f %12.2f\n", qPrintable(d.name), d.mean(), d.quantile(0.1), d.quantile(0.5),
                    d.quantile(0.9), d.quantile(1.0), d.gaMsPerGeneration);
    for (const Distribution& d : dists)
        std::printf("  %s: the master saturates at about %.0f busy worker cores (throughput x mean trial time)\n",
                    qPrintable(d.name), f.throughput * d.mean() / 1000);

    struct Case {
        const char* name;
        std::size_t dist;
        int population, generations, runs;
    };
    const Case cases[] = {
        {"thesis: construction-1, 12 ind x 50 gen, evolve", 0, 12, 50, 1},
        {"thesis: construction-4, 12 ind x 50 gen, evolve", 2, 12, 50, 1},
        {"large: construction-4, 100 ind x 200 gen, evolve", 2, 100, 200, 1},
        {"large: construction-1, 100 ind x 200 gen, evolve", 0, 100, 200, 1},
        {"study: 90 runs of the large construction-4, sweep", 2, 100, 200, 90},
    };
    std::printf("\npredicted parallel efficiency (speed-up / cores) and wall time:\n");
    std::printf("  %-52s %18s %18s %18s\n", "case", "10 cores", "100 cores", "1000 cores");
    Random rng(13);
    for (const Case& c : cases) {
        std::printf("  %-52s", c.name);
        for (int cores : {10, 100, 1000}) {
            const auto [parallel, serial] = c.runs == 1
                                                ? simulateRun(dists[c.dist], f, c.population, c.generations, cores, rng)
                                                : simulateSweep(dists[c.dist], c.runs, c.population, c.generations, cores, rng);
            const double efficiency = serial / (parallel * cores);
            std::printf(" %5.1f %% %9.1f s", efficiency * 100, parallel);
        }
        std::printf("\n");
    }
    std::printf("\nassumptions: worker cores as fast as this machine's; each trial's time drawn from the measured\n"
                "distribution of its experiment; the master hands out one individual per 1/throughput s and each\n"
                "job pays the measured round trip (start and result); a generation ends with its last result and\n"
                "then costs the GA's measured time on rank 0 (breeding, logs, checkpoint); jobs go out in random\n"
                "order to the first idle core (the pool's largest-first order can only shorten a generation);\n"
                "rank 0 itself is not counted as a core; a sweep runs one run per rank with cores/runs threads,\n"
                "runs queueing when there are fewer cores than runs. The throughput comes from ranks\n"
                "oversubscribed on this 2-core machine, a lower bound for a cluster node.\n");
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    const QStringList args = QCoreApplication::arguments().mid(1);
    if (!args.isEmpty() && args[0] == u"measure"_qs)
        return measure(args.mid(1));
    if (!args.isEmpty() && args[0] == u"model"_qs)
        return model(args.mid(1));
    std::fprintf(stderr, "usage: mpirun -np N bench_mpi_scaling measure [--threads T] [--jobs J]\n"
                         "       bench_mpi_scaling model [--measured FILE] [--samples GENERATIONS]\n");
    return 2;
}
