#pragma once

#include <cstdint>
#include <span>

namespace bebal {

class Random;
class WorldReader;

/// Sonar transducer groups (SPEC §6). Directions are relative to the robot's heading.
enum class SonarGroup : int { Front, NE, E, SE, Back, SW, W, NW, All };
/// Laser sectors of the 180° scan: Front = the middle 60°, Left/Right = the outer 60° each.
enum class LaserSector : int { Front, Left, Right, All };
/// Gripper questions a condition can ask.
enum class GripperQuery : int { HoldingObject, NotHoldingObject, IsOpen, IsClosed, BeamBroken };

/// One blob the camera sees this cycle.
struct Blob {
    std::uint32_t colour = 0; ///< 0xRRGGBB
    double x = 0;             ///< column of the blob's centre, pixels (0 … width-1, 0 = left edge)
    double y = 0;             ///< row of the blob's centre, pixels
    double area = 0;          ///< pixels
    double range = 0;         ///< metres from the camera to the nearest visible point
    double bearing = 0;       ///< degrees, positive = left of the heading
    /// Bounding box in image pixels (inclusive, 0 = left / top edge), as Stage's blobfinder
    /// reports it; the default camera model gives the box of the object's angular width.
    int left = 0;
    int right = 0; ///< right edge of the bounding box, pixels
    int top = 0; ///< top edge of the bounding box, pixels
    int bottom = 0; ///< bottom edge of the bounding box, pixels
};

/// What a controller sees of its robot: lazily computed sensor readings and the actuators.
/// Implemented by the simulator's robot (core/sim) and by scripted fakes in tests. All calls
/// happen on the thread that steps the trial. Readings are valid for the current cycle; an
/// implementation computes a reading only when asked and caches it until the next step.
class RobotIO {
public:
    virtual ~RobotIO() = default;

    /// Sonar range (m) over a group, answering "is anything closer than `limit`?": the result
    /// is below `limit` exactly when some transducer of the group reads below it (it is then
    /// that transducer's reading, not necessarily the minimum); otherwise any value ≥ `limit`.
    /// So an implementation casts each beam only to `limit` and stops at the first hit.
    /// Pass +infinity for the exact minimum.
    [[nodiscard]] virtual double sonarMin(SonarGroup group, double limit) = 0;
    /// Laser range (m) over a sector, with the same `limit` contract as sonarMin.
    /// `robotsOnly`: only bright returns (other robots) count.
    [[nodiscard]] virtual double laserMin(LaserSector sector, double limit, bool robotsOnly) = 0;
    /// Every blob the camera sees this cycle (occlusion applied), nearest first.
    [[nodiscard]] virtual std::span<const Blob> blobs() = 0;
    /// Camera image width in pixels (for custom behaviours that centre a blob).
    [[nodiscard]] virtual int cameraWidth() const = 0;
    /// Answers a gripper query (GripperQuery) about this cycle's gripper state.
    [[nodiscard]] virtual bool gripper(GripperQuery query) = 0;
    /// Commanded to move but not moving.
    [[nodiscard]] virtual bool motorStalled() = 0;
    /// Simulated time since the trial started, seconds.
    [[nodiscard]] virtual double simTime() const = 0;
    /// True if the robot's centre is inside zone number `zone` (index into the world's zones).
    [[nodiscard]] virtual bool inZone(int zone) = 0;

    /// Motion command: speed in m/s (forward positive), turn rate in degrees/s (positive = left).
    /// The robot clamps both to its limits; NaN counts as 0. The command persists until replaced.
    virtual void setMotion(double speed, double turnDegPerSec) = 0;
    /// Opens (true) or closes (false) the gripper; closing on an object between the paddles grasps it.
    virtual void setGripper(bool open) = 0;

    /// The world around the robot, read-only, for sensors and behaviours that plugins add (a
    /// compass, a light sensor): valid for this cycle. Null where there is no world (scripted
    /// robots in tests); in a trial it is always there.
    [[nodiscard]] virtual const WorldReader* world() const { return nullptr; }
    /// This robot's index in world()'s robots, -1 without a world.
    [[nodiscard]] virtual int worldIndex() const { return -1; }
    /// The generator plugins draw from: one per robot and trial, seeded from the trial's seed, so
    /// the same seed gives the same draws on any thread count. Null without a trial.
    [[nodiscard]] virtual Random* random() { return nullptr; }
};

} // namespace bebal
