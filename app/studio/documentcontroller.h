#pragma once

#include "app/studio/project.h"
#include "app/studio/projectloader.h"
#include "app/studio/worldposepatcher.h"
#include "core/sim/snapshot.h"

#include <QObject>
#include <QStringList>
#include <memory>
#include <optional>

class QUndoStack;
class QWidget;

namespace bebal {

class Registry;

/// The open project's documents and files (SPEC §11): opens a folder or any of its files
/// through ProjectLoader, keeps the behaviour document, variables and experiment that the
/// editors change (through one QUndoStack), collects robot/block poses moved in the world view,
/// saves what changed (XML, .var, .exp, and the poses patched into the .world), "save as" under
/// a new name, recent files, and asks before unsaved changes are lost. Lives on the GUI thread.
class DocumentController : public QObject {
    Q_OBJECT
public:
    /// Recent files remembered.
    static constexpr int kMaxRecentFiles = 10;

    /// `dialogParent` hosts the prompts; `persistent` = read and write QSettings (recent files).
    DocumentController(std::shared_ptr<const Registry> registry, QWidget* dialogParent, bool persistent, QObject* parent = nullptr);
    ~DocumentController() override;

    [[nodiscard]] bool hasProject() const { return m_project.has_value(); }
    /// The open project; only valid while hasProject().
    [[nodiscard]] const Project& project() const { return *m_project; }
    /// Documents the editors change (nullptr without a project / without an .exp). Report edits
    /// made outside undoStack() with markModified().
    [[nodiscard]] BehaviourDocument* behaviours();
    [[nodiscard]] VarFile* variables();
    [[nodiscard]] ExperimentFile* experiment();
    /// One undo history for the project's documents; its clean state is "saved".
    [[nodiscard]] QUndoStack* undoStack() const { return m_undo; }
    /// Unsaved changes: edits, moved bodies, or markModified().
    [[nodiscard]] bool isDirty() const;
    /// What would be saved, for prompts: e.g. "behaviours (avoid.xml)".
    [[nodiscard]] QStringList unsavedParts() const;
    /// The file or folder the user opened (for titles and recent files).
    [[nodiscard]] QString openedPath() const { return m_openedPath; }
    /// Short name for the window title: the .exp / .xml file name, "[*]" placeholder appended.
    [[nodiscard]] QString title() const;
    /// Poses moved in the view and not yet saved.
    [[nodiscard]] const QList<ModelPose>& movedPoses() const { return m_poses; }
    [[nodiscard]] QStringList recentFiles() const;

public Q_SLOTS:
    /// Opens `path` (after maybeSave() when interactive). On failure nothing changes and
    /// openFailed() tells why. Returns true on success.
    bool open(const QString& path);
    /// Opens the current project again from disk (discarding unsaved changes after a prompt).
    bool reload();
    /// Closes the project (after a prompt). Returns false if the user cancelled.
    bool close();
    /// Saves every changed document; returns false (and reports through saveFailed) on failure.
    bool save();
    /// Saves the behaviours, variables (and experiment) as `<base>.xml/.var/.exp` at `path`,
    /// pointing the new .exp at the same world, then opens the copy. Returns false on failure.
    bool saveAs(const QString& path);
    /// Records a body moved by hand (LiveSession::bodyMoved): its pose goes into the .world on save.
    void recordMovedBody(bebal::BodyKind kind, int index, const QString& name, double x, double y, double heading);
    /// Flags a change made outside the undo stack.
    void markModified();
    /// Re-evaluates the dirty state after behaviours(), variables() or experiment() were changed
    /// in place (e.g. copied from the editors' models): what differs from the files is unsaved.
    void documentsChanged() { updateDirty(); }
    void clearRecentFiles();

public:
    /// Asks whether to save unsaved changes: true = go on (saved or discarded), false = cancel.
    [[nodiscard]] bool maybeSave();

Q_SIGNALS:
    /// A project was opened (replacing any previous one).
    void projectOpened(const bebal::Project& project);
    void projectClosed();
    /// Opening `path` failed; nothing was changed.
    void openFailed(const QString& path, const bebal::Diagnostics& diagnostics);
    void saveFailed(const QString& message);
    /// Saved; `files` are what was written.
    void saved(const QStringList& files);
    void dirtyChanged(bool dirty);
    void recentFilesChanged();
    /// Notes for the log (e.g. a pose that could not be written back).
    void notice(QtMsgType level, const QString& text);

private:
    void setProject(Project project, const QString& openedPath);
    void addRecent(const QString& path);
    void updateDirty();
    [[nodiscard]] std::optional<QString> writeWorldPoses(QStringList* written);
    [[nodiscard]] bool documentChanged() const;
    [[nodiscard]] bool variablesChanged() const;
    [[nodiscard]] bool experimentChanged() const;

    std::shared_ptr<const Registry> m_registry;
    ProjectLoader m_loader;
    QWidget* m_dialogParent = nullptr;
    bool m_persistent = true;
    std::optional<Project> m_project;
    QString m_openedPath;
    // What is on disk, to save only what changed (the XML writer is canonical: an untouched
    // hand-written file is never rewritten).
    BehaviourDocument m_savedDocument;
    VarFile m_savedVariables;
    std::optional<ExperimentFile> m_savedExperiment;
    QList<ModelPose> m_poses;
    bool m_modified = false;
    bool m_lastDirty = false;
    QUndoStack* m_undo = nullptr;
};

} // namespace bebal
