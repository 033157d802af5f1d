#include "core/sim/simrobot.h"

#include "core/sim/sonarcone.h"
#include "core/sim/stageblobfinder.h"
#include "core/sim/world_internal.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace bebal {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSectorEdge = 30.0 * std::numbers::pi / 180.0;

/// `v` clamped to [lo, hi]; NaN gives `fallback` (infinities clamp to the bounds).
double clampOr(double v, double lo, double hi, double fallback) { return std::isnan(v) ? fallback : std::clamp(v, lo, hi); }

/// Box2D keeps the angle as a float that grows with every turn; beyond this it is wrapped.
constexpr double kWrapAngle = 8 * std::numbers::pi;

/// How far (m) the robot may move before its local wall list is rebuilt: the list holds the walls
/// within its farthest reach plus this.
constexpr double kWallListSlack = 0.5;
/// More walls than this near the robot (a dense map): its casts walk the world's grid instead.
constexpr std::size_t kWallListMax = 48;

} // namespace

SimRobot::SimRobot(World& world, int index, const RobotSpecScene& spec, PhysicsBody* body, std::uint64_t noiseSeed)
    : m_world(world), m_index(index), m_spec(spec), m_body(body), m_noise(noiseSeed)
{
    // A scene built by hand may hold anything: keep the drive and the devices within sane limits.
    m_spec.maxSpeed = clampOr(m_spec.maxSpeed, 0, 100, 1);
    m_spec.maxTurn = clampOr(m_spec.maxTurn, 0, 100, 100 * std::numbers::pi / 180);
    m_spec.acceleration = clampOr(m_spec.acceleration, 0, 1e4, 2);
    m_spec.turnAcceleration = clampOr(m_spec.turnAcceleration, 0, 1e5, 8);
    m_spec.sonar.maxRange = clampOr(m_spec.sonar.maxRange, 0, 1e4, 5);
    m_spec.sonar.minRange = clampOr(m_spec.sonar.minRange, 0, m_spec.sonar.maxRange, 0);
    m_spec.sonar.noise = clampOr(m_spec.sonar.noise, 0, 1e3, 0);
    m_spec.laser.maxRange = clampOr(m_spec.laser.maxRange, 0, 1e4, 8);
    m_spec.laser.minRange = clampOr(m_spec.laser.minRange, 0, m_spec.laser.maxRange, 0);
    m_spec.laser.noise = clampOr(m_spec.laser.noise, 0, 1e3, 0);
    m_spec.laser.fov = clampOr(m_spec.laser.fov, 0, 2 * std::numbers::pi, std::numbers::pi);
    m_spec.laser.samples = std::clamp(m_spec.laser.samples, 1, 100000);
    m_spec.camera.fov = clampOr(m_spec.camera.fov, 1e-3, 2 * std::numbers::pi, std::numbers::pi / 3);
    m_spec.camera.width = std::clamp(m_spec.camera.width, 1, 100000);
    m_spec.camera.height = std::clamp(m_spec.camera.height, 1, 100000);
    m_position = spec.position;
    m_lastPosition = spec.position;
    m_heading = spec.heading;
    m_cos = std::cos(m_heading);
    m_sin = std::sin(m_heading);
    const size_t sonarCount = spec.sonar.beams.size();
    m_sonarValue.assign(sonarCount, 0);
    m_sonarLimit.assign(sonarCount, -1);
    m_sonarGroups.resize(9);
    for (size_t i = 0; i < sonarCount; ++i) {
        // A beam without a valid group still belongs to ALL.
        const int group = i < spec.sonar.groups.size() ? spec.sonar.groups[i] : -1;
        if (group >= 0 && group < static_cast<int>(SonarGroup::All))
            m_sonarGroups[static_cast<size_t>(group)].push_back(static_cast<int>(i));
        m_sonarGroups[static_cast<size_t>(SonarGroup::All)].push_back(static_cast<int>(i));
    }
    if (m_spec.laser.present) {
        const LaserSpec& l = m_spec.laser;
        for (int i = 0; i < l.samples; ++i) {
            const double a = l.samples > 1 ? l.heading - l.fov / 2 + l.fov * i / (l.samples - 1) : l.heading;
            m_laserBeams.push_back(Beam{l.origin, a});
        }
    }
    // Per beam its cone's rays (one, along the beam, unless the world asks for more).
    m_sonarRays = sonarConeRays(world.scene().sonarRays);
    m_sonarDir = sonarConeDirections(spec.sonar, m_sonarRays);
    for (const Beam& b : m_laserBeams)
        m_laserDir.push_back(Vec2{std::cos(b.angle), std::sin(b.angle)});
    // Sector index ranges [first, last) over the angle-sorted beams. Sectors split the scan
    // (robotio.h: Front = its middle 60°), so a laser mounted turned keeps them relative to itself.
    const int n = static_cast<int>(m_laserBeams.size());
    auto firstAbove = [&](double angle) {
        int k = 0;
        while (k < n && m_laserBeams[static_cast<size_t>(k)].angle <= angle)
            ++k;
        return k;
    };
    const double centre = m_spec.laser.heading;
    const int rightEnd = firstAbove(centre - kSectorEdge - 1e-12), frontEnd = firstAbove(centre + kSectorEdge);
    m_laserSectors[static_cast<size_t>(LaserSector::Front)] = {rightEnd, frontEnd};
    m_laserSectors[static_cast<size_t>(LaserSector::Left)] = {frontEnd, n};
    m_laserSectors[static_cast<size_t>(LaserSector::Right)] = {0, rightEnd};
    m_laserSectors[static_cast<size_t>(LaserSector::All)] = {0, n};
    m_laserValue.assign(m_laserBeams.size(), 0);
    m_laserLimit.assign(m_laserBeams.size(), -1);
    m_laserStamp.assign(m_laserBeams.size(), 0);
    m_laserRobot.assign(m_laserBeams.size(), 0);
    m_blobs.reserve(64);
    for (const Beam& b : m_spec.sonar.beams) {
        m_sonarOffset.push_back(b.origin.length());
        m_maxReach = std::max(m_maxReach, b.origin.length() + m_spec.sonar.maxRange);
    }
    if (!m_laserBeams.empty()) {
        m_laserOffset = m_spec.laser.origin.length();
        m_maxReach = std::max(m_maxReach, m_laserOffset + m_spec.laser.maxRange);
    }
    if (m_spec.camera.present && world.scene().stageBlobfinder)
        m_stageBlobs = std::make_unique<StageBlobfinder>(m_spec.camera);
    m_camHalfCos = std::cos(m_spec.camera.fov / 2);
    m_camHalfSin = std::sin(m_spec.camera.fov / 2);
    m_nearReach = m_maxReach;
    if (m_spec.camera.present)
        m_nearReach = std::max(m_nearReach, m_spec.camera.origin.length() + m_spec.camera.range);
    m_wallList.reserve(kWallListMax + 1); // rebuilt lists never allocate
    m_wallBounds.reserve(kWallListMax + 1);
    // Every body of the scene (its robots and objects) may be near: the list never grows in a step.
    m_near.reserve(static_cast<size_t>(world.scene().robots.size() + world.scene().objects.size()));
    readBody();
    updateReach();
}

