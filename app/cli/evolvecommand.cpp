#include "app/cli/commands.h"
#include "app/cli/console.h"
#include "app/cli/options.h"
#include "app/cli/pluginoption.h"
#include "core/control/registry.h"
#include "core/evolve/checkpoint.h"
#include "core/evolve/evolution.h"
#include "core/evolve/movementrecorder.h"
#include "core/evolve/trialevaluator.h"
#ifdef BEBAL_WITH_MPI
#include "app/cli/mpicommands.h"
#endif

#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <mutex>

namespace bebal::cli {

namespace {

const char* kSynopsis = R"(usage: bebal evolve -e experiment.exp [--threads N] [--seed N] [--generations N]
       bebal evolve --resume RUN_DIR [--threads N]

Evolves the experiment's genes with the genetic algorithm (SPEC §8), evaluating individuals in
parallel. Logs go to LOG_FOLDER/run_NNNN/: results.csv, NNNN.gen (0001.gen is the first
generation), run.log, best.var, and a checkpoint after every generation; robots with
log_movement="true" get movement/GGGG_<robot>.csv per LOG_MOVEMENT (best, all, none).
Generations are numbered from 1, individuals from 0: the summary's (generation G, individual I)
replays with bebal replay RUN_DIR --generation G --individual I. Ctrl-C stops after the last completed
generation; resume with --resume RUN_DIR. Results are identical for any --threads.)";
const char* kFooter = "exit codes: 0 finished, 1 runtime failure or stopped, 2 bad input or usage";

std::atomic<bool> g_interrupted{false};

extern "C" void onInterrupt(int)
{
    g_interrupted.store(true);
}

QString bar(double fraction, int width)
{
    const int filled = static_cast<int>(fraction * width + 0.5);
    return QString(filled, u'#') + QString(width - filled, u'.');
}

QString duration(double seconds)
{
    if (seconds < 1)
        return QStringLiteral("%1 ms").arg(seconds * 1000, 0, 'f', 0);
    if (seconds < 60)
        return QStringLiteral("%1 s").arg(seconds, 0, 'f', 1);
    return QStringLiteral("%1 min %2 s").arg(static_cast<int>(seconds) / 60).arg(static_cast<int>(seconds) % 60);
}

} // namespace

