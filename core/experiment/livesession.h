#pragma once

#include "core/experiment/behaviourtimeline.h"
#include "core/experiment/breakpoints.h"
#include "core/experiment/fitnessexpression.h"
#include "core/experiment/livetrace.h"
#include "core/experiment/trial.h"
#include "core/experiment/trialmovementlog.h"
#include "core/sim/snapshot.h"

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QStringList>
#include <memory>
#include <optional>
#include <vector>

class QTimer;

namespace bebal {

/// What a live session runs: a validated setup, the variable values to start from, a seed.
struct LiveRun {
    std::shared_ptr<const TrialSetup> setup; ///< shared read-only (LoadedRun::setup)
    std::vector<double> variables;           ///< Program::variableNames order; missing values come from the program
    quint64 seed = 1;
    double intervalReal = 0;                 ///< wall seconds per step at speed 1 (SIM_INTERVAL_REAL), 0 = the world's
    /// Where robots with log_movement="true" write their movement CSV; empty = the folder of
    /// the world file.
    QString movementFolder = {};
    /// The file name of a robot's movement CSV; empty = "<robot>_movement.csv" (as `bebal run`).
    TrialMovementLog::FileName movementFileName = {};
    /// The experiment's FITNESS, compiled over FitnessExpression::metricNames() and the
    /// program's variables (as TrialEvaluator compiles it); null = no fitness to show. The
    /// session evaluates its own clone.
    std::shared_ptr<const FitnessExpression> fitness = {};
};

/// A trial stepped on its own thread for the studio (ARCHITECTURE.md "Studio"). Create it
/// without a parent, move it to a QThread, and talk to it only through queued connections or
/// QMetaObject::invokeMethod; every slot runs on the session's thread and returns quickly, so
/// the caller never waits. It paces the trial (interval_real × a speed multiple, or as fast as
/// possible) in short slices from a timer, so queued calls are served between slices, and
/// emits a Snapshot at most ~60 times per second whatever the speed, plus one after every
/// user action (step, reset, move, select …). Runtime faults (a custom behaviour that throws)
/// are caught here, reported through message() and pause the session.
///
/// With every snapshot goes a LiveTrace (traceReady(), emitted just before it): the metrics,
/// the fitness FITNESS gives now, and what changed in the behaviour timeline the session
/// records (which behaviour had control of each robot in every cycle, run-length encoded).
/// seek() shows any moment of the trial again by re-simulating it from the start: the session
/// keeps a journal of the edits made while the trial ran (variables, live behaviour edits,
/// bodies moved by hand) and replays them at the cycles they were made, so the same trial is
/// re-run exactly (same seed, same inputs → same state). An edit made after seeking back
/// replaces the recorded future from that cycle on. Breakpoints (setBreakpoints()) are checked
/// after every cycle while playing or stepping; the first that becomes true pauses the trial at
/// that cycle and is reported by breakpointHit().
///
/// Robots whose `<Robot>` says log_movement="true" get a movement CSV (TrialMovementLog, the
/// columns of `bebal run`) of every cycle the trial runs, in LiveRun::movementFolder. It is
/// written when the trial ends, is reset or replaced, or the session unloads or is destroyed
/// (a reset rewrites it from time 0), and message() names the files written.
class LiveSession : public QObject {
    Q_OBJECT
public:
    /// Frames per second the session sends at most while playing.
    static constexpr double kMaxFramesPerSecond = 60.0;
    /// Longest slice of stepping between two visits of the event loop, milliseconds.
    static constexpr int kSliceMs = 8;
    /// Trail points closer than this to the previous one are dropped, metres.
    static constexpr double kTrailSpacing = 0.03;
    /// Scheduling niceness the session gives its own thread on first load() (Linux), so the
    /// GUI thread wins when the two share a core.
    static constexpr int kNiceness = 5;
    /// Once a view acknowledges frames (framePainted()), a new frame waits while the previous
    /// one is unpainted, but at most this long (a hidden view paints nothing), milliseconds.
    static constexpr int kMaxUnpaintedMs = 250;

    explicit LiveSession(QObject* parent = nullptr);
    ~LiveSession() override;

