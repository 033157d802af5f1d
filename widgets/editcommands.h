#pragma once

#include "core/formats/behaviourdocument.h"
#include "widgets/behaviourtreemodel.h"

#include <QUndoCommand>
#include <QVariant>

// One small QUndoCommand per kind of edit of the behaviour tree. Each holds what it needs to
// redo and undo itself, and changes the document only through BehaviourTreeModel's mutators,
// so views stay consistent. Indices are valid because the stack replays edits in order.

namespace bebal {

/// Inserts a behaviour (also used for "Duplicate behaviour").
class AddBehaviourCommand : public QUndoCommand {
public:
    /// `text` is the undo menu's label; empty = "Add behaviour 'name'".
    AddBehaviourCommand(BehaviourTreeModel* model, int row, BehaviourDecl behaviour, const QString& text = {},
                        QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    BehaviourTreeModel* m_model;
    int m_row;
    BehaviourDecl m_behaviour;
};

/// Removes a behaviour with everything under it.
class RemoveBehaviourCommand : public QUndoCommand {
public:
    RemoveBehaviourCommand(BehaviourTreeModel* model, int row, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    BehaviourTreeModel* m_model;
    int m_row;
    BehaviourDecl m_behaviour;
};

/// Moves a behaviour to another priority.
class MoveBehaviourCommand : public QUndoCommand {
public:
    /// Behaviour `from` ends up at index `to`.
    MoveBehaviourCommand(BehaviourTreeModel* model, int from, int to, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    BehaviourTreeModel* m_model;
    int m_from;
    int m_to;
};

/// Inserts a condition (also used for "Duplicate condition").
class AddConditionCommand : public QUndoCommand {
public:
    AddConditionCommand(BehaviourTreeModel* model, int behaviour, int index, ConditionDecl condition,
                        const QString& text = {}, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    BehaviourTreeModel* m_model;
    int m_behaviour;
    int m_index;
    ConditionDecl m_condition;
};

/// Removes a condition with its constraints.
class RemoveConditionCommand : public QUndoCommand {
public:
    RemoveConditionCommand(BehaviourTreeModel* model, int behaviour, int index, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    BehaviourTreeModel* m_model;
    int m_behaviour;
    int m_index;
    ConditionDecl m_condition;
};

/// Inserts a constraint into a condition.
class AddConstraintCommand : public QUndoCommand {
public:
    /// `path` is the new constraint's path (kind Constraint; value = its position).
    AddConstraintCommand(BehaviourTreeModel* model, const ItemPath& path, QString value, const QString& text = {},
                         QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    BehaviourTreeModel* m_model;
    ItemPath m_path;
    QString m_value;
};

/// Removes a constraint.
class RemoveConstraintCommand : public QUndoCommand {
public:
    RemoveConstraintCommand(BehaviourTreeModel* model, const ItemPath& path, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    BehaviourTreeModel* m_model;
    ItemPath m_path;
    ValueRef m_value; ///< with its comments
};

/// Inserts a call.
class AddCallCommand : public QUndoCommand {
public:
    AddCallCommand(BehaviourTreeModel* model, int behaviour, int index, CallDecl call, const QString& text = {},
                   QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    BehaviourTreeModel* m_model;
    int m_behaviour;
    int m_index;
    CallDecl m_call;
};

/// Removes a call with its arguments.
class RemoveCallCommand : public QUndoCommand {
public:
    RemoveCallCommand(BehaviourTreeModel* model, int behaviour, int index, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    BehaviourTreeModel* m_model;
    int m_behaviour;
    int m_index;
    CallDecl m_call;
};

/// Inserts an `<Argument>` of a call or of a (custom) behaviour.
class AddArgumentCommand : public QUndoCommand {
public:
    /// `path`: kind CallArgument (value = position) or BehaviourArgument (child = position).
    AddArgumentCommand(BehaviourTreeModel* model, const ItemPath& path, QString value, const QString& text = {},
                       QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    BehaviourTreeModel* m_model;
    ItemPath m_path;
    QString m_value;
};

/// Removes an `<Argument>`.
class RemoveArgumentCommand : public QUndoCommand {
public:
    RemoveArgumentCommand(BehaviourTreeModel* model, const ItemPath& path, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    BehaviourTreeModel* m_model;
    ItemPath m_path;
    ValueRef m_value; ///< with its comments
};

/// Changes the `value` of a constraint or argument.
class SetValueCommand : public QUndoCommand {
public:
    SetValueCommand(BehaviourTreeModel* model, const ItemPath& path, QString value, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    BehaviourTreeModel* m_model;
    ItemPath m_path;
    QString m_old;
    QString m_new;
};

/// Changes a behaviour's name or type, a condition's sensor or negation, a call's target.
class SetAttributeCommand : public QUndoCommand {
public:
    SetAttributeCommand(BehaviourTreeModel* model, const ItemPath& path, BehaviourTreeModel::Attribute attribute,
                        QVariant value, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    BehaviourTreeModel* m_model;
    ItemPath m_path;
    BehaviourTreeModel::Attribute m_attribute;
    QVariant m_old;
    QVariant m_new;
};

/// Replaces the whole document with one typed in the XML source view ("Edit XML").
class ReplaceDocumentCommand : public QUndoCommand {
public:
    ReplaceDocumentCommand(BehaviourTreeModel* model, BehaviourDocument document, QString sourceText,
                           QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    BehaviourTreeModel* m_model;
    BehaviourDocument m_oldDocument;
    QString m_oldText;
    BehaviourDocument m_newDocument;
    QString m_newText;
};

} // namespace bebal
