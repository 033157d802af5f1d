#include "core/sim/scenebuilder.h"

#include "core/control/robotio.h"
#include "core/formats/nearestname.h"
#include "core/formats/worldfile.h"
#include "core/sim/colours.h"
#include "core/sim/mapbuilder.h"

#include <QDir>
#include <QFileInfo>
#include <QHash>
#include <QSet>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

namespace bebal {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Properties the simulator reads somewhere (a model, device, map, zone or the world).
const QSet<QString>& simulatedProperties()
{
    static const QSet<QString> names{
        QStringLiteral("name"), QStringLiteral("color"), QStringLiteral("color_rgba"), QStringLiteral("pose"), QStringLiteral("size"),
        QStringLiteral("bitmap"), QStringLiteral("noise"), QStringLiteral("origin"), QStringLiteral("boundary"),
        QStringLiteral("obstacle_return"), QStringLiteral("gripper_return"), QStringLiteral("blob_return"), QStringLiteral("points"),
        QStringLiteral("point"), QStringLiteral("polygons"), QStringLiteral("polygon"), QStringLiteral("range"), QStringLiteral("range_min"),
        QStringLiteral("range_max"), QStringLiteral("fov"), QStringLiteral("samples"), QStringLiteral("scount"), QStringLiteral("spose"),
        QStringLiteral("sview"), QStringLiteral("image"), QStringLiteral("colors"), QStringLiteral("colors_count"),
        QStringLiteral("max_speed"), QStringLiteral("max_turn"), QStringLiteral("velocity_bounds"), QStringLiteral("acceleration_bounds"),
        QStringLiteral("ranger_return"), QStringLiteral("laser_return"), QStringLiteral("center"), QStringLiteral("scale"),
        QStringLiteral("interval_sim"), QStringLiteral("interval_real"), QStringLiteral("quit_time"), QStringLiteral("drive"),
        QStringLiteral("bebal_all_sensors"), QStringLiteral("bebal_sonar_rays"), QStringLiteral("bebal_blobfinder"),
        QStringLiteral("bebal_wall_line"),
    };
    return names;
}

/// Properties that only steer Stage's own GUI, pacing or threads: accepted with a note saying
/// what takes their place here. Keys ending in '_' match every property with that prefix.
QString noteFor(const QString& property)
{
    static const QList<std::pair<QString, QString>> notes{
        {QStringLiteral("speedup"), QStringLiteral("headless runs go as fast as they can; the studio's speed control sets the pace")},
        {QStringLiteral("paused"), QStringLiteral("the studio opens a world paused; headless runs always run")},
        {QStringLiteral("threads"), QStringLiteral("trials run on worker threads: set THREADS in the .exp or --threads")},
        {QStringLiteral("resolution"), QStringLiteral("Bebal casts rays against exact geometry, not a raster")},
        {QStringLiteral("gui_"), QStringLiteral("a Stage GUI setting; the studio's view has its own")},
        {QStringLiteral("show_"), QStringLiteral("a Stage GUI setting; the studio's view has its own")},
        {QStringLiteral("ssize"), QStringLiteral("Stage draws the transducers this size; it does not change what they sense")},
        {QStringLiteral("trail_length"), QStringLiteral("the studio keeps trails itself (T toggles them)")},
        {QStringLiteral("rotate"), QStringLiteral("a Stage GUI setting; the studio's view has its own")},
        {QStringLiteral("confirm_on_quit"), QStringLiteral("a Stage GUI setting")},
        {QStringLiteral("screenshots"), QStringLiteral("use bebal-studio --screenshot FILE")},
        {QStringLiteral("pcam_on"), QStringLiteral("a Stage GUI setting")},
        {QStringLiteral("lasttime"), QStringLiteral("Stage's bookkeeping")},
    };
    for (const auto& [key, text] : notes)
        if (key.endsWith(u'_') ? property.startsWith(key) : property == key)
            return text;
    return {};
}

/// True for a `block ( points N point[i] … )` outline child. A world may redefine `block`
/// (Stage's own simple.world says `define block model`); an outline written after that still
/// counts when it has `points` and no size of its own.
bool isOutline(const WorldEntity& e)
{
    if (e.baseType() == QStringLiteral("block"))
        return true;
    return e.type == QStringLiteral("block") && e.typeChain.size() <= 2 && e.has(QStringLiteral("points"))
        && !e.has(QStringLiteral("pose"));
}

/// Warnings collected while building, deduplicated by position (inherited properties repeat).
class Builder {
public:
    explicit Builder(const WorldFile& world) : m_world(world) {}

    std::expected<Scene, Diagnostics> run(Diagnostics* warnings)
    {
        m_scene.fileName = m_world.fileName();
        m_stage = m_scene.stageVersion = detectStage(m_world.root());
        readTopLevel(m_world.root());
        for (const WorldEntity& e : m_world.root().children)
            readEntity(e, Vec2{0, 0}, 0.0, QString());
        checkNames();
        fitSize();
        flushUnused();
        if (warnings) {
            *warnings << m_world.warnings();
            *warnings << m_warnings;
        }
        if (hasErrors(m_errors))
            return std::unexpected(m_errors);
        return m_scene;
    }

private:
    void warn(const QString& file, int line, int column, const QString& message)
    {
        const QString key = QStringLiteral("%1:%2:%3:%4").arg(file).arg(line).arg(column).arg(message);
        if (m_seen.contains(key))
            return;
        m_seen.insert(key);
        m_warnings << makeWarning(file, line, column, message);
    }
    void error(const WorldEntity& e, const QString& message) { m_errors << makeError(e.file, e.line, e.column, message); }
    void error(const Diagnostic& d) { m_errors << d; }

