#include "app/studio/documentcontroller.h"

#include "core/control/registry.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QSaveFile>
#include <QSettings>
#include <QUndoStack>
#include <numbers>

namespace bebal {

namespace {

const QString kRecentKey = QStringLiteral("recentFiles");

QString fileName(const QString& path)
{
    return QFileInfo(path).fileName();
}

} // namespace

DocumentController::DocumentController(std::shared_ptr<const Registry> registry, QWidget* dialogParent, bool persistent, QObject* parent)
    : QObject(parent), m_registry(registry), m_loader(std::move(registry)), m_dialogParent(dialogParent), m_persistent(persistent),
      m_undo(new QUndoStack(this))
{
    connect(m_undo, &QUndoStack::cleanChanged, this, [this] { updateDirty(); });
}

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
    return m_project && (m_modified || !m_undo->isClean() || !m_poses.isEmpty() || documentChanged() || variablesChanged() || experimentChanged());
}

QStringList DocumentController::unsavedParts() const
{
    QStringList parts;
    if (!m_project)
        return parts;
    const ProjectFiles& f = m_project->files;
    if (documentChanged())
        parts << tr("behaviours (%1)").arg(fileName(f.behaviours));
    if (variablesChanged())
        parts << tr("variables (%1)").arg(f.variables.isEmpty() ? tr("new .var file") : fileName(f.variables));
    if (experimentChanged())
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
    return fileName(f.experiment.isEmpty() ? f.behaviours : f.experiment) + QStringLiteral("[*]");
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
    auto loaded = m_loader.open(path);
    if (!loaded) {
        Q_EMIT openFailed(path, loaded.error());
        return false;
    }
    // Loaded completely before anything is replaced: a failed open leaves the old project.
    if (!maybeSave())
        return false;
    setProject(std::move(*loaded), QDir::cleanPath(QFileInfo(path).absoluteFilePath()));
    return true;
}

void DocumentController::setProject(Project project, const QString& openedPath)
{
    m_project = std::move(project);
    m_openedPath = openedPath;
    m_savedDocument = m_project->run.document;
    m_savedVariables = m_project->run.variables;
    m_savedExperiment = m_project->experiment;
    m_poses.clear();
    m_modified = false;
    m_undo->clear();
    m_undo->setClean();
    addRecent(openedPath);
    Q_EMIT projectOpened(*m_project);
    updateDirty();
}

bool DocumentController::reload()
{
    if (!m_project)
        return false;
    if (!maybeSave())
        return false;
    auto loaded = m_loader.load(m_project->files);
    if (!loaded) {
        Q_EMIT openFailed(m_openedPath, loaded.error());
        return false;
    }
    // Discarded or saved above: reload without asking again.
    setProject(std::move(*loaded), m_openedPath);
    return true;
}

bool DocumentController::close()
{
    if (!m_project)
        return true;
    if (!maybeSave())
        return false;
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
        QSaveFile out(path);
        if (!out.open(QIODevice::WriteOnly) || out.write(patched->text.toUtf8()) < 0 || !out.commit())
            return tr("cannot write '%1': %2").arg(path, out.errorString());
        *written << path;
    }
    m_poses.clear();
    return std::nullopt;
}

bool DocumentController::save()
{
    if (!m_project)
        return true;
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
    updateDirty();
    Q_EMIT saved(written);
    return true;
}

bool DocumentController::saveAs(const QString& path)
{
    if (!m_project || path.isEmpty())
        return false;
    const QFileInfo target(path);
    const QDir dir = target.absoluteDir();
    const QString base = target.completeBaseName();
    const QString xml = dir.filePath(base + QStringLiteral(".xml"));
    const QString var = dir.filePath(base + QStringLiteral(".var"));
    const QString exp = dir.filePath(base + QStringLiteral(".exp"));
    const ProjectFiles& f = m_project->files;
    QStringList errors, written;
    if (auto e = m_project->run.document.save(xml))
        errors << *e;
    else
        written << xml;
    if (auto e = m_project->run.variables.save(var))
        errors << *e;
    else
        written << var;
    // The copy is an experiment that names the same world (worlds are not copied: their
    // includes and bitmaps are relative to where they are).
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
    if (!f.playerConfig.isEmpty() && (copy.world.isEmpty() || !m_project->experiment)) {
        copy.playerConfig = dir.relativeFilePath(f.playerConfig);
        copy.world.clear();
    } else {
        copy.world = dir.relativeFilePath(f.world);
    }
    if (auto e = copy.save(exp))
        errors << *e;
    else
        written << exp;
    if (auto e = writeWorldPoses(&written))
        errors << *e;
    if (!errors.isEmpty()) {
        Q_EMIT saveFailed(errors.join(u'\n'));
        return false;
    }
    // Everything is on disk: open the copy without asking about the old project.
    m_modified = false;
    m_savedDocument = m_project->run.document;
    m_savedVariables = m_project->run.variables;
    m_savedExperiment = m_project->experiment;
    m_undo->setClean();
    Q_EMIT saved(written);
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

} // namespace bebal
