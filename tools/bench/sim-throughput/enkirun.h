#pragma once

#include <cstdint>
#include <vector>

namespace bebal::bench {

/// A robot's start pose in the benchmark arena: metres, centred on the arena, radians.
struct Pose {
    double x = 0;
    double y = 0;
    double heading = 0;
};

/// What one timed run of either simulator reports.
struct RunResult {
    double seconds = 0;          ///< wall time of the stepping loop only (world built before)
    std::int64_t robotSteps = 0; ///< robots × steps
    double distancePerRobot = 0; ///< metres travelled, mean over robots
    bool allInside = true;       ///< every robot's centre ended inside the arena
    std::uint64_t beams = 0;     ///< rays cast (Bebal: counted when the counter is linked in; Enki: 0)
    std::uint64_t readings = 0;  ///< beam readings computed (Bebal; some answered without a ray)
    std::int64_t box2dSteps = 0; ///< steps in which Box2D ran (Bebal; the others flew free)
    std::int64_t freeRobotSteps = 0; ///< robot-steps flown free (Bebal)
};

/// Side of the square arena both simulators use, metres.
inline constexpr double kArenaSide = 24.0;
/// Simulated seconds per step in both simulators.
inline constexpr double kStep = 0.1;

/// Runs `steps` steps of Enki with one e-puck (8 IR sensors) at each pose, each driven by a
/// Braitenberg controller that sets its wheel speeds from the IR activations every step.
/// Enki measures in centimetres: the arena is Enki::World(2400, 2400), i.e. 24 m like Bebal's.
[[nodiscard]] RunResult runEnki(const std::vector<Pose>& poses, int steps, std::uint64_t seed);

} // namespace bebal::bench
