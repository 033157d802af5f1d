#include "core/experiment/heatmap.h"

#include "core/experiment/movementlog.h"
#include "core/formats/textio.h"

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <algorithm>
#include <cmath>

namespace bebal {

HeatMapGrid::HeatMapGrid(double minX, double minY, double cell, int columns, int rows)
    : m_minX(minX), m_minY(minY), m_cell(cell > 0 ? cell : 1), m_columns(std::max(1, columns)), m_rows(std::max(1, rows)),
      m_counts(static_cast<size_t>(m_columns) * static_cast<size_t>(m_rows), 0)
{
}

HeatMapGrid HeatMapGrid::forArena(double width, double height, double cell)
{
    cell = cell > 0 ? cell : 1;
    const int columns = std::max(1, static_cast<int>(std::ceil(width / cell - 1e-9)));
    const int rows = std::max(1, static_cast<int>(std::ceil(height / cell - 1e-9)));
    return HeatMapGrid(-columns * cell / 2, -rows * cell / 2, cell, columns, rows);
}

qint64 HeatMapGrid::count(int column, int row) const
{
    if (column < 0 || row < 0 || column >= m_columns || row >= m_rows)
        return 0;
    return m_counts[static_cast<size_t>(row) * static_cast<size_t>(m_columns) + static_cast<size_t>(column)];
}

qint64 HeatMapGrid::maxCount() const
{
    return m_counts.empty() ? 0 : *std::max_element(m_counts.begin(), m_counts.end());
}

void HeatMapGrid::add(double x, double y)
{
    const double cx = std::floor((x - m_minX) / m_cell), cy = std::floor((y - m_minY) / m_cell);
    if (!(cx >= 0 && cy >= 0 && cx < m_columns && cy < m_rows)) { // NaN lands here too
        ++m_outside;
        return;
    }
    ++m_counts[static_cast<size_t>(cy) * static_cast<size_t>(m_columns) + static_cast<size_t>(cx)];
    ++m_total;
}

std::optional<QString> HeatMapGrid::addMovementLog(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return QStringLiteral("cannot read the movement log '%1': %2").arg(path, f.errorString());
    const QStringList lines = QString::fromUtf8(f.readAll()).split(u'\n');
    if (lines.isEmpty() || lines[0].trimmed() != MovementLog::header())
        return QStringLiteral("%1:1:1: not a movement log: its first line must be '%2' (what bebal run --trail and LOG_MOVEMENT write)")
            .arg(path, MovementLog::header());
    std::vector<std::pair<double, double>> points;
    points.reserve(static_cast<size_t>(lines.size()));
    for (qsizetype n = 1; n < lines.size(); ++n) {
        const QString line = lines[n].trimmed();
        if (line.isEmpty())
            continue;
        // time,robot,x,y,heading,behaviour: robot names cannot hold a comma (they are Stage
        // names), so x and y are the third and fourth cells.
        const QStringList cells = line.split(u',');
        if (cells.size() < 5)
            return QStringLiteral("%1:%2:1: '%3' has %4 cell(s), not time,robot,x,y,heading,behaviour (the file is cut short or "
                                  "damaged: write it again with bebal replay)")
                .arg(path).arg(n + 1).arg(line.left(60)).arg(cells.size());
        bool okX = false, okY = false;
        const double x = cells[2].toDouble(&okX), y = cells[3].toDouble(&okY);
        if (!okX || !okY || !std::isfinite(x) || !std::isfinite(y)) {
            const qsizetype column = cells[0].size() + cells[1].size() + 3 + (okX ? cells[2].size() + 1 : 0);
            return QStringLiteral("%1:%2:%3: '%4' is not a position in metres (x and y are the third and fourth cells)")
                .arg(path).arg(n + 1).arg(column).arg(okX ? cells[3] : cells[2]);
        }
        points.emplace_back(x, y);
    }
    for (const auto& [x, y] : points)
        add(x, y);
    ++m_files;
    return std::nullopt;
}

std::optional<QString> HeatMapGrid::writeCsv(const QString& path) const
{
    QString text = QStringLiteral("column,row,x_min,y_min,x_max,y_max,count\n");
    auto metres = [](double v) { return QString::number(std::abs(v) < 1e-12 ? 0.0 : v, 'f', 4); };
    for (int r = 0; r < m_rows; ++r)
        for (int c = 0; c < m_columns; ++c) {
            const double x0 = m_minX + c * m_cell, y0 = m_minY + r * m_cell;
            text += QStringLiteral("%1,%2,%3,%4,%5,%6,%7\n")
                        .arg(c).arg(r).arg(metres(x0), metres(y0), metres(x0 + m_cell), metres(y0 + m_cell)).arg(count(c, r));
        }
    if (auto saved = saveText(path, text); !saved)
        return saved.error();
    return std::nullopt;
}

std::expected<QStringList, QString> HeatMapGrid::movementLogsOf(const QString& runDirectory, int generation)
{
    const QDir movement(QDir(runDirectory).filePath(QStringLiteral("movement")));
    if (!movement.exists())
        return std::unexpected(QStringLiteral("%1 has no movement logs (no movement/ folder): give a run folder of an experiment whose "
                                              "robots have log_movement=\"true\" and LOG_MOVEMENT best or all")
                                   .arg(QDir::toNativeSeparators(runDirectory)));
    static const QRegularExpression name(QStringLiteral("^(\\d{4,9})_.*\\.csv$"));
    QStringList files;
    bool any = false;
    for (const QString& f : movement.entryList({QStringLiteral("*.csv")}, QDir::Files, QDir::Name)) {
        const auto m = name.match(f);
        if (!m.hasMatch())
            continue;
        any = true;
        if (generation == 0 || m.captured(1).toInt() == generation)
            files << movement.filePath(f);
    }
    if (!any)
        return std::unexpected(QStringLiteral("%1 holds no movement logs (GGGG_<robot>.csv)").arg(QDir::toNativeSeparators(movement.path())));
    if (files.isEmpty())
        return std::unexpected(QStringLiteral("%1 holds no movement log of generation %2 (LOG_MOVEMENT best writes one per generation "
                                              "and robot; choose another generation, or 0 for the whole run)")
                                   .arg(QDir::toNativeSeparators(movement.path()))
                                   .arg(generation));
    return files;
}

} // namespace bebal
