#pragma once

#include "core/experiment/setup.h"

#include <QObject>
#include <QString>
#include <memory>

namespace bebal {

class BehaviourTreeModel;
class LiveSession;
class Registry;
struct Project;

/// Brings behaviour edits to the running simulation (SPEC §11): after every validation of the
/// behaviour model (debounced by the model, so after every edit, undo and redo), compiles the
/// edited document with the model's variables against the project's world and hands the new
/// program to the LiveSession (queued; the trial swaps its controllers and keeps running).
/// While the document has errors the session keeps running the last good program, and this
/// is said once (message() and statusMessage()) until the document is valid again. Nothing is
/// sent when the document and the variable names equal what the session runs already (value
/// edits reach the session through LiveSession::setVariable). Lives on the GUI thread.
class LiveProgramUpdater : public QObject {
    Q_OBJECT
public:
    /// `model` and `session` are not owned and must outlive the updater; `session` lives on
    /// its own thread and is only reached through queued calls.
    LiveProgramUpdater(std::shared_ptr<const Registry> registry, BehaviourTreeModel* model, LiveSession* session,
                       QObject* parent = nullptr);

    /// True while the edited behaviours have errors and the session runs an older program.
    [[nodiscard]] bool isStale() const { return m_stale; }
    /// The program last sent to the session (nullptr before the first edit of a project).
    [[nodiscard]] std::shared_ptr<const TrialSetup> lastSent() const { return m_lastSent; }

public Q_SLOTS:
    /// The session now runs `project` (call it before the editors load the project's documents).
    void setProject(const bebal::Project& project);
    /// No project: nothing is compiled or sent.
    void clear();
    /// Compiles and sends now if the model's document changed since the last program (the model's
    /// diagnosticsChanged() calls it).
    void update();

Q_SIGNALS:
    /// A new program was handed to the session.
    void programSent(const QString& document);
    /// Something for the log console.
    void message(QtMsgType level, const QString& text);
    /// Feedback for the status bar.
    void statusMessage(const QString& text);

private:
    [[nodiscard]] static QString keyOf(const QString& xml, const QStringList& variableNames);
    void markStale(const Diagnostics& diagnostics);

    std::shared_ptr<const Registry> m_registry;
    BehaviourTreeModel* m_model;
    LiveSession* m_session;
    bool m_active = false;
    RunBinding m_binding;
    QString m_runningKey; ///< canonical XML + variable names of the program the session runs
    bool m_stale = false;
    std::shared_ptr<const TrialSetup> m_lastSent;
};

} // namespace bebal
