#include "widgets/newcontrollerdialog.h"

#include "widgets/robotchecklist.h"
#include "widgets/templatelist.h"

#include <QDialogButtonBox>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace bebal {

NewControllerDialog::NewControllerDialog(const Scene& scene, const QString& worldName, const ControllerChoice& initial, QWidget* parent)
    : QDialog(parent), m_templates(new TemplateList(this)), m_robots(new RobotChecklist(this)),
      m_buttons(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this)), m_robotCount(int(scene.robots.size()))
{
    setObjectName(QStringLiteral("newControllerDialog"));
    setWindowTitle(tr("New Controller"));
    auto* heading = new QLabel(tr("A new, unsaved controller for the robots of <b>%1</b>. Pick a starter template; "
                                  "it runs at once, and Save asks where to write its files.").arg(worldName.toHtmlEscaped()), this);
    heading->setWordWrap(true);
    m_robots->setRobots(scene.robots, initial.robots);
    m_templates->setCurrentId(initial.templateId);
    m_templates->setRobots(m_robots->checkedRobots());
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(heading);
    layout->addWidget(new QLabel(tr("&Template:"), this));
    layout->addWidget(m_templates);
    auto* robotsLabel = new QLabel(tr("&Robots to control:"), this);
    robotsLabel->setBuddy(m_robots);
    layout->addWidget(robotsLabel);
    layout->addWidget(m_robots);
    layout->addWidget(m_buttons);
    qobject_cast<QLabel*>(layout->itemAt(1)->widget())->setBuddy(m_templates->list());
    m_buttons->button(QDialogButtonBox::Ok)->setText(tr("&Create"));
    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_robots, &RobotChecklist::changed, this, [this] {
        m_templates->setRobots(m_robots->checkedRobots());
        m_buttons->button(QDialogButtonBox::Ok)->setEnabled(!m_robots->checkedNames().isEmpty());
    });
    resize(460, 420);
}

ControllerChoice NewControllerDialog::choice() const
{
    ControllerChoice c;
    c.templateId = m_templates->currentId();
    const QStringList names = m_robots->checkedNames();
    if (names.size() != m_robotCount)
        c.robots = names;
    return c;
}

} // namespace bebal
