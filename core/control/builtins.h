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
inline constexpr int kSmallerThan = 0;
inline constexpr int kGreaterThan = 1;
inline constexpr int kRobotSmallerThan = 2;
inline constexpr int kRobotGreaterThan = 3;
inline constexpr int kGripperOpen = 1;
inline constexpr int kGripperClose = 0;
inline constexpr int kSimTimeGreaterThan = 0;
inline constexpr int kSimRobotInZone = 1;
inline constexpr int kMotorStalled = 0;
inline constexpr int kNotNear = 2;
/// Two blobs closer than this (metres, from range and bearing) are "next to" each other.
inline constexpr double kBlobNearMetres = 1.0;
} // namespace constants

/// True if a blob of `colour` (0xRRGGBB) lies within kBlobNearMetres of `blob` (positions from
/// range and bearing, camera frame).
[[nodiscard]] bool blobNearColour(const Blob& blob, std::span<const Blob> blobs, std::uint32_t colour);

} // namespace bebal
