#pragma once

#include "core/sim/snapshot.h"
#include "widgets/trailbuffer.h"
#include "widgets/viewdetail.h"

#include <QCoreApplication>
#include <QFont>
#include <QHash>
#include <QPainterPath>
#include <QPixmap>
#include <QPointF>
#include <QSize>
#include <QTransform>
#include <optional>
#include <vector>

class QFontMetricsF;
class QPainter;

namespace bebal {

/// Paints one Snapshot of the world (what WorldView shows): floor and grid, translucent zones,
/// walls, trails fading with age, sonar and laser rays, blocks, robots with heading line,
/// gripper paddles and carried block, a label with each robot's active behaviour, a scale bar.
/// The static part (floor, grid, zones, walls) is cached as a pixmap while the scene and the
/// view stay the same. Robots off screen are skipped; in a crowd (ViewDetail) labels are thinned
/// out so they never overlap, rays are drawn for the selected and hovered robot only, and
/// robots too small to see are drawn as dots. GUI thread only.
class WorldPainter {
    Q_DECLARE_TR_FUNCTIONS(bebal::WorldPainter)
public:
    /// How the world is looked at.
    struct View {
        QSize size;          ///< pixels painted
        double scale = 40;   ///< pixels per metre
        QPointF centre;      ///< world point (metres) at the centre
        int selected = -1;   ///< highlighted robot
        int hovered = -1;    ///< robot under the cursor (gets its label and rays in a crowd too)
        bool trails = true;
        bool rays = true;
        bool labels = true;  ///< the robots' behaviour labels (off: e.g. under a heat map)
        QFont font;
    };
    /// A body the user is dragging: painted here instead of where the snapshot has it.
    struct Moved {
        BodyKind kind = BodyKind::Robot;
        int index = -1;
        Vec2 position;
        double heading = 0;
    };

    /// The world (metres, y up) → screen (pixels) transform of `view`.
    [[nodiscard]] static QTransform worldToScreen(const View& view);
    /// Paints `snapshot` (and `trails`, one per robot) over `view.size` pixels.
    void paint(QPainter& painter, const Snapshot& snapshot, const std::vector<TrailBuffer>& trails, const View& view,
               const std::optional<Moved>& moved);

    /// The level of detail the last paint() used and how many robots it found on screen (for
    /// tests and benchmarks).
    [[nodiscard]] const ViewDetail& detail() const { return m_detail; }
    [[nodiscard]] int robotsInView() const { return m_inViewCount; }
    /// Robots (scene indices) whose label the last paint() showed, most important first.
    [[nodiscard]] const std::vector<int>& labelled() const { return m_labelled; }

private:
    [[nodiscard]] Vec2 positionOf(BodyKind kind, int index) const;
    [[nodiscard]] double headingOf(BodyKind kind, int index) const;
    [[nodiscard]] QPointF screen(Vec2 world) const;
    void paintEmpty(QPainter& p);
    void paintStatic(QPainter& p);
    void paintTrails(QPainter& p, const std::vector<TrailBuffer>& trails);
    void paintRays(QPainter& p);
    void paintObjects(QPainter& p, bool held);
    void paintRobots(QPainter& p);
    void paintLabels(QPainter& p);
    void paintScaleBar(QPainter& p);
    void rebuildWallPath();
    /// Finds the robots on screen and chooses m_detail.
    void chooseDetail();
    /// True for the selected and the hovered robot: they always get their label and rays.
    [[nodiscard]] bool featured(size_t robot) const;
    [[nodiscard]] double labelWidth(const QString& text, const QFontMetricsF& metrics);

    // The frame being painted.
    const Snapshot* m_snapshot = nullptr;
    View m_view;
    std::optional<Moved> m_moved;
    ViewDetail m_detail;
    std::vector<char> m_inView; ///< per robot: on screen this frame
    int m_inViewCount = 0;
    std::vector<int> m_labelled;
    QHash<QString, double> m_labelWidths; ///< text → pixels, for m_labelFont
    QFont m_labelFont;

    // Cached static layer (floor, grid, zones, walls) and the wall outline.
    QPixmap m_static;
    const Scene* m_staticScene = nullptr;
    double m_staticScale = 0;
    QPointF m_staticCentre;
    QPainterPath m_wallPath;
    const Scene* m_wallScene = nullptr;
};

} // namespace bebal
