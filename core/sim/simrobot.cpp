#include "core/sim/simrobot.h"

#include "core/sim/world.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace bebal {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSectorEdge = 30.0 * std::numbers::pi / 180.0;

double finiteOr(double v, double fallback) { return std::isfinite(v) ? v : fallback; }

int laserSectorOf(double angle)
{
    if (angle > kSectorEdge)
        return static_cast<int>(LaserSector::Left);
    if (angle < -kSectorEdge)
        return static_cast<int>(LaserSector::Right);
    return static_cast<int>(LaserSector::Front);
}

} // namespace

SimRobot::SimRobot(World& world, int index, const RobotSpecScene& spec, b2Body* body, std::uint64_t noiseSeed)
    : m_world(world), m_index(index), m_spec(spec), m_body(body), m_noise(noiseSeed)
{
    m_position = spec.position;
    m_lastPosition = spec.position;
    m_heading = spec.heading;
    const size_t sonarCount = spec.sonar.beams.size();
    m_sonarValue.assign(sonarCount, 0);
    m_sonarLimit.assign(sonarCount, -1);
    m_sonarGroups.resize(9);
    for (size_t i = 0; i < sonarCount; ++i) {
        m_sonarGroups[static_cast<size_t>(spec.sonar.groups[i])].push_back(static_cast<int>(i));
        m_sonarGroups[static_cast<size_t>(SonarGroup::All)].push_back(static_cast<int>(i));
    }
    if (spec.laser.present) {
        const LaserSpec& l = spec.laser;
        for (int i = 0; i < l.samples; ++i) {
            const double a = l.heading - l.fov / 2 + l.fov * i / (l.samples - 1);
            m_laserBeams.push_back(Beam{l.origin, a});
        }
    }
    m_laserValue.assign(m_laserBeams.size(), 0);
    m_laserLimit.assign(m_laserBeams.size(), -1);
    m_laserRobot.assign(m_laserBeams.size(), 0);
    m_blobs.reserve(64);
}

Vec2 SimRobot::toWorld(Vec2 p) const
{
    const double c = std::cos(m_heading), s = std::sin(m_heading);
    return Vec2{m_position.x + c * p.x - s * p.y, m_position.y + s * p.x + c * p.y};
}

Vec2 SimRobot::gripperPoint() const
{
    return toWorld(Vec2{m_spec.gripper.origin.x + m_spec.gripper.reach / 2, m_spec.gripper.origin.y});
}

double SimRobot::simTime() const
{
    return m_world.time();
}

void SimRobot::invalidate()
{
    std::fill(m_sonarLimit.begin(), m_sonarLimit.end(), -1.0);
    std::fill(m_laserLimit.begin(), m_laserLimit.end(), -1.0);
    m_sonarFull.clear();
    m_laserFull.clear();
    m_blobsValid = false;
}

double SimRobot::castBeam(const Beam& beam, double maxRange, double limit, bool* robotHit)
{
    const Vec2 origin = toWorld(beam.origin);
    const double a = m_heading + beam.angle;
    const Vec2 dir{std::cos(a), std::sin(a)};
    const RayHit hit = m_world.cast(origin, dir, std::min(limit, maxRange), m_index);
    if (robotHit)
        *robotHit = hit.robot >= 0;
    return hit.distance;
}

double SimRobot::sonarMin(SonarGroup group, double limit)
{
    const SonarSpec& s = m_spec.sonar;
    if (!s.present)
        return kInf;
    const auto& beams = m_sonarGroups[static_cast<size_t>(group)];
    // Noise can move a reading across the threshold: cast a little further than asked.
    const double margin = 4 * s.noise;
    double best = kInf;
    for (int i : beams) {
        const size_t k = static_cast<size_t>(i);
        const bool exact = m_sonarLimit[k] >= 0 && (m_sonarValue[k] < m_sonarLimit[k] || m_sonarLimit[k] == kInf);
        if (!exact && m_sonarLimit[k] < limit) {
            const double castTo = limit + margin >= s.maxRange ? s.maxRange : limit + margin;
            double d = castBeam(s.beams[k], s.maxRange, castTo, nullptr);
            if (s.noise > 0)
                d = std::clamp(d + s.noise * m_noise.gaussian(), s.minRange, s.maxRange);
            m_sonarValue[k] = std::max(d, s.minRange);
            m_sonarLimit[k] = castTo >= s.maxRange ? kInf : castTo;
        }
        const double v = m_sonarValue[k];
        if (v < limit)
            return v;
        best = std::min(best, v);
    }
    return limit == kInf ? best : std::max(limit, best);
}

