#pragma once

#include "core/experiment/movementlog.h"

#include <QString>
#include <QStringList>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace bebal {

class Trial;
struct TrialSetup;

/// The movement logs of one trial: a MovementLog per robot whose `<Robot>` says
/// `log_movement="true"`, all in one folder, named by a caller's rule (`bebal run`:
/// `<robot>_movement.csv`; an evolution: `GGGG_<robot>.csv` …). Used by `bebal run`,
/// `bebal evolve`, `bebal replay` and the studio's live session alike.
class TrialMovementLog {
public:
    /// Maps a robot's name (already made safe for a file name, see safeName()) to its file name.
    using FileName = std::function<QString(const QString& robot)>;

    /// Logs into `folder` (made when the first file is opened); `fileName` defaults to
    /// "<robot>_movement.csv".
    explicit TrialMovementLog(QString folder, FileName fileName = {});
    ~TrialMovementLog();
    TrialMovementLog(TrialMovementLog&&) noexcept;
    TrialMovementLog& operator=(TrialMovementLog&&) noexcept;

    /// True if any robot of `setup`'s program has log_movement="true".
    [[nodiscard]] static bool wanted(const TrialSetup& setup);
    /// `robot` with every character outside A–Z, a–z, 0–9, '.', '-' and '_' replaced by '_'
    /// ("position:0" → "position_0"), so that any robot name makes a file name.
    [[nodiscard]] static QString safeName(const QString& robot);

    /// Opens the files of the robots `setup` logs (before a run, to fail early); the first
    /// error message, or nothing.
    [[nodiscard]] std::optional<QString> open(const TrialSetup& setup);
    /// Appends one row per logged robot of `trial` at its current time (opening the files of
    /// robots a swapped program newly logs). Call after every step.
    void record(const Trial& trial);
    /// Writes every file to its place; the first error (of opening or writing), or nothing.
    /// Nothing more is recorded after it.
    [[nodiscard]] std::optional<QString> commit();

    /// The files opened so far, in the order they were opened.
    [[nodiscard]] QStringList paths() const;
    /// The folder the files go to.
    [[nodiscard]] const QString& folder() const { return m_folder; }

private:
    struct Entry {
        QString robot; ///< the `<Robot>` name
        std::unique_ptr<MovementLog> log;
    };
    Entry* entryFor(const QString& robot);

    QString m_folder;
    FileName m_fileName;
    std::vector<Entry> m_entries;
    std::optional<QString> m_error; ///< the first failure
    bool m_committed = false;
};

} // namespace bebal
