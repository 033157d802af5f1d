#include "widgets/controllertexts.h"

#include "core/experiment/controllertemplate.h"

#include <QStringList>

namespace bebal {

QString ControllerTexts::title(const QString& templateId)
{
    if (templateId == QStringLiteral("wander-avoid"))
        return tr("Wander and avoid");
    if (templateId == QStringLiteral("empty"))
        return tr("Empty");
    return templateId;
}

QString ControllerTexts::description(const QString& templateId, const QList<RobotSpecScene>& robots)
{
    if (templateId == QStringLiteral("empty"))
        return tr("One behaviour, drive, that moves with VAR_SPEED and VAR_TURN. Both are 0, so the robots stand still "
                  "until you change them or add behaviours above it.");
    if (templateId != QStringLiteral("wander-avoid"))
        return QString();
    const QString sensor = ControllerTemplate::sensorFor(robots);
    if (sensor == QStringLiteral("laser"))
        return tr("Drives straight on and turns away from obstacles in front and to either side, seen with the laser.");
    if (sensor == QStringLiteral("sonar"))
        return tr("Drives straight on and turns away from obstacles in front and to either side, seen with the sonar ring.");
    return tr("These robots share no sonar or laser, so they cannot see obstacles: they drive in wide circles and back off "
              "turning when their motor stalls.");
}

QString ControllerTexts::devices(const RobotSpecScene& robot)
{
    QStringList devices;
    if (robot.sonar.present && !robot.sonar.beams.empty())
        devices << tr("sonar");
    if (robot.laser.present)
        devices << tr("laser");
    if (robot.camera.present)
        devices << tr("camera");
    if (robot.gripper.present)
        devices << tr("gripper");
    return devices.isEmpty() ? tr("no sensors") : devices.join(QStringLiteral(", "));
}

} // namespace bebal
