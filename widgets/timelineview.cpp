#include "widgets/timelineview.h"

#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QScrollBar>
#include <QToolTip>
#include <QWheelEvent>
#include <algorithm>
#include <array>
#include <cmath>

namespace bebal {

namespace {

/// Twenty colours distinct side by side and readable under black text (Tableau's ten, the grey
/// swapped for cyan so that it is not taken for "none", then ten more).
constexpr std::array<QRgb, 20> kPalette = {0x4e79a7, 0xf28e2b, 0x59a14f, 0xe15759, 0x76b7b2, 0xedc948, 0xb07aa1,
                                           0xff9da7, 0x9c755f, 0x17becf, 0x8cd17d, 0xd37295, 0xb6992d, 0x499894,
                                           0xa0cbe8, 0xffbe7d, 0x79706e, 0xd4a6c8, 0x86bcb6, 0xbcbd22};
constexpr double kZoomStep = 1.25;

QString seconds(double s) { return QString::number(s, 'f', 2); }

/// A "nice" ruler step (1, 2 or 5 × 10^k seconds) for at least `minPixels` between ticks.
double tickStep(double pps, double minPixels)
{
    const double raw = minPixels / std::max(pps, 1e-9);
    const double base = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (base * m >= raw)
            return base * m;
    return base * 10;
}

} // namespace

TimelineView::TimelineView(QWidget* parent) : QAbstractScrollArea(parent)
{
    setObjectName(QStringLiteral("timelineView"));
    viewport()->setMouseTracking(true);
    viewport()->setAutoFillBackground(true);
    viewport()->setBackgroundRole(QPalette::Base);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOn);
    setVerticalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    horizontalScrollBar()->setSingleStep(20);
    verticalScrollBar()->setSingleStep(kRowHeight);
    // Scrolling by hand stops following the cursor.
    connect(horizontalScrollBar(), &QScrollBar::actionTriggered, this, [this] {
        if (!m_adjusting)
            setFollowing(false);
    });
    setMinimumHeight(kHeaderHeight + 2 * kRowHeight + 20);
}

TimelineView::~TimelineView() = default;

QColor TimelineView::behaviourColour(int behaviour)
{
    if (behaviour < 0)
        return QColor(0xdd, 0xdd, 0xdd);
    return QColor::fromRgb(kPalette[static_cast<size_t>(behaviour) % kPalette.size()]);
}

double TimelineView::totalSeconds() const
{
    return double(std::max(m_timeline.cycles(), m_cursorSteps)) * m_interval;
}

double TimelineView::xOfTime(double t) const
{
    return kNameWidth + t * m_pps - horizontalScrollBar()->value();
}

int TimelineView::yOfRow(int row) const
{
    return kHeaderHeight + row * kRowHeight - verticalScrollBar()->value();
}

int TimelineView::rowAt(int y) const
{
    if (y < kHeaderHeight)
        return -1;
    const int row = (y - kHeaderHeight + verticalScrollBar()->value()) / kRowHeight;
    return row >= 0 && row < m_rows.size() ? row : -1;
}

qint64 TimelineView::stepsAt(double x) const
{
    const double t = (x - kNameWidth + horizontalScrollBar()->value()) / m_pps;
    if (t < 0)
        return 0;
    const auto cycle = static_cast<qint64>(std::floor(t / m_interval));
    return std::clamp<qint64>(cycle + 1, 0, m_timeline.cycles());
}

void TimelineView::setConditions(const QHash<QString, QStringList>& conditions, const QStringList& priority)
{
    m_conditions = conditions;
    m_priority = priority;
}

void TimelineView::setTrace(const LiveTrace& trace)
{
    acquireQueuedCopy(trace); // it may come from the session's thread
    trace.timeline.applyTo(m_timeline);
    m_interval = trace.interval > 0 ? trace.interval : 0.1;
    const bool moved = trace.steps != m_cursorSteps;
    m_cursorSteps = trace.steps;
    if (m_fitted)
        fitAll();
    else
        updateScrollBars();
    if (moved && m_follow)
        keepCursorInSight();
    viewport()->update();
}

void TimelineView::setSnapshot(const Snapshot& snapshot)
{
    if (!snapshot.scene) {
        m_scene.reset();
        m_rows.clear();
        m_controlled.clear();
        m_timeline.reset(0);
        m_cursorSteps = 0;
        updateScrollBars();
        viewport()->update();
        return;
    }
    bool changed = snapshot.scene != m_scene || m_controlled.size() != snapshot.robots.size();
    for (size_t i = 0; !changed && i < snapshot.robots.size(); ++i)
        changed = (m_controlled[i] != 0) != snapshot.robots[i].controlled;
    if (!changed)
        return;
    m_scene = snapshot.scene;
    m_controlled.assign(snapshot.robots.size(), 0);
    m_rows.clear();
    for (size_t i = 0; i < snapshot.robots.size(); ++i) {
        m_controlled[i] = snapshot.robots[i].controlled ? 1 : 0;
        if (snapshot.robots[i].controlled)
            m_rows << static_cast<int>(i);
    }
    updateScrollBars();
    viewport()->update();
}

