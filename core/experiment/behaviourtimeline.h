#pragma once

#include <QStringList>
#include <QtGlobal>
#include <memory>
#include <vector>

namespace bebal {

class Program;
class Trial;

/// A stretch of control cycles in which one behaviour had control of a robot.
struct BehaviourRun {
    /// First cycle of the stretch, 0-based: cycle k runs from k × interval to (k + 1) × interval
    /// seconds of simulated time (the state after it is the one at steps() == k + 1).
    qint64 cycle = 0;
    /// Index into BehaviourTimeline::behaviourNames(), -1 = no behaviour had control.
    int behaviour = -1;
    /// Chosen by arbitration in every cycle of the stretch (its conditions held, those of every
    /// candidate above it did not; with behaviour -1: no candidate's held); false = it kept
    /// control from the cycle it fired in (a wait or running custom code), or the robot finished
    /// or has no controller.
    bool arbitrated = false;
    friend bool operator==(const BehaviourRun&, const BehaviourRun&) = default;
};

/// Which behaviour had control of each robot in every control cycle of a trial, run-length
/// encoded (one BehaviourRun per change), like a logic analyser's trace. Rows are the scene's
/// robots; an uncontrolled robot's row is one run of -1. Behaviours are identified by name
/// (behaviourNames() only grows), so a live program swap keeps the earlier stretches readable.
/// The studio's session records it on the simulation thread (record() after each step; no
/// allocation unless a new stretch outgrows its row's capacity); the view keeps a copy that
/// it updates from the session's deltas (truncate(), append()).
class BehaviourTimeline {
public:
    /// Rows reserved per robot when a record starts, stretches.
    static constexpr size_t kReservePerRobot = 256;

    /// Starts an empty record with `robots` rows (scene order).
    void reset(int robots);
    /// Records the cycle that `trial` just ran (its steps() - 1) for every robot; cycles the
    /// record already has (a re-simulation of a recorded stretch) and gaps are ignored.
    void record(const Trial& trial);
    /// Forgets every cycle from `cycles` on (a change made at that moment replaces the future).
    void truncate(qint64 cycles);
    /// Adds a stretch to row `robot` (the receiving side of a delta); `run.cycle` must not be
    /// before the row's last stretch. Does not change cycles().
    void append(int robot, const BehaviourRun& run);
    /// Sets the number of cycles recorded (the receiving side of a delta).
    void setCycles(qint64 cycles) { m_cycles = cycles; }
    /// Sets the name table (the receiving side of a delta).
    void setBehaviourNames(const QStringList& names) { m_names = names; }

    /// Cycles recorded: 0 … cycles() - 1.
    [[nodiscard]] qint64 cycles() const { return m_cycles; }
    [[nodiscard]] int robots() const { return static_cast<int>(m_runs.size()); }
    /// The stretches of a robot, oldest first (the last one lasts until cycles()).
    [[nodiscard]] const std::vector<BehaviourRun>& runs(int robot) const { return m_runs[static_cast<size_t>(robot)]; }
    /// Names of the behaviours BehaviourRun::behaviour refers to.
    [[nodiscard]] const QStringList& behaviourNames() const { return m_names; }
    /// The index of the stretch covering `cycle` in runs(robot), -1 if none (out of range).
    [[nodiscard]] int runIndexAt(int robot, qint64 cycle) const;
    /// The behaviour (name index) in control of `robot` in `cycle`, -1 = none or out of range.
    [[nodiscard]] int behaviourAt(int robot, qint64 cycle) const;
    /// Last cycle (exclusive) of stretch `index` of `robot`.
    [[nodiscard]] qint64 runEnd(int robot, int index) const;

private:
    /// Name index of `trial`'s behaviour `index` of its program (adds the name if new).
    int nameId(const Trial& trial, int index);

    std::vector<std::vector<BehaviourRun>> m_runs;
    QStringList m_names;
    std::vector<int> m_idOfBehaviour;  ///< program behaviour index → name index (cache)
    std::shared_ptr<const Program> m_program; ///< the program m_idOfBehaviour was built for
    std::vector<char> m_controlled;    ///< per robot, scratch of record()
    qint64 m_cycles = 0;
};

} // namespace bebal
