#include "core/sim/world.h"

#include "core/sim/raycaster.h"
#include "core/sim/simrobot.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>

namespace bebal {

namespace {

/// Tags stored in b2BodyUserData::pointer: robot index + 1 for robots, 0 otherwise.
std::uintptr_t robotTag(int index) { return static_cast<std::uintptr_t>(index) + 1; }
int robotOf(b2Body* body) { return static_cast<int>(body->GetUserData().pointer) - 1; }

b2PolygonShape polygonShape(const Polygon& poly)
{
    b2PolygonShape shape;
    std::vector<b2Vec2> pts;
    for (const Vec2& p : poly.points)
        pts.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
    if (pts.size() >= 3 && pts.size() <= static_cast<size_t>(b2_maxPolygonVertices)) {
        shape.Set(pts.data(), static_cast<int32>(pts.size()));
        if (shape.m_count >= 3)
            return shape;
    }
    // Too many vertices or degenerate: use the bounding box.
    double minX = 1e300, minY = 1e300, maxX = -1e300, maxY = -1e300;
    for (const Vec2& p : poly.points) {
        minX = std::min(minX, p.x);
        maxX = std::max(maxX, p.x);
        minY = std::min(minY, p.y);
        maxY = std::max(maxY, p.y);
    }
    const float hx = static_cast<float>(std::max(0.01, (maxX - minX) / 2));
    const float hy = static_cast<float>(std::max(0.01, (maxY - minY) / 2));
    shape.SetAsBox(hx, hy, b2Vec2(static_cast<float>((maxX + minX) / 2), static_cast<float>((maxY + minY) / 2)), 0);
    return shape;
}

} // namespace

/// Counts collisions: every contact that begins between a robot and anything else.
class ContactCounter : public b2ContactListener {
public:
    explicit ContactCounter(World& world) : m_world(world) {}
    void BeginContact(b2Contact* contact) override
    {
        const int a = robotOf(contact->GetFixtureA()->GetBody());
        const int b = robotOf(contact->GetFixtureB()->GetBody());
        if (a >= 0)
            m_world.robot(a).addCollision();
        if (b >= 0)
            m_world.robot(b).addCollision();
    }

private:
    World& m_world;
};

World::World(const Scene& scene, std::uint64_t seed)
    : m_scene(scene), m_physics(std::make_unique<b2World>(b2Vec2(0, 0))), m_interval(scene.intervalSim)
{
    m_contacts = std::make_unique<ContactCounter>(*this);
    m_physics->SetContactListener(m_contacts.get());
    buildWalls();
    for (int i = 0; i < m_scene.robots.size(); ++i) {
        const RobotSpecScene& spec = m_scene.robots[i];
        b2BodyDef def;
        def.type = b2_dynamicBody;
        def.position.Set(static_cast<float>(spec.position.x), static_cast<float>(spec.position.y));
        def.angle = static_cast<float>(spec.heading);
        def.userData.pointer = robotTag(i);
        b2Body* body = m_physics->CreateBody(&def);
        b2PolygonShape shape = polygonShape(spec.shape);
        b2FixtureDef fixture;
        fixture.shape = &shape;
        fixture.density = 20.0f; // robots (~3 kg) push blocks, not the other way round
        fixture.friction = 0.3f;
        body->CreateFixture(&fixture);
        m_robots.push_back(std::make_unique<SimRobot>(*this, i, spec, body, Random::mix(seed, 0x5E45, static_cast<std::uint64_t>(i))));
    }
    buildObjects();
    // The body grid covers the arena and the walls.
    Vec2 lo{-m_scene.size.x / 2, -m_scene.size.y / 2}, hi{m_scene.size.x / 2, m_scene.size.y / 2};
    for (const Segment& s : m_scene.walls) {
        lo = Vec2{std::min({lo.x, s.a.x, s.b.x}), std::min({lo.y, s.a.y, s.b.y})};
        hi = Vec2{std::max({hi.x, s.a.x, s.b.x}), std::max({hi.y, s.a.y, s.b.y})};
    }
    m_bodies.setBounds(Vec2{lo.x - 1, lo.y - 1}, Vec2{hi.x + 1, hi.y + 1});
    refreshBodies();
}

World::~World()
{
    m_physics->SetContactListener(nullptr);
}

void World::setInterval(double seconds)
{
    m_interval = std::clamp(std::isfinite(seconds) ? seconds : 0.1, 0.001, 1.0);
}

void World::buildWalls()
{
    m_walls = std::make_unique<RayCaster>(m_scene.walls);
    if (m_scene.walls.empty())
        return;
    b2BodyDef def;
    b2Body* ground = m_physics->CreateBody(&def);
    for (const Segment& s : m_scene.walls) {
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
    for (const ObjectSpec& o : m_scene.objects) {
        b2BodyDef def;
        def.type = b2_dynamicBody;
        def.position.Set(static_cast<float>(o.position.x), static_cast<float>(o.position.y));
        def.angle = static_cast<float>(o.heading);
        // Top-down: no gravity, so floor friction is modelled as damping.
        def.linearDamping = 6.0f;
        def.angularDamping = 6.0f;
        b2Body* body = m_physics->CreateBody(&def);
        b2PolygonShape shape = polygonShape(o.shape);
        b2FixtureDef fixture;
        fixture.shape = &shape;
        fixture.density = 2.0f;
        fixture.friction = 0.4f;
        body->CreateFixture(&fixture);
        m_objectBodies.push_back(body);
        m_objects.push_back(ObjectState{o.position, o.heading, -1, false});
    }
    m_heldOffset.assign(m_objects.size(), Vec2{0, 0});
    m_heldAngle.assign(m_objects.size(), 0);
}

void World::refreshBodies()
{
    const int robots = robotCount();
    m_bodies.begin(robots + objectCount());
    Vec2 v[BodyGrid::kMaxVertices];
    auto place = [&](int index, const Polygon& shape, Vec2 pos, double heading, bool enabled) {
        const double c = std::cos(heading), s = std::sin(heading);
        const int n = std::min<int>(static_cast<int>(shape.points.size()), BodyGrid::kMaxVertices);
        for (int k = 0; k < n; ++k) {
            const Vec2 p = shape.points[static_cast<size_t>(k)];
            v[k] = Vec2{pos.x + c * p.x - s * p.y, pos.y + s * p.x + c * p.y};
        }
        m_bodies.set(index, v, n, enabled);
    };
    for (int i = 0; i < robots; ++i) {
        const SimRobot& r = *m_robots[static_cast<size_t>(i)];
        place(i, r.spec().shape, r.position(), r.heading(), true);
    }
    for (int i = 0; i < objectCount(); ++i) {
        const ObjectState& o = m_objects[static_cast<size_t>(i)];
        place(robots + i, m_scene.objects[i].shape, o.position, o.heading, o.heldBy < 0);
    }
    m_bodies.end();
}

void World::step()
{
    for (auto& r : m_robots)
        r->applyDrive(m_interval);
    m_physics->Step(static_cast<float>(m_interval), 8, 3);
    m_time += m_interval;
    ++m_steps;
    for (auto& r : m_robots)
        r->afterStep(m_interval);
    for (size_t i = 0; i < m_objects.size(); ++i) {
        if (m_objects[i].heldBy >= 0)
            continue;
        const b2Body* b = m_objectBodies[i];
        m_objects[i].position = Vec2{b->GetPosition().x, b->GetPosition().y};
        m_objects[i].heading = b->GetAngle();
    }
    updateHeld();
    refreshBodies();
}

void World::updateHeld()
{
    for (size_t i = 0; i < m_objects.size(); ++i) {
        ObjectState& o = m_objects[i];
        if (o.heldBy < 0)
            continue;
        const SimRobot& r = *m_robots[static_cast<size_t>(o.heldBy)];
        o.position = r.toWorld(m_heldOffset[i]);
        o.heading = r.heading() + m_heldAngle[i];
    }
}

bool World::tryGrasp(int robot)
{
    SimRobot& r = *m_robots[static_cast<size_t>(robot)];
    if (r.held() >= 0)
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
    ObjectState& o = m_objects[static_cast<size_t>(best)];
    o.heldBy = robot;
    o.droppedInZone = false;
    m_heldOffset[static_cast<size_t>(best)] = bestLocal;
    m_heldAngle[static_cast<size_t>(best)] = o.heading - r.heading();
    m_objectBodies[static_cast<size_t>(best)]->SetEnabled(false);
    r.setHeld(best);
    refreshBodies();
    return true;
}

void World::release(int robot)
{
    SimRobot& r = *m_robots[static_cast<size_t>(robot)];
    const int held = r.held();
    if (held < 0)
        return;
    ObjectState& o = m_objects[static_cast<size_t>(held)];
    b2Body* body = m_objectBodies[static_cast<size_t>(held)];
    body->SetTransform(b2Vec2(static_cast<float>(o.position.x), static_cast<float>(o.position.y)), static_cast<float>(o.heading));
    body->SetLinearVelocity(b2Vec2(0, 0));
    body->SetAngularVelocity(0);
    body->SetEnabled(true);
    o.heldBy = -1;
    o.droppedInZone = inAnyZone(o.position);
    r.setHeld(-1);
    refreshBodies();
}

RayHit World::cast(Vec2 origin, Vec2 dir, double maxRange, int selfRobot, bool seeRobots, bool seeObjects) const
{
    RayHit hit;
    hit.distance = m_walls->cast(origin, dir, maxRange);
    if (!seeRobots && !seeObjects)
        return hit;
    int body = -1;
    const double d = m_bodies.cast(origin, dir, hit.distance, selfRobot, &body);
    if (body >= 0 && d < hit.distance) {
        const bool isRobot = body < robotCount();
        if ((isRobot && seeRobots) || (!isRobot && seeObjects)) {
            hit.distance = d;
            if (isRobot)
                hit.robot = body;
            else
                hit.object = body - robotCount();
        }
    }
    return hit;
}

double World::castWalls(Vec2 origin, Vec2 dir, double maxRange) const
{
    return m_walls->cast(origin, dir, maxRange);
}

bool World::inZone(int zone, Vec2 p) const
{
    if (zone < 0 || zone >= m_scene.zones.size())
        return false;
    const ZoneSpec& z = m_scene.zones[zone];
    const double c = std::cos(z.heading), s = std::sin(z.heading);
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

int World::blocksDropped() const
{
    return static_cast<int>(std::count_if(m_objects.begin(), m_objects.end(), [](const ObjectState& o) { return o.heldBy < 0 && o.droppedInZone; }));
}

int World::blocksHeld() const
{
    return static_cast<int>(std::count_if(m_objects.begin(), m_objects.end(), [](const ObjectState& o) { return o.heldBy >= 0; }));
}

} // namespace bebal
