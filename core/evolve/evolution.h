#pragma once

#include "core/evolve/evaluator.h"
#include "core/evolve/generationstats.h"
#include "core/control/controllerstructure.h"
#include "core/formats/behaviourdocument.h"
#include "core/formats/experimentfile.h"
#include "core/formats/varfile.h"

#include <QString>
#include <expected>
#include <functional>
#include <memory>
#include <vector>

namespace bebal {

/// The genetic algorithm of SPEC §8 / thesis §2.5 over an abstract Evaluator.
///
/// Generations are numbered from 1 (thesis §5.7: `0001.gen` is the first) and individuals
/// from 0, in every callback, message, file and accessor. Generation g's population is
/// evaluated (TRIALS trials per individual, each seeded trialSeed(SEED, g, individual, trial),
/// fitness averaged, of any sign; a failed, NaN or infinite trial fails the individual: a line
/// in run.log, and selection ranks it below every other), logged, checkpointed, and bred into
/// generation g + 1 (breed() with
/// a Random seeded breedingSeed(SEED, g + 1)); elite copies are evaluated again with
/// generation g + 1's seeds, like every individual. Generation 1 is the initial population
/// from the `.var` values (initialPopulation(), Random seeded breedingSeed(SEED, 1)). The run
/// stops after GENERATIONS generations or when a generation's best reaches TARGET_FITNESS.
/// The results are the same for any THREADS and any order in which evaluations finish, and a
/// resumed run ends exactly as an uninterrupted one.
///
/// Threads: run() blocks the thread that calls it (the CLI's main thread, or a QThread in
/// the studio) and evaluates on its own worker pool. requestStop() and setPaused() may be
/// called from any thread. Everything else: not while run() is running. No QObject.
class Evolution {
public:
    /// How run() ended.
    enum class Outcome {
        Finished,      ///< GENERATIONS generations were evaluated
        TargetReached, ///< a generation's best reached TARGET_FITNESS
        Stopped,       ///< requestStop(): the checkpoint holds the last completed generation
    };
    /// Called when all trials of one individual are done, on a worker thread (concurrently,
    /// in no particular order). `generation` 1-based, `individual` 0-based. The evaluation is
    /// the combined one (mean fitness, 0 if failed).
    using IndividualCallback = std::function<void(int generation, int individual, const Evaluation& evaluation)>;
    /// Called on run()'s thread after a generation is written and checkpointed.
    using GenerationCallback = std::function<void(const GenerationStats& stats)>;
    /// Called on run()'s thread with each run.log message (without the timestamp).
    using LogCallback = std::function<void(const QString& message)>;

    /// A new run: checks the settings against `vars` (every gene must be a variable, one range
    /// per gene), makes `LOG_FOLDER/run_NNNN/` (LOG_FOLDER resolved against the `.exp`'s
    /// folder; "log" if unset) and the initial population. Errors are messages for the user.
    /// `vars` is the experiment's `.var`: the genes' start values, and best.var's template.
    /// `inputFiles` are the files the experiment's load read (LoadedRun::inputFiles): they go
    /// into the checkpoint's fingerprint, and each is checked at every generation's end; one
    /// that changed on disk is said once in run.log (the run goes on with what it loaded).
    [[nodiscard]] static std::expected<Evolution, QString> create(ExperimentFile settings, VarFile vars,
                                                                  std::shared_ptr<const Evaluator> evaluator,
                                                                  QStringList inputFiles = {});
    /// Continues the run in `runDirectory` from its checkpoint.json. Refused (with the keys
    /// that differ) if the experiment changed in anything but GENERATIONS, TARGET_FITNESS and
    /// THREADS (see Checkpoint::fingerprint()), and for a folder written when generations were
    /// numbered from 0 (see Checkpoint::load()). results.csv is cut back to the checkpoint.
    [[nodiscard]] static std::expected<Evolution, QString> resume(const QString& runDirectory, ExperimentFile settings,
                                                                  VarFile vars,
                                                                  std::shared_ptr<const Evaluator> evaluator,
                                                                  QStringList inputFiles = {});

    /// Moves the evolution (not while it runs).
    Evolution(Evolution&& other) noexcept;
    /// Moves the evolution (not while it runs).
    Evolution& operator=(Evolution&& other) noexcept;
    ~Evolution();

    /// Sets the IndividualCallback (before run()).
    void setOnIndividual(IndividualCallback callback);
    /// Sets the GenerationCallback (before run()).
    void setOnGeneration(GenerationCallback callback);
    /// Sets the LogCallback (before run()).
    void setOnLog(LogCallback callback);
    /// The behaviours file and structure genes (a LoadedExperiment's run.document and structure),
    /// before run(): with structure genes, every new best individual also writes best.xml, the
    /// file with its structure (ControllerStructure::apply()). Without them nothing is written.
    void setController(BehaviourDocument document, ControllerStructure structure);

    /// Runs generations until the run finishes, reaches the target or is stopped. May be called
    /// again after Stopped to go on (the abandoned generation is bred again identically).
    /// An error is an I/O failure (disk full …) or a trial that ran longer than TRIAL_WALL_LIMIT
    /// of wall time (its thread is abandoned: it keeps the worker pool alive until it returns);
    /// the message says which generation the files hold, every file whole, ready to resume.
    [[nodiscard]] std::expected<Outcome, QString> run();
    /// Asks run() to return Stopped: evaluations already running finish, the rest of the
    /// generation is abandoned; the checkpoint keeps the last completed generation.
    /// Applies to the current run() call, or to the next one if none is running.
    void requestStop();
    /// Pauses or resumes evaluation between jobs (running evaluations finish).
    void setPaused(bool paused);
    /// True while setPaused(true) holds the evolution.
    [[nodiscard]] bool isPaused() const;

    /// The run folder (absolute).
    [[nodiscard]] const QString& runDirectory() const;
    /// The last completed generation (1-based; the number of generations completed), 0 if none.
    [[nodiscard]] int lastGeneration() const;
    /// One entry per completed generation.
    [[nodiscard]] const std::vector<GenerationStats>& history() const;
    /// The best individual so far (generation 0 before the first generation).
    [[nodiscard]] const BestIndividual& best() const;
    /// The population of the last completed generation (the initial one if none).
    [[nodiscard]] const Population& population() const;
    /// The experiment's settings it runs with.
    [[nodiscard]] const ExperimentFile& settings() const;
    /// The number of evaluation threads run() uses (THREADS, 0 = all cores).
    [[nodiscard]] int threadCount() const;

private:
    struct State;
    explicit Evolution(std::unique_ptr<State> state);
    std::unique_ptr<State> m_state;
};

} // namespace bebal
