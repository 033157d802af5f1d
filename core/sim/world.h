#pragma once

#include "core/sim/bodygrid.h"
#include "core/sim/scene.h"

#include <memory>
#include <utility>
#include <vector>

namespace bebal {

class ClearanceMap;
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
    Vec2 position; ///< metres
    double heading = 0; ///< radians
    int heldBy = -1;              ///< robot index holding it, -1 = free
    bool droppedInZone = false;   ///< its last release was inside a zone
    bool startedInZone = false;   ///< it began the trial inside a zone (a seed block: never delivered)
};

/// The simulated world of one trial: physics bodies for robots and blocks, static walls, a fast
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

    /// Simulated time, seconds.
    [[nodiscard]] double time() const { return m_time; }
    /// Seconds per step.
    [[nodiscard]] double interval() const { return m_interval; }
    /// Changes the step length (e.g. SIM_INTERVAL_SIM), seconds, clamped to [0.001, 1].
    void setInterval(double seconds);
    /// Steps so far.
    [[nodiscard]] qint64 steps() const { return m_steps; }
    /// The scene the world was built from.
    [[nodiscard]] const Scene& scene() const { return m_scene; }

    /// Free flight (on by default): in a step where no robot is near anything (nothing within
    /// its reach plus what it and its neighbours can move in the step, plus 5 cm), no robot
    /// touches anything in Box2D and every block is at rest, the robots move exactly as Box2D
    /// moves a body that touches nothing, without stepping Box2D. Off: Box2D steps every step.
    void setFreeFlight(bool on) { m_freeFlight = on; }
    /// True if free flight is on.
    [[nodiscard]] bool freeFlight() const { return m_freeFlight; }
    /// Per-robot free flight (on by default, with free flight): in a step where not everything
    /// may fly free, the robots that are clear of everything (as above, and their Box2D bodies
    /// too, which lag behind while they fly) still fly free, parked asleep in Box2D, while Box2D
    /// steps the others. Their own motion is Box2D's arithmetic as above; the others' may differ
    /// from a run without it in the last bits (Box2D's broad phase then sees the parked bodies'
    /// proxies move at other times, which changes the order of its contacts). Off: all-or-nothing.
    void setPerRobotFreeFlight(bool on) { m_perRobot = on; }
    /// True if per-robot free flight is on.
    [[nodiscard]] bool perRobotFreeFlight() const { return m_perRobot; }
    /// Box2D's continuous collision (time of impact against the walls), on by default. Off only
    /// for experiments (tst_world freeFlightDivergesOnlyThroughContinuousCollision): without it a
    /// robot driving into a wall sinks into it for a step and is pushed back.
    void setContinuousCollision(bool on) { m_continuous = on; }
    /// True if continuous collision is on.
    [[nodiscard]] bool continuousCollision() const { return m_continuous; }
    /// Steps in which Box2D was stepped (in the others everything flew free).
    [[nodiscard]] qint64 box2dSteps() const { return m_box2dSteps; }
    /// Robot-steps flown free (whole-world free steps and per-robot ones).
    [[nodiscard]] qint64 freeRobotSteps() const { return m_freeRobotSteps; }
    /// All-sensors mode (Scene::allSensors): every sensor of every robot computed every step.
    void setAllSensors(bool on) { m_allSensors = on; }
    /// True in all-sensors mode.
    [[nodiscard]] bool allSensors() const { return m_allSensors; }
    /// True when Box2D's per-phase profiling timers cost nothing: steps a throwaway b2World and
    /// reads its profile (the library's own calls, where the replacement must take effect).
    [[nodiscard]] static bool box2dTimersAreFree();
    /// True when the build put the timer replacement in (its configure-time probe succeeded).
    [[nodiscard]] static bool box2dTimersReplaced();
    /// True when the build put the time-of-impact shortcut in (core/sim/box2dtoireplacement.h:
    /// its configure-time probe passed). It changes no result, only how fast Box2D finds that a
    /// body clear of the walls has no impact in a step.
    [[nodiscard]] static bool box2dToiShortcutReplaced();
    /// True when the shortcut takes effect in this process: steps a small b2World and checks that
    /// Box2D's continuous collision called it, that it found the library's own function and that
    /// a box fired at a wall still stops there. False where the build left it out.
    [[nodiscard]] static bool box2dToiShortcutWorks();
    /// Turns the shortcut off (every call to Box2D's own function) or on for this thread.
    static void setToiShortcut(bool on);
    /// This thread's time-of-impact calls so far: {answered by the shortcut, by Box2D's function}.
    [[nodiscard]] static std::pair<long long, long long> toiCalls();
    /// A lower bound (m) on the distance from `p` to the walls.
    [[nodiscard]] double wallClearance(Vec2 p) const;

    /// The number of robots.
    [[nodiscard]] int robotCount() const { return static_cast<int>(m_robots.size()); }
    /// Robot `index` (scene order).
    [[nodiscard]] SimRobot& robot(int index) { return *m_robots[static_cast<size_t>(index)]; }
    /// Robot `index` (scene order), read access.
    [[nodiscard]] const SimRobot& robot(int index) const { return *m_robots[static_cast<size_t>(index)]; }
    /// The number of objects (static and movable).
    [[nodiscard]] int objectCount() const { return static_cast<int>(m_objects.size()); }
    /// Object `index`'s state (scene order).
    [[nodiscard]] const ObjectState& object(int index) const { return m_objects[static_cast<size_t>(index)]; }

    /// Nearest thing along a ray (unit `dir`): walls, robots other than `selfRobot` and objects
    /// (free or carried, except what `selfRobot` carries). `seeRobots` / `seeObjects` select the
    /// moving bodies that count; the others are transparent.
    [[nodiscard]] RayHit cast(Vec2 origin, Vec2 dir, double maxRange, int selfRobot, bool seeRobots = true, bool seeObjects = true) const;
    /// Nearest moving body (BodyGrid index: robots first, then objects) along the ray, seen from
    /// robot `selfRobot` (which, with what it carries, is ignored; -1 = none). Distance, or maxRange.
    [[nodiscard]] double castBodies(Vec2 origin, Vec2 dir, double maxRange, int selfRobot, int* body) const;
    /// Distance to the walls only. `clear`: a lower bound on the distance from `origin` to every
    /// wall (e.g. wallClearance(origin)) that lets the cast skip the empty cells before it.
    [[nodiscard]] double castWalls(Vec2 origin, Vec2 dir, double maxRange, double clear = 0) const;
    /// True if `p` is inside zone `zone` (scene index).
    [[nodiscard]] bool inZone(int zone, Vec2 p) const;
    /// cos and sin of zone `zone`'s heading (a valid scene index).
    [[nodiscard]] double zoneCos(int zone) const { return m_zoneCos[static_cast<size_t>(zone)]; }
    /// Sin of zone `zone`'s heading.
    [[nodiscard]] double zoneSin(int zone) const { return m_zoneSin[static_cast<size_t>(zone)]; }
    /// True if `p` is inside any zone.
    [[nodiscard]] bool inAnyZone(Vec2 p) const;

    /// True if object `index` counts as delivered: a robot released it inside a zone, no robot
    /// holds it, it still lies in a zone (its centre), and it did not start inside one.
    [[nodiscard]] bool delivered(int index) const;
    /// The objects that count as delivered (NR_OF_BLOCKS_DROPPED).
    [[nodiscard]] int blocksDropped() const;
    /// Blocks currently held by a robot.
    [[nodiscard]] int blocksHeld() const;

    /// Outline of robot `index` as the physics and the sensors use it (robot frame, convex,
    /// counter-clockwise, 3–8 vertices): the scene's shape made valid for Box2D.
    [[nodiscard]] const Polygon& robotOutline(int index) const { return m_robotShapes[static_cast<size_t>(index)]; }
    /// Outline of object `index` in its own frame, likewise.
    [[nodiscard]] const Polygon& objectOutline(int index) const { return m_objectShapes[static_cast<size_t>(index)]; }

    // Used by SimRobot.
    /// The moving bodies' grid (robots first, then objects).
    [[nodiscard]] const BodyGrid& bodies() const { return m_bodies; }
    /// The walls' ray caster (SimRobot keeps a local list of the walls near it from it).
    [[nodiscard]] const RayCaster& walls() const { return *m_walls; }
    /// Grasps the free object nearest the robot between its paddles, if any; true if it did.
    bool tryGrasp(int robot);
    /// Puts down what the robot holds, where it is (in front of the robot).
    void release(int robot);
    /// Changes with every step (sensor caches compare it).
    [[nodiscard]] std::uint64_t stamp() const { return static_cast<std::uint64_t>(m_steps); }

