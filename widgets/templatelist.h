#pragma once

#include "core/sim/scene.h"

#include <QWidget>

class QLabel;
class QListWidget;

namespace bebal {

/// The starter controller templates (ControllerTemplate::ids()) to pick one from, with a
/// description of what the chosen one makes for the robots it is given.
class TemplateList : public QWidget {
    Q_OBJECT
public:
    explicit TemplateList(QWidget* parent = nullptr);

    /// The robots the description speaks of (which sensor "wander and avoid" uses).
    void setRobots(const QList<RobotSpecScene>& robots);
    /// The chosen template's id.
    [[nodiscard]] QString currentId() const;
    /// Chooses a template; false for an unknown id.
    bool setCurrentId(const QString& id);
    [[nodiscard]] QListWidget* list() const { return m_list; }
    /// The description shown under the list.
    [[nodiscard]] QString descriptionText() const;

Q_SIGNALS:
    void changed();

private:
    void describe();

    QListWidget* m_list;
    QLabel* m_description;
    QList<RobotSpecScene> m_robots;
};

} // namespace bebal
