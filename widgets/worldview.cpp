#include "widgets/worldview.h"

#include "widgets/viewdetail.h"

#include <QAction>
#include <QFile>
#include <QIcon>
#include <QMouseEvent>
#include <QPainter>
#include <QPolygonF>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace bebal {

namespace {

constexpr double kMinScale = 2;     ///< pixels per metre
constexpr double kMaxScale = 2000;
constexpr double kZoomStep = 1.25;

/// The icon of a resource path; none (no warning) when the program has no icon resources (tests, benchmarks).
QIcon iconOf(const QString& path)
{
    return QFile::exists(path) ? QIcon(path) : QIcon();
}

QPolygonF polygonOf(const Polygon& poly)
{
    QPolygonF out;
    out.reserve(static_cast<qsizetype>(poly.points.size()));
    for (const Vec2& v : poly.points)
        out << QPointF(v.x, v.y);
    return out;
}

} // namespace

WorldView::WorldView(QWidget* parent) : QWidget(parent)
{
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setAccessibleName(tr("World view"));
    createActions();
}

WorldView::~WorldView() = default;

void WorldView::createActions()
{
    auto make = [this](const QString& text, const QString& icon, const QKeySequence& key, const QString& tip) {
        auto* a = new QAction(iconOf(icon), text, this);
        a->setShortcut(key);
        a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        a->setToolTip(QStringLiteral("%1 (%2)").arg(tip, key.toString(QKeySequence::NativeText)));
        addAction(a);
        return a;
    };
    m_trailsAction = make(tr("&Trails"), QStringLiteral(":/icons/trails.svg"), QKeySequence(Qt::Key_T), tr("Show the robots' trails"));
    m_trailsAction->setCheckable(true);
    m_trailsAction->setChecked(m_trails);
    connect(m_trailsAction, &QAction::toggled, this, &WorldView::setTrailsVisible);
    m_raysAction = make(tr("Sensor &rays"), QStringLiteral(":/icons/rays.svg"), QKeySequence(Qt::Key_R), tr("Show sonar and laser rays"));
    m_raysAction->setCheckable(true);
    m_raysAction->setChecked(m_rays);
    connect(m_raysAction, &QAction::toggled, this, &WorldView::setRaysVisible);
    m_followAction = make(tr("&Follow robot"), QStringLiteral(":/icons/follow.svg"), QKeySequence(Qt::Key_F), tr("Keep the selected robot in the centre"));
    m_followAction->setCheckable(true);
    connect(m_followAction, &QAction::toggled, this, &WorldView::setFollowing);
    m_zoomInAction = make(tr("Zoom &in"), QStringLiteral(":/icons/zoom-in.svg"), QKeySequence(Qt::Key_Plus), tr("Zoom in"));
    m_zoomInAction->setShortcuts({QKeySequence(Qt::Key_Plus), QKeySequence(Qt::Key_Equal), QKeySequence::ZoomIn});
    connect(m_zoomInAction, &QAction::triggered, this, &WorldView::zoomIn);
    m_zoomOutAction = make(tr("Zoom &out"), QStringLiteral(":/icons/zoom-out.svg"), QKeySequence(Qt::Key_Minus), tr("Zoom out"));
    m_zoomOutAction->setShortcuts({QKeySequence(Qt::Key_Minus), QKeySequence::ZoomOut});
    connect(m_zoomOutAction, &QAction::triggered, this, &WorldView::zoomOut);
    m_fitAction = make(tr("&Whole world"), QStringLiteral(":/icons/zoom-fit.svg"), QKeySequence(Qt::Key_Home), tr("Show the world file's initial view"));
    connect(m_fitAction, &QAction::triggered, this, &WorldView::fitToWorld);
}

int WorldView::trailLength(int robot) const
{
    if (robot < 0 || static_cast<size_t>(robot) >= m_trailBuffers.size())
        return 0;
    return m_trailBuffers[static_cast<size_t>(robot)].pointCount();
}

QPointF WorldView::toScreen(Vec2 world) const
{
    return {width() / 2.0 + (world.x - m_centre.x()) * m_scale, height() / 2.0 - (world.y - m_centre.y()) * m_scale};
}

Vec2 WorldView::toWorld(QPointF screen) const
{
    return {m_centre.x() + (screen.x() - width() / 2.0) / m_scale, m_centre.y() - (screen.y() - height() / 2.0) / m_scale};
}

