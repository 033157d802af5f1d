#pragma once

#include "core/formats/worldposepatcher.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QList>
#include <QString>
#include <optional>

namespace bebal {

/// One project's unsaved changes as the autosave wrote them (SPEC §11, crash recovery).
struct RecoverySet {
    QString project;                   ///< the project's identity: its .exp, else its .xml (absolute, clean)
    QString openedPath;                ///< what the user had opened (the file or folder to open again)
    QDateTime written;                 ///< when the set was written (UTC)
    std::optional<QString> behaviours; ///< the behaviours' XML, if they were modified
    std::optional<QString> variables;  ///< the .var text, if modified
    std::optional<QString> experiment; ///< the .exp text, if modified
    QList<ModelPose> poses;            ///< bodies moved by hand and not yet saved into the .world
    QString folder;                    ///< where the set is stored (filled in by read())
};

/// The recovery folder (SPEC §11): one sub-folder per project, named by a hash of the project's
/// path, holding the modified documents and a `manifest.json` that lists them with the project,
/// the time and the moved poses. Every file goes through QSaveFile and the manifest is written
/// last, so a crash while writing leaves the previous set readable. Plain file I/O; no prompts.
class RecoveryStore {
    Q_DECLARE_TR_FUNCTIONS(bebal::RecoveryStore)
public:
    /// Version written into, and required of, manifest.json.
    static constexpr int kFormatVersion = 1;

    /// `root` is the folder that holds one sub-folder per project (created when needed).
    explicit RecoveryStore(QString root);

    /// QStandardPaths::AppDataLocation + "/recovery".
    [[nodiscard]] static QString defaultRoot();
    [[nodiscard]] const QString& root() const { return m_root; }
    /// The folder of `project`'s set: root/<first 16 hex digits of the SHA-1 of the path>.
    [[nodiscard]] QString folderFor(const QString& project) const;

    /// Writes `set` (replacing the project's previous one). Returns an error message on failure.
    [[nodiscard]] std::optional<QString> write(const RecoverySet& set) const;
    /// The stored set of `project`, if there is a complete one.
    [[nodiscard]] std::optional<RecoverySet> read(const QString& project) const;
    /// Every complete set under root(), newest first.
    [[nodiscard]] QList<RecoverySet> all() const;
    /// Deletes `project`'s set; true if there was one.
    bool remove(const QString& project) const;

private:
    [[nodiscard]] std::optional<RecoverySet> readFolder(const QString& folder) const;

    QString m_root;
};

} // namespace bebal