    /// True while playing (session thread; for tests that own the thread).
    [[nodiscard]] bool isRunning() const { return m_running; }
    /// The trial being run, or nullptr before load() (session thread only).
    [[nodiscard]] const Trial* trial() const { return m_trial.get(); }

public Q_SLOTS:
    /// Replaces whatever ran before with a fresh trial of `run`, paused at time 0.
    void load(const bebal::LiveRun& run);
    /// Drops the trial (the view then shows nothing new).
    void unload();
    /// Starts stepping at the current speed. A trial that is over starts again from the beginning.
    void play();
    /// Plays until the simulated time reaches `seconds`, then pauses (used by --screenshot).
    void playUntil(double seconds);
    void pause();
    /// Toggles between play() and pause().
    void togglePlay();
    /// Pauses and advances exactly one control cycle (one step of TrialSetup::interval).
    void stepOnce();
    /// Starts the trial again at time 0 from the start poses (including bodies moved by hand),
    /// keeping the live variable values; keeps playing if it was.
    void reset();
    /// Pacing: `multiple` × real time (interval_real per step), or 0 for as fast as possible.
    /// Negative and non-finite values mean 1.
    void setSpeed(double multiple);
    /// Changes a variable of the running trial; the next control cycle uses it, and reset()
    /// keeps it. Unknown names and non-finite values are reported through message().
    void setVariable(const QString& name, double value);
    /// Moves a robot or a free block while paused (ignored, with a message, while playing):
    /// `x`, `y` in metres, `heading` in radians. The pose also becomes the body's start pose
    /// for reset(), and bodyMoved() tells the studio (to save it into the .world).
    void moveBody(bebal::BodyKind kind, int index, double x, double y, double heading);
    /// Snapshots carry the full readings of this robot (scene index), -1 = none.
    void selectRobot(int index);
    /// Snapshots carry every robot's sonar and laser ray end points.
    void setRaysEnabled(bool on);
    /// Live behaviour edits: the running trial switches to `compiled`'s program (its program,
    /// controller mapping and zone map; see Trial::setProgram) at the current step, keeping the
    /// world, the time, the pacing and whether it plays; live variable values carry over by
    /// name, and reset() runs the new program from then on. `compiled` must come from the
    /// loaded world (compileSetup() against LoadedRun::binding); a mapping to robots the world
    /// does not have is refused with a message. Pass it with a queued call
    /// (QMetaObject::invokeMethod): shared_ptr is not a registered metatype.
    void setProgram(std::shared_ptr<const bebal::TrialSetup> compiled);
    /// Pauses and shows the trial as it was after `steps` control cycles (0 = the start): by
    /// re-simulating it from the start with the journal of edits if `steps` is before the
    /// current cycle, else by simulating on (a trial that ends earlier stops at its end). The
    /// behaviour timeline is kept; breakpoints are not checked on the way.
    void seek(qint64 steps);
    /// Replaces the breakpoints (see Breakpoint); edges count from the current cycle.
    void setBreakpoints(const QList<bebal::Breakpoint>& breakpoints);
    /// A view painted the snapshot with this sequence number (connect WorldView::framePainted).
    /// From the first call on, while playing, the session sends a new frame only once the view
    /// has painted the last one (or kMaxUnpaintedMs passed), so a view slower than the frame
    /// rate never has a queue of stale snapshots to work through and the stepping is not slowed
    /// by copying frames nobody will see.
    void framePainted(quint64 sequence);

Q_SIGNALS:
    /// A frame for the view; at most kMaxFramesPerSecond while playing.
    void snapshotReady(const bebal::Snapshot& snapshot);
    /// Playing started (true) or stopped (false).
    void runningChanged(bool running);
    /// The trial reached its time limit at `time` seconds.
    void trialOver(double time);
    /// A body was placed by hand at (x, y) metres, heading radians; `name` is its model name.
    void bodyMoved(bebal::BodyKind kind, int index, const QString& name, double x, double y, double heading);
    /// Something for the log console (QtInfoMsg, QtWarningMsg, QtCriticalMsg).
    void message(QtMsgType level, const QString& text);
    /// setProgram() took effect at `time` seconds of simulated time.
    void programChanged(double time);
    /// The metrics, fitness and timeline delta that go with the next snapshotReady().
    void traceReady(const bebal::LiveTrace& trace);
    /// A breakpoint became true in the cycle just run: the session paused there.
    void breakpointHit(const bebal::BreakpointHit& hit);

private:
    void tick();
    void schedule();
    /// Steps once, records trails; false if the trial is over or failed (the session then pauses).
    bool advance();
    void setRunning(bool running);
    void restartPacing();
    void emitSnapshot();
    void recordTrails(bool force);
    void rebuildTrial();
    /// Writes the movement logs of the trial so far (and says where), then forgets them.
    void finishMovementLog();
    [[nodiscard]] double secondsPerStep() const;
    /// An edit of the running trial, replayed at the same cycle when seek() re-simulates.
    struct Edit {
        enum class Kind { Variable, Program, Move };
        Kind kind = Kind::Variable;
        qint64 steps = 0;                          ///< Trial steps when it was made
        int index = -1;                            ///< variable or body index
        double value = 0;                          ///< Variable
        std::shared_ptr<const TrialSetup> program; ///< Program
        BodyKind body = BodyKind::Robot;           ///< Move
        Vec2 position;
        double heading = 0;
    };
    /// A live edit at the current cycle: replaces the journal's and the timeline's future.
    void journal(Edit edit);
    /// Applies the journal's edits made at the current cycle that are not applied yet.
    void applyDueEdits();
    void applyEdit(const Edit& edit);
    /// Steps on the current trial, recording the timeline; false once over.
    bool stepRecorded();
    /// Restarts the trails at the robots' current positions.
    void restartTrails();
    void updateControllerMap();
    void fillTrace(LiveTrace& trace);

