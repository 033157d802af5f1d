#include "core/formats/worldsearchpath.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QtGlobal>

namespace bebal {

namespace {

QString programFolder()
{
    if (QCoreApplication::instance())
        return QCoreApplication::applicationDirPath();
    const QString self = QFile::symLinkTarget(QStringLiteral("/proc/self/exe"));
    return self.isEmpty() ? QString() : QFileInfo(self).absolutePath();
}

QString joined(const QString& folder, const QString& name) { return QDir::cleanPath(folder + u'/' + name); }

} // namespace

QStringList worldPathFolders()
{
    QStringList folders;
    const QString value = qEnvironmentVariable("BEBAL_WORLD_PATH");
    for (const QString& f : value.split(u':', Qt::SkipEmptyParts))
        folders << QDir::cleanPath(QFileInfo(f).absoluteFilePath());
    return folders;
}

QStringList shippedWorldFolders()
{
    QStringList folders;
    const auto add = [&](const QString& folder) {
        const QString clean = QDir::cleanPath(folder);
        if (!clean.isEmpty() && QFileInfo(clean).isDir() && !folders.contains(clean))
            folders << clean;
    };
    if (const QString program = programFolder(); !program.isEmpty())
        add(program + QStringLiteral("/../share/bebal/worlds"));
#ifdef BEBAL_SOURCE_WORLDS
    add(QStringLiteral(BEBAL_SOURCE_WORLDS));
#endif
    return folders;
}

IncludeLookup findInclude(const QString& includer, const QString& topFile, const QString& name,
                          const std::function<bool(const QString&)>& exists)
{
    IncludeLookup lookup;
    if (QDir::isAbsolutePath(name)) {
        lookup.path = QDir::cleanPath(name);
        lookup.found = exists(lookup.path);
        return lookup;
    }
    lookup.path = joined(QFileInfo(includer).path(), name);
    if (exists(lookup.path)) {
        lookup.found = true;
        return lookup;
    }
    if (const QString fromTop = joined(QFileInfo(topFile).path(), name); fromTop != lookup.path && exists(fromTop)) {
        lookup.path = fromTop;
        lookup.found = true;
        return lookup;
    }
    QStringList folders = worldPathFolders();
    folders << shippedWorldFolders();
    for (const QString& folder : std::as_const(folders)) {
        lookup.searched << folder;
        if (const QString candidate = joined(folder, name); exists(candidate)) {
            lookup.path = candidate;
            lookup.found = true;
            lookup.fromSearchPath = true;
            return lookup;
        }
    }
    return lookup;
}

} // namespace bebal
