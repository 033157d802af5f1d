#pragma once

#include "core/experiment/controllertemplate.h"
#include "core/sim/scene.h"

#include <QDialog>

class QDialogButtonBox;

namespace bebal {

class RobotChecklist;
class TemplateList;

/// File ▸ New Controller (and a world opened on its own): which starter template, for which
/// of the world's robots. OK is enabled while at least one robot is ticked.
class NewControllerDialog : public QDialog {
    Q_OBJECT
public:
    /// `worldName` is shown in the heading; `initial` preselects a template and robots.
    NewControllerDialog(const Scene& scene, const QString& worldName, const ControllerChoice& initial, QWidget* parent = nullptr);

    /// The template and robots chosen (robots empty when every robot is ticked).
    [[nodiscard]] ControllerChoice choice() const;
    [[nodiscard]] TemplateList* templates() const { return m_templates; }
    [[nodiscard]] RobotChecklist* robots() const { return m_robots; }
    [[nodiscard]] QDialogButtonBox* buttons() const { return m_buttons; }

private:
    TemplateList* m_templates;
    RobotChecklist* m_robots;
    QDialogButtonBox* m_buttons;
    int m_robotCount = 0;
};

} // namespace bebal
