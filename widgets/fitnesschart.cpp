#include "widgets/fitnesschart.h"

#include "core/formats/textfile.h"

#include <QBuffer>
#include <QChart>
#include <QFileInfo>
#include <QGraphicsLayout>
#include <QImage>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPainter>
#include <QSvgGenerator>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

namespace bebal {

namespace {

QLineSeries* makeSeries(const QString& name, const QColor& colour, qreal width)
{
    auto* s = new QLineSeries;
    s->setName(name);
    QPen pen(colour);
    pen.setWidthF(width);
    s->setPen(pen);
    s->setPointsVisible(true);
    return s;
}

std::optional<QString> writeAtomically(const QString& path, const QByteArray& bytes)
{
    if (auto saved = saveBytes(path, bytes); !saved)
        return saved.error();
    return std::nullopt;
}

/// A "nice" upper bound for the fitness axis: 1, 2 or 5 × 10^k at or above `v`.
double niceCeiling(double v)
{
    if (!(v > 0))
        return 1;
    const double magnitude = std::pow(10.0, std::floor(std::log10(v)));
    for (double step : {1.0, 2.0, 5.0, 10.0})
        if (step * magnitude >= v)
            return step * magnitude;
    return 10 * magnitude;
}

} // namespace

FitnessChart::FitnessChart(QWidget* parent) : QChartView(parent)
{
    setObjectName(QStringLiteral("fitnessChart"));
    auto* chart = new QChart;
    chart->setTitle(tr("Fitness per generation"));
    chart->legend()->setAlignment(Qt::AlignBottom);
    chart->layout()->setContentsMargins(0, 0, 0, 0);
    chart->setMargins(QMargins(4, 4, 4, 4));
    chart->setBackgroundRoundness(0);
    m_max = makeSeries(tr("max"), QColor(0x1f, 0x7a, 0x3a), 2.0);
    m_avg = makeSeries(tr("avg"), QColor(0x1f, 0x5f, 0xa8), 2.0);
    m_min = makeSeries(tr("min"), QColor(0xc0, 0x26, 0x2d), 1.5);
    m_x = new QValueAxis;
    m_x->setTitleText(tr("generation"));
    m_x->setLabelFormat(QStringLiteral("%d"));
    m_y = new QValueAxis;
    m_y->setTitleText(tr("fitness"));
    m_y->setLabelFormat(QStringLiteral("%g"));
    chart->addAxis(m_x, Qt::AlignBottom);
    chart->addAxis(m_y, Qt::AlignLeft);
    for (QLineSeries* s : {m_max, m_avg, m_min}) {
        chart->addSeries(s);
        s->attachAxis(m_x);
        s->attachAxis(m_y);
    }
    setChart(chart);
    setRenderHint(QPainter::Antialiasing);
    setMinimumSize(240, 160);
    rescale();
}

int FitnessChart::pointCount() const
{
    return static_cast<int>(m_avg->count());
}

QList<QPointF> FitnessChart::points(Line line) const
{
    switch (line) {
    case Line::Min:
        return m_min->points();
    case Line::Avg:
        return m_avg->points();
    case Line::Max:
        return m_max->points();
    }
    return {};
}

void FitnessChart::setGenerationCount(int generations)
{
    m_generations = std::max(1, generations);
    rescale();
}

void FitnessChart::appendGeneration(const GenerationStats& stats)
{
    const auto x = static_cast<qreal>(stats.generation);
    m_min->append(x, stats.minFitness);
    m_avg->append(x, stats.avgFitness);
    m_max->append(x, stats.maxFitness);
    m_highest = std::max(m_highest, stats.maxFitness);
    m_lastGeneration = std::max(m_lastGeneration, stats.generation);
    rescale();
}

void FitnessChart::setHistory(std::span<const GenerationStats> history)
{
    QList<QPointF> mins, avgs, maxs;
    m_highest = 0;
    m_lastGeneration = 0;
    for (const GenerationStats& g : history) {
        const auto x = static_cast<qreal>(g.generation);
        mins.append({x, g.minFitness});
        avgs.append({x, g.avgFitness});
        maxs.append({x, g.maxFitness});
        m_highest = std::max(m_highest, g.maxFitness);
        m_lastGeneration = std::max(m_lastGeneration, g.generation);
    }
    // replace() redraws once per series instead of once per point.
    m_min->replace(mins);
    m_avg->replace(avgs);
    m_max->replace(maxs);
    rescale();
}

void FitnessChart::clear()
{
    setHistory({});
}

void FitnessChart::rescale()
{
    // Generations 1 … N (as results.csv numbers them); whole generations on the ticks: a step of
    // 1, 2 or 5 × 10^k, at most ~10 intervals, on its multiples (1 itself when the step is 1).
    const int last = std::max({m_generations, m_lastGeneration, 2});
    const auto step = static_cast<int>(niceCeiling((last - 1) / 10.0));
    m_x->setRange(1, last);
    m_x->setTickType(QValueAxis::TicksDynamic);
    m_x->setTickAnchor(0);
    m_x->setTickInterval(std::max(1, step));
    m_y->setRange(0, niceCeiling(m_highest * 1.05));
    m_y->setTickCount(6);
}

QSize FitnessChart::exportSize(QSize requested) const
{
    if (!requested.isEmpty())
        return requested;
    if (isVisible() && width() >= kExportSize.width() / 2 && height() >= kExportSize.height() / 2)
        return size();
    return kExportSize;
}

void FitnessChart::paintChart(QPainter& painter, QSize size)
{
    // Lay the chart out at the export size, paint it through the scene, then give it back the
    // view's size: the image does not depend on whether or how large the widget is on screen.
    const QSizeF shown = chart()->size();
    chart()->resize(size);
    chart()->layout()->activate();
    painter.setRenderHint(QPainter::Antialiasing);
    painter.fillRect(QRectF(QPointF(0, 0), size), Qt::white);
    scene()->render(&painter, QRectF(QPointF(0, 0), size), QRectF(chart()->pos(), size));
    chart()->resize(shown);
    chart()->layout()->activate();
}

std::optional<QString> FitnessChart::exportPng(const QString& path, QSize requested)
{
    const QSize size = exportSize(requested);
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    {
        QPainter painter(&image);
        paintChart(painter, size);
    }
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (!image.save(&buffer, "PNG"))
        return tr("cannot encode the chart as PNG for '%1'").arg(path);
    return writeAtomically(path, bytes);
}

std::optional<QString> FitnessChart::exportSvg(const QString& path, QSize requested)
{
    const QSize size = exportSize(requested);
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator svg;
    svg.setOutputDevice(&buffer);
    svg.setSize(size);
    svg.setViewBox(QRect(QPoint(0, 0), size));
    svg.setTitle(chart()->title());
    svg.setDescription(tr("Minimum, average and maximum fitness per generation (Bebal Studio)"));
    {
        QPainter painter;
        if (!painter.begin(&svg))
            return tr("cannot draw the chart as SVG for '%1'").arg(path);
        paintChart(painter, size);
    }
    return writeAtomically(path, bytes);
}

std::optional<QString> FitnessChart::exportTo(const QString& path)
{
    if (QFileInfo(path).suffix().compare(QStringLiteral("svg"), Qt::CaseInsensitive) == 0)
        return exportSvg(path);
    return exportPng(path);
}

} // namespace bebal
