#include "core/experiment/devicecheck.h"

#include "core/formats/behaviourdocument.h"
#include "core/sim/scene.h"

#include <vector>

namespace bebal {

namespace {

/// At most this many robots are named in one message; the rest are counted.
constexpr qsizetype kNamedRobots = 3;

/// "camera (blobfinder)": what a Stage user adds to the model.
QString shownDevice(Device device)
{
    return device == Device::Camera ? QStringLiteral("camera (blobfinder)") : deviceName(device);
}

/// "robot1 has", "robot1 and robot2 have", "r1, r2, r3 and 4 other robots have".
QString subject(const QStringList& robots)
{
    if (robots.size() == 1)
        return QStringLiteral("%1 has").arg(robots.front());
    if (robots.size() <= kNamedRobots) {
        QStringList first = robots;
        const QString last = first.takeLast();
        return QStringLiteral("%1 and %2 have").arg(first.join(QStringLiteral(", ")), last);
    }
    const QStringList named = robots.first(kNamedRobots);
    return QStringLiteral("%1 and %2 other robots have").arg(named.join(QStringLiteral(", "))).arg(robots.size() - kNamedRobots);
}

/// One element of the document that needs devices.
struct DeviceUse {
    SourcePos pos;
    Devices devices;
    QString what; ///< "condition", "behaviour", "call"
};

std::vector<DeviceUse> deviceUses(const BehaviourDocument& document, const Registry& registry)
{
    std::vector<DeviceUse> uses;
    const QString custom = QStringLiteral("custom");
    for (const BehaviourDecl& b : document.behaviours) {
        if (b.type == custom)
            if (const BehaviourInfo* info = registry.behaviour(b.name); info && info->custom && info->devices)
                uses.push_back({b.pos, info->devices, QStringLiteral("behaviour")});
        for (const ConditionDecl& c : b.conditions)
            if (const SensorInfo* sensor = registry.sensor(c.type); sensor && sensor->devices)
                uses.push_back({c.pos, sensor->devices, QStringLiteral("condition")});
        for (const CallDecl& call : b.calls) {
            if (document.indexOf(call.behaviour) >= 0)
                continue; // a procedure, or a custom behaviour checked where it is declared
            if (const BehaviourInfo* info = registry.behaviour(call.behaviour); info && info->devices)
                uses.push_back({call.pos, info->devices, QStringLiteral("call")});
        }
    }
    return uses;
}

} // namespace

Devices devicesOf(const RobotSpecScene& robot)
{
    Devices devices;
    devices.setFlag(Device::Sonar, robot.sonar.present);
    devices.setFlag(Device::Laser, robot.laser.present);
    devices.setFlag(Device::Camera, robot.camera.present);
    devices.setFlag(Device::Gripper, robot.gripper.present);
    return devices;
}

Diagnostics checkDevices(const BehaviourDocument& document, const Registry& registry, std::span<const ControlledRobot> robots)
{
    Diagnostics errors;
    if (robots.empty())
        return errors;
    for (const DeviceUse& use : deviceUses(document, registry)) {
        for (Device device : kAllDevices) {
            if (!use.devices.testFlag(device))
                continue;
            QStringList lacking;
            for (const ControlledRobot& r : robots)
                if (!r.devices.testFlag(device))
                    lacking << r.name;
            if (lacking.isEmpty())
                continue;
            errors << makeError(document.fileName(), use.pos.line, use.pos.column,
                                QStringLiteral("%1 no %2: add one to %3, or remove this %4")
                                    .arg(subject(lacking), shownDevice(device),
                                         lacking.size() == 1 ? QStringLiteral("its model") : QStringLiteral("their models"), use.what));
        }
    }
    return errors;
}

Diagnostics checkDevices(const BehaviourDocument& document, const Registry& registry, const Scene& scene,
                         std::span<const int> robotOfController)
{
    std::vector<ControlledRobot> robots;
    robots.reserve(robotOfController.size());
    for (int index : robotOfController)
        if (index >= 0 && index < scene.robots.size())
            robots.push_back({scene.robots[index].name, devicesOf(scene.robots[index])});
    return checkDevices(document, registry, robots);
}

} // namespace bebal
