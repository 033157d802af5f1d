#pragma once

#include "core/control/registry.h"
#include "core/formats/diagnostic.h"

#include <QString>
#include <span>

namespace bebal {

class BehaviourDocument;
struct RobotSpecScene;
struct Scene;

/// The devices a world robot carries: its sonar, laser, camera and gripper `present` flags.
[[nodiscard]] Devices devicesOf(const RobotSpecScene& robot);

/// A robot a behaviours document controls, as the device check sees it.
struct ControlledRobot {
    QString name;    ///< the world's name for it (messages name it)
    Devices devices; ///< what it carries
};

/// The device check: one error per condition, `<Behaviour type="custom">` and call of a registered
/// behaviour in `document` whose sensor or behaviour needs a device (SensorInfo::devices,
/// BehaviourInfo::devices) that some of `robots` lack, at that element's position and in document
/// order, e.g. `avoid.xml:14:9: robot1 has no laser: add one to its model, or remove this condition`.
/// Every behaviour counts, reachable or not: the one document drives every robot. A use that
/// needs two missing devices gives one error per device. Calls of a behaviour the document
/// declares are checked at the declaration.
[[nodiscard]] Diagnostics checkDevices(const BehaviourDocument& document, const Registry& registry,
                                       std::span<const ControlledRobot> robots);

/// checkDevices() for the world robots that `robotOfController` (document robot → index into
/// `scene.robots`, as compileSetup() matched them) picks out of `scene`.
[[nodiscard]] Diagnostics checkDevices(const BehaviourDocument& document, const Registry& registry, const Scene& scene,
                                       std::span<const int> robotOfController);

} // namespace bebal
