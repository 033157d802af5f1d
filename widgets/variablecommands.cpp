#include "widgets/variablecommands.h"

#include "core/formats/varfile.h"
#include "widgets/variabletablemodel.h"

#include <QCoreApplication>

namespace bebal {

namespace {

/// Translation context of the commands' undo-menu labels (QUndoCommand is not a QObject).
class VariableCommandText {
    Q_DECLARE_TR_FUNCTIONS(VariableCommandText)
};

} // namespace

SetVariableValueCommand::SetVariableValueCommand(VariableTableModel* model, const QString& name, double value, QUndoCommand* parent)
    : QUndoCommand(parent), m_model(model), m_name(name), m_old(model->varFile().value(name).value_or(0)), m_new(value)
{
    setText(VariableCommandText::tr("Set %1 to %2").arg(name, VarFile::formatNumber(value)));
}

void SetVariableValueCommand::redo()
{
    m_model->applyValue(m_name, m_new);
}

void SetVariableValueCommand::undo()
{
    m_model->applyValue(m_name, m_old);
}

SetGeneCommand::SetGeneCommand(VariableTableModel* model, const QString& name, std::optional<GeneRange> range, QUndoCommand* parent)
    : QUndoCommand(parent), m_model(model), m_name(name), m_oldIndex(model->geneSettings().indexOf(name)),
      m_oldRange(model->geneSettings().range(name)), m_newRange(range)
{
    setText(range ? VariableCommandText::tr("Make %1 a gene").arg(name) : VariableCommandText::tr("Make %1 no gene").arg(name));
}

void SetGeneCommand::redo()
{
    m_model->applyGene(m_name, -1, m_newRange);
}

void SetGeneCommand::undo()
{
    m_model->applyGene(m_name, m_oldIndex, m_oldRange);
}

SetGeneRangeCommand::SetGeneRangeCommand(VariableTableModel* model, const QString& name, GeneRange range, QUndoCommand* parent)
    : QUndoCommand(parent), m_model(model), m_name(name), m_old(model->geneSettings().range(name).value_or(GeneRange{})),
      m_new(range)
{
    setText(VariableCommandText::tr("Set range of %1 to [%2, %3]").arg(name, VarFile::formatNumber(range.min), VarFile::formatNumber(range.max)));
}

void SetGeneRangeCommand::redo()
{
    m_model->applyRange(m_name, m_new);
}

void SetGeneRangeCommand::undo()
{
    m_model->applyRange(m_name, m_old);
}

} // namespace bebal
