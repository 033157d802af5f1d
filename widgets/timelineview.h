#pragma once

#include "core/experiment/behaviourtimeline.h"
#include "core/experiment/livetrace.h"
#include "core/sim/snapshot.h"

#include <QAbstractScrollArea>
#include <QColor>
#include <QHash>
#include <QStringList>
#include <memory>

namespace bebal {

/// The behaviour timeline (issue 14 item 1): one row per controlled robot, the behaviour in
/// control at each cycle drawn as coloured bands over simulated time, like a logic analyser.
/// Hatched bands: the behaviour kept control without arbitration (a wait or custom code still
/// running); grey: no behaviour had control. A red cursor marks the world view's moment.
/// Ctrl+wheel zooms around the mouse (the panel's buttons around the cursor), the wheel and
/// scroll bars scroll; until the user zooms, the whole trial is fitted in. Clicking a moment
/// asks the session to show the trial then (seekRequested()) and picks that row's robot;
/// hovering tells the behaviour, the stretch, and which conditions held.
///
/// It keeps its own copy of the session's record, kept up to date from the traces' deltas, so
/// painting never waits for the simulation thread.
class TimelineView : public QAbstractScrollArea {
    Q_OBJECT
public:
    static constexpr int kRowHeight = 18;
    static constexpr int kHeaderHeight = 36; ///< legend and time ruler
    static constexpr int kNameWidth = 110;   ///< the robots' names
    static constexpr double kMinPixelsPerSecond = 0.05;
    static constexpr double kMaxPixelsPerSecond = 2000;

    explicit TimelineView(QWidget* parent = nullptr);
    ~TimelineView() override;

    /// The record as received.
    [[nodiscard]] const BehaviourTimeline& timeline() const { return m_timeline; }
    /// Scene indices of the robots shown, top to bottom.
    [[nodiscard]] const QList<int>& rowRobots() const { return m_rows; }
    [[nodiscard]] double pixelsPerSecond() const { return m_pps; }
    /// Trial steps at the cursor (the moment the world view shows).
    [[nodiscard]] qint64 cursorSteps() const { return m_cursorSteps; }
    /// Seconds per cycle.
    [[nodiscard]] double interval() const { return m_interval; }
    [[nodiscard]] bool following() const { return m_follow; }
    /// Fill colour of a behaviour (index into the timeline's names).
    [[nodiscard]] static QColor behaviourColour(int behaviour);

    /// Viewport x (pixels) of a simulated time.
    [[nodiscard]] double xOfTime(double seconds) const;
    /// Viewport y of the top of row `row`.
    [[nodiscard]] int yOfRow(int row) const;
    /// The steps a click at viewport x asks for: the end of the cycle under it (the state the
    /// behaviour drawn there produced), within 0 … the recorded cycles.
    [[nodiscard]] qint64 stepsAt(double x) const;
    /// Row under viewport y, -1 = none.
    [[nodiscard]] int rowAt(int y) const;
    /// What hovering over `robot`'s row at `cycle` tells (plain text, several lines).
    [[nodiscard]] QString describe(int robot, qint64 cycle) const;

    /// The behaviours' conditions as the document writes them ("laser FRONT LESS_THAN
    /// VAR_AVOID_RANGE", "not gripper BEAM_BROKEN"), and the candidates' priority order: what
    /// the hover text names.
    void setConditions(const QHash<QString, QStringList>& conditions, const QStringList& priority);

public Q_SLOTS:
    /// Applies a trace's timeline delta and moves the cursor.
    void setTrace(const bebal::LiveTrace& trace);
    /// Robot names and which robots are controlled; an empty snapshot (unload) clears the view.
    void setSnapshot(const bebal::Snapshot& snapshot);
    void setSelectedRobot(int robot);
    void zoomIn();
    void zoomOut();
    /// The whole trial in the width (and keep it so while it grows, until the user zooms).
    void fitAll();
    /// Keep the cursor in sight while the trial plays.
    void setFollowing(bool on);

Q_SIGNALS:
    /// The user clicked a moment: show the trial after `steps` cycles.
    void seekRequested(qint64 steps);
    /// The user clicked a robot's row (scene index).
    void robotChosen(int robot);
    void followingChanged(bool on);

protected:
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    bool viewportEvent(QEvent* event) override;
    void scrollContentsBy(int dx, int dy) override;

private:
    void zoomAt(double x, double factor);
    void updateScrollBars();
    void keepCursorInSight();
    [[nodiscard]] double totalSeconds() const;
    void paintHeader(QPainter& p, int width);
    void paintRow(QPainter& p, int row, int top, int width);

    BehaviourTimeline m_timeline;
    std::shared_ptr<const Scene> m_scene;
    QList<int> m_rows;
    std::vector<char> m_controlled;
    QHash<QString, QStringList> m_conditions;
    QStringList m_priority;
    double m_interval = 0.1;
    qint64 m_cursorSteps = 0;
    double m_pps = 20;
    bool m_fitted = true;
    bool m_follow = true;
    bool m_adjusting = false;  ///< the view moves its own scroll bars
    int m_selected = -1;
};

} // namespace bebal
