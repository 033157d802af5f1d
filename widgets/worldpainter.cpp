#include "widgets/worldpainter.h"

#include <QPainter>
#include <QPolygonF>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace bebal {

namespace {

constexpr int kFadeBands = 6; ///< trails fade from old to new in this many steps

const QColor kOutside(232, 232, 226);
const QColor kFloor(250, 250, 247);
const QColor kGridMinor(234, 234, 227);
const QColor kGridMajor(216, 216, 207);
const QColor kWallFill(74, 76, 80);
const QColor kWallEdge(44, 46, 50);
const QColor kSonarRay(46, 125, 50, 110);
const QColor kLaserFill(30, 136, 229, 26);
const QColor kLaserEdge(30, 136, 229, 110);
const QColor kSelection(255, 143, 0);

QColor colourOf(std::uint32_t rgb) { return QColor::fromRgb(static_cast<QRgb>(rgb)); }

/// A pen that is `width` device pixels wide whatever the painter's transform.
QPen cosmetic(const QColor& colour, double width)
{
    QPen pen(colour, width);
    pen.setCosmetic(true);
    pen.setJoinStyle(Qt::RoundJoin);
    pen.setCapStyle(Qt::RoundCap);
    return pen;
}

QPolygonF polygonOf(const Polygon& poly)
{
    QPolygonF out;
    out.reserve(static_cast<qsizetype>(poly.points.size()));
    for (const Vec2& v : poly.points)
        out << QPointF(v.x, v.y);
    return out;
}

QTransform worldTransform(QSizeF size, double scale, QPointF centre)
{
    QTransform t;
    t.translate(size.width() / 2, size.height() / 2);
    t.scale(scale, -scale);
    t.translate(-centre.x(), -centre.y());
    return t;
}

/// A line colour that stands out on `fill`.
QColor contrastOn(const QColor& fill)
{
    return fill.lightnessF() > 0.6 ? QColor(30, 30, 30) : QColor(255, 255, 255);
}

/// Nice grid / scale-bar step (1, 2, 5 × 10^n metres) at least `minPixels` apart.
double niceStep(double scale, double minPixels)
{
    const double raw = minPixels / scale;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p >= raw)
            return m * p;
    return 10 * p;
}

} // namespace

QTransform WorldPainter::worldToScreen(const View& view)
{
    return worldTransform(QSizeF(view.size), view.scale, view.centre);
}

void WorldPainter::paint(QPainter& p, const Snapshot& snapshot, const std::vector<TrailBuffer>& trails, const View& view,
                         const std::optional<Moved>& moved)
{
    m_snapshot = &snapshot;
    m_view = view;
    m_moved = moved;
    m_labelled.clear();
    m_inViewCount = 0;
    const Scene* scene = snapshot.scene.get();
    if (!scene || snapshot.robots.size() != static_cast<size_t>(scene->robots.size())
        || snapshot.objects.size() != static_cast<size_t>(scene->objects.size())) {
        paintEmpty(p);
        m_snapshot = nullptr;
        return;
    }
    const qreal dpr = p.device() ? p.device()->devicePixelRatioF() : 1.0;
    const QSize pixels = (QSizeF(view.size) * dpr).toSize();
    if (m_static.size() != pixels || m_staticScene != scene || m_staticScale != view.scale || m_staticCentre != view.centre
        || m_static.devicePixelRatioF() != dpr) {
        m_static = QPixmap(pixels);
        m_static.setDevicePixelRatio(dpr);
        QPainter sp(&m_static);
        paintStatic(sp);
        m_staticScene = scene;
        m_staticScale = view.scale;
        m_staticCentre = view.centre;
    }
    p.drawPixmap(0, 0, m_static);

    chooseDetail();
    p.setRenderHint(QPainter::Antialiasing, true);
    if (view.trails)
        paintTrails(p, trails);
    p.setTransform(worldTransform(QSizeF(view.size), view.scale, view.centre));
    if (view.rays && snapshot.raysIncluded)
        paintRays(p);
    paintObjects(p, false);
    paintRobots(p);
    paintObjects(p, true);
    p.resetTransform();
    if (view.labels)
        paintLabels(p);
    paintScaleBar(p);
    m_snapshot = nullptr;
}

