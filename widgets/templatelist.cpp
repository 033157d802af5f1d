#include "widgets/templatelist.h"

#include "core/experiment/controllertemplate.h"
#include "widgets/controllertexts.h"

#include <QLabel>
#include <QListWidget>
#include <QVBoxLayout>

namespace bebal {

TemplateList::TemplateList(QWidget* parent) : QWidget(parent), m_list(new QListWidget(this)), m_description(new QLabel(this))
{
    setObjectName(QStringLiteral("templateList"));
    for (const QString& id : ControllerTemplate::ids()) {
        auto* item = new QListWidgetItem(ControllerTexts::title(id), m_list);
        item->setData(Qt::UserRole, id);
    }
    m_list->setCurrentRow(0);
    m_list->setMaximumHeight(m_list->sizeHintForRow(0) * (m_list->count() + 1) + 2 * m_list->frameWidth());
    m_description->setWordWrap(true);
    m_description->setMinimumHeight(m_description->fontMetrics().lineSpacing() * 3);
    m_description->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_list);
    layout->addWidget(m_description);
    connect(m_list, &QListWidget::currentRowChanged, this, [this] {
        describe();
        Q_EMIT changed();
    });
    describe();
}

void TemplateList::setRobots(const QList<RobotSpecScene>& robots)
{
    m_robots = robots;
    describe();
}

QString TemplateList::currentId() const
{
    const QListWidgetItem* item = m_list->currentItem();
    return item ? item->data(Qt::UserRole).toString() : ControllerTemplate::ids().value(0);
}

bool TemplateList::setCurrentId(const QString& id)
{
    for (int i = 0; i < m_list->count(); ++i)
        if (m_list->item(i)->data(Qt::UserRole).toString() == id) {
            m_list->setCurrentRow(i);
            return true;
        }
    return false;
}

QString TemplateList::descriptionText() const
{
    return m_description->text();
}

void TemplateList::describe()
{
    m_description->setText(ControllerTexts::description(currentId(), m_robots));
}

} // namespace bebal
