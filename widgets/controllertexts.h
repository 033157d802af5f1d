#pragma once

#include "core/sim/scene.h"

#include <QCoreApplication>
#include <QString>

namespace bebal {

/// The studio's (translated) words for the starter controller templates of
/// core/experiment/controllertemplate, whose own texts stay English like all of core.
class ControllerTexts {
    Q_DECLARE_TR_FUNCTIONS(ControllerTexts)
public:
    /// e.g. "Wander and avoid" for "wander-avoid"; an unknown id is returned as it is.
    [[nodiscard]] static QString title(const QString& templateId);
    /// What the template makes for `robots` (which sensor it uses, what the robots will do).
    [[nodiscard]] static QString description(const QString& templateId, const QList<RobotSpecScene>& robots);
    /// A robot's devices, e.g. "sonar, laser", or "no sensors".
    [[nodiscard]] static QString devices(const RobotSpecScene& robot);
};

} // namespace bebal
