#pragma once

#include "core/experiment/breakpoints.h"
#include "core/sim/scene.h"

#include <QList>
#include <QWidget>

class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;

namespace bebal {

/// The Breakpoints dock (issue 14 item 2): stop the trial when a behaviour takes control of a
/// robot (or of any robot), when the arbiter first finds a behaviour's conditions true, or when
/// an expression over the trial's metrics becomes true (`NR_OF_BLOCKS_DROPPED >= 3`,
/// `COLLISIONS > 0`; FITNESS syntax, checked as it is typed, errors with their column). Each
/// breakpoint can be ticked off or removed; the list goes to the session through
/// breakpointsChanged(). showHit() marks the one that stopped the trial.
class BreakpointPanel : public QWidget {
    Q_OBJECT
public:
    explicit BreakpointPanel(QWidget* parent = nullptr);

    /// What breakpoints refer to: the candidate behaviours (priority order), the variables
    /// expressions may read, the world's robots and which of them are controlled. Keeps the
    /// list (entries naming what is gone never stop and say so).
    void setContext(const QStringList& candidates, const QStringList& variables, const Scene& scene,
                    const std::vector<int>& robotOfController);
    /// The behaviours changed (a live edit): the candidates offered and checked.
    void setCandidates(const QStringList& candidates);
    /// No project: nothing to break on.
    void clearContext();

    [[nodiscard]] const QList<Breakpoint>& breakpoints() const { return m_breakpoints; }
    /// Adds a breakpoint; an expression that does not compile is refused (false) and the error
    /// is shown under the field (errorText()).
    bool addBreakpoint(const Breakpoint& breakpoint);
    void removeBreakpoint(int index);
    void setBreakpointEnabled(int index, bool enabled);
    /// The error under the expression field, empty if none.
    [[nodiscard]] QString errorText() const;
    /// The line under the list: what stopped the trial last.
    [[nodiscard]] QString hitText() const;
    /// How a breakpoint reads in the list.
    [[nodiscard]] QString describe(const Breakpoint& breakpoint) const;
    /// The expression error as shown: "column 5: unknown variable 'X' (did you mean 'Y'?)", empty if it compiles.
    [[nodiscard]] QString checkExpression(const QString& text) const;

public Q_SLOTS:
    /// A breakpoint stopped the trial: mark it and say where.
    void showHit(const bebal::BreakpointHit& hit);

Q_SIGNALS:
    /// The list changed: hand it to the session.
    void breakpointsChanged(const QList<bebal::Breakpoint>& breakpoints);

private:
    void rebuildList();
    void updateForm();
    void addFromForm();
    [[nodiscard]] QString robotName(int robot) const;

    bool m_hasContext = false;
    QStringList m_candidates;
    QStringList m_variables;
    QStringList m_robotNames;   ///< scene order
    QList<int> m_controlled;    ///< scene indices of the controlled robots
    QList<Breakpoint> m_breakpoints;
    QComboBox* m_kind = nullptr;
    QComboBox* m_behaviour = nullptr;
    QComboBox* m_robot = nullptr;
    QLineEdit* m_expression = nullptr;
    QPushButton* m_add = nullptr;
    QPushButton* m_remove = nullptr;
    QLabel* m_error = nullptr;
    QListWidget* m_list = nullptr;
    QLabel* m_hit = nullptr;
    bool m_rebuilding = false;
};

} // namespace bebal
