#pragma once

#include "core/evolve/evaluator.h"
#include "core/evolve/geneticoperators.h"

#include <QAbstractTableModel>
#include <QStringList>
#include <vector>

namespace bebal {

/// The individuals of the generation being evaluated (SPEC §11 "population table"): one row
/// per finished individual, in individual order, with columns individual, fitness, wall time
/// (ms, all trials), simulated time (s), one column per gene, then one column per part of the
/// fitness breakdown (FitnessBreakdown: a top-level term of FITNESS, or a metric's partial
/// contribution), whose values the evaluations carry (Evaluation::terms). A generation announced with
/// startGeneration() replaces the rows shown only when its first individual finishes, so the
/// last completed generation stays visible in between (and after the run). Read-only.
/// GUI thread only.
class PopulationModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { IndividualColumn, FitnessColumn, TimeColumn, SimTimeColumn, FirstGeneColumn };
    enum Role {
        SortRole = Qt::UserRole + 1, ///< numbers as double (individual as int), for QSortFilterProxyModel
        FailedRole,                  ///< bool: the individual failed (fitness 0)
    };

    /// One finished individual.
    struct Row {
        int individual = 0;
        Genome genes;
        Evaluation evaluation;
    };

    explicit PopulationModel(QObject* parent = nullptr);

    /// Gene names, in chromosome order (one column each). Clears the rows.
    void setGeneNames(const QStringList& names);
    [[nodiscard]] const QStringList& geneNames() const { return m_geneNames; }
    /// The FITNESS expression and its breakdown's part labels (FitnessBreakdown::Part::label;
    /// `sum`: the parts are top-level terms that add up to the fitness). One column per part
    /// after the genes; the fitness cell's tooltip lists them with the metrics. Clears the rows.
    void setFitnessBreakdown(const QString& expression, const QStringList& partLabels, bool sum);
    [[nodiscard]] const QStringList& fitnessParts() const { return m_partLabels; }
    /// The first breakdown column (after the genes).
    [[nodiscard]] int firstPartColumn() const { return FirstGeneColumn + static_cast<int>(m_geneNames.size()); }
    /// The breakdown of the row at `row` as the fitness cell's tooltip shows it ("" if none).
    [[nodiscard]] QString breakdownText(int row) const;
    /// Announces `generation` (1-based) with its genomes (index = individual, 0-based). Rows of an older
    /// generation stay until the first result of this one arrives.
    void startGeneration(int generation, const Population& genomes);
    /// Records a finished individual of the announced generation; results of any other
    /// generation, or of an individual outside the genomes given, are ignored (false).
    bool addResult(int generation, int individual, const Evaluation& evaluation);
    /// Forgets rows and the announced generation (gene names stay).
    void clear();

    /// The generation the rows belong to (1-based), 0 if none.
    [[nodiscard]] int generation() const { return m_generation; }
    /// The row at `row`, or nullptr.
    [[nodiscard]] const Row* rowAt(int row) const;
    /// The row of `individual`, -1 if it has not finished.
    [[nodiscard]] int rowOf(int individual) const;

    [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    [[nodiscard]] Qt::ItemFlags flags(const QModelIndex& index) const override;

private:
    QStringList m_geneNames;
    QString m_fitnessExpression;
    QStringList m_partLabels;
    bool m_partsAreSum = false;
    std::vector<Row> m_rows;      ///< sorted by individual
    int m_generation = 0;         ///< of m_rows, 0 = none
    int m_pendingGeneration = 0;  ///< announced by startGeneration(), 0 = none
    Population m_pendingGenomes;
};

} // namespace bebal
