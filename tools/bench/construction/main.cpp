// The thesis's construction experiment (chapter 6) at full scale, over many seeds, in two variants:
// "ours" (examples/construction/construction-N.exp) and "stage" (construction-stage-N.exp: Stage's
// sensors, Pioneer limits and the wall-line rule). One sweep (core/evolve/sweeprunner) runs every
// robot count × variant × seed; then, per variant, thesis Table 6.1's cells as mean ± sd across the
// runs beside the thesis's single-run numbers, the first-10 → last-10 change with its 95 %
// confidence interval and the Mann–Whitney p (core/evolve/summary, statistics), the best
// individual of each setting, the band charts (core/evolve/summarychart) and the wall times.
//   bench_construction [--seeds 1-20] [--variants ours,stage] [--robots 1,2,4] [--jobs N]
//                      [--threads N] [--generations N] [--out DIR]
#include "core/control/registry.h"
#include "core/evolve/checkpoint.h"
#include "core/evolve/geneticoperators.h"
#include "core/evolve/summary.h"
#include "core/evolve/summarychart.h"
#include "core/evolve/sweeprunner.h"
#include "core/evolve/trialevaluator.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <algorithm>
#include <functional>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <thread>

using namespace bebal;

namespace {

// Thesis Table 6.1: average fitness over the first and the last ten generations, one GA run each.
constexpr FitnessTriple kThesisFirst[] = {{79.2, 180.17, 237.6}, {198.0, 350.34, 475.2}, {261.1, 665.56, 1098.3}};
constexpr FitnessTriple kThesisLast[] = {{135.0, 253.8, 368.64}, {108.0, 340.71, 531.0}, {378.0, 802.04, 1254.64}};
int thesisRow(int robots) { return robots == 1 ? 0 : robots == 2 ? 1 : 2; }

void print(const char* text) { std::fputs(text, stdout); std::fflush(stdout); }
void print(const QString& text) { print(text.toUtf8().constData()); }

QString signedNumber(double v, int decimals = 1) { return (v >= 0 ? QStringLiteral("+") : QString()) + QString::number(v, 'f', decimals); }

QString variantTitle(const QString& v)
{
    return v == u"stage" ? QStringLiteral("Stage-faithful (construction-stage-N.exp: Stage 2.1 sonar cones and blobfinder, "
                                          "Pioneer 0.5 m/s and 90 deg/s, sensor noise, a block counts on the wall line)")
                         : QStringLiteral("Bebal Studio's own (construction-N.exp: single-ray sonar, one blob per object, "
                                          "1 m/s, no noise, a block counts while it lies in the site)");
}

} // namespace