private:
    friend class ContactCounter;
    friend struct WorldInternals; // core/sim/world_internal.h (the sim floor and its tests)
    /// Box2D's part (world.cpp): the b2World, the objects' bodies, the carried objects' shapes.
    struct Physics;
    /// Brings every Box2D body up to the robots' poses (they lag while the robots fly free).
    void syncBodies();
    void buildWalls();
    void buildObjects();
    void refreshBodies();
    void updateHeld();
    void invalidateSensors();
    /// Marks each robot that may fly free this step (see setFreeFlight); returns how many, or -1
    /// if everything may (every robot, and every block at rest).
    int markFree(float h);
    /// True if a contact beginning between `robot` and `object` is the robot touching the block
    /// it has just put down, which is not a collision.
    [[nodiscard]] bool justReleased(int robot, int object) const;

    Scene m_scene;
    std::unique_ptr<Physics> m_physics;
    std::unique_ptr<RayCaster> m_walls;
    std::shared_ptr<const ClearanceMap> m_wallClearance; ///< shared between worlds on the same walls
    std::unique_ptr<class ContactCounter> m_contacts;
    std::vector<std::unique_ptr<SimRobot>> m_robots;
    std::vector<Polygon> m_robotShapes;  ///< per robot: physical outline, robot frame
    std::vector<Polygon> m_objectShapes; ///< per object: physical outline, object frame
    std::vector<ObjectState> m_objects;
    bool m_wallLine = false;                  ///< a zone has a wall line (core/sim/wallline.h)
    mutable std::vector<char> m_delivered;    ///< deliveredObjects()'s scratch
    std::vector<Vec2> m_heldOffset; ///< per object: position in the holder's frame
    std::vector<double> m_heldAngle;
    std::vector<int> m_releasedBy;         ///< per object: the robot that last put it down, -1 = none
    std::vector<qint64> m_releasedAt;      ///< per object: step count when it was put down
    std::vector<double> m_zoneCos, m_zoneSin; ///< per zone: cos and sin of its heading
    std::vector<char> m_robotMask;         ///< BodyGrid filter: robots only
    std::vector<char> m_objectMask;        ///< BodyGrid filter: objects only
    struct Placed {
        Vec2 position;
        double heading = 0;
    };
    std::vector<Placed> m_placed; ///< per BodyGrid body: the pose its outline was placed at
    BodyGrid m_bodies;             ///< robots first, then objects
    double m_time = 0;
    double m_interval = 0.1;
    qint64 m_steps = 0;
    qint64 m_box2dSteps = 0;
    qint64 m_freeRobotSteps = 0;
    bool m_freeFlight = true;
    bool m_perRobot = true;
    bool m_continuous = true;
    bool m_allSensors = false;

public:
    // Moving bodies by hand (the studio's drag and drop, LiveSession::moveBody).
    /// Places robot `index` at `position` (metres) facing `heading` (radians), at rest; what it
    /// holds moves with it. Non-finite values are ignored. Sensor caches are invalidated.
    void moveRobot(int index, Vec2 position, double heading);
    /// Places free object `index` at `position` facing `heading`, at rest. Returns false (and
    /// does nothing) if a robot holds it, the index is out of range or a value is not finite.
    bool moveObject(int index, Vec2 position, double heading);
};

} // namespace bebal
