#include "core/sim/snapshot.h"

#include "core/sim/simrobot.h"
#include "core/sim/world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace bebal {

namespace {

/// Casts one beam of `robot` exactly, without noise and without touching its caches.
/// Returns the range (metres) and writes the end point.
double castExact(const World& world, const SimRobot& robot, Vec2 localOrigin, double localAngle,
                 double minRange, double maxRange, Vec2* end)
{
    const Vec2 origin = robot.toWorld(localOrigin);
    const double a = robot.heading() + localAngle;
    const Vec2 dir{std::cos(a), std::sin(a)};
    const double d = std::max(minRange, world.cast(origin, dir, maxRange, robot.index()).distance);
    if (end)
        *end = origin + dir * d;
    return d;
}

double laserAngle(const LaserSpec& l, int i)
{
    return l.samples > 1 ? l.heading - l.fov / 2 + l.fov * i / (l.samples - 1) : l.heading;
}

} // namespace

void Snapshot::capture(World& world, bool rays, int selectedRobot)
{
    raysIncluded = rays;
    blocksDropped = world.blocksDropped();
    robots.resize(static_cast<size_t>(world.robotCount()));
    for (int i = 0; i < world.robotCount(); ++i) {
        const SimRobot& r = world.robot(i);
        RobotFrame& f = robots[static_cast<size_t>(i)];
        f.position = r.position();
        f.heading = r.heading();
        f.gripperOpen = r.gripperOpen();
        f.held = r.held();
        f.sonarHits.clear();
        f.laserHits.clear();
        if (!rays)
            continue;
        const RobotSpecScene& spec = r.spec();
        if (spec.sonar.present) {
            f.sonarHits.resize(spec.sonar.beams.size());
            for (size_t k = 0; k < spec.sonar.beams.size(); ++k)
                castExact(world, r, spec.sonar.beams[k].origin, spec.sonar.beams[k].angle, spec.sonar.minRange,
                          spec.sonar.maxRange, &f.sonarHits[k]);
        }
        if (spec.laser.present && spec.laser.samples > 0) {
            f.laserHits.resize(static_cast<size_t>(spec.laser.samples));
            for (int k = 0; k < spec.laser.samples; ++k)
                castExact(world, r, spec.laser.origin, laserAngle(spec.laser, k), spec.laser.minRange, spec.laser.maxRange,
                          &f.laserHits[static_cast<size_t>(k)]);
        }
    }
    objects.resize(static_cast<size_t>(world.objectCount()));
    for (int i = 0; i < world.objectCount(); ++i) {
        const ObjectState& o = world.object(i);
        objects[static_cast<size_t>(i)] = ObjectFrame{o.position, o.heading, o.heldBy, world.delivered(i)};
    }

    selected.reset();
    if (selectedRobot < 0 || selectedRobot >= world.robotCount())
        return;
    SimRobot& r = world.robot(selectedRobot);
    const RobotSpecScene& spec = r.spec();
    SensorReadings s;
    s.robot = selectedRobot;
    if (spec.sonar.present) {
        s.sonar.reserve(spec.sonar.beams.size());
        for (const Beam& b : spec.sonar.beams)
            s.sonar.push_back(castExact(world, r, b.origin, b.angle, spec.sonar.minRange, spec.sonar.maxRange, nullptr));
    }
    s.laserPresent = spec.laser.present && spec.laser.samples > 0;
    if (s.laserPresent) {
        const double inf = std::numeric_limits<double>::infinity();
        s.laserMin = {inf, inf, inf, inf};
        for (int k = 0; k < spec.laser.samples; ++k) {
            const double angle = laserAngle(spec.laser, k);
            const double d = castExact(world, r, spec.laser.origin, angle, spec.laser.minRange, spec.laser.maxRange, nullptr);
            // The sector split is the robot's own, so the inspector shows what conditions test.
            int sectorOfBeam = static_cast<int>(LaserSector::Front);
            for (LaserSector candidate : {LaserSector::Front, LaserSector::Left, LaserSector::Right}) {
                const auto [first, last] = r.laserSector(candidate);
                if (k >= first && k < last)
                    sectorOfBeam = static_cast<int>(candidate);
            }
            for (int sector : {sectorOfBeam, static_cast<int>(LaserSector::All)}) {
                const auto at = static_cast<size_t>(sector);
                if (d < s.laserMin[at]) {
                    s.laserMin[at] = d;
                    s.laserMinSample[at] = k;
                }
            }
        }
        // A sector without beams (a narrow laser) reads the maximum range.
        for (double& v : s.laserMin)
            if (!std::isfinite(v))
                v = spec.laser.maxRange;
    }
    s.cameraPresent = spec.camera.present;
    // The blob list is the controller's own cache for this cycle; with camera noise, computing
    // it here would draw from the robot's noise generator and change the run.
    s.blobsHidden = spec.camera.present && spec.camera.noise > 0;
    if (s.cameraPresent && !s.blobsHidden) {
        const auto blobs = r.blobs();
        s.blobs.assign(blobs.begin(), blobs.end());
    }
    s.gripperPresent = spec.gripper.present;
    s.gripperOpen = r.gripperOpen();
    s.held = r.held();
    s.gripperBeamBroken = spec.gripper.present && r.gripper(GripperQuery::BeamBroken);
    s.stalled = r.motorStalled();
    s.speed = r.speed();
    s.commandedSpeed = r.commandedSpeed();
    s.commandedTurn = r.commandedTurn() * 180.0 / std::numbers::pi;
    s.distance = r.distance();
    s.collisions = r.collisions();
    selected = std::move(s);
}

} // namespace bebal
