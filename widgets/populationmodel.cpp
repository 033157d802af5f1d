#include "widgets/populationmodel.h"

#include "core/experiment/fitnessexpression.h"
#include "core/formats/varfile.h"

#include <QBrush>
#include <QColor>
#include <algorithm>

namespace bebal {

PopulationModel::PopulationModel(QObject* parent) : QAbstractTableModel(parent) {}

void PopulationModel::setGeneNames(const QStringList& names)
{
    beginResetModel();
    m_geneNames = names;
    m_rows.clear();
    m_generation = 0;
    m_pendingGeneration = 0;
    m_pendingGenomes.clear();
    endResetModel();
}

void PopulationModel::setFitnessBreakdown(const QString& expression, const QStringList& partLabels, bool sum)
{
    beginResetModel();
    m_fitnessExpression = expression;
    m_partLabels = partLabels;
    m_partsAreSum = sum;
    m_rows.clear();
    m_generation = 0;
    endResetModel();
}

QString PopulationModel::breakdownText(int row) const
{
    const Row* r = rowAt(row);
    if (!r || m_fitnessExpression.isEmpty())
        return {};
    const Evaluation& e = r->evaluation;
    QStringList lines{tr("FITNESS %1 = %2").arg(m_fitnessExpression, e.failed ? tr("failed") : QString::number(e.fitness, 'g', 6))};
    if (e.terms.size() == static_cast<size_t>(m_partLabels.size())) {
        lines << (m_partsAreSum ? tr("terms (they add up to the fitness):") : tr("linearised contribution of each metric (m · ∂f/∂m):"));
        for (qsizetype i = 0; i < m_partLabels.size(); ++i)
            lines << QStringLiteral("  %1: %2").arg(m_partLabels[i], QString::number(e.terms[static_cast<size_t>(i)], 'g', 6));
    }
    const QStringList metrics = FitnessExpression::metricNames();
    if (e.metrics.size() == static_cast<size_t>(metrics.size())) {
        lines << tr("metrics (mean over the trials):");
        for (qsizetype i = 0; i < metrics.size(); ++i)
            lines << QStringLiteral("  %1 = %2").arg(metrics[i], QString::number(e.metrics[static_cast<size_t>(i)], 'g', 6));
    }
    return lines.join(u'\n');
}

void PopulationModel::startGeneration(int generation, const Population& genomes)
{
    m_pendingGeneration = generation;
    m_pendingGenomes = genomes;
}

bool PopulationModel::addResult(int generation, int individual, const Evaluation& evaluation)
{
    if (generation < 1 || generation != m_pendingGeneration || individual < 0 || individual >= static_cast<int>(m_pendingGenomes.size()))
        return false;
    if (generation != m_generation) {
        // The first result of a new generation replaces the rows of the last one.
        if (!m_rows.empty()) {
            beginRemoveRows({}, 0, static_cast<int>(m_rows.size()) - 1);
            m_rows.clear();
            endRemoveRows();
        }
        m_generation = generation;
    }
    const auto at = std::lower_bound(m_rows.begin(), m_rows.end(), individual,
                                     [](const Row& r, int i) { return r.individual < i; });
    const int row = static_cast<int>(at - m_rows.begin());
    Row r{individual, m_pendingGenomes[static_cast<size_t>(individual)], evaluation};
    if (at != m_rows.end() && at->individual == individual) {
        *at = std::move(r); // reported twice: keep the latest
        Q_EMIT dataChanged(index(row, 0), index(row, columnCount() - 1));
        return true;
    }
    beginInsertRows({}, row, row);
    m_rows.insert(at, std::move(r));
    endInsertRows();
    return true;
}

void PopulationModel::clear()
{
    beginResetModel();
    m_rows.clear();
    m_generation = 0;
    m_pendingGeneration = 0;
    m_pendingGenomes.clear();
    endResetModel();
}

const PopulationModel::Row* PopulationModel::rowAt(int row) const
{
    return row >= 0 && row < static_cast<int>(m_rows.size()) ? &m_rows[static_cast<size_t>(row)] : nullptr;
}

int PopulationModel::rowOf(int individual) const
{
    for (size_t i = 0; i < m_rows.size(); ++i)
        if (m_rows[i].individual == individual)
            return static_cast<int>(i);
    return -1;
}

int PopulationModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_rows.size());
}

int PopulationModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : firstPartColumn() + static_cast<int>(m_partLabels.size());
}

