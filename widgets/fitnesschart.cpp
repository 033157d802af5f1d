#include "widgets/fitnesschart.h"

#include "core/evolve/statistics.h"
#include "core/formats/textio.h"
#include "widgets/chartexport.h"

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
    const QLineSeries* lines[3] = {m_min, m_avg, m_max};
    for (int i = 0; i < 3; ++i) {
        auto* t = new QLineSeries;
        t->setName(tr("%1 trend").arg(lines[i]->name()));
        QPen pen(lines[i]->pen().color());
        pen.setWidthF(1.0);
        pen.setStyle(Qt::DashLine);
        t->setPen(pen);
        chart->addSeries(t);
        t->attachAxis(m_x);
        t->attachAxis(m_y);
        m_trend[i] = t;
    }
    // One legend entry for the three trends: the avg trend's, named "linear trend".
    m_trend[1]->setName(tr("linear trend"));
    for (int i : {0, 2})
        for (QLegendMarker* marker : chart->legend()->markers(m_trend[i]))
            marker->setVisible(false);
    setChart(chart);
    setRenderHint(QPainter::Antialiasing);
    setMinimumSize(240, 160);
    rescale();
}

int FitnessChart::pointCount() const
{
    return static_cast<int>(m_avg->count());
}

QLineSeries* FitnessChart::series(Line line) const
{
    switch (line) {
    case Line::Min:
        return m_min;
    case Line::Avg:
        return m_avg;
    case Line::Max:
        return m_max;
    }
    return m_avg;
}

QList<QPointF> FitnessChart::points(Line line) const
{
    return series(line)->points();
}

QList<QPointF> FitnessChart::trendPoints(Line line) const
{
    return m_trend[static_cast<int>(line)]->points();
}

void FitnessChart::setTrendsVisible(bool visible)
{
    m_trendsVisible = visible;
    updateTrends();
}

void FitnessChart::updateTrends()
{
    const QLineSeries* lines[3] = {m_min, m_avg, m_max};
    for (int i = 0; i < 3; ++i) {
        QList<QPointF> ends;
        const QList<QPointF> pts = lines[i]->points();
        if (m_trendsVisible && pts.size() >= 2) {
            std::vector<double> x, y;
            for (const QPointF& p : pts) {
                x.push_back(p.x());
                y.push_back(p.y());
            }
            // Over the generations shown (a resumed run's too), at their numbers.
            const stats::LinearFit fit = stats::linearFit(x, y);
            ends = {{pts.front().x(), fit.at(pts.front().x())}, {pts.back().x(), fit.at(pts.back().x())}};
        }
        m_trend[i]->replace(ends);
        m_trend[i]->setVisible(m_trendsVisible);
    }
    if (chart()->legend())
        for (QLegendMarker* marker : chart()->legend()->markers(m_trend[1]))
            marker->setVisible(m_trendsVisible);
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
    updateTrends();
}

QSize FitnessChart::exportSize(QSize requested) const
{
    if (!requested.isEmpty())
        return requested;
    if (isVisible() && width() >= kExportSize.width() / 2 && height() >= kExportSize.height() / 2)
        return size();
    return kExportSize;
}

std::optional<QString> FitnessChart::exportPng(const QString& path, QSize requested)
{
    return exportChartImage(*this, path, ChartFormat::Png, exportSize(requested), tr("Minimum, average and maximum fitness per generation (Bebal Studio)"));
}

std::optional<QString> FitnessChart::exportSvg(const QString& path, QSize requested)
{
    return exportChartImage(*this, path, ChartFormat::Svg, exportSize(requested), tr("Minimum, average and maximum fitness per generation (Bebal Studio)"));
}

std::optional<QString> FitnessChart::exportTo(const QString& path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == u"csv")
        return exportCsv(path);
    if (suffix == u"svg")
        return exportSvg(path);
    return exportPng(path);
}

std::optional<QString> FitnessChart::exportCsv(const QString& path) const
{
    QString text = QStringLiteral("generation,min_fitness,avg_fitness,max_fitness,min_trend,avg_trend,max_trend\n");
    const QLineSeries* lines[3] = {m_min, m_avg, m_max};
    stats::LinearFit fits[3];
    for (int i = 0; i < 3; ++i) {
        std::vector<double> x, y;
        for (const QPointF& p : lines[i]->points()) {
            x.push_back(p.x());
            y.push_back(p.y());
        }
        fits[i] = stats::linearFit(x, y);
    }
    auto number = [](double v) { return QString::number(v, 'g', 17); };
    for (qsizetype g = 0; g < m_avg->count(); ++g) {
        const double x = m_avg->at(g).x();
        text += QString::number(static_cast<int>(x)) + u',' + number(m_min->at(g).y()) + u',' + number(m_avg->at(g).y()) + u',' +
                number(m_max->at(g).y()) + u',' + number(fits[0].at(x)) + u',' + number(fits[1].at(x)) + u',' + number(fits[2].at(x)) + u'\n';
    }
    if (auto saved = saveText(path, text); !saved)
        return saved.error();
    return std::nullopt;
}

} // namespace bebal
