#include "widgets/editcommands.h"

#include <QCoreApplication>

namespace bebal {

namespace {

/// Translation context of the commands' undo-menu labels (QUndoCommand is not a QObject).
class EditCommandText {
    Q_DECLARE_TR_FUNCTIONS(EditCommandText)
};

} // namespace

// ----- behaviours ---------------------------------------------------------------------------

AddBehaviourCommand::AddBehaviourCommand(BehaviourTreeModel* model, int row, BehaviourDecl behaviour, const QString& text,
                                         QUndoCommand* parent)
    : QUndoCommand(parent), m_model(model), m_row(row), m_behaviour(std::move(behaviour))
{
    setText(text.isEmpty() ? EditCommandText::tr("Add behaviour '%1'").arg(m_behaviour.name) : text);
}

void AddBehaviourCommand::redo()
{
    m_model->insertBehaviourAt(m_row, m_behaviour);
}

void AddBehaviourCommand::undo()
{
    (void)m_model->takeBehaviourAt(m_row);
}

RemoveBehaviourCommand::RemoveBehaviourCommand(BehaviourTreeModel* model, int row, QUndoCommand* parent)
    : QUndoCommand(parent), m_model(model), m_row(row)
{
    if (row >= 0 && row < model->document().behaviours.size())
        m_behaviour = model->document().behaviours[row];
    setText(EditCommandText::tr("Remove behaviour '%1'").arg(m_behaviour.name));
}

void RemoveBehaviourCommand::redo()
{
    (void)m_model->takeBehaviourAt(m_row);
}

void RemoveBehaviourCommand::undo()
{
    m_model->insertBehaviourAt(m_row, m_behaviour);
}

MoveBehaviourCommand::MoveBehaviourCommand(BehaviourTreeModel* model, int from, int to, QUndoCommand* parent)
    : QUndoCommand(parent), m_model(model), m_from(from), m_to(to)
{
    const auto& behaviours = model->document().behaviours;
    const QString name = from >= 0 && from < behaviours.size() ? behaviours[from].name : QString();
    setText(to < from ? EditCommandText::tr("Raise priority of '%1'").arg(name) : EditCommandText::tr("Lower priority of '%1'").arg(name));
}

void MoveBehaviourCommand::redo()
{
    m_model->moveBehaviourTo(m_from, m_to);
}

void MoveBehaviourCommand::undo()
{
    m_model->moveBehaviourTo(m_to, m_from);
}

// ----- conditions and constraints -----------------------------------------------------------

AddConditionCommand::AddConditionCommand(BehaviourTreeModel* model, int behaviour, int index, ConditionDecl condition,
                                         const QString& text, QUndoCommand* parent)
    : QUndoCommand(parent), m_model(model), m_behaviour(behaviour), m_index(index), m_condition(std::move(condition))
{
    setText(text.isEmpty() ? EditCommandText::tr("Add condition '%1'").arg(m_condition.type) : text);
}

void AddConditionCommand::redo()
{
    m_model->insertConditionAt(m_behaviour, m_index, m_condition);
}

void AddConditionCommand::undo()
{
    (void)m_model->takeConditionAt(m_behaviour, m_index);
}

RemoveConditionCommand::RemoveConditionCommand(BehaviourTreeModel* model, int behaviour, int index, QUndoCommand* parent)
    : QUndoCommand(parent), m_model(model), m_behaviour(behaviour), m_index(index)
{
    const auto& behaviours = model->document().behaviours;
    if (behaviour >= 0 && behaviour < behaviours.size() && index >= 0 && index < behaviours[behaviour].conditions.size())
        m_condition = behaviours[behaviour].conditions[index];
    setText(EditCommandText::tr("Remove condition '%1'").arg(m_condition.type));
}

void RemoveConditionCommand::redo()
{
    (void)m_model->takeConditionAt(m_behaviour, m_index);
}

void RemoveConditionCommand::undo()
{
    m_model->insertConditionAt(m_behaviour, m_index, m_condition);
}

AddConstraintCommand::AddConstraintCommand(BehaviourTreeModel* model, const ItemPath& path, QString value,
                                           const QString& text, QUndoCommand* parent)
    : QUndoCommand(parent), m_model(model), m_path(path), m_value(std::move(value))
{
    setText(text.isEmpty() ? EditCommandText::tr("Add constraint '%1'").arg(m_value) : text);
}

void AddConstraintCommand::redo()
{
    m_model->insertValueAt(m_path, m_value);
}

void AddConstraintCommand::undo()
{
    (void)m_model->takeValueAt(m_path);
}

RemoveConstraintCommand::RemoveConstraintCommand(BehaviourTreeModel* model, const ItemPath& path, QUndoCommand* parent)
    : QUndoCommand(parent), m_model(model), m_path(path), m_value(model->valueAt(path).value_or(ValueRef{}))
{
    setText(EditCommandText::tr("Remove constraint '%1'").arg(m_value.text));
}

void RemoveConstraintCommand::redo()
{
    (void)m_model->takeValueAt(m_path);
}

void RemoveConstraintCommand::undo()
{
    m_model->insertValueAt(m_path, m_value);
}

// ----- calls and arguments ------------------------------------------------------------------

AddCallCommand::AddCallCommand(BehaviourTreeModel* model, int behaviour, int index, CallDecl call, const QString& text,
                               QUndoCommand* parent)
    : QUndoCommand(parent), m_model(model), m_behaviour(behaviour), m_index(index), m_call(std::move(call))
{
    setText(text.isEmpty() ? EditCommandText::tr("Add call '%1'").arg(m_call.behaviour) : text);
}

void AddCallCommand::redo()
{
    m_model->insertCallAt(m_behaviour, m_index, m_call);
}

void AddCallCommand::undo()
{
    (void)m_model->takeCallAt(m_behaviour, m_index);
}

RemoveCallCommand::RemoveCallCommand(BehaviourTreeModel* model, int behaviour, int index, QUndoCommand* parent)
    : QUndoCommand(parent), m_model(model), m_behaviour(behaviour), m_index(index)
{
    const auto& behaviours = model->document().behaviours;
    if (behaviour >= 0 && behaviour < behaviours.size() && index >= 0 && index < behaviours[behaviour].calls.size())
        m_call = behaviours[behaviour].calls[index];
    setText(EditCommandText::tr("Remove call '%1'").arg(m_call.behaviour));
}

void RemoveCallCommand::redo()
{
    (void)m_model->takeCallAt(m_behaviour, m_index);
}

void RemoveCallCommand::undo()
{
    m_model->insertCallAt(m_behaviour, m_index, m_call);
}

AddArgumentCommand::AddArgumentCommand(BehaviourTreeModel* model, const ItemPath& path, QString value, const QString& text,
                                       QUndoCommand* parent)
    : QUndoCommand(parent), m_model(model), m_path(path), m_value(std::move(value))
{
    setText(text.isEmpty() ? EditCommandText::tr("Add argument '%1'").arg(m_value) : text);
}

void AddArgumentCommand::redo()
{
    m_model->insertValueAt(m_path, m_value);
}

void AddArgumentCommand::undo()
{
    (void)m_model->takeValueAt(m_path);
}

RemoveArgumentCommand::RemoveArgumentCommand(BehaviourTreeModel* model, const ItemPath& path, QUndoCommand* parent)
    : QUndoCommand(parent), m_model(model), m_path(path), m_value(model->valueAt(path).value_or(ValueRef{}))
{
    setText(EditCommandText::tr("Remove argument '%1'").arg(m_value.text));
}

void RemoveArgumentCommand::redo()
{
    (void)m_model->takeValueAt(m_path);
}

void RemoveArgumentCommand::undo()
{
    m_model->insertValueAt(m_path, m_value);
}

// ----- values and attributes ----------------------------------------------------------------

SetValueCommand::SetValueCommand(BehaviourTreeModel* model, const ItemPath& path, QString value, QUndoCommand* parent)
    : QUndoCommand(parent), m_model(model), m_path(path), m_old(model->valueTextAt(path).value_or(QString())),
      m_new(std::move(value))
{
    setText(EditCommandText::tr("Set value '%1'").arg(m_new));
}

void SetValueCommand::redo()
{
    m_model->setValueTextAt(m_path, m_new);
}

void SetValueCommand::undo()
{
    m_model->setValueTextAt(m_path, m_old);
}

SetAttributeCommand::SetAttributeCommand(BehaviourTreeModel* model, const ItemPath& path,
                                         BehaviourTreeModel::Attribute attribute, QVariant value, QUndoCommand* parent)
    : QUndoCommand(parent), m_model(model), m_path(path), m_attribute(attribute), m_old(model->attributeAt(path, attribute)),
      m_new(std::move(value))
{
    using Attribute = BehaviourTreeModel::Attribute;
    switch (attribute) {
    case Attribute::Name:
        setText(EditCommandText::tr("Rename behaviour to '%1'").arg(m_new.toString()));
        break;
    case Attribute::Type:
        setText(m_new.toString().isEmpty() ? EditCommandText::tr("Make behaviour '%1' a procedure").arg(m_model->attributeAt(path, Attribute::Name).toString())
                                           : EditCommandText::tr("Set type of '%1' to '%2'").arg(m_model->attributeAt(path, Attribute::Name).toString(),
                                                                                m_new.toString()));
        break;
    case Attribute::Sensor:
        setText(EditCommandText::tr("Set sensor to '%1'").arg(m_new.toString()));
        break;
    case Attribute::Behaviour:
        setText(EditCommandText::tr("Call '%1'").arg(m_new.toString()));
        break;
    case Attribute::Negate:
        setText(m_new.toBool() ? EditCommandText::tr("Negate condition") : EditCommandText::tr("Remove negation"));
        break;
    case Attribute::Weight:
        setText(EditCommandText::tr("Set weight of '%1' to %2")
                    .arg(m_model->attributeAt(path, Attribute::Name).toString(), m_new.toString().isEmpty() ? QStringLiteral("1") : m_new.toString()));
        break;
    }
}

void SetAttributeCommand::redo()
{
    m_model->setAttributeAt(m_path, m_attribute, m_new);
}

void SetAttributeCommand::undo()
{
    m_model->setAttributeAt(m_path, m_attribute, m_old);
}

ReplaceDocumentCommand::ReplaceDocumentCommand(BehaviourTreeModel* model, BehaviourDocument document, QString sourceText,
                                               QUndoCommand* parent)
    : QUndoCommand(parent), m_model(model), m_oldDocument(model->document()), m_oldText(model->sourceText()),
      m_newDocument(std::move(document)), m_newText(std::move(sourceText))
{
    setText(EditCommandText::tr("Edit XML"));
}

void ReplaceDocumentCommand::redo()
{
    m_model->replaceDocument(m_newDocument, m_newText);
}

void ReplaceDocumentCommand::undo()
{
    m_model->replaceDocument(m_oldDocument, m_oldText);
}

} // namespace bebal