    double num(const WorldEntity& e, const QString& name, int index, double fallback)
    {
        auto v = e.numberAt(name, index, fallback);
        if (!v) {
            error(v.error());
            return fallback;
        }
        return *v;
    }

    /// num() as a count or a size: a double outside int's range is clamped to it first, since
    /// casting it is undefined behaviour (`scount 1e100`).
    int whole(const WorldEntity& e, const QString& name, int index, int fallback)
    {
        return static_cast<int>(std::clamp(num(e, name, index, fallback), double(std::numeric_limits<int>::min()),
                                           double(std::numeric_limits<int>::max())));
    }

    /// whole() for a count (points, polygons, scount, samples, image): a negative value is an
    /// error at the value, with what the count means, and reads as 0.
    int count(const WorldEntity& e, const QString& name, int index, int fallback)
    {
        const int n = whole(e, name, index, fallback);
        if (n >= 0)
            return n;
        const WorldProperty* p = e.property(name);
        const WorldToken* v = p && index < p->values.size() ? &p->values[index] : nullptr;
        const QString base = name.mid(name.lastIndexOf(u'.') + 1);
        const QString meaning = base == u"points"   ? QStringLiteral("the number of point[i] entries that follow, e.g. 4")
                              : base == u"polygons" ? QStringLiteral("the number of polygon[i] groups that follow, e.g. 1")
                              : base == u"scount"   ? QStringLiteral("the number of spose[i] transducers, e.g. 16")
                              : base == u"samples"  ? QStringLiteral("the number of beams, e.g. 181")
                                                    : QStringLiteral("a size in pixels, e.g. [80 60]");
        m_errors << makeError(v ? v->file : e.file, v ? v->line : e.line, v ? v->column : e.column,
                              QStringLiteral("'%1' is %2: a count cannot be negative (write %3)").arg(name, v ? v->text : QString::number(n), meaning));
        return 0;
    }

    /// Records every property of `e` that nothing reads; reported once per property name, at its
    /// first position, by flushUnused().
    void warnUnused(const WorldEntity& e, const QSet<QString>& used)
    {
        for (const WorldProperty& p : e.properties) {
            QString base = p.name;
            const qsizetype bracket = base.indexOf(u'[');
            if (bracket > 0)
                base = base.left(bracket);
            if (const qsizetype dot = base.indexOf(u'.'); dot > 0) // polygon[0].point[1]
                base = base.left(dot);
            if (used.contains(base) || simulatedProperties().contains(base))
                continue;
            auto it = m_unused.find(base);
            if (it == m_unused.end()) {
                m_unusedOrder << base;
                it = m_unused.insert(base, Unused{p.file, p.line, p.column, e.type, 0});
            }
            ++it->count;
        }
    }

    void flushUnused()
    {
        for (const QString& name : m_unusedOrder) {
            const Unused& u = m_unused[name];
            const QString where = u.count > 1 ? QStringLiteral(" (on %1 models)").arg(u.count) : QString();
            if (const QString note = noteFor(name); !note.isEmpty()) {
                Diagnostic d = makeWarning(u.file, u.line, u.column, QStringLiteral("'%1' %2: %3%4").arg(name, QLatin1String(SceneBuilder::kAcceptedSetting), note, where));
                d.severity = Diagnostic::Severity::Note;
                m_warnings << d;
            } else {
                m_warnings << makeWarning(u.file, u.line, u.column,
                                          QStringLiteral("property '%1' of %2 is not simulated: ignored%3").arg(name, u.type, where));
            }
        }
    }

