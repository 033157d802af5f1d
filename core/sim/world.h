#pragma once

#include "core/sim/bodygrid.h"
#include "core/sim/scene.h"

#include <memory>
#include <vector>

class b2World;
class b2Body;

namespace bebal {

class RayCaster;
class SimRobot;

/// What a ray hit.
struct RayHit {
    double distance = 0; ///< metres (maxRange if nothing)
    int robot = -1;      ///< robot index, or -1
    int object = -1;     ///< object index, or -1
};

/// One movable object's state.
struct ObjectState {
    Vec2 position;
    double heading = 0;
    int heldBy = -1;              ///< robot index holding it, -1 = free
    bool droppedInZone = false;   ///< its last release was inside a zone (counts as delivered)
};

/// The simulated world of one trial: Box2D bodies for robots and blocks, static walls, a fast
/// ray caster for the walls and a grid for the moving bodies. Owns its robots. Not thread-safe:
/// a world is built, stepped and read on one thread; separate worlds share nothing.
class World {
public:
    /// Builds the world. `seed` drives sensor noise.
    World(const Scene& scene, std::uint64_t seed);
    ~World();
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    /// Advances one step of `interval()` seconds: drives, physics, grasped objects, sensors' caches.
    void step();

    [[nodiscard]] double time() const { return m_time; }
    [[nodiscard]] double interval() const { return m_interval; }
    /// Changes the step length (e.g. SIM_INTERVAL_SIM), seconds, clamped to [0.001, 1].
    void setInterval(double seconds);
    [[nodiscard]] qint64 steps() const { return m_steps; }
    [[nodiscard]] const Scene& scene() const { return m_scene; }

    [[nodiscard]] int robotCount() const { return static_cast<int>(m_robots.size()); }
    [[nodiscard]] SimRobot& robot(int index) { return *m_robots[static_cast<size_t>(index)]; }
    [[nodiscard]] const SimRobot& robot(int index) const { return *m_robots[static_cast<size_t>(index)]; }
    [[nodiscard]] int objectCount() const { return static_cast<int>(m_objects.size()); }
    [[nodiscard]] const ObjectState& object(int index) const { return m_objects[static_cast<size_t>(index)]; }

    /// Nearest thing along a ray: walls, then robots (not `selfRobot`) and free objects.
    /// `seeRobots` / `seeObjects` select the moving bodies that count.
    [[nodiscard]] RayHit cast(Vec2 origin, Vec2 dir, double maxRange, int selfRobot, bool seeRobots = true, bool seeObjects = true) const;
    /// Distance to the walls only.
    [[nodiscard]] double castWalls(Vec2 origin, Vec2 dir, double maxRange) const;
    /// True if `p` is inside zone `zone` (scene index).
    [[nodiscard]] bool inZone(int zone, Vec2 p) const;
    /// True if `p` is inside any zone.
    [[nodiscard]] bool inAnyZone(Vec2 p) const;

    /// Blocks whose last release was inside a zone and that are not held (NR_OF_BLOCKS_DROPPED).
    [[nodiscard]] int blocksDropped() const;
    /// Blocks currently held by a robot.
    [[nodiscard]] int blocksHeld() const;

    // Used by SimRobot.
    [[nodiscard]] const BodyGrid& bodies() const { return m_bodies; }
    bool tryGrasp(int robot);
    void release(int robot);
    b2World& physics() { return *m_physics; }
    [[nodiscard]] std::uint64_t stamp() const { return static_cast<std::uint64_t>(m_steps); }

private:
    void buildWalls();
    void buildObjects();
    void refreshBodies();
    void updateHeld();

    Scene m_scene;
    std::unique_ptr<b2World> m_physics;
    std::unique_ptr<RayCaster> m_walls;
    std::unique_ptr<class ContactCounter> m_contacts;
    std::vector<std::unique_ptr<SimRobot>> m_robots;
    std::vector<b2Body*> m_objectBodies;
    std::vector<ObjectState> m_objects;
    std::vector<Vec2> m_heldOffset; ///< per object: position in the holder's frame
    std::vector<double> m_heldAngle;
    BodyGrid m_bodies;             ///< robots first, then objects
    double m_time = 0;
    double m_interval = 0.1;
    qint64 m_steps = 0;
};

} // namespace bebal