SimRobot::~SimRobot() = default;

void SimRobot::updateReach()
{
    double r = 0;
    for (const b2Fixture* f = box2dBody(m_body)->GetFixtureList(); f; f = f->GetNext()) {
        if (f->GetType() != b2Shape::e_polygon)
            continue;
        const auto* poly = static_cast<const b2PolygonShape*>(f->GetShape());
        for (int i = 0; i < poly->m_count; ++i)
            r = std::max(r, static_cast<double>(poly->m_vertices[i].Length()) + poly->m_radius);
    }
    m_reach = r;
}

double SimRobot::clearance(double want)
{
    if (m_clearance < 0 || (m_clearanceOpen && want >= m_clearance)) {
        if (m_clearance < 0)
            m_wallsClear = m_world.wallClearance(m_position);
        // Only bodies within what the beam wants (with room for the next beams) matter: a bounded
        // query keeps the grid search to a few cells. A bound that stopped at `needed` short of the
        // walls and of the 3 m cap is open: a longer beam asks again, farther.
        const double needed = std::min({m_wallsClear, 1.25 * want + 1e-3, 3.0});
        const int held = m_held >= 0 ? m_world.robotCount() + m_held : -1;
        const double bodies = m_world.bodies().clearance(m_position, needed, m_index, held);
        m_clearance = std::min(m_wallsClear, bodies);
        m_clearanceOpen = bodies >= needed && needed < std::min(m_wallsClear, 3.0);
    }
    return m_clearance;
}