double SimRobot::laserMin(LaserSector sector, double limit, bool robotsOnly)
{
    const LaserSpec& l = m_spec.laser;
    if (!l.present)
        return kInf;
    const int wanted = static_cast<int>(sector);
    const double margin = 4 * l.noise;
    double best = kInf;
    for (size_t k = 0; k < m_laserBeams.size(); ++k) {
        const double angle = m_laserBeams[k].angle;
        if (sector != LaserSector::All && laserSectorOf(angle) != wanted)
            continue;
        if (robotsOnly) {
            // Only beams pointing at another robot within reach need casting.
            const Vec2 origin = toWorld(m_laserBeams[k].origin);
            const double a = m_heading + angle;
            const Vec2 dir{std::cos(a), std::sin(a)};
            bool aimed = false;
            for (int r = 0; r < m_world.robotCount() && !aimed; ++r) {
                if (r == m_index)
                    continue;
                const BodyGrid& bodies = m_world.bodies();
                const Vec2 c = bodies.centre(r);
                const double dx = c.x - origin.x, dy = c.y - origin.y;
                const double along = dx * dir.x + dy * dir.y;
                const double perp = std::abs(dx * dir.y - dy * dir.x);
                aimed = perp <= bodies.radius(r) && along > -bodies.radius(r) && along - bodies.radius(r) < std::min(limit, l.maxRange);
            }
            if (!aimed)
                continue;
        }
        const bool exact = m_laserLimit[k] >= 0 && (m_laserValue[k] < m_laserLimit[k] || m_laserLimit[k] == kInf);
        if (!exact && m_laserLimit[k] < limit) {
            const double castTo = limit + margin >= l.maxRange ? l.maxRange : limit + margin;
            bool robot = false;
            double d = castBeam(m_laserBeams[k], l.maxRange, castTo, &robot);
            if (l.noise > 0)
                d = std::clamp(d + l.noise * m_noise.gaussian(), l.minRange, l.maxRange);
            m_laserValue[k] = std::max(d, l.minRange);
            m_laserLimit[k] = castTo >= l.maxRange ? kInf : castTo;
            m_laserRobot[k] = robot ? 1 : 0;
        }
        if (robotsOnly && !m_laserRobot[k])
            continue;
        const double v = m_laserValue[k];
        if (v < limit)
            return v;
        best = std::min(best, v);
    }
    return limit == kInf ? best : std::max(limit, best);
}

const std::vector<double>& SimRobot::sonarRanges()
{
    if (m_sonarFull.empty() && !m_spec.sonar.beams.empty()) {
        (void)sonarMin(SonarGroup::All, kInf); // fills every beam exactly
        m_sonarFull = m_sonarValue;
    }
    return m_sonarFull;
}

const std::vector<double>& SimRobot::laserRanges()
{
    if (m_laserFull.empty() && !m_laserBeams.empty()) {
        (void)laserMin(LaserSector::All, kInf, false);
        m_laserFull = m_laserValue;
    }
    return m_laserFull;
}

std::span<const Blob> SimRobot::blobs()
{
    if (!m_blobsValid)
        computeBlobs();
    return m_blobs;
}

void SimRobot::computeBlobs()
{
    m_blobsValid = true;
    m_blobs.clear();
    const CameraSpec& cam = m_spec.camera;
    if (!cam.present)
        return;
    const Vec2 origin = toWorld(cam.origin);
    const double heading = m_heading + cam.heading;
    const double half = cam.fov / 2;
    auto wanted = [&](std::uint32_t colour) {
        return cam.colours.empty() || std::find(cam.colours.begin(), cam.colours.end(), colour) != cam.colours.end();
    };
    // Considers a target (centre, radius, colour); `body` is its BodyGrid index or -1.
    auto consider = [&](Vec2 target, double radius, std::uint32_t colour, int body) {
        if (!wanted(colour))
            return;
        const double dx = target.x - origin.x, dy = target.y - origin.y;
        const double dist = std::hypot(dx, dy);
        const double range = std::max(0.0, dist - radius);
        if (range > cam.range)
            return;
        const double bearing = std::remainder(std::atan2(dy, dx) - heading, 2 * std::numbers::pi);
        const double angular = dist > radius ? std::asin(std::min(1.0, radius / dist)) : half;
        if (std::abs(bearing) - angular > half)
            return;
        // Occlusion: the line of sight to the target's centre must reach it before walls or other bodies.
        if (dist > 1e-9) {
            const Vec2 dir{dx / dist, dy / dist};
            const double reach = std::max(0.0, dist - radius);
            if (m_world.castWalls(origin, dir, reach) < reach - 1e-6)
                return;
            int hitBody = -1;
            const double d = m_world.bodies().cast(origin, dir, reach, m_index, &hitBody);
            if (hitBody >= 0 && hitBody != body && d < reach - 1e-6)
                return;
        }
        const double clamped = std::clamp(bearing, -half, half);
        Blob b;
        b.colour = colour;
        b.bearing = bearing * 180.0 / std::numbers::pi;
        b.x = (cam.width - 1) / 2.0 - clamped / half * (cam.width / 2.0);
        b.y = (cam.height - 1) / 2.0;
        const double widthPx = std::min<double>(cam.width, 2 * angular / cam.fov * cam.width);
        b.area = std::max(1.0, widthPx * widthPx);
        b.range = cam.noise > 0 ? std::max(0.0, range + cam.noise * m_noise.gaussian()) : range;
        m_blobs.push_back(b);
    };
    const int robots = m_world.robotCount();
    for (int i = 0; i < m_world.objectCount(); ++i) {
        const ObjectState& o = m_world.object(i);
        const ObjectSpec& spec = m_world.scene().objects[i];
        if (!spec.blob || o.heldBy == m_index)
            continue;
        consider(o.position, spec.radius, spec.colour, o.heldBy >= 0 ? -1 : robots + i);
    }
    for (int r = 0; r < robots; ++r) {
        if (r == m_index)
            continue;
        const SimRobot& other = m_world.robot(r);
        consider(other.position(), other.spec().radius, other.spec().colour, r);
        if (other.spec().gripper.present)
            consider(other.gripperPoint(), 0.08, other.spec().gripper.colour, r);
    }
    for (int z = 0; z < m_world.scene().zones.size(); ++z) {
        const ZoneSpec& zone = m_world.scene().zones[z];
        consider(zone.position, std::min(zone.size.x, zone.size.y) / 2, zone.colour, -1);
    }
    std::sort(m_blobs.begin(), m_blobs.end(), [](const Blob& a, const Blob& b) { return a.range < b.range; });
}

