#include "widgets/projectfilesmodel.h"

#include <QDir>
#include <QFileInfo>
#include <QFileSystemWatcher>
#include <QFont>

namespace bebal {

namespace {

// Internal ids: 0 for a group, 1 + the group's row for a file in it.
constexpr quintptr kGroupId = 0;

QString cleanPath(const QString& path)
{
    return QDir::cleanPath(QFileInfo(path).absoluteFilePath());
}

} // namespace

ProjectFilesModel::ProjectFilesModel(QObject* parent) : QAbstractItemModel(parent), m_watcher(new QFileSystemWatcher(this))
{
    connect(m_watcher, &QFileSystemWatcher::directoryChanged, this, &ProjectFilesModel::refresh);
}

QStringList ProjectFilesModel::kinds()
{
    return {QStringLiteral("exp"), QStringLiteral("xml"), QStringLiteral("var"), QStringLiteral("world"), QStringLiteral("cfg")};
}

void ProjectFilesModel::setFolder(const QString& folder)
{
    const QString clean = folder.isEmpty() ? QString() : cleanPath(folder);
    if (!m_watcher->directories().isEmpty())
        m_watcher->removePaths(m_watcher->directories());
    beginResetModel();
    m_folder = clean;
    m_groups = scan();
    endResetModel();
    if (!m_folder.isEmpty())
        m_watcher->addPath(m_folder);
}

void ProjectFilesModel::setCurrentFiles(const QStringList& paths)
{
    m_current.clear();
    for (const QString& p : paths)
        if (!p.isEmpty())
            m_current << cleanPath(p);
    for (int g = 0; g < m_groups.size(); ++g)
        if (!m_groups[g].paths.isEmpty())
            Q_EMIT dataChanged(index(0, 0, index(g, 0)), index(int(m_groups[g].paths.size()) - 1, 0, index(g, 0)),
                               {Qt::FontRole, CurrentRole});
}

void ProjectFilesModel::refresh()
{
    QList<Group> groups = scan();
    if (groups == m_groups)
        return;
    beginResetModel();
    m_groups = std::move(groups);
    endResetModel();
}

QList<ProjectFilesModel::Group> ProjectFilesModel::scan() const
{
    QList<Group> groups;
    if (m_folder.isEmpty())
        return groups;
    const QDir dir(m_folder);
    for (const QString& kind : kinds()) {
        Group g{kind, {}};
        for (const QString& name : dir.entryList({QStringLiteral("*.") + kind}, QDir::Files, QDir::Name | QDir::IgnoreCase))
            g.paths << cleanPath(dir.filePath(name));
        if (!g.paths.isEmpty())
            groups << g;
    }
    return groups;
}

QStringList ProjectFilesModel::files(const QString& kind) const
{
    for (const Group& g : m_groups)
        if (g.kind == kind)
            return g.paths;
    return {};
}

QModelIndex ProjectFilesModel::indexOf(const QString& path) const
{
    const QString clean = cleanPath(path);
    for (int g = 0; g < m_groups.size(); ++g) {
        const qsizetype row = m_groups[g].paths.indexOf(clean);
        if (row >= 0)
            return createIndex(int(row), 0, quintptr(g) + 1);
    }
    return {};
}

QModelIndex ProjectFilesModel::index(int row, int column, const QModelIndex& parent) const
{
    if (column != 0 || row < 0)
        return {};
    if (!parent.isValid())
        return row < m_groups.size() ? createIndex(row, 0, kGroupId) : QModelIndex();
    if (parent.internalId() != kGroupId || parent.row() >= m_groups.size())
        return {};
    return row < m_groups[parent.row()].paths.size() ? createIndex(row, 0, quintptr(parent.row()) + 1) : QModelIndex();
}

QModelIndex ProjectFilesModel::parent(const QModelIndex& child) const
{
    if (!child.isValid() || child.internalId() == kGroupId)
        return {};
    return createIndex(int(child.internalId() - 1), 0, kGroupId);
}

int ProjectFilesModel::rowCount(const QModelIndex& parent) const
{
    if (!parent.isValid())
        return int(m_groups.size());
    if (parent.column() != 0 || parent.internalId() != kGroupId || parent.row() >= m_groups.size())
        return 0;
    return int(m_groups[parent.row()].paths.size());
}

int ProjectFilesModel::columnCount(const QModelIndex&) const
{
    return 1;
}

QString ProjectFilesModel::groupTitle(const QString& kind, int count) const
{
    if (kind == QStringLiteral("exp"))
        return tr("Experiments (%1)").arg(count);
    if (kind == QStringLiteral("xml"))
        return tr("Behaviours (%1)").arg(count);
    if (kind == QStringLiteral("var"))
        return tr("Variables (%1)").arg(count);
    if (kind == QStringLiteral("world"))
        return tr("Worlds (%1)").arg(count);
    return tr("Player configs (%1)").arg(count);
}

QVariant ProjectFilesModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.column() != 0)
        return {};
    if (index.internalId() == kGroupId) {
        if (index.row() >= m_groups.size())
            return {};
        const Group& g = m_groups[index.row()];
        switch (role) {
        case Qt::DisplayRole:
            return groupTitle(g.kind, int(g.paths.size()));
        case KindRole:
            return g.kind;
        case PathRole:
            return QString();
        case CurrentRole:
            return false;
        default:
            return {};
        }
    }
    const qsizetype group = qsizetype(index.internalId() - 1);
    if (group >= m_groups.size() || index.row() >= m_groups[group].paths.size())
        return {};
    const QString& path = m_groups[group].paths[index.row()];
    const bool current = m_current.contains(path);
    switch (role) {
    case Qt::DisplayRole:
        return QFileInfo(path).fileName();
    case Qt::ToolTipRole:
        return current ? tr("%1 (open)").arg(QDir::toNativeSeparators(path)) : QDir::toNativeSeparators(path);
    case Qt::FontRole:
        if (current) {
            QFont bold;
            bold.setBold(true);
            return bold;
        }
        return {};
    case PathRole:
        return path;
    case KindRole:
        return m_groups[group].kind;
    case CurrentRole:
        return current;
    default:
        return {};
    }
}

Qt::ItemFlags ProjectFilesModel::flags(const QModelIndex& index) const
{
    if (!index.isValid())
        return Qt::NoItemFlags;
    return index.internalId() == kGroupId ? Qt::ItemIsEnabled : Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemNeverHasChildren;
}

QVariant ProjectFilesModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (section == 0 && orientation == Qt::Horizontal && role == Qt::DisplayRole)
        return tr("File");
    return {};
}

} // namespace bebal
