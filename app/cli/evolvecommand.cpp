#include "app/cli/commands.h"
#include "app/cli/console.h"
#include "app/cli/evolveprogress.h"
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
#include <QFileInfo>
#include <atomic>
#include <csignal>
#include <cstdio>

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

    const std::shared_ptr<Registry> registry = registryForCommand(plugins, PluginLoader::requestsFromFile(expPath));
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
    evo.setController(loaded->run.document, loaded->structure);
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
    const MovementRecorder movement(*evaluator, s, evo.runDirectory());
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
    if (!quiet)
        out(QStringLiteral("evolving %1: %2 generation(s) × %3 individual(s) × %4 trial(s), %5, logs in %6")
                .arg(QFileInfo(expPath).fileName()).arg(s.generations).arg(s.populationSize).arg(s.trials).arg(evaluatedOn)
                .arg(QDir::current().relativeFilePath(evo.runDirectory())));
    if (!quiet && movement.active())
        out(QStringLiteral("movement logs (LOG_MOVEMENT %1) in %2")
                .arg(movement.mode() == MovementRecorder::Mode::All ? QStringLiteral("all") : QStringLiteral("best"),
                     QDir::current().relativeFilePath(MovementRecorder::folder(evo.runDirectory()))));
    const EvolveProgress progress(evo, s, movement, movementThreads, ProgressStyle{terminal, quiet}, g_interrupted);
    const auto outcome = evo.run();
    progress.finish();
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    // With structure genes the report says the best individual's structure (best.xml holds it).
    QString structure;
    if (!loaded->structure.empty()) {
        const std::span<const double> all(evo.best().genes);
        structure = loaded->structure.describe(*loaded->run.setup->program, all.subspan(std::min(all.size(), static_cast<size_t>(s.genes.size()))));
    }
    return reportEvolution(evo, outcome, s, progress.elapsed(), structure);
}

} // namespace bebal::cli
