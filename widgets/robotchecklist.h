#pragma once

#include "core/sim/scene.h"

#include <QListWidget>

namespace bebal {

/// The robots of a world with a check box each ("robot1 — sonar, laser"): which ones a new
/// controller drives. Emits changed() whenever a box is ticked or cleared.
class RobotChecklist : public QListWidget {
    Q_OBJECT
public:
    explicit RobotChecklist(QWidget* parent = nullptr);

    /// Lists `robots`, ticking those in `checked` (empty = every robot).
    void setRobots(const QList<RobotSpecScene>& robots, const QStringList& checked = {});
    /// The ticked robots' names, in the world's order.
    [[nodiscard]] QStringList checkedNames() const;
    /// The ticked robots, in the world's order.
    [[nodiscard]] QList<RobotSpecScene> checkedRobots() const;
    /// Ticks exactly the robots named in `names`.
    void setChecked(const QStringList& names);

Q_SIGNALS:
    void changed();

private:
    QList<RobotSpecScene> m_robots;
};

} // namespace bebal
