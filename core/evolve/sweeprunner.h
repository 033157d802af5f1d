#pragma once

#include "core/evolve/evolution.h"
#include "core/evolve/trialevaluator.h"
#include "core/experiment/sweep.h"

#include <QString>
#include <expected>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace bebal {

class Registry;

/// Where one run of a sweep stands, read from its run folder.
struct SweepRunStatus {
    enum class State { Pending, Partial, Done };
    State state = State::Pending;
    int generations = 0; ///< completed generations (the checkpoint's)
};

/// The bookkeeping and execution of a sweep's runs in its folder (docs/experiments.md,
/// "Sweeps"): `sweep.json` (the plan), `NNNN/run_0001/` per run (a normal run folder, as
/// bebal evolve writes it), `sweep.csv` (one row per run).
///
/// runOne() is the unit of work: it starts run N, or resumes it from its checkpoint, and blocks
/// until it is done or stopped; it may be called from several threads at once for different
/// runs. runLocally() hands runs out to threads of this machine; another scheduler (MPI ranks
/// that each call runOne()) can hand them out the same way. Results of a run depend only on its
/// setting and seed, never on which thread, job count or process ran it.
class SweepRunner {
public:
    /// Opens the sweep folder `folder` (made if missing) for `plan`: loads and checks every
    /// setting's experiment first (all errors, nothing started), then writes sweep.json, or,
    /// if the folder already has one, checks it holds the same plan (refused otherwise: a
    /// folder holds one sweep).
    [[nodiscard]] static std::expected<SweepRunner, Diagnostics> open(const SweepPlan& plan, const QString& folder,
                                                                    std::shared_ptr<const Registry> registry);
    /// The plan in `folder/sweep.json` (for --resume and bebal summarize).
    [[nodiscard]] static std::expected<SweepPlan, QString> readPlan(const QString& folder);
    /// "sweep.json".
    [[nodiscard]] static QString planFileName();

    SweepRunner(SweepRunner&&) noexcept;
    SweepRunner& operator=(SweepRunner&&) noexcept;
    ~SweepRunner();

    [[nodiscard]] const SweepPlan& plan() const;
    /// The sweep folder (absolute).
    [[nodiscard]] const QString& folder() const;
    /// The run folder of run `index` (1-based), absolute.
    [[nodiscard]] QString runFolder(int index) const;
    [[nodiscard]] SweepRunStatus status(int index) const;
    /// The experiment of a setting as loaded (its settings: GENERATIONS etc.).
    [[nodiscard]] const LoadedExperiment& experiment(int setting) const;

    /// Runs run `index` (1-based) with `threads` evaluation threads (0 = all cores): a run
    /// already done returns its outcome at once; one with a checkpoint resumes; one whose folder
    /// has no checkpoint (killed before its first generation was complete) starts again.
    /// Writes movement logs as bebal evolve does. `onGeneration` sees each generation written.
    [[nodiscard]] std::expected<Evolution::Outcome, QString> runOne(int index, int threads,
                                                                    const std::function<void(const GenerationStats&)>& onGeneration = {});
    /// Stops every runOne() under way after its generation in flight (their checkpoints hold the
    /// last completed one), and makes later runOne() calls return Stopped at once. Any thread.
    void requestStop();
    [[nodiscard]] bool stopRequested() const;

    /// Rewrites sweep.csv from the run folders: run,folder,experiment,<axis keys>,seed,status,
    /// generations,best_fitness,first10_min,first10_avg,first10_max,last10_min,last10_avg,last10_max
    /// (status done/partial/pending; numbers empty until a generation is complete). Thread-safe.
    [[nodiscard]] std::optional<QString> writeCsv() const;
    /// "sweep.csv".
    [[nodiscard]] static QString csvFileName();

private:
    struct State;
    explicit SweepRunner(std::unique_ptr<State> state);
    std::unique_ptr<State> m_state;
};

/// What happened to one run in runLocally().
struct SweepRunEvent {
    enum class Kind { Started, Finished, Stopped, Failed };
    Kind kind = Kind::Started;
    int run = 1;
    QString message; ///< Failed: the error; Finished: "target reached" or empty
};

/// Runs every run of the sweep that is not done, `jobs` at a time with `threads` evaluation
/// threads each, lowest number first. `onEvent` is called on the worker threads (serialise
/// output yourself). On a run's error the others finish their runs and no new one starts.
/// Returns the number of runs that failed (0: all done or stopped by requestStop()).
int runLocally(SweepRunner& runner, int jobs, int threads, const std::function<void(const SweepRunEvent&)>& onEvent);

} // namespace bebal
