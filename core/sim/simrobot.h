#pragma once

#include "core/control/random.h"
#include "core/control/robotio.h"
#include "core/sim/raycaster.h"
#include "core/sim/scene.h"

#include <array>
#include <memory>
#include <vector>

namespace bebal {

class StageBlobfinder;
class World;
/// A robot's physics body: opaque outside the simulator (core/sim/world_internal.h).
struct PhysicsBody;

/// A robot of a World: a Box2D body with a differential drive and its devices. Implements the
/// controller's RobotIO; readings are computed on demand and cached for the current step, and
/// each beam is cast only as far as the question needs. Lives and is used on its world's thread.
class SimRobot : public RobotIO {
public:
    /// A robot of `world` (World builds its robots; `index` in the scene, `spec` its devices).
    SimRobot(World& world, int index, const RobotSpecScene& spec, PhysicsBody* body, std::uint64_t noiseSeed);
    ~SimRobot() override;
    SimRobot(const SimRobot&) = delete;
    SimRobot& operator=(const SimRobot&) = delete;

    // RobotIO
    double sonarMin(SonarGroup group, double limit) override;
    double laserMin(LaserSector sector, double limit, bool robotsOnly) override;
    std::span<const Blob> blobs() override;
    int cameraWidth() const override { return m_spec.camera.width; }
    /// Answers a gripper query about the gripper's state this step.
    bool gripper(GripperQuery query) override;
    bool motorStalled() override { return m_stalled; }
    double simTime() const override;
    bool inZone(int zone) override;
    void setMotion(double speed, double turnDegPerSec) override;
    void setGripper(bool open) override;

    /// Every sonar reading, exact (for display and logs).
    [[nodiscard]] const std::vector<double>& sonarRanges();
    /// The beams of a laser sector as an index range [first, last) of the angle-sorted scan: the
    /// split the LASER_DIRECTION_* conditions use.
    [[nodiscard]] std::pair<int, int> laserSector(LaserSector sector) const { return m_laserSectors[static_cast<size_t>(sector)]; }
    /// Every laser reading, exact.
    [[nodiscard]] const std::vector<double>& laserRanges();

    /// Maps zone numbers of the controller's program to scene zone indices (-1 = not in this world).
    void setZoneMap(std::vector<int> map) { m_zoneMap = std::move(map); }

    /// The robot's scene description (devices, shape, limits).
    [[nodiscard]] const RobotSpecScene& spec() const { return m_spec; }
    /// The robot's index in the scene.
    [[nodiscard]] int index() const { return m_index; }
    /// The robot's position, metres.
    [[nodiscard]] Vec2 position() const { return m_position; }
    /// The robot's heading, radians, counter-clockwise from +x.
    [[nodiscard]] double heading() const { return m_heading; }
    /// cos and sin of heading(), computed once per pose update.
    [[nodiscard]] double cosHeading() const { return m_cos; }
    [[nodiscard]] double sinHeading() const { return m_sin; } ///< sin of heading().
    /// The current forward speed, m/s.
    [[nodiscard]] double speed() const { return m_speed; }
    /// The commanded forward speed, m/s.
    [[nodiscard]] double commandedSpeed() const { return m_cmdSpeed; }
    /// The commanded turn rate, rad/s.
    [[nodiscard]] double commandedTurn() const { return m_cmdTurn; }
    /// True if the gripper is open.
    [[nodiscard]] bool gripperOpen() const { return m_gripperOpen; }
    /// The object it holds, -1 if none.
    [[nodiscard]] int held() const { return m_held; }
    /// The distance it travelled, m.
    [[nodiscard]] double distance() const { return m_distance; }
    /// The collisions it had.
    [[nodiscard]] int collisions() const { return m_collisions; }
    /// The physics body (opaque; WorldInternals::body() in core/sim/world_internal.h). While the
    /// robot flies free (World::step) its pose may lag behind the robot's.
    [[nodiscard]] PhysicsBody* body() const { return m_body; }
    /// Beam readings computed since construction (sonar and laser, each beam once per step at
    /// most; rays that the clearance test answers without casting count too).
    [[nodiscard]] std::uint64_t beamReadings() const { return m_readings; }
    /// One ray of a range sensor: the distance from `localOrigin` (robot frame; `offset` is its
    /// length, |localOrigin|) along the robot-frame unit direction `localDir` to the nearest wall,
    /// other robot or object (not what this robot carries), or `reach` if none is nearer. The
    /// cast the sonar and laser beams make, with their shortcuts: a ray ending short of this
    /// step's clearance is not cast, the walls come from the robot's local wall list, the bodies
    /// from this step's list of those in reach; the answer is World::cast's. No noise, not
    /// cached, not counted in beamReadings(). `robotHit`: set to whether a robot is what it hit.
    double castRay(Vec2 localOrigin, double offset, Vec2 localDir, double reach, bool* robotHit = nullptr);
    /// Computes every sonar and laser beam to full range and the blobs (all-sensors mode).
    void computeAllSensors();
    /// Gripper centre in world coordinates.
    [[nodiscard]] Vec2 gripperPoint() const;
    /// World coordinates of a robot-frame point.
    [[nodiscard]] Vec2 toWorld(Vec2 local) const
    {
        return Vec2{m_position.x + m_cos * local.x - m_sin * local.y, m_position.y + m_sin * local.x + m_cos * local.y};
    }

