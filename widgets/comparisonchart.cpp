#include "widgets/comparisonchart.h"

#include "core/evolve/statistics.h"
#include "core/formats/textio.h"
#include "widgets/chartexport.h"

#include <QAreaSeries>
#include <QChart>
#include <QDir>
#include <QFileInfo>
#include <QGraphicsLayout>
#include <QLegendMarker>
#include <QLineSeries>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <functional>

namespace bebal {

namespace {

const QColor kSeries[3] = {QColor(0xc0, 0x26, 0x2d), QColor(0x1f, 0x5f, 0xa8), QColor(0x1f, 0x7a, 0x3a)}; // min, avg, max

/// Distinct colours for overlaid runs.
QColor runColour(size_t i)
{
    static const QColor palette[] = {QColor(0x1f, 0x77, 0xb4), QColor(0xff, 0x7f, 0x0e), QColor(0x2c, 0xa0, 0x2c), QColor(0xd6, 0x27, 0x28),
                                     QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b), QColor(0xe3, 0x77, 0xc2), QColor(0x7f, 0x7f, 0x7f),
                                     QColor(0xbc, 0xbd, 0x22), QColor(0x17, 0xbe, 0xcf)};
    return palette[i % std::size(palette)];
}

double valueOf(const FitnessTriple& t, int line) { return line == 0 ? t.min : line == 1 ? t.avg : t.max; }

QLineSeries* lineSeries(const QString& name, const QColor& colour, qreal width, Qt::PenStyle style = Qt::SolidLine)
{
    auto* s = new QLineSeries;
    s->setName(name);
    QPen pen(colour);
    pen.setWidthF(width);
    pen.setStyle(style);
    s->setPen(pen);
    return s;
}

/// A "nice" step for about five intervals over `range`.
double niceStep(double range)
{
    if (!(range > 0))
        return 1;
    const double raw = range / 5, power = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (raw <= m * power)
            return m * power;
    return 10 * power;
}

QString shortName(const QString& folder)
{
    const QFileInfo info(folder);
    const QString parent = info.dir().dirName();
    return parent.isEmpty() || parent == u"." ? info.fileName() : parent + u'/' + info.fileName();
}

} // namespace

ComparisonChart::ComparisonChart(QWidget* parent) : QChartView(parent)
{
    setObjectName(QStringLiteral("comparisonChart"));
    auto* chart = new QChart;
    chart->legend()->setAlignment(Qt::AlignBottom);
    chart->layout()->setContentsMargins(0, 0, 0, 0);
    chart->setMargins(QMargins(4, 4, 4, 4));
    chart->setBackgroundRoundness(0);
    m_x = new QValueAxis;
    m_x->setTitleText(tr("generation"));
    m_x->setLabelFormat(QStringLiteral("%d"));
    m_y = new QValueAxis;
    m_y->setTitleText(tr("fitness"));
    m_y->setLabelFormat(QStringLiteral("%g"));
    chart->addAxis(m_x, Qt::AlignBottom);
    chart->addAxis(m_y, Qt::AlignLeft);
    setChart(chart);
    setRenderHint(QPainter::Antialiasing);
    setMinimumSize(320, 220);
    rebuild();
}

std::expected<QStringList, QString> ComparisonChart::runFoldersIn(const QString& folder)
{
    const QFileInfo info(folder);
    if (!info.isDir())
        return std::unexpected(tr("%1: no such folder (choose run folders, e.g. log/construction-4/run_0001, their LOG_FOLDER, or a "
                                  "sweep folder)").arg(QDir::toNativeSeparators(folder)));
    if (QFileInfo::exists(QDir(folder).filePath(QStringLiteral("results.csv"))))
        return QStringList{info.absoluteFilePath()};
    QStringList found;
    std::function<void(const QDir&, int)> walk = [&](const QDir& dir, int depth) {
        for (const QString& sub : dir.entryList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name)) {
            const QDir d(dir.filePath(sub));
            if (QFileInfo::exists(d.filePath(QStringLiteral("results.csv"))))
                found << d.absolutePath();
            else if (depth > 1)
                walk(d, depth - 1);
        }
    };
    walk(QDir(folder), 3);
    if (found.isEmpty())
        return std::unexpected(tr("%1 holds no run (no results.csv in it or in the folders below it): choose a run folder, its "
                                  "LOG_FOLDER or a sweep folder").arg(QDir::toNativeSeparators(folder)));
    return found;
}

