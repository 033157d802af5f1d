#pragma once

#include "core/experiment/livetrace.h"
#include "core/sim/snapshot.h"

#include <QChartView>
#include <QElapsedTimer>
#include <QList>
#include <QPointF>
#include <QStringList>
#include <QWidget>
#include <memory>

class QComboBox;
class QLineSeries;
class QValueAxis;

namespace bebal {

/// The Watches dock (issue 14 item 2): sensor readings of a robot, trial metrics, the fitness
/// so far or a variable, plotted live over simulated time (at most four at once). Samples come
/// from the session's frames (≤ 60 a second while playing), so a plot is a sampled view, not
/// every cycle; a robot's readings are sampled while it is the selected robot (the frames carry
/// the selected robot's readings only). Going back in time (reset, seek) drops the samples after
/// the new moment.
class WatchPanel : public QWidget {
    Q_OBJECT
public:
    static constexpr int kMaxWatches = 4;
    /// Samples kept per watch (the oldest are dropped).
    static constexpr int kMaxSamples = 20000;

    /// What a watch reads.
    struct Source {
        enum class Kind { Metric, Fitness, Variable, RobotSpeed, RobotDistance, RobotCollisions, Sonar, Laser };
        Kind kind = Kind::Metric;
        int index = 0; ///< metric (FitnessExpression::metricNames() order), variable, sonar beam, laser sector
        int robot = -1;
        QString label;
    };

    explicit WatchPanel(QWidget* parent = nullptr);
    ~WatchPanel() override;

    /// The quantities offered for the selected robot `robot` (scene index, -1 = none) of
    /// `scene`, the variables, and whether there is a fitness.
    void setContext(std::shared_ptr<const Scene> scene, const QStringList& variables, bool hasFitness);
    void clearContext();
    /// The robot the robot-specific quantities are offered for.
    void setRobot(int robot);
    /// The offered quantities (labels), for tests.
    [[nodiscard]] QStringList offered() const;
    /// Adds a watch on the offered quantity `item` (index into offered()); false if full.
    bool addWatch(int item);
    [[nodiscard]] int watchCount() const { return static_cast<int>(m_watches.size()); }
    /// Samples of watch `i` (x = simulated s), for tests.
    [[nodiscard]] const QList<QPointF>& samples(int i) const { return m_watches[static_cast<size_t>(i)].points; }
    [[nodiscard]] QString watchLabel(int i) const { return m_watches[static_cast<size_t>(i)].source.label; }

public Q_SLOTS:
    void setTrace(const bebal::LiveTrace& trace);
    void setSnapshot(const bebal::Snapshot& snapshot);
    void clearWatches();

private:
    struct Watch {
        Source source;
        QList<QPointF> points;
        QLineSeries* series = nullptr;
    };
    void rebuildOffered();
    void sample(Watch& w, double time, double value);
    void refreshChart(bool force);

    std::shared_ptr<const Scene> m_scene;
    QStringList m_variables;
    bool m_hasFitness = false;
    int m_robot = -1;
    QList<Source> m_offered;
    std::vector<Watch> m_watches;
    QComboBox* m_choice = nullptr;
    QChartView* m_chart = nullptr;
    QValueAxis* m_axisX = nullptr;
    QValueAxis* m_axisY = nullptr;
    QElapsedTimer m_lastRefresh;
};

} // namespace bebal