Vec2 WorldPainter::positionOf(BodyKind kind, int index) const
{
    if (m_moved && m_moved->kind == kind && m_moved->index == index)
        return m_moved->position;
    if (kind == BodyKind::Robot)
        return m_snapshot->robots[static_cast<size_t>(index)].position;
    return m_snapshot->objects[static_cast<size_t>(index)].position;
}

double WorldPainter::headingOf(BodyKind kind, int index) const
{
    if (m_moved && m_moved->kind == kind && m_moved->index == index)
        return m_moved->heading;
    if (kind == BodyKind::Robot)
        return m_snapshot->robots[static_cast<size_t>(index)].heading;
    return m_snapshot->objects[static_cast<size_t>(index)].heading;
}

QPointF WorldPainter::screen(Vec2 v) const
{
    return {m_view.size.width() / 2.0 + (v.x - m_view.centre.x()) * m_view.scale,
            m_view.size.height() / 2.0 - (v.y - m_view.centre.y()) * m_view.scale};
}

bool WorldPainter::featured(size_t robot) const
{
    const int r = static_cast<int>(robot);
    return r == m_view.selected || r == m_view.hovered;
}

void WorldPainter::chooseDetail()
{
    const Scene& scene = *m_snapshot->scene;
    const size_t n = m_snapshot->robots.size();
    m_inView.assign(n, 0);
    m_inViewCount = 0;
    double radii = 0;
    const QRectF area(QPointF(0, 0), QSizeF(m_view.size));
    for (size_t r = 0; r < n; ++r) {
        const double radius = scene.robots[static_cast<qsizetype>(r)].radius;
        radii += radius;
        // A robot counts as on screen if any of it (and its heading line) may be.
        const double reach = std::max(radius * m_view.scale, ViewDetail::kMinBodyPixels) + 2;
        const QPointF at = screen(positionOf(BodyKind::Robot, static_cast<int>(r)));
        if (area.adjusted(-reach, -reach, reach, reach).contains(at)) {
            m_inView[r] = 1;
            ++m_inViewCount;
        }
    }
    const double robotPixels = n > 0 ? 2 * radii / double(n) * m_view.scale : 0;
    m_detail = ViewDetail::choose(m_inViewCount, robotPixels);
}

double WorldPainter::labelWidth(const QString& text, const QFontMetricsF& metrics)
{
    const auto it = m_labelWidths.constFind(text);
    if (it != m_labelWidths.constEnd())
        return *it;
    const double w = metrics.horizontalAdvance(text);
    m_labelWidths.insert(text, w);
    return w;
}

void WorldPainter::paintEmpty(QPainter& p)
{
    p.fillRect(QRect(QPoint(0, 0), m_view.size), kOutside);
    p.setPen(QColor(110, 110, 104));
    QFont f = m_view.font;
    f.setPointSizeF(f.pointSizeF() * 1.15);
    p.setFont(f);
    p.drawText(QRect(QPoint(0, 0), m_view.size), Qt::AlignCenter,
               tr("No world loaded\nOpen an experiment folder, .exp, .xml, .world or .cfg file (Ctrl+O)"));
}

void WorldPainter::rebuildWallPath()
{
    m_wallPath = QPainterPath();
    // Outer loops run counter-clockwise and holes clockwise, so the non-zero rule leaves the
    // holes open and still fills overlapping walls (arena corners).
    m_wallPath.setFillRule(Qt::WindingFill);
    for (const Polygon& poly : m_snapshot->scene->wallPolygons) {
        if (poly.points.size() < 2)
            continue;
        m_wallPath.addPolygon(polygonOf(poly));
        m_wallPath.closeSubpath();
    }
    m_wallScene = m_snapshot->scene.get();
}

