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
    double literal = 0;
    int variable = -1; ///< index into the trial's variable values, -1 = literal
    [[nodiscard]] double value(const double* variables) const { return variable < 0 ? literal : variables[variable]; }
};

struct CompiledCondition {
    const SensorInfo* sensor = nullptr; ///< owned by the registry
    bool negate = false;
    std::vector<Operand> args;
};

struct CompiledCall {
    enum class Kind { Builtin, Procedure, Custom };
    Kind kind = Kind::Builtin;
    BuiltinAction action = BuiltinAction::Stop; ///< Kind::Builtin
    int target = -1;                            ///< behaviour index for Procedure / Custom
    std::vector<Operand> args;
};

struct CompiledBehaviour {
    QString name;
    bool candidate = false;               ///< has conditions
    const BehaviourInfo* custom = nullptr;///< set for type="custom"
    std::vector<Operand> arguments;       ///< the behaviour's own <Argument>s (custom behaviours)
    std::vector<CompiledCondition> conditions;
    std::vector<CompiledCall> calls;
};

/// Per-robot settings from `<Robot>`.
struct RobotSpec {
    QString name;
    QString host;
    int port = 0;
    bool logMovement = false;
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
    QList<RobotSpec> robots;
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