std::optional<QString> ComparisonChart::addFolder(const QString& folder)
{
    auto folders = runFoldersIn(folder);
    if (!folders)
        return folders.error();
    std::optional<QString> first;
    bool added = false;
    for (const QString& f : *folders) {
        if (std::any_of(m_runs.begin(), m_runs.end(), [&](const RunFitness& r) { return r.folder == f; }))
            continue;
        auto run = RunFitness::read(f);
        if (!run) {
            if (!first)
                first = run.error();
            continue;
        }
        m_runs.push_back(std::move(*run));
        added = true;
    }
    if (added) {
        rebuild();
        Q_EMIT runsChanged();
    }
    return first;
}

void ComparisonChart::removeRun(int index)
{
    if (index < 0 || index >= static_cast<int>(m_runs.size()))
        return;
    m_runs.erase(m_runs.begin() + index);
    rebuild();
    Q_EMIT runsChanged();
}

void ComparisonChart::clearRuns()
{
    m_runs.clear();
    rebuild();
    Q_EMIT runsChanged();
}

void ComparisonChart::setMode(Mode mode)
{
    m_mode = mode;
    rebuild();
}

void ComparisonChart::setLine(Line line)
{
    m_line = line;
    rebuild();
}

void ComparisonChart::setTrendsVisible(bool visible)
{
    m_trends = visible;
    rebuild();
}

std::expected<SettingSummary, QString> ComparisonChart::summary() const
{
    if (m_runs.empty())
        return std::unexpected(tr("no runs: add run folders"));
    return SettingSummary::of(tr("%n run(s)", nullptr, static_cast<int>(m_runs.size())), m_runs);
}

