#pragma once

#include "core/sim/scene.h"

#include <QStringList>

namespace bebal {

/// What a loaded world holds, as `bebal validate` prints it: a first line with the counts
/// (`hospital.world: 1000 robots, 0 objects, 0 zones, 140 × 60 m`), then each robot with its
/// devices (the first `maxRobots`; the rest summed up by device set), each bitmap with its size,
/// and each zone. Lines after the first are indented by two spaces.
[[nodiscard]] QStringList describeScene(const Scene& scene, const QString& displayName, int maxRobots = 12);

/// One robot's devices in a few words, e.g. "sonar 16 × 0–5 m, laser 180° 181 beams 0–8 m,
/// camera 60° 8 m, gripper"; "no sensors" if it has none.
[[nodiscard]] QString describeDevices(const RobotSpecScene& robot);

} // namespace bebal
