#pragma once

#include "core/evolve/evolution.h"
#include "core/evolve/trialevaluator.h"
#include "core/experiment/livesession.h"

#include <QObject>
#include <QString>
#include <QTimer>
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <variant>
#include <vector>

class QThread;

namespace bebal {

/// Runs the genetic algorithm for the studio (SPEC §11: "GA and simulations run on worker
/// threads; the GUI never blocks"). start() or resume() makes an Evolution and runs
/// Evolution::run() on a QThread of its own, whose evaluation workers inherit a nicer
/// scheduling priority than the GUI's. The engine's callbacks (worker threads and the run
/// thread) are queued, coalesced for at most kFlushMs, and re-emitted on the GUI thread in the
/// order they happened: runStarted, then per generation generationStarted, individualDone × N,
/// generationDone, with log lines in between, and finally finished(). Generations are numbered
/// from 1 and individuals from 0, as in the run's files. Robots with log_movement="true" get
/// their movement logs per the .exp's LOG_MOVEMENT (MovementRecorder), announced in log().
///
/// pause() and stop() return at once; stop() lets the running trials end, and finished()
/// arrives later. The GUI thread never waits for the evolution, except in the destructor
/// (which stops the run and joins its thread, a few trials' time).
class EvolutionHost : public QObject {
    Q_OBJECT
public:
    enum class State { Idle, Running, Paused, Stopping };
    /// Longest delay between an engine event and its signal, milliseconds.
    static constexpr int kFlushMs = 20;
    /// Scheduling niceness of the run thread and its evaluation workers (Linux), above the
    /// live simulation's (LiveSession::kNiceness), so that the GUI and a replay stay smooth.
    static constexpr int kNiceness = 10;

    explicit EvolutionHost(QObject* parent = nullptr);
    ~EvolutionHost() override;

    [[nodiscard]] State state() const { return m_state; }
    [[nodiscard]] bool isBusy() const { return m_state != State::Idle; }
    /// The folder of the current or last run, empty before the first.
    [[nodiscard]] const QString& runDirectory() const { return m_runDirectory; }
    /// The experiment of the current or last run (nullptr before the first).
    [[nodiscard]] const LoadedExperiment* experiment() const { return m_experiment.get(); }

    /// Starts a new run of `experiment` (its settings as they are: GENERATIONS, THREADS …).
    /// Refused with a message if a run is going on or the run cannot be created (bad
    /// settings, a log folder that cannot be made). On success runStarted() follows.
    [[nodiscard]] std::optional<QString> start(LoadedExperiment experiment);
    /// Continues the run in `runDirectory` from its checkpoint; refused with a message if the
    /// experiment changed since (see Evolution::resume) or a run is going on.
    [[nodiscard]] std::optional<QString> resume(const QString& runDirectory, LoadedExperiment experiment);
    /// Pauses (true) or continues (false) between trials; running trials finish.
    void setPaused(bool paused);
    /// Asks the run to stop after the running trials; returns at once, finished() follows.
    void stop();

    /// What replaying `individual` of `generation` (genes `genes`) must load into a LiveSession
    /// to repeat its logged trial `trial`: the run's setup, the variables with the genes applied,
    /// the seed trialSeed(SEED, generation, individual, trial), movement logs as `bebal replay`
    /// writes them (run_NNNN/movement/GGGG_III_<robot>.csv). Nullopt before the first run.
    [[nodiscard]] std::optional<LiveRun> replayRun(int generation, int individual, const Genome& genes, int trial = 0) const;

Q_SIGNALS:
    void stateChanged(bebal::EvolutionHost::State state);
    /// A run began: its folder, settings and the generations a resumed run already has.
    void runStarted(const QString& runDirectory, const bebal::ExperimentFile& settings,
                    const std::vector<bebal::GenerationStats>& history);
    /// `generation` (1-based) is about to be evaluated; `genomes[i]` are individual i's genes (0-based).
    void generationStarted(int generation, const bebal::Population& genomes);
    /// All trials of an individual are done (combined evaluation: mean fitness, 0 if failed).
    void individualDone(int generation, int individual, const bebal::Evaluation& evaluation);
    /// A generation was evaluated, written to results.csv and checkpointed.
    void generationDone(const bebal::GenerationStats& stats);
    /// A run.log line (without the timestamp).
    void log(const QString& message);
    /// The run ended: `outcome` set, or `error` (an I/O failure; the last checkpoint is intact).
    /// `lastGeneration` is the last completed generation (1-based, 0 if none), `best` the best so far.
    void finished(std::optional<bebal::Evolution::Outcome> outcome, const QString& error, int lastGeneration,
                  const bebal::BestIndividual& best);

private:
    struct IndividualEvent {
        int generation;
        int individual;
        Evaluation evaluation;
    };
    struct GenerationStartEvent {
        int generation;
        Population genomes;
    };
    struct LogEvent {
        QString text;
    };
    using Event = std::variant<IndividualEvent, GenerationStartEvent, GenerationStats, LogEvent>;

    void launch(Evolution evolution, std::unique_ptr<LoadedExperiment> experiment, std::shared_ptr<TrialEvaluator> evaluator,
                const std::vector<double>& lastFitness);
    void post(Event event);
    void flush();
    void threadDone();
    void setState(State state);

    std::unique_ptr<LoadedExperiment> m_experiment;
    std::shared_ptr<TrialEvaluator> m_evaluator;
    std::unique_ptr<Evolution> m_evolution;
    std::atomic<bool> m_stopRequested{false};
    QThread* m_thread = nullptr;
    State m_state = State::Idle;
    QString m_runDirectory;
    std::expected<Evolution::Outcome, QString> m_result = Evolution::Outcome::Finished; ///< written by the run thread before it ends

    // Fitness of the generation being evaluated, per individual (run thread and workers).
    std::mutex m_fitnessMutex;
    std::vector<double> m_fitness;

    // Events from the engine's threads, in order, waiting for the GUI thread.
    std::mutex m_queueMutex;
    std::vector<Event> m_queue;
    bool m_flushPosted = false;
    QTimer m_flushTimer;
};

} // namespace bebal
