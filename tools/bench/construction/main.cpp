// Runs the thesis's construction experiment (1, 2 and 4 robots) at full scale and prints a
// table in the shape of thesis Table 6.1 beside the thesis's numbers, the blocks the best
// individual delivers, and each experiment's wall time; draws the fitness chart of each run.
//   bench_construction [--robots 1,2,4] [--threads N] [--generations N] [--out DIR]
#include "resultschart.h"

#include "core/control/registry.h"
#include "core/evolve/evolution.h"
#include "core/evolve/geneticoperators.h"
#include "core/evolve/trialevaluator.h"

#include <QGuiApplication>
#include <QDir>
#include <QElapsedTimer>
#include <cstdio>

using namespace bebal;

namespace {

struct ThesisRow { double min, avg, max; };
struct Thesis { int robots; ThesisRow first, last; };
// Thesis Table 6.1: average fitness over the first and the last ten generations.
constexpr Thesis kThesis[] = {{1, {79.2, 180.17, 237.6}, {135.0, 253.8, 368.64}},
                              {2, {198.0, 350.34, 475.2}, {108.0, 340.71, 531.0}},
                              {4, {261.1, 665.56, 1098.3}, {378.0, 802.04, 1254.64}}};

ThesisRow average(const std::vector<GenerationStats>& h, size_t from, size_t to)
{
    ThesisRow r{0, 0, 0};
    const size_t n = to - from;
    for (size_t g = from; g < to; ++g) {
        r.min += h[g].minFitness / n;
        r.avg += h[g].avgFitness / n;
        r.max += h[g].maxFitness / n;
    }
    return r;
}

void print(const char* text) { std::fputs(text, stdout); std::fflush(stdout); }
void print(const QString& text) { print(text.toUtf8().constData()); }

} // namespace

