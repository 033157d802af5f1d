#pragma once

#include "app/studio/autosave.h"
#include "core/experiment/project.h"
#include "core/experiment/projectloader.h"
#include "core/formats/worldposepatcher.h"
#include "core/sim/snapshot.h"

#include <QObject>
#include <QStringList>
#include <functional>
#include <memory>
#include <optional>

class QTimer;
class QUndoStack;
class QWidget;

namespace bebal {

class Registry;

/// The open project's documents and files (SPEC §11): opens a folder or any of its files
/// through ProjectLoader, keeps the behaviour document, variables and experiment that the
/// editors change (through one QUndoStack), collects robot/block poses moved in the world view,
/// saves what changed (XML, .var, .exp, and the poses patched into the .world), "save as" under
/// a new name, recent files, and asks before unsaved changes are lost. Autosave and crash
/// recovery (SPEC §11) through an Autosave: every autosaveInterval() seconds the modified
/// documents and poses go to its RecoveryStore; a save, a close or discardRecovery() removes
/// them; opening a project whose recovery set is newer than its files asks (through an
/// injectable prompt) whether to restore it, and a restored set is applied here. A world or .cfg opened on its own (or File ▸ New Controller) becomes a new,
/// unsaved project with a starter controller (isNew()): an injectable prompt picks the template
/// and robots, saving asks where (another injectable prompt) and writes .xml, .var and .exp.
/// Lives on the GUI thread.
class DocumentController : public QObject {
    Q_OBJECT
public:
    /// Recent files remembered.
    static constexpr int kMaxRecentFiles = 10;
    /// Seconds between two autosaves unless setAutosaveInterval() says otherwise.
    static constexpr int kDefaultAutosaveSeconds = Autosave::kDefaultSeconds;
    /// What to do with a recovery set found when its project opens (Autosave::Recovery).
    using Recovery = Autosave::Recovery;
    /// Asks the user about a recovery set; must not block in tests and --screenshot runs.
    using RecoveryPrompt = Autosave::Prompt;
    /// Picks the template and robots of a new controller; `draft` is the world with the default
    /// one. std::nullopt = cancel (nothing opens).
    using ControllerPrompt = std::function<std::optional<ControllerChoice>(const Project& draft)>;
    /// Asks where to save a new project's .exp (the .xml and .var go beside it); `suggested` is
    /// Project::suggestedExperiment. An empty answer cancels the save.
    using SavePathPrompt = std::function<QString(const QString& suggested)>;
    /// Called when the experiment about to open names PLUGINS the studio has not loaded
    /// (`missing`: their files, resolved); the open stops there. Plugins load only at start-up.
    using PluginsPrompt = std::function<void(const QString& path, const QStringList& missing)>;
    /// What to do with unsaved changes before they would be lost.
    enum class Unsaved { Save, Discard, Cancel };
    /// Asks about unsaved changes (`parts` as unsavedParts() lists them).
    using UnsavedPrompt = std::function<Unsaved(const QStringList& parts)>;

    /// `dialogParent` hosts the prompts; `persistent` = read and write QSettings (recent files)
    /// and autosave into RecoveryStore::defaultRoot(), asking about recovery sets in a message
    /// box. Not persistent: no autosave or recovery until setRecoveryRoot() turns it on, and the
    /// prompt answers Keep until setRecoveryPrompt() replaces it.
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

    /// Where recovery sets are written (empty = autosave and recovery off).
    [[nodiscard]] QString recoveryRoot() const { return m_autosave->root(); }
    /// Turns autosave and recovery on with sets under `root` (empty = off).
    void setRecoveryRoot(const QString& root);
    /// The open project's recovery folder (it may not exist), or empty.
    [[nodiscard]] QString recoveryFolder() const;
    /// Replaces the question about a recovery set found at open or at start-up.
    void setRecoveryPrompt(RecoveryPrompt prompt) { m_autosave->setPrompt(std::move(prompt)); }
    /// Seconds between autosaves; 0 = off (autosaveNow() still works).
    void setAutosaveInterval(int seconds) { m_autosave->setInterval(seconds); }
    /// Seconds between autosaves, 0 = off.
    [[nodiscard]] int autosaveInterval() const { return m_autosave->interval(); }
    /// The project's identity for recovery: its .exp, else its .xml.
    [[nodiscard]] static QString projectKey(const ProjectFiles& files);