    // Driven by World.
    /// Computes this step's body velocities from the commands and the acceleration limits.
    void applyDrive(double dt);
    /// How far (m) any point of the body (with what it carries) can move in a step of `h` s at
    /// the velocities applyDrive() set, and the body's reach around its origin (m).
    [[nodiscard]] double sweep(float h) const;
    /// The body's (and its load's) radius around its origin, m.
    [[nodiscard]] double reach() const { return m_reach; }
    /// True if Box2D holds a touching contact of this body (it must then step it).
    [[nodiscard]] bool touching() const;
    /// Hands the velocities to Box2D (bringing a free-flying body's pose up to date first, and
    /// waking it if it was parked).
    void prepareBox2D();
    /// Takes the body out of this Box2D step (asleep: not solved, its contacts not evaluated
    /// unless another body is awake) while the robot flies free beside the bodies Box2D steps.
    /// `resync`: bring the Box2D body to the robot's pose first (it had drifted too far).
    void park(bool resync);
    /// This step's free-flight decision (World::step): fly free, and sync the body first.
    void setFree(bool free, bool resync)
    {
        m_free = free;
        m_resync = resync;
    }
    /// True if it flies free this step.
    [[nodiscard]] bool isFree() const { return m_free; }
    /// True if its Box2D body is synced before it flies free.
    [[nodiscard]] bool needsResync() const { return m_resync; }
    /// How far (m) any point of the Box2D body may lie from where the robot is (0 unless it flew
    /// free since its last sync): the stale body must stay clear of everything as well.
    [[nodiscard]] double drift() const;
    /// Moves the body as Box2D moves a body that touches nothing (bit for bit the same
    /// arithmetic), without Box2D; the Box2D body is updated lazily (syncBody).
    void flyFree(float h);
    /// Brings the Box2D body to the robot's pose if it flew free.
    void syncBody();
    /// Reads the pose back from Box2D after a Box2D step.
    void readBody();
    /// After a step of `dt` s: takes the pose, adds the distance travelled, decides the stall state, drops the sensor caches.
    void afterStep(double dt);
    /// Recomputes reach() from the body's fixtures (after a grasp or a release).
    void updateReach();
    /// Records the object it holds (-1 = none).
    void setHeld(int object) { m_held = object; }
    /// Counts a collision.
    void addCollision() { ++m_collisions; }
    /// Drops this step's sensor caches (the robot or something near it moved).
    void invalidate();

private:
    double castBeam(const Beam& beam, Vec2 localDir, double offset, double maxRange, double limit, bool* robotHit);
    /// A lower bound (m) on the distance from the robot's origin to walls and other bodies, good
    /// for deciding whether a beam reaching `want` metres from the origin can hit anything
    /// (computed when a beam first asks in a step, again only if a longer one asks).
    double clearance(double want);
    double laserBeam(size_t k, double limit);
    void computeBlobs();
    /// The nearest moving body (BodyGrid index) along a ray from `origin`, which lies at most
    /// `offset` metres from the robot's origin, before `maxRange`: exactly what
    /// BodyGrid::cast(origin, dir, maxRange, index(), body, nullptr, held body) returns, ties
    /// included, but testing only this step's bodies within reach and skipping those that lie
    /// beyond the best hit so far. Distance, or maxRange (*body = -1).
    double castBodies(Vec2 origin, double offset, Vec2 dir, double maxRange, int* body);
    /// Fills m_near (once per step, when a cast first asks).
    void collectNear();
    /// World::castWalls for a ray from `origin`, at most `offset` metres from the robot's origin:
    /// against the robot's list of the walls near it (m_wallList, rebuilt when the robot has moved
    /// too far for it), exactly the walk's answer; the world's grid walk for a ray too long for it.
    double castWalls(Vec2 origin, double offset, Vec2 dir, double maxRange, double clear);

