#pragma once

#include <QString>
#include <QStringList>
#include <expected>
#include <optional>
#include <vector>

namespace bebal {

/// Where robots spent their time: a grid of square cells over the arena counting the rows of
/// movement logs (MovementLog: one row per robot and control cycle) whose position falls in
/// each cell. A count is therefore "control cycles spent there" (× the control interval =
/// seconds), summed over the robots and files read. Rows outside the grid are counted apart
/// (outside()). Cells are numbered from the grid's lower-left corner: column 0 at minX,
/// row 0 at minY (y up, as the world).
class HeatMapGrid {
public:
    /// A grid covering minX … minX + columns · cell, minY … minY + rows · cell (metres).
    /// `cell` > 0; columns and rows ≥ 1.
    HeatMapGrid(double minX, double minY, double cell, int columns, int rows);
    /// The grid of `cell`-metre cells covering an arena of `width` × `height` metres centred
    /// on the origin (a world's `size`), rounded up to whole cells.
    [[nodiscard]] static HeatMapGrid forArena(double width, double height, double cell);

    [[nodiscard]] double minX() const { return m_minX; }
    [[nodiscard]] double minY() const { return m_minY; }
    [[nodiscard]] double cellSize() const { return m_cell; }
    [[nodiscard]] int columns() const { return m_columns; }
    [[nodiscard]] int rows() const { return m_rows; }
    [[nodiscard]] qint64 count(int column, int row) const;
    /// The largest cell count (0 if empty).
    [[nodiscard]] qint64 maxCount() const;
    /// Positions counted in cells, and those that fell outside the grid.
    [[nodiscard]] qint64 total() const { return m_total; }
    [[nodiscard]] qint64 outside() const { return m_outside; }
    /// Movement-log files read so far.
    [[nodiscard]] int files() const { return m_files; }

    /// Counts one position (metres).
    void add(double x, double y);
    /// Reads a movement log (header `time,robot,x,y,heading,behaviour`) and counts every row's
    /// position. An error names the file, line and column and what is wrong; rows read before
    /// it stay counted only if it succeeds (a damaged file adds nothing).
    [[nodiscard]] std::optional<QString> addMovementLog(const QString& path);
    /// The grid as CSV: `column,row,x_min,y_min,x_max,y_max,count`, one row per cell (row 0
    /// first, then by column), through QSaveFile. An error message on failure.
    [[nodiscard]] std::optional<QString> writeCsv(const QString& path) const;

    /// The movement logs of a run folder's `movement/` (what `bebal evolve` and the studio
    /// write: `GGGG_<robot>.csv`, `GGGG_III_<robot>.csv` …): of generation `generation`
    /// (1-based), or of every generation if 0; name order. An error (with a hint) if the folder
    /// has no movement logs at all, or none of that generation.
    [[nodiscard]] static std::expected<QStringList, QString> movementLogsOf(const QString& runDirectory, int generation);

private:
    double m_minX, m_minY, m_cell;
    int m_columns, m_rows;
    std::vector<qint64> m_counts; ///< row-major, row 0 first
    qint64 m_total = 0;
    qint64 m_outside = 0;
    int m_files = 0;
};

} // namespace bebal
