#pragma once

#include "core/formats/diagnostic.h"

#include <QDateTime>
#include <QList>
#include <QWidget>

class QComboBox;
class QPlainTextEdit;

namespace bebal {

/// A read-only log with levels (SPEC §11 "Log console"): debug, info, warning, error
/// (QtMsgType: QtDebugMsg, QtInfoMsg, QtWarningMsg, QtCriticalMsg/QtFatalMsg). Shows each entry
/// with its time and level, coloured; a filter hides the levels below the one chosen. Keeps at
/// most kMaxEntries entries (the oldest are dropped).
class LogConsole : public QWidget {
    Q_OBJECT
public:
    static constexpr int kMaxEntries = 5000;

    explicit LogConsole(QWidget* parent = nullptr);

    /// Entries kept (all levels).
    [[nodiscard]] int entryCount() const { return static_cast<int>(m_entries.size()); }
    /// Entries of exactly this level.
    [[nodiscard]] int count(QtMsgType level) const;
    /// The text shown, one line per visible entry (for tests).
    [[nodiscard]] QString visibleText() const;
    /// Lowest level shown.
    [[nodiscard]] QtMsgType minimumLevel() const { return m_minimum; }

public Q_SLOTS:
    /// Adds an entry; multi-line text stays one entry.
    void append(QtMsgType level, const QString& text);
    /// Adds each diagnostic as `file:line:column: message` with its severity as the level.
    void appendDiagnostics(const bebal::Diagnostics& diagnostics);
    /// Shows only entries at `level` or above.
    void setMinimumLevel(QtMsgType level);
    void clear();

private:
    struct Entry {
        QDateTime time;
        QtMsgType level = QtInfoMsg;
        QString text;
    };
    [[nodiscard]] static int rank(QtMsgType level);
    [[nodiscard]] bool visible(const Entry& e) const { return rank(e.level) >= rank(m_minimum); }
    void show(const Entry& e);
    void refill();

    QList<Entry> m_entries;
    QtMsgType m_minimum = QtInfoMsg;
    QComboBox* m_filter = nullptr;
    QPlainTextEdit* m_text = nullptr;
};

} // namespace bebal
