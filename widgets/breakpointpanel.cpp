#include "widgets/breakpointpanel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

namespace bebal {

namespace {

enum FormKind { kFires = 0, kConditions = 1, kExpression = 2 };

} // namespace

BreakpointPanel::BreakpointPanel(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    auto* form = new QHBoxLayout;
    m_kind = new QComboBox(this);
    m_kind->addItems({tr("Behaviour fires"), tr("Conditions hold"), tr("Expression holds")});
    m_kind->setToolTip(tr("Fires: the behaviour takes control of the robot. Conditions hold: the arbiter finds the behaviour's "
                          "conditions true after finding them false. Expression: FITNESS syntax over the trial's metrics "
                          "and the variables becomes true. Each stops the trial once, in the first cycle it becomes true."));
    m_behaviour = new QComboBox(this);
    m_behaviour->setToolTip(tr("The behaviour to watch"));
    m_robot = new QComboBox(this);
    m_robot->setToolTip(tr("The robot to watch, or any robot"));
    m_expression = new QLineEdit(this);
    m_expression->setPlaceholderText(tr("e.g. NR_OF_BLOCKS_DROPPED >= 3"));
    m_expression->setToolTip(tr("Metrics: MAXIMAL_RUNTIME, ACTUAL_RUNTIME, SIM_TIME, NR_OF_ROBOTS, NR_OF_BLOCKS_DROPPED, "
                                "BLOCKS_HELD, DISTANCE_TRAVELLED, COLLISIONS, GRIPPER_HOLDING, and the variables"));
    m_add = new QPushButton(tr("Add"), this);
    m_add->setToolTip(tr("Add the breakpoint"));
    form->addWidget(m_kind);
    form->addWidget(m_behaviour, 1);
    form->addWidget(m_robot);
    form->addWidget(m_expression, 2);
    form->addWidget(m_add);
    layout->addLayout(form);
    m_error = new QLabel(this);
    m_error->setWordWrap(true);
    m_error->setStyleSheet(QStringLiteral("color: #b00020"));
    m_error->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_error->hide();
    layout->addWidget(m_error);
    m_list = new QListWidget(this);
    m_list->setToolTip(tr("Untick a breakpoint to keep it without stopping at it"));
    layout->addWidget(m_list, 1);
    auto* bottom = new QHBoxLayout;
    m_hit = new QLabel(this);
    m_hit->setWordWrap(true);
    m_remove = new QPushButton(tr("Remove"), this);
    m_remove->setToolTip(tr("Remove the selected breakpoint"));
    bottom->addWidget(m_hit, 1);
    bottom->addWidget(m_remove);
    layout->addLayout(bottom);

    connect(m_kind, &QComboBox::currentIndexChanged, this, &BreakpointPanel::updateForm);
    connect(m_add, &QPushButton::clicked, this, &BreakpointPanel::addFromForm);
    connect(m_expression, &QLineEdit::returnPressed, this, &BreakpointPanel::addFromForm);
    connect(m_expression, &QLineEdit::textEdited, this, [this](const QString& text) {
        const QString error = text.trimmed().isEmpty() ? QString() : checkExpression(text);
        m_error->setText(error);
        m_error->setVisible(!error.isEmpty());
    });
    connect(m_remove, &QPushButton::clicked, this, [this] {
        if (m_list->currentRow() >= 0)
            removeBreakpoint(m_list->currentRow());
    });
    connect(m_list, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
        if (!m_rebuilding)
            setBreakpointEnabled(m_list->row(item), item->checkState() == Qt::Checked);
    });
    clearContext();
}

void BreakpointPanel::setContext(const QStringList& candidates, const QStringList& variables, const Scene& scene,
                                 const std::vector<int>& robotOfController)
{
    m_hasContext = true;
    m_variables = variables;
    m_robotNames.clear();
    for (const RobotSpecScene& r : scene.robots)
        m_robotNames << r.name;
    m_controlled.clear();
    for (int r : robotOfController)
        m_controlled << r;
    const int robot = m_robot->currentData().isValid() ? m_robot->currentData().toInt() : -1;
    m_robot->clear();
    m_robot->addItem(tr("any robot"), -1);
    for (int r : m_controlled)
        m_robot->addItem(m_robotNames.value(r), r);
    m_robot->setCurrentIndex(std::max(0, m_robot->findData(robot)));
    setEnabled(true);
    setCandidates(candidates);
}

void BreakpointPanel::setCandidates(const QStringList& candidates)
{
    m_candidates = candidates;
    const QString behaviour = m_behaviour->currentText();
    m_behaviour->clear();
    m_behaviour->addItems(candidates);
    m_behaviour->setCurrentIndex(std::max(0, m_behaviour->findText(behaviour)));
    updateForm();
    rebuildList();
}

void BreakpointPanel::clearContext()
{
    m_hasContext = false;
    m_candidates.clear();
    m_variables.clear();
    m_behaviour->clear();
    m_robot->clear();
    setEnabled(false);
    updateForm();
    rebuildList();
}

void BreakpointPanel::updateForm()
{
    const bool expression = m_kind->currentIndex() == kExpression;
    m_behaviour->setVisible(!expression);
    m_robot->setVisible(!expression);
    m_expression->setVisible(expression);
    m_error->setVisible(expression && !m_error->text().isEmpty());
    m_remove->setEnabled(!m_breakpoints.isEmpty());
}