void ComparisonChart::rebuildOverlay(double& lo, double& hi, int& last)
{
    const int line = static_cast<int>(m_line);
    for (size_t r = 0; r < m_runs.size(); ++r) {
        const RunFitness& run = m_runs[r];
        auto* s = lineSeries(shortName(run.folder), runColour(r), 1.8);
        QList<QPointF> pts;
        std::vector<double> values;
        for (size_t g = 0; g < run.perGeneration.size(); ++g) {
            const double v = valueOf(run.perGeneration[g], line);
            pts.append({static_cast<double>(g) + 1, v});
            values.push_back(v);
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        s->replace(pts);
        chart()->addSeries(s);
        last = std::max(last, static_cast<int>(run.perGeneration.size()));
        if (m_trends && values.size() >= 2) {
            const stats::LinearFit fit = stats::generationTrend(values);
            auto* t = lineSeries(QString(), runColour(r), 1.0, Qt::DashLine);
            const auto n = static_cast<double>(values.size());
            t->replace({{1, fit.at(1)}, {n, fit.at(n)}});
            chart()->addSeries(t);
            for (QLegendMarker* m : chart()->legend()->markers(t))
                m->setVisible(false);
        }
    }
    const char* names[3] = {QT_TR_NOOP("min"), QT_TR_NOOP("avg"), QT_TR_NOOP("max")};
    chart()->setTitle(tr("%1 fitness per generation, %n run(s) overlaid", nullptr, static_cast<int>(m_runs.size())).arg(tr(names[line])));
}

void ComparisonChart::rebuildBands(const SettingSummary& s, double& lo, double& hi, int& last)
{
    const char* names[3] = {QT_TR_NOOP("min"), QT_TR_NOOP("avg"), QT_TR_NOOP("max")};
    last = std::max(last, s.generations);
    for (int i = 0; i < 3; ++i) {
        auto* upper = new QLineSeries;
        auto* lower = new QLineSeries;
        auto* mean = lineSeries(tr("%1 mean").arg(tr(names[i])), kSeries[i], 2.0);
        std::vector<double> means;
        QList<QPointF> up, down, mid;
        for (size_t g = 0; g < s.perGeneration.size(); ++g) {
            const MeanSd m = s.perGeneration[g][static_cast<size_t>(i)];
            const double x = static_cast<double>(g) + 1;
            up.append({x, m.mean + m.sd});
            down.append({x, m.mean - m.sd});
            mid.append({x, m.mean});
            means.push_back(m.mean);
            lo = std::min(lo, m.mean - m.sd);
            hi = std::max(hi, m.mean + m.sd);
        }
        upper->replace(up);
        lower->replace(down);
        mean->replace(mid);
        auto* band = new QAreaSeries(upper, lower);
        // The area series does not own its edges, and the chart deletes only what was added to it.
        upper->setParent(band);
        lower->setParent(band);
        band->setName(tr("%1 ± sd").arg(tr(names[i])));
        QColor fill = kSeries[i];
        fill.setAlphaF(0.18);
        band->setBrush(fill);
        band->setPen(Qt::NoPen);
        chart()->addSeries(band);
        chart()->addSeries(mean);
        for (QLegendMarker* m : chart()->legend()->markers(band))
            m->setVisible(false);
        if (m_trends && means.size() >= 2) {
            const stats::LinearFit fit = stats::generationTrend(means);
            const auto n = static_cast<double>(means.size());
            auto* t = lineSeries(i == 1 ? tr("linear trend") : QString(), kSeries[i], 1.0, Qt::DashLine);
            t->replace({{1, fit.at(1)}, {n, fit.at(n)}});
            chart()->addSeries(t);
            lo = std::min({lo, fit.at(1), fit.at(n)});
            hi = std::max({hi, fit.at(1), fit.at(n)});
            if (i != 1)
                for (QLegendMarker* m : chart()->legend()->markers(t))
                    m->setVisible(false);
        }
    }
    chart()->setTitle(tr("Fitness per generation over %n run(s): mean ± sd", nullptr, s.runs));
}

void ComparisonChart::rebuild()
{
    chart()->removeAllSeries();
    m_problem.clear();
    double lo = 0, hi = 1;
    int last = 2;
    if (m_runs.empty()) {
        chart()->setTitle(tr("Compare runs: add run folders"));
    } else if (m_mode == Mode::Overlay) {
        lo = std::numeric_limits<double>::max();
        hi = std::numeric_limits<double>::lowest();
        rebuildOverlay(lo, hi, last);
    } else if (auto s = summary()) {
        lo = std::numeric_limits<double>::max();
        hi = std::numeric_limits<double>::lowest();
        rebuildBands(*s, lo, hi, last);
    } else {
        m_problem = s.error();
        chart()->setTitle(tr("No bands: %1").arg(s.error()));
    }
    for (QAbstractSeries* s : chart()->series()) {
        s->attachAxis(m_x);
        s->attachAxis(m_y);
    }
    if (!(hi > lo)) {
        lo -= 1;
        hi += 1;
    }
    const double step = niceStep(hi - lo);
    m_y->setRange(std::floor(lo / step) * step, std::ceil(hi / step) * step);
    m_y->setTickCount(static_cast<int>(std::lround((m_y->max() - m_y->min()) / step)) + 1);
    m_x->setRange(1, std::max(2, last));
    m_x->setTickType(QValueAxis::TicksDynamic);
    m_x->setTickAnchor(0);
    m_x->setTickInterval(std::max(1.0, std::ceil(niceStep(std::max(1, last - 1) * 5.0 / 10.0))));
}

QString ComparisonChart::bandCsv(const SettingSummary& s)
{
    QString text = QStringLiteral("generation,min_mean,min_sd,avg_mean,avg_sd,max_mean,max_sd,min_trend,avg_trend,max_trend\n");
    stats::LinearFit fits[3];
    for (int i = 0; i < 3; ++i) {
        std::vector<double> means;
        for (const auto& g : s.perGeneration)
            means.push_back(g[static_cast<size_t>(i)].mean);
        fits[i] = stats::generationTrend(means);
    }
    auto number = [](double v) { return QString::number(v, 'g', 17); };
    for (size_t g = 0; g < s.perGeneration.size(); ++g) {
        const double x = static_cast<double>(g) + 1;
        text += QString::number(g + 1);
        for (const MeanSd& m : s.perGeneration[g])
            text += u',' + number(m.mean) + u',' + number(m.sd);
        for (const stats::LinearFit& f : fits)
            text += u',' + number(f.at(x));
        text += u'\n';
    }
    return text;
}

std::optional<QString> ComparisonChart::exportTo(const QString& path, QSize size)
{
    if (QFileInfo(path).suffix().compare(QStringLiteral("csv"), Qt::CaseInsensitive) != 0)
        return exportChartImage(*this, path, chartFormatOf(path), size.isEmpty() ? kExportSize : size,
                                tr("Fitness of several GA runs compared (Bebal Studio)"));
    QString text;
    if (m_mode == Mode::Bands) {
        auto s = summary();
        if (!s)
            return tr("cannot export the bands: %1").arg(s.error());
        text = bandCsv(*s);
    } else {
        if (m_runs.empty())
            return tr("no runs to export: add run folders");
        text = QStringLiteral("generation");
        size_t longest = 0;
        for (const RunFitness& r : m_runs) {
            text += u',' + QString(r.folder).replace(u',', u'_');
            longest = std::max(longest, r.perGeneration.size());
        }
        text += u'\n';
        for (size_t g = 0; g < longest; ++g) {
            text += QString::number(g + 1);
            for (const RunFitness& r : m_runs)
                text += u',' + (g < r.perGeneration.size() ? QString::number(valueOf(r.perGeneration[g], static_cast<int>(m_line)), 'g', 17) : QString());
            text += u'\n';
        }
    }
    if (auto saved = saveText(path, text); !saved)
        return saved.error();
    return std::nullopt;
}

} // namespace bebal