    /// The open project is a new controller that has never been saved (ProjectFiles::isNew()).
    [[nodiscard]] bool isNew() const { return m_project && m_project->files.isNew(); }
    /// No prompt (the default): new controllers use the default template for every robot.
    void setControllerPrompt(ControllerPrompt prompt) { m_controllerPrompt = std::move(prompt); }
    /// No prompt (the default): an experiment whose PLUGINS are not loaded opens as far as it
    /// can without them, and its diagnostics say which plugin is missing.
    void setPluginsPrompt(PluginsPrompt prompt) { m_pluginsPrompt = std::move(prompt); }
    /// The files an experiment's PLUGINS names that are not loaded (Registry::loadedPlugin()).
    [[nodiscard]] QStringList missingPlugins(const QString& experiment) const;
    /// No prompt (the default): saving a new project fails with a message.
    void setSavePathPrompt(SavePathPrompt prompt) { m_savePathPrompt = std::move(prompt); }
    /// Replaces the message box that asks whether to save changes.
    void setUnsavedPrompt(UnsavedPrompt prompt) { m_unsavedPrompt = std::move(prompt); }

public Q_SLOTS:
    /// Opens `path` (after maybeSave() when interactive). On failure nothing changes and
    /// openFailed() tells why. Returns true on success.
    bool open(const QString& path);
    /// Opens the current project again from disk (discarding unsaved changes after a prompt).
    bool reload();
    /// Starts a new, unsaved controller for the world or Player .cfg `worldOrConfig` (empty =
    /// the open project's), made for `choice`, or for what the controller prompt answers when
    /// there is no choice (the default template for every robot without a prompt). Asks about
    /// unsaved changes first. False if cancelled or the world cannot be loaded (openFailed).
    bool newController(const QString& worldOrConfig = QString(), std::optional<bebal::ControllerChoice> choice = std::nullopt);
    /// Closes the project (after a prompt). Returns false if the user cancelled.
    bool close();
    /// Saves every changed document; returns false (and reports through saveFailed) on failure.
    /// A new project asks where (the save path prompt) and is saved as there (saveAs()).
    bool save();
    /// Saves the behaviours, variables (and experiment) as `<base>.xml/.var/.exp` at `path`,
    /// pointing the new .exp at the same world (a new project's LOG_FOLDER becomes
    /// `log/<base>`), then opens the copy. Returns false on failure.
    bool saveAs(const QString& path);
    /// Records a body moved by hand (LiveSession::bodyMoved): its pose goes into the .world on save.
    void recordMovedBody(bebal::BodyKind kind, int index, const QString& name, double x, double y, double heading);
    /// Flags a change made outside the undo stack.
    void markModified();
    /// Re-evaluates the dirty state after behaviours(), variables() or experiment() were changed
    /// in place (e.g. copied from the editors' models): what differs from the files is unsaved.
    void documentsChanged() { updateDirty(); }
    void clearRecentFiles();
    /// Writes the modified documents and poses into the recovery folder if anything changed
    /// since the last autosave (the timer calls it); removes this session's set once nothing is
    /// modified any more. True if a set was written.
    bool autosaveNow();
    /// At start-up without a project: offers the newest recovery set whose files still exist
    /// and opens its project (restored) if the prompt says Restore. True if a project opened.
    bool offerStartupRecovery();
    /// A clean end of the session (the window closed after maybeSave()): removes the open
    /// project's recovery set, unless the user chose to keep one that was found.
    void discardRecovery();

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
    bool openPath(const QString& path, std::optional<Recovery> preset);
    bool openNew(const ProjectFiles& files, const QString& openedPath, std::optional<ControllerChoice> choice);
    void rememberExperiment();
    [[nodiscard]] QString lastExperimentIn(const QString& folder) const;
    void setProject(Project project, const QString& openedPath, std::optional<Recovery> preset = std::nullopt);
    void restoreRecovery(const RecoverySet& set);
    void addRecent(const QString& path);
    [[nodiscard]] QString newControllerSource() const;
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
    Autosave* m_autosave = nullptr;
    ControllerPrompt m_controllerPrompt;
    PluginsPrompt m_pluginsPrompt;
    SavePathPrompt m_savePathPrompt;
    UnsavedPrompt m_unsavedPrompt;
};

} // namespace bebal
