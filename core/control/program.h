#pragma once

#include "core/control/registry.h"

#include <QList>
#include <QString>
#include <QStringList>
#include <memory>
#include <vector>

namespace bebal {

/// A value in a compiled program: a literal (numbers and constants) or a live variable.
struct Operand {
    double literal = 0; ///< the value when `variable` is -1
    int variable = -1; ///< index into the trial's variable values, -1 = literal
    /// The operand's value, `variables` being the trial's variable values.
    [[nodiscard]] double value(const double* variables) const { return variable < 0 ? literal : variables[variable]; }
};

/// A compiled condition: a sensor's evaluator with its constraint values.
struct CompiledCondition {
    const SensorInfo* sensor = nullptr; ///< owned by the registry
    bool negate = false; ///< true: the condition holds when the sensor's answer is false
    std::vector<Operand> args; ///< the constraint values, in the sensor form's order
};

/// A compiled call of a behaviour's `<Calls>`.
struct CompiledCall {
    /// A built-in action, another behaviour of the program, or a C++ custom behaviour.
    enum class Kind { Builtin, Procedure, Custom };
    Kind kind = Kind::Builtin; ///< what is called
    BuiltinAction action = BuiltinAction::Stop; ///< Kind::Builtin
    int target = -1;                            ///< behaviour index for Procedure / Custom
    std::vector<Operand> args; ///< the call's arguments
};

/// How a program chooses among the candidates whose conditions hold (`<Behaviours arbiter>`).
enum class Arbiter {
    Priority, ///< vertical: the first in priority order fires (the thesis's)
    Blend,    ///< horizontal: every one contributes its move, weighted and normalised
};

/// A behaviour of the program, compiled.
struct CompiledBehaviour {
    QString name; ///< its name in the XML
    bool candidate = false;               ///< has conditions
    const BehaviourInfo* custom = nullptr;///< set for type="custom"
    std::vector<Operand> arguments;       ///< the behaviour's own `<Argument>`s (custom behaviours)
    std::vector<CompiledCondition> conditions; ///< its conditions (all must hold for it to fire)
    std::vector<CompiledCall> calls; ///< its calls, in order
    Operand weight{1, -1}; ///< its weight in a blend (`weight` attribute, default 1)
};

/// Per-robot settings from `<Robot>`.
struct RobotSpec {
    QString name; ///< the `<Robot>`'s name (matched to a world robot)
    QString host; ///< the `<Robot>`'s host attribute, as written
    int port = 0; ///< the `<Robot>`'s port (matched to a .cfg's position2d port)
    bool logMovement = false; ///< log this robot's movement (`<Robot log_movement="true">`)
    double timeout = 0;   ///< seconds of simulated time, 0 = none
    qint64 maxCycles = 0; ///< 0 = none
};

/// A behaviours file resolved against a registry and variables: immutable, shared by every
/// robot's controller and every thread. Variables are referenced by index; their values live
/// in the trial (so the GA and the studio can change them without recompiling).
class Program {
public:
    std::vector<CompiledBehaviour> behaviours; ///< document order
    std::vector<int> candidates;               ///< indices of candidates, priority order
    Arbiter arbiter = Arbiter::Priority;       ///< how candidates are arbitrated
    QList<RobotSpec> robots; ///< the `<Robot>` settings, document order
    QStringList variableNames;                 ///< index = Operand::variable
    std::vector<double> variableValues;        ///< values from the .var file
    QStringList zoneNames;                     ///< index = zone number passed to RobotIO::inZone
    /// Keeps alive the registry that the sensor and behaviour pointers above point into.
    std::shared_ptr<const Registry> registry;

    /// Index of a variable, -1 if absent.
    [[nodiscard]] int variableIndex(const QString& name) const { return static_cast<int>(variableNames.indexOf(name)); }
    /// Index of a behaviour, -1 if absent.
    [[nodiscard]] int behaviourIndex(const QString& name) const;
};

} // namespace bebal