    void readTopLevel(const WorldEntity& root)
    {
        m_scene.size = Vec2{num(root, QStringLiteral("size"), 0, 24), num(root, QStringLiteral("size"), 1, 24)};
        const double intervalSim = num(root, QStringLiteral("interval_sim"), 0, 100);
        // The world steps 1 ms … 1 s at a time (World::setInterval).
        if (!(intervalSim >= 1) || intervalSim > 1000)
            if (const WorldProperty* p = root.property(QStringLiteral("interval_sim")))
                m_errors << makeError(p->file, p->line, p->column,
                                      QStringLiteral("interval_sim must be between 1 and 1000 ms per step, got %1").arg(intervalSim));
        m_scene.intervalSim = std::clamp(intervalSim, 1.0, 1000.0) / 1000.0;
        m_scene.intervalReal = std::max(0.0, num(root, QStringLiteral("interval_real"), 0, intervalSim)) / 1000.0;
        m_scene.quitTime = std::max(0.0, num(root, QStringLiteral("quit_time"), 0, 0));
        if (const WorldProperty* p = root.property(QStringLiteral("bebal_all_sensors"))) {
            const double on = num(root, QStringLiteral("bebal_all_sensors"), 0, 0);
            if (on != 0 && on != 1)
                m_errors << makeError(p->file, p->line, p->column,
                                      QStringLiteral("bebal_all_sensors must be 0 (sensors computed when read) or 1 (every sensor every step), got %1")
                                          .arg(p->values.isEmpty() ? QString() : p->values.first().text));
            m_scene.allSensors = on == 1;
        }
        if (const WorldProperty* p = root.property(QStringLiteral("bebal_sonar_rays"))) {
            const double rays = num(root, QStringLiteral("bebal_sonar_rays"), 0, 1);
            if (!(rays >= 1 && rays <= 64) || rays != std::floor(rays))
                m_errors << makeError(p->file, p->line, p->column,
                                      QStringLiteral("bebal_sonar_rays must be a whole number of rays per sonar transducer from 1 to 64 "
                                                     "(Stage 2.x casts 3 over each transducer's fov), got %1")
                                          .arg(p->values.isEmpty() ? QString() : p->values.first().text));
            else
                m_scene.sonarRays = static_cast<int>(rays);
        }
        if (const WorldProperty* p = root.property(QStringLiteral("bebal_blobfinder"))) {
            const QString model = p->values.isEmpty() ? QString() : p->values.first().text;
            if (model == u"stage" || model == u"bebal")
                m_scene.stageBlobfinder = model == u"stage";
            else
                m_errors << makeError(p->values.isEmpty() ? p->file : p->values.first().file, p->values.isEmpty() ? p->line : p->values.first().line,
                                      p->values.isEmpty() ? p->column : p->values.first().column,
                                      QStringLiteral("bebal_blobfinder must be \"bebal\" (one blob per object seen) or \"stage\" (Stage 2.x's "
                                                     "column image and bounding boxes), got '%1'").arg(model));
        }
        warnUnused(root, {});
    }

    /// Pose [x y a] (Stage 2) or [x y z a] (Stage 3/4), relative to the parent.
    std::pair<Vec2, double> pose(const WorldEntity& e)
    {
        const WorldProperty* p = e.property(QStringLiteral("pose"));
        if (!p)
            return {Vec2{0, 0}, 0.0};
        const int angleIndex = p->values.size() >= 4 ? 3 : 2;
        return {Vec2{num(e, QStringLiteral("pose"), 0, 0), num(e, QStringLiteral("pose"), 1, 0)},
                num(e, QStringLiteral("pose"), angleIndex, 0) * kDeg};
    }

    Vec2 size(const WorldEntity& e, Vec2 fallback)
    {
        return Vec2{num(e, QStringLiteral("size"), 0, fallback.x), num(e, QStringLiteral("size"), 1, fallback.y)};
    }

    /// The colour of model `e` called `name` (which `color "random"` is seeded by).
    std::uint32_t colour(const WorldEntity& e, std::uint32_t fallback, const QString& name)
    {
        if (const WorldProperty* p = e.property(QStringLiteral("color_rgba")); p && p->values.size() >= 3) {
            auto c = [&](int i) { return static_cast<std::uint32_t>(std::clamp(num(e, QStringLiteral("color_rgba"), i, 0), 0.0, 1.0) * 255.0 + 0.5); };
            return (c(0) << 16) | (c(1) << 8) | c(2);
        }
        const WorldProperty* p = e.property(QStringLiteral("color"));
        if (!p || p->values.isEmpty())
            return fallback;
        const WorldToken& value = p->values.front();
        if (auto rgb = colourFromName(value.text))
            return *rgb;
        if (isRandomColourName(value.text))
            return randomColour(name);
        warn(value.file, value.line, value.column, QStringLiteral("unknown colour '%1'%2: using grey").arg(value.text, didYouMean(value.text, colourNames())));
        return 0xBEBEBE;
    }

    /// Reads `count` points named `prefix` + "point[i]" from `e` (a Stage 4 block or a Stage 2
    /// model's polygon); an error at `e` if one is missing.
    Polygon readPoints(const WorldEntity& e, const QString& prefix, int count, const QString& what)
    {
        Polygon poly;
        for (int i = 0; i < count && i < 1000; ++i) {
            const QString key = QStringLiteral("%1point[%2]").arg(prefix).arg(i);
            if (!e.has(key)) {
                // A block is its own entity; a Stage 2 polygon is a group of its model's properties.
                const WorldProperty* at = prefix.isEmpty() ? nullptr : e.property(prefix + QStringLiteral("points"));
                const QString message = QStringLiteral("%1 declares %2 points but %3 is missing").arg(what).arg(count).arg(key);
                m_errors << (at ? makeError(at->file, at->line, at->column, message) : makeError(e.file, e.line, e.column, message));
                break;
            }
            poly.points.push_back(Vec2{num(e, key, 0, 0), num(e, key, 1, 0)});
        }
        return poly;
    }

