#pragma once

#include "core/control/robotio.h"

#include <span>

namespace bebal {

class Registry;

/// Registers the six built-in sensors (sonar, laser, blob, gripper, motor, simulation) with
/// their constants, the colour constants, the built-in actions (move, gripper, stop, wait,
/// random_wait) and the built-in custom behaviours.
void registerBuiltins(Registry& registry);

/// Constant values shared with the simulator (stable: they appear in saved logs).
namespace constants {
/// SENSOR_* comparison: the reading is smaller than the value.
inline constexpr int kSmallerThan = 0;
/// SENSOR_* comparison: the reading is greater than the value.
inline constexpr int kGreaterThan = 1;
inline constexpr int kRobotSmallerThan = 2; ///< laser comparison counting only robots: smaller than the value
inline constexpr int kRobotGreaterThan = 3; ///< laser comparison counting only robots: greater than the value
inline constexpr int kGripperOpen = 1; ///< gripper state or command: open
inline constexpr int kGripperClose = 0; ///< gripper state or command: closed
inline constexpr int kSimTimeGreaterThan = 0; ///< simulation sensor: the simulated time is greater than the value
inline constexpr int kSimRobotInZone = 1; ///< simulation sensor: the robot is inside the zone given
inline constexpr int kMotorStalled = 0; ///< motor sensor: commanded to move but not moving
inline constexpr int kNotNear = 2; ///< blob relation: the two blobs are not next to each other (kBlobNearMetres)
/// Two blobs closer than this (metres, from range and bearing) are "next to" each other.
inline constexpr double kBlobNearMetres = 1.0;
} // namespace constants

/// True if a blob of `colour` (0xRRGGBB) lies within kBlobNearMetres of `blob` (positions from
/// range and bearing, camera frame).
[[nodiscard]] bool blobNearColour(const Blob& blob, std::span<const Blob> blobs, std::uint32_t colour);

} // namespace bebal
