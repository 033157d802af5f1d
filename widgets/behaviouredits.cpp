#include "widgets/behaviouredits.h"

#include "core/control/registry.h"
#include "core/formats/nearestname.h"
#include "core/formats/varfile.h"
#include "widgets/editcommands.h"

#include <QMimeData>
#include <QUndoStack>

#include <algorithm>

namespace bebal {

namespace {

std::optional<int> decodeRow(const QMimeData* data, int rows)
{
    bool ok = false;
    const int row = data->data(BehaviourTreeModel::behaviourMimeType()).toInt(&ok);
    if (!ok || row < 0 || row >= rows)
        return std::nullopt;
    return row;
}

/// Control characters as \xNN, so a message never garbles a line.
QString printable(const QString& text)
{
    QString out;
    for (const QChar c : text) {
        if (c.unicode() < 0x20)
            out += QStringLiteral("\\x%1").arg(static_cast<int>(c.unicode()), 2, 16, QChar(u'0'));
        else
            out += c;
    }
    return out;
}

} // namespace

BehaviourEdits::BehaviourEdits(BehaviourTreeModel& model)
    : m_model(model)
{
}

QModelIndex BehaviourEdits::reject(const QString& message)
{
    Q_EMIT m_model.editRejected(message);
    return {};
}

std::optional<QString> BehaviourEdits::textProblem(const QString& text, const QString& what)
{
    if (text.isEmpty())
        return tr("%1 cannot be empty").arg(what);
    for (qsizetype i = 0; i < text.size(); ++i) {
        const char16_t c = text[i].unicode();
        if (QChar::isHighSurrogate(c) && i + 1 < text.size() && QChar::isLowSurrogate(text[i + 1].unicode())) {
            ++i;
            continue;
        }
        // XML 1.0 cannot store these (and tabs or newlines in an attribute would not read back).
        if (c < 0x20 || c == 0xFFFE || c == 0xFFFF || QChar::isSurrogate(c))
            return tr("'%1' contains a character that XML cannot store (U+%2); remove it")
                .arg(printable(text), QString::number(c, 16).toUpper().rightJustified(4, u'0'));
    }
    return std::nullopt;
}

QString BehaviourEdits::uniqueBehaviourName(const QString& base) const
{
    const auto taken = [this](const QString& name) {
        return m_model.document().indexOf(name) >= 0 || m_model.catalog().registry().behaviour(name) != nullptr;
    };
    if (!taken(base))
        return base;
    for (int i = 2;; ++i) {
        const QString name = QStringLiteral("%1_%2").arg(base).arg(i);
        if (!taken(name))
            return name;
    }
}

QModelIndex BehaviourEdits::addBehaviour(const QModelIndex& current)
{
    const ItemPath at = m_model.pathOf(current);
    const int row = at.isValid() ? at.behaviour + 1 : m_model.rowCount();
    BehaviourDecl behaviour;
    behaviour.name = uniqueBehaviourName(QStringLiteral("behaviour"));
    m_model.undoStack()->push(new AddBehaviourCommand(&m_model, row, behaviour));
    return m_model.index(row, BehaviourTreeModel::ElementColumn);
}

QModelIndex BehaviourEdits::addCondition(const QModelIndex& current, const QString& sensor, int form)
{
    const ItemPath at = m_model.pathOf(current);
    if (!at.isValid())
        return reject(tr("select a behaviour to add the condition to"));
    const Registry& registry = m_model.catalog().registry();
    if (!registry.sensor(sensor))
        return reject(tr("unknown sensor '%1'%2").arg(sensor, didYouMean(sensor, registry.sensorNames())));
    const BehaviourDecl& b = m_model.document().behaviours[at.behaviour];
    const int position = at.kind == ItemKind::Condition || at.kind == ItemKind::Constraint
        ? at.child + 1 : static_cast<int>(b.conditions.size());
    m_model.undoStack()->push(new AddConditionCommand(&m_model, at.behaviour, position,
                                                      m_model.catalog().newCondition(sensor, form, m_model.validatorOptions())));
    return m_model.indexOf(ItemPath{ItemKind::Condition, at.behaviour, position, -1});
}

QModelIndex BehaviourEdits::addCall(const QModelIndex& current, const QString& behaviour)
{
    const ItemPath at = m_model.pathOf(current);
    if (!at.isValid())
        return reject(tr("select a behaviour to add the call to"));
    const BehaviourDocument& doc = m_model.document();
    if (!m_model.catalog().callSpecs(doc, behaviour)) {
        QStringList names = m_model.catalog().registry().behaviourNames();
        for (const BehaviourDecl& b : doc.behaviours)
            names << b.name;
        return reject(tr("unknown behaviour '%1'%2").arg(behaviour, didYouMean(behaviour, names)));
    }
    const BehaviourDecl& b = doc.behaviours[at.behaviour];
    const int position = at.kind == ItemKind::Call || at.kind == ItemKind::CallArgument
        ? at.child + 1 : static_cast<int>(b.calls.size());
    m_model.undoStack()->push(new AddCallCommand(&m_model, at.behaviour, position,
                                                 m_model.catalog().newCall(doc, behaviour, m_model.validatorOptions())));
    return m_model.indexOf(ItemPath{ItemKind::Call, at.behaviour, position, -1});
}

QModelIndex BehaviourEdits::addValue(const QModelIndex& current, const QString& text)
{
    const ItemPath at = m_model.pathOf(current);
    if (!at.isValid())
        return reject(tr("select a condition or a call to add a value to"));
    const BehaviourDecl& b = m_model.document().behaviours[at.behaviour];
    ItemPath path = at;
    switch (at.kind) {
    case ItemKind::Behaviour:
        path = {ItemKind::BehaviourArgument, at.behaviour, static_cast<int>(b.arguments.size()), -1};
        break;
    case ItemKind::BehaviourArgument:
        path.child = at.child + 1;
        break;
    case ItemKind::Condition:
        path = {ItemKind::Constraint, at.behaviour, at.child, static_cast<int>(b.conditions[at.child].constraints.size())};
        break;
    case ItemKind::Call:
        path = {ItemKind::CallArgument, at.behaviour, at.child, static_cast<int>(b.calls[at.child].arguments.size())};
        break;
    case ItemKind::Constraint:
    case ItemKind::CallArgument:
        path.value = at.value + 1;
        break;
    }
    return pushAddValue(path, text.trimmed());
}

QModelIndex BehaviourEdits::pushAddValue(const ItemPath& path, const QString& text)
{
    QString value = text;
    if (value.isEmpty()) {
        const BehaviourDecl& b = m_model.document().behaviours[path.behaviour];
        const SymbolCatalog& catalog = m_model.catalog();
        std::optional<ArgSpec> spec;
        if (path.kind == ItemKind::Constraint) {
            // The form is chosen by the constraint count, so ask as if the value were there.
            ConditionDecl probe = b.conditions[path.child];
            probe.constraints.insert(path.value, ValueRef{QStringLiteral("0"), {}});
            spec = catalog.constraintSpec(probe, path.value, m_model.variablesOrNull());
        } else if (path.kind == ItemKind::CallArgument) {
            spec = catalog.callArgumentSpec(m_model.document(), b.calls[path.child], path.value);
        } else {
            spec = catalog.behaviourArgumentSpec(b, path.child);
        }
        value = spec ? catalog.defaultValue(*spec, m_model.validatorOptions()) : QStringLiteral("0");
    }
    if (const std::optional<QString> problem = textProblem(value, tr("a value")))
        return reject(*problem);
    if (path.kind == ItemKind::Constraint)
        m_model.undoStack()->push(new AddConstraintCommand(&m_model, path, value));
    else
        m_model.undoStack()->push(new AddArgumentCommand(&m_model, path, value));
    return m_model.indexOf(path);
}

bool BehaviourEdits::removeItem(const QModelIndex& index)
{
    const ItemPath path = m_model.pathOf(index);
    if (!m_model.indexOf(path).isValid())
        return false;
    QUndoStack* stack = m_model.undoStack();
    switch (path.kind) {
    case ItemKind::Behaviour:
        stack->push(new RemoveBehaviourCommand(&m_model, path.behaviour));
        break;
    case ItemKind::Condition:
        stack->push(new RemoveConditionCommand(&m_model, path.behaviour, path.child));
        break;
    case ItemKind::Constraint:
        stack->push(new RemoveConstraintCommand(&m_model, path));
        break;
    case ItemKind::Call:
        stack->push(new RemoveCallCommand(&m_model, path.behaviour, path.child));
        break;
    case ItemKind::BehaviourArgument:
    case ItemKind::CallArgument:
        stack->push(new RemoveArgumentCommand(&m_model, path));
        break;
    }
    return true;
}

QModelIndex BehaviourEdits::duplicateItem(const QModelIndex& index)
{
    ItemPath path = m_model.pathOf(index);
    if (!m_model.indexOf(path).isValid())
        return {};
    QUndoStack* stack = m_model.undoStack();
    const BehaviourDecl& b = m_model.document().behaviours[path.behaviour];
    switch (path.kind) {
    case ItemKind::Behaviour: {
        BehaviourDecl copy = b;
        copy.name = uniqueBehaviourName(b.name + QStringLiteral("_copy"));
        stack->push(new AddBehaviourCommand(&m_model, path.behaviour + 1, copy, tr("Duplicate behaviour '%1'").arg(b.name)));
        return m_model.index(path.behaviour + 1, BehaviourTreeModel::ElementColumn);
    }
    case ItemKind::Condition: {
        const ConditionDecl copy = b.conditions[path.child];
        stack->push(new AddConditionCommand(&m_model, path.behaviour, path.child + 1, copy, tr("Duplicate condition '%1'").arg(copy.type)));
        ++path.child;
        return m_model.indexOf(path);
    }
    case ItemKind::Call: {
        const CallDecl copy = b.calls[path.child];
        stack->push(new AddCallCommand(&m_model, path.behaviour, path.child + 1, copy, tr("Duplicate call '%1'").arg(copy.behaviour)));
        ++path.child;
        return m_model.indexOf(path);
    }
    case ItemKind::Constraint: {
        const QString value = m_model.valueTextAt(path).value_or(QString());
        ++path.value;
        stack->push(new AddConstraintCommand(&m_model, path, value, tr("Duplicate constraint '%1'").arg(value)));
        return m_model.indexOf(path);
    }
    case ItemKind::BehaviourArgument:
    case ItemKind::CallArgument: {
        const QString value = m_model.valueTextAt(path).value_or(QString());
        if (path.kind == ItemKind::BehaviourArgument)
            ++path.child;
        else
            ++path.value;
        stack->push(new AddArgumentCommand(&m_model, path, value, tr("Duplicate argument '%1'").arg(value)));
        return m_model.indexOf(path);
    }
    }
    return {};
}

bool BehaviourEdits::moveBehaviour(int from, int to)
{
    const int n = m_model.rowCount();
    if (from < 0 || from >= n || to < 0 || to >= n || from == to)
        return false;
    m_model.undoStack()->push(new MoveBehaviourCommand(&m_model, from, to));
    return true;
}

QModelIndex BehaviourEdits::insertPaletteEntry(const PaletteEntry& entry, const QModelIndex& target)
{
    switch (entry.kind) {
    case PaletteEntry::Kind::Sensor:
        return addCondition(target, entry.name, entry.form);
    case PaletteEntry::Kind::Behaviour:
        return addCall(target, entry.name);
    case PaletteEntry::Kind::Constant:
    case PaletteEntry::Kind::Variable:
        break;
    }
    const ItemPath path = m_model.pathOf(target);
    if (path.isValid() && path.isValue()) {
        const QModelIndex element = m_model.indexOf(path);
        return setText(element, entry.name) ? element : QModelIndex();
    }
    if (path.isValid() && (path.kind == ItemKind::Condition || path.kind == ItemKind::Call))
        return addValue(target, entry.name);
    return reject(tr("select a constraint, an argument, a condition or a call to put '%1' in").arg(entry.name));
}

std::expected<void, Diagnostics> BehaviourEdits::applyXml(const QString& text)
{
    auto parsed = BehaviourDocument::parse(text, m_model.document().fileName());
    if (!parsed)
        return std::unexpected(parsed.error());
    // Only layout changed: nothing to undo, but positions now refer to this text.
    if (m_model.adoptSourceText(text))
        return {};
    m_model.undoStack()->push(new ReplaceDocumentCommand(&m_model, std::move(*parsed), text));
    return {};
}

bool BehaviourEdits::rename(const ItemPath& path, const QString& name)
{
    const BehaviourDocument& doc = m_model.document();
    const QString old = doc.behaviours[path.behaviour].name;
    if (old == name)
        return true;
    // Calls of a uniquely named behaviour follow its rename.
    QList<ItemPath> callers;
    const bool unique = std::count_if(doc.behaviours.begin(), doc.behaviours.end(),
                                      [&old](const BehaviourDecl& b) { return b.name == old; }) == 1;
    for (qsizetype i = 0; unique && i < doc.behaviours.size(); ++i) {
        const auto& calls = doc.behaviours[i].calls;
        for (qsizetype k = 0; k < calls.size(); ++k) {
            if (calls[k].behaviour == old)
                callers << ItemPath{ItemKind::Call, static_cast<int>(i), static_cast<int>(k), -1};
        }
    }
    QUndoStack* stack = m_model.undoStack();
    using Attribute = BehaviourTreeModel::Attribute;
    if (callers.isEmpty()) {
        stack->push(new SetAttributeCommand(&m_model, path, Attribute::Name, name));
        return true;
    }
    stack->beginMacro(tr("Rename behaviour '%1' to '%2'").arg(old, name));
    stack->push(new SetAttributeCommand(&m_model, path, Attribute::Name, name));
    for (const ItemPath& caller : callers)
        stack->push(new SetAttributeCommand(&m_model, caller, Attribute::Behaviour, name));
    stack->endMacro();
    return true;
}

bool BehaviourEdits::setText(const QModelIndex& index, const QString& input)
{
    const ItemPath path = m_model.pathOf(index);
    if (!m_model.indexOf(path).isValid())
        return false;
    const QString text = input.trimmed();
    QString what;
    switch (path.kind) {
    case ItemKind::Behaviour:
        what = tr("a behaviour name");
        break;
    case ItemKind::Condition:
        what = tr("a sensor name");
        break;
    case ItemKind::Call:
        what = tr("the called behaviour");
        break;
    default:
        what = tr("a value (a number, a variable or a constant)");
        break;
    }
    if (const std::optional<QString> problem = textProblem(text, what)) {
        reject(*problem);
        return false;
    }
    using Attribute = BehaviourTreeModel::Attribute;
    QUndoStack* stack = m_model.undoStack();
    switch (path.kind) {
    case ItemKind::Behaviour:
        return rename(path, text);
    case ItemKind::Condition:
        if (m_model.attributeAt(path, Attribute::Sensor).toString() != text)
            stack->push(new SetAttributeCommand(&m_model, path, Attribute::Sensor, text));
        return true;
    case ItemKind::Call:
        if (m_model.attributeAt(path, Attribute::Behaviour).toString() != text)
            stack->push(new SetAttributeCommand(&m_model, path, Attribute::Behaviour, text));
        return true;
    case ItemKind::BehaviourArgument:
    case ItemKind::Constraint:
    case ItemKind::CallArgument:
        if (m_model.valueTextAt(path) != text)
            stack->push(new SetValueCommand(&m_model, path, text));
        return true;
    }
    return false;
}

bool BehaviourEdits::setNegate(const QModelIndex& index, bool negate)
{
    const ItemPath path = m_model.pathOf(index);
    if (path.kind != ItemKind::Condition || !m_model.indexOf(path).isValid())
        return false;
    if (m_model.attributeAt(path, BehaviourTreeModel::Attribute::Negate).toBool() != negate)
        m_model.undoStack()->push(new SetAttributeCommand(&m_model, path, BehaviourTreeModel::Attribute::Negate, negate));
    return true;
}

bool BehaviourEdits::setBehaviourType(const QModelIndex& index, const QString& input)
{
    const ItemPath path = m_model.pathOf(index);
    if (path.kind != ItemKind::Behaviour || !m_model.indexOf(path).isValid())
        return false;
    const QString type = input.trimmed();
    if (const std::optional<QString> problem = type.isEmpty() ? std::nullopt : textProblem(type, tr("a type"))) {
        reject(*problem);
        return false;
    }
    if (m_model.attributeAt(path, BehaviourTreeModel::Attribute::Type).toString() != type)
        m_model.undoStack()->push(new SetAttributeCommand(&m_model, path, BehaviourTreeModel::Attribute::Type, type));
    return true;
}

bool BehaviourEdits::setWeight(const QModelIndex& index, const QString& input)
{
    const ItemPath path = m_model.pathOf(index);
    if (!m_model.weightEditable(path))
        return false;
    const QString weight = input.trimmed();
    if (!weight.isEmpty()) {
        const std::optional<double> number = VarFile::parseNumber(weight);
        if (number ? !(*number >= 0) : !VarFile::isIdentifier(weight)) {
            reject(tr("a weight is a number of at least 0 or a variable name, not '%1'").arg(weight));
            return false;
        }
    }
    if (m_model.attributeAt(path, BehaviourTreeModel::Attribute::Weight).toString() != weight)
        m_model.undoStack()->push(new SetAttributeCommand(&m_model, path, BehaviourTreeModel::Attribute::Weight, weight));
    return true;
}

bool BehaviourEdits::canDrop(const QMimeData* data, Qt::DropAction action, int row, const QModelIndex& parent) const
{
    if (!data)
        return false;
    if (data->hasFormat(BehaviourTreeModel::behaviourMimeType())) {
        if (action != Qt::MoveAction || !decodeRow(data, m_model.rowCount()))
            return false;
        return !parent.isValid() || (m_model.kindOf(parent) == ItemKind::Behaviour && row < 0);
    }
    if (data->hasFormat(PaletteEntry::mimeType())) {
        const std::optional<PaletteEntry> entry = PaletteEntry::decode(data->data(PaletteEntry::mimeType()));
        if (!entry)
            return false;
        if (parent.isValid())
            return true;
        // Between top-level rows: sensors and behaviours go into the behaviour above.
        const bool needsBehaviour = entry->kind == PaletteEntry::Kind::Sensor || entry->kind == PaletteEntry::Kind::Behaviour;
        return needsBehaviour && row >= 0 && m_model.rowCount() > 0;
    }
    return false;
}

bool BehaviourEdits::drop(const QMimeData* data, Qt::DropAction action, int row, const QModelIndex& parent)
{
    if (!canDrop(data, action, row, parent))
        return false;
    if (data->hasFormat(BehaviourTreeModel::behaviourMimeType())) {
        const int from = *decodeRow(data, m_model.rowCount());
        int to = 0;
        if (parent.isValid()) {
            to = parent.row();
        } else {
            // `row` is the gap the row was dropped into; -1 = below the last one.
            const int before = row < 0 ? m_model.rowCount() : row;
            to = before > from ? before - 1 : before;
        }
        return from != to && moveBehaviour(from, to);
    }
    const PaletteEntry entry = *PaletteEntry::decode(data->data(PaletteEntry::mimeType()));
    const bool isValueEntry = entry.kind == PaletteEntry::Kind::Constant || entry.kind == PaletteEntry::Kind::Variable;
    const ItemPath owner = m_model.pathOf(parent);
    if (isValueEntry && row >= 0 && owner.isValid() && (owner.kind == ItemKind::Condition || owner.kind == ItemKind::Call)) {
        // Dropped into the gap before value `row`: insert it there.
        const ItemKind kind = owner.kind == ItemKind::Condition ? ItemKind::Constraint : ItemKind::CallArgument;
        return pushAddValue(ItemPath{kind, owner.behaviour, owner.child, row}, entry.name).isValid();
    }
    const QModelIndex target = parent.isValid()
        ? parent : m_model.index(std::clamp(row - 1, 0, m_model.rowCount() - 1), BehaviourTreeModel::ElementColumn);
    return insertPaletteEntry(entry, target).isValid();
}

} // namespace bebal