    /// The model's outline: its Stage 4 `block` polygons or Stage 2 `polygon[i]` lists scaled
    /// to `sz` (the union of them fills the size, centred), or a box of `sz`; then moved by the
    /// model's `origin` (Stage: where the body's centre lies relative to its pose). Counter-clockwise.
    std::vector<Polygon> outline(const WorldEntity& e, Vec2 sz)
    {
        std::vector<Polygon> polygons;
        for (const WorldEntity& child : e.children) {
            if (!isOutline(child))
                continue;
            Polygon poly = readPoints(child, QString(), count(child, QStringLiteral("points"), 0, 0), QStringLiteral("block"));
            if (poly.points.size() >= 3)
                polygons.push_back(std::move(poly));
        }
        if (polygons.empty() && e.has(QStringLiteral("polygons"))) {
            const int polygonCount = count(e, QStringLiteral("polygons"), 0, 0);
            for (int k = 0; k < polygonCount && k < 1000; ++k) {
                const QString prefix = QStringLiteral("polygon[%1].").arg(k);
                const int n = count(e, prefix + QStringLiteral("points"), 0, 0);
                Polygon poly = readPoints(e, prefix, n, QStringLiteral("polygon[%1]").arg(k));
                if (poly.points.size() >= 3)
                    polygons.push_back(std::move(poly));
            }
        }
        if (polygons.empty()) {
            const double hx = sz.x / 2, hy = sz.y / 2;
            polygons.push_back(Polygon{{Vec2{-hx, -hy}, Vec2{hx, -hy}, Vec2{hx, hy}, Vec2{-hx, hy}}});
        } else {
            // Stage scales the union of a model's blocks to fill its size, centred on its origin.
            double minX = 1e300, minY = 1e300, maxX = -1e300, maxY = -1e300;
            for (const Polygon& poly : polygons)
                for (const Vec2& p : poly.points) {
                    minX = std::min(minX, p.x);
                    maxX = std::max(maxX, p.x);
                    minY = std::min(minY, p.y);
                    maxY = std::max(maxY, p.y);
                }
            const double sx = maxX > minX ? sz.x / (maxX - minX) : 1;
            const double sy = maxY > minY ? sz.y / (maxY - minY) : 1;
            for (Polygon& poly : polygons)
                for (Vec2& p : poly.points)
                    p = Vec2{(p.x - minX) * sx - sz.x / 2, (p.y - minY) * sy - sz.y / 2};
        }
        if (e.has(QStringLiteral("origin"))) {
            const WorldProperty* o = e.property(QStringLiteral("origin"));
            const int angleIndex = o->values.size() >= 4 ? 3 : 2;
            const Vec2 shift{num(e, QStringLiteral("origin"), 0, 0), num(e, QStringLiteral("origin"), 1, 0)};
            const double turn = num(e, QStringLiteral("origin"), angleIndex, 0) * kDeg;
            for (Polygon& poly : polygons)
                for (Vec2& p : poly.points)
                    p = toWorld(p, shift, turn);
        }
        for (Polygon& poly : polygons) {
            double area = 0;
            for (size_t i = 0; i < poly.points.size(); ++i) {
                const Vec2& a = poly.points[i];
                const Vec2& b = poly.points[(i + 1) % poly.points.size()];
                area += a.x * b.y - b.x * a.y;
            }
            if (area < 0)
                std::reverse(poly.points.begin(), poly.points.end());
        }
        return polygons;
    }

    static Vec2 toWorld(Vec2 p, Vec2 origin, double heading)
    {
        const double c = std::cos(heading), s = std::sin(heading);
        return Vec2{origin.x + c * p.x - s * p.y, origin.y + s * p.x + c * p.y};
    }

    void addWalls(const std::vector<Polygon>& local, Vec2 origin, double heading, const QString& owner)
    {
        for (const Polygon& poly : local) {
            Polygon world;
            for (const Vec2& p : poly.points)
                world.points.push_back(toWorld(p, origin, heading));
            for (size_t i = 0; i < world.points.size(); ++i)
                m_scene.walls.push_back(Segment{world.points[i], world.points[(i + 1) % world.points.size()]});
            m_scene.wallPolygons.push_back(std::move(world));
            m_scene.wallOwners << owner;
        }
    }

    static double radiusOf(const Polygon& p)
    {
        double r = 0;
        for (const Vec2& v : p.points)
            r = std::max(r, std::hypot(v.x, v.y));
        return r;
    }

    /// The Stage generation a world is written for (Scene::stageVersion).
    static int detectStage(const WorldEntity& root)
    {
        bool threeValuePose = false, stage3Devices = false, sensors = false;
        std::function<void(const WorldEntity&)> walk = [&](const WorldEntity& e) {
            if (const WorldProperty* p = e.property(QStringLiteral("pose")); p && p->values.size() == 3)
                threeValuePose = true;
            const QString base = e.baseType();
            if (base == QStringLiteral("laser") || e.has(QStringLiteral("scount")))
                stage3Devices = true;
            if (base == QStringLiteral("sensor"))
                sensors = true;
            for (const WorldEntity& c : e.children)
                walk(c);
        };
        for (const WorldEntity& c : root.children)
            walk(c);
        if (threeValuePose)
            return 2;
        return stage3Devices && !sensors ? 3 : 4;
    }

    /// The name Stage gives the next model of `base` type under `parent` ("" = the world):
    /// `base:n` at the top level, `parent.base:n` below it, n counting every model of that type
    /// the parent already has, named or not (Stage's child_type_counts).
    QString stageName(const QString& parent, const QString& base)
    {
        int& n = m_typeCounts[parent][base];
        // Stage 4 creates a hidden ground model first: the world's own models start at model:1.
        if (parent.isEmpty() && n == 0 && base == QStringLiteral("model") && m_stage >= 4)
            n = 1;
        const QString name = parent.isEmpty() ? QStringLiteral("%1:%2").arg(base).arg(n) : QStringLiteral("%1.%2:%3").arg(parent, base).arg(n);
        ++n;
        return name;
    }