void WorldPainter::paintStatic(QPainter& p)
{
    const Scene& scene = *m_snapshot->scene;
    p.fillRect(QRect(QPoint(0, 0), m_view.size), kOutside);
    const QTransform world = worldTransform(QSizeF(m_view.size), m_view.scale, m_view.centre);
    const QRectF arena(-scene.size.x / 2, -scene.size.y / 2, scene.size.x, scene.size.y);
    const QRectF arenaScreen = world.mapRect(arena);
    p.fillRect(arenaScreen, kFloor);

    // Grid, clipped to the arena: fine lines at a readable spacing, every fifth one darker.
    const double step = niceStep(m_view.scale, 22);
    const Vec2 lo = {m_view.centre.x() - m_view.size.width() / 2.0 / m_view.scale, m_view.centre.y() - m_view.size.height() / 2.0 / m_view.scale};
    const Vec2 hi = {m_view.centre.x() + m_view.size.width() / 2.0 / m_view.scale, m_view.centre.y() + m_view.size.height() / 2.0 / m_view.scale};
    const double x0 = std::max(lo.x, arena.left()), x1 = std::min(hi.x, arena.right());
    const double y0 = std::max(lo.y, arena.top()), y1 = std::min(hi.y, arena.bottom());
    if (x0 < x1 && y0 < y1) {
        QVector<QLineF> minor, major;
        for (auto k = static_cast<long long>(std::ceil(x0 / step)); k * step <= x1; ++k) {
            const QLineF l(world.map(QPointF(k * step, y0)), world.map(QPointF(k * step, y1)));
            (k % 5 == 0 ? major : minor) << l;
        }
        for (auto k = static_cast<long long>(std::ceil(y0 / step)); k * step <= y1; ++k) {
            const QLineF l(world.map(QPointF(x0, k * step)), world.map(QPointF(x1, k * step)));
            (k % 5 == 0 ? major : minor) << l;
        }
        p.setPen(QPen(kGridMinor, 1));
        p.drawLines(minor);
        p.setPen(QPen(kGridMajor, 1));
        p.drawLines(major);
    }
    p.setPen(QPen(kGridMajor, 1));
    p.setBrush(Qt::NoBrush);
    p.drawRect(arenaScreen);

    p.setRenderHint(QPainter::Antialiasing, true);
    p.setTransform(world);
    // Zones: translucent, outlined, under everything that moves.
    for (const ZoneSpec& z : scene.zones) {
        const QColor c = colourOf(z.colour);
        QColor fill = c;
        fill.setAlpha(70);
        QColor edge = c.darker(130);
        edge.setAlpha(200);
        p.save();
        p.translate(z.position.x, z.position.y);
        p.rotate(z.heading * 180.0 / std::numbers::pi);
        QPen pen = cosmetic(edge, 1.5);
        pen.setStyle(Qt::DashLine);
        p.setPen(pen);
        p.setBrush(fill);
        p.drawRect(QRectF(-z.size.x / 2, -z.size.y / 2, z.size.x, z.size.y));
        p.restore();
    }
    if (m_wallScene != m_snapshot->scene.get())
        rebuildWallPath();
    p.setPen(cosmetic(kWallEdge, 1));
    p.setBrush(kWallFill);
    p.drawPath(m_wallPath);
    p.resetTransform();

    // Zone names, in screen space so they stay upright and readable.
    QFont f = m_view.font;
    f.setPointSizeF(f.pointSizeF() * 0.9);
    f.setBold(true);
    p.setFont(f);
    for (const ZoneSpec& z : scene.zones) {
        const QPointF topLeft = world.map(QPointF(z.position.x - z.size.x / 2, z.position.y + z.size.y / 2));
        p.setPen(colourOf(z.colour).darker(220));
        p.drawText(topLeft + QPointF(4, QFontMetricsF(f).ascent() + 2), z.name);
    }
}

