#pragma once

#include "core/control/threadhandoff.h"
#include "core/experiment/behaviourtimeline.h"
#include "core/experiment/trial.h"

#include <QMetaType>
#include <QString>
#include <QStringList>
#include <span>
#include <utility>
#include <vector>

namespace bebal {

/// The values a FITNESS or ABORT expression reads, in FitnessExpression::compile() order
/// (FitnessExpression::metricNames(), then the program's variables): the metrics, then the live
/// variable values, exactly as TrialEvaluator fills them. `out` is resized to fit (no
/// allocation once it has the size).
void writeExpressionValues(const TrialMetrics& metrics, std::span<const double> variables, std::vector<double>& out);

/// What changed in a session's behaviour timeline since the previous trace: the receiver
/// applies it to its own copy (applyTo()) and then holds the same record as the session.
struct TimelineDelta {
    bool restart = false;   ///< a new record (load, reset): forget everything received first
    int robots = 0;         ///< rows of the new record, with `restart`
    qint64 truncateTo = -1; ///< ≥ 0: forget the cycles from here on first (an edit replaced the future)
    qint64 cycles = 0;      ///< cycles recorded once applied
    QStringList names;      ///< the whole name table (implicitly shared, cheap)
    struct Added {
        int robot = 0;
        BehaviourRun run;
    };
    std::vector<Added> added; ///< new stretches, oldest first per robot

    /// Brings `timeline` up to date.
    void applyTo(BehaviourTimeline& timeline) const;
};

/// The trial's metrics, fitness and timeline as the session sends them with every snapshot
/// (same loadId, epoch and sequence), for the studio's status line, inspector and timeline.
struct LiveTrace {
    /// ThreadSanitizer: a trace travels from the session's thread in queued signals (as Snapshot).
    [[no_unique_address]] CopyAcquire<LiveTrace> copyAcquire;
    quint64 loadId = 0;
    quint64 epoch = 0;
    quint64 sequence = 0;     ///< the snapshot this trace goes with
    qint64 steps = 0;
    double time = 0;          ///< simulated seconds
    double interval = 0.1;    ///< seconds per cycle
    bool running = false;     ///< the session is playing
    TrialMetrics metrics;     ///< Trial::metrics() now
    bool hasFitness = false;  ///< the experiment has a FITNESS expression
    /// What FITNESS gives for the metrics now (the evaluator's value if the trial ended here);
    /// may be inf or NaN, which the evaluator would count as a failed trial.
    double fitness = 0;
    QString fitnessExpression;
    std::vector<double> variables; ///< the live variable values (Program::variableNames order)
    int robot = -1;           ///< the selected robot (scene index), -1 = none
    /// The selected robot's candidate behaviours in priority order, with the cycles each had control.
    std::vector<std::pair<QString, qint64>> behaviourCycles;
    TimelineDelta timeline;
    [[no_unique_address]] CopyRelease<LiveTrace> copyRelease; ///< the last member (see copyAcquire)
};

} // namespace bebal

Q_DECLARE_METATYPE(bebal::LiveTrace)
