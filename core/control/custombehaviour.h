#pragma once

#include <QStringList>
#include <QStringView>
#include <memory>
#include <span>

namespace bebal {

class RobotIO;

/// Read access to the trial's variables (live values: the GA's genes, the studio's edits).
class VariableView {
public:
    VariableView() = default;
    /// `names`: the program's variable names (Program::variableNames), index = position in `values`.
    VariableView(std::span<const double> values, const QStringList* names) : m_values(values), m_names(names) {}
    /// Value of the variable `name`, or `fallback` if the program has no such variable.
    /// A linear search without allocation; cache indexOf() in start() for hot paths.
    [[nodiscard]] double value(QStringView name, double fallback = 0) const { return value(indexOf(name), fallback); }
    /// Index of a variable for value(int), -1 if absent.
    [[nodiscard]] int indexOf(QStringView name) const
    {
        if (!m_names)
            return -1;
        for (qsizetype i = 0; i < m_names->size(); ++i)
            if ((*m_names)[i] == name)
                return static_cast<int>(i);
        return -1;
    }
    /// Value by index; `fallback` for -1.
    [[nodiscard]] double value(int index, double fallback = 0) const
    { return index >= 0 && static_cast<size_t>(index) < m_values.size() ? m_values[static_cast<size_t>(index)] : fallback; }
    /// Every value, in Program::variableNames order.
    [[nodiscard]] std::span<const double> values() const { return m_values; }

private:
    std::span<const double> m_values;
    const QStringList* m_names = nullptr;
};

/// Everything a custom behaviour may use during one cycle.
struct CustomContext {
    /// The robot: its sensors and actuators.
    RobotIO& io;
    /// The trial's variables (live values).
    VariableView variables;
    double dt = 0.1; ///< seconds of simulated time per cycle
};

/// A behaviour written in C++ (SPEC §7, thesis §5.5). One instance per robot (created by the
/// factory given to Registry::registerCustomBehaviour), so it may keep state between cycles.
/// Called on the trial's thread. Exceptions thrown from run() stop the trial and are reported.
class CustomBehaviour {
public:
    /// What run() tells the controller.
    enum class Status {
        Done,    ///< finished: the controller goes on (next call, or arbitration next cycle)
        Running, ///< keep control: run() is called again next cycle, arbitration is suspended
    };
    virtual ~CustomBehaviour() = default;
    /// Called when the behaviour fires or is called, and again each cycle while it returns
    /// Running. `args` are the call's arguments (or the behaviour's own `<Argument>`s).
    virtual Status run(CustomContext& context, std::span<const double> args) = 0;
    /// Called when the behaviour starts (before the first run() of an activation).
    virtual void start() {}
};

} // namespace bebal