void WorldPainter::paintTrails(QPainter& p, const std::vector<TrailBuffer>& trails)
{
    QPolygonF run;
    run.reserve(static_cast<qsizetype>(TrailBuffer::kCapacity) + 1);
    const int bands = std::max(1, m_detail.fadeBands);
    const double worldStep = m_detail.trailStep / m_view.scale;
    const double worldStep2 = worldStep * worldStep;
    p.setRenderHint(QPainter::Antialiasing, m_detail.smoothTrails);
    // The world rectangle on screen, a little larger: trails wholly outside it are skipped.
    const double margin = 4 / m_view.scale;
    const Vec2 lo{m_view.centre.x() - m_view.size.width() / 2.0 / m_view.scale - margin,
                  m_view.centre.y() - m_view.size.height() / 2.0 / m_view.scale - margin};
    const Vec2 hi{m_view.centre.x() + m_view.size.width() / 2.0 / m_view.scale + margin,
                  m_view.centre.y() + m_view.size.height() / 2.0 / m_view.scale + margin};
    for (size_t r = 0; r < trails.size() && r < m_snapshot->robots.size(); ++r) {
        const TrailBuffer& t = trails[r];
        if (t.size() < 2)
            continue;
        const Vec2 robot = positionOf(BodyKind::Robot, static_cast<int>(r));
        const Vec2 bmin{std::min(t.boundsMin().x, robot.x), std::min(t.boundsMin().y, robot.y)};
        const Vec2 bmax{std::max(t.boundsMax().x, robot.x), std::max(t.boundsMax().y, robot.y)};
        if (bmax.x < lo.x || bmin.x > hi.x || bmax.y < lo.y || bmin.y > hi.y)
            continue;
        const QColor base = colourOf(m_snapshot->scene->robots[static_cast<qsizetype>(r)].colour);
        int band = 0;
        run.clear();
        auto flush = [&] {
            if (run.size() >= 2) {
                QColor c = base;
                c.setAlpha(35 + 190 * (band + 1) / bands);
                // A one-pixel cosmetic pen takes the raster engine's fast line path (wider
                // pens go through the general stroker, several times slower for long trails).
                p.setPen(cosmetic(c, 1));
                p.drawPolyline(run);
            }
        };
        // Band b starts at entry ceil(b * size / bands): no division per point.
        const size_t n = t.size();
        size_t nextBand = (n + static_cast<size_t>(bands) - 1) / static_cast<size_t>(bands);
        bool gap = true;   // the next point starts a new line
        Vec2 last{0, 0};   // the last point drawn (world)
        t.forEach([&](size_t i, Vec2 v) {
            if (TrailBuffer::isBreak(v)) {
                flush();
                run.clear();
                gap = true;
                return;
            }
            if (i >= nextBand) {
                flush();
                run.clear();
                if (!gap)
                    run << screen(last); // keep the line continuous across bands
                while (i >= nextBand) {
                    ++band;
                    nextBand = ((static_cast<size_t>(band) + 1) * n + static_cast<size_t>(bands) - 1) / static_cast<size_t>(bands);
                }
            }
            // Points closer on screen than a pixel or two add nothing to the line but cost: a
            // swarm seen whole has hundreds of thousands of them (compared in world units, so
            // only the points drawn are transformed).
            if (!gap) {
                const double dx = v.x - last.x, dy = v.y - last.y;
                if (dx * dx + dy * dy < worldStep2)
                    return;
            }
            gap = false;
            last = v;
            run << screen(v);
        });
        // Join the newest point to the robot itself.
        if (!run.isEmpty())
            run << screen(robot);
        flush();
    }
    p.setRenderHint(QPainter::Antialiasing, true);
}

