#include "core/sim/simworldreader.h"

#include "core/sim/simrobot.h"
#include "core/sim/world.h"

#include <algorithm>
#include <cmath>

namespace bebal {

SimWorldReader::SimWorldReader(const World& world, std::vector<int> controlled) : m_world(world), m_controlled(std::move(controlled)) {}

double SimWorldReader::time() const { return m_world.time(); }
double SimWorldReader::interval() const { return m_world.interval(); }
double SimWorldReader::width() const { return m_world.scene().size.x; }
double SimWorldReader::height() const { return m_world.scene().size.y; }
int SimWorldReader::robotCount() const { return m_world.robotCount(); }
int SimWorldReader::objectCount() const { return m_world.objectCount(); }
int SimWorldReader::zoneCount() const { return static_cast<int>(m_world.scene().zones.size()); }
int SimWorldReader::blocksDropped() const { return m_world.blocksDropped(); }
int SimWorldReader::blocksHeld() const { return m_world.blocksHeld(); }

WorldRobot SimWorldReader::robot(int index) const
{
    WorldRobot r;
    if (index < 0 || index >= m_world.robotCount())
        return r;
    const SimRobot& robot = m_world.robot(index);
    r.name = robot.spec().name;
    r.pose = {robot.position().x, robot.position().y, robot.heading()};
    r.speed = robot.speed();
    r.distance = robot.distance();
    r.collisions = robot.collisions();
    r.heldObject = robot.held();
    r.gripperOpen = robot.gripperOpen();
    r.controlled = std::find(m_controlled.begin(), m_controlled.end(), index) != m_controlled.end();
    return r;
}

WorldObject SimWorldReader::object(int index) const
{
    WorldObject o;
    if (index < 0 || index >= m_world.objectCount())
        return o;
    const ObjectState& state = m_world.object(index);
    const ObjectSpec& spec = m_world.scene().objects[index];
    o.name = spec.name;
    o.pose = {state.position.x, state.position.y, state.heading};
    o.colour = spec.colour;
    o.movable = spec.movable;
    o.heldBy = state.heldBy;
    o.delivered = m_world.delivered(index);
    return o;
}

WorldZone SimWorldReader::zone(int index) const
{
    WorldZone z;
    if (index < 0 || index >= zoneCount())
        return z;
    const ZoneSpec& spec = m_world.scene().zones[index];
    z.name = spec.name;
    z.pose = {spec.position.x, spec.position.y, spec.heading};
    z.width = spec.size.x;
    z.height = spec.size.y;
    return z;
}

bool SimWorldReader::inZone(int index, double x, double y) const
{
    return index >= 0 && index < zoneCount() && m_world.inZone(index, Vec2{x, y});
}

double SimWorldReader::castWalls(double x, double y, double heading, double maxRange) const
{
    if (!(maxRange > 0))
        return 0;
    return m_world.castWalls(Vec2{x, y}, Vec2{std::cos(heading), std::sin(heading)}, maxRange);
}

} // namespace bebal
