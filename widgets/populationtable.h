#pragma once

#include "core/evolve/geneticoperators.h"

#include <QWidget>

class QLabel;
class QModelIndex;
class QSortFilterProxyModel;
class QTableView;

namespace bebal {

class PopulationModel;

/// The population table of the experiment panel: a sortable view of a PopulationModel
/// (not owned) under a caption naming the generation shown. Double-clicking an individual
/// (or pressing Enter on it) asks for it to be replayed in the world view.
class PopulationTable : public QWidget {
    Q_OBJECT
public:
    explicit PopulationTable(PopulationModel* model, QWidget* parent = nullptr);

    [[nodiscard]] PopulationModel* model() const { return m_model; }
    [[nodiscard]] QTableView* view() const { return m_view; }
    /// The caption text (for tests).
    [[nodiscard]] QString caption() const;

    /// Emits replayRequested() for the individual in `viewRow` of the (sorted) view;
    /// false if there is no such row.
    bool replayRow(int viewRow);

Q_SIGNALS:
    /// Replay `individual` of `generation`, whose genes are `genes` (GENES order).
    void replayRequested(int generation, int individual, const bebal::Genome& genes);

private:
    void activated(const QModelIndex& index);
    void updateCaption();

    PopulationModel* m_model;
    QSortFilterProxyModel* m_proxy;
    QTableView* m_view;
    QLabel* m_caption;
};

} // namespace bebal