void WorldPainter::paintRays(QPainter& p)
{
    const Scene& scene = *m_snapshot->scene;
    QVector<QLineF> sonar;
    for (size_t r = 0; r < m_snapshot->robots.size(); ++r) {
        // In a crowd only the featured robots' rays: thousands of short rays are a blur.
        if (!featured(r) && (!m_detail.allRays || !m_inView[r]))
            continue;
        const RobotFrame& f = m_snapshot->robots[r];
        const RobotSpecScene& spec = scene.robots[static_cast<qsizetype>(r)];
        const double c = std::cos(f.heading), s = std::sin(f.heading);
        auto toWorldPt = [&](Vec2 local) { return QPointF(f.position.x + c * local.x - s * local.y, f.position.y + s * local.x + c * local.y); };
        if (!f.laserHits.empty()) {
            QPolygonF fan;
            fan.reserve(static_cast<qsizetype>(f.laserHits.size()) + 1);
            fan << toWorldPt(spec.laser.origin);
            for (const Vec2& h : f.laserHits)
                fan << QPointF(h.x, h.y);
            // The translucent fill needs no antialiasing (its edge line has it), which halves its cost.
            p.setRenderHint(QPainter::Antialiasing, false);
            p.setPen(Qt::NoPen);
            p.setBrush(kLaserFill);
            p.drawPolygon(fan);
            p.setRenderHint(QPainter::Antialiasing, true);
            p.setPen(cosmetic(kLaserEdge, 1));
            p.setBrush(Qt::NoBrush);
            p.drawPolyline(fan.constData() + 1, fan.size() - 1);
        }
        for (size_t k = 0; k < f.sonarHits.size() && k < spec.sonar.beams.size(); ++k)
            sonar << QLineF(toWorldPt(spec.sonar.beams[k].origin), QPointF(f.sonarHits[k].x, f.sonarHits[k].y));
    }
    p.setPen(cosmetic(kSonarRay, 1));
    p.drawLines(sonar);
}

void WorldPainter::paintObjects(QPainter& p, bool held)
{
    const Scene& scene = *m_snapshot->scene;
    for (size_t i = 0; i < m_snapshot->objects.size(); ++i) {
        const ObjectFrame& o = m_snapshot->objects[i];
        if ((o.heldBy >= 0) != held)
            continue;
        const ObjectSpec& spec = scene.objects[static_cast<qsizetype>(i)];
        const QColor c = colourOf(spec.colour);
        const Vec2 pos = positionOf(BodyKind::Object, static_cast<int>(i));
        p.save();
        p.translate(pos.x, pos.y);
        p.rotate(headingOf(BodyKind::Object, static_cast<int>(i)) * 180.0 / std::numbers::pi);
        p.setPen(cosmetic(c.darker(180), o.delivered ? 2.0 : 1.2));
        p.setBrush(c);
        p.drawPolygon(polygonOf(spec.shape));
        p.restore();
    }
}

