#include "widgets/populationtable.h"

#include "widgets/populationmodel.h"

#include <QAction>
#include <QHeaderView>
#include <QLabel>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QVBoxLayout>

namespace bebal {

PopulationTable::PopulationTable(PopulationModel* model, QWidget* parent)
    : QWidget(parent), m_model(model), m_proxy(new QSortFilterProxyModel(this)), m_view(new QTableView(this)),
      m_caption(new QLabel(this))
{
    setObjectName(QStringLiteral("populationTable"));
    m_proxy->setSourceModel(m_model);
    m_proxy->setSortRole(PopulationModel::SortRole);
    m_proxy->setDynamicSortFilter(true);

    m_view->setModel(m_proxy);
    m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_view->setSelectionMode(QAbstractItemView::SingleSelection);
    m_view->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_view->setAlternatingRowColors(true);
    m_view->verticalHeader()->hide();
    m_view->verticalHeader()->setDefaultSectionSize(m_view->fontMetrics().height() + 6);
    m_view->horizontalHeader()->setStretchLastSection(true);
    // The fixed columns fit their numbers; genes (long names) share the rest.
    for (int c = PopulationModel::IndividualColumn; c < PopulationModel::FirstGeneColumn; ++c)
        m_view->horizontalHeader()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
    m_view->horizontalHeader()->setSortIndicator(-1, Qt::AscendingOrder); // individual order until a header is clicked
    m_view->setSortingEnabled(true);
    m_view->setToolTip(tr("Double-click an individual to replay its trial in the world view"));

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addWidget(m_caption);
    layout->addWidget(m_view, 1);

    connect(m_view, &QTableView::doubleClicked, this, &PopulationTable::activated);
    // Enter replays the current row too (not QAbstractItemView::activated: some styles activate on a single click).
    auto* replay = new QAction(tr("Replay"), m_view);
    replay->setShortcuts({QKeySequence(Qt::Key_Return), QKeySequence(Qt::Key_Enter)});
    replay->setShortcutContext(Qt::WidgetShortcut);
    m_view->addAction(replay);
    connect(replay, &QAction::triggered, this, [this] { activated(m_view->currentIndex()); });
    for (auto signal : {&QAbstractItemModel::rowsInserted, &QAbstractItemModel::rowsRemoved})
        connect(m_model, signal, this, &PopulationTable::updateCaption);
    connect(m_model, &QAbstractItemModel::modelReset, this, &PopulationTable::updateCaption);
    updateCaption();
}

QString PopulationTable::caption() const
{
    return m_caption->text();
}

bool PopulationTable::replayRow(int viewRow)
{
    const QModelIndex index = m_proxy->index(viewRow, 0);
    if (!index.isValid())
        return false;
    activated(index);
    return true;
}

void PopulationTable::activated(const QModelIndex& index)
{
    const PopulationModel::Row* row = m_model->rowAt(m_proxy->mapToSource(index).row());
    if (row)
        Q_EMIT replayRequested(m_model->generation(), row->individual, row->genes);
}

void PopulationTable::updateCaption()
{
    if (m_model->generation() < 1)
        m_caption->setText(tr("Population: no generation evaluated yet"));
    else
        m_caption->setText(tr("Population of generation %1: %n individual(s) evaluated", nullptr, m_model->rowCount())
                               .arg(m_model->generation()));
}

} // namespace bebal