    std::shared_ptr<const TrialSetup> m_setup;
    std::unique_ptr<Trial> m_trial;
    std::vector<double> m_variables;
    std::vector<Vec2> m_robotStarts;     ///< start poses for reset (moved bodies included)
    std::vector<double> m_robotStartHeadings;
    std::vector<Vec2> m_objectStarts;
    std::vector<double> m_objectStartHeadings;
    bool m_startsEdited = false;
    std::vector<int> m_controllerOfRobot; ///< scene robot → controller index, -1 = uncontrolled
    bool m_niced = false;
    quint64 m_seed = 1;
    double m_intervalReal = 0.1;
    double m_speed = 1;
    bool m_running = false;
    double m_stopAt = -1;                 ///< playUntil target, < 0 = none
    int m_selected = -1;
    bool m_rays = false;
    quint64 m_loadId = 0;
    quint64 m_epoch = 0;
    quint64 m_sequence = 0;

    QTimer* m_timer = nullptr;
    QElapsedTimer m_clock;
    qint64 m_paceStartNs = 0;             ///< wall time the pacing counts from
    qint64 m_paceSteps = 0;               ///< steps done since m_paceStartNs
    qint64 m_lastEmitNs = -1;
    bool m_paintAcks = false;             ///< a view acknowledges painted frames
    quint64 m_paintedSequence = 0;        ///< the newest frame a view painted
    qint64 m_rateStartNs = 0;             ///< measuring window for the real-time factor
    double m_rateStartTime = 0;
    qint64 m_rateStartSteps = 0;
    double m_realTimeFactor = 0;
    double m_stepsPerSecond = 0;

    QString m_movementFolder;
    TrialMovementLog::FileName m_movementFileName;
    std::unique_ptr<TrialMovementLog> m_movement; ///< of m_trial

    std::shared_ptr<const TrialSetup> m_runSetup; ///< what the current trial started from (seek re-runs it)
    std::vector<double> m_runVariables;
    std::vector<Edit> m_journal;
    size_t m_journalApplied = 0;          ///< edits of m_journal applied to m_trial
    BehaviourTimeline m_timeline;
    std::vector<size_t> m_sentRuns;       ///< per robot: stretches already sent in a trace
    bool m_timelineRestart = true;
    qint64 m_timelineTruncate = -1;
    std::shared_ptr<const FitnessExpression> m_fitnessPrototype;
    std::optional<FitnessExpression> m_fitness;
    std::vector<double> m_values;
    BreakpointChecker m_breakpoints;

    std::vector<std::vector<Vec2>> m_trails; ///< per robot: points since the last snapshot
    std::vector<Vec2> m_trailLast;           ///< per robot: last recorded point
    std::vector<char> m_trailBreak;
};

} // namespace bebal

Q_DECLARE_METATYPE(bebal::LiveRun)