    /// True for entities Stage makes a model of (and so counts for names).
    static bool isModel(const WorldEntity& e)
    {
        const QString base = e.baseType();
        return base != QStringLiteral("window") && base != QStringLiteral("sensor") && !isOutline(e);
    }

    void readEntity(const WorldEntity& e, Vec2 parentPos, double parentHeading, const QString& parentName)
    {
        const QString base = e.baseType();
        auto [localPos, localHeading] = pose(e);
        const Vec2 pos = toWorld(localPos, parentPos, parentHeading);
        const double heading = parentHeading + localHeading;
        if (base == QStringLiteral("window")) {
            m_scene.view.size = Vec2{num(e, QStringLiteral("size"), 0, 700), num(e, QStringLiteral("size"), 1, 700)};
            m_scene.view.centre = Vec2{num(e, QStringLiteral("center"), 0, 0), num(e, QStringLiteral("center"), 1, 0)};
            m_scene.view.scale = num(e, QStringLiteral("scale"), 0, 0);
            warnUnused(e, {});
            return;
        }
        if (isOutline(e))
            return; // handled by its parent's outline
        const QString generated = stageName(parentName, base);
        const QString name = e.name.isEmpty() ? generated : e.name;
        if (base == QStringLiteral("position")) {
            readRobot(e, pos, heading, name, generated);
            return;
        }
        if (base == QStringLiteral("zone") || e.isA(QStringLiteral("zone"))) {
            ZoneSpec z;
            // A zone's name becomes the constant ZONE_<NAME>, so an unnamed one gets an identifier.
            z.name = e.name.isEmpty() ? QStringLiteral("zone%1").arg(m_scene.zones.size()) : e.name;
            z.position = pos;
            z.heading = heading;
            z.size = size(e, Vec2{1, 1});
            z.colour = colour(e, 0xFFFF00, z.name);
            if (const WorldProperty* p = e.property(QStringLiteral("bebal_wall_line"))) {
                z.wallLine = num(e, QStringLiteral("bebal_wall_line"), 0, 0);
                z.wallLink = num(e, QStringLiteral("bebal_wall_line"), 1, 0);
                if (p->values.size() < 1 || p->values.size() > 2 || !(z.wallLine > 0 && z.wallLine <= 100)
                    || (p->values.size() == 2 && !(z.wallLink > 0 && z.wallLink <= 100))) {
                    m_errors << makeError(p->file, p->line, p->column,
                                          QStringLiteral("bebal_wall_line needs [ d ] or [ d link ]: d = how far (m) a block's centre may lie "
                                                         "from the line through the seed block, link = how near (m, centre to centre) it "
                                                         "must be to the seed or a counted block, each above 0 and at most 100, e.g. "
                                                         "bebal_wall_line [ 0.15 ] or [ 0.15 0.35 ]"));
                    z.wallLine = z.wallLink = 0;
                }
            }
            m_scene.zones << z;
            return;
        }
        if (base == QStringLiteral("model") || base == QStringLiteral("map") || base == QStringLiteral("floorplan")) {
            readModel(e, pos, heading, name);
            return;
        }
        warn(e.file, e.line, e.column, QStringLiteral("%1 models are not simulated here: ignored").arg(base));
    }

    void readModel(const WorldEntity& e, Vec2 pos, double heading, const QString& name)
    {
        const Vec2 sz = size(e, Vec2{1, 1});
        const auto bitmap = e.stringAt(QStringLiteral("bitmap"), QString());
        if (!bitmap) {
            error(bitmap.error());
            return;
        }
        const bool isMap = !bitmap->isEmpty();
        if (isMap) {
            // A floorplan is always a wall, whatever its obstacle_return says (Stage's map.inc sets 0).
            const WorldProperty* p = e.property(QStringLiteral("bitmap"));
            const QString path = bitmapPath(*bitmap, p ? p->file : e.file);
            const bool boundary = num(e, QStringLiteral("boundary"), 0, 0) != 0;
            auto map = MapBuilder::build(path, sz, pos, boundary);
            if (!map) {
                m_errors << makeError(p ? p->file : e.file, p ? p->line : e.line, p ? p->column : e.column, map.error());
                return;
            }
            // MapBuilder centres the image at the pose; a turned pose turns the map about it.
            auto turn = [&](Vec2 v) { return heading == 0 ? v : toWorld(v - pos, pos, heading); };
            m_scene.bitmaps << BitmapSpec{name, path, sz, map->pixelWidth, map->pixelHeight, static_cast<int>(map->edges.size())};
            for (const Segment& s : map->edges)
                m_scene.walls.push_back(Segment{turn(s.a), turn(s.b)});
            for (Polygon poly : map->obstacles) {
                for (Vec2& v : poly.points)
                    v = turn(v);
                m_scene.wallPolygons.push_back(std::move(poly));
                m_scene.wallOwners << name;
            }
        }
        const bool movable = num(e, QStringLiteral("gripper_return"), 0, 0) != 0;
        const bool obstacle = num(e, QStringLiteral("obstacle_return"), 0, 1) != 0;
        const bool hasBlocks = std::any_of(e.children.begin(), e.children.end(), isOutline) || e.has(QStringLiteral("polygons"));
        if (movable) {
            ObjectSpec o;
            o.name = name;
            o.position = pos;
            o.heading = heading;
            std::vector<Vec2> pts;
            for (const Polygon& poly : outline(e, sz))
                pts.insert(pts.end(), poly.points.begin(), poly.points.end());
            o.shape = Polygon{convexHull(pts)};
            o.radius = radiusOf(o.shape);
            o.colour = colour(e, 0x00FF00, name);
            o.movable = true;
            o.blob = num(e, QStringLiteral("blob_return"), 0, 1) != 0;
            m_scene.objects << o;
        } else if (!isMap && obstacle && (hasBlocks || e.has(QStringLiteral("size")))) {
            addWalls(outline(e, sz), pos, heading, name);
        }
        warnUnused(e, {});
        for (const WorldEntity& child : e.children)
            readEntity(child, pos, heading, name);
    }