    World& m_world;
    int m_index;
    RobotSpecScene m_spec;
    PhysicsBody* m_body;
    Random m_noise;
    std::vector<int> m_zoneMap;

    Vec2 m_position;
    double m_heading = 0;
    double m_cos = 1;       ///< cos(m_heading), refreshed with the pose
    double m_sin = 0;
    double m_speed = 0;     ///< current forward speed, m/s
    double m_turn = 0;      ///< current turn rate, rad/s
    double m_cmdSpeed = 0;
    double m_cmdTurn = 0;   ///< rad/s
    bool m_stalled = false;
    bool m_gripperOpen = true;
    int m_held = -1;
    double m_distance = 0;
    int m_collisions = 0;
    Vec2 m_lastPosition;

    // Per-step caches: a beam's value is exact if below its cast limit.
    std::vector<double> m_sonarValue, m_sonarLimit;
    std::vector<double> m_laserValue, m_laserLimit;
    std::vector<std::uint32_t> m_laserStamp; ///< per beam: the epoch its limit was set in
    std::uint32_t m_laserEpoch = 1;          ///< this step's (invalidate() starts a new one)
    std::vector<char> m_laserRobot;
    std::vector<Beam> m_laserBeams;
    std::vector<Vec2> m_sonarDir, m_laserDir; ///< unit beam directions, robot frame
    std::array<std::pair<int, int>, 4> m_laserSectors{}; ///< per LaserSector: [first, last) beams
    std::vector<double> m_sonarFull, m_laserFull;
    std::vector<Blob> m_blobs;
    std::vector<std::vector<int>> m_sonarGroups; ///< beams per SonarGroup
    bool m_blobsValid = false;
    std::vector<double> m_sonarOffset;  ///< per sonar beam: |origin| in the robot frame, m
    double m_laserOffset = 0;
    double m_maxReach = 0;              ///< the farthest any beam reaches from the origin, m
    double m_clearance = -1;            ///< this step's clearance(), -1 = not yet computed
    double m_wallsClear = 0;            ///< this step's wall part of it
    bool m_clearanceOpen = false;       ///< the body part stopped short: a longer beam asks again
    struct Near {
        double bound; ///< lower bound on the distance from the robot's origin to the body, m
        int body;     ///< BodyGrid index
    };
    std::vector<Near> m_near;           ///< this step's bodies within m_nearReach, in index order
    bool m_nearValid = false;
    double m_nearReach = 0;             ///< how far from the origin a beam or the camera looks, m
    double m_camHalfCos = 1, m_camHalfSin = 0; ///< of half the camera's field of view
    std::vector<RayCaster::Item> m_wallList; ///< the wall segments within m_wallListRadius of m_wallListCentre, nearest first
    std::vector<double> m_wallBounds;   ///< each m_wallList segment's distance from m_wallListCentre
    Vec2 m_wallListCentre;
    double m_wallListRadius = -1;       ///< -1: no list yet
    bool m_wallListOk = false;          ///< false: too many walls near m_wallListCentre, walk the grid
    std::uint64_t m_readings = 0;
    int m_sonarRays = 1;                ///< rays per sonar transducer (Scene::sonarRays); m_sonarDir holds beams × rays
    std::unique_ptr<StageBlobfinder> m_stageBlobs; ///< the camera in Stage's model (Scene::stageBlobfinder), else null

    // The body's state as Box2D keeps it (floats), mirrored so that a robot can fly free.
    float m_cx = 0, m_cy = 0;   ///< centre of mass (b2Sweep::c)
    float m_angle = 0;          ///< b2Sweep::a
    float m_px = 0, m_py = 0;   ///< origin (b2Transform::p)
    float m_qc = 1, m_qs = 0;   ///< b2Transform::q
    float m_vx = 0, m_vy = 0, m_w = 0; ///< this step's velocities
    bool m_stale = false;       ///< the Box2D body lags behind the mirror
    bool m_parked = false;      ///< put to sleep by park(): prepareBox2D() wakes it
    bool m_free = false;        ///< this step flies free (World::markFree)
    bool m_resync = false;      ///< ... after syncing its drifted Box2D body
    float m_syncX = 0, m_syncY = 0, m_syncAngle = 0; ///< the pose the Box2D body holds (origin, angle)
    double m_reach = 0;         ///< body (and carried object) radius around the origin, m

public:
    /// Puts the body at `position` (metres) facing `heading` (radians), at rest (speeds and
    /// turn rate zero; the command persists). Used by World::moveRobot only.
    void teleport(Vec2 position, double heading);
};

} // namespace bebal
