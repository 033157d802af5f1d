#pragma once

#include <QWidget>

class QLabel;
class QTreeView;

namespace bebal {

class ProjectFilesModel;

/// The Project dock's content: the open project's folder and every .exp, .xml, .var, .world
/// and .cfg in it (ProjectFilesModel), the open project's files in bold. Double-clicking a file
/// (or Enter) asks to open it: an .exp switches experiment, a .world or .cfg opens that world.
class ProjectDock : public QWidget {
    Q_OBJECT
public:
    explicit ProjectDock(QWidget* parent = nullptr);

    /// Shows `folder`, marking `current` (absolute paths) as the open project's files.
    void setProject(const QString& folder, const QStringList& current);
    /// Shows nothing.
    void clear();
    [[nodiscard]] ProjectFilesModel* model() const { return m_model; }
    [[nodiscard]] QTreeView* view() const { return m_view; }

Q_SIGNALS:
    /// The user double-clicked (or pressed Enter on) the file `path`.
    void openRequested(const QString& path);

private:
    ProjectFilesModel* m_model;
    QTreeView* m_view;
    QLabel* m_folder;
};

} // namespace bebal