void SimRobot::computeAllSensors()
{
    (void)sonarRanges();
    (void)laserRanges();
    (void)blobs();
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
    // The laser's hundreds of beams are invalidated by a new epoch rather than one by one.
    if (++m_laserEpoch == 0) {
        std::fill(m_laserStamp.begin(), m_laserStamp.end(), 0u);
        m_laserEpoch = 1;
    }
    m_sonarFull.clear();
    m_laserFull.clear();
    m_blobsValid = false;
    m_clearance = -1;
    m_nearValid = false;
}

void SimRobot::collectNear()
{
    m_nearValid = true;
    m_near.clear();
    const BodyGrid& bodies = m_world.bodies();
    m_near.reserve(static_cast<size_t>(bodies.count())); // once: steps do not allocate
    const int held = m_held >= 0 ? m_world.robotCount() + m_held : -1;
    for (int i = 0, n = bodies.count(); i < n; ++i) {
        if (i == m_index || i == held || !bodies.enabled(i))
            continue;
        const Vec2 c = bodies.centre(i);
        const double dx = c.x - m_position.x, dy = c.y - m_position.y;
        const double bound = std::max(0.0, std::sqrt(dx * dx + dy * dy) - bodies.radius(i));
        if (bound <= m_nearReach + 1e-6)
            m_near.push_back(Near{bound, i});
    }
}

double SimRobot::castBodies(Vec2 origin, double offset, Vec2 dir, double maxRange, int* body)
{
    // With many bodies the world's grid finds them (its ties follow the cells, not the index
    // order this list emulates); a list per robot would cost O(bodies) per robot and step.
    const BodyGrid& bodies = m_world.bodies();
    if (bodies.count() >= BodyGrid::kExhaustiveBelow || !(offset + maxRange <= m_nearReach) || !std::isfinite(origin.x) || !std::isfinite(origin.y)
        || !std::isfinite(dir.x) || !std::isfinite(dir.y) || !(maxRange > 0))
        return m_world.castBodies(origin, dir, maxRange, m_index, body);
    if (!m_nearValid)
        collectNear();
    // A point of body i is at least bound_i from the robot's origin, hence at least
    // bound_i - offset from the ray's origin (the margin covers the rotation's float rounding).
    const double slack = offset + 1e-6;
    double best = maxRange;
    int bestBody = -1;
    // In index order, keeping the first of equal distances, as BodyGrid::cast does.
    for (const Near& n : m_near) {
        if (n.bound - slack > best)
            continue;
        const double t = bodies.castOne(n.body, origin, dir, best);
        if (t < best) {
            best = t;
            bestBody = n.body;
        }
    }
    if (body)
        *body = bestBody;
    return best;
}

double SimRobot::castWalls(Vec2 origin, double offset, Vec2 dir, double maxRange, double clear)
{
    // The ray stays within |robot - centre| + offset + maxRange of the list's centre (the margin
    // covers the float rotation of the beam's origin): it fits if |robot - centre| ≤ radius - span.
    const double span = offset * (1 + 1e-6) + maxRange + 1e-6;
    const auto fits = [&] {
        const double room = m_wallListRadius - span;
        const double dx = m_position.x - m_wallListCentre.x, dy = m_position.y - m_wallListCentre.y;
        return room >= 0 && dx * dx + dy * dy <= room * room;
    };
    if (!fits()) {
        const double dx = m_position.x - m_wallListCentre.x, dy = m_position.y - m_wallListCentre.y;
        if (m_wallListRadius < 0 || dx * dx + dy * dy > kWallListSlack * kWallListSlack) {
            m_wallListCentre = m_position;
            m_wallListRadius = m_nearReach + kWallListSlack;
            m_wallListOk = m_world.walls().collectNear(m_wallListCentre, m_wallListRadius, m_wallList, kWallListMax);
            RayCaster::sortNearestFirst(m_wallListCentre, m_wallList, m_wallBounds);
        }
        if (!fits())
            return m_world.castWalls(origin, dir, maxRange, clear);
    }
    if (!m_wallListOk)
        return m_world.castWalls(origin, dir, maxRange, clear);
    const double ox = origin.x - m_wallListCentre.x, oy = origin.y - m_wallListCentre.y;
    return RayCaster::castNearestFirst(m_wallList, m_wallBounds, std::sqrt(ox * ox + oy * oy), origin, dir, maxRange);
}

double SimRobot::castBeam(const Beam& beam, Vec2 localDir, double offset, double maxRange, double limit, bool* robotHit)
{
    ++m_readings;
    return castRay(beam.origin, offset, localDir, std::min(limit, maxRange), robotHit);
}

