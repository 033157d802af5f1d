#pragma once

#include "core/experiment/heatmap.h"
#include "core/sim/snapshot.h"
#include "widgets/worldpainter.h"

#include <QImage>
#include <QWidget>
#include <optional>

namespace bebal {

/// A trajectory heat map drawn over the world (issue 14): the world as the world view paints
/// it (WorldPainter: floor, zones, walls, blocks and robots of `snapshot`, no trails or rays),
/// fitted to the widget (robots where the snapshot has them, without labels), and over it each cell
/// of a HeatMapGrid with a count, coloured from pale yellow (one cycle) to dark red (the most),
/// translucent, with a colour scale. The shade follows log(1 + count) / log(1 + maxCount), so
/// that the paths robots took still show beside a corner where one sat for minutes. GUI thread only.
class HeatMapView : public QWidget {
    Q_OBJECT
public:
    explicit HeatMapView(QWidget* parent = nullptr);

    /// The world to draw under the cells (a snapshot of the world view; its scene gives the arena).
    void setWorld(const Snapshot& snapshot);
    void setGrid(std::optional<HeatMapGrid> grid);
    [[nodiscard]] const std::optional<HeatMapGrid>& grid() const { return m_grid; }
    [[nodiscard]] const Snapshot& world() const { return m_snapshot; }
    /// The colour of a cell holding `count` of `max` (alpha included); transparent for 0.
    [[nodiscard]] static QColor colourFor(qint64 count, qint64 max);

    /// The picture at `size` pixels (what exportPng writes).
    [[nodiscard]] QImage render(QSize size);
    /// Writes render(size) as PNG through QSaveFile (size empty: the widget's, at least 800 × 600).
    [[nodiscard]] std::optional<QString> exportPng(const QString& path, QSize size = {});

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    void paintAll(QPainter& p, QSize size);

    Snapshot m_snapshot;
    std::optional<HeatMapGrid> m_grid;
    WorldPainter m_painter;
};

} // namespace bebal
