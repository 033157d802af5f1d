#pragma once

#include "core/evolve/generationstats.h"

#include <QString>
#include <memory>
#include <optional>

namespace bebal {

class ExperimentFile;
class TrialEvaluator;

/// Writes the movement logs of an evolution run (the `.exp`'s LOG_MOVEMENT) for the robots
/// whose `<Robot>` says `log_movement="true"`, into `run_NNNN/movement/`:
/// - `best` (the default): `GGGG_<robot>.csv`, the best individual of generation GGGG;
/// - `all`: `GGGG_III_<robot>.csv`, every individual III (0-based, at least 3 digits);
/// - `none`: nothing.
/// Each file is the individual's first trial (trial 0), re-run with its logged seed after the
/// generation was logged (a run is deterministic, so it is the trial that was scored); the
/// columns are MovementLog's. `bebal replay` writes `GGGG_III_<robot>.csv` (trial 0) and
/// `GGGG_III_tT_<robot>.csv` (trial T > 0) into the same folder. Robot names are made safe for
/// file names (TrialMovementLog::safeName()).
class MovementRecorder {
public:
    enum class Mode { Best, All, None };

    /// `evaluator` runs the trials; `settings` gives LOG_MOVEMENT and SEED; `runDirectory` is
    /// the run folder.
    MovementRecorder(std::shared_ptr<const TrialEvaluator> evaluator, const ExperimentFile& settings, QString runDirectory);

    /// LOG_MOVEMENT's value ("" = best).
    [[nodiscard]] static Mode mode(const QString& logMovement);
    /// True if the run writes movement logs (a mode other than none, and a robot to log).
    [[nodiscard]] bool active() const;
    [[nodiscard]] Mode mode() const { return m_mode; }
    /// `runDirectory/movement`.
    [[nodiscard]] static QString folder(const QString& runDirectory);
    /// "0003_robot1.csv": the best individual of generation 3.
    [[nodiscard]] static QString bestFileName(int generation, const QString& robot);
    /// "0003_005_robot1.csv" (trial 0), "0003_005_t2_robot1.csv" (trial 2).
    [[nodiscard]] static QString individualFileName(int generation, int individual, int trial, const QString& robot);

    /// Writes the logs of generation `stats.generation` (whose genomes are `population`),
    /// running `threads` trials at a time (mode all). The first error, or nothing.
    /// Thread: any one thread at a time (the evolution's run thread, between generations).
    [[nodiscard]] std::optional<QString> record(const GenerationStats& stats, const Population& population, int threads) const;

private:
    std::shared_ptr<const TrialEvaluator> m_evaluator;
    std::uint64_t m_seed = 1;
    QString m_folder;
    Mode m_mode = Mode::Best;
    bool m_wanted = false;
};

} // namespace bebal