    /// A bitmap named in `writtenIn`: relative to that file's folder (an include's bitmap sits
    /// beside it), else, as Stage resolves it, relative to the main world file's folder.
    QString bitmapPath(const QString& bitmap, const QString& writtenIn) const
    {
        if (QFileInfo(bitmap).isAbsolute())
            return bitmap;
        const QString beside = QDir(QFileInfo(writtenIn).absolutePath()).filePath(bitmap);
        if (QFileInfo::exists(beside))
            return beside;
        const QString fromWorld = QDir(QFileInfo(m_world.fileName()).absolutePath()).filePath(bitmap);
        return QFileInfo::exists(fromWorld) ? fromWorld : beside;
    }

    static int sonarGroupOf(double angleDeg)
    {
        const double a = std::remainder(angleDeg, 360.0);
        if (std::abs(a) <= 20)
            return static_cast<int>(SonarGroup::Front);
        if (std::abs(a) >= 160)
            return static_cast<int>(SonarGroup::Back);
        if (a > 0)
            return static_cast<int>(a <= 70 ? SonarGroup::NW : a <= 110 ? SonarGroup::W : SonarGroup::SW);
        return static_cast<int>(a >= -70 ? SonarGroup::NE : a >= -110 ? SonarGroup::E : SonarGroup::SE);
    }

    /// Range [min max] of a Stage 4 sensor, or Stage 3 range_max / Stage 2 sview.
    std::pair<double, double> rangeOf(const WorldEntity& s, double defMin, double defMax)
    {
        if (s.has(QStringLiteral("range")))
            return {num(s, QStringLiteral("range"), 0, defMin), num(s, QStringLiteral("range"), 1, defMax)};
        if (s.has(QStringLiteral("range_max")))
            return {num(s, QStringLiteral("range_min"), 0, defMin), num(s, QStringLiteral("range_max"), 0, defMax)};
        return {defMin, defMax};
    }

    void readLaser(const WorldEntity& s, Vec2 pos, double heading, RobotSpecScene& r, double defMin, double defMax, double fov, int samples)
    {
        auto [mn, mx] = rangeOf(s, defMin, defMax);
        r.laser.present = true;
        r.laser.origin = pos;
        r.laser.heading = heading;
        r.laser.minRange = std::max(0.0, mn);
        r.laser.maxRange = std::max(r.laser.minRange + 0.01, mx);
        r.laser.fov = std::clamp(num(s, QStringLiteral("fov"), 0, fov), 1.0, 360.0) * kDeg;
        r.laser.samples = std::clamp(count(s, QStringLiteral("samples"), 0, samples), 2, 4096);
        r.laser.noise = std::max(0.0, num(s, QStringLiteral("noise"), 0, 0));
    }

    void readRanger(const WorldEntity& ranger, Vec2 rangerPos, double rangerHeading, RobotSpecScene& r)
    {
        // Stage 2 sonar array: scount, spose[i] [x y a], sview [min max fov].
        if (ranger.has(QStringLiteral("scount"))) {
            const int n = count(ranger, QStringLiteral("scount"), 0, 0);
            r.sonar.present = true;
            r.sonar.minRange = num(ranger, QStringLiteral("sview"), 0, 0);
            r.sonar.maxRange = num(ranger, QStringLiteral("sview"), 1, 5);
            const double sviewFov = std::clamp(num(ranger, QStringLiteral("sview"), 2, 0), 0.0, 360.0) * kDeg;
            for (int i = 0; i < n && i < 256; ++i) {
                const QString key = QStringLiteral("spose[%1]").arg(i);
                const Vec2 local{num(ranger, key, 0, 0), num(ranger, key, 1, 0)};
                const double a = num(ranger, key, 2, 0);
                r.sonar.beams.push_back(Beam{toWorld(local, rangerPos, rangerHeading), rangerHeading + a * kDeg, sviewFov});
                r.sonar.groups.push_back(sonarGroupOf((rangerHeading + a * kDeg) / kDeg));
            }
            r.sonar.noise = std::max(0.0, num(ranger, QStringLiteral("noise"), 0, 0));
            return;
        }
        // Stage 4: sensor(...) transducers. Many samples over a wide fov: a laser; else sonar.
        bool any = false;
        for (const WorldEntity& s : ranger.children) {
            if (s.baseType() != QStringLiteral("sensor"))
                continue;
            any = true;
            auto [lp, lh] = pose(s);
            const Vec2 p = toWorld(lp, rangerPos, rangerHeading);
            const double h = rangerHeading + lh;
            const int samples = count(s, QStringLiteral("samples"), 0, 1);
            if (samples > 1) {
                readLaser(s, p, h, r, 0, 8, 180, 181);
                continue;
            }
            auto [mn, mx] = rangeOf(s, 0, 5);
            r.sonar.present = true;
            r.sonar.minRange = mn;
            r.sonar.maxRange = mx;
            r.sonar.noise = std::max(r.sonar.noise, num(s, QStringLiteral("noise"), 0, 0));
            r.sonar.beams.push_back(Beam{p, h, std::clamp(num(s, QStringLiteral("fov"), 0, 0), 0.0, 360.0) * kDeg});
            r.sonar.groups.push_back(sonarGroupOf(h / kDeg));
        }
        if (any)
            return;
        if (m_stage <= 3)
            defaultSonarRing(rangerPos, rangerHeading, r);
        else
            warn(ranger.file, ranger.line, ranger.column, QStringLiteral("ranger without sensor blocks or scount: no transducers"));
    }