QVariant PopulationModel::data(const QModelIndex& index, int role) const
{
    const Row* r = index.isValid() ? rowAt(index.row()) : nullptr;
    if (!r || index.column() >= columnCount())
        return {};
    const Evaluation& e = r->evaluation;
    const int column = index.column();
    if (role == FailedRole)
        return e.failed;
    if (role == SortRole) {
        switch (column) {
        case IndividualColumn:
            return r->individual;
        case FitnessColumn:
            return e.failed ? 0.0 : e.fitness;
        case TimeColumn:
            return e.wallMs;
        case SimTimeColumn:
            return e.simTime;
        default: {
            if (column >= firstPartColumn()) {
                const auto part = static_cast<size_t>(column - firstPartColumn());
                return part < e.terms.size() ? QVariant(e.terms[part]) : QVariant();
            }
            const auto gene = static_cast<size_t>(column - FirstGeneColumn);
            return gene < r->genes.size() ? QVariant(r->genes[gene]) : QVariant();
        }
        }
    }
    if (role == Qt::DisplayRole) {
        switch (column) {
        case IndividualColumn:
            return QString::number(r->individual);
        case FitnessColumn:
            return e.failed ? tr("failed") : QString::number(e.fitness, 'g', 6);
        case TimeColumn:
            return QString::number(e.wallMs, 'f', 1);
        case SimTimeColumn:
            return QString::number(e.simTime, 'f', 1);
        default: {
            if (column >= firstPartColumn()) {
                const auto part = static_cast<size_t>(column - firstPartColumn());
                return part < e.terms.size() ? QString::number(e.terms[part], 'g', 6) : QString();
            }
            const auto gene = static_cast<size_t>(column - FirstGeneColumn);
            return gene < r->genes.size() ? QString::number(r->genes[gene], 'g', 6) : QString();
        }
        }
    }
    if (role == Qt::ToolTipRole) {
        if (e.failed)
            return tr("failed: %1 (fitness 0)").arg(e.failure);
        if ((column == FitnessColumn || column >= firstPartColumn()) && !m_fitnessExpression.isEmpty())
            return breakdownText(index.row());
        if (column >= FirstGeneColumn) {
            const auto gene = static_cast<size_t>(column - FirstGeneColumn);
            if (gene < r->genes.size())
                return QStringLiteral("%1 = %2").arg(m_geneNames[column - FirstGeneColumn], VarFile::formatNumber(r->genes[gene]));
        }
        return tr("double-click to replay individual %1 of generation %2 in the world view").arg(r->individual).arg(m_generation);
    }
    if (role == Qt::TextAlignmentRole)
        return QVariant::fromValue(Qt::Alignment(Qt::AlignRight | Qt::AlignVCenter));
    if (role == Qt::ForegroundRole && e.failed)
        return QBrush(QColor(0xc0, 0x26, 0x2d));
    return {};
}

QVariant PopulationModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || section < 0 || section >= columnCount())
        return {};
    if (role == Qt::DisplayRole) {
        switch (section) {
        case IndividualColumn:
            return tr("#");
        case FitnessColumn:
            return tr("fitness");
        case TimeColumn:
            return tr("time (ms)");
        case SimTimeColumn:
            return tr("sim (s)");
        default:
            if (section >= firstPartColumn())
                return m_partLabels[section - firstPartColumn()];
            return m_geneNames[section - FirstGeneColumn];
        }
    }
    if (role == Qt::ToolTipRole) {
        switch (section) {
        case IndividualColumn:
            return tr("The individual's index in its generation");
        case FitnessColumn:
            return tr("Fitness, averaged over the trials (0 if a trial failed)");
        case TimeColumn:
            return tr("Wall time of the individual's trials, milliseconds");
        case SimTimeColumn:
            return tr("Simulated time of the individual's trials, seconds");
        default:
            if (section >= firstPartColumn())
                return m_partsAreSum ? tr("The term '%1' of FITNESS for this individual (the terms add up to its fitness)")
                                           .arg(m_partLabels[section - firstPartColumn()])
                                     : tr("The linearised contribution of %1 to this individual's fitness, m · ∂f/∂m (what 1 % more "
                                          "of it would add, × 100)")
                                           .arg(m_partLabels[section - firstPartColumn()]);
            return tr("Gene %1").arg(m_geneNames[section - FirstGeneColumn]);
        }
    }
    return {};
}

Qt::ItemFlags PopulationModel::flags(const QModelIndex& index) const
{
    return index.isValid() ? Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemNeverHasChildren : Qt::NoItemFlags;
}

} // namespace bebal
