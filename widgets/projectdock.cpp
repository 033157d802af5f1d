#include "widgets/projectdock.h"

#include "widgets/projectfilesmodel.h"

#include <QDir>
#include <QHeaderView>
#include <QLabel>
#include <QTreeView>
#include <QVBoxLayout>

namespace bebal {

ProjectDock::ProjectDock(QWidget* parent)
    : QWidget(parent), m_model(new ProjectFilesModel(this)), m_view(new QTreeView(this)), m_folder(new QLabel(this))
{
    setObjectName(QStringLiteral("projectFiles"));
    m_view->setModel(m_model);
    m_view->setHeaderHidden(true);
    m_view->setUniformRowHeights(true);
    m_view->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_view->setExpandsOnDoubleClick(false);
    m_folder->setWordWrap(true);
    m_folder->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(m_folder);
    layout->addWidget(m_view);
    connect(m_model, &QAbstractItemModel::modelReset, m_view, &QTreeView::expandAll);
    connect(m_view, &QAbstractItemView::activated, this, [this](const QModelIndex& index) {
        const QString path = index.data(ProjectFilesModel::PathRole).toString();
        if (!path.isEmpty())
            Q_EMIT openRequested(path);
    });
    clear();
}

void ProjectDock::setProject(const QString& folder, const QStringList& current)
{
    if (QDir::cleanPath(folder) != m_model->folder())
        m_model->setFolder(folder);
    else
        m_model->refresh();
    m_model->setCurrentFiles(current);
    m_view->expandAll();
    m_folder->setText(QDir::toNativeSeparators(m_model->folder()));
    m_folder->setToolTip(m_folder->text());
}

void ProjectDock::clear()
{
    m_model->setFolder(QString());
    m_folder->setText(tr("No project is open."));
    m_folder->setToolTip(QString());
}

} // namespace bebal
