#include "widgets/heatmapview.h"

#include "core/formats/textfile.h"
#include "widgets/viewdetail.h"

#include <QBuffer>
#include <QPaintEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>

namespace bebal {

HeatMapView::HeatMapView(QWidget* parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("heatMapView"));
    setMinimumSize(320, 240);
    setAttribute(Qt::WA_OpaquePaintEvent);
}

void HeatMapView::setWorld(const Snapshot& snapshot)
{
    m_snapshot = snapshot;
    // Only the world: no trails, no rays, no one selected.
    m_snapshot.raysIncluded = false;
    m_snapshot.selected.reset();
    for (RobotFrame& r : m_snapshot.robots) {
        r.trail.clear();
        r.behaviour.clear();
    }
    update();
}

void HeatMapView::setGrid(std::optional<HeatMapGrid> grid)
{
    m_grid = std::move(grid);
    update();
}

QColor HeatMapView::colourFor(qint64 count, qint64 max)
{
    if (count <= 0 || max <= 0)
        return QColor(0, 0, 0, 0);
    const double t = std::sqrt(std::clamp(static_cast<double>(count) / static_cast<double>(max), 0.0, 1.0));
    // Pale yellow → orange → dark red, more opaque as it gets hotter.
    const QColor a(255, 240, 120), b(240, 120, 20), c(150, 0, 20);
    auto mix = [](const QColor& x, const QColor& y, double f) {
        return QColor::fromRgbF(static_cast<float>(x.redF() + (y.redF() - x.redF()) * f), static_cast<float>(x.greenF() + (y.greenF() - x.greenF()) * f),
                                static_cast<float>(x.blueF() + (y.blueF() - x.blueF()) * f));
    };
    QColor out = t < 0.5 ? mix(a, b, t * 2) : mix(b, c, (t - 0.5) * 2);
    out.setAlphaF(static_cast<float>(0.35 + 0.5 * t));
    return out;
}

void HeatMapView::paintAll(QPainter& p, QSize size)
{
    WorldPainter::View view;
    view.size = size;
    view.trails = false;
    view.rays = false;
    view.font = font();
    if (m_snapshot.scene) {
        const FittedView fit = fitView(*m_snapshot.scene, QSizeF(size));
        view.scale = fit.scale;
        view.centre = fit.centre;
    }
    m_painter.paint(p, m_snapshot, {}, view, std::nullopt);
    if (!m_grid || !m_snapshot.scene)
        return;
    const HeatMapGrid& g = *m_grid;
    const qint64 max = g.maxCount();
    p.save();
    p.setTransform(WorldPainter::worldToScreen(view));
    p.setPen(Qt::NoPen);
    for (int r = 0; r < g.rows(); ++r)
        for (int c = 0; c < g.columns(); ++c)
            if (const qint64 n = g.count(c, r); n > 0) {
                p.setBrush(colourFor(n, max));
                p.drawRect(QRectF(g.minX() + c * g.cellSize(), g.minY() + r * g.cellSize(), g.cellSize(), g.cellSize()));
            }
    p.restore();
    // The colour scale, bottom right: 0 … max control cycles.
    const QRectF bar(size.width() - 190, size.height() - 44, 150, 12);
    for (int i = 0; i < 150; ++i) {
        const double f = (i + 1) / 150.0;
        QColor col = colourFor(std::max<qint64>(1, std::llround(f * f * 1000)), 1000);
        col.setAlpha(255);
        p.fillRect(QRectF(bar.left() + i, bar.top(), 1, bar.height()), col);
    }
    p.setPen(Qt::black);
    p.setBrush(Qt::NoBrush);
    p.drawRect(bar);
    p.drawText(QRectF(bar.left() - 60, bar.bottom() + 2, 270, 18), Qt::AlignHCenter,
               tr("control cycles per %1 m cell: 1 … %2").arg(g.cellSize()).arg(max));
}

void HeatMapView::paintEvent(QPaintEvent* event)
{
    Q_UNUSED(event);
    QPainter p(this);
    paintAll(p, size());
}

QImage HeatMapView::render(QSize size)
{
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    QPainter p(&image);
    paintAll(p, size);
    return image;
}

std::optional<QString> HeatMapView::exportPng(const QString& path, QSize size)
{
    if (size.isEmpty())
        size = QSize(std::max(800, width()), std::max(600, height()));
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (!render(size).save(&buffer, "PNG"))
        return tr("cannot encode the heat map as PNG for '%1'").arg(path);
    if (auto saved = saveBytes(path, bytes); !saved)
        return saved.error();
    return std::nullopt;
}

} // namespace bebal
