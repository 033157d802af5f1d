#pragma once

#include "core/control/robotio.h"

#include <vector>

namespace bebal::test {

/// A RobotIO whose readings the test sets directly, and which records every command and
/// every sensor query (to prove laziness).
class ScriptedRobot : public RobotIO {
public:
    double sonar[9] = {5, 5, 5, 5, 5, 5, 5, 5, 5}; ///< min range per SonarGroup
    double laser[4] = {8, 8, 8, 8};
    double laserRobots[4] = {8, 8, 8, 8};
    std::vector<Blob> seen;
    bool holding = false, open = true, beam = false, stalled = false;
    double time = 0;
    std::vector<int> zonesInside;

    double speed = 0, turn = 0;
    int motionCommands = 0, gripperCommands = 0;
    int sonarQueries = 0, laserQueries = 0, blobQueries = 0;
    double lastSonarLimit = 0;

    double sonarMin(SonarGroup g, double limit) override
    {
        ++sonarQueries;
        lastSonarLimit = limit;
        return sonar[static_cast<int>(g)];
    }
    double laserMin(LaserSector s, double, bool robotsOnly) override
    {
        ++laserQueries;
        return robotsOnly ? laserRobots[static_cast<int>(s)] : laser[static_cast<int>(s)];
    }
    std::span<const Blob> blobs() override
    {
        ++blobQueries;
        return seen;
    }
    int cameraWidth() const override { return 80; }
    bool gripper(GripperQuery q) override
    {
        switch (q) {
        case GripperQuery::HoldingObject: return holding;
        case GripperQuery::NotHoldingObject: return !holding;
        case GripperQuery::IsOpen: return open;
        case GripperQuery::IsClosed: return !open;
        case GripperQuery::BeamBroken: return beam;
        }
        return false;
    }
    bool motorStalled() override { return stalled; }
    double simTime() const override { return time; }
    bool inZone(int zone) override
    {
        for (int z : zonesInside)
            if (z == zone)
                return true;
        return false;
    }
    void setMotion(double s, double t) override
    {
        speed = s;
        turn = t;
        ++motionCommands;
    }
    void setGripper(bool o) override
    {
        open = o;
        ++gripperCommands;
    }
};

} // namespace bebal::test