void WorldPainter::paintRobots(QPainter& p)
{
    const Scene& scene = *m_snapshot->scene;
    const double minRadius = ViewDetail::kMinBodyPixels / 2 / m_view.scale; // metres
    struct Dot {
        QPointF at;
        QColor colour;
    };
    std::vector<Dot> dots;
    for (size_t r = 0; r < m_snapshot->robots.size(); ++r) {
        if (!m_inView[r])
            continue;
        const RobotFrame& f = m_snapshot->robots[r];
        const RobotSpecScene& spec = scene.robots[static_cast<qsizetype>(r)];
        const QColor c = colourOf(spec.colour);
        const Vec2 pos = positionOf(BodyKind::Robot, static_cast<int>(r));
        const double heading = headingOf(BodyKind::Robot, static_cast<int>(r));
        if (static_cast<int>(r) == m_view.selected) {
            QColor halo = kSelection;
            halo.setAlpha(60);
            p.setPen(cosmetic(kSelection, 2));
            p.setBrush(halo);
            // At least a few pixels around the body, so a tiny robot's selection shows.
            const double rad = std::max(spec.radius + 0.1, spec.radius + 5 / m_view.scale);
            p.drawEllipse(QPointF(pos.x, pos.y), rad, rad);
        }
        if (spec.radius < minRadius && !spec.gripper.present) {
            // Too small to show its shape: a dot of the robot's colour, large enough to see
            // (drawn after the loop, in screen pixels).
            dots.push_back({screen(pos), c});
            continue;
        }
        p.save();
        p.translate(pos.x, pos.y);
        p.rotate(heading * 180.0 / std::numbers::pi);
        if (spec.gripper.present) {
            const GripperSpec& g = spec.gripper;
            const double t = 0.03;
            double half = g.width / 2;
            if (!f.gripperOpen) {
                half = 0.02;
                if (f.held >= 0 && f.held < scene.objects.size())
                    half = std::min(g.width / 2, scene.objects[f.held].radius * 0.72 + t / 2);
            }
            const QColor gc = colourOf(g.colour);
            p.setPen(cosmetic(gc.darker(170), 1));
            p.setBrush(gc);
            p.drawRect(QRectF(g.origin.x - t / 2, g.origin.y - g.width / 2 - t / 2, t, g.width + t));
            p.drawRect(QRectF(g.origin.x, g.origin.y + half - t / 2, g.reach, t));
            p.drawRect(QRectF(g.origin.x, g.origin.y - half - t / 2, g.reach, t));
        }
        p.setPen(cosmetic(c.darker(190), 1.4));
        p.setBrush(c);
        const QPolygonF body = polygonOf(spec.shape);
        if (body.size() >= 3)
            p.drawPolygon(body);
        else
            p.drawEllipse(QPointF(0, 0), spec.radius, spec.radius);
        double front = spec.radius;
        if (body.size() >= 3) {
            front = 0;
            for (const QPointF& v : body)
                front = std::max(front, v.x());
        }
        p.setPen(cosmetic(contrastOn(c), 2));
        p.drawLine(QPointF(0, 0), QPointF(front * 0.9, 0));
        p.restore();
    }
    if (dots.empty())
        return;
    // Aliased squares with the corners cut: a thousand antialiased ellipses cost milliseconds.
    const QTransform world = p.transform();
    p.resetTransform();
    p.setRenderHint(QPainter::Antialiasing, false);
    p.setPen(Qt::NoPen);
    const double d = ViewDetail::kMinBodyPixels;
    for (const Dot& dot : dots) {
        const QPointF tl(std::round(dot.at.x() - d / 2), std::round(dot.at.y() - d / 2));
        p.fillRect(QRectF(tl + QPointF(1, 0), QSizeF(d - 2, d)), dot.colour);
        p.fillRect(QRectF(tl + QPointF(0, 1), QSizeF(d, d - 2)), dot.colour);
    }
    p.setRenderHint(QPainter::Antialiasing, true);
    p.setTransform(world);
}

