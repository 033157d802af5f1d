#include "app/studio/autosave.h"

#include <QDir>
#include <QFileInfo>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QTimer>

namespace bebal {

namespace {

QString fileName(const QString& path)
{
    return QFileInfo(path).fileName();
}

// What a set holds, as one string: two sets with the same content are the same autosave.
QString contentOf(const RecoverySet& set)
{
    QString content = set.behaviours.value_or(QString()) + u'\x1e' + set.variables.value_or(QString()) + u'\x1e'
                      + set.experiment.value_or(QString());
    for (const ModelPose& p : set.poses)
        content += QStringLiteral("\x1e%1 %2 %3 %4").arg(p.name).arg(p.x, 0, 'g', 17).arg(p.y, 0, 'g', 17).arg(p.heading, 0, 'g', 17);
    return content;
}

} // namespace

Autosave::Autosave(QWidget* dialogParent, QObject* parent)
    : QObject(parent), m_dialogParent(dialogParent), m_prompt([](const RecoverySet&) { return Recovery::Keep; }), m_timer(new QTimer(this))
{
    connect(m_timer, &QTimer::timeout, this, &Autosave::due);
}

void Autosave::setRoot(const QString& root)
{
    if (root.isEmpty())
        m_store.reset();
    else
        m_store.emplace(root);
    setInterval(m_seconds);
}

void Autosave::setInterval(int seconds)
{
    m_seconds = std::max(0, seconds);
    if (m_store && m_seconds > 0)
        m_timer->start(m_seconds * 1000);
    else
        m_timer->stop();
}

void Autosave::startProject()
{
    m_kept = false;
    m_owned = false;
    m_content.clear();
}

bool Autosave::write(RecoverySet set)
{
    if (!m_store || m_kept)
        return false;
    if (!set.behaviours && !set.variables && !set.experiment && set.poses.isEmpty()) {
        // Back to what is on disk (e.g. every edit undone): nothing to recover any more.
        if (m_owned)
            m_store->remove(set.project);
        m_owned = false;
        m_content.clear();
        return false;
    }
    QString content = contentOf(set);
    if (m_owned && content == m_content)
        return false;
    set.written = QDateTime::currentDateTimeUtc();
    if (auto error = m_store->write(set)) {
        Q_EMIT notice(QtWarningMsg, tr("autosave failed: %1").arg(*error));
        return false;
    }
    m_owned = true;
    m_content = std::move(content);
    return true;
}

QString Autosave::projectKey(const ProjectFiles& files)
{
    return QDir::cleanPath(files.experiment.isEmpty() ? files.behaviours : files.experiment);
}

void Autosave::discard(const ProjectFiles& files)
{
    if (m_store && !m_kept)
        m_store->remove(projectKey(files));
    m_owned = false;
    m_content.clear();
}

bool Autosave::isStale(const RecoverySet& set, const ProjectFiles& files)
{
    for (const QString& path : {files.behaviours, files.variables, files.experiment, files.world, files.playerConfig}) {
        if (path.isEmpty())
            continue;
        const QFileInfo info(path);
        if (info.exists() && info.lastModified().toUTC() > set.written)
            return true;
    }
    return false;
}

Autosave::Recovery Autosave::askUser(const RecoverySet& set) const
{
    QMessageBox box(QMessageBox::Question, tr("Recover Unsaved Changes"),
                    tr("Bebal Studio did not close cleanly. Restore the unsaved changes to %1?").arg(fileName(set.project)),
                    QMessageBox::NoButton, m_dialogParent);
    QStringList parts;
    if (set.behaviours)
        parts << tr("behaviours");
    if (set.variables)
        parts << tr("variables");
    if (set.experiment)
        parts << tr("experiment settings");
    if (!set.poses.isEmpty())
        parts << tr("poses of %n body(s)", nullptr, int(set.poses.size()));
    box.setInformativeText(tr("Autosaved %1: %2.").arg(QLocale().toString(set.written.toLocalTime(), QLocale::ShortFormat),
                                                      parts.join(QStringLiteral(", "))));
    QPushButton* restore = box.addButton(tr("Restore"), QMessageBox::AcceptRole);
    QPushButton* discard = box.addButton(tr("Discard"), QMessageBox::DestructiveRole);
    QPushButton* later = box.addButton(tr("Not Now"), QMessageBox::RejectRole);
    box.setDefaultButton(restore);
    box.setEscapeButton(later);
    box.exec();
    if (box.clickedButton() == restore)
        return Recovery::Restore;
    if (box.clickedButton() == discard)
        return Recovery::Discard;
    return Recovery::Keep;
}

std::optional<RecoverySet> Autosave::check(const ProjectFiles& files, std::optional<Recovery> preset)
{
    if (!m_store)
        return std::nullopt;
    const QString key = projectKey(files);
    std::optional<RecoverySet> set = m_store->read(key);
    if (!set)
        return std::nullopt;
    if (isStale(*set, files)) {
        m_store->remove(key);
        Q_EMIT notice(QtInfoMsg, tr("discarded the autosaved changes of %1: its files were saved after them").arg(fileName(key)));
        return std::nullopt;
    }
    switch (preset ? *preset : m_prompt(*set)) {
    case Recovery::Restore:
        return set;
    case Recovery::Discard:
        m_store->remove(key);
        Q_EMIT notice(QtInfoMsg, tr("discarded the autosaved changes of %1").arg(fileName(key)));
        break;
    case Recovery::Keep:
        m_kept = true;
        Q_EMIT notice(QtInfoMsg, tr("kept the autosaved changes of %1 in %2; autosave is off for it until they are restored "
                                    "(open the project again) or discarded").arg(fileName(key), set->folder));
        break;
    }
    return std::nullopt;
}

std::optional<RecoverySet> Autosave::startupSet(const std::function<std::optional<ProjectFiles>(const QString& openedPath)>& locate)
{
    if (!m_store)
        return std::nullopt;
    for (const RecoverySet& set : m_store->all()) {
        if (!QFileInfo::exists(set.openedPath))
            continue;
        const std::optional<ProjectFiles> files = locate(set.openedPath);
        if (!files || projectKey(*files) != QDir::cleanPath(set.project))
            continue;
        if (isStale(set, *files)) {
            m_store->remove(set.project);
            continue;
        }
        switch (m_prompt(set)) {
        case Recovery::Restore:
            return set;
        case Recovery::Discard:
            m_store->remove(set.project);
            break;
        case Recovery::Keep:
            break;
        }
        return std::nullopt;
    }
    return std::nullopt;
}

} // namespace bebal
