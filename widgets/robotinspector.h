#pragma once

#include "core/experiment/livetrace.h"
#include "core/sim/snapshot.h"

#include <QElapsedTimer>
#include <QWidget>

class QComboBox;
class QLabel;
class QTabWidget;
class QTableWidget;

namespace bebal {

/// The selected robot's sensor readings (SPEC §11 "click a robot to inspect"): active
/// behaviour, pose and motion, gripper, the sonar ranges, the laser minimum per sector and the
/// camera's blobs, refreshed from snapshots (at most ~10 times a second while playing); and from
/// the session's traces, the cycles each of its behaviours has had control so far.
/// It only shows what snapshots carry; choosing a robot in its list emits robotChosen().
class RobotInspector : public QWidget {
    Q_OBJECT
public:
    /// Refreshes per second at most while the simulation plays.
    static constexpr int kRefreshPerSecond = 10;

    explicit RobotInspector(QWidget* parent = nullptr);

    /// Robot shown (scene index), -1 = none.
    [[nodiscard]] int robot() const { return m_robot; }
    /// Text of a value cell: sonar row `row` (range column), for tests.
    [[nodiscard]] QString sonarText(int row) const;
    /// Text of the laser minimum of sector `sector` (LaserSector order), for tests.
    [[nodiscard]] QString laserText(int sector) const;
    /// Text of the behaviour field, for tests.
    [[nodiscard]] QString behaviourText() const;
    /// Rows of the Behaviours tab: "name cycles share" per candidate behaviour, for tests.
    [[nodiscard]] QStringList behaviourCycleRows() const;

public Q_SLOTS:
    /// Shows the readings the snapshot carries for the selected robot.
    void setSnapshot(const bebal::Snapshot& snapshot);
    /// Shows the selected robot's cycles per behaviour from a trace of the session.
    void setTrace(const bebal::LiveTrace& trace);
    /// Shows robot `index` (scene order), -1 = none; does not emit robotChosen().
    void setRobot(int index);

Q_SIGNALS:
    /// The user picked a robot in the inspector's list (-1 = none).
    void robotChosen(int index);

private:
    void rebuildRobotList(const Scene* scene);
    void showReadings(const Snapshot& snapshot);
    void clearReadings();

    int m_robot = -1;
    const Scene* m_scene = nullptr;
    quint64 m_loadId = ~quint64(0);
    QElapsedTimer m_lastRefresh;
    QComboBox* m_robots = nullptr;
    QLabel* m_behaviour = nullptr;
    QLabel* m_pose = nullptr;
    QLabel* m_motion = nullptr;
    QLabel* m_gripper = nullptr;
    QLabel* m_odometry = nullptr;
    QTabWidget* m_tabs = nullptr;
    QTableWidget* m_sonar = nullptr;
    QTableWidget* m_laser = nullptr;
    QTableWidget* m_blobs = nullptr;
    QTableWidget* m_cycles = nullptr;
    QElapsedTimer m_lastCyclesRefresh;
    QLabel* m_blobNote = nullptr;
};

} // namespace bebal