double SimRobot::castRay(Vec2 localOrigin, double offset, Vec2 localDir, double reach, bool* robotHit)
{
    // A beam that ends closer to the origin than the nearest wall or body hits nothing: the
    // answer a cast would give, without casting (the margin covers rounding and the ray caster's
    // 1e-9 m touch tolerance).
    const double want = offset + reach + 1e-6;
    if (want < clearance(want)) {
        if (robotHit)
            *robotHit = false;
        return reach;
    }
    // The heading's sine and cosine are computed once per step; beam directions are rotated, not re-derived.
    const Vec2 origin = toWorld(localOrigin);
    const Vec2 dir{m_cos * localDir.x - m_sin * localDir.y, m_sin * localDir.x + m_cos * localDir.y};
    // World::cast, with the bodies from this step's list of those in reach.
    // clearance() has found the walls at least m_wallsClear from the robot's origin.
    const double walls = castWalls(origin, offset, dir, reach, m_wallsClear - offset - 1e-6);
    int body = -1;
    const double d = castBodies(origin, offset, dir, walls, &body);
    const bool hitBody = body >= 0 && d < walls;
    if (robotHit)
        *robotHit = hitBody && body < m_world.robotCount();
    return hitBody ? d : walls;
}

double SimRobot::sonarMin(SonarGroup group, double limit)
{
    const SonarSpec& s = m_spec.sonar;
    if (!s.present)
        return kInf;
    if (std::isnan(limit))
        limit = kInf; // no threshold: the exact minimum
    const auto& beams = m_sonarGroups[std::clamp<size_t>(static_cast<size_t>(group), 0, m_sonarGroups.size() - 1)];
    // Noise can move a reading across the threshold: cast a little further than asked.
    const double margin = 4 * s.noise;
    // One ulp further than asked: a GREATER_THAN test asks just past the threshold that a
    // SMALLER_THAN test on the same beams asked for, and then finds the beam cached.
    const double reach = std::nextafter(limit + margin, kInf);
    const double castTo = reach >= s.maxRange ? s.maxRange : reach;
    double best = kInf;
    for (int i : beams) {
        const size_t k = static_cast<size_t>(i);
        // A cached beam is exact (limit +infinity) if its cast hit something or reached the
        // maximum range; otherwise it is only known to read at least its cast limit.
        const bool exact = m_sonarLimit[k] == kInf;
        if (!exact && m_sonarLimit[k] < limit) {
            const size_t ray0 = k * static_cast<size_t>(m_sonarRays);
            double d = castBeam(s.beams[k], m_sonarDir[ray0], m_sonarOffset[k], s.maxRange, castTo, nullptr);
            // A cone: the nearest of its rays. Each further ray is cast only as far as the
            // nearest so far (beyond it, it cannot change the reading).
            for (int r = 1; r < m_sonarRays; ++r)
                d = castBeam(s.beams[k], m_sonarDir[ray0 + static_cast<size_t>(r)], m_sonarOffset[k], s.maxRange, d, nullptr);
            // Decided before noise: a noisy miss must not pass for an exact reading.
            const bool hit = d < castTo;
            if (s.noise > 0)
                d = std::clamp(d + s.noise * m_noise.gaussian(), s.minRange, s.maxRange);
            m_sonarValue[k] = std::max(d, s.minRange);
            m_sonarLimit[k] = hit || castTo >= s.maxRange ? kInf : castTo;
        }
        const double v = m_sonarValue[k];
        // A finite limit asks "anything closer?": the first beam below it answers. +infinity
        // asks for the exact minimum, so every beam counts.
        if (v < limit && limit < kInf)
            return v;
        best = std::min(best, v);
    }
    return limit == kInf ? best : std::max(limit, best);
}

double SimRobot::laserBeam(size_t k, double limit)
{
    const LaserSpec& l = m_spec.laser;
    // A beam not cast in this step (its stamp is older) is known to read at least -1 m.
    const double known = m_laserStamp[k] == m_laserEpoch ? m_laserLimit[k] : -1.0;
    const bool exact = known == kInf; // see sonarMin
    if (!exact && known < limit) {
        const double reach = std::nextafter(limit + 4 * l.noise, kInf); // see sonarMin
        const double castTo = reach >= l.maxRange ? l.maxRange : reach;
        bool robot = false;
        double d = castBeam(m_laserBeams[k], m_laserDir[k], m_laserOffset, l.maxRange, castTo, &robot);
        const bool hit = d < castTo;
        if (l.noise > 0)
            d = std::clamp(d + l.noise * m_noise.gaussian(), l.minRange, l.maxRange);
        m_laserValue[k] = std::max(d, l.minRange);
        m_laserLimit[k] = hit || castTo >= l.maxRange ? kInf : castTo;
        m_laserStamp[k] = m_laserEpoch;
        m_laserRobot[k] = robot ? 1 : 0;
    }
    return m_laserValue[k];
}