void WorldView::setSnapshot(const Snapshot& snapshot)
{
    const bool newLoad = snapshot.loadId != m_loadId;
    if (snapshot.epoch != m_epoch || newLoad) {
        m_epoch = snapshot.epoch;
        clearTrails();
        m_overrideActive = false;
    }
    m_snapshot = snapshot;
    if (m_trailBuffers.size() != m_snapshot.robots.size())
        m_trailBuffers.resize(m_snapshot.robots.size());
    for (size_t i = 0; i < m_snapshot.robots.size(); ++i) {
        const RobotFrame& f = m_snapshot.robots[i];
        TrailBuffer& t = m_trailBuffers[i];
        if (f.trailBreak)
            t.pushBreak();
        for (const Vec2& p : f.trail)
            t.push(p);
    }
    if (m_overrideActive && m_drag == Drag::None) {
        // The session confirmed the drop (or moved on): stop painting the local pose.
        const Vec2 at = [&] {
            const Hit h = m_overrideHit;
            if (h.kind == BodyKind::Robot && static_cast<size_t>(h.index) < m_snapshot.robots.size())
                return m_snapshot.robots[static_cast<size_t>(h.index)].position;
            if (h.kind == BodyKind::Object && static_cast<size_t>(h.index) < m_snapshot.objects.size())
                return m_snapshot.objects[static_cast<size_t>(h.index)].position;
            return m_overridePos;
        }();
        if ((at - m_overridePos).length() < 1e-3 || ++m_overrideFrames > 30)
            m_overrideActive = false;
    }
    if (newLoad) {
        m_loadId = snapshot.loadId;
        if (m_selected >= static_cast<int>(m_snapshot.robots.size()))
            m_selected = -1;
        if (m_hovered >= static_cast<int>(m_snapshot.robots.size()))
            m_hovered = -1;
        // A new world opens whole; the same world loaded again (after saving an edit) keeps
        // the zoom and position the user chose.
        const QString file = m_snapshot.scene ? m_snapshot.scene->fileName : QString();
        if (m_fitted || file != m_worldFile || file.isEmpty())
            fitToWorld();
        m_worldFile = file;
    }
    if (m_follow || (m_centrePending && m_selected >= 0)) {
        followSelected();
        m_centrePending = false;
    }
    update();
}

void WorldView::centreOnRobot(int index)
{
    m_selected = index >= 0 ? index : -1;
    m_centrePending = m_selected >= 0;
    if (m_centrePending && m_selected < static_cast<int>(m_snapshot.robots.size()))
        followSelected(); // now, with the pose known; again with the frame of the hit
    update();
}

void WorldView::clearTrails()
{
    m_trailBuffers.clear();
    m_trailBuffers.resize(m_snapshot.robots.size());
    update();
}

void WorldView::setTrailsVisible(bool on)
{
    if (on == m_trails)
        return;
    m_trails = on;
    m_trailsAction->setChecked(on);
    update();
    Q_EMIT trailsVisibleChanged(on);
}

void WorldView::setRaysVisible(bool on)
{
    if (on == m_rays)
        return;
    m_rays = on;
    m_raysAction->setChecked(on);
    update();
    Q_EMIT raysVisibleChanged(on);
}

void WorldView::setFollowing(bool on)
{
    if (on == m_follow)
        return;
    m_follow = on;
    m_followAction->setChecked(on);
    if (on)
        followSelected();
    update();
    Q_EMIT followingChanged(on);
}

void WorldView::setSelectedRobot(int index)
{
    // Not checked against the current snapshot: a selection may arrive before the first frame
    // of a new world (painting ignores an index the frame does not have).
    m_selected = index >= 0 ? index : -1;
    if (m_follow)
        followSelected();
    update();
}

void WorldView::followSelected()
{
    const int r = m_selected >= 0 ? m_selected : 0;
    if (r < static_cast<int>(m_snapshot.robots.size())) {
        const Vec2 p = posePosition(BodyKind::Robot, r);
        m_centre = QPointF(p.x, p.y);
        m_fitted = false;
    }
}

void WorldView::zoomIn()
{
    zoomAt(QPointF(width() / 2.0, height() / 2.0), kZoomStep);
}

void WorldView::zoomOut()
{
    zoomAt(QPointF(width() / 2.0, height() / 2.0), 1 / kZoomStep);
}

void WorldView::zoomAt(QPointF screen, double factor)
{
    const Vec2 before = toWorld(screen);
    m_scale = std::clamp(m_scale * factor, kMinScale, kMaxScale);
    if (!m_follow) {
        // Keep the world point under the cursor where it is.
        const Vec2 after = toWorld(screen);
        m_centre += QPointF(before.x - after.x, before.y - after.y);
    }
    m_fitted = false;
    update();
}