int main(int argc, char** argv)
{
    // Charts are drawn with QPainter, which needs a QGuiApplication; no display is needed.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);
    QStringList args = app.arguments().mid(1);
    QList<int> robots{1, 2, 4};
    int threads = 0, generations = 0;
    QString outDir = QDir::current().filePath(QStringLiteral("construction-results"));
    const QString usage = QStringLiteral("usage: bench_construction [--robots 1,2,4] [--threads N] [--generations N] [--out DIR]\n"
                                         "  --robots       robot counts, each 1, 2 or 4 (examples/construction/construction-N.exp)\n"
                                         "  --threads      evaluation threads (default: the .exp's THREADS, else all cores)\n"
                                         "  --generations  generations per run (default: the .exp's 50)\n"
                                         "  --out          folder for the charts (default ./construction-results)\n");
    auto positive = [](const QString& text, int* out) {
        bool ok = false;
        *out = text.toInt(&ok);
        return ok && *out > 0;
    };
    for (qsizetype i = 0; i < args.size(); i += 2) {
        const QString& option = args[i];
        if (option == QStringLiteral("--help") || option == QStringLiteral("-h")) {
            print(usage);
            return 0;
        }
        if (i + 1 >= args.size()) {
            print(QStringLiteral("bench_construction: %1 needs a value\n").arg(option) + usage);
            return 2;
        }
        const QString& value = args[i + 1];
        bool ok = true;
        if (option == QStringLiteral("--robots")) {
            robots.clear();
            for (const QString& r : value.split(u',')) {
                int n = 0;
                ok = ok && positive(r, &n) && (n == 1 || n == 2 || n == 4);
                robots << n;
            }
        } else if (option == QStringLiteral("--threads")) {
            ok = positive(value, &threads);
        } else if (option == QStringLiteral("--generations")) {
            ok = positive(value, &generations);
        } else if (option == QStringLiteral("--out")) {
            outDir = QDir(value).absolutePath();
        } else {
            print(QStringLiteral("bench_construction: unknown option '%1'\n").arg(option) + usage);
            return 2;
        }
        if (!ok) {
            print(QStringLiteral("bench_construction: bad value '%1' for %2\n").arg(value, option) + usage);
            return 2;
        }
    }
    QDir().mkpath(outDir);
    auto registry = Registry::createDefault();
    QString table;
    for (int n : robots) {
        const QString exp = QStringLiteral(BEBAL_SOURCE_DIR "/examples/construction/construction-%1.exp").arg(n);
        auto loaded = loadExperiment(exp, registry);
        if (!loaded) {
            for (const Diagnostic& d : loaded.error())
                print(d.toString() + u'\n');
            return 2;
        }
        loaded->settings.logFolder = QDir(outDir).filePath(QStringLiteral("construction-%1").arg(n));
        if (threads > 0)
            loaded->settings.threads = threads;
        if (generations > 0)
            loaded->settings.generations = generations;
        auto evaluator = TrialEvaluator::create(*loaded);
        if (!evaluator) {
            print(QStringLiteral("cannot evaluate %1\n").arg(exp));
            return 2;
        }
        auto evolution = Evolution::create(loaded->settings, loaded->run.variables, *evaluator);
        if (!evolution) {
            print(evolution.error() + u'\n');
            return 2;
        }
        print(QStringLiteral("%1 robot(s): %2 generations × %3 individuals on %4 thread(s) … ")
                  .arg(n).arg(loaded->settings.generations).arg(loaded->settings.populationSize).arg(evolution->threadCount()));
        QElapsedTimer clock;
        clock.start();
        auto outcome = evolution->run();
        const double wall = clock.nsecsElapsed() / 1e9;
        if (!outcome) {
            print(outcome.error() + u'\n');
            return 1;
        }
        const auto& h = evolution->history();
        print(QStringLiteral("%1 s wall\n").arg(wall, 0, 'f', 1));
        const BestIndividual& best = evolution->best();
        TrialMetrics m;
        (void)(*evaluator)->evaluate(best.genes, trialSeed(loaded->settings.seed, best.generation, best.individual, 0), &m);
        const size_t k = std::min<size_t>(10, h.size());
        const ThesisRow first = average(h, 0, k), last = average(h, h.size() - k, h.size());
        const Thesis* thesis = nullptr;
        for (const Thesis& t : kThesis)
            if (t.robots == n)
                thesis = &t;
        auto row = [&](const char* name, double ThesisRow::*f) {
            table += QStringLiteral("%1  %2  %3 %4   %5 %6\n")
                         .arg(n, 2).arg(QString::fromLatin1(name), -4)
                         .arg(first.*f, 9, 'f', 1).arg(thesis ? QString::number(thesis->first.*f, 'f', 1) : QStringLiteral("-"), 9)
                         .arg(last.*f, 9, 'f', 1).arg(thesis ? QString::number(thesis->last.*f, 'f', 1) : QStringLiteral("-"), 9);
        };
        row("min", &ThesisRow::min);
        row("avg", &ThesisRow::avg);
        row("max", &ThesisRow::max);
        table += QStringLiteral("    best: fitness %1, %2 block(s) in %3 s simulated; experiment %4 s wall (thesis ≈ 30 h)\n")
                     .arg(best.fitness, 0, 'f', 1).arg(m.blocksDropped).arg(m.actualRuntime, 0, 'f', 0).arg(wall, 0, 'f', 1);
        const QString png = QDir(outDir).filePath(QStringLiteral("construction-%1.png").arg(n));
        bench::drawFitnessChart(h, QStringLiteral("Construction, %1 robot(s): fitness per generation").arg(n), png);
        table += QStringLiteral("    chart: %1\n").arg(png);
    }
    print(QStringLiteral("\nAverage fitness (thesis Table 6.1 shape): Bebal Studio vs thesis\n"
                         "robots     first 10 gen.        last 10 gen.\n"
                         "           bebal    thesis      bebal    thesis\n"));
    print(table);
    return 0;
}