void TimelineView::setSelectedRobot(int robot)
{
    if (robot == m_selected)
        return;
    m_selected = robot;
    const auto row = static_cast<int>(m_rows.indexOf(robot));
    if (row >= 0) {
        const int top = row * kRowHeight;
        const int visible = viewport()->height() - kHeaderHeight;
        QScrollBar* v = verticalScrollBar();
        if (top < v->value() || top + kRowHeight > v->value() + visible)
            v->setValue(std::max(0, top - visible / 2));
    }
    viewport()->update();
}

void TimelineView::zoomAt(double x, double factor)
{
    const double t = (x - kNameWidth + horizontalScrollBar()->value()) / m_pps;
    m_pps = std::clamp(m_pps * factor, kMinPixelsPerSecond, kMaxPixelsPerSecond);
    m_fitted = false;
    updateScrollBars();
    m_adjusting = true;
    horizontalScrollBar()->setValue(static_cast<int>(std::lround(t * m_pps - (x - kNameWidth))));
    m_adjusting = false;
    viewport()->update();
}

void TimelineView::zoomIn()
{
    const double x = m_follow ? xOfTime(double(m_cursorSteps) * m_interval) : kNameWidth + (viewport()->width() - kNameWidth) / 2.0;
    zoomAt(x, kZoomStep);
}

void TimelineView::zoomOut()
{
    const double x = m_follow ? xOfTime(double(m_cursorSteps) * m_interval) : kNameWidth + (viewport()->width() - kNameWidth) / 2.0;
    zoomAt(x, 1 / kZoomStep);
}

void TimelineView::fitAll()
{
    const double width = std::max(50, viewport()->width() - kNameWidth - 12);
    m_pps = std::clamp(width / std::max(totalSeconds(), 1.0), kMinPixelsPerSecond, kMaxPixelsPerSecond);
    m_fitted = true;
    updateScrollBars();
    m_adjusting = true;
    horizontalScrollBar()->setValue(0);
    m_adjusting = false;
    viewport()->update();
}

void TimelineView::setFollowing(bool on)
{
    if (on == m_follow)
        return;
    m_follow = on;
    if (on)
        keepCursorInSight();
    Q_EMIT followingChanged(on);
}

void TimelineView::keepCursorInSight()
{
    const double x = xOfTime(double(m_cursorSteps) * m_interval);
    const int width = viewport()->width();
    if (x >= kNameWidth + 10 && x <= width - 10)
        return;
    m_adjusting = true;
    // Put the cursor at four fifths of the width: the trial's next seconds come into view.
    const double offset = double(m_cursorSteps) * m_interval * m_pps - 0.8 * (width - kNameWidth);
    horizontalScrollBar()->setValue(static_cast<int>(std::lround(std::max(0.0, offset))));
    m_adjusting = false;
}

void TimelineView::updateScrollBars()
{
    m_adjusting = true;
    const int visibleWidth = std::max(1, viewport()->width() - kNameWidth);
    const auto content = static_cast<int>(std::min(2e9, std::ceil(totalSeconds() * m_pps)) + 20);
    QScrollBar* h = horizontalScrollBar();
    h->setPageStep(visibleWidth);
    h->setRange(0, std::max(0, content - visibleWidth));
    const int visibleHeight = std::max(1, viewport()->height() - kHeaderHeight);
    QScrollBar* v = verticalScrollBar();
    v->setPageStep(visibleHeight);
    v->setRange(0, std::max(0, static_cast<int>(m_rows.size()) * kRowHeight - visibleHeight));
    m_adjusting = false;
}

void TimelineView::resizeEvent(QResizeEvent* event)
{
    QAbstractScrollArea::resizeEvent(event);
    if (m_fitted)
        fitAll();
    else
        updateScrollBars();
}

void TimelineView::scrollContentsBy(int, int)
{
    viewport()->update();
}

void TimelineView::wheelEvent(QWheelEvent* event)
{
    if (event->modifiers() & Qt::ControlModifier) {
        const double steps = event->angleDelta().y() / 120.0;
        if (steps != 0)
            zoomAt(event->position().x(), std::pow(kZoomStep, steps));
        event->accept();
        return;
    }
    QAbstractScrollArea::wheelEvent(event);
}