void WorldView::fitToWorld()
{
    m_fitted = true;
    const Scene* scene = m_snapshot.scene.get();
    if (!scene || width() <= 0 || height() <= 0) {
        update();
        return;
    }
    const FittedView fitted = fitView(*scene, QSizeF(size()));
    m_scale = std::clamp(fitted.scale, kMinScale, kMaxScale);
    m_centre = fitted.centre;
    if (m_follow)
        followSelected();
    m_fitted = !m_follow;
    update();
}

void WorldView::resizeEvent(QResizeEvent* event)
{
    QWidget::resizeEvent(event);
    if (m_fitted)
        fitToWorld();
}

Vec2 WorldView::posePosition(BodyKind kind, int index) const
{
    if (m_overrideActive && m_overrideHit.kind == kind && m_overrideHit.index == index)
        return m_overridePos;
    if (kind == BodyKind::Robot)
        return m_snapshot.robots[static_cast<size_t>(index)].position;
    return m_snapshot.objects[static_cast<size_t>(index)].position;
}

double WorldView::poseHeading(BodyKind kind, int index) const
{
    if (m_overrideActive && m_overrideHit.kind == kind && m_overrideHit.index == index)
        return m_overrideHeading;
    if (kind == BodyKind::Robot)
        return m_snapshot.robots[static_cast<size_t>(index)].heading;
    return m_snapshot.objects[static_cast<size_t>(index)].heading;
}

// --- painting -------------------------------------------------------------------------------

void WorldView::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    paintFrame(p, size());
    p.end();
    m_paintedSequence = m_snapshot.sequence;
    Q_EMIT framePainted(m_snapshot.sequence, m_snapshot.time);
}

void WorldView::paintFrame(QPainter& painter, QSize size)
{
    WorldPainter::View view;
    view.size = size;
    view.scale = m_scale;
    view.centre = m_centre;
    view.selected = m_selected;
    view.hovered = m_hovered;
    view.trails = m_trails;
    view.rays = m_rays;
    view.font = font();
    std::optional<WorldPainter::Moved> moved;
    if (m_overrideActive)
        moved = WorldPainter::Moved{m_overrideHit.kind, m_overrideHit.index, m_overridePos, m_overrideHeading};
    m_painter.paint(painter, m_snapshot, m_trailBuffers, view, moved);
}

// --- interaction ----------------------------------------------------------------------------

WorldView::Hit WorldView::hitTest(QPointF screen) const
{
    if (!m_snapshot.scene || m_snapshot.robots.size() != static_cast<size_t>(m_snapshot.scene->robots.size())
        || m_snapshot.objects.size() != static_cast<size_t>(m_snapshot.scene->objects.size()))
        return {};
    const Vec2 w = toWorld(screen);
    const double slop = 4 / m_scale; // a few pixels of tolerance for small bodies
    // Small bodies are hit within a few pixels of their (drawn) centre.
    const double minReach = ViewDetail::kMinBodyPixels / 2 / m_scale;
    auto inside = [&](const Polygon& shape, double radius, Vec2 pos, double heading) {
        const double dx = w.x - pos.x, dy = w.y - pos.y;
        const double reach = std::max(radius, minReach) + slop;
        if (dx * dx + dy * dy > reach * reach)
            return false; // outside the bounding circle: most bodies of a swarm
        const double c = std::cos(heading), s = std::sin(heading);
        const QPointF local(c * dx + s * dy, -s * dx + c * dy);
        if (shape.points.size() >= 3 && polygonOf(shape).containsPoint(local, Qt::OddEvenFill))
            return true;
        return std::hypot(dx, dy) <= std::max(std::min(radius, 0.12), minReach) + slop;
    };
    const Scene& scene = *m_snapshot.scene;
    // Of the robots in reach, the one nearest the cursor (in a swarm seen whole, several are
    // within a few pixels); on a tie, the one painted on top.
    int nearest = -1;
    double nearestDistance = 0;
    for (int r = static_cast<int>(m_snapshot.robots.size()) - 1; r >= 0; --r) {
        const Vec2 pos = posePosition(BodyKind::Robot, r);
        if (!inside(scene.robots[r].shape, scene.robots[r].radius, pos, poseHeading(BodyKind::Robot, r)))
            continue;
        const double d = (pos - w).lengthSquared();
        if (nearest < 0 || d < nearestDistance) {
            nearest = r;
            nearestDistance = d;
        }
    }
    if (nearest >= 0)
        return {BodyKind::Robot, nearest};
    for (int o = static_cast<int>(m_snapshot.objects.size()) - 1; o >= 0; --o) {
        if (m_snapshot.objects[static_cast<size_t>(o)].heldBy >= 0)
            continue;
        if (inside(scene.objects[o].shape, scene.objects[o].radius, posePosition(BodyKind::Object, o), poseHeading(BodyKind::Object, o)))
            return {BodyKind::Object, o};
    }
    return {};
}

