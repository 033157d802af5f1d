#pragma once

#include "core/sim/snapshot.h"
#include "widgets/trailbuffer.h"
#include "widgets/worldpainter.h"

#include <QPointF>
#include <QWidget>
#include <vector>

class QAction;

namespace bebal {

/// The world as the simulation thread last reported it (SPEC §11 "World view"): walls, zones,
/// blocks, robots with heading, gripper and carried block, optional sonar/laser rays, fading
/// trails, the active behaviour's name at each robot. It only paints snapshots: it never
/// touches a world. Zoom with the wheel (around the cursor), pan by dragging empty space,
/// click a robot to select it, drag a robot or block while paused to move it (Shift+drag
/// turns it). Its actions (trails T, rays R, follow F, zoom) work when the view has focus.
/// A new world opens fitted (fitView()); a reload of the same world file keeps the zoom and
/// position the user chose. In a crowd, labels and rays follow WorldPainter's level of
/// detail; the selected robot and the one under the cursor always show theirs.
class WorldView : public QWidget {
    Q_OBJECT
public:
    /// Trail points kept per robot (a ring buffer; the oldest fade out and are dropped).
    static constexpr int kTrailCapacity = static_cast<int>(TrailBuffer::kCapacity);

    explicit WorldView(QWidget* parent = nullptr);
    ~WorldView() override;

    /// The snapshot shown (the latest one received).
    [[nodiscard]] const Snapshot& snapshot() const { return m_snapshot; }
    /// Sequence number of the snapshot the last paint showed, 0 before the first paint.
    [[nodiscard]] quint64 paintedSequence() const { return m_paintedSequence; }
    [[nodiscard]] bool trailsVisible() const { return m_trails; }
    [[nodiscard]] bool raysVisible() const { return m_rays; }
    [[nodiscard]] bool following() const { return m_follow; }
    [[nodiscard]] int selectedRobot() const { return m_selected; }
    /// The robot under the cursor, -1 = none.
    [[nodiscard]] int hoveredRobot() const { return m_hovered; }
    /// The painter (its level of detail and label count after the last paint), for tests and benchmarks.
    [[nodiscard]] const WorldPainter& painter() const { return m_painter; }
    /// Pixels per metre.
    [[nodiscard]] double scale() const { return m_scale; }
    /// World point (metres) at the centre of the view.
    [[nodiscard]] QPointF centre() const { return m_centre; }
    /// Stored trail points of a robot (breaks not counted), for tests.
    [[nodiscard]] int trailLength(int robot) const;

    /// Screen position (widget pixels) of a world point (metres).
    [[nodiscard]] QPointF toScreen(Vec2 world) const;
    /// World point (metres) under a widget pixel.
    [[nodiscard]] Vec2 toWorld(QPointF screen) const;

    /// Paints the current frame into `painter` over a `size` pixel area (the widget uses it
    /// for its paint events; benchmarks and tests paint into images with it).
    void paintFrame(QPainter& painter, QSize size);

    // Actions owned by the view, with shortcuts that work while it has focus; the main window
    // puts them in its menus and toolbars.
    [[nodiscard]] QAction* trailsAction() const { return m_trailsAction; }
    [[nodiscard]] QAction* raysAction() const { return m_raysAction; }
    [[nodiscard]] QAction* followAction() const { return m_followAction; }
    [[nodiscard]] QAction* zoomInAction() const { return m_zoomInAction; }
    [[nodiscard]] QAction* zoomOutAction() const { return m_zoomOutAction; }
    [[nodiscard]] QAction* fitAction() const { return m_fitAction; }

    [[nodiscard]] QSize sizeHint() const override { return {800, 640}; }
    [[nodiscard]] QSize minimumSizeHint() const override { return {200, 160}; }

public Q_SLOTS:
    /// Shows a new frame (queued from the simulation thread); appends its trail deltas.
    void setSnapshot(const bebal::Snapshot& snapshot);
    void setTrailsVisible(bool on);
    void setRaysVisible(bool on);
    /// Keeps the selected robot (robot 0 if none) in the centre.
    void setFollowing(bool on);
    /// Highlights robot `index` (scene order), -1 = none. Does not emit robotSelected().
    void setSelectedRobot(int index);
    /// Selects robot `index` and centres the view on it in the next snapshot (a breakpoint hit:
    /// the frame of that moment is on its way). Keeps the zoom; does not emit robotSelected().
    void centreOnRobot(int index);
    void zoomIn();
    void zoomOut();
    /// The whole world: the world file's `window` view if it shows all of it, else the arena
    /// and every robot fitted to the widget's size (fitView()).
    void fitToWorld();
    /// Forgets every trail point.
    void clearTrails();

Q_SIGNALS:
    /// The user clicked a robot (scene index), or empty space (-1).
    void robotSelected(int index);
    /// The user dragged a body while paused: place it at (x, y) metres, heading radians.
    void moveRequested(bebal::BodyKind kind, int index, double x, double y, double heading);
    void trailsVisibleChanged(bool on);
    /// Rays on or off: the session must then include (or drop) them in its snapshots.
    void raysVisibleChanged(bool on);
    void followingChanged(bool on);
    /// The cursor is over this world point (metres).
    void cursorMoved(QPointF world);
    /// A paint event showed the snapshot with this sequence number and simulated time.
    void framePainted(quint64 sequence, double time);

protected:
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    enum class Drag { None, Pan, Move, Turn };
    struct Hit {
        BodyKind kind = BodyKind::Robot;
        int index = -1;
    };

    void createActions();
    void zoomAt(QPointF screen, double factor);
    void followSelected();
    [[nodiscard]] Hit hitTest(QPointF screen) const;
    [[nodiscard]] Vec2 posePosition(BodyKind kind, int index) const;
    [[nodiscard]] double poseHeading(BodyKind kind, int index) const;

    Snapshot m_snapshot;
    std::vector<TrailBuffer> m_trailBuffers;
    WorldPainter m_painter;
    quint64 m_epoch = ~quint64(0);
    quint64 m_loadId = ~quint64(0);
    quint64 m_paintedSequence = 0;

    double m_scale = 40;   ///< pixels per metre
    QPointF m_centre;      ///< metres
    bool m_fitted = true;  ///< still showing the initial view: refit on resize
    bool m_trails = true;
    bool m_rays = true;
    bool m_follow = false;
    int m_selected = -1;
    int m_hovered = -1;
    bool m_centrePending = false; ///< centreOnRobot(): centre on the selected robot in the next snapshot
    QString m_worldFile;   ///< world file of the last load: reloading it keeps the user's view

    // Mouse interaction.
    Drag m_drag = Drag::None;
    QPointF m_pressPos;
    QPointF m_lastPos;
    bool m_moved = false;
    Hit m_dragHit;
    Vec2 m_grabOffset;          ///< body position minus the world point grabbed
    double m_turnStart = 0;     ///< body heading when a turn started
    double m_turnAngle0 = 0;    ///< angle of the cursor around the body when it started
    bool m_overrideActive = false; ///< paint the dragged body at m_override* until the session confirms
    Hit m_overrideHit;
    Vec2 m_overridePos;
    double m_overrideHeading = 0;
    int m_overrideFrames = 0;

    QAction* m_trailsAction = nullptr;
    QAction* m_raysAction = nullptr;
    QAction* m_followAction = nullptr;
    QAction* m_zoomInAction = nullptr;
    QAction* m_zoomOutAction = nullptr;
    QAction* m_fitAction = nullptr;
};

} // namespace bebal
