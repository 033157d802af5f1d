#pragma once

// Helpers for comparing run folders, shared by the evolve tests.

#include <QDir>
#include <QFile>
#include <QStringList>

#include <expected>

namespace bebal::test {

/// The error of a failed std::expected as UTF-8, empty on success (QVERIFY2 evaluates its
/// message even when the check passes, and error() of a success is undefined).
template <typename T>
QByteArray why(const std::expected<T, QString>& e)
{
    return e ? QByteArray() : e.error().toUtf8();
}

inline QStringList readLines(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {QStringLiteral("<cannot read %1>").arg(path)};
    QStringList lines = QString::fromUtf8(f.readAll()).split(u'\n');
    if (!lines.isEmpty() && lines.back().isEmpty())
        lines.removeLast();
    return lines;
}

/// The CSV lines of `path` with column `drop` removed (-1: none) and only the first `keep`
/// columns kept (-1: all): the time columns differ between runs, nothing else may.
inline QStringList csvWithout(const QString& path, int drop, int keep = -1)
{
    QStringList out;
    for (const QString& line : readLines(path)) {
        QStringList cells = line.split(u',');
        if (keep >= 0)
            cells = cells.mid(0, keep);
        if (drop >= 0 && drop < cells.size())
            cells.removeAt(drop);
        out << cells.join(u',');
    }
    return out;
}

/// results.csv without its time column.
inline QStringList fitnessColumns(const QString& runDir) { return csvWithout(runDir + QStringLiteral("/results.csv"), -1, 4); }

/// Every NNNN.gen file of a run (name + lines without time_ms), in name order.
inline QStringList generations(const QString& runDir)
{
    QStringList out;
    const QStringList names = QDir(runDir).entryList({QStringLiteral("*.gen")}, QDir::Files, QDir::Name);
    for (const QString& name : names) {
        out << name;
        out << csvWithout(runDir + u'/' + name, 1);
    }
    return out;
}

} // namespace bebal::test
