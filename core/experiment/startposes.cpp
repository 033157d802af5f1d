#include "core/experiment/startposes.h"

#include "core/formats/worldfile.h"
#include "core/sim/scene.h"

#include <QSet>

#include <cmath>
#include <functional>
#include <limits>
#include <optional>

namespace bebal {

namespace {

Polygon placed(const Polygon& local, Vec2 at, double heading)
{
    Polygon out;
    out.points.reserve(local.points.size());
    for (const Vec2& p : local.points)
        out.points.push_back(at + p.rotated(heading));
    return out;
}

bool segmentsCross(Vec2 a, Vec2 b, Vec2 c, Vec2 d)
{
    const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
    const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
    return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

/// Even-odd test: inside a simple closed polygon.
bool insidePolygon(Vec2 p, const Polygon& poly)
{
    bool in = false;
    const std::size_t n = poly.points.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const Vec2 a = poly.points[i], b = poly.points[j];
        if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
            in = !in;
    }
    return n >= 3 && in;
}

/// Inside the solid part of a map: its loops have the obstacle on their left (MapGeometry), so
/// the first loop edge a ray from `p` meets tells which side `p` is on.
bool insideLoops(Vec2 p, const std::vector<const Polygon*>& loops)
{
    double nearest = std::numeric_limits<double>::infinity();
    bool solid = false;
    for (const Polygon* loop : loops) {
        const std::size_t n = loop->points.size();
        for (std::size_t i = 0; i < n; ++i) {
            const Vec2 a = loop->points[i], b = loop->points[(i + 1) % n];
            if ((a.y > p.y) == (b.y > p.y))
                continue;
            const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
            if (x <= p.x || x - p.x >= nearest)
                continue;
            nearest = x - p.x;
            solid = cross(b - a, p - a) > 0;
        }
    }
    return solid;
}

bool edgesCross(const Polygon& a, const Polygon& b)
{
    const std::size_t n = a.points.size(), m = b.points.size();
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < m; ++j)
            if (segmentsCross(a.points[i], a.points[(i + 1) % n], b.points[j], b.points[(j + 1) % m]))
                return true;
    return false;
}

/// Two polygons share area: an edge crossing, or one inside the other.
bool overlap(const Polygon& a, const Polygon& b)
{
    if (a.points.empty() || b.points.empty())
        return false;
    return edgesCross(a, b) || insidePolygon(a.points.front(), b) || insidePolygon(b.points.front(), a);
}

double reach(const Polygon& p, Vec2 centre)
{
    double r = 0;
    for (const Vec2& v : p.points)
        r = std::max(r, (v - centre).length());
    return r;
}

/// The `pose` property of the robot's block in the world file, else the block.
std::optional<Diagnostic> poseAt(const WorldFile* world, const RobotSpecScene& robot)
{
    if (!world)
        return std::nullopt;
    std::optional<Diagnostic> found;
    std::function<void(const WorldEntity&)> walk = [&](const WorldEntity& e) {
        if (found)
            return;
        if (e.file == robot.file && e.line == robot.line && e.baseType() == QStringLiteral("position")) {
            const WorldProperty* pose = e.property(QStringLiteral("pose"));
            found = pose ? Diagnostic{pose->file, pose->line, pose->column, {}, Diagnostic::Severity::Warning}
                         : Diagnostic{e.file, e.line, e.column, {}, Diagnostic::Severity::Warning};
            return;
        }
        for (const WorldEntity& c : e.children)
            walk(c);
    };
    walk(world->root());
    return found;
}

QString point(Vec2 p) { return QStringLiteral("(%1, %2)").arg(p.x, 0, 'f', 2).arg(p.y, 0, 'f', 2); }

} // namespace

Diagnostics checkStartPoses(const Scene& scene, const WorldFile* world)
{
    Diagnostics out;
    QSet<QString> maps;
    QHash<QString, QString> bitmapOf;
    for (const BitmapSpec& b : scene.bitmaps) {
        maps.insert(b.model);
        bitmapOf.insert(b.model, b.path);
    }
    // A map's loops are judged together (a room is a hole in a dark region); any other wall
    // polygon on its own.
    QHash<QString, std::vector<const Polygon*>> mapLoops;
    for (std::size_t i = 0; i < scene.wallPolygons.size(); ++i) {
        const QString owner = scene.wallOwners.value(static_cast<qsizetype>(i));
        if (maps.contains(owner))
            mapLoops[owner].push_back(&scene.wallPolygons[i]);
    }
    std::vector<Polygon> robots;
    for (const RobotSpecScene& r : scene.robots)
        robots.push_back(placed(r.shape, r.position, r.heading));

    for (qsizetype k = 0; k < scene.robots.size(); ++k) {
        const RobotSpecScene& r = scene.robots[k];
        const Polygon& body = robots[static_cast<std::size_t>(k)];
        if (body.points.size() < 3 || !std::isfinite(r.position.x) || !std::isfinite(r.position.y))
            continue;
        const double radius = reach(body, r.position);
        QString obstacle;
        for (std::size_t i = 0; i < scene.wallPolygons.size() && obstacle.isEmpty(); ++i) {
            const QString owner = scene.wallOwners.value(static_cast<qsizetype>(i));
            const Polygon& wall = scene.wallPolygons[i];
            const bool isMap = maps.contains(owner);
            const bool hit = isMap ? edgesCross(body, wall) || insideLoops(r.position, mapLoops.value(owner)) : overlap(body, wall);
            if (!hit)
                continue;
            obstacle = isMap ? QStringLiteral("the map '%1' (a dark part of %2)").arg(owner, bitmapOf.value(owner))
                             : owner.isEmpty() ? QStringLiteral("a wall") : QStringLiteral("the wall '%1'").arg(owner);
        }
        for (const ObjectSpec& o : scene.objects) {
            if (!obstacle.isEmpty())
                break;
            if ((o.position - r.position).length() > radius + o.radius)
                continue;
            if (overlap(body, placed(o.shape, o.position, o.heading)))
                obstacle = QStringLiteral("the block '%1' at %2").arg(o.name, point(o.position));
        }
        for (qsizetype j = 0; j < k && obstacle.isEmpty(); ++j)
            if (overlap(body, robots[static_cast<std::size_t>(j)]))
                obstacle = QStringLiteral("the robot '%1'").arg(scene.robots[j].name);
        if (obstacle.isEmpty())
            continue;
        Diagnostic d = poseAt(world, r).value_or(Diagnostic{r.file, r.line, 0, {}, Diagnostic::Severity::Warning});
        d.message = QStringLiteral("robot '%1' starts inside %2 (its body at %3 overlaps it): Stage loads such a world, but the "
                                   "simulation pushes the bodies apart or the robot stays stuck; move the robot's pose to free space")
                        .arg(r.name, obstacle, point(r.position));
        out << d;
    }
    return out;
}

} // namespace bebal
