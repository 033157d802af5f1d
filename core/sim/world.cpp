#include "core/sim/world.h"

#include "core/sim/clearancemap.h"
#include "core/sim/raycaster.h"
#include "core/sim/simrobot.h"
#include "core/sim/wallline.h"
#include "core/sim/world_internal.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bebal {

namespace {

/// Tags in b2BodyUserData::pointer: robot i is i + 1, object j is kObjectTag + j, walls 0.
constexpr std::uintptr_t kObjectTag = std::uintptr_t(1) << 24;
std::uintptr_t robotTag(int index) { return static_cast<std::uintptr_t>(index) + 1; }
std::uintptr_t objectTag(int index) { return kObjectTag + static_cast<std::uintptr_t>(index); }
int robotOf(b2Body* body)
{
    const std::uintptr_t tag = body->GetUserData().pointer;
    return tag > 0 && tag < kObjectTag ? static_cast<int>(tag) - 1 : -1;
}
int objectOf(b2Body* body)
{
    const std::uintptr_t tag = body->GetUserData().pointer;
    return tag >= kObjectTag ? static_cast<int>(tag - kObjectTag) : -1;
}

/// Vertices closer than this are one (Box2D welds below half its linear slop, 2.5 mm).
constexpr double kWeld = 0.005;
/// The smallest half extent of a body (m): anything thinner becomes a box this thick.
constexpr double kMinHalf = 0.01;

/// A body outline Box2D accepts and the sensors share: the convex hull of `poly`, with vertices
/// closer than kWeld merged and at most b2_maxPolygonVertices (the vertex whose removal loses
/// the least area goes first). Degenerate outlines (fewer than three distinct points, slivers,
/// non-finite values) become a box of at least kMinHalf around their points. Box2D's own
/// fallback for a polygon it rejects would be a silent 2 × 2 m box.
Polygon physicalPolygon(const Polygon& poly)
{
    std::vector<Vec2> pts;
    for (const Vec2& p : poly.points)
        if (std::isfinite(p.x) && std::isfinite(p.y))
            pts.push_back(p);
    std::vector<Vec2> hull = convexHull(pts);
    for (size_t i = 0; hull.size() >= 3 && i < hull.size();) {
        if ((hull[i] - hull[(i + 1) % hull.size()]).length() < kWeld)
            hull.erase(hull.begin() + static_cast<std::ptrdiff_t>((i + 1) % hull.size()));
        else
            ++i;
    }
    while (hull.size() > static_cast<size_t>(b2_maxPolygonVertices)) {
        size_t cheapest = 0;
        double loss = 1e300;
        for (size_t i = 0, n = hull.size(); i < n; ++i) {
            const double area = (hull[i] - hull[(i + n - 1) % n]).cross(hull[(i + 1) % n] - hull[i]);
            if (area < loss) {
                loss = area;
                cheapest = i;
            }
        }
        hull.erase(hull.begin() + static_cast<std::ptrdiff_t>(cheapest));
    }
    double twiceArea = 0;
    double minEdge = 1e300;
    for (size_t i = 0, n = hull.size(); i < n; ++i) {
        twiceArea += hull[i].cross(hull[(i + 1) % n]);
        minEdge = std::min(minEdge, (hull[(i + 1) % n] - hull[i]).length());
    }
    double maxSpan = 0;
    for (size_t i = 0; i < hull.size(); ++i)
        for (size_t j = i + 1; j < hull.size(); ++j)
            maxSpan = std::max(maxSpan, (hull[i] - hull[j]).length());
    // Thinner than 2 kMinHalf anywhere (area / longest chord bounds the width): a box instead.
    if (hull.size() >= 3 && minEdge >= kWeld && twiceArea / 2 >= maxSpan * 2 * kMinHalf * 0.5)
        return Polygon{hull};
    Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
    for (const Vec2& p : pts) {
        lo = Vec2{std::min(lo.x, p.x), std::min(lo.y, p.y)};
        hi = Vec2{std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
    if (pts.empty())
        lo = hi = Vec2{0, 0};
    const Vec2 c = (lo + hi) / 2;
    const double hx = std::max(kMinHalf, (hi.x - lo.x) / 2), hy = std::max(kMinHalf, (hi.y - lo.y) / 2);
    return Polygon{{c + Vec2{-hx, -hy}, c + Vec2{hx, -hy}, c + Vec2{hx, hy}, c + Vec2{-hx, hy}}};
}

/// The Box2D shape of a physical polygon; `outline` receives the vertices Box2D keeps.
b2PolygonShape polygonShape(const Polygon& poly, Polygon* outline)
{
    b2Vec2 pts[b2_maxPolygonVertices];
    const int n = std::min(static_cast<int>(poly.points.size()), static_cast<int>(b2_maxPolygonVertices));
    for (int i = 0; i < n; ++i)
        pts[i].Set(static_cast<float>(poly.points[static_cast<size_t>(i)].x), static_cast<float>(poly.points[static_cast<size_t>(i)].y));
    b2PolygonShape shape;
    shape.Set(pts, n);
    if (outline) {
        outline->points.clear();
        for (int i = 0; i < shape.m_count; ++i)
            outline->points.push_back(Vec2{shape.m_vertices[i].x, shape.m_vertices[i].y});
    }
    return shape;
}

constexpr float kRobotDensity = 20.0f; // robots (~3 kg) push blocks, not the other way round
constexpr float kObjectDensity = 2.0f;
constexpr float kObjectFriction = 0.4f;

} // namespace

/// Counts collisions: every contact that begins between a robot (or what it carries) and
/// anything else, except the robot touching the block it has just put down.
class ContactCounter : public b2ContactListener {
public:
    explicit ContactCounter(World& world) : m_world(world) {}
    void BeginContact(b2Contact* contact) override
    {
        b2Body* a = contact->GetFixtureA()->GetBody();
        b2Body* b = contact->GetFixtureB()->GetBody();
        count(robotOf(a), objectOf(b));
        count(robotOf(b), objectOf(a));
    }

private:
    void count(int robot, int otherObject)
    {
        if (robot < 0 || (otherObject >= 0 && m_world.justReleased(robot, otherObject)))
            return;
        m_world.robot(robot).addCollision();
    }
    World& m_world;
};

World::World(const Scene& scene, std::uint64_t seed)
    : m_scene(scene), m_physics(std::make_unique<Physics>())
{
    setInterval(scene.intervalSim);
    m_allSensors = scene.allSensors;
    m_wallLine = hasWallLine(scene);
    m_contacts = std::make_unique<ContactCounter>(*this);
    for (const ZoneSpec& z : m_scene.zones) {
        m_zoneCos.push_back(std::cos(z.heading));
        m_zoneSin.push_back(std::sin(z.heading));
    }
    m_physics->world.SetContactListener(m_contacts.get());
    buildWalls();
    for (int i = 0; i < m_scene.robots.size(); ++i) {
        const RobotSpecScene& spec = m_scene.robots[i];
        b2BodyDef def;
        def.type = b2_dynamicBody;
        const bool finitePose = std::isfinite(spec.position.x) && std::isfinite(spec.position.y) && std::isfinite(spec.heading);
        def.position.Set(finitePose ? static_cast<float>(spec.position.x) : 0.0f, finitePose ? static_cast<float>(spec.position.y) : 0.0f);
        def.angle = finitePose ? static_cast<float>(spec.heading) : 0.0f;
        def.userData.pointer = robotTag(i);
        // Not a bullet: continuous collision against the static walls is Box2D's default, and
        // bullet sub-stepping against other dynamic bodies lets a robot squeezed between
        // another and a wall pop through the wall at high speed (tst_world noTunnelling).
        b2Body* body = m_physics->world.CreateBody(&def);
        Polygon outline;
        b2PolygonShape shape = polygonShape(physicalPolygon(spec.shape), &outline);
        m_robotShapes.push_back(std::move(outline));
        b2FixtureDef fixture;
        fixture.shape = &shape;
        fixture.density = kRobotDensity;
        fixture.friction = 0.3f;
        body->CreateFixture(&fixture);
        m_robots.push_back(std::make_unique<SimRobot>(*this, i, spec, physicsBody(body), Random::mix(seed, 0x5E45, static_cast<std::uint64_t>(i))));
    }
    m_physics->heldFixture.assign(m_robots.size(), nullptr);
    buildObjects();
    const size_t bodies = m_robots.size() + m_objects.size();
    m_robotMask.assign(bodies, 0);
    m_objectMask.assign(bodies, 0);
    for (size_t i = 0; i < bodies; ++i)
        (i < m_robots.size() ? m_robotMask : m_objectMask)[i] = 1;
    // The body grid covers the arena and the walls.
    Vec2 lo{-m_scene.size.x / 2, -m_scene.size.y / 2}, hi{m_scene.size.x / 2, m_scene.size.y / 2};
    for (const Segment& s : m_scene.walls) {
        lo = Vec2{std::min({lo.x, s.a.x, s.b.x}), std::min({lo.y, s.a.y, s.b.y})};
        hi = Vec2{std::max({hi.x, s.a.x, s.b.x}), std::max({hi.y, s.a.y, s.b.y})};
    }
    if (!std::isfinite(lo.x) || !std::isfinite(lo.y) || !std::isfinite(hi.x) || !std::isfinite(hi.y))
        lo = Vec2{-12, -12}, hi = Vec2{12, 12};
    m_bodies.setBounds(Vec2{lo.x - 1, lo.y - 1}, Vec2{hi.x + 1, hi.y + 1});
    refreshBodies();
}

World::~World()
{
    m_physics->world.SetContactListener(nullptr);
}

void World::setInterval(double seconds)
{
    m_interval = std::clamp(std::isfinite(seconds) ? seconds : 0.1, 0.001, 1.0);
}

void World::buildWalls()
{
    m_walls = std::make_unique<RayCaster>(m_scene.walls);
    m_wallClearance = ClearanceMap::shared(m_scene.walls);
    if (m_scene.walls.empty())
        return;
    b2BodyDef def;
    b2Body* ground = m_physics->world.CreateBody(&def);
    for (const Segment& s : m_scene.walls) {
        if (!std::isfinite(s.a.x) || !std::isfinite(s.a.y) || !std::isfinite(s.b.x) || !std::isfinite(s.b.y))
            continue;
        const b2Vec2 a(static_cast<float>(s.a.x), static_cast<float>(s.a.y));
        const b2Vec2 b(static_cast<float>(s.b.x), static_cast<float>(s.b.y));
        if (b2DistanceSquared(a, b) < 1e-8f)
            continue;
        b2EdgeShape edge;
        edge.SetTwoSided(a, b);
        b2FixtureDef fixture;
        fixture.shape = &edge;
        fixture.friction = 0.3f;
        ground->CreateFixture(&fixture);
    }
}

void World::buildObjects()
{
    for (int i = 0; i < m_scene.objects.size(); ++i) {
        const ObjectSpec& o = m_scene.objects[i];
        b2BodyDef def;
        def.type = b2_dynamicBody;
        def.position.Set(static_cast<float>(o.position.x), static_cast<float>(o.position.y));
        def.angle = static_cast<float>(o.heading);
        def.userData.pointer = objectTag(i);
        // Top-down: no gravity, so floor friction is modelled as damping.
        def.linearDamping = 6.0f;
        def.angularDamping = 6.0f;
        b2Body* body = m_physics->world.CreateBody(&def);
        Polygon outline;
        b2PolygonShape shape = polygonShape(physicalPolygon(o.shape), &outline);
        m_objectShapes.push_back(std::move(outline));
        b2FixtureDef fixture;
        fixture.shape = &shape;
        fixture.density = kObjectDensity;
        fixture.friction = kObjectFriction;
        body->CreateFixture(&fixture);
        m_physics->objectBodies.push_back(body);
        m_objects.push_back(ObjectState{o.position, o.heading, -1, false, inAnyZone(o.position)});
    }
    m_heldOffset.assign(m_objects.size(), Vec2{0, 0});
    m_heldAngle.assign(m_objects.size(), 0);
    m_releasedBy.assign(m_objects.size(), -1);
    m_releasedAt.assign(m_objects.size(), 0);
}

void World::refreshBodies()
{
    const int robots = robotCount();
    const size_t count = static_cast<size_t>(robots + objectCount());
    m_bodies.begin(static_cast<int>(count));
    if (m_placed.size() != count)
        m_placed.assign(count, Placed{Vec2{std::nan(""), 0}, 0});
    Vec2 v[BodyGrid::kMaxVertices];
    auto place = [&](int index, const Polygon& shape, Vec2 pos, double heading, const double* cosSin) {
        // Bodies at rest (most blocks, most of the time) keep their outline from the last step.
        Placed& last = m_placed[static_cast<size_t>(index)];
        if (last.position == pos && last.heading == heading)
            return;
        last = Placed{pos, heading};
        const double c = cosSin ? cosSin[0] : std::cos(heading), s = cosSin ? cosSin[1] : std::sin(heading);
        const int n = std::min<int>(static_cast<int>(shape.points.size()), BodyGrid::kMaxVertices);
        for (int k = 0; k < n; ++k) {
            const Vec2 p = shape.points[static_cast<size_t>(k)];
            v[k] = Vec2{pos.x + c * p.x - s * p.y, pos.y + s * p.x + c * p.y};
        }
        m_bodies.set(index, v, n, true);
    };
    for (int i = 0; i < robots; ++i) {
        const SimRobot& r = *m_robots[static_cast<size_t>(i)];
        const double cosSin[2] = {r.cosHeading(), r.sinHeading()};
        place(i, m_robotShapes[static_cast<size_t>(i)], r.position(), r.heading(), cosSin);
    }
    // Carried objects stay visible to everyone but their holder (castBodies skips those).
    for (int i = 0; i < objectCount(); ++i) {
        const ObjectState& o = m_objects[static_cast<size_t>(i)];
        place(robots + i, m_objectShapes[static_cast<size_t>(i)], o.position, o.heading, nullptr);
    }
    m_bodies.end();
}

void World::invalidateSensors()
{
    for (auto& r : m_robots)
        r->invalidate();
}

/// Room (m) kept between a free-flying body and anything else: Box2D's contacts act from
/// 2 b2_polygonRadius (2 cm) apart.
constexpr double kFreeMargin = 0.05;
/// A parked robot's Box2D body is brought to its pose once it has drifted this far (m), so that
/// the room its clearance needs stays small.
constexpr double kResyncDrift = 0.25;

int World::markFree(float h)
{
    // A contact Box2D still holds as touching must be ended by Box2D, or the next touch would not
    // count as a collision; so a robot that touches anything is stepped by Box2D.
    double maxSweep = 0;
    for (const auto& r : m_robots)
        maxSweep = std::max(maxSweep, r->sweep(h));
    bool blocksAtRest = true;
    const int robots = robotCount();
    for (size_t i = 0; i < m_objects.size(); ++i) {
        const b2Body* b = m_physics->objectBodies[i];
        if (m_objects[i].heldBy >= 0 || !b->IsAwake())
            continue;
        blocksAtRest = false;
        // A block moves as it was moving or as it is pushed; twice its own sweep covers the first,
        // the robots' sweeps the second. (Should a block hit by a robot squeezing it fly faster,
        // it meets the free robot one step late: the robot is then not clear and Box2D separates
        // them, counting the collision.)
        const b2Vec2 v = b->GetLinearVelocity();
        const double lever = m_bodies.radius(robots + static_cast<int>(i));
        const double sweep = h * (std::hypot(static_cast<double>(v.x), static_cast<double>(v.y)) + std::abs(static_cast<double>(b->GetAngularVelocity())) * lever);
        maxSweep = std::max(maxSweep, 2 * sweep);
    }
    int free = 0;
    for (const auto& r : m_robots) {
        r->setFree(false, false);
        if (r->touching())
            continue;
        // The robot after this step must be clear; so must its Box2D body where it was last
        // synced if Box2D steps beside it (else the body is synced first).
        const double needed = r->reach() + r->sweep(h) + kFreeMargin;
        const double walls = m_wallClearance->lowerBound(r->position());
        if (!(walls > needed))
            continue;
        // Every other body may move by up to maxSweep towards this one.
        const double room = needed + maxSweep;
        const double drift = r->drift();
        const double roomDrifted = drift <= kResyncDrift ? room + drift : room;
        const int held = r->held() >= 0 ? robots + r->held() : -1;
        const double bodies = m_bodies.clearance(r->position(), roomDrifted + 1e-3, r->index(), held);
        if (!(bodies > room))
            continue;
        const bool driftClear = drift == 0 || (drift <= kResyncDrift && walls > needed + drift && bodies > roomDrifted);
        r->setFree(true, !driftClear);
        ++free;
    }
    // Everything flies free (and Box2D need not step at all) only when every block is at rest too;
    // the stale bodies then do not matter.
    return free == robots && blocksAtRest ? -1 : free;
}

void World::step()
{
    const float h = static_cast<float>(m_interval);
    for (auto& r : m_robots)
        r->applyDrive(m_interval);
    const int free = m_freeFlight ? markFree(h) : 0;
    const bool allFree = free < 0;
    if (allFree) {
        for (auto& r : m_robots)
            r->flyFree(h);
        m_freeRobotSteps += robotCount();
    } else {
        // Robots clear of everything fly free beside Box2D (setPerRobotFreeFlight(false) turns
        // that off); the others, and every block, are stepped by Box2D.
        const bool perRobot = m_perRobot && free > 0;
        for (auto& r : m_robots) {
            if (perRobot && r->isFree())
                r->park(r->needsResync());
            else
                r->prepareBox2D();
        }
        m_physics->world.SetContinuousPhysics(m_continuous);
        // Robot velocities are set every step, so few solver iterations suffice.
        m_physics->world.Step(h, 4, 2);
        ++m_box2dSteps;
        for (auto& r : m_robots) {
            if (perRobot && r->isFree()) {
                r->flyFree(h);
                ++m_freeRobotSteps;
            } else {
                r->readBody();
            }
        }
    }
    m_time += m_interval;
    ++m_steps;
    for (auto& r : m_robots)
        r->afterStep(m_interval);
    if (!allFree) {
        for (size_t i = 0; i < m_objects.size(); ++i) {
            if (m_objects[i].heldBy >= 0)
                continue;
            const b2Body* b = m_physics->objectBodies[i];
            m_objects[i].position = Vec2{b->GetPosition().x, b->GetPosition().y};
            m_objects[i].heading = b->GetAngle();
        }
    }
    updateHeld();
    refreshBodies();
    if (m_allSensors)
        for (auto& r : m_robots)
            r->computeAllSensors();
}

void World::syncBodies()
{
    for (auto& r : m_robots)
        r->syncBody();
}

double World::wallClearance(Vec2 p) const
{
    return m_wallClearance->lowerBound(p);
}

void World::updateHeld()
{
    for (size_t i = 0; i < m_objects.size(); ++i) {
        ObjectState& o = m_objects[i];
        if (o.heldBy < 0)
            continue;
        const SimRobot& r = *m_robots[static_cast<size_t>(o.heldBy)];
        o.position = r.toWorld(m_heldOffset[i]);
        o.heading = std::remainder(r.heading() + m_heldAngle[i], 2 * std::numbers::pi);
    }
}

bool World::tryGrasp(int robot)
{
    SimRobot& r = *m_robots[static_cast<size_t>(robot)];
    if (r.held() >= 0 || !r.spec().gripper.present)
        return false;
    const GripperSpec& g = r.spec().gripper;
    const double c = std::cos(r.heading()), s = std::sin(r.heading());
    int best = -1;
    double bestDistance = 1e300;
    Vec2 bestLocal{0, 0};
    for (size_t i = 0; i < m_objects.size(); ++i) {
        const ObjectState& o = m_objects[i];
        if (o.heldBy >= 0)
            continue;
        const double dx = o.position.x - r.position().x, dy = o.position.y - r.position().y;
        const Vec2 local{c * dx + s * dy, -s * dx + c * dy};
        const double lx = local.x - g.origin.x, ly = local.y - g.origin.y;
        // Only an object between the paddles is grasped.
        if (lx < -0.05 || lx > g.reach || std::abs(ly) > g.width / 2)
            continue;
        if (lx < bestDistance) {
            bestDistance = lx;
            best = static_cast<int>(i);
            bestLocal = local;
        }
    }
    if (best < 0)
        return false;
    const auto k = static_cast<size_t>(best);
    ObjectState& o = m_objects[k];
    o.heldBy = robot;
    o.droppedInZone = false;
    m_heldOffset[k] = bestLocal;
    m_heldAngle[k] = o.heading - r.heading();
    m_physics->objectBodies[k]->SetEnabled(false);
    // The carried object becomes part of the robot's body, so it meets walls and robots as the
    // robot does instead of passing through them (and being put down on the far side).
    const double ca = std::cos(m_heldAngle[k]), sa = std::sin(m_heldAngle[k]);
    b2Vec2 carried[b2_maxPolygonVertices];
    const int n = std::min(static_cast<int>(m_objectShapes[k].points.size()), static_cast<int>(b2_maxPolygonVertices));
    for (int i = 0; i < n; ++i) {
        const Vec2 p = m_objectShapes[k].points[static_cast<size_t>(i)];
        carried[i].Set(static_cast<float>(bestLocal.x + ca * p.x - sa * p.y), static_cast<float>(bestLocal.y + sa * p.x + ca * p.y));
    }
    b2PolygonShape shape;
    shape.Set(carried, n);
    b2FixtureDef fixture;
    fixture.shape = &shape;
    fixture.density = kObjectDensity;
    fixture.friction = kObjectFriction;
    r.syncBody();
    m_physics->heldFixture[static_cast<size_t>(robot)] = box2dBody(r.body())->CreateFixture(&fixture);
    r.readBody(); // the centre of mass moved
    r.updateReach();
    r.setHeld(best);
    updateHeld();
    refreshBodies();
    invalidateSensors();
    return true;
}

void World::release(int robot)
{
    SimRobot& r = *m_robots[static_cast<size_t>(robot)];
    const int held = r.held();
    if (held < 0)
        return;
    const auto k = static_cast<size_t>(held);
    if (b2Fixture*& f = m_physics->heldFixture[static_cast<size_t>(robot)]) {
        r.syncBody();
        box2dBody(r.body())->DestroyFixture(f);
        f = nullptr;
        r.readBody(); // the centre of mass moved
        r.updateReach();
    }
    ObjectState& o = m_objects[k];
    b2Body* body = m_physics->objectBodies[k];
    body->SetTransform(b2Vec2(static_cast<float>(o.position.x), static_cast<float>(o.position.y)), static_cast<float>(o.heading));
    body->SetLinearVelocity(b2Vec2(0, 0));
    body->SetAngularVelocity(0);
    body->SetEnabled(true);
    o.position = Vec2{body->GetPosition().x, body->GetPosition().y};
    o.heading = body->GetAngle();
    o.heldBy = -1;
    o.droppedInZone = !o.startedInZone && inAnyZone(o.position);
    m_releasedBy[k] = robot;
    m_releasedAt[k] = m_steps;
    r.setHeld(-1);
    refreshBodies();
    invalidateSensors();
}

bool World::justReleased(int robot, int object) const
{
    const auto k = static_cast<size_t>(object);
    return k < m_releasedBy.size() && m_releasedBy[k] == robot && m_steps - m_releasedAt[k] <= 1;
}

double World::castBodies(Vec2 origin, Vec2 dir, double maxRange, int selfRobot, int* body) const
{
    const int held = selfRobot >= 0 && selfRobot < robotCount() ? m_robots[static_cast<size_t>(selfRobot)]->held() : -1;
    return m_bodies.cast(origin, dir, maxRange, selfRobot, body, nullptr, held >= 0 ? robotCount() + held : -1);
}

RayHit World::cast(Vec2 origin, Vec2 dir, double maxRange, int selfRobot, bool seeRobots, bool seeObjects) const
{
    RayHit hit;
    hit.distance = m_walls->cast(origin, dir, maxRange);
    if (!seeRobots && !seeObjects)
        return hit;
    const std::vector<char>* filter = seeRobots && seeObjects ? nullptr : seeRobots ? &m_robotMask : &m_objectMask;
    const int held = selfRobot >= 0 && selfRobot < robotCount() ? m_robots[static_cast<size_t>(selfRobot)]->held() : -1;
    int body = -1;
    const double d = m_bodies.cast(origin, dir, hit.distance, selfRobot, &body, filter, held >= 0 ? robotCount() + held : -1);
    if (body >= 0 && d < hit.distance) {
        hit.distance = d;
        if (body < robotCount())
            hit.robot = body;
        else
            hit.object = body - robotCount();
    }
    return hit;
}

double World::castWalls(Vec2 origin, Vec2 dir, double maxRange, double clear) const
{
    return m_walls->castBeyond(origin, dir, maxRange, clear);
}

bool World::inZone(int zone, Vec2 p) const
{
    if (zone < 0 || zone >= m_scene.zones.size())
        return false;
    const ZoneSpec& z = m_scene.zones[zone];
    const double c = m_zoneCos[static_cast<size_t>(zone)], s = m_zoneSin[static_cast<size_t>(zone)];
    const double dx = p.x - z.position.x, dy = p.y - z.position.y;
    const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
    return std::abs(lx) <= z.size.x / 2 && std::abs(ly) <= z.size.y / 2;
}

bool World::inAnyZone(Vec2 p) const
{
    for (int z = 0; z < m_scene.zones.size(); ++z)
        if (inZone(z, p))
            return true;
    return false;
}

bool World::delivered(int index) const
{
    if (index < 0 || index >= objectCount())
        return false;
    if (m_wallLine) { // a zone with bebal_wall_line: core/sim/wallline.h
        deliveredObjects(m_scene, m_objects, m_delivered);
        return m_delivered[static_cast<size_t>(index)] != 0;
    }
    const ObjectState& o = m_objects[static_cast<size_t>(index)];
    // droppedInZone is never set for a block that started in a zone (see release()).
    return o.heldBy < 0 && o.droppedInZone && inAnyZone(o.position);
}

int World::blocksDropped() const
{
    if (m_wallLine) {
        deliveredObjects(m_scene, m_objects, m_delivered);
        return static_cast<int>(std::count(m_delivered.begin(), m_delivered.end(), char{1}));
    }
    int n = 0;
    for (int i = 0; i < objectCount(); ++i)
        n += delivered(i) ? 1 : 0;
    return n;
}

int World::blocksHeld() const
{
    return static_cast<int>(std::count_if(m_objects.begin(), m_objects.end(), [](const ObjectState& o) { return o.heldBy >= 0; }));
}

} // namespace bebal

namespace bebal {

void World::moveRobot(int index, Vec2 position, double heading)
{
    if (index < 0 || index >= robotCount() || !std::isfinite(position.x) || !std::isfinite(position.y) || !std::isfinite(heading))
        return;
    m_robots[static_cast<size_t>(index)]->teleport(position, heading);
    updateHeld();
    refreshBodies();
    // The other robots' sensors see the moved body.
    for (auto& r : m_robots)
        r->invalidate();
}

bool World::moveObject(int index, Vec2 position, double heading)
{
    if (index < 0 || index >= objectCount() || !std::isfinite(position.x) || !std::isfinite(position.y) || !std::isfinite(heading))
        return false;
    ObjectState& o = m_objects[static_cast<size_t>(index)];
    if (o.heldBy >= 0)
        return false;
    b2Body* body = m_physics->objectBodies[static_cast<size_t>(index)];
    body->SetTransform(b2Vec2(static_cast<float>(position.x), static_cast<float>(position.y)), static_cast<float>(heading));
    body->SetLinearVelocity(b2Vec2(0, 0));
    body->SetAngularVelocity(0);
    body->SetAwake(true);
    // Box2D stores floats: report what the body holds so snapshots and the next step agree.
    o.position = Vec2{body->GetPosition().x, body->GetPosition().y};
    o.heading = body->GetAngle();
    o.droppedInZone = false;
    refreshBodies();
    for (auto& r : m_robots)
        r->invalidate();
    return true;
}

bool World::box2dTimersAreFree()
{
    // Honest only if it looks where the timers run: inside the library's b2World::Step. A busy
    // step (200 overlapping boxes, far over a microsecond) shows real timers in its profile.
    b2World world(b2Vec2(0, 0));
    b2PolygonShape box;
    box.SetAsBox(0.5f, 0.5f);
    for (int i = 0; i < 200; ++i) {
        b2BodyDef def;
        def.type = b2_dynamicBody;
        def.position.Set(0.01f * static_cast<float>(i % 10), 0.01f * static_cast<float>(i / 10));
        world.CreateBody(&def)->CreateFixture(&box, 1.0f);
    }
    world.Step(0.1f, 8, 3);
    const b2Profile& p = world.GetProfile();
    return p.step == 0.0f && p.collide == 0.0f && p.solve == 0.0f && p.broadphase == 0.0f;
}

} // namespace bebal

#if BEBAL_BOX2D_TIMERS_REPLACED
#include "core/sim/box2dtimerreplacement.h"
#endif

#if BEBAL_BOX2D_TOI_REPLACED
#include "core/sim/box2dtoireplacement.h"
#endif

namespace bebal {

bool World::box2dTimersReplaced() { return BEBAL_BOX2D_TIMERS_REPLACED != 0; }
bool World::box2dToiShortcutReplaced() { return BEBAL_BOX2D_TOI_REPLACED != 0; }

bool World::box2dToiShortcutWorks()
{
#if BEBAL_BOX2D_TOI_REPLACED
    return box2dtoi::selfTest();
#else
    return false;
#endif
}

void World::setToiShortcut(bool on)
{
#if BEBAL_BOX2D_TOI_REPLACED
    box2dtoi::enabled = on;
#else
    (void)on;
#endif
}

std::pair<long long, long long> World::toiCalls()
{
#if BEBAL_BOX2D_TOI_REPLACED
    return {box2dtoi::shortcutCalls, box2dtoi::libraryCalls};
#else
    return {0, 0};
#endif
}

} // namespace bebal