bool SimRobot::gripper(GripperQuery query)
{
    switch (query) {
    case GripperQuery::HoldingObject:
        return m_held >= 0;
    case GripperQuery::NotHoldingObject:
        return m_held < 0;
    case GripperQuery::IsOpen:
        return m_gripperOpen;
    case GripperQuery::IsClosed:
        return !m_gripperOpen;
    case GripperQuery::BeamBroken: {
        if (m_held >= 0)
            return true;
        const GripperSpec& g = m_spec.gripper;
        if (!g.present)
            return false;
        const double c = std::cos(m_heading), s = std::sin(m_heading);
        for (int i = 0; i < m_world.objectCount(); ++i) {
            const ObjectState& o = m_world.object(i);
            if (o.heldBy >= 0)
                continue;
            const double dx = o.position.x - m_position.x, dy = o.position.y - m_position.y;
            const double lx = c * dx + s * dy - g.origin.x, ly = -s * dx + c * dy - g.origin.y;
            if (lx >= -0.05 && lx <= g.reach && std::abs(ly) <= g.width / 2)
                return true;
        }
        return false;
    }
    }
    return false;
}

bool SimRobot::inZone(int zone)
{
    if (zone < 0 || static_cast<size_t>(zone) >= m_zoneMap.size())
        return false;
    const int sceneZone = m_zoneMap[static_cast<size_t>(zone)];
    return sceneZone >= 0 && m_world.inZone(sceneZone, m_position);
}

void SimRobot::setMotion(double speed, double turnDegPerSec)
{
    m_cmdSpeed = std::clamp(finiteOr(speed, 0), -m_spec.maxSpeed, m_spec.maxSpeed);
    m_cmdTurn = std::clamp(finiteOr(turnDegPerSec, 0) * std::numbers::pi / 180.0, -m_spec.maxTurn, m_spec.maxTurn);
}

void SimRobot::setGripper(bool open)
{
    if (!m_spec.gripper.present || open == m_gripperOpen)
        return;
    m_gripperOpen = open;
    if (open)
        m_world.release(m_index);
    else
        m_world.tryGrasp(m_index);
}

void SimRobot::applyDrive(double dt)
{
    const double dv = m_spec.acceleration * dt;
    const double dw = m_spec.turnAcceleration * dt;
    m_speed += std::clamp(m_cmdSpeed - m_speed, -dv, dv);
    m_turn += std::clamp(m_cmdTurn - m_turn, -dw, dw);
    // Wheels: the body moves along its heading only, so it never slides sideways.
    const double a = m_body->GetAngle();
    m_body->SetLinearVelocity(b2Vec2(static_cast<float>(std::cos(a) * m_speed), static_cast<float>(std::sin(a) * m_speed)));
    m_body->SetAngularVelocity(static_cast<float>(m_turn));
}

void SimRobot::afterStep(double dt)
{
    const b2Vec2 p = m_body->GetPosition();
    m_position = Vec2{p.x, p.y};
    m_heading = std::remainder(static_cast<double>(m_body->GetAngle()), 2 * std::numbers::pi);
    const double moved = std::hypot(m_position.x - m_lastPosition.x, m_position.y - m_lastPosition.y);
    m_distance += moved;
    const bool commanded = std::abs(m_cmdSpeed) > 0.01;
    m_stalled = commanded && moved < 0.25 * std::abs(m_speed) * dt;
    m_lastPosition = m_position;
    invalidate();
}

} // namespace bebal