void TimelineView::mousePressEvent(QMouseEvent* event)
{
    if (event->button() != Qt::LeftButton || m_timeline.cycles() == 0) {
        QAbstractScrollArea::mousePressEvent(event);
        return;
    }
    const QPointF pos = event->position();
    const int row = rowAt(static_cast<int>(pos.y()));
    if (row >= 0)
        Q_EMIT robotChosen(m_rows[row]);
    if (pos.x() >= kNameWidth)
        Q_EMIT seekRequested(stepsAt(pos.x()));
    event->accept();
}

bool TimelineView::viewportEvent(QEvent* event)
{
    if (event->type() == QEvent::ToolTip) {
        const auto* help = static_cast<QHelpEvent*>(event);
        const int row = rowAt(help->pos().y());
        if (row < 0 || help->pos().x() < kNameWidth) {
            QToolTip::hideText();
            event->ignore();
            return true;
        }
        const double t = (help->pos().x() - kNameWidth + horizontalScrollBar()->value()) / m_pps;
        const auto cycle = static_cast<qint64>(std::floor(t / m_interval));
        const QString text = describe(m_rows[row], cycle);
        if (text.isEmpty())
            QToolTip::hideText();
        else
            QToolTip::showText(help->globalPos(), text, viewport());
        return true;
    }
    return QAbstractScrollArea::viewportEvent(event);
}

QString TimelineView::describe(int robot, qint64 cycle) const
{
    const int index = m_timeline.runIndexAt(robot, cycle);
    if (index < 0)
        return {};
    const BehaviourRun& run = m_timeline.runs(robot)[static_cast<size_t>(index)];
    const qint64 end = m_timeline.runEnd(robot, index);
    const QString name = m_scene && robot < m_scene->robots.size() ? m_scene->robots[robot].name : QString::number(robot);
    QStringList lines;
    lines << tr("%1, cycle %2 (%3–%4 s)").arg(name).arg(cycle).arg(seconds(double(cycle) * m_interval), seconds(double(cycle + 1) * m_interval));
    const QString behaviour = m_timeline.behaviourNames().value(run.behaviour);
    if (run.behaviour < 0) {
        lines << (run.arbitrated ? tr("No behaviour had control: no candidate's conditions held.")
                                 : tr("No behaviour had control (the robot has finished, or no controller drives it)."));
    } else if (run.arbitrated) {
        lines << tr("Behaviour: %1 — it fired: its conditions held:").arg(behaviour);
        for (const QString& c : m_conditions.value(behaviour))
            lines << QStringLiteral("  ✓ %1").arg(c);
        const auto rank = static_cast<int>(m_priority.indexOf(behaviour));
        if (rank > 0)
            lines << tr("  (the conditions of %1, of higher priority, did not hold)").arg(m_priority.mid(0, rank).join(QStringLiteral(", ")));
    } else {
        lines << tr("Behaviour: %1 — it kept control from an earlier cycle (a wait, or custom code still running); "
                    "its conditions were not checked.").arg(behaviour);
    }
    lines << tr("This stretch: %1–%2 s, cycles %3–%4.")
                 .arg(seconds(double(run.cycle) * m_interval), seconds(double(end) * m_interval))
                 .arg(run.cycle)
                 .arg(end - 1);
    lines << tr("Click to show the trial at this moment.");
    return lines.join(u'\n');
}

void TimelineView::paintEvent(QPaintEvent*)
{
    QPainter p(viewport());
    const int width = viewport()->width();
    const int height = viewport()->height();
    const int first = std::max(0, verticalScrollBar()->value() / kRowHeight);
    for (int row = first; row < m_rows.size(); ++row) {
        const int top = yOfRow(row);
        if (top > height)
            break;
        paintRow(p, row, top, width);
    }
    // The cursor: the moment the world view shows.
    const double cx = xOfTime(double(m_cursorSteps) * m_interval);
    p.setClipRect(QRect(kNameWidth, 0, width - kNameWidth, height));
    p.setPen(QPen(QColor(0xd0, 0x10, 0x10), 2));
    p.drawLine(QPointF(cx, kHeaderHeight - 8), QPointF(cx, height));
    p.setClipping(false);
    paintHeader(p, width);
    if (m_rows.isEmpty()) {
        p.setPen(palette().color(QPalette::PlaceholderText));
        p.drawText(QRect(0, kHeaderHeight, width, height - kHeaderHeight), Qt::AlignCenter,
                   tr("Play the trial: each robot's behaviours appear here, cycle by cycle."));
    }
}

