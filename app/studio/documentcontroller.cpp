#include "app/studio/documentcontroller.h"

#include "app/studio/projectcopy.h"

#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/formats/textio.h"
#include "core/plugin/pluginloader.h"
#include "widgets/controllertexts.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QSettings>
#include <QUndoStack>
#include <numbers>

namespace bebal {

namespace {

const QString kRecentKey = QStringLiteral("recentFiles");
const QString kLastExperimentKey = QStringLiteral("lastExperiment"); // folder → the .exp last opened in it

QString fileName(const QString& path)
{
    return QFileInfo(path).fileName();
}

Diagnostic note(const QString& file, const QString& message)
{
    return Diagnostic{file, 0, 0, message, Diagnostic::Severity::Note};
}

} // namespace

DocumentController::DocumentController(std::shared_ptr<const Registry> registry, QWidget* dialogParent, bool persistent, QObject* parent)
    : QObject(parent), m_registry(registry), m_loader(std::move(registry)), m_dialogParent(dialogParent), m_persistent(persistent),
      m_undo(new QUndoStack(this)), m_autosave(new Autosave(dialogParent, this))
{
    connect(m_undo, &QUndoStack::cleanChanged, this, [this] { updateDirty(); });
    connect(m_autosave, &Autosave::due, this, &DocumentController::autosaveNow);
    connect(m_autosave, &Autosave::notice, this, &DocumentController::notice);
    if (m_persistent) {
        m_autosave->setPrompt([this](const RecoverySet& set) { return m_autosave->askUser(set); });
        setRecoveryRoot(RecoveryStore::defaultRoot());
    }
}

// Not a clean end: a set written by autosave stays for the next start (this is what a crash
// leaves behind too).
DocumentController::~DocumentController() = default;

BehaviourDocument* DocumentController::behaviours()
{
    return m_project ? &m_project->run.document : nullptr;
}

VarFile* DocumentController::variables()
{
    return m_project ? &m_project->run.variables : nullptr;
}

ExperimentFile* DocumentController::experiment()
{
    return m_project && m_project->experiment ? &*m_project->experiment : nullptr;
}

bool DocumentController::documentChanged() const
{
    return m_project && !(m_project->run.document == m_savedDocument);
}

bool DocumentController::variablesChanged() const
{
    return m_project && !(m_project->run.variables == m_savedVariables);
}

bool DocumentController::experimentChanged() const
{
    return m_project && m_project->experiment && (!m_savedExperiment || !(*m_project->experiment == *m_savedExperiment));
}

bool DocumentController::isDirty() const
{
    return m_project && (isNew() || m_modified || !m_undo->isClean() || !m_poses.isEmpty() || documentChanged() || variablesChanged() || experimentChanged());
}

QStringList DocumentController::unsavedParts() const
{
    QStringList parts;
    if (!m_project)
        return parts;
    const ProjectFiles& f = m_project->files;
    if (isNew())
        parts << tr("a new controller for %1").arg(newControllerSource());
    else if (documentChanged())
        parts << tr("behaviours (%1)").arg(fileName(f.behaviours));
    if (variablesChanged() && !isNew())
        parts << tr("variables (%1)").arg(f.variables.isEmpty() ? tr("new .var file") : fileName(f.variables));
    if (experimentChanged() && !isNew())
        parts << tr("experiment (%1)").arg(fileName(f.experiment));
    if (!m_poses.isEmpty()) {
        QStringList names;
        for (const ModelPose& p : m_poses)
            if (!names.contains(p.name))
                names << p.name;
        parts << tr("poses of %1 in %2").arg(names.join(QStringLiteral(", ")), fileName(f.world));
    }
    if (parts.isEmpty() && isDirty())
        parts << tr("edits");
    return parts;
}

QString DocumentController::title() const
{
    if (!m_project)
        return QString();
    const ProjectFiles& f = m_project->files;
    if (isNew())
        return tr("%1 (new controller)").arg(newControllerSource()) + QStringLiteral("[*]");
    return fileName(f.experiment.isEmpty() ? f.behaviours : f.experiment) + QStringLiteral("[*]");
}

QString DocumentController::newControllerSource() const
{
    // What the user opened, if it was the world or the config; else the config, else the world.
    const ProjectFiles& f = m_project->files;
    const QString opened = QDir::cleanPath(m_openedPath);
    if (opened == f.world || opened == f.playerConfig)
        return fileName(opened);
    return fileName(f.playerConfig.isEmpty() ? f.world : f.playerConfig);
}

void DocumentController::updateDirty()
{
    const bool dirty = isDirty();
    if (dirty != m_lastDirty) {
        m_lastDirty = dirty;
        Q_EMIT dirtyChanged(dirty);
    }
}

void DocumentController::markModified()
{
    m_modified = true;
    updateDirty();
}

void DocumentController::recordMovedBody(BodyKind, int, const QString& name, double x, double y, double heading)
{
    if (!m_project || name.isEmpty())
        return;
    ModelPose pose{name, x, y, heading * 180.0 / std::numbers::pi};
    auto it = std::find_if(m_poses.begin(), m_poses.end(), [&](const ModelPose& p) { return p.name == name; });
    if (it != m_poses.end())
        *it = pose;
    else
        m_poses << pose;
    updateDirty();
}

bool DocumentController::maybeSave()
{
    if (!isDirty())
        return true;
    if (m_unsavedPrompt) {
        switch (m_unsavedPrompt(unsavedParts())) {
        case Unsaved::Save:
            return save();
        case Unsaved::Discard:
            return true;
        case Unsaved::Cancel:
            return false;
        }
    }
    QMessageBox box(QMessageBox::Warning, tr("Unsaved changes"), tr("Save the changes to this project?"),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, m_dialogParent);
    box.setInformativeText(tr("Not saved yet: %1.").arg(unsavedParts().join(QStringLiteral("; "))));
    box.setDefaultButton(QMessageBox::Save);
    switch (box.exec()) {
    case QMessageBox::Save:
        return save();
    case QMessageBox::Discard:
        return true;
    default:
        return false;
    }
}

bool DocumentController::open(const QString& path)
{
    return openPath(path, std::nullopt);
}

bool DocumentController::openPath(const QString& path, std::optional<Recovery> preset)
{
    const QString opened = QDir::cleanPath(QFileInfo(path).absoluteFilePath());
    // A folder of several experiments opens the one last used in it.
    const QString last = QFileInfo(path).isDir() ? lastExperimentIn(opened) : QString();
    auto files = m_loader.locate(last.isEmpty() ? path : last);
    if (!files) {
        Q_EMIT openFailed(path, files.error());
        return false;
    }
    if (files->isNew())
        return openNew(*files, opened, std::nullopt);
    if (m_pluginsPrompt && !files->experiment.isEmpty())
        if (const QStringList missing = missingPlugins(files->experiment); !missing.isEmpty()) {
            m_pluginsPrompt(last.isEmpty() ? path : last, missing);
            return false;
        }
    auto loaded = m_loader.load(*files);
    if (!loaded) {
        Q_EMIT openFailed(path, loaded.error());
        return false;
    }
    // Loaded completely before anything is replaced: a failed open leaves the old project.
    if (!maybeSave())
        return false;
    discardRecovery();
    if (QFileInfo(path).isDir()) {
        const QStringList experiments = QDir(opened).entryList({QStringLiteral("*.exp")}, QDir::Files, QDir::Name);
        if (experiments.size() > 1)
            loaded->notices << note(opened,
                                        tr("this folder holds %n experiment(s) (%1): %2 is open; double-click another in the Project dock to switch",
                                           nullptr, int(experiments.size()))
                                            .arg(experiments.join(QStringLiteral(", ")), fileName(files->experiment)));
    }
    setProject(std::move(*loaded), opened, preset);
    return true;
}

QStringList DocumentController::missingPlugins(const QString& experiment) const
{
    QStringList missing;
    for (const PluginRequest& r : PluginLoader::requestsFromFile(experiment))
        if (m_registry->loadedPlugin(r.path).isEmpty())
            missing << r.path;
    return missing;
}

bool DocumentController::openNew(const ProjectFiles& files, const QString& openedPath, std::optional<ControllerChoice> choice)
{
    auto draft = m_loader.loadNew(files, choice.value_or(ControllerChoice{}));
    if (!draft) {
        Q_EMIT openFailed(openedPath, draft.error());
        return false;
    }
    if (!choice && m_controllerPrompt) {
        const std::optional<ControllerChoice> picked = m_controllerPrompt(*draft);
        if (!picked)
            return false;
        if (*picked != *draft->starter) {
            draft = m_loader.loadNew(files, *picked);
            if (!draft) {
                Q_EMIT openFailed(openedPath, draft.error());
                return false;
            }
        }
    }
    if (!maybeSave())
        return false;
    discardRecovery();
    const ControllerChoice& made = *draft->starter;
    draft->notices << note(openedPath, tr("a new controller from the template '%1' for %2: save it to write its .xml, .var and .exp")
                                           .arg(ControllerTexts::title(made.templateId),
                                                made.robots.isEmpty() ? tr("every robot") : made.robots.join(QStringLiteral(", "))));
    setProject(std::move(*draft), openedPath);
    return true;
}

bool DocumentController::newController(const QString& worldOrConfig, std::optional<ControllerChoice> choice)
{
    ProjectFiles files;
    QString opened;
    if (!worldOrConfig.isEmpty()) {
        opened = QDir::cleanPath(QFileInfo(worldOrConfig).absoluteFilePath());
        if (QFileInfo(opened).suffix().compare(QStringLiteral("cfg"), Qt::CaseInsensitive) == 0)
            files.playerConfig = opened;
        else
            files.world = opened;
        files.folder = QFileInfo(opened).absolutePath();
    } else if (m_project) {
        files.world = m_project->files.world;
        files.playerConfig = m_project->files.playerConfig;
        files.folder = m_project->files.folder;
        opened = files.playerConfig.isEmpty() ? files.world : files.playerConfig;
    } else {
        return false;
    }
    return openNew(files, opened, std::move(choice));
}

QString DocumentController::lastExperimentIn(const QString& folder) const
{
    if (!m_persistent)
        return QString();
    const QString exp = QSettings().value(kLastExperimentKey).toMap().value(folder).toString();
    return !exp.isEmpty() && QFileInfo(exp).isFile() && QFileInfo(exp).absolutePath() == folder ? exp : QString();
}

void DocumentController::rememberExperiment()
{
    if (!m_persistent || !m_project || m_project->files.experiment.isEmpty())
        return;
    QSettings settings;
    QVariantMap map = settings.value(kLastExperimentKey).toMap();
    map.insert(QFileInfo(m_project->files.experiment).absolutePath(), m_project->files.experiment);
    settings.setValue(kLastExperimentKey, map);
}

void DocumentController::setProject(Project project, const QString& openedPath, std::optional<Recovery> preset)
{
    m_project = std::move(project);
    m_openedPath = openedPath;
    // A new controller has nothing on disk: everything in it is unsaved.
    m_savedDocument = isNew() ? BehaviourDocument() : m_project->run.document;
    m_savedVariables = isNew() ? VarFile() : m_project->run.variables;
    m_savedExperiment = isNew() ? std::nullopt : m_project->experiment;
    m_poses.clear();
    m_modified = false;
    m_undo->clear();
    m_undo->setClean();
    m_autosave->startProject();
    // Before anyone sees the project: a restored set replaces documents, poses and the program.
    if (!isNew())
        if (const std::optional<RecoverySet> set = m_autosave->check(m_project->files, preset))
            restoreRecovery(*set);
    addRecent(openedPath);
    rememberExperiment();
    Q_EMIT projectOpened(*m_project);
    updateDirty();
}

bool DocumentController::reload()
{
    if (!m_project)
        return false;
    if (!maybeSave())
        return false;
    auto loaded = isNew() ? m_loader.loadNew(m_project->files, m_project->starter.value_or(ControllerChoice{})) : m_loader.load(m_project->files);
    if (!loaded) {
        Q_EMIT openFailed(m_openedPath, loaded.error());
        return false;
    }
    // Discarded or saved above: reload without asking again.
    discardRecovery();
    setProject(std::move(*loaded), m_openedPath);
    return true;
}

bool DocumentController::close()
{
    if (!m_project)
        return true;
    if (!maybeSave())
        return false;
    discardRecovery();
    m_project.reset();
    m_openedPath.clear();
    m_poses.clear();
    m_modified = false;
    m_undo->clear();
    Q_EMIT projectClosed();
    updateDirty();
    return true;
}

std::optional<QString> DocumentController::writeWorldPoses(QStringList* written)
{
    if (m_poses.isEmpty())
        return std::nullopt;
    const QString path = m_project->files.world;
    QFile in(path);
    if (!in.open(QIODevice::ReadOnly))
        return tr("cannot read '%1': %2").arg(path, in.errorString());
    const QString text = QString::fromUtf8(in.readAll());
    in.close();
    auto patched = WorldPosePatcher::patch(text, path, m_poses);
    if (!patched) {
        QStringList lines;
        for (const Diagnostic& d : patched.error())
            lines << d.toString();
        return tr("the poses were not saved: %1").arg(lines.join(QStringLiteral("; ")));
    }
    for (const Diagnostic& d : patched->warnings)
        Q_EMIT notice(QtWarningMsg, d.toString());
    if (patched->text != text) {
        if (auto saved = saveText(path, patched->text); !saved)
            return saved.error();
        *written << path;
    }
    m_poses.clear();
    return std::nullopt;
}

bool DocumentController::save()
{
    if (!m_project)
        return true;
    if (isNew()) {
        if (!m_savePathPrompt) {
            Q_EMIT saveFailed(tr("the new controller has no files yet: use Save As… to choose where they go"));
            return false;
        }
        const QString path = m_savePathPrompt(m_project->suggestedExperiment);
        return !path.isEmpty() && saveAs(path);
    }
    ProjectFiles& f = m_project->files;
    QStringList written, errors;
    if (documentChanged()) {
        if (auto e = m_project->run.document.save(f.behaviours))
            errors << *e;
        else {
            written << f.behaviours;
            m_savedDocument = m_project->run.document;
        }
    }
    if (variablesChanged()) {
        if (f.variables.isEmpty())
            f.variables = QFileInfo(f.behaviours).absoluteDir().filePath(QFileInfo(f.behaviours).completeBaseName() + QStringLiteral(".var"));
        if (auto e = m_project->run.variables.save(f.variables))
            errors << *e;
        else {
            written << f.variables;
            m_savedVariables = m_project->run.variables;
        }
    }
    if (experimentChanged()) {
        if (auto e = m_project->experiment->save(f.experiment))
            errors << *e;
        else {
            written << f.experiment;
            m_savedExperiment = m_project->experiment;
        }
    }
    if (auto e = writeWorldPoses(&written))
        errors << *e;
    if (!errors.isEmpty()) {
        Q_EMIT saveFailed(errors.join(u'\n'));
        updateDirty();
        return false;
    }
    m_modified = false;
    m_undo->setClean();
    // Everything is on disk: the autosaved copy is no longer needed (one the user chose to keep
    // from an earlier session stays until restored or discarded).
    m_autosave->discard(f);
    updateDirty();
    Q_EMIT saved(written);
    return true;
}

bool DocumentController::saveAs(const QString& path)
{
    if (!m_project || path.isEmpty())
        return false;
    const bool wasNew = isNew();
    const QFileInfo target(path);
    const QDir dir = target.absoluteDir();
    const QString base = target.completeBaseName();
    const QString xml = dir.filePath(base + QStringLiteral(".xml"));
    const QString var = dir.filePath(base + QStringLiteral(".var"));
    const QString exp = dir.filePath(base + QStringLiteral(".exp"));
    const ProjectFiles& f = m_project->files;
    // Everything is prepared in memory, then written as one batch: a failure leaves no half project.
    FileBatch batch;
    const auto failed = [this](const QString& why) {
        Q_EMIT saveFailed(why);
        return false;
    };
    auto xmlBytes = m_project->run.document.bytesFor(xml);
    if (!xmlBytes)
        return failed(xmlBytes.error());
    batch.add(xml, *xmlBytes);
    batch.add(var, m_project->run.variables.toText().toUtf8());

    ExperimentFile copy;
    if (m_project->experiment) {
        copy = *m_project->experiment;
    } else {
        auto blank = ExperimentFile::parse(QString(), exp);
        if (blank)
            copy = *blank;
    }
    copy.behavioursFile = base + QStringLiteral(".xml");
    copy.varFile = base + QStringLiteral(".var");
    if (wasNew)
        copy.logFolder = QStringLiteral("log/") + base;
    const bool usesConfig = !f.playerConfig.isEmpty() && (copy.world.isEmpty() || !m_project->experiment);

    // An existing project saved into another folder takes a copy of its world along (the
    // includes and bitmaps beside it copied, shared ones re-linked); a new controller, or a
    // copy in the world's own folder, names the world where it is.
    const bool copyWorld = !wasNew && !f.world.isEmpty() && QFileInfo(f.world).absoluteDir() != dir;
    // The world with the poses moved in the view.
    QString worldText;
    if (!m_poses.isEmpty() || copyWorld) {
        QFile in(f.world);
        if (!in.open(QIODevice::ReadOnly))
            return failed(tr("cannot read '%1': %2").arg(f.world, in.errorString()));
        worldText = QString::fromUtf8(in.readAll());
    }
    const QString originalWorldText = worldText;
    if (!m_poses.isEmpty()) {
        auto patched = WorldPosePatcher::patch(worldText, f.world, m_poses);
        if (!patched) {
            QStringList lines;
            for (const Diagnostic& d : patched.error())
                lines << d.toString();
            return failed(tr("the poses were not saved: %1").arg(lines.join(QStringLiteral("; "))));
        }
        for (const Diagnostic& d : patched->warnings)
            Q_EMIT notice(QtWarningMsg, d.toString());
        worldText = patched->text;
    }
    if (copyWorld) {
        auto planned = planWorldCopy(f.world, worldText, usesConfig ? f.playerConfig : QString(), dir.absolutePath(), base);
        if (!planned)
            return failed(planned.error());
        for (auto& [file, bytes] : planned->files) {
            if (batch.contains(file))
                return failed(tr("cannot copy the world: '%1' would overwrite a file of the saved project").arg(file));
            batch.add(file, bytes);
        }
        if (usesConfig) {
            copy.playerConfig = dir.relativeFilePath(planned->playerConfig);
            copy.world.clear();
        } else {
            copy.world = dir.relativeFilePath(planned->world);
        }
    } else {
        if (usesConfig) {
            copy.playerConfig = dir.relativeFilePath(f.playerConfig);
            copy.world.clear();
        } else {
            copy.world = dir.relativeFilePath(f.world);
        }
        if (worldText != originalWorldText)
            batch.add(f.world, worldText.toUtf8());
    }
    batch.add(exp, copy.toText().toUtf8());
    auto committed = batch.commit();
    if (!committed)
        return failed(committed.error());
    const QStringList written = *committed;
    m_poses.clear();
    // Everything is on disk: open the copy without asking about the old project (which, if it
    // was new, now has files).
    if (wasNew) {
        m_project->files.behaviours = QDir::cleanPath(xml);
        m_project->files.variables = QDir::cleanPath(var);
        m_project->files.experiment = QDir::cleanPath(exp);
    }
    m_modified = false;
    m_savedDocument = m_project->run.document;
    m_savedVariables = m_project->run.variables;
    m_savedExperiment = m_project->experiment;
    m_undo->setClean();
    Q_EMIT saved(written);
    if (!wasNew)
        m_autosave->discard(f);
    return open(exp);
}

QStringList DocumentController::recentFiles() const
{
    if (!m_persistent)
        return {};
    return QSettings().value(kRecentKey).toStringList();
}

void DocumentController::addRecent(const QString& path)
{
    if (!m_persistent)
        return;
    QStringList list = recentFiles();
    list.removeAll(path);
    list.prepend(path);
    while (list.size() > kMaxRecentFiles)
        list.removeLast();
    QSettings().setValue(kRecentKey, list);
    Q_EMIT recentFilesChanged();
}

void DocumentController::clearRecentFiles()
{
    if (m_persistent)
        QSettings().remove(kRecentKey);
    Q_EMIT recentFilesChanged();
}

// ----- autosave and recovery ------------------------------------------------------------------

QString DocumentController::projectKey(const ProjectFiles& files)
{
    return Autosave::projectKey(files);
}

void DocumentController::setRecoveryRoot(const QString& root)
{
    m_autosave->setRoot(root);
}

QString DocumentController::recoveryFolder() const
{
    return m_project ? m_autosave->folderFor(projectKey(m_project->files)) : QString();
}

bool DocumentController::autosaveNow()
{
    // A new controller has no files to be the key of a recovery set: it is saved when asked.
    if (!m_project || isNew())
        return false;
    RecoverySet set;
    set.project = projectKey(m_project->files);
    set.openedPath = m_openedPath;
    if (documentChanged())
        set.behaviours = m_project->run.document.toXml();
    if (variablesChanged())
        set.variables = m_project->run.variables.toText();
    if (experimentChanged())
        set.experiment = m_project->experiment->toText();
    set.poses = m_poses;
    return m_autosave->write(std::move(set));
}

void DocumentController::discardRecovery()
{
    if (m_project && !isNew())
        m_autosave->discard(m_project->files);
}

void DocumentController::restoreRecovery(const RecoverySet& set)
{
    Project& p = *m_project;
    const ProjectFiles& f = p.files;
    QStringList restored;
    const auto report = [this](const QString& what, const Diagnostics& errors) {
        QStringList lines;
        for (const Diagnostic& d : errors)
            lines << d.toString();
        Q_EMIT notice(QtWarningMsg, tr("the autosaved %1 could not be read, the saved file is used: %2").arg(what, lines.join(QStringLiteral("; "))));
    };
    if (set.behaviours) {
        if (auto doc = BehaviourDocument::parse(*set.behaviours, f.behaviours)) {
            p.run.document = *doc;
            restored << tr("behaviours");
        } else {
            report(tr("behaviours"), doc.error());
        }
    }
    if (set.variables) {
        if (auto vars = VarFile::parse(*set.variables, f.variables)) {
            p.run.variables = *vars;
            restored << tr("variables");
        } else {
            report(tr("variables"), vars.error());
        }
    }
    if (set.experiment && p.experiment) {
        if (auto exp = ExperimentFile::parse(*set.experiment, f.experiment)) {
            p.experiment = *exp;
            restored << tr("experiment settings");
        } else {
            report(tr("experiment settings"), exp.error());
        }
    }

    // The simulation starts from what was restored: the moved bodies' poses and the program.
    auto scene = std::make_shared<Scene>(*p.run.setup->scene);
    for (const ModelPose& pose : set.poses) {
        const double heading = pose.heading * std::numbers::pi / 180.0;
        bool found = false;
        for (RobotSpecScene& r : scene->robots)
            if (r.name == pose.name) {
                r.position = Vec2{pose.x, pose.y};
                r.heading = heading;
                found = true;
            }
        for (ObjectSpec& o : scene->objects)
            if (o.name == pose.name) {
                o.position = Vec2{pose.x, pose.y};
                o.heading = heading;
                found = true;
            }
        if (found)
            m_poses << pose;
    }
    if (!m_poses.isEmpty())
        restored << tr("poses of %n body(s)", nullptr, int(m_poses.size()));
    RunBinding binding = p.run.binding;
    binding.scene = scene;
    auto setup = compileSetup(p.run.document, &p.run.variables, binding, m_registry);
    if (setup) {
        (*setup)->interval = p.run.setup->interval;
        (*setup)->maxSimTime = p.run.setup->maxSimTime;
        p.run.setup = std::move(*setup);
    } else {
        auto kept = std::make_shared<TrialSetup>(*p.run.setup);
        kept->scene = scene;
        p.run.setup = std::move(kept);
        Q_EMIT notice(QtWarningMsg, tr("the restored behaviours have errors: the simulation runs the saved ones until they are fixed"));
    }
    p.run.binding = binding;
    m_autosave->adopt();
    Q_EMIT notice(QtInfoMsg, tr("restored the autosaved %1 of %2 (unsaved: save to keep them)")
                                 .arg(restored.isEmpty() ? tr("changes") : restored.join(QStringLiteral(", ")), fileName(set.project)));
}

bool DocumentController::offerStartupRecovery()
{
    if (m_project)
        return false;
    const auto set = m_autosave->startupSet([this](const QString& openedPath) -> std::optional<ProjectFiles> {
        auto files = m_loader.locate(openedPath);
        return files ? std::optional<ProjectFiles>(*files) : std::nullopt;
    });
    return set && openPath(set->openedPath, Recovery::Restore);
}

} // namespace bebal