    /// Stage 2 and 3 give a ranger without transducers 16 of their own, evenly around its centre.
    void defaultSonarRing(Vec2 rangerPos, double rangerHeading, RobotSpecScene& r)
    {
        r.sonar.present = true;
        r.sonar.minRange = 0;
        r.sonar.maxRange = 5;
        for (int c = 0; c < 16; ++c) {
            const double a = rangerHeading + c * std::numbers::pi / 8;
            r.sonar.beams.push_back(Beam{rangerPos, a});
            r.sonar.groups.push_back(sonarGroupOf(a / kDeg));
        }
    }

    /// The devices among `parent`'s children (and theirs: a Stage 2 blobfinder sits in a ptz on
    /// a laser), each named as Stage names it under `parentName`.
    void readDevices(const WorldEntity& parent, Vec2 parentPos, double parentHeading, RobotSpecScene& r, const QString& parentName)
    {
        for (const WorldEntity& d : parent.children) {
            if (!isModel(d) || d.baseType() == QStringLiteral("block"))
                continue;
            const QString base = d.baseType();
            auto [lp, lh] = pose(d);
            const Vec2 p = toWorld(lp, parentPos, parentHeading);
            const double h = parentHeading + lh;
            const QString generated = stageName(parentName, base);
            const QString name = d.name.isEmpty() ? generated : d.name;
            if (base == QStringLiteral("ranger")) {
                const bool hadSonar = r.sonar.present, hadLaser = r.laser.present;
                readRanger(d, p, h, r);
                if (r.sonar.present && !hadSonar)
                    r.sonar.model = name;
                if (r.laser.present && !hadLaser)
                    r.laser.model = name;
            } else if (base == QStringLiteral("laser")) {
                // Stage 2/3 laser: range_min/range_max, fov, samples (Stage's default is 180).
                readLaser(d, p, h, r, 0, 8, 180, 180);
                r.laser.model = name;
            } else if (base == QStringLiteral("blobfinder")) {
                r.camera.present = true;
                r.camera.model = name;
                r.camera.origin = p;
                r.camera.heading = h;
                r.camera.range = std::max(0.01, num(d, QStringLiteral("range"), 0, num(d, QStringLiteral("range_max"), 0, 8)));
                r.camera.fov = std::clamp(num(d, QStringLiteral("fov"), 0, 60), 1.0, 360.0) * kDeg;
                r.camera.width = std::clamp(count(d, QStringLiteral("image"), 0, 80), 2, 4096);
                r.camera.height = std::clamp(count(d, QStringLiteral("image"), 1, 60), 2, 4096);
                r.camera.noise = std::max(0.0, num(d, QStringLiteral("noise"), 0, 0));
                if (const WorldProperty* c = d.property(QStringLiteral("colors")))
                    for (const WorldToken& t : c->values) {
                        if (auto rgb = colourFromName(t.text))
                            r.camera.colours.push_back(*rgb);
                        else if (isRandomColourName(t.text))
                            warn(t.file, t.line, t.column, QStringLiteral("a camera channel needs a named colour: \"random\" gives "
                                                                          "each model its own colour, so it would match none: ignored"));
                        else
                            warn(t.file, t.line, t.column, QStringLiteral("unknown colour '%1'%2").arg(t.text, didYouMean(t.text, colourNames())));
                    }
            } else if (base == QStringLiteral("gripper")) {
                r.gripper.present = true;
                r.gripper.model = name;
                const Vec2 gsz = size(d, Vec2{0.2, 0.3});
                r.gripper.origin = p;
                r.gripper.reach = std::max(0.05, gsz.x);
                r.gripper.width = std::max(0.05, gsz.y);
                r.gripper.colour = colour(d, 0xFF0000, name);
            } else if (base == QStringLiteral("model") || base == QStringLiteral("position") || base == QStringLiteral("ptz")) {
                // Containers: their devices belong to the robot (a ptz does not pan here).
                if (base == QStringLiteral("ptz"))
                    warn(d.file, d.line, d.column, QStringLiteral("ptz does not pan or tilt here: the devices on it look straight ahead"));
                readDevices(d, p, h, r, name);
                continue;
            } else {
                warn(d.file, d.line, d.column, QStringLiteral("%1 devices are not simulated: ignored").arg(base));
                continue;
            }
            warnUnused(d, {});
            if (base != QStringLiteral("ranger"))
                readDevices(d, p, h, r, name);
        }
    }