QString BreakpointPanel::checkExpression(const QString& text) const
{
    if (!m_hasContext)
        return tr("open a project first");
    auto compiled = BreakpointChecker::compileExpression(text, m_variables);
    if (compiled)
        return {};
    return tr("column %1: %2").arg(compiled.error().column).arg(compiled.error().message);
}

void BreakpointPanel::addFromForm()
{
    Breakpoint b;
    switch (m_kind->currentIndex()) {
    case kExpression:
        b.kind = Breakpoint::Kind::Expression;
        b.expression = m_expression->text().trimmed();
        break;
    case kConditions:
        b.kind = Breakpoint::Kind::ConditionsHold;
        break;
    default:
        b.kind = Breakpoint::Kind::BehaviourFires;
        break;
    }
    if (b.kind != Breakpoint::Kind::Expression) {
        b.behaviour = m_behaviour->currentText();
        b.robot = m_robot->currentData().isValid() ? m_robot->currentData().toInt() : -1;
    }
    if (addBreakpoint(b) && b.kind == Breakpoint::Kind::Expression)
        m_expression->clear();
}

bool BreakpointPanel::addBreakpoint(const Breakpoint& breakpoint)
{
    QString error;
    if (breakpoint.kind == Breakpoint::Kind::Expression) {
        error = breakpoint.expression.isEmpty() ? tr("write an expression, e.g. COLLISIONS > 0") : checkExpression(breakpoint.expression);
    } else if (breakpoint.behaviour.isEmpty()) {
        error = tr("the behaviours have no candidate (a behaviour with conditions) to watch");
    }
    m_error->setText(error);
    m_error->setVisible(!error.isEmpty());
    if (!error.isEmpty())
        return false;
    if (m_breakpoints.contains(breakpoint))
        return true;
    m_breakpoints << breakpoint;
    rebuildList();
    Q_EMIT breakpointsChanged(m_breakpoints);
    return true;
}

void BreakpointPanel::removeBreakpoint(int index)
{
    if (index < 0 || index >= m_breakpoints.size())
        return;
    m_breakpoints.removeAt(index);
    rebuildList();
    Q_EMIT breakpointsChanged(m_breakpoints);
}

void BreakpointPanel::setBreakpointEnabled(int index, bool enabled)
{
    if (index < 0 || index >= m_breakpoints.size() || m_breakpoints[index].enabled == enabled)
        return;
    m_breakpoints[index].enabled = enabled;
    rebuildList();
    Q_EMIT breakpointsChanged(m_breakpoints);
}

QString BreakpointPanel::errorText() const
{
    return m_error->text();
}

QString BreakpointPanel::hitText() const
{
    return m_hit->text();
}

QString BreakpointPanel::robotName(int robot) const
{
    return robot < 0 ? tr("any robot") : m_robotNames.value(robot, QString::number(robot));
}

QString BreakpointPanel::describe(const Breakpoint& b) const
{
    QString text;
    switch (b.kind) {
    case Breakpoint::Kind::BehaviourFires:
        text = tr("%1 fires (%2)").arg(b.behaviour, robotName(b.robot));
        break;
    case Breakpoint::Kind::ConditionsHold:
        text = tr("the conditions of %1 hold (%2)").arg(b.behaviour, robotName(b.robot));
        break;
    case Breakpoint::Kind::Expression:
        text = tr("%1 becomes true").arg(b.expression);
        break;
    }
    if (m_hasContext) {
        if (b.kind == Breakpoint::Kind::Expression) {
            const QString error = checkExpression(b.expression);
            if (!error.isEmpty())
                text += tr(" — never stops: %1").arg(error);
        } else if (!m_candidates.contains(b.behaviour)) {
            text += tr(" — never stops: the behaviours have no '%1'").arg(b.behaviour);
        }
    }
    return text;
}

void BreakpointPanel::rebuildList()
{
    m_rebuilding = true;
    const int current = m_list->currentRow();
    m_list->clear();
    for (const Breakpoint& b : m_breakpoints) {
        auto* item = new QListWidgetItem(describe(b), m_list);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(b.enabled ? Qt::Checked : Qt::Unchecked);
    }
    m_list->setCurrentRow(std::min(current, static_cast<int>(m_list->count()) - 1));
    m_rebuilding = false;
    m_remove->setEnabled(!m_breakpoints.isEmpty());
}

void BreakpointPanel::showHit(const BreakpointHit& hit)
{
    if (hit.index < 0 || hit.index >= m_breakpoints.size())
        return;
    m_list->setCurrentRow(hit.index);
    const QString what = describe(m_breakpoints[hit.index]);
    m_hit->setText(hit.robot >= 0 ? tr("Stopped at %1 s (cycle %2, %3): %4").arg(hit.time, 0, 'f', 2).arg(hit.steps - 1).arg(robotName(hit.robot), what)
                                  : tr("Stopped at %1 s (cycle %2): %3").arg(hit.time, 0, 'f', 2).arg(hit.steps - 1).arg(what));
}

} // namespace bebal
