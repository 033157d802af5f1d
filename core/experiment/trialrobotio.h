#pragma once

#include "core/control/random.h"
#include "core/control/robotio.h"

namespace bebal {

class WorldReader;

/// A robot as a trial hands it to its controller when plugins are loaded: forwards every
/// reading and command to the simulator's robot and adds what plugins' sensors and behaviours
/// need — the world (read-only), the robot's index in it, and a generator of its own, seeded from
/// the trial's seed and the controller's index (never shared with another robot or trial, so
/// plugins draw the same numbers on any thread count). Same thread as the trial.
class TrialRobotIO final : public RobotIO {
public:
    TrialRobotIO(RobotIO& robot, const WorldReader& world, int worldIndex, std::uint64_t seed)
        : m_robot(&robot), m_world(&world), m_index(worldIndex), m_random(seed)
    {
    }

    [[nodiscard]] double sonarMin(SonarGroup group, double limit) override { return m_robot->sonarMin(group, limit); }
    [[nodiscard]] double laserMin(LaserSector sector, double limit, bool robotsOnly) override
    {
        return m_robot->laserMin(sector, limit, robotsOnly);
    }
    [[nodiscard]] std::span<const Blob> blobs() override { return m_robot->blobs(); }
    [[nodiscard]] int cameraWidth() const override { return m_robot->cameraWidth(); }
    [[nodiscard]] bool gripper(GripperQuery query) override { return m_robot->gripper(query); }
    [[nodiscard]] bool motorStalled() override { return m_robot->motorStalled(); }
    [[nodiscard]] double simTime() const override { return m_robot->simTime(); }
    [[nodiscard]] bool inZone(int zone) override { return m_robot->inZone(zone); }
    void setMotion(double speed, double turnDegPerSec) override { m_robot->setMotion(speed, turnDegPerSec); }
    void setGripper(bool open) override { m_robot->setGripper(open); }

    [[nodiscard]] const WorldReader* world() const override { return m_world; }
    [[nodiscard]] int worldIndex() const override { return m_index; }
    [[nodiscard]] Random* random() override { return &m_random; }

private:
    RobotIO* m_robot;
    const WorldReader* m_world;
    int m_index;
    Random m_random;
};

} // namespace bebal