void TimelineView::paintHeader(QPainter& p, int width)
{
    p.fillRect(QRect(0, 0, width, kHeaderHeight), palette().color(QPalette::Window));
    const QFontMetrics fm = p.fontMetrics();
    // Legend: every behaviour seen so far, in its colour.
    int x = 6;
    const int legendY = 2;
    const int box = fm.height() - 4;
    const QStringList& names = m_timeline.behaviourNames();
    for (int i = 0; i < names.size() && x < width; ++i) {
        p.fillRect(QRect(x, legendY + 2, box, box), behaviourColour(i));
        p.setPen(palette().color(QPalette::WindowText));
        p.drawText(QPoint(x + box + 4, legendY + fm.ascent()), names[i]);
        x += box + 12 + fm.horizontalAdvance(names[i]);
    }
    // Ruler.
    const int rulerTop = kHeaderHeight - fm.height() - 2;
    p.setPen(palette().color(QPalette::Mid));
    p.drawLine(0, kHeaderHeight - 1, width, kHeaderHeight - 1);
    const double step = tickStep(m_pps, std::max(60, fm.horizontalAdvance(QStringLiteral("0000.0 s")) + 16));
    const double t0 = std::max(0.0, (horizontalScrollBar()->value()) / m_pps);
    const double t1 = t0 + (width - kNameWidth) / m_pps;
    p.setClipRect(QRect(kNameWidth, 0, width - kNameWidth, kHeaderHeight));
    for (double t = std::floor(t0 / step) * step; t <= t1 + step; t += step) {
        const double tx = xOfTime(t);
        p.setPen(palette().color(QPalette::Mid));
        p.drawLine(QPointF(tx, kHeaderHeight - 6), QPointF(tx, kHeaderHeight - 1));
        p.setPen(palette().color(QPalette::WindowText));
        const int decimals = step < 1 ? (step < 0.1 ? 2 : 1) : 0;
        p.drawText(QPointF(tx + 3, rulerTop + fm.ascent()), tr("%1 s").arg(t, 0, 'f', decimals));
    }
    p.setClipping(false);
    p.setPen(palette().color(QPalette::WindowText));
    p.drawText(QRect(6, rulerTop, kNameWidth - 10, fm.height()), Qt::AlignLeft | Qt::AlignVCenter,
               tr("%1 s").arg(double(m_cursorSteps) * m_interval, 0, 'f', 1));
}

void TimelineView::paintRow(QPainter& p, int row, int top, int width)
{
    const int robot = m_rows[row];
    const QRect band(kNameWidth, top + 2, width - kNameWidth, kRowHeight - 4);
    if (robot == m_selected)
        p.fillRect(QRect(0, top, width, kRowHeight), palette().color(QPalette::Highlight).lighter(170));
    else if (row % 2)
        p.fillRect(QRect(0, top, width, kRowHeight), palette().color(QPalette::AlternateBase));
    p.setPen(palette().color(QPalette::Text));
    const QString name = m_scene && robot < m_scene->robots.size() ? m_scene->robots[robot].name : QString::number(robot);
    p.drawText(QRect(6, top, kNameWidth - 10, kRowHeight), Qt::AlignLeft | Qt::AlignVCenter,
               p.fontMetrics().elidedText(name, Qt::ElideRight, kNameWidth - 10));
    if (robot >= m_timeline.robots() || m_timeline.cycles() == 0)
        return;
    const std::vector<BehaviourRun>& runs = m_timeline.runs(robot);
    // Only the stretches in sight; several in one pixel column are drawn once.
    const double tStart = std::max(0.0, (horizontalScrollBar()->value()) / m_pps);
    const auto firstCycle = static_cast<qint64>(tStart / m_interval);
    int index = std::max(0, m_timeline.runIndexAt(robot, std::min(firstCycle, m_timeline.cycles() - 1)));
    double drawnTo = kNameWidth;
    p.setClipRect(QRect(kNameWidth, top, width - kNameWidth, kRowHeight).intersected(QRect(0, kHeaderHeight, width, viewport()->height())));
    for (; index < static_cast<int>(runs.size()); ++index) {
        const BehaviourRun& run = runs[static_cast<size_t>(index)];
        const double x0 = xOfTime(double(run.cycle) * m_interval);
        if (x0 > width)
            break;
        const double x1 = xOfTime(double(m_timeline.runEnd(robot, index)) * m_interval);
        if (x1 <= drawnTo)
            continue;
        const double left = std::max(x0, drawnTo);
        const double right = std::max(x1, left + 1);
        const QRectF r(left, band.top(), right - left, band.height());
        const QColor colour = behaviourColour(run.behaviour);
        p.fillRect(r, run.behaviour < 0 ? colour : (run.arbitrated ? colour : colour.lighter(135)));
        if (run.behaviour >= 0 && !run.arbitrated)
            p.fillRect(r, QBrush(colour.darker(150), Qt::BDiagPattern));
        drawnTo = right;
    }
    p.setClipping(false);
}

} // namespace bebal