void WorldPainter::paintLabels(QPainter& p)
{
    const Scene& scene = *m_snapshot->scene;
    QFont f = m_view.font;
    f.setPointSizeF(f.pointSizeF() * 0.9);
    if (f != m_labelFont) {
        m_labelFont = f;
        m_labelWidths.clear();
    }
    p.setFont(f);
    const QFontMetricsF fm(f);
    const size_t n = m_snapshot->robots.size();
    auto textOf = [&](size_t r) {
        const RobotFrame& rf = m_snapshot->robots[r];
        return rf.controlled ? (rf.behaviour.isEmpty() ? tr("(idle)") : rf.behaviour)
                             : tr("%1 (uncontrolled)").arg(scene.robots[static_cast<qsizetype>(r)].name);
    };
    // Candidates, most important first: the selected robot, the hovered one, then the others on
    // screen in scene order (so a label stays with its robot from frame to frame).
    std::vector<int> order;
    int always = 0;
    for (int r : {m_view.selected, m_view.hovered})
        if (r >= 0 && static_cast<size_t>(r) < n && (order.empty() || order.front() != r)) {
            order.push_back(r);
            ++always;
        }
    if (m_detail.allLabels || m_detail.crowdLabels)
        for (size_t r = 0; r < n; ++r)
            if (m_inView[r] && !featured(r))
                order.push_back(static_cast<int>(r));
    std::vector<QRectF> boxes(n);
    std::vector<QString> texts(n);
    const double th = fm.height() + 4;
    for (int r : order) {
        const auto k = static_cast<size_t>(r);
        texts[k] = textOf(k);
        const Vec2 pos = positionOf(BodyKind::Robot, r);
        const QPointF at = screen(pos);
        const double tw = labelWidth(texts[k], fm) + 10;
        const double lift = std::max(scene.robots[r].radius * m_view.scale, ViewDetail::kMinBodyPixels / 2);
        QRectF box(at.x() - tw / 2, at.y() - lift - th - 6, tw, th);
        // Keep labels of robots at the border inside the view.
        box.moveLeft(std::clamp(box.left(), 2.0, std::max(2.0, m_view.size.width() - tw - 2)));
        box.moveTop(std::clamp(box.top(), 2.0, std::max(2.0, m_view.size.height() - th - 2)));
        boxes[k] = box;
    }
    std::vector<int> shown;
    if (m_detail.allLabels) {
        shown = order;
    } else {
        // Thinned out: no label over another, a fifth of the view at most.
        const int maxLabels = static_cast<int>(std::clamp(double(m_view.size.width()) * m_view.size.height() / 4000.0, 8.0, 400.0));
        shown = placeLabels(boxes, order, always, QSizeF(m_view.size), ViewDetail::kMaxLabelCover, maxLabels);
    }
    m_labelled = std::move(shown);
    // Painted in reverse so the most important label lies on top.
    for (auto it = m_labelled.rbegin(); it != m_labelled.rend(); ++it) {
        const auto k = static_cast<size_t>(*it);
        const RobotFrame& rf = m_snapshot->robots[k];
        const bool selected = *it == m_view.selected;
        p.setPen(selected ? QPen(kSelection, 1.2) : QPen(QColor(0, 0, 0, 70), 1));
        p.setBrush(QColor(255, 255, 255, 225));
        p.drawRoundedRect(boxes[k], 4, 4);
        p.setPen(rf.controlled ? QColor(32, 32, 32) : QColor(120, 120, 120));
        p.drawText(boxes[k], Qt::AlignCenter, texts[k]);
    }
}

void WorldPainter::paintScaleBar(QPainter& p)
{
    const double step = niceStep(m_view.scale, 70);
    const double len = step * m_view.scale;
    const QPointF a(14, m_view.size.height() - 16);
    const QPointF b = a + QPointF(len, 0);
    // A light plate keeps the bar readable over walls and rays.
    p.setRenderHint(QPainter::Antialiasing, true);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(255, 255, 255, 190));
    p.drawRoundedRect(QRectF(a.x() - 8, a.y() - 26, len + 16, 34), 4, 4);
    p.setRenderHint(QPainter::Antialiasing, false);
    p.setPen(QPen(QColor(60, 60, 60), 2));
    p.drawLine(a, b);
    p.drawLine(a, a - QPointF(0, 5));
    p.drawLine(b, b - QPointF(0, 5));
    QFont f = m_view.font;
    f.setPointSizeF(f.pointSizeF() * 0.85);
    p.setFont(f);
    const QString text = step >= 1 ? tr("%1 m").arg(step) : tr("%1 cm").arg(step * 100);
    p.drawText(QRectF(a.x(), a.y() - 22, len, 16), Qt::AlignCenter, text);
}

} // namespace bebal
