#pragma once

#include "core/formats/diagnostic.h"

namespace bebal {

struct Scene;
class WorldFile;

/// Warnings for robots whose footprint, as the world places them, overlaps a wall (a static
/// model or a map's dark pixels), a block or another robot. Stage loads such worlds, so they
/// are not refused; the physics pushes the bodies apart (or the robot stays stuck) and the
/// trial's numbers stay finite, but the run is rarely what was meant. Each warning is at the
/// robot's `pose` in `world` (its block if it has none; the robot's line if `world` is null),
/// names the robot, the obstacle and the position, and says what to do:
/// `arena.world:12:3: robot 'r1' starts inside the wall 'cave' at (1.00, 2.00) …`.
[[nodiscard]] Diagnostics checkStartPoses(const Scene& scene, const WorldFile* world = nullptr);

} // namespace bebal
