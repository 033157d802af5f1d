#pragma once

#include <QAbstractItemModel>
#include <QStringList>

class QFileSystemWatcher;

namespace bebal {

/// The files of a project folder that the studio opens, as a two-level tree: one group per
/// kind that is present (Experiments .exp, Behaviours .xml, Variables .var, Worlds .world,
/// Player configs .cfg, in that order), each listing its files in name order. The files of the
/// open project are marked (CurrentRole, bold). Watches the folder and rescans when its
/// listing changes. One column.
class ProjectFilesModel : public QAbstractItemModel {
    Q_OBJECT
public:
    enum Role {
        PathRole = Qt::UserRole + 1, ///< absolute path of a file; empty for a group
        KindRole,                    ///< the extension without the dot ("exp", …), for files and groups
        CurrentRole,                 ///< bool: the file belongs to the open project
    };

    explicit ProjectFilesModel(QObject* parent = nullptr);

    /// The extensions listed, in group order.
    [[nodiscard]] static QStringList kinds();

    /// Lists `folder` (empty = nothing).
    void setFolder(const QString& folder);
    [[nodiscard]] QString folder() const { return m_folder; }
    /// Marks these files (absolute paths) as the open project's.
    void setCurrentFiles(const QStringList& paths);
    /// Scans the folder again; resets the model only if the listing changed.
    void refresh();
    /// The files of one kind, absolute paths in name order.
    [[nodiscard]] QStringList files(const QString& kind) const;
    /// The index of a listed file, invalid if it is not listed.
    [[nodiscard]] QModelIndex indexOf(const QString& path) const;

    [[nodiscard]] QModelIndex index(int row, int column, const QModelIndex& parent = QModelIndex()) const override;
    [[nodiscard]] QModelIndex parent(const QModelIndex& child) const override;
    [[nodiscard]] int rowCount(const QModelIndex& parent = QModelIndex()) const override;
    [[nodiscard]] int columnCount(const QModelIndex& parent = QModelIndex()) const override;
    [[nodiscard]] QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    [[nodiscard]] Qt::ItemFlags flags(const QModelIndex& index) const override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    struct Group {
        QString kind;
        QStringList paths;
        friend bool operator==(const Group&, const Group&) = default;
    };
    [[nodiscard]] QList<Group> scan() const;
    [[nodiscard]] QString groupTitle(const QString& kind, int count) const;

    QString m_folder;
    QList<Group> m_groups;
    QStringList m_current;
    QFileSystemWatcher* m_watcher;
};

} // namespace bebal
