#include "widgets/variabletablemodel.h"

#include "widgets/variablecommands.h"

#include <QUndoStack>

#include <cmath>
#include <limits>

namespace bebal {

VariableTableModel::VariableTableModel(QUndoStack* undoStack, QObject* parent)
    : QAbstractTableModel(parent), m_undoStack(undoStack)
{
    Q_ASSERT(m_undoStack);
}

void VariableTableModel::setFiles(VarFile variables, std::optional<ExperimentFile> experiment)
{
    beginResetModel();
    m_vars = std::move(variables);
    m_names = m_vars.names();
    m_experiment = std::move(experiment);
    m_genes = m_experiment ? GeneSettings::fromExperiment(*m_experiment) : GeneSettings{};
    m_lastRanges.clear();
    endResetModel();
    markSaved();
    Q_EMIT changed();
}

ExperimentFile VariableTableModel::experiment() const
{
    ExperimentFile e = m_experiment.value_or(ExperimentFile{});
    m_genes.applyTo(e);
    return e;
}

void VariableTableModel::markSaved()
{
    m_savedVars = m_vars;
    m_savedGenes = m_genes;
    updateModified();
}

void VariableTableModel::updateModified()
{
    const bool modified = !(m_vars == m_savedVars) || !(m_genes == m_savedGenes);
    if (modified == m_modified)
        return;
    m_modified = modified;
    Q_EMIT modifiedChanged(modified);
}

int VariableTableModel::rowOf(const QString& name) const
{
    return static_cast<int>(m_names.indexOf(name));
}

QString VariableTableModel::nameAt(int row) const
{
    return row >= 0 && row < m_names.size() ? m_names[row] : QString();
}

// ----- checked edits ----------------------------------------------------------------------------

std::optional<double> VariableTableModel::parseNumber(const QString& name, const QString& what, const QVariant& input)
{
    const QString text = input.toString().trimmed();
    const std::optional<double> v = VarFile::parseNumber(text);
    if (!v) {
        Q_EMIT editRejected(tr("%1 of '%2' must be a number, not '%3'").arg(what, name, text));
        return std::nullopt;
    }
    if (!std::isfinite(*v)) {
        Q_EMIT editRejected(tr("%1 of '%2' must be a finite number, not '%3'").arg(what, name, text));
        return std::nullopt;
    }
    return v;
}

bool VariableTableModel::editValue(const QString& name, const QString& text)
{
    if (!m_vars.contains(name))
        return false;
    const std::optional<double> v = parseNumber(name, tr("the value"), text);
    if (!v)
        return false;
    if (const std::optional<GeneRange> r = m_genes.range(name); r && (*v < r->min || *v > r->max)) {
        Q_EMIT editRejected(tr("the value %1 of '%2' is outside its gene range [%3, %4]; widen the range first")
                                .arg(VarFile::formatNumber(*v), name, VarFile::formatNumber(r->min), VarFile::formatNumber(r->max)));
        return false;
    }
    if (m_vars.value(name) == *v)
        return true;
    m_undoStack->push(new SetVariableValueCommand(this, name, *v));
    return true;
}

GeneRange VariableTableModel::defaultRange(const QString& name) const
{
    const double v = m_vars.value(name).value_or(0);
    if (const auto last = m_lastRanges.constFind(name); last != m_lastRanges.constEnd() && last->min <= v && v <= last->max)
        return *last;
    if (v == 0)
        return {-1, 1};
    return {std::min(0.0, 2 * v), std::max(0.0, 2 * v)};
}

bool VariableTableModel::editGene(const QString& name, bool gene)
{
    if (!m_vars.contains(name))
        return false;
    if (!m_experiment) {
        Q_EMIT editRejected(tr("open an experiment (.exp) to make '%1' a gene").arg(name));
        return false;
    }
    if (gene == m_genes.isGene(name))
        return true;
    m_undoStack->push(new SetGeneCommand(this, name, gene ? std::optional<GeneRange>(defaultRange(name)) : std::nullopt));
    return true;
}

bool VariableTableModel::editBound(const QString& name, Column bound, const QString& text)
{
    if (!m_vars.contains(name) || (bound != MinColumn && bound != MaxColumn))
        return false;
    const std::optional<GeneRange> old = m_genes.range(name);
    if (!old) {
        Q_EMIT editRejected(tr("make '%1' a gene before setting its range").arg(name));
        return false;
    }
    const bool isMin = bound == MinColumn;
    const std::optional<double> v = parseNumber(name, isMin ? tr("the min") : tr("the max"), text);
    if (!v)
        return false;
    const double value = m_vars.value(name).value_or(0);
    GeneRange range = *old;
    if (isMin) {
        if (*v > value) {
            Q_EMIT editRejected(tr("the min %1 of '%2' is above its value %3; a gene's range must contain its value")
                                    .arg(VarFile::formatNumber(*v), name, VarFile::formatNumber(value)));
            return false;
        }
        range.min = *v;
    } else {
        if (*v < value) {
            Q_EMIT editRejected(tr("the max %1 of '%2' is below its value %3; a gene's range must contain its value")
                                    .arg(VarFile::formatNumber(*v), name, VarFile::formatNumber(value)));
            return false;
        }
        range.max = *v;
    }
    if (range == *old)
        return true;
    m_undoStack->push(new SetGeneRangeCommand(this, name, range));
    return true;
}

// ----- mutators ---------------------------------------------------------------------------------

void VariableTableModel::rowChanged(const QString& name)
{
    const int row = rowOf(name);
    if (row >= 0)
        Q_EMIT dataChanged(index(row, 0), index(row, ColumnCount - 1));
    Q_EMIT changed();
    updateModified();
}

bool VariableTableModel::applyValue(const QString& name, double value)
{
    if (!m_vars.contains(name) || !std::isfinite(value))
        return false;
    m_vars.setValue(name, value);
    rowChanged(name);
    Q_EMIT variableEdited(name, value);
    return true;
}

bool VariableTableModel::applyGene(const QString& name, int index, std::optional<GeneRange> range)
{
    if (!m_vars.contains(name))
        return false;
    if (range) {
        m_genes.insertGene(index, name, *range);
    } else {
        if (const std::optional<GeneRange> old = m_genes.range(name))
            m_lastRanges.insert(name, *old);
        m_genes.removeGene(name);
    }
    rowChanged(name);
    return true;
}

bool VariableTableModel::applyRange(const QString& name, GeneRange range)
{
    if (!m_genes.setRange(name, range))
        return false;
    rowChanged(name);
    return true;
}

// ----- QAbstractTableModel ------------------------------------------------------------------------

int VariableTableModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_names.size());
}

int VariableTableModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant VariableTableModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= m_names.size() || index.column() >= ColumnCount)
        return {};
    const QString& name = m_names[index.row()];
    const double value = m_vars.value(name).value_or(0);
    const std::optional<GeneRange> range = m_genes.range(name);
    const int column = index.column();
    switch (role) {
    case Qt::DisplayRole:
    case Qt::EditRole:
        switch (column) {
        case NameColumn:
            return name;
        case ValueColumn:
            return VarFile::formatNumber(value);
        case MinColumn:
            return range ? QVariant(VarFile::formatNumber(range->min)) : QVariant();
        case MaxColumn:
            return range ? QVariant(VarFile::formatNumber(range->max)) : QVariant();
        default:
            return {};
        }
    case Qt::CheckStateRole:
        if (column == GeneColumn && m_experiment)
            return range ? Qt::Checked : Qt::Unchecked;
        return {};
    case SortRole:
        switch (column) {
        case NameColumn:
            return name;
        case ValueColumn:
            return value;
        case GeneColumn:
            return range ? 1 : 0;
        case MinColumn:
            return range ? range->min : -std::numeric_limits<double>::infinity();
        case MaxColumn:
            return range ? range->max : -std::numeric_limits<double>::infinity();
        default:
            return {};
        }
    case Qt::TextAlignmentRole:
        if (column == ValueColumn || column == MinColumn || column == MaxColumn)
            return QVariant::fromValue(Qt::Alignment(Qt::AlignRight | Qt::AlignVCenter));
        return {};
    case Qt::ToolTipRole:
        if (column == GeneColumn && !m_experiment)
            return tr("Open an experiment (.exp) to choose genes.");
        if (column == GeneColumn)
            return tr("Genes are evolved by the genetic algorithm within [min, max].");
        if ((column == MinColumn || column == MaxColumn) && !range && m_experiment)
            return tr("Make the variable a gene to set its range.");
        return {};
    default:
        break;
    }
    return {};
}

bool VariableTableModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    if (!index.isValid() || index.row() >= m_names.size())
        return false;
    const QString name = m_names[index.row()];
    switch (index.column()) {
    case ValueColumn:
        return role == Qt::EditRole && editValue(name, value.toString());
    case GeneColumn:
        return role == Qt::CheckStateRole && editGene(name, value.toInt() == Qt::Checked);
    case MinColumn:
    case MaxColumn:
        return role == Qt::EditRole && editBound(name, static_cast<Column>(index.column()), value.toString());
    default:
        break;
    }
    return false;
}

QVariant VariableTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
    case NameColumn:
        return tr("Name");
    case ValueColumn:
        return tr("Value");
    case GeneColumn:
        return tr("Gene");
    case MinColumn:
        return tr("Min");
    case MaxColumn:
        return tr("Max");
    default:
        break;
    }
    return {};
}

Qt::ItemFlags VariableTableModel::flags(const QModelIndex& index) const
{
    if (!index.isValid())
        return Qt::NoItemFlags;
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    switch (index.column()) {
    case ValueColumn:
        f |= Qt::ItemIsEditable;
        break;
    case GeneColumn:
        if (m_experiment)
            f |= Qt::ItemIsUserCheckable;
        break;
    case MinColumn:
    case MaxColumn:
        if (m_genes.isGene(nameAt(index.row())))
            f |= Qt::ItemIsEditable;
        break;
    default:
        break;
    }
    return f;
}

} // namespace bebal
