#pragma once

#include "core/control/custombehaviour.h"
#include "core/control/program.h"
#include "core/control/random.h"

#include <QString>
#include <memory>
#include <vector>

namespace bebal {

class RobotIO;

/// The controller of one robot: arbitrates its program's candidates each cycle, vertically
/// (Arbiter::Priority, SPEC §2) or horizontally (Arbiter::Blend, docs/behaviours.md "Arbiters").
/// One instance per robot, each with its own state (wait timers, running custom behaviours,
/// RNG). Not thread-safe; a trial steps its controllers on one thread. No allocation in cycle()
/// after construction.
class PriorityController {
public:
    /// What one behaviour contributed to the last blended cycle (Arbiter::Blend).
    struct Contribution {
        int behaviour = -1; ///< behaviour index
        double weight = 0;  ///< its weight this cycle (negative and NaN weights count as 0)
        bool moved = false; ///< it issued a move (so it counts in the weighted sum)
        double speed = 0;   ///< its move: m/s
        double turn = 0;    ///< its move: deg/s
    };
    /// The motion command a blended cycle sent (Arbiter::Blend).
    struct BlendedCommand {
        bool sent = false; ///< false: no active behaviour moved (or the weights summed to 0): the last command persists
        double speed = 0;  ///< m/s
        double turn = 0;   ///< deg/s
        int exclusive = -1; ///< behaviour whose stop / wait / running custom code took over the cycle, -1 if none
    };

    /// `robotIndex` selects the Program's RobotSpec (timeout, max_cycles). `seed` feeds random_wait.
    PriorityController(std::shared_ptr<const Program> program, int robotIndex, std::uint64_t seed);
    ~PriorityController();
    /// Moves the controller (its program, state and behaviours).
    PriorityController(PriorityController&&) noexcept;
    /// Moves the controller (its program, state and behaviours).
    PriorityController& operator=(PriorityController&&) noexcept;

    /// One control cycle: arbitrates (or continues a wait / running custom behaviour) and
    /// commands the robot. `variables` are the live values (Program::variableNames order).
    /// `dt` is the simulated step in seconds. Exceptions from custom behaviours propagate.
    void cycle(RobotIO& io, const double* variables, double dt);

    /// Behaviour that had control in the last cycle (fired, waiting, or running), -1 if none.
    [[nodiscard]] int activeBehaviour() const { return m_active; }
    /// True if the last cycle arbitrated: the candidates' conditions were checked in priority
    /// order up to activeBehaviour(), whose conditions held (none held if it is -1); false if a
    /// behaviour kept control from an earlier cycle (a wait, running custom code) or the robot
    /// has finished. The studio's timeline and breakpoints read it.
    [[nodiscard]] bool arbitrated() const { return m_arbitrated; }
    /// Name of activeBehaviour(), or an empty string.
    [[nodiscard]] QString activeBehaviourName() const;
    /// How many cycles each behaviour had control (index = behaviour index).
    [[nodiscard]] const std::vector<qint64>& activeCounts() const { return m_counts; }
    /// Cycles run so far.
    [[nodiscard]] qint64 cycles() const { return m_cycles; }
    /// True once the robot's timeout or max_cycles is reached: it stands still from then on.
    [[nodiscard]] bool finished() const { return m_finished; }
    /// Under Arbiter::Blend: every behaviour whose conditions held in the last arbitrated
    /// cycle, priority order (empty under priority, and in cycles that did not arbitrate).
    [[nodiscard]] const std::vector<Contribution>& contributions() const { return m_contributions; }
    /// Under Arbiter::Blend: the command the last arbitrated cycle sent.
    [[nodiscard]] const BlendedCommand& blendedCommand() const { return m_blended; }
    /// The last cycle in words, for labels and logs: under priority the active behaviour's
    /// name; under blend every active behaviour with its weight and the command sent, e.g.
    /// "avoid_left ×3 + wander ×1 → 0.2 m/s, -30 deg/s", or "halt (exclusive)". Empty if none.
    [[nodiscard]] QString cycleSummary() const;
    /// The program it runs.
    [[nodiscard]] const Program& program() const { return *m_program; }

private:
    struct Frame {
        int behaviour = -1; ///< whose calls are executing
        int nextCall = 0;   ///< index of the next call to run
    };
    enum class Outcome { Completed, Suspended };

    Outcome runFrames(RobotIO& io, const double* variables, double dt);
    Outcome startCustom(int behaviour, const std::vector<Operand>& args, RobotIO& io, const double* variables, double dt);
    bool conditionsHold(int behaviour, RobotIO& io, const double* variables) const;
    Outcome fire(int behaviour, RobotIO& io, const double* variables, double dt);
    void blend(RobotIO& io, const double* variables, double dt);
    void loadArgs(const std::vector<Operand>& args, const double* variables);

    std::shared_ptr<const Program> m_program;
    int m_robot = 0;
    Random m_random;
    std::vector<Frame> m_stack;          ///< reserved to the number of behaviours
    std::vector<double> m_argBuffer;     ///< reserved: resolved arguments of one call
    std::vector<std::unique_ptr<CustomBehaviour>> m_custom; ///< per behaviour, null if not custom
    std::vector<qint64> m_counts;
    double m_waitUntil = -1;             ///< sim time when a wait ends, < 0 = not waiting
    int m_runningCustom = -1;            ///< behaviour whose custom code returned Running
    std::vector<double> m_runningArgs;   ///< its arguments
    int m_holder = -1;                   ///< behaviour holding control while suspended
    int m_active = -1;
    bool m_arbitrated = false;
    bool m_stopped = false;              ///< a `stop` ran in the behaviour being fired (blend: exclusive)
    std::vector<Contribution> m_contributions; ///< reserved to the number of candidates
    BlendedCommand m_blended;
    qint64 m_cycles = 0;
    bool m_finished = false;
};

} // namespace bebal
