#pragma once

#include "core/experiment/fitnessexpression.h"
#include "core/formats/diagnostic.h"

#include <QList>
#include <QMetaType>
#include <QString>
#include <expected>
#include <memory>
#include <optional>
#include <vector>

namespace bebal {

class Program;
class Trial;

/// Where the studio's simulation pauses by itself. Breakpoints are edge-triggered: each stops
/// the trial in the first cycle in which it becomes true, not again while it stays true.
struct Breakpoint {
    enum class Kind {
        /// `behaviour` takes control of `robot` (any robot if -1): it has control in this
        /// cycle and did not in the previous one.
        BehaviourFires,
        /// The arbiter finds the conditions of `behaviour` true for `robot` (any if -1) after
        /// it last found them false (or never checked them). The arbiter checks a candidate's
        /// conditions only in cycles where no candidate above it fired and no behaviour kept
        /// control; conditions are never evaluated on the side, which would change the run
        /// (sensor noise is drawn as sensors are read).
        ConditionsHold,
        /// `expression` (FITNESS syntax over the trial's metrics and the variables, e.g.
        /// `NR_OF_BLOCKS_DROPPED >= 3`, `COLLISIONS > 0`) becomes non-zero.
        Expression,
    };
    Kind kind = Kind::BehaviourFires;
    QString behaviour;  ///< BehaviourFires, ConditionsHold
    int robot = -1;     ///< scene robot index, -1 = any robot
    QString expression; ///< Expression
    bool enabled = true;
    friend bool operator==(const Breakpoint&, const Breakpoint&) = default;
};

/// A breakpoint that stopped the trial.
struct BreakpointHit {
    int index = -1;   ///< in the list given to BreakpointChecker::set()
    int robot = -1;   ///< the robot it concerns (scene index): the one whose behaviour or
                      ///< conditions it watches, for an expression the robot that collided,
                      ///< picked up or dropped a block in that cycle; -1 = none in particular
    qint64 steps = 0; ///< Trial steps when it stopped (the cycle that made it true is steps - 1)
    double time = 0;  ///< simulated seconds
};

/// Checks a list of breakpoints after every cycle of a trial (the session's thread).
class BreakpointChecker {
public:
    /// Compiles a breakpoint expression over FitnessExpression::metricNames() and a program's
    /// `variables` (Program::variableNames); an error's column is 1-based within `text` (line 1).
    [[nodiscard]] static std::expected<FitnessExpression, Diagnostic> compileExpression(const QString& text, const QStringList& variables);

    /// Replaces the list. Breakpoints that are disabled, whose expression does not compile or
    /// whose behaviour the program does not have are kept (their indices stay) but never hit.
    /// Edges are counted from `trial`'s current state (arm()), if given.
    void set(const QList<Breakpoint>& breakpoints, const Trial* trial);
    /// Takes `trial`'s current state as the previous cycle's (after a seek, reset or program swap).
    void arm(const Trial& trial);
    /// After a step: the first breakpoint that became true in the cycle just run, if any.
    [[nodiscard]] std::optional<BreakpointHit> check(const Trial& trial);
    [[nodiscard]] bool empty() const { return m_active == 0; }
    [[nodiscard]] const QList<Breakpoint>& breakpoints() const { return m_specs; }

private:
    struct Compiled {
        std::optional<FitnessExpression> expression;
        bool was = false;              ///< Expression: held in the previous cycle
        std::vector<signed char> state; ///< per controller: held in the previous cycle
    };
    /// Evaluates breakpoint `i` now; with `update`, remembers the state and returns whether it became true.
    [[nodiscard]] bool evaluate(const Trial& trial, size_t i, bool update, int* robot);

    QList<Breakpoint> m_specs;
    std::vector<Compiled> m_compiled;
    std::shared_ptr<const Program> m_program; ///< the expressions were compiled for its variables
    int m_active = 0;
    std::vector<double> m_values;
    std::vector<int> m_collisions; ///< per scene robot, after the previous cycle
    std::vector<int> m_held;
};

} // namespace bebal

Q_DECLARE_METATYPE(bebal::Breakpoint)
Q_DECLARE_METATYPE(bebal::BreakpointHit)
