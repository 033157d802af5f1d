#pragma once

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
} // namespace constants

} // namespace bebal
