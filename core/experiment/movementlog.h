#pragma once

#include <QString>
#include <expected>
#include <memory>
#include <optional>

class QSaveFile;
class QTextStream;

namespace bebal {

class SimRobot;

/// One movement CSV (thesis §4.4 `log_movement`; `bebal run --trail`): the header
/// `time,robot,x,y,heading,behaviour`, then one row per robot and control cycle: simulated
/// time in s (3 decimals), the robot's name, position in m (4 decimals), heading in degrees
/// counter-clockwise from +x (2 decimals), and the active behaviour's name (empty if none).
/// Written through QSaveFile: the file appears (or replaces an old one) only on commit().
/// Not thread-safe; used by one thread at a time.
class MovementLog {
public:
    /// Opens `path` (its folder must exist) and writes the header; an error message naming the
    /// file on failure.
    [[nodiscard]] static std::expected<std::unique_ptr<MovementLog>, QString> open(const QString& path);
    ~MovementLog();
    MovementLog(const MovementLog&) = delete;
    MovementLog& operator=(const MovementLog&) = delete;

    /// The header line (without newline).
    [[nodiscard]] static QString header();
    /// Appends one row for `robot` (named `name`) at `time` seconds.
    void write(double time, const QString& name, const SimRobot& robot, const QString& behaviour);
    /// Writes the file to its place; an error message naming the file on failure. Nothing can
    /// be written after it.
    [[nodiscard]] std::optional<QString> commit();

    [[nodiscard]] const QString& path() const { return m_path; }
    /// Rows written so far (without the header).
    [[nodiscard]] qint64 rows() const { return m_rows; }

private:
    explicit MovementLog(QString path);
    QString m_path;
    std::unique_ptr<QSaveFile> m_file;
    std::unique_ptr<QTextStream> m_out;
    qint64 m_rows = 0;
    bool m_committed = false;
};

} // namespace bebal
