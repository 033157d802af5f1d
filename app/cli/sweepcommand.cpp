#include "app/cli/commands.h"
#include "app/cli/console.h"
#include "app/cli/options.h"
#include "app/cli/pluginoption.h"
#include "core/control/registry.h"
#include "core/evolve/checkpoint.h"
#include "core/evolve/sweeprunner.h"
#include "core/experiment/sweep.h"
#include "core/formats/experimentfile.h"
#ifdef BEBAL_WITH_MPI
#include "app/cli/mpicommands.h"
#include "core/evolve/mpisweep.h"
#endif

#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <atomic>
#include <chrono>
#include <csignal>
#include <mutex>
#include <thread>

namespace bebal::cli {

namespace {

const char* kSynopsis = R"(usage: bebal sweep SPEC_FILE [--out DIR] [--jobs N] [--threads N] [--quiet]
       bebal sweep -e x.exp [-e y.exp …] --seeds 1-30 [--set KEY=V1,V2 …] [--out DIR] [--jobs N] [--threads N]
       bebal sweep --resume DIR [--jobs N] [--threads N]

Runs an experiment for many seeds and settings: every experiment × every combination of the
--set values (the first --set varies slowest) × every seed. Each run is a normal run folder,
DIR/NNNN/run_0001 (NNNN = the run's number), as bebal evolve writes it: the same results as
bebal evolve -e x.exp --seed S with the values written into the .exp. DIR/sweep.csv has one row
per run (settings, seed, status, best fitness, first-10/last-10 generation means of min/avg/max);
DIR/sweep.json the plan. A stopped or killed sweep continues where it stopped (finished runs are
kept, a run in flight resumes from its checkpoint): run the same command again, or --resume DIR.
Summarise with bebal summarize DIR. The spec file format: docs/experiments.md, "Sweeps".)";
const char* kFooter = "exit codes: 0 every run finished, 1 a run failed or the sweep was stopped, 2 bad input or usage";

std::atomic<bool> g_interrupted{false};

extern "C" void onSweepInterrupt(int)
{
    g_interrupted.store(true);
}

} // namespace

int sweepCommand(const QStringList& args)
{
#ifdef BEBAL_WITH_MPI
    // Under mpirun/srun: rank 0 plans the sweep and hands its runs to the other ranks.
    MpiCommand mpi;
    if (mpi.isWorker())
        return mpi.serveSweep();
#endif
    QString specPath, resumeDir, outDir;
    QStringList experiments;
    std::optional<QList<quint64>> seeds;
    QList<SweepAxis> axes;
    std::optional<int> jobs, threads;
    bool quiet = false;
    QStringList positionals;
    std::optional<qlonglong> jobsGiven, threadsGiven;
    QStringList plugins;
    Options options(u"sweep"_qs, QString::fromUtf8(kSynopsis), QString::fromUtf8(kFooter));
    auto usage = [&options](const QString& message) { return options.fail(message); };
    auto absolute = [](const QString& path) { return QDir::cleanPath(QDir::current().absoluteFilePath(path)); };
    options.entry(u"SPEC_FILE"_qs, u"a sweep file: EXPERIMENT, SEEDS, SET, OUT, JOBS, THREADS lines"_qs)
        .value(u"-e"_qs, u"FILE"_qs, u"an experiment (.exp); several allowed"_qs, [&](const QString& v) -> std::optional<QString> {
            experiments << absolute(v);
            return std::nullopt;
        })
        .value(u"--seeds"_qs, u"LIST"_qs, u"seeds: 1-30, 1,2,7 or 1-3,10"_qs, [&](const QString& v) -> std::optional<QString> {
            if (seeds)
                return u"--seeds is given twice: give all seeds in one list, e.g. --seeds 1-10,20"_qs;
            auto s = parseSeedList(v);
            if (!s)
                return QStringLiteral("--seeds %1: %2").arg(shownText(v), s.error());
            seeds = *s;
            return std::nullopt;
        })
        .value(u"--set"_qs, u"KEY=V,…"_qs, u"an .exp key and its values (a comma inside a value: \\,); several allowed"_qs,
               [&](const QString& v) -> std::optional<QString> {
                   auto axis = parseSetOption(v);
                   if (!axis)
                       return QStringLiteral("--set %1: %2").arg(shownText(v), axis.error());
                   for (const SweepAxis& other : std::as_const(axes))
                       if (other.key == axis->key)
                           return QStringLiteral("--set %1 is given twice: give all its values in one --set %1=V1,V2").arg(axis->key);
                   axes << *axis;
                   return std::nullopt;
               })
        .value(u"--out"_qs, u"DIR"_qs, u"the sweep folder (default: next to SPEC_FILE, named after it; else ./sweep)"_qs,
               [&](const QString& v) -> std::optional<QString> {
                   outDir = absolute(v);
                   return std::nullopt;
               })
        .integer(u"--jobs"_qs, u"N"_qs, u"runs at once (default: all cores / --threads)"_qs, 1, 1024, &jobsGiven)
        .integer(u"--threads"_qs, u"N"_qs,
                 u"evaluation threads per run (default: all cores, at most a generation's\ntrials; measured faster than one run per core on "
                 u"the construction experiment)"_qs,
                 0, 1024, &threadsGiven)
        .value(u"--resume"_qs, u"DIR"_qs, u"continue the sweep in DIR"_qs, [&](const QString& v) -> std::optional<QString> {
            resumeDir = absolute(v);
            return std::nullopt;
        })
        .flag(u"--quiet"_qs, u"only the final summary"_qs, &quiet)
        .positionals(&positionals, 1, [&](const QString& extra) {
            return QStringLiteral("one spec file only ('%1' and '%2'); several experiments go into it as EXPERIMENT lines, or use -e")
                .arg(positionals.front(), extra);
        });
    addPluginOption(options, &plugins);
    if (const auto exit = options.parse(args))
        return *exit;
    if (!positionals.isEmpty())
        specPath = positionals.front();
    if (jobsGiven)
        jobs = static_cast<int>(*jobsGiven);
    if (threadsGiven)
        threads = static_cast<int>(*threadsGiven);

    // The plan: from sweep.json (--resume), a spec file, or the command line.
    SweepPlan plan;
    QString folder;
    if (!resumeDir.isEmpty()) {
        if (!specPath.isEmpty() || !experiments.isEmpty() || seeds || !axes.isEmpty() || !outDir.isEmpty())
            return usage(u"--resume DIR takes the sweep from DIR/sweep.json: give no spec file, -e, --seeds, --set or --out with it"_qs);
        auto read = SweepRunner::readPlan(resumeDir);
        if (!read)
            return usage(QStringLiteral("cannot resume: %1").arg(read.error()));
        plan = *read;
        folder = resumeDir;
    } else {
        SweepSpec spec;
        if (!specPath.isEmpty()) {
            if (!experiments.isEmpty() || seeds || !axes.isEmpty())
                return usage(u"give the sweep either as a spec file or as -e/--seeds/--set, not both"_qs);
            auto loaded = SweepSpec::load(specPath);
            if (!loaded) {
                printDiagnostics(loaded.error());
                return kExitBadInput;
            }
            spec = *loaded;
            if (spec.output.isEmpty()) {
                const QFileInfo info(specPath);
                spec.output = QDir::cleanPath(info.absoluteDir().filePath(info.completeBaseName()));
            }
        } else {
            if (experiments.isEmpty())
                return usage(u"need a spec file, or -e experiment.exp and --seeds (see bebal sweep --help)"_qs);
            if (!seeds)
                return usage(u"need --seeds, e.g. --seeds 1-30"_qs);
            spec.experiments = experiments;
            spec.seeds = *seeds;
            spec.axes = axes;
            spec.output = QDir::current().absoluteFilePath(u"sweep"_qs);
        }
        if (!outDir.isEmpty())
            spec.output = outDir;
        if (!jobs)
            jobs = spec.jobs;
        if (!threads)
            threads = spec.threads;
        for (const QString& e : std::as_const(spec.experiments))
            if (spec.experiments.count(e) > 1)
                return usage(QStringLiteral("'%1' is given twice: each experiment once").arg(QDir::current().relativeFilePath(e)));
        plan = SweepPlan::expand(spec);
        folder = spec.output;
    }

    // Every setting's PLUGINS (a --set may name others); a setting that does not parse names
    // none and SweepRunner::open() reports it.
    QList<PluginRequest> settingPlugins;
    for (const SweepSetting& setting : std::as_const(plan.settings))
        if (auto e = settingExperiment(setting))
            settingPlugins << PluginLoader::requestsFrom(*e);
    const std::shared_ptr<Registry> registry = registryForCommand(plugins, settingPlugins);
    if (!registry)
        return kExitBadInput;
    auto runner = SweepRunner::open(plan, folder, registry);
    if (!runner) {
        printDiagnostics(runner.error());
        return kExitBadInput;
    }
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    // By default threads inside a run, one run at a time: on the construction experiment (4 seeds
    // of construction-1.exp on 2 cores, docs/experiments.md "Options") --jobs 1 --threads 2 took
    // 27.3-29.5 s against 28.1-31.1 s for --jobs 2 --threads 1, 3-5 % faster in each of 3 rounds.
    // A run cannot keep more threads busy than a generation has trials, so never more than that;
    // the cores left over run further runs at once.
    int generationTrials = cores;
    for (qsizetype i = 0; i < plan.settings.size(); ++i) {
        const ExperimentFile& e = runner->experiment(static_cast<int>(i)).settings;
        generationTrials = std::min(generationTrials, std::max(1, e.populationSize * e.trials));
    }
    const int perRun = threads.value_or(jobs ? std::max(1, cores / *jobs) : generationTrials);
    const int atOnce = jobs.value_or(std::max(1, cores / std::max(1, perRun == 0 ? cores : perRun)));
    // The sweep folder as the messages name it: relative to here when it lies below here, else
    // absolute (never "../../../tmp/x").
    const QString relative = QDir::current().relativeFilePath(runner->folder());
    const QString where = relative.startsWith(QStringLiteral("..")) ? QFileInfo(runner->folder()).absoluteFilePath() : relative;
#ifdef BEBAL_WITH_MPI
    // Under MPI each worker rank runs --jobs runs at once (default 1) with --threads each
    // (default 1): one rank per core, as one run per core locally.
    const int rankJobs = jobs.value_or(1), rankThreads = threads.value_or(1);
    if (mpi.isMaster())
        mpi.announceSweep(runner->folder(), rankJobs, rankThreads, registry->pluginFiles());
#endif
    int done = 0;
    for (const SweepRun& r : plan.runs)
        done += runner->status(r.index).state == SweepRunStatus::State::Done;
    const int total = static_cast<int>(plan.runs.size());
    QString layout = QStringLiteral("%1 at a time × %2 thread(s) each").arg(atOnce).arg(perRun == 0 ? cores : perRun);
#ifdef BEBAL_WITH_MPI
    if (mpi.isMaster())
        layout = QStringLiteral("over %1 MPI worker rank(s), %2 at a time × %3 thread(s) each per rank")
                     .arg(mpi.size() - 1).arg(rankJobs).arg(rankThreads == 0 ? u"all"_qs : QString::number(rankThreads));
#endif
    if (!quiet)
        out(QStringLiteral("sweep: %1 run(s) (%2 setting(s) × %3 seed(s))%4, %5, in %6")
                .arg(total).arg(plan.settings.size()).arg(total / std::max<qsizetype>(1, plan.settings.size()))
                .arg(done ? QStringLiteral(", %1 done already").arg(done) : QString())
                .arg(layout, where));

    std::mutex printing;
    std::atomic<int> finished{done};
    QElapsedTimer clock;
    clock.start();
    auto onEvent = [&](const SweepRunEvent& e) {
        std::lock_guard lock(printing);
        if (e.kind == SweepRunEvent::Kind::Failed) {
            err(QStringLiteral("bebal sweep: %1").arg(e.message));
            return;
        }
        if (e.kind != SweepRunEvent::Kind::Finished)
            return;
        ++finished;
        if (quiet)
            return;
        const SweepRun& r = plan.runs[e.run - 1];
        auto checkpoint = Checkpoint::load(runner->runFolder(e.run));
        const QString best = checkpoint && checkpoint->best.generation > 0 ? QString::number(checkpoint->best.fitness, 'f', 2) : u"-"_qs;
        out(QStringLiteral("[%1/%2] run %3 (%4, seed %5): best fitness %6%7")
                .arg(finished.load()).arg(total).arg(e.run).arg(plan.settings[r.setting].label()).arg(r.seed).arg(best)
                .arg(e.message.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(e.message)));
    };
    g_interrupted.store(false);
    std::signal(SIGINT, onSweepInterrupt);
    std::signal(SIGTERM, onSweepInterrupt);
    std::atomic<bool> over{false};
    int failures = 0;
    std::thread work([&]() {
#ifdef BEBAL_WITH_MPI
        if (mpi.isMaster()) {
            failures = runSweepOverRanks(mpi.session(), *runner, onEvent, [&] { return runner->stopRequested(); });
            over.store(true);
            return;
        }
#endif
        failures = runLocally(*runner, atOnce, perRun, onEvent);
        over.store(true);
    });
    while (!over.load()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        if (g_interrupted.load() && !runner->stopRequested())
            runner->requestStop();
    }
    work.join();
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    const double wall = clock.nsecsElapsed() / 1e9;
    if (failures > 0) {
        err(QStringLiteral("bebal sweep: %1 of %2 run(s) finished; once that is dealt with, continue with: bebal sweep --resume %3")
                .arg(finished.load()).arg(total).arg(where));
        return kExitRuntime;
    }
    if (finished.load() < total) {
        out(QStringLiteral("stopped: %1 of %2 run(s) finished (runs in flight keep their checkpoints); continue with: bebal sweep --resume %3")
                .arg(finished.load()).arg(total).arg(where));
        return kExitRuntime;
    }
    out(QStringLiteral("sweep done: %1 run(s) in %2 s wall; %3/%4 has one row per run; summarise with: bebal summarize %3")
            .arg(total).arg(wall, 0, 'f', 1).arg(where, SweepRunner::csvFileName()));
    return kExitOk;
}

} // namespace bebal::cli
