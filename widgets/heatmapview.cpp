#include "widgets/heatmapview.h"

#include "core/formats/textio.h"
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
    // Logarithmic: a corner where robots sat for minutes must not wash out the paths they took.
    const double t = std::clamp(std::log1p(static_cast<double>(count)) / std::log1p(static_cast<double>(max)), 0.0, 1.0);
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
    view.labels = false;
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
    // The colour scale, bottom right, on a white card: 1 … max control cycles (log scale).
    const QString caption = tr("control cycles per %1 m cell (log scale)").arg(g.cellSize());
    const QFontMetricsF fm(font());
    const double width = std::max(180.0, fm.horizontalAdvance(caption) + 16);
    const QRectF card(size.width() - width - 10, size.height() - 3 * fm.height() - 22, width, 3 * fm.height() + 12);
    p.setPen(QColor(200, 200, 200));
    p.setBrush(QColor(255, 255, 255, 235));
    p.drawRoundedRect(card, 4, 4);
    const QRectF bar(card.left() + 8, card.top() + 6 + fm.height(), card.width() - 16, 10);
    const int steps = static_cast<int>(bar.width());
    for (int i = 0; i < steps; ++i) {
        // Colour of the count at this fraction of the log scale.
        const double f = (i + 1.0) / steps;
        QColor col = colourFor(std::max<qint64>(1, std::llround(std::expm1(f * std::log1p(static_cast<double>(max))))), max);
        col.setAlpha(255);
        p.fillRect(QRectF(bar.left() + i, bar.top(), 1, bar.height()), col);
    }
    p.setPen(Qt::black);
    p.setBrush(Qt::NoBrush);
    p.drawRect(bar);
    p.drawText(QRectF(card.left() + 8, card.top() + 4, card.width() - 16, fm.height()), Qt::AlignLeft, caption);
    p.drawText(QRectF(bar.left(), bar.bottom() + 2, bar.width(), fm.height()), Qt::AlignLeft, QStringLiteral("1"));
    p.drawText(QRectF(bar.left(), bar.bottom() + 2, bar.width(), fm.height()), Qt::AlignRight, QString::number(max));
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
