#pragma once

#include "core/formats/experimentfile.h"

#include <QUndoCommand>
#include <optional>

// One QUndoCommand per kind of edit of the variable table. Variables are addressed by name.

namespace bebal {

class VariableTableModel;

/// Changes a variable's value.
class SetVariableValueCommand : public QUndoCommand {
public:
    SetVariableValueCommand(VariableTableModel* model, const QString& name, double value, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    VariableTableModel* m_model;
    QString m_name;
    double m_old = 0;
    double m_new = 0;
};

/// Makes a variable a gene (with a range) or not.
class SetGeneCommand : public QUndoCommand {
public:
    /// `range` set: becomes a gene (appended to the chromosome); nullopt: stops being one.
    SetGeneCommand(VariableTableModel* model, const QString& name, std::optional<GeneRange> range, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    VariableTableModel* m_model;
    QString m_name;
    int m_oldIndex = -1;                 ///< chromosome position before, -1 = was no gene
    std::optional<GeneRange> m_oldRange;
    std::optional<GeneRange> m_newRange;
};

/// Changes a gene's range.
class SetGeneRangeCommand : public QUndoCommand {
public:
    SetGeneRangeCommand(VariableTableModel* model, const QString& name, GeneRange range, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    VariableTableModel* m_model;
    QString m_name;
    GeneRange m_old;
    GeneRange m_new;
};

} // namespace bebal
