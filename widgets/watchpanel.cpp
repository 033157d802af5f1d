#include "widgets/watchpanel.h"

#include "core/experiment/fitnessexpression.h"

#include <QChart>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLineSeries>
#include <QPushButton>
#include <QValueAxis>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace bebal {

WatchPanel::WatchPanel(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    auto* row = new QHBoxLayout;
    m_choice = new QComboBox(this);
    m_choice->setToolTip(tr("A metric, the fitness so far, a variable, or a reading of the selected robot"));
    auto* add = new QPushButton(tr("Watch"), this);
    add->setToolTip(tr("Plot the chosen quantity over simulated time (at most %1 at once)").arg(kMaxWatches));
    auto* clear = new QPushButton(tr("Clear"), this);
    clear->setToolTip(tr("Remove every watch"));
    row->addWidget(m_choice, 1);
    row->addWidget(add);
    row->addWidget(clear);
    layout->addLayout(row);
    auto* chart = new QChart;
    chart->legend()->setAlignment(Qt::AlignTop);
    chart->setMargins(QMargins(4, 4, 4, 4));
    m_axisX = new QValueAxis(chart);
    m_axisX->setTitleText(tr("simulated time [s]"));
    m_axisX->setLabelFormat(QStringLiteral("%.0f"));
    m_axisY = new QValueAxis(chart);
    chart->addAxis(m_axisX, Qt::AlignBottom);
    chart->addAxis(m_axisY, Qt::AlignLeft);
    m_chart = new QChartView(chart, this);
    m_chart->setRenderHint(QPainter::Antialiasing);
    layout->addWidget(m_chart, 1);
    connect(add, &QPushButton::clicked, this, [this] { (void)addWatch(m_choice->currentIndex()); });
    connect(clear, &QPushButton::clicked, this, &WatchPanel::clearWatches);
    clearContext();
}

WatchPanel::~WatchPanel() = default;

void WatchPanel::setContext(std::shared_ptr<const Scene> scene, const QStringList& variables, bool hasFitness)
{
    clearWatches();
    m_scene = std::move(scene);
    m_variables = variables;
    m_hasFitness = hasFitness;
    setEnabled(true);
    rebuildOffered();
}

void WatchPanel::clearContext()
{
    clearWatches();
    m_scene.reset();
    m_variables.clear();
    m_hasFitness = false;
    setEnabled(false);
    rebuildOffered();
}

void WatchPanel::setRobot(int robot)
{
    if (robot == m_robot)
        return;
    m_robot = robot;
    rebuildOffered();
}

void WatchPanel::rebuildOffered()
{
    m_offered.clear();
    const QStringList metrics = FitnessExpression::metricNames();
    for (int i = 0; i < metrics.size(); ++i)
        m_offered.append({Source::Kind::Metric, i, -1, metrics[i]});
    if (m_hasFitness)
        m_offered.append({Source::Kind::Fitness, 0, -1, tr("fitness so far")});
    for (int i = 0; i < m_variables.size(); ++i)
        m_offered.append({Source::Kind::Variable, i, -1, m_variables[i]});
    if (m_scene && m_robot >= 0 && m_robot < m_scene->robots.size()) {
        const RobotSpecScene& r = m_scene->robots[m_robot];
        m_offered.append({Source::Kind::RobotSpeed, 0, m_robot, tr("%1: speed [m/s]").arg(r.name)});
        m_offered.append({Source::Kind::RobotDistance, 0, m_robot, tr("%1: distance travelled [m]").arg(r.name)});
        m_offered.append({Source::Kind::RobotCollisions, 0, m_robot, tr("%1: collisions").arg(r.name)});
        for (int b = 0; b < static_cast<int>(r.sonar.beams.size()); ++b)
            m_offered.append({Source::Kind::Sonar, b, m_robot, tr("%1: sonar beam %2 [m]").arg(r.name).arg(b)});
        if (r.laser.samples > 0) {
            const QStringList sectors = {tr("front"), tr("left"), tr("right"), tr("all")};
            for (int k = 0; k < 4; ++k)
                m_offered.append({Source::Kind::Laser, k, m_robot, tr("%1: laser minimum, %2 [m]").arg(r.name, sectors[k])});
        }
    }
    const QString current = m_choice->currentText();
    m_choice->clear();
    for (const Source& s : m_offered)
        m_choice->addItem(s.label);
    m_choice->setCurrentIndex(std::max(0, m_choice->findText(current)));
}