int main(int argc, char** argv)
{
    // The band charts are drawn with OpenCV: no Qt Gui and no display needed.
    QCoreApplication app(argc, argv);
    QStringList args = app.arguments().mid(1);
    QList<int> robots{1, 2, 4};
    QStringList variants{QStringLiteral("ours"), QStringLiteral("stage")};
    QString seedText = QStringLiteral("1");
    int jobs = 0, threads = 0, generations = 0;
    QString outDir = QDir::current().filePath(QStringLiteral("construction-results"));
    const QString usage = QStringLiteral(
        "usage: bench_construction [--seeds 1-20] [--variants ours,stage] [--robots 1,2,4] [--jobs N]\n"
        "                          [--threads N] [--generations N] [--out DIR]\n"
        "  --seeds        GA seeds, e.g. 1-20 or 1,5,9 (default 1: one run per setting, as the thesis)\n"
        "  --variants     ours (construction-N.exp), stage (construction-stage-N.exp) or both (default)\n"
        "  --robots       robot counts, each 1, 2 or 4\n"
        "  --jobs         runs at once (default: all cores / --threads; without --threads one run\n"
        "                 per core, or with one seed one run at a time)\n"
        "  --threads      evaluation threads per run (default: all cores / --jobs)\n"
        "  --generations  generations per run (default: the .exp's 50)\n"
        "  --out          folder for the sweep (DIR/sweep) and the charts (default ./construction-results);\n"
        "                 runs already done there are reused: give a new folder to time a full study\n");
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
                ok = ok && positive(r, &n) && (n == 1 || n == 2 || n == 4) && !robots.contains(n);
                robots << n;
            }
        } else if (option == QStringLiteral("--variants")) {
            variants.clear();
            for (const QString& v : value.split(u',')) {
                ok = ok && (v == u"ours" || v == u"stage") && !variants.contains(v);
                variants << v;
            }
        } else if (option == QStringLiteral("--seeds")) {
            seedText = value;
            if (auto seeds = parseSeedList(value); !seeds) {
                print(QStringLiteral("bench_construction: --seeds %1: %2\n").arg(value, seeds.error()) + usage);
                return 2;
            }
        } else if (option == QStringLiteral("--jobs")) {
            ok = positive(value, &jobs);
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
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    // By default, over several seeds, one run per core with one thread each: on the 2-core
    // machine 2 × 1 ran seeds 1-2 of the study in 78.8 s, 1 × 2 in 86.6 s (a run's 12 trials per
    // generation wait for the generation's slowest; runs side by side do not wait for each
    // other). With one seed, one run at a time with a thread per core, so that each setting's
    // wall time is its time on the whole machine (README's table of wall times).
    const bool oneSeed = parseSeedList(seedText)->size() == 1;
    if (jobs == 0)
        jobs = threads == 0 ? (oneSeed ? 1 : cores) : std::max(1, cores / threads);
    if (threads == 0)
        threads = std::max(1, cores / jobs);

    // The sweep: its settings most expensive first (Stage-faithful before ours, more robots
    // first: a Stage trial always runs its full 900 s), then seed, so that the last runs to
    // start, which the other cores may wait for, are the shortest. Tables and charts list the
    // settings as given (variant, then robot count).
    SweepSpec spec;
    spec.seeds = *parseSeedList(seedText);
    struct Setting {
        QString variant;
        int robots = 0;
    };
    std::vector<Setting> settings;
    for (const QString& v : variants)
        for (int n : robots)
            settings.push_back({v, n});
    std::ranges::stable_sort(settings, std::greater{}, [](const Setting& s) { return s.robots * (s.variant == u"stage" ? 2 : 1); });
    for (const Setting& s : settings)
        spec.experiments << QStringLiteral(BEBAL_SOURCE_DIR "/examples/construction/construction-%1%2.exp")
                                .arg(s.variant == u"stage" ? QStringLiteral("stage-") : QString()).arg(s.robots);
    if (generations > 0)
        spec.axes << SweepAxis{QStringLiteral("GENERATIONS"), {QString::number(generations)}};
    spec.output = QDir(outDir).filePath(QStringLiteral("sweep"));
    const SweepPlan plan = SweepPlan::expand(spec);
    auto runner = SweepRunner::open(plan, spec.output, Registry::createDefault());
    if (!runner) {
        for (const Diagnostic& d : runner.error())
            print(d.toString() + u'\n');
        return 2;
    }
    int already = 0;
    for (const SweepRun& r : plan.runs)
        already += runner->status(r.index).state == SweepRunStatus::State::Done;
    const int total = static_cast<int>(plan.runs.size());
    print(QStringLiteral("%1 run(s): %2 variant(s) × %3 robot count(s) × %4 seed(s), %5 at a time × %6 thread(s), in %7%8\n")
              .arg(total).arg(variants.size()).arg(robots.size()).arg(spec.seeds.size()).arg(jobs).arg(threads).arg(spec.output)
              .arg(already ? QStringLiteral(" (%1 done already: reused)").arg(already) : QString()));

    // Run everything, timing each run and each setting's runs (the sum of their wall times).
    std::mutex lock;
    std::map<int, QElapsedTimer> started;
    std::vector<double> settingSeconds(plan.settings.size(), 0.0);
    int finished = already;
    QElapsedTimer clock;
    clock.start();
    const int failures = runLocally(*runner, jobs, threads, [&](const SweepRunEvent& e) {
        std::lock_guard guard(lock);
        const SweepRun& r = plan.runs[e.run - 1];
        if (e.kind == SweepRunEvent::Kind::Started) {
            started[e.run].start();
            return;
        }
        if (e.kind == SweepRunEvent::Kind::Failed) {
            print(QStringLiteral("run %1 failed: %2\n").arg(e.run).arg(e.message));
            return;
        }
        if (e.kind != SweepRunEvent::Kind::Finished)
            return;
        const double seconds = started.contains(e.run) ? started[e.run].nsecsElapsed() / 1e9 : 0.0;
        settingSeconds[static_cast<size_t>(r.setting)] += seconds;
        ++finished;
        print(QStringLiteral("[%1/%2] %3 seed %4: %5 s\n").arg(finished).arg(total).arg(plan.settings[r.setting].label()).arg(r.seed)
                  .arg(seconds, 0, 'f', 1));
    });
    const double wall = clock.nsecsElapsed() / 1e9;
    if (failures > 0) {
        print(QStringLiteral("%1 run(s) failed\n").arg(failures));
        return 1;
    }
    if (auto error = runner->writeCsv())
        print(*error + u'\n');

    // Per setting: the runs' fitness per generation, summarised; the best individual of all its runs.
    QString report;
    for (const QString& v : variants) {
        std::vector<SettingSummary> summaries;
        QString table;
        for (int n : robots) {
            const auto s = static_cast<size_t>(std::ranges::find_if(settings, [&](const Setting& x) { return x.variant == v && x.robots == n; })
                                               - settings.begin());
            std::vector<RunFitness> runs;
            int bestRun = -1;
            BestIndividual best;
            for (const SweepRun& r : plan.runs) {
                if (r.setting != static_cast<int>(s))
                    continue;
                auto fitness = RunFitness::read(runner->runFolder(r.index));
                if (!fitness) {
                    print(fitness.error() + u'\n');
                    return 1;
                }
                runs.push_back(*fitness);
                auto checkpoint = Checkpoint::load(runner->runFolder(r.index));
                if (checkpoint && checkpoint->best.generation > 0 && (bestRun < 0 || checkpoint->best.fitness > best.fitness)) {
                    best = checkpoint->best;
                    bestRun = r.index;
                }
            }
            auto summary = SettingSummary::of(QStringLiteral("%1 robot(s)").arg(n), runs);
            if (!summary) {
                print(summary.error() + u'\n');
                return 1;
            }
            summaries.push_back(*summary);
            const SettingSummary& sum = summaries.back();
            const FitnessTriple tf = kThesisFirst[thesisRow(n)], tl = kThesisLast[thesisRow(n)];
            const double FitnessTriple::* fields[3] = {&FitnessTriple::min, &FitnessTriple::avg, &FitnessTriple::max};
            const char* names[3] = {"min", "avg", "max"};
            for (size_t k = 0; k < 3; ++k) {
                const MeanSd& f = sum.first[k];
                const MeanSd& l = sum.last[k];
                const stats::MeanChange& c = sum.change[k];
                const QString ci = std::isnan(c.low) ? QStringLiteral("(one run)") : QStringLiteral("[%1, %2]").arg(signedNumber(c.low), signedNumber(c.high));
                const QString rel = std::abs(f.mean) > 1e-9 && !std::isnan(c.low)
                                        ? QStringLiteral("%1 % [%2, %3]").arg(signedNumber(100 * c.mean / f.mean, 0), signedNumber(100 * c.low / f.mean, 0),
                                                                              signedNumber(100 * c.high / f.mean, 0))
                                        : QStringLiteral("-");
                const double p = sum.test[k].p;
                table += QStringLiteral("%1 %2  %3 %4   %5 %6   %7 %8  %9  %10\n")
                             .arg(k == 0 ? QString::number(n) : QString(), 2)
                             .arg(QString::fromLatin1(names[k]), -3)
                             .arg(QStringLiteral("%1 ± %2").arg(f.mean, 0, 'f', 1).arg(f.sd, 0, 'f', 1), 16)
                             .arg(tf.*fields[k], 8, 'f', 1)
                             .arg(QStringLiteral("%1 ± %2").arg(l.mean, 0, 'f', 1).arg(l.sd, 0, 'f', 1), 16)
                             .arg(tl.*fields[k], 8, 'f', 1)
                             .arg(signedNumber(c.mean), 7)
                             .arg(ci, -17)
                             .arg(rel, -20)
                             .arg(p >= 0.001 ? QString::number(p, 'f', 3) : QString::number(p, 'e', 1));
            }
            if (bestRun > 0) {
                const SweepRun& r = plan.runs[bestRun - 1];
                const LoadedExperiment& loaded = runner->experiment(r.setting);
                QString blocks = QStringLiteral("?");
                if (auto evaluator = TrialEvaluator::create(loaded)) {
                    TrialMetrics m;
                    (void)(*evaluator)->evaluate(best.genes, trialSeed(r.seed, best.generation, best.individual, 0), &m);
                    blocks = QStringLiteral("%1 block(s) in %2 s simulated").arg(m.blocksDropped).arg(m.actualRuntime, 0, 'f', 0);
                }
                table += QStringLiteral("    best: %1 (seed %2, generation %3, individual %4): fitness %5, %6\n"
                                        "          replay: bebal replay %7 --generation %3 --individual %4\n")
                             .arg(r.runFolderName()).arg(r.seed).arg(best.generation).arg(best.individual).arg(best.fitness, 0, 'f', 1)
                             .arg(blocks, runner->runFolder(bestRun));
            }
            table += QStringLiteral("    wall: %1 s over %2 run(s) run now (%3 s each on average)\n")
                         .arg(settingSeconds[s], 0, 'f', 1).arg(sum.runs)
                         .arg(settingSeconds[s] / std::max(1, sum.runs), 0, 'f', 1);
        }
        const QString png = QDir(outDir).filePath(QStringLiteral("construction-%1.png").arg(v));
        if (auto error = writeBandChartPng(summaries, png))
            print(*error + u'\n');
        report += QStringLiteral("\n%1\n%2 seed(s) per robot count; cells: mean ± sd across the runs of the per-run mean over the first / "
                                 "last 10 generations;\nthesis: its one run (Table 6.1). change: last − first, mean with 95 % CI "
                                 "(Student's t, paired by run), relative to the first-10 mean;\np: two-sided Mann–Whitney U, "
                                 "last-10 against first-10 values of the runs.\n"
                                 "robots   first 10 gen.    thesis      last 10 gen.    thesis    change [95 % CI]          relative [95 % CI]    p\n")
                      .arg(variantTitle(v)).arg(spec.seeds.size())
                  + table + QStringLiteral("    chart: %1\n").arg(png);
    }
    print(report);
    print(QStringLiteral("\nwhole study: %1 s wall (%2 run(s) run now, %3 reused) with %4 run(s) at a time × %5 thread(s) on %6 core(s)\n")
              .arg(wall, 0, 'f', 1).arg(total - already).arg(already).arg(jobs).arg(threads).arg(cores));
    return 0;
}