double SimRobot::laserMin(LaserSector sector, double limit, bool robotsOnly)
{
    const LaserSpec& l = m_spec.laser;
    if (!l.present || m_laserBeams.empty())
        return kInf;
    if (std::isnan(limit))
        limit = kInf; // no threshold: the exact minimum
    // Beams are sorted by angle: each sector is a contiguous index range.
    const auto [first, last] = m_laserSectors[std::clamp<size_t>(static_cast<size_t>(sector), 0, m_laserSectors.size() - 1)];
    double best = kInf;
    if (robotsOnly) {
        // Only beams that point at another robot within reach are cast (bright returns).
        const Vec2 origin = toWorld(l.origin);
        const double heading = m_heading;
        const double step = l.samples > 1 ? l.fov / (l.samples - 1) : 2 * std::numbers::pi;
        const double start = l.heading - l.fov / 2;
        const BodyGrid& bodies = m_world.bodies();
        const double reach = std::min(limit, l.maxRange);
        for (int r = 0; r < m_world.robotCount(); ++r) {
            if (r == m_index)
                continue;
            const Vec2 c = bodies.centre(r);
            const double radius = bodies.radius(r);
            const double dx = c.x - origin.x, dy = c.y - origin.y;
            const double dist = std::hypot(dx, dy);
            if (dist - radius >= reach)
                continue;
            // Relative to the robot, wrapped around the scan's centre (a laser may face backwards).
            const double bearing = l.heading + std::remainder(std::atan2(dy, dx) - heading - l.heading, 2 * std::numbers::pi);
            const double half = dist > radius ? std::asin(radius / dist) : std::numbers::pi;
            const int k0 = std::max(first, static_cast<int>(std::floor((bearing - half - start) / step)));
            const int k1 = std::min(last - 1, static_cast<int>(std::ceil((bearing + half - start) / step)));
            for (int k = k0; k <= k1; ++k) {
                const double v = laserBeam(static_cast<size_t>(k), limit);
                if (!m_laserRobot[static_cast<size_t>(k)])
                    continue;
                if (v < limit && limit < kInf)
                    return v;
                best = std::min(best, v);
            }
        }
        return limit == kInf ? best : std::max(limit, best);
    }
    for (int k = first; k < last; ++k) {
        const double v = laserBeam(static_cast<size_t>(k), limit);
        if (v < limit && limit < kInf)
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
    if (m_stageBlobs) {
        // The walls through this robot's local wall list: World::castWalls's answer, cheaper.
        struct Walls {
            SimRobot* robot;
            double offset; ///< the camera's distance from the robot's origin
        } context{this, cam.origin.length()};
        const StageWallCast walls{[](void* c, Vec2 o, Vec2 d, double maxRange, double clear) {
                                                  auto* w = static_cast<Walls*>(c);
                                                  return w->robot->castWalls(o, w->offset, d, maxRange, clear);
                                              },
                                              &context};
        m_stageBlobs->compute(m_world, m_index, toWorld(cam.origin), m_heading + cam.heading, m_blobs, walls);
        return;
    }
    const Vec2 origin = toWorld(cam.origin);
    const double camOffset = cam.origin.length();
    double camClear = std::nan(""); // lower bound on the walls' distance from the camera, once asked
    const double heading = m_heading + cam.heading;
    const double half = cam.fov / 2;
    const double camCos = std::cos(heading), camSin = std::sin(heading);
    const double halfCos = m_camHalfCos, halfSin = m_camHalfSin;
    auto wanted = [&](std::uint32_t colour) {
        return cam.colours.empty() || std::find(cam.colours.begin(), cam.colours.end(), colour) != cam.colours.end();
    };
    const BodyGrid& bodies = m_world.bodies();
    // Considers a target (centre, radius, colour). `body` is the BodyGrid index whose outline
    // gives the range (its nearest point), or -1 for the circle of `radius`; `also` is another
    // body that does not hide it (-1 = none).
    auto consider = [&](Vec2 target, double radius, std::uint32_t colour, int body, int clear, int also) {
        if (!wanted(colour))
            return;
        const double dx = target.x - origin.x, dy = target.y - origin.y;
        // Cheap rejections first (no trigonometry): the target's circle lies wholly outside the
        // field-of-view wedge (beyond either edge line through the camera), which most targets
        // do, or out of range (after a square root: tested second).
        if (cam.fov < std::numbers::pi) {
            const double lx = dx * camCos + dy * camSin, ly = -dx * camSin + dy * camCos;
            if (lx < -radius || lx * halfSin - ly * halfCos < -radius || lx * halfSin + ly * halfCos < -radius)
                return;
        }
        const double dist = std::sqrt(dx * dx + dy * dy);
        if (dist - radius > cam.range)
            return;
        // A target around the camera (e.g. the zone it stands in) is seen straight ahead.
        const double bearing = dist > 1e-9 ? std::remainder(std::atan2(dy, dx) - heading, 2 * std::numbers::pi) : 0.0;
        const double angular = dist > radius ? std::asin(std::min(1.0, radius / dist)) : half;
        if (std::abs(bearing) - angular > half)
            return;
        // The outline's nearest point after the cheaper angular test (both only reject).
        const double range = body >= 0 ? bodies.distance(body, origin) : std::max(0.0, dist - radius);
        if (range > cam.range)
            return;
        // Occlusion: the line of sight to the target's centre must reach it before walls or other
        // bodies do. It meets the target's outline after `reach`.
        if (dist > 1e-9) {
            const Vec2 dir{dx / dist, dy / dist};
            const double reach = body >= 0 ? bodies.castOne(body, origin, dir, dist) : std::max(0.0, dist - radius);
            if (std::isnan(camClear))
                camClear = m_world.wallClearance(origin) - 1e-6;
            if (castWalls(origin, camOffset, dir, reach, camClear) < reach - 1e-6)
                return;
            int hitBody = -1;
            const double d = castBodies(origin, camOffset, dir, reach, &hitBody);
            if (hitBody >= 0 && hitBody != clear && hitBody != also && d < reach - 1e-6)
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
        b.left = std::clamp(static_cast<int>(std::lround(b.x - widthPx / 2)), 0, cam.width - 1);
        b.right = std::clamp(static_cast<int>(std::lround(b.x + widthPx / 2)), b.left, cam.width - 1);
        b.top = std::clamp(static_cast<int>(std::lround(b.y - widthPx / 2)), 0, cam.height - 1);
        b.bottom = std::clamp(static_cast<int>(std::lround(b.y + widthPx / 2)), b.top, cam.height - 1);
        b.range = cam.noise > 0 ? std::max(0.0, range + cam.noise * m_noise.gaussian()) : range;
        m_blobs.push_back(b);
    };
    const int robots = m_world.robotCount();
    for (int i = 0; i < m_world.objectCount(); ++i) {
        const ObjectState& o = m_world.object(i);
        const ObjectSpec& spec = m_world.scene().objects[i];
        if (!spec.blob || o.heldBy == m_index)
            continue;
        consider(o.position, spec.radius, spec.colour, robots + i, robots + i, -1);
    }
    for (int r = 0; r < robots; ++r) {
        if (r == m_index)
            continue;
        const SimRobot& other = m_world.robot(r);
        // What a robot carries sits in its gripper: it hides neither the robot nor the paddles.
        const int carried = other.held() >= 0 ? robots + other.held() : -1;
        consider(other.position(), other.spec().radius, other.spec().colour, r, r, carried);
        if (other.spec().gripper.present)
            consider(other.gripperPoint(), 0.08, other.spec().gripper.colour, -1, r, carried);
    }
    for (int z = 0; z < m_world.scene().zones.size(); ++z) {
        const ZoneSpec& zone = m_world.scene().zones[z];
        // A zone is seen where it is nearest to the camera (it is a floor marking, not a body).
        const double c = m_world.zoneCos(z), sn = m_world.zoneSin(z);
        const double dx = origin.x - zone.position.x, dy = origin.y - zone.position.y;
        const double lx = std::clamp(c * dx + sn * dy, -zone.size.x / 2, zone.size.x / 2);
        const double ly = std::clamp(-sn * dx + c * dy, -zone.size.y / 2, zone.size.y / 2);
        const Vec2 nearest{zone.position.x + c * lx - sn * ly, zone.position.y + sn * lx + c * ly};
        consider(nearest, 0.0, zone.colour, -1, -1, -1);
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
        const double c = m_cos, s = m_sin;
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
    // NaN is no command; ±infinity and huge values from the GA are clamped to the limits.
    m_cmdSpeed = clampOr(speed, -m_spec.maxSpeed, m_spec.maxSpeed, 0);
    m_cmdTurn = clampOr(turnDegPerSec * (std::numbers::pi / 180.0), -m_spec.maxTurn, m_spec.maxTurn, 0);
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
    // Wheels: the robot's origin (the axle's centre) moves along the heading and the body turns
    // about it, so it never slides sideways. Box2D moves the centre of mass, which may lie
    // elsewhere (Stage's `origin` offset, a carried block): its velocity is the one that brings
    // it to where the turned body puts it after dt.
    const double a = m_angle;
    const b2Vec2 lc = box2dBody(m_body)->GetLocalCenter();
    const double ca = m_cos, sa = m_sin; // the body's angle, as of the last pose update
    double vx = ca * m_speed, vy = sa * m_speed;
    if (dt > 0 && (std::abs(lc.x) > 1e-7f || std::abs(lc.y) > 1e-7f)) {
        const double cb = std::cos(a + m_turn * dt), sb = std::sin(a + m_turn * dt);
        vx += ((cb * lc.x - sb * lc.y) - (ca * lc.x - sa * lc.y)) / dt;
        vy += ((sb * lc.x + cb * lc.y) - (sa * lc.x + ca * lc.y)) / dt;
    }
    m_vx = static_cast<float>(vx);
    m_vy = static_cast<float>(vy);
    m_w = static_cast<float>(m_turn);
}

double SimRobot::sweep(float h) const
{
    const b2Vec2 lc = box2dBody(m_body)->GetLocalCenter();
    const double lever = m_reach + std::sqrt(static_cast<double>(lc.x) * lc.x + static_cast<double>(lc.y) * lc.y);
    const double vx = m_vx, vy = m_vy;
    return h * (std::sqrt(vx * vx + vy * vy) + std::abs(static_cast<double>(m_w)) * lever) * (1 + 1e-6);
}

bool SimRobot::touching() const
{
    for (const b2ContactEdge* e = box2dBody(m_body)->GetContactList(); e; e = e->next)
        if (e->contact->IsTouching())
            return true;
    return false;
}

void SimRobot::prepareBox2D()
{
    syncBody();
    if (m_parked) {
        box2dBody(m_body)->SetAwake(true);
        m_parked = false;
    }
    box2dBody(m_body)->SetLinearVelocity(b2Vec2(m_vx, m_vy));
    box2dBody(m_body)->SetAngularVelocity(m_w);
}

void SimRobot::park(bool resync)
{
    if (resync)
        syncBody();
    // Asleep, the body is neither integrated nor given contact impulses; SetAwake(false) also
    // zeroes its velocities, which prepareBox2D() sets again before it next steps.
    box2dBody(m_body)->SetAwake(false);
    m_parked = true;
}

double SimRobot::drift() const
{
    if (!m_stale)
        return 0;
    const double dx = static_cast<double>(m_px) - m_syncX, dy = static_cast<double>(m_py) - m_syncY;
    const double turned = std::abs(static_cast<double>(m_angle) - m_syncAngle);
    // The origin's offset plus what the turn moves the farthest point of the body by.
    return (std::sqrt(dx * dx + dy * dy) + turned * m_reach) * (1 + 1e-6) + 1e-6;
}

void SimRobot::flyFree(float h)
{
    // b2Island::Solve for a dynamic body without contacts, forces, gravity or damping (velocity
    // unchanged), its translation and rotation limits, then b2Body::SynchronizeTransform.
    b2Vec2 v(m_vx, m_vy);
    float w = m_w;
    const b2Vec2 translation = h * v;
    if (b2Dot(translation, translation) > b2_maxTranslationSquared) {
        const float ratio = b2_maxTranslation / translation.Length();
        v *= ratio;
    }
    const float rotation = h * w;
    if (rotation * rotation > b2_maxRotationSquared) {
        const float ratio = b2_maxRotation / b2Abs(rotation);
        w *= ratio;
    }
    b2Vec2 c(m_cx, m_cy);
    float a = m_angle;
    c += h * v;
    a += h * w;
    const b2Rot q(a);
    const b2Vec2 p = c - b2Mul(q, box2dBody(m_body)->GetLocalCenter());
    m_cx = c.x;
    m_cy = c.y;
    m_angle = a;
    m_px = p.x;
    m_py = p.y;
    m_qc = q.c;
    m_qs = q.s;
    m_stale = true;
}

void SimRobot::syncBody()
{
    if (!m_stale)
        return;
    // SetTransform(p, a) recomputes the centre of mass as q·lc + p, which for an off-centre body
    // (a carried block) may round to a neighbouring float of the centre the free flight holds.
    // Box2D's next step integrates from that centre, so pick the p (within a few ulps) that
    // reproduces it exactly: then the run stays bit for bit what Box2D alone would have done.
    const b2Vec2 lc = box2dBody(m_body)->GetLocalCenter();
    const b2Rot q(m_angle);
    const float rx = q.c * lc.x - q.s * lc.y, ry = q.s * lc.x + q.c * lc.y;
    auto solve = [](float rotated, float origin, float centre) {
        float p = origin;
        for (int k = 0; k < 8 && rotated + p != centre; ++k)
            p = std::nextafter(p, rotated + p < centre ? std::numeric_limits<float>::infinity() : -std::numeric_limits<float>::infinity());
        return rotated + p == centre ? p : origin;
    };
    box2dBody(m_body)->SetTransform(b2Vec2(solve(rx, m_px, m_cx), solve(ry, m_py, m_cy)), m_angle);
    const float px = m_px, py = m_py;
    readBody();
    // The robot's pose stays the one Box2D's own transform gives (c - q·lc), not the adjusted p.
    m_px = px;
    m_py = py;
}

void SimRobot::readBody()
{
    const b2Transform& xf = box2dBody(m_body)->GetTransform();
    const b2Vec2 c = box2dBody(m_body)->GetWorldCenter();
    m_px = xf.p.x;
    m_py = xf.p.y;
    m_qc = xf.q.c;
    m_qs = xf.q.s;
    m_cx = c.x;
    m_cy = c.y;
    m_angle = box2dBody(m_body)->GetAngle();
    m_stale = false;
    m_syncX = m_px;
    m_syncY = m_py;
    m_syncAngle = m_angle;
}

void SimRobot::afterStep(double dt)
{
    if (std::abs(m_angle) > kWrapAngle) {
        // Keep the float angle small, or its resolution decays as the robot keeps turning.
        syncBody();
        box2dBody(m_body)->SetTransform(box2dBody(m_body)->GetPosition(), static_cast<float>(std::remainder(box2dBody(m_body)->GetAngle(), 2 * std::numbers::pi)));
        readBody();
    }
    m_position = Vec2{m_px, m_py};
    m_heading = std::remainder(static_cast<double>(m_angle), 2 * std::numbers::pi);
    // Box2D already holds the rotation's cosine and sine (float precision: 1e-7, i.e. under a
    // micrometre at the 8 m laser range), so no trigonometry is needed per robot and step.
    m_cos = m_qc;
    m_sin = m_qs;
    const double mx = m_position.x - m_lastPosition.x, my = m_position.y - m_lastPosition.y;
    const double moved = std::sqrt(mx * mx + my * my);
    m_distance += moved;
    const bool commanded = std::abs(m_cmdSpeed) > 0.01;
    m_stalled = commanded && moved < 0.25 * std::abs(m_speed) * dt;
    m_lastPosition = m_position;
    invalidate();
}

} // namespace bebal

namespace bebal {

void SimRobot::teleport(Vec2 position, double heading)
{
    box2dBody(m_body)->SetTransform(b2Vec2(static_cast<float>(position.x), static_cast<float>(position.y)), static_cast<float>(heading));
    box2dBody(m_body)->SetLinearVelocity(b2Vec2(0, 0));
    box2dBody(m_body)->SetAngularVelocity(0);
    box2dBody(m_body)->SetAwake(true);
    m_parked = false;
    readBody();
    m_speed = 0;
    m_turn = 0;
    m_vx = m_vy = m_w = 0;
    const b2Vec2 p = box2dBody(m_body)->GetPosition();
    m_position = Vec2{p.x, p.y};
    m_heading = std::remainder(static_cast<double>(box2dBody(m_body)->GetAngle()), 2 * std::numbers::pi);
    m_cos = std::cos(m_heading);
    m_sin = std::sin(m_heading);
    m_lastPosition = m_position;
    invalidate();
}

} // namespace bebal