void WorldView::mousePressEvent(QMouseEvent* event)
{
    m_pressPos = m_lastPos = event->position();
    m_moved = false;
    if (event->button() != Qt::LeftButton) {
        m_drag = event->button() == Qt::MiddleButton ? Drag::Pan : Drag::None;
        return;
    }
    const Hit hit = hitTest(event->position());
    if (hit.index >= 0 && hit.kind == BodyKind::Robot && hit.index != m_selected) {
        setSelectedRobot(hit.index);
        Q_EMIT robotSelected(hit.index);
    }
    if (hit.index >= 0 && !m_snapshot.running) {
        m_dragHit = hit;
        const Vec2 pos = posePosition(hit.kind, hit.index);
        const Vec2 w = toWorld(event->position());
        m_grabOffset = pos - w;
        m_turnStart = poseHeading(hit.kind, hit.index);
        m_turnAngle0 = std::atan2(w.y - pos.y, w.x - pos.x);
        m_drag = (event->modifiers() & Qt::ShiftModifier) ? Drag::Turn : Drag::Move;
        setCursor(Qt::ClosedHandCursor);
        return;
    }
    m_drag = hit.index >= 0 ? Drag::None : Drag::Pan;
}

void WorldView::mouseMoveEvent(QMouseEvent* event)
{
    const QPointF pos = event->position();
    Q_EMIT cursorMoved(QPointF(toWorld(pos).x, toWorld(pos).y));
    if ((pos - m_pressPos).manhattanLength() > 3)
        m_moved = true;
    switch (m_drag) {
    case Drag::Pan: {
        const QPointF d = pos - m_lastPos;
        m_centre -= QPointF(d.x() / m_scale, -d.y() / m_scale);
        m_fitted = false;
        if (m_follow)
            setFollowing(false);
        update();
        break;
    }
    case Drag::Move:
    case Drag::Turn: {
        if (!m_moved)
            break;
        const Vec2 w = toWorld(pos);
        Vec2 at = posePosition(m_dragHit.kind, m_dragHit.index);
        double heading = poseHeading(m_dragHit.kind, m_dragHit.index);
        if (m_drag == Drag::Move) {
            at = w + m_grabOffset;
        } else {
            heading = std::remainder(m_turnStart + std::atan2(w.y - at.y, w.x - at.x) - m_turnAngle0, 2 * std::numbers::pi);
        }
        m_overrideActive = true;
        m_overrideHit = m_dragHit;
        m_overridePos = at;
        m_overrideHeading = heading;
        m_overrideFrames = 0;
        update();
        Q_EMIT moveRequested(m_dragHit.kind, m_dragHit.index, at.x, at.y, heading);
        break;
    }
    case Drag::None:
        if (!(event->buttons() & Qt::LeftButton)) {
            const Hit hit = hitTest(pos);
            setCursor(hit.index >= 0 && !m_snapshot.running ? Qt::OpenHandCursor : (hit.index >= 0 ? Qt::PointingHandCursor : Qt::ArrowCursor));
            const int hovered = hit.index >= 0 && hit.kind == BodyKind::Robot ? hit.index : -1;
            if (hovered != m_hovered) {
                m_hovered = hovered;
                update();
            }
        }
        break;
    }
    m_lastPos = pos;
}

void WorldView::mouseReleaseEvent(QMouseEvent* event)
{
    if (m_drag == Drag::Pan && !m_moved && event->button() == Qt::LeftButton && m_selected >= 0) {
        setSelectedRobot(-1);
        Q_EMIT robotSelected(-1);
    }
    m_overrideFrames = 0;
    m_drag = Drag::None;
    const Hit hit = hitTest(event->position());
    setCursor(hit.index >= 0 && !m_snapshot.running ? Qt::OpenHandCursor : Qt::ArrowCursor);
}

void WorldView::wheelEvent(QWheelEvent* event)
{
    const double notches = event->angleDelta().y() / 120.0;
    if (notches != 0)
        zoomAt(event->position(), std::pow(1.2, notches));
    event->accept();
}

void WorldView::leaveEvent(QEvent* event)
{
    QWidget::leaveEvent(event);
    if (m_hovered >= 0) {
        m_hovered = -1;
        update();
    }
    if (m_drag == Drag::None)
        unsetCursor();
}

} // namespace bebal
