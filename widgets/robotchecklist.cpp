#include "widgets/robotchecklist.h"

#include "widgets/controllertexts.h"

namespace bebal {

RobotChecklist::RobotChecklist(QWidget* parent) : QListWidget(parent)
{
    setObjectName(QStringLiteral("robotChecklist"));
    connect(this, &QListWidget::itemChanged, this, &RobotChecklist::changed);
}

void RobotChecklist::setRobots(const QList<RobotSpecScene>& robots, const QStringList& checked)
{
    const QSignalBlocker block(this);
    clear();
    m_robots = robots;
    for (const RobotSpecScene& r : robots) {
        auto* item = new QListWidgetItem(tr("%1 — %2").arg(r.name, ControllerTexts::devices(r)), this);
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable | Qt::ItemIsSelectable);
        item->setCheckState(checked.isEmpty() || checked.contains(r.name) ? Qt::Checked : Qt::Unchecked);
        item->setData(Qt::UserRole, r.name);
    }
    Q_EMIT changed();
}

QStringList RobotChecklist::checkedNames() const
{
    QStringList names;
    for (int i = 0; i < count(); ++i)
        if (item(i)->checkState() == Qt::Checked)
            names << item(i)->data(Qt::UserRole).toString();
    return names;
}

QList<RobotSpecScene> RobotChecklist::checkedRobots() const
{
    const QStringList names = checkedNames();
    QList<RobotSpecScene> out;
    for (const RobotSpecScene& r : m_robots)
        if (names.contains(r.name))
            out << r;
    return out;
}

void RobotChecklist::setChecked(const QStringList& names)
{
    {
        const QSignalBlocker block(this);
        for (int i = 0; i < count(); ++i)
            item(i)->setCheckState(names.contains(item(i)->data(Qt::UserRole).toString()) ? Qt::Checked : Qt::Unchecked);
    }
    Q_EMIT changed();
}

} // namespace bebal