int evolveCommand(const QStringList& args)
{
#ifdef BEBAL_WITH_MPI
    // Under mpirun/srun: rank 0 runs the GA below, the other ranks evaluate for it.
    MpiCommand mpi;
    if (mpi.isWorker())
        return mpi.serveEvolve();
#endif
    QString expPath, resumeDir;
    std::optional<qlonglong> threadsGiven, generationsGiven, seedGiven;
    bool quiet = false;
    QStringList plugins;
    Options options(u"evolve"_qs, QString::fromUtf8(kSynopsis), QString::fromUtf8(kFooter));
    options.text(u"-e"_qs, u"FILE"_qs, u"the experiment (.exp)"_qs, &expPath)
        .integer(u"--threads"_qs, u"N"_qs, u"worker threads (default: THREADS, else all cores)"_qs, 0, &threadsGiven)
        .integer(u"--seed"_qs, u"N"_qs, u"overrides SEED"_qs, 0, &seedGiven)
        .integer(u"--generations"_qs, u"N"_qs, u"overrides GENERATIONS"_qs, 1, &generationsGiven)
        .text(u"--resume"_qs, u"DIR"_qs, u"continue a stopped or killed run"_qs, &resumeDir)
        .flag(u"--quiet"_qs, u"only the final summary"_qs, &quiet);
    addPluginOption(options, &plugins);
    if (const auto exit = options.parse(args))
        return *exit;
    std::optional<int> threads, generations;
    std::optional<quint64> seed;
    if (threadsGiven)
        threads = static_cast<int>(std::min<qlonglong>(*threadsGiven, 1024));
    if (generationsGiven)
        generations = static_cast<int>(std::min<qlonglong>(*generationsGiven, 1000000));
    if (seedGiven)
        seed = static_cast<quint64>(*seedGiven);
    if (!resumeDir.isEmpty()) {
        auto checkpoint = Checkpoint::load(resumeDir);
        if (!checkpoint) {
            err(QStringLiteral("bebal evolve: cannot resume: %1").arg(checkpoint.error()));
            return kExitBadInput;
        }
        if (expPath.isEmpty())
            expPath = checkpoint->experiment;
    }
    if (expPath.isEmpty()) {
        err(QStringLiteral("bebal evolve: need -e experiment.exp or --resume RUN_DIR"));
        err(options.help());
        return kExitBadInput;
    }

    const std::shared_ptr<Registry> registry = registryForCommand(plugins, QStringList{expPath});
    if (!registry)
        return kExitBadInput;
    auto loaded = loadExperiment(expPath, registry);
    if (!loaded) {
        printDiagnostics(loaded.error());
        return kExitBadInput;
    }
    printDiagnostics(loaded->notices, true);
    if (threads)
        loaded->settings.threads = *threads;
    if (generations)
        loaded->settings.generations = *generations;
    if (seed)
        loaded->settings.seed = *seed;
    auto evaluator = TrialEvaluator::create(*loaded);
    if (!evaluator) {
        printDiagnostics(evaluator.error());
        return kExitBadInput;
    }
    // The threads of this process: the evaluations' (threaded run) and the movement logs'.
    const int localThreads = loaded->settings.threads;
    std::shared_ptr<const Evaluator> gaEvaluator = *evaluator;
    QString evaluatedOn;
#ifdef BEBAL_WITH_MPI
    if (mpi.isMaster()) {
        const auto fingerprint = Checkpoint::fingerprint(loaded->settings, loaded->run.variables, loaded->run.inputFiles);
        if (!fingerprint) {
            err(QStringLiteral("bebal evolve: %1").arg(fingerprint.error()));
            return kExitBadInput;
        }
        auto master = mpi.startEvolve(QFileInfo(expPath).absoluteFilePath(), seed, generations, threads, registry->pluginFiles(),
                                     fingerprintText(*fingerprint));
        if (!master) {
            err(QStringLiteral("bebal evolve: %1").arg(master.error()));
            return kExitBadInput;
        }
        // The pool's threads on rank 0 only wait for the workers: one per evaluation in flight.
        loaded->settings.threads = (*master)->slots();
        gaEvaluator = (*master)->evaluator();
        evaluatedOn = QStringLiteral("%1 MPI worker rank(s) with %2 thread(s) in all")
                          .arg((*master)->workers().size())
                          .arg((*master)->workerThreads());
    }
#endif
    auto evolution = resumeDir.isEmpty()
                         ? Evolution::create(loaded->settings, loaded->run.variables, gaEvaluator, loaded->run.inputFiles)
                         : Evolution::resume(resumeDir, loaded->settings, loaded->run.variables, gaEvaluator, loaded->run.inputFiles);
    if (!evolution) {
        err(QStringLiteral("bebal evolve: %1").arg(evolution.error()));
        return kExitBadInput;
    }
    Evolution& evo = *evolution;
    const ExperimentFile& s = loaded->settings;
    if (evaluatedOn.isEmpty())
        evaluatedOn = QStringLiteral("%1 thread(s)").arg(evo.threadCount());
    const int movementThreads = localThreads;
    bool terminal = stdoutIsTerminal() && !quiet;
#ifdef BEBAL_WITH_MPI
    // mpirun hands rank 0 a pseudo-terminal even when its output goes to a file (a Slurm job's
    // log): one line per generation, not a progress bar redrawn per individual.
    if (mpi.isMaster())
        terminal = false;
#endif
    const int population = s.populationSize;
    std::atomic<int> done{0};
    std::mutex printing;
    QElapsedTimer clock;
    clock.start();
    // Generations are numbered from 1: the first this session evaluates, and the one being evaluated.
    const int firstGeneration = evo.lastGeneration() + 1;
    int currentGeneration = firstGeneration;
    const MovementRecorder movement(*evaluator, s, evo.runDirectory());
    double lastMin = 0, lastAvg = 0, lastMax = 0;

    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
    if (!quiet)
        out(QStringLiteral("evolving %1: %2 generation(s) × %3 individual(s) × %4 trial(s), %5, logs in %6")
                .arg(QFileInfo(expPath).fileName()).arg(s.generations).arg(population).arg(s.trials).arg(evaluatedOn)
                .arg(QDir::current().relativeFilePath(evo.runDirectory())));
    if (!quiet && movement.active())
        out(QStringLiteral("movement logs (LOG_MOVEMENT %1) in %2")
                .arg(movement.mode() == MovementRecorder::Mode::All ? QStringLiteral("all") : QStringLiteral("best"),
                     QDir::current().relativeFilePath(MovementRecorder::folder(evo.runDirectory()))));
    auto progress = [&]() {
        const int generationsLeft = s.generations - firstGeneration + 1;
        const double fraction = generationsLeft > 0
                                    ? ((currentGeneration - firstGeneration) + done.load() / double(population)) / generationsLeft
                                    : 1.0;
        const double elapsed = clock.nsecsElapsed() / 1e9;
        const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
        // min/avg/max are those of the last completed generation ("-" before the first).
        auto figure = [&](double v) { return currentGeneration > firstGeneration ? QString::number(v, 'f', 1) : QStringLiteral("-"); };
        const QString line = QStringLiteral("\r[%1] gen %2/%3 ind %4/%5  min %6 avg %7 max %8  ETA %9  ")
                                 .arg(bar(fraction, 24)).arg(std::min(currentGeneration, s.generations)).arg(s.generations).arg(done.load()).arg(population)
                                 .arg(figure(lastMin), figure(lastAvg), figure(lastMax), duration(eta));
        std::fputs(line.toUtf8().constData(), stdout);
        std::fflush(stdout);
    };
    evo.setOnIndividual([&](int, int, const Evaluation&) {
        ++done;
        if (g_interrupted.load())
            evo.requestStop();
        if (terminal) {
            std::lock_guard lock(printing);
            progress();
        }
    });
    evo.setOnGeneration([&](const GenerationStats& g) {
        lastMin = g.minFitness;
        lastAvg = g.avgFitness;
        lastMax = g.maxFitness;
        currentGeneration = g.generation + 1;
        done.store(0);
        if (g_interrupted.load())
            evo.requestStop();
        // The movement of this generation's best (or every individual), re-run now that it is logged.
        const auto movementError = movement.record(g, evo.population(), movementThreads);
        std::lock_guard lock(printing);
        if (movementError) {
            if (terminal)
                std::fputs("\n", stdout);
            err(QStringLiteral("bebal evolve: warning: %1").arg(*movementError));
        }
        if (terminal)
            progress();
        else if (!quiet)
            out(QStringLiteral("generation %1/%2: min %3 avg %4 max %5 (%6 s)")
                    .arg(g.generation).arg(s.generations).arg(g.minFitness, 0, 'f', 2).arg(g.avgFitness, 0, 'f', 2)
                    .arg(g.maxFitness, 0, 'f', 2).arg(g.timeSeconds, 0, 'f', 2));
    });
    evo.setOnLog([&](const QString& message) {
        if (message.contains(QStringLiteral("failed")) && !quiet) {
            std::lock_guard lock(printing);
            if (terminal)
                std::fputs("\n", stdout);
            err(message);
        }
    });
    auto outcome = evo.run();
    if (terminal)
        std::fputs("\n", stdout);
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    const double wall = clock.nsecsElapsed() / 1e9;
    const BestIndividual& best = evo.best();
    const QString runDir = QDir::current().relativeFilePath(evo.runDirectory());
    if (!outcome) {
        err(QStringLiteral("bebal evolve: %1").arg(outcome.error()));
        if (Checkpoint::load(evo.runDirectory()))
            err(QStringLiteral("bebal evolve: once that is dealt with, continue with: bebal evolve --resume %1").arg(runDir));
        return kExitRuntime;
    }
    switch (*outcome) {
    case Evolution::Outcome::Stopped:
        if (evo.lastGeneration() < 1)
            out(QStringLiteral("stopped before generation 1 was completed: there is nothing to resume"));
        else
            out(QStringLiteral("stopped after generation %1; continue with: bebal evolve --resume %2").arg(evo.lastGeneration()).arg(runDir));
        return kExitRuntime;
    case Evolution::Outcome::TargetReached:
        out(QStringLiteral("target fitness reached in generation %1").arg(evo.lastGeneration()));
        break;
    case Evolution::Outcome::Finished:
        break;
    }
    QStringList genes;
    for (qsizetype i = 0; i < s.genes.size() && static_cast<size_t>(i) < best.genes.size(); ++i)
        genes << QStringLiteral("%1 = %2").arg(s.genes[i]).arg(best.genes[static_cast<size_t>(i)], 0, 'g', 6);
    if (best.generation < 1) {
        out(QStringLiteral("done in %1 wall: every individual failed (see %2/run.log)").arg(duration(wall), runDir));
        return kExitRuntime;
    }
    out(QStringLiteral("done in %1 wall: best fitness %2 (generation %3, individual %4)")
            .arg(duration(wall)).arg(best.fitness, 0, 'f', 2).arg(best.generation).arg(best.individual));
    out(QStringLiteral("best genes: %1").arg(genes.join(QStringLiteral(", "))));
    out(QStringLiteral("logs: %1 (results.csv, best.var)").arg(runDir));
    return kExitOk;
}

} // namespace bebal::cli
