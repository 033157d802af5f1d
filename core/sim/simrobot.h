#pragma once

#include "core/control/random.h"
#include "core/control/robotio.h"
#include "core/sim/scene.h"

#include <array>
#include <vector>

class b2Body;

namespace bebal {

class World;

/// A robot of a World: a Box2D body with a differential drive and its devices. Implements the
/// controller's RobotIO; readings are computed on demand and cached for the current step, and
/// each beam is cast only as far as the question needs. Lives and is used on its world's thread.
class SimRobot : public RobotIO {
public:
    SimRobot(World& world, int index, const RobotSpecScene& spec, b2Body* body, std::uint64_t noiseSeed);

    // RobotIO
    double sonarMin(SonarGroup group, double limit) override;
    double laserMin(LaserSector sector, double limit, bool robotsOnly) override;
    std::span<const Blob> blobs() override;
    int cameraWidth() const override { return m_spec.camera.width; }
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

    [[nodiscard]] const RobotSpecScene& spec() const { return m_spec; }
    [[nodiscard]] int index() const { return m_index; }
    [[nodiscard]] Vec2 position() const { return m_position; }
    [[nodiscard]] double heading() const { return m_heading; }
    /// cos and sin of heading(), computed once per pose update.
    [[nodiscard]] double cosHeading() const { return m_cos; }
    [[nodiscard]] double sinHeading() const { return m_sin; }
    [[nodiscard]] double speed() const { return m_speed; }
    [[nodiscard]] double commandedSpeed() const { return m_cmdSpeed; }
    [[nodiscard]] double commandedTurn() const { return m_cmdTurn; }
    [[nodiscard]] bool gripperOpen() const { return m_gripperOpen; }
    [[nodiscard]] int held() const { return m_held; }
    [[nodiscard]] double distance() const { return m_distance; }
    [[nodiscard]] int collisions() const { return m_collisions; }
    [[nodiscard]] b2Body* body() const { return m_body; }
    /// Gripper centre in world coordinates.
    [[nodiscard]] Vec2 gripperPoint() const;
    /// World coordinates of a robot-frame point.
    [[nodiscard]] Vec2 toWorld(Vec2 local) const;

    // Driven by World.
    void applyDrive(double dt);
    void afterStep(double dt);
    void setHeld(int object) { m_held = object; }
    void addCollision() { ++m_collisions; }
    void invalidate();

private:
    double castBeam(const Beam& beam, Vec2 localDir, double maxRange, double limit, bool* robotHit);
    double laserBeam(size_t k, double limit);
    void computeBlobs();

    World& m_world;
    int m_index;
    RobotSpecScene m_spec;
    b2Body* m_body;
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
    std::vector<char> m_laserRobot;
    std::vector<Beam> m_laserBeams;
    std::vector<Vec2> m_sonarDir, m_laserDir; ///< unit beam directions, robot frame
    std::array<std::pair<int, int>, 4> m_laserSectors{}; ///< per LaserSector: [first, last) beams
    std::vector<double> m_sonarFull, m_laserFull;
    std::vector<Blob> m_blobs;
    std::vector<std::vector<int>> m_sonarGroups; ///< beams per SonarGroup
    bool m_blobsValid = false;

public:
    /// Puts the body at `position` (metres) facing `heading` (radians), at rest (speeds and
    /// turn rate zero; the command persists). Used by World::moveRobot only.
    void teleport(Vec2 position, double heading);
};

} // namespace bebal