QStringList WatchPanel::offered() const
{
    QStringList labels;
    for (const Source& s : m_offered)
        labels << s.label;
    return labels;
}

bool WatchPanel::addWatch(int item)
{
    if (item < 0 || item >= m_offered.size() || static_cast<int>(m_watches.size()) >= kMaxWatches)
        return false;
    for (const Watch& w : m_watches)
        if (w.source.label == m_offered[item].label)
            return true;
    Watch w;
    w.source = m_offered[item];
    w.series = new QLineSeries(m_chart->chart());
    w.series->setName(w.source.label);
    m_chart->chart()->addSeries(w.series);
    w.series->attachAxis(m_axisX);
    w.series->attachAxis(m_axisY);
    m_watches.push_back(std::move(w));
    return true;
}

void WatchPanel::clearWatches()
{
    for (Watch& w : m_watches) {
        m_chart->chart()->removeSeries(w.series);
        delete w.series;
    }
    m_watches.clear();
    m_axisX->setRange(0, 1);
    m_axisY->setRange(0, 1);
}

void WatchPanel::sample(Watch& w, double time, double value)
{
    // Back in time (reset, seek): the samples after this moment belong to another past.
    while (!w.points.isEmpty() && w.points.back().x() >= time)
        w.points.removeLast();
    if (!std::isfinite(value))
        return;
    w.points.append(QPointF(time, value));
    if (w.points.size() > kMaxSamples)
        w.points.remove(0, w.points.size() - kMaxSamples);
}

void WatchPanel::setTrace(const LiveTrace& trace)
{
    acquireQueuedCopy(trace); // it may come from the session's thread
    for (Watch& w : m_watches) {
        switch (w.source.kind) {
        case Source::Kind::Metric: {
            double values[TrialMetrics::kCount];
            trace.metrics.writeValues(values);
            sample(w, trace.time, values[std::clamp(w.source.index, 0, TrialMetrics::kCount - 1)]);
            break;
        }
        case Source::Kind::Fitness:
            if (trace.hasFitness)
                sample(w, trace.time, trace.fitness);
            break;
        case Source::Kind::Variable:
            if (static_cast<size_t>(w.source.index) < trace.variables.size())
                sample(w, trace.time, trace.variables[static_cast<size_t>(w.source.index)]);
            break;
        default:
            break;
        }
    }
    refreshChart(!trace.running);
}

void WatchPanel::setSnapshot(const Snapshot& snapshot)
{
    if (!snapshot.selected)
        return;
    const SensorReadings& s = *snapshot.selected;
    for (Watch& w : m_watches) {
        if (w.source.robot < 0 || w.source.robot != s.robot)
            continue;
        switch (w.source.kind) {
        case Source::Kind::RobotSpeed:
            sample(w, snapshot.time, s.speed);
            break;
        case Source::Kind::RobotDistance:
            sample(w, snapshot.time, s.distance);
            break;
        case Source::Kind::RobotCollisions:
            sample(w, snapshot.time, s.collisions);
            break;
        case Source::Kind::Sonar:
            if (static_cast<size_t>(w.source.index) < s.sonar.size())
                sample(w, snapshot.time, s.sonar[static_cast<size_t>(w.source.index)]);
            break;
        case Source::Kind::Laser:
            if (s.laserPresent)
                sample(w, snapshot.time, s.laserMin[static_cast<size_t>(std::clamp(w.source.index, 0, 3))]);
            break;
        default:
            break;
        }
    }
    refreshChart(!snapshot.running);
}

void WatchPanel::refreshChart(bool force)
{
    if (m_watches.empty())
        return;
    // A chart redrawn more often than this is unreadable anyway, and costs the GUI thread.
    if (!force && m_lastRefresh.isValid() && m_lastRefresh.elapsed() < 100)
        return;
    m_lastRefresh.start();
    double x1 = 1, y0 = 0, y1 = 0;
    bool any = false;
    for (Watch& w : m_watches) {
        w.series->replace(w.points);
        for (const QPointF& p : w.points) {
            x1 = std::max(x1, p.x());
            y0 = any ? std::min(y0, p.y()) : p.y();
            y1 = any ? std::max(y1, p.y()) : p.y();
            any = true;
        }
    }
    if (!any)
        return;
    const double margin = y1 > y0 ? 0.05 * (y1 - y0) : std::max(1.0, std::abs(y0) * 0.1);
    m_axisX->setRange(0, x1);
    m_axisY->setRange(y0 - margin, y1 + margin);
}

} // namespace bebal
