// Structure evolution against parameter-only evolution on the thesis's construction experiment
// (examples/construction/construction-N.exp, its 9 genes). Both variants run with the same
// seeds; the structure variant also evolves the priority order of the wall-following and
// avoiding behaviours (ORDER_GENES, docs/experiments.md "Evolving the structure"). Prints each
// run, then per variant mean ± sd of the run's best fitness and of its last generations' average
// fitness, the paired difference (structure − parameters) with its 95 % confidence interval and
// the Mann–Whitney p (core/evolve/statistics).
//   bench_structure [--seeds 1-5] [--generations 20] [--robots 4] [--threads N] [--out DIR]
#include "core/control/registry.h"
#include "core/evolve/evolution.h"
#include "core/evolve/statistics.h"
#include "core/evolve/summary.h"
#include "core/evolve/trialevaluator.h"
#include "core/experiment/sweep.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>

#include <algorithm>
#include <cstdio>
#include <thread>

using namespace bebal;

namespace {

void print(const QString& text)
{
    std::fputs(text.toUtf8().constData(), stdout);
    std::fflush(stdout);
}

/// The behaviours whose order the structure variant evolves: the avoiding and wall-following ones.
const QStringList kOrdered{QStringLiteral("avoid_front"), QStringLiteral("avoid_right"), QStringLiteral("avoid_left"),
                           QStringLiteral("follow_wall_left"), QStringLiteral("follow_wall"), QStringLiteral("follow_wall_right")};

struct RunResult {
    double best = 0;     ///< the run's best fitness
    double lastAvg = 0;  ///< mean of the last generations' average fitness
    QString structure;   ///< the best individual's structure (structure variant)
};

/// Mean of the average fitness over the last `n` generations (all if fewer).
double lastAverage(const std::vector<GenerationStats>& history, int n)
{
    const auto from = history.size() > static_cast<std::size_t>(n) ? history.size() - static_cast<std::size_t>(n) : 0;
    double sum = 0;
    for (std::size_t g = from; g < history.size(); ++g)
        sum += history[g].avgFitness;
    return history.size() > from ? sum / static_cast<double>(history.size() - from) : 0;
}

std::expected<RunResult, QString> runOnce(const QString& expPath, bool structure, quint64 seed, int generations, int threads,
                                          const QString& logFolder)
{
    auto exp = ExperimentFile::load(expPath);
    if (!exp)
        return std::unexpected(exp.error().front().toString());
    exp->seed = seed;
    exp->generations = generations;
    exp->threads = threads;
    exp->logFolder = logFolder;
    if (structure)
        exp->orderGenes = kOrdered;
    auto loaded = loadExperiment(*exp, Registry::createDefault());
    if (!loaded)
        return std::unexpected(loaded.error().front().toString());
    auto evaluator = TrialEvaluator::create(*loaded);
    if (!evaluator)
        return std::unexpected(evaluator.error().front().toString());
    auto evolution = Evolution::create(loaded->settings, loaded->run.variables, *evaluator, loaded->run.inputFiles);
    if (!evolution)
        return std::unexpected(evolution.error());
    evolution->setController(loaded->run.document, loaded->structure);
    auto outcome = evolution->run();
    if (!outcome)
        return std::unexpected(outcome.error());
    RunResult r;
    r.best = evolution->best().fitness;
    r.lastAvg = lastAverage(evolution->history(), 5);
    if (!loaded->structure.empty()) {
        const std::span<const double> genes(evolution->best().genes);
        r.structure = loaded->structure.describe(*loaded->run.setup->program, genes.subspan(static_cast<std::size_t>(exp->genes.size())));
    }
    return r;
}

QString meanSdText(const std::vector<double>& v)
{
    const MeanSd m = meanSd(v);
    return QStringLiteral("%1 ± %2").arg(m.mean, 0, 'f', 1).arg(m.sd, 0, 'f', 1);
}

} // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments().mid(1);
    QString seedText = QStringLiteral("1-5");
    int generations = 20, robots = 4;
    int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    QString outDir = QDir::current().filePath(QStringLiteral("structure-results"));
    const QString usage = QStringLiteral(
        "usage: bench_structure [--seeds 1-5] [--generations 20] [--robots 4] [--threads N] [--out DIR]\n"
        "  runs examples/construction/construction-N.exp with the same seeds twice: its 9 genes only, and the\n"
        "  9 genes plus ORDER_GENES %1; prints the comparison\n")
                              .arg(kOrdered.join(u':'));
    for (qsizetype i = 0; i < args.size(); i += 2) {
        const QString& option = args[i];
        const QString value = i + 1 < args.size() ? args[i + 1] : QString();
        bool ok = !value.isEmpty();
        if (option == u"--seeds") {
            ok = ok && parseSeedList(value).has_value();
            seedText = value;
        } else if (option == u"--generations") {
            generations = value.toInt(&ok);
            ok = ok && generations > 0;
        } else if (option == u"--robots") {
            robots = value.toInt(&ok);
            ok = ok && (robots == 1 || robots == 2 || robots == 4);
        } else if (option == u"--threads") {
            threads = value.toInt(&ok);
            ok = ok && threads > 0;
        } else if (option == u"--out") {
            outDir = QDir(value).absolutePath();
        } else {
            ok = false;
        }
        if (!ok) {
            print(QStringLiteral("bench_structure: bad option '%1 %2'\n").arg(option, value) + usage);
            return 2;
        }
    }
    const QList<quint64> seeds = *parseSeedList(seedText);
    const QString expPath = QStringLiteral(BEBAL_SOURCE_DIR "/examples/construction/construction-%1.exp").arg(robots);
    print(QStringLiteral("construction-%1.exp, %2 generations, seeds %3, %4 thread(s); structure variant: ORDER_GENES %5\n")
              .arg(robots).arg(generations).arg(seedText).arg(threads).arg(kOrdered.join(u':')));
    std::vector<double> best[2], last[2];
    QElapsedTimer clock;
    clock.start();
    for (const quint64 seed : seeds) {
        for (const int variant : {0, 1}) {
            const QString name = variant == 0 ? QStringLiteral("parameters") : QStringLiteral("structure");
            const QString folder = QDir(outDir).filePath(QStringLiteral("%1/seed_%2").arg(name).arg(seed));
            QDir(folder).removeRecursively();
            auto r = runOnce(expPath, variant == 1, seed, generations, threads, folder);
            if (!r) {
                print(QStringLiteral("bench_structure: %1 seed %2: %3\n").arg(name).arg(seed).arg(r.error()));
                return 1;
            }
            best[variant].push_back(r->best);
            last[variant].push_back(r->lastAvg);
            print(QStringLiteral("seed %1 %2: best %3, last-5 avg %4%5\n")
                      .arg(seed).arg(name, -10).arg(r->best, 0, 'f', 1).arg(r->lastAvg, 0, 'f', 1)
                      .arg(r->structure.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(r->structure)));
        }
    }
    print(QStringLiteral("\n%1 seeds, %2 s wall\n").arg(seeds.size()).arg(clock.elapsed() / 1000.0, 0, 'f', 1));
    for (const auto& [label, values] : {std::pair{QStringLiteral("best fitness"), best}, std::pair{QStringLiteral("last-5 average"), last}}) {
        const stats::MeanChange diff = stats::pairedMeanChange(values[0], values[1]);
        const stats::MannWhitney mw = stats::mannWhitneyU(values[1], values[0]);
        print(QStringLiteral("%1: parameters %2, structure %3; structure − parameters %4 (95 % CI %5 … %6), Mann–Whitney p = %7\n")
                  .arg(label, -15)
                  .arg(meanSdText(values[0]), meanSdText(values[1]))
                  .arg(diff.mean, 0, 'f', 1).arg(diff.low, 0, 'f', 1).arg(diff.high, 0, 'f', 1)
                  .arg(mw.p, 0, 'f', 3));
    }
    return 0;
}
