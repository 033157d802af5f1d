#pragma once

#include "app/studio/recoverystore.h"
#include "core/experiment/project.h"

#include <QObject>
#include <functional>
#include <optional>

class QTimer;
class QWidget;

namespace bebal {

/// Autosave and crash recovery for the studio's open project (SPEC §11), apart from the
/// documents: a timer that says when an autosave is due(), a RecoveryStore the sets go to, the
/// rule that an identical set is not written twice and that a project back to its files has no
/// set, and what happens to a set found when its project opens (stale: removed; else the user
/// restores, discards or keeps it). What a set holds, and applying one to the project, is
/// DocumentController's.
class Autosave : public QObject {
    Q_OBJECT
public:
    /// Seconds between two autosaves unless setInterval() says otherwise.
    static constexpr int kDefaultSeconds = 60;

    /// What to do with a recovery set found when its project opens.
    enum class Recovery {
        Restore, ///< open the project with the autosaved changes (unsaved, so the project is modified)
        Discard, ///< delete the set and open the saved files
        Keep,    ///< open the saved files, keep the set, and do not autosave over it this time
    };
    /// Asks the user about a recovery set; must not block in tests and --screenshot runs.
    using Prompt = std::function<Recovery(const RecoverySet& set)>;

    /// Off until setRoot(); the prompt answers Keep until setPrompt(). `dialogParent` parents
    /// askUser()'s message box.
    explicit Autosave(QWidget* dialogParent, QObject* parent = nullptr);

    /// Turns autosave and recovery on with sets under `root` (empty = off).
    void setRoot(const QString& root);
    /// Where sets are written; empty when off.
    [[nodiscard]] QString root() const { return m_store ? m_store->root() : QString(); }
    /// The folder of the set of the project `key` (it may not exist); empty when off.
    [[nodiscard]] QString folderFor(const QString& key) const { return m_store ? m_store->folderFor(key) : QString(); }
    /// Seconds between due() signals; 0 = none (write() still works).
    void setInterval(int seconds);
    [[nodiscard]] int interval() const { return m_seconds; } ///< seconds between autosaves, 0 = off
    /// Replaces the prompt that check() and startupSet() ask.
    void setPrompt(Prompt prompt) { m_prompt = std::move(prompt); }
    /// The studio's question: Restore, Discard or Not Now (= Keep), in a message box.
    [[nodiscard]] Recovery askUser(const RecoverySet& set) const;

    /// A project was opened, closed or saved under another name: nothing of it is written or kept yet.
    void startProject();
    /// Writes `set` (set.written is filled in) unless it holds the same as the last one this
    /// session wrote, or the user kept an older set of the project. A set with no changed part
    /// removes this session's set instead (every edit undone). True if a set was written; a
    /// failure is a notice().
    bool write(RecoverySet set);
    /// A project's identity for recovery: its .exp, else its .xml (clean path).
    [[nodiscard]] static QString projectKey(const ProjectFiles& files);
    /// The project's changes are on disk or thrown away: removes its set, unless the user chose
    /// to keep one found at open (it stays until restored or discarded).
    void discard(const ProjectFiles& files);
    /// For a project just opened: its set, if one is there that is newer than its files and
    /// the user (or `preset`) chose to restore; the caller applies it. A stale set is removed,
    /// a discarded one deleted, a kept one left alone with autosave off for the project. Each
    /// outcome is a notice().
    [[nodiscard]] std::optional<RecoverySet> check(const ProjectFiles& files, std::optional<Recovery> preset);
    /// At start-up without a project: the newest set whose project `locate` still finds (the
    /// files it opens from the set's opened path, or nothing) and whose files are not newer, if
    /// the user chose to restore it (the caller then opens set.openedPath with Restore). Stale
    /// sets on the way and a discarded one are removed.
    [[nodiscard]] std::optional<RecoverySet> startupSet(const std::function<std::optional<ProjectFiles>(const QString& openedPath)>& locate);
    /// A restored set is this session's from now on: autosave goes on over it.
    void adopt() { m_owned = true; }
    /// True if any of `files` was saved after the set was written.
    [[nodiscard]] static bool isStale(const RecoverySet& set, const ProjectFiles& files);

Q_SIGNALS:
    /// The interval passed: DocumentController writes the project's set.
    void due();
    /// Something the user should know (a failed write, a discarded or kept set).
    void notice(QtMsgType type, const QString& message);

private:
    QWidget* m_dialogParent = nullptr;
    std::optional<RecoveryStore> m_store;
    Prompt m_prompt;
    QTimer* m_timer = nullptr;
    int m_seconds = kDefaultSeconds;
    bool m_kept = false;   ///< the user kept a found set: do not autosave over it
    bool m_owned = false;  ///< the open project's set was written (or restored) by this session
    QString m_content;     ///< what the last write() wrote, to skip identical ones
};

} // namespace bebal
