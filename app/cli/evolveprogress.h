#pragma once

// What `bebal evolve` shows while a run goes on: a progress bar redrawn per individual on a
// terminal, one line per generation otherwise, failed trials and movement-log problems as they
// happen; and what it says when the run ends.

#include "core/evolve/evolution.h"

#include <QElapsedTimer>
#include <QString>
#include <atomic>
#include <mutex>

namespace bebal {
class MovementRecorder;
}

namespace bebal::cli {

/// "850 ms", "12.3 s", "4 min 5 s".
[[nodiscard]] QString duration(double seconds);

/// How the progress is shown.
struct ProgressStyle {
    bool terminal = false; ///< redraw a bar per individual (else a line per generation)
    bool quiet = false;    ///< only the final summary
};

/// Installs the evolution's callbacks for the console: the progress, the movement logs of each
/// generation (`movement`, with `movementThreads`), and a stop request as soon as `interrupted`
/// is set (Ctrl-C: the run stops after its last completed generation). Lives as long as the run.
class EvolveProgress {
public:
    EvolveProgress(Evolution& evolution, const ExperimentFile& settings, const MovementRecorder& movement, int movementThreads,
                   ProgressStyle style, const std::atomic<bool>& interrupted);
    EvolveProgress(const EvolveProgress&) = delete;
    EvolveProgress& operator=(const EvolveProgress&) = delete;

    /// Ends the progress bar's line (call once the run returned).
    void finish() const;
    /// Seconds since the progress was installed.
    [[nodiscard]] double elapsed() const { return m_clock.nsecsElapsed() / 1e9; }

private:
    void draw() const; // the bar; `m_printing` held

    Evolution& m_evolution;
    const ExperimentFile& m_settings;
    ProgressStyle m_style;
    QElapsedTimer m_clock;
    std::mutex m_printing;
    std::atomic<int> m_done{0};
    int m_firstGeneration = 1;   ///< the first generation this session evaluates
    int m_currentGeneration = 1; ///< the one being evaluated
    double m_min = 0, m_avg = 0, m_max = 0; ///< of the last completed generation
};

/// What `bebal evolve` prints when the run returned `outcome` after `wall` seconds, and its exit code.
[[nodiscard]] int reportEvolution(const Evolution& evolution, const std::expected<Evolution::Outcome, QString>& outcome,
                                  const ExperimentFile& settings, double wall);

} // namespace bebal::cli