    void readRobot(const WorldEntity& e, Vec2 pos, double heading, const QString& name, const QString& generated)
    {
        RobotSpecScene r;
        r.name = name;
        r.stageName = generated;
        r.position = pos;
        r.heading = heading;
        r.file = e.file;
        r.line = e.line;
        const Vec2 sz = size(e, Vec2{0.44, 0.38});
        std::vector<Vec2> pts;
        for (const Polygon& poly : outline(e, sz))
            pts.insert(pts.end(), poly.points.begin(), poly.points.end());
        r.shape = Polygon{convexHull(pts)};
        r.radius = radiusOf(r.shape);
        r.colour = colour(e, 0xFF0000, name);
        // Stage 4 velocity_bounds [xmin xmax ymin ymax zmin zmax amin amax] (amax in deg/s).
        r.maxSpeed = std::clamp(num(e, QStringLiteral("max_speed"), 0, num(e, QStringLiteral("velocity_bounds"), 1, 1.0)), 0.01, 10.0);
        r.maxTurn = std::clamp(num(e, QStringLiteral("max_turn"), 0, num(e, QStringLiteral("velocity_bounds"), 7, 100.0)), 1.0, 1000.0) * kDeg;
        r.acceleration = std::clamp(num(e, QStringLiteral("acceleration_bounds"), 1, 2.0), 0.01, 100.0);
        r.turnAcceleration = std::clamp(num(e, QStringLiteral("acceleration_bounds"), 7, 460.0), 1.0, 10000.0) * kDeg;
        if (const WorldProperty* drive = e.property(QStringLiteral("drive")); drive && !drive->values.isEmpty()
            && drive->values.front().text != QStringLiteral("diff"))
            warn(drive->file, drive->line, drive->column,
                 QStringLiteral("drive \"%1\" is simulated as a differential drive (\"diff\")").arg(drive->values.front().text));
        readDevices(e, Vec2{0, 0}, 0.0, r, name);
        warnUnused(e, {});
        m_scene.robots << r;
    }

    /// Stage 3 and 4 worlds have no `size`: the arena is then what the world holds, centred.
    void fitSize()
    {
        if (m_world.root().has(QStringLiteral("size")))
            return;
        double hx = 0, hy = 0;
        auto include = [&](Vec2 p, double margin) {
            hx = std::max(hx, std::abs(p.x) + margin);
            hy = std::max(hy, std::abs(p.y) + margin);
        };
        for (const Segment& s : m_scene.walls) {
            include(s.a, 0);
            include(s.b, 0);
        }
        for (const RobotSpecScene& r : m_scene.robots)
            include(r.position, r.radius);
        for (const ObjectSpec& o : m_scene.objects)
            include(o.position, o.radius);
        for (const ZoneSpec& z : m_scene.zones)
            include(z.position, std::hypot(z.size.x, z.size.y) / 2);
        if (hx > 0 && hy > 0 && std::isfinite(hx) && std::isfinite(hy))
            m_scene.size = Vec2{2 * hx, 2 * hy};
    }

    void checkNames()
    {
        QSet<QString> names;
        for (const RobotSpecScene& r : m_scene.robots) {
            if (names.contains(r.name))
                m_errors << makeError(r.file, r.line, 0, QStringLiteral("two robots are called '%1': robot names must be unique "
                                                                        "(give each its own name \"…\")").arg(r.name));
            names.insert(r.name);
        }
    }

    struct Unused {
        QString file;
        int line = 0;
        int column = 0;
        QString type;
        int count = 0;
    };

    const WorldFile& m_world;
    Scene m_scene;
    Diagnostics m_errors;
    Diagnostics m_warnings;
    QSet<QString> m_seen;
    QHash<QString, Unused> m_unused; ///< property name → first place and how often
    QStringList m_unusedOrder;       ///< first-seen order, for stable output
    QHash<QString, QHash<QString, int>> m_typeCounts; ///< parent's name ("" = world) → base type → models so far
    int m_stage = 4;                 ///< the Stage version whose names unnamed models get
};

} // namespace

int Scene::robotIndex(const QString& name) const
{
    for (qsizetype i = 0; i < robots.size(); ++i)
        if (robots[i].name == name)
            return static_cast<int>(i);
    for (qsizetype i = 0; i < robots.size(); ++i)
        if (robots[i].stageName == name)
            return static_cast<int>(i);
    return -1;
}

int Scene::zoneIndex(const QString& upper) const
{
    for (qsizetype i = 0; i < zones.size(); ++i)
        if (zones[i].name.toUpper() == upper)
            return static_cast<int>(i);
    return -1;
}

std::expected<Scene, Diagnostics> SceneBuilder::build(const WorldFile& world, Diagnostics* warnings)
{
    return Builder(world).run(warnings);
}

std::expected<Scene, Diagnostics> SceneBuilder::load(const QString& path, Diagnostics* warnings)
{
    auto world = WorldFile::load(path);
    if (!world)
        return std::unexpected(world.error());
    return build(*world, warnings);
}

} // namespace bebal
