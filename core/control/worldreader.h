#pragma once

#include <cstdint>

#include <QString>

namespace bebal {

/// A point or pose in world coordinates: metres, heading in radians counter-clockwise from +x.
struct WorldPose {
    double x = 0;       ///< m
    double y = 0;       ///< m
    double heading = 0; ///< radians, counter-clockwise from +x
};

/// One robot as plugins see it (read-only, this step's values).
struct WorldRobot {
    QString name;   ///< as the world file names it
    WorldPose pose; ///< its centre and heading
    double speed = 0;     ///< m/s along the heading, negative = reversing
    double distance = 0;  ///< m travelled since the trial started (DISTANCE_TRAVELLED's share)
    int collisions = 0;   ///< contacts since the trial started (COLLISIONS's share)
    int heldObject = -1;  ///< object index in the gripper, -1 = none
    bool gripperOpen = true; ///< the paddles are open
    bool controlled = false; ///< a controller drives it (the metrics count only these)
};

/// One object (block or obstacle).
struct WorldObject {
    QString name;   ///< as the world file names it
    WorldPose pose; ///< its centre and heading
    std::uint32_t colour = 0; ///< 0xRRGGBB
    bool movable = false;     ///< a block a gripper can take
    int heldBy = -1;          ///< robot index, -1 = free
    bool delivered = false;   ///< counts for NR_OF_BLOCKS_DROPPED
};

/// One zone: a named rectangle, centre and heading in world coordinates.
struct WorldZone {
    QString name;   ///< as the world file writes it
    WorldPose pose; ///< its centre and heading
    double width = 0;  ///< m, along the heading
    double height = 0; ///< m
};

/// Read-only access to one trial's world: what the thesis's setFitnessFunction /
/// setAbortCondition could see (§3.2) and what a plugin's sensor reads (a compass, a light
/// sensor). No Box2D type: the simulator implements it (core/sim/simworldreader.h). Valid for
/// the step it is handed out in, on the trial's thread only; never keep it past the call.
class WorldReader {
public:
    virtual ~WorldReader() = default; ///< an interface

    /// Simulated time since the trial started, s.
    [[nodiscard]] virtual double time() const = 0;
    /// Seconds per step.
    [[nodiscard]] virtual double interval() const = 0;
    /// World width (m, along x), centred on the origin.
    [[nodiscard]] virtual double width() const = 0;
    /// World height (m, along y), centred on the origin.
    [[nodiscard]] virtual double height() const = 0;

    /// Robots in the world, controlled or not.
    [[nodiscard]] virtual int robotCount() const = 0;
    /// Robot `index` (0 … robotCount()-1, world file order).
    [[nodiscard]] virtual WorldRobot robot(int index) const = 0;
    /// Objects (blocks and obstacles), world file order.
    [[nodiscard]] virtual int objectCount() const = 0;
    /// Object `index` (0 … objectCount()-1).
    [[nodiscard]] virtual WorldObject object(int index) const = 0;
    /// Zones, world file order (zone 0 is the first).
    [[nodiscard]] virtual int zoneCount() const = 0;
    /// Zone `index` (0 … zoneCount()-1).
    [[nodiscard]] virtual WorldZone zone(int index) const = 0;
    /// True if (x, y) lies inside zone `index` (as SIM_ROBOT_IN_ZONE tests a robot's centre).
    [[nodiscard]] virtual bool inZone(int index, double x, double y) const = 0;
    /// Blocks that count as delivered (NR_OF_BLOCKS_DROPPED).
    [[nodiscard]] virtual int blocksDropped() const = 0;
    /// Blocks held by a robot now (BLOCKS_HELD).
    [[nodiscard]] virtual int blocksHeld() const = 0;
    /// Distance (m) from (x, y) along `heading` (radians) to the first wall, at most `maxRange`
    /// (returned if nothing is hit). Walls only: robots and objects do not block it.
    [[nodiscard]] virtual double castWalls(double x, double y, double heading, double maxRange) const = 0;
};

} // namespace bebal
