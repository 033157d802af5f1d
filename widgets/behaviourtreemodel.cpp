#include "widgets/behaviourtreemodel.h"

#include "core/control/registry.h"
#include "widgets/behaviouredits.h"
#include "widgets/itemtext.h"
#include "widgets/paletteentry.h"

#include <QApplication>
#include <QBrush>
#include <QColor>
#include <QHash>
#include <QIcon>
#include <QMimeData>
#include <QStyle>

#include <algorithm>
#include <functional>
#include <vector>

namespace bebal {

namespace {

quint64 positionKey(SourcePos pos)
{
    return (static_cast<quint64>(static_cast<quint32>(pos.line)) << 32) | static_cast<quint32>(pos.column);
}

QIcon severityIcon(Diagnostic::Severity severity)
{
    if (!qobject_cast<QApplication*>(QCoreApplication::instance()))
        return {};
    switch (severity) {
    case Diagnostic::Severity::Error:
        return QApplication::style()->standardIcon(QStyle::SP_MessageBoxCritical);
    case Diagnostic::Severity::Warning:
        return QApplication::style()->standardIcon(QStyle::SP_MessageBoxWarning);
    case Diagnostic::Severity::Note:
        break;
    }
    return QApplication::style()->standardIcon(QStyle::SP_MessageBoxInformation);
}

/// The worst severity (Error < Warning < Note in the enum).
Diagnostic::Severity worst(const Diagnostics& diagnostics)
{
    Diagnostic::Severity s = Diagnostic::Severity::Note;
    for (const Diagnostic& d : diagnostics)
        s = std::min(s, d.severity);
    return s;
}

/// The text as the document should keep it, or the canonical XML if it does not describe `document`.
QString matchingSource(const BehaviourDocument& document, const QString& text)
{
    const QString canonical = document.toXml();
    if (!text.isEmpty()) {
        const auto parsed = BehaviourDocument::parse(text, document.fileName());
        if (parsed && parsed->toXml() == canonical)
            return text;
    }
    return canonical;
}

} // namespace

BehaviourTreeModel::BehaviourTreeModel(std::shared_ptr<const Registry> registry, QUndoStack* undoStack, QObject* parent)
    : QAbstractItemModel(parent), m_catalog(std::move(registry)), m_undoStack(undoStack),
      m_edits(std::make_unique<BehaviourEdits>(*this))
{
    Q_ASSERT(m_undoStack);
    m_sourceText = m_document.toXml();
    m_savedXml = m_sourceText;
    m_validateTimer.setSingleShot(true);
    m_validateTimer.setInterval(kValidationDelayMs);
    connect(&m_validateTimer, &QTimer::timeout, this, &BehaviourTreeModel::validateNow);
}

BehaviourTreeModel::~BehaviourTreeModel() = default;

// ----- document -------------------------------------------------------------------------------

void BehaviourTreeModel::setDocument(BehaviourDocument document, const QString& sourceText)
{
    replaceDocument(document, sourceText);
    m_savedXml = m_document.toXml();
    updateModified();
    validateNow();
}

bool BehaviourTreeModel::isModified() const
{
    return m_modified;
}

void BehaviourTreeModel::markSaved()
{
    m_savedXml = m_document.toXml();
    updateModified();
}

void BehaviourTreeModel::setVariables(VarFile variables)
{
    m_variables = std::move(variables);
    m_hasVariables = true;
    m_validateTimer.start();
    Q_EMIT symbolsChanged();
}

void BehaviourTreeModel::setValidatorOptions(Validator::Options options)
{
    m_options = std::move(options);
    m_validateTimer.start();
    Q_EMIT symbolsChanged();
}

void BehaviourTreeModel::setWorld(RunBinding world)
{
    Q_ASSERT(world.scene);
    m_world = std::move(world);
    m_validateTimer.start();
}

void BehaviourTreeModel::clearWorld()
{
    m_world.reset();
    m_validateTimer.start();
}

void BehaviourTreeModel::replaceDocument(const BehaviourDocument& document, const QString& sourceText)
{
    const QString text = matchingSource(document, sourceText);
    beginResetModel();
    m_document = document;
    m_tree.rebuild(m_document);
    endResetModel();
    documentChanged(text);
}

void BehaviourTreeModel::documentChanged(const QString& sourceText)
{
    m_sourceText = sourceText.isEmpty() ? m_document.toXml() : sourceText;
    refreshAll();
    m_validateTimer.start();
    QStringList names;
    for (const BehaviourDecl& b : m_document.behaviours)
        names << b.name;
    const bool namesChanged = names != m_behaviourNames;
    m_behaviourNames = names;
    Q_EMIT sourceTextChanged();
    Q_EMIT changed();
    updateModified();
    if (namesChanged)
        Q_EMIT symbolsChanged();
}

void BehaviourTreeModel::updateModified()
{
    const bool modified = m_document.toXml() != m_savedXml;
    if (modified == m_modified)
        return;
    m_modified = modified;
    Q_EMIT modifiedChanged(modified);
}

void BehaviourTreeModel::refreshAll()
{
    refreshChildren(m_tree.root());
}

void BehaviourTreeModel::refreshChildren(const Node* node)
{
    if (node->children.empty())
        return;
    const QModelIndex parent = indexOfNode(node);
    const int last = static_cast<int>(node->children.size()) - 1;
    Q_EMIT dataChanged(index(0, ElementColumn, parent), index(last, DetailColumn, parent));
    for (const auto& child : node->children)
        refreshChildren(child.get());
}

// ----- validation ---------------------------------------------------------------------------

void BehaviourTreeModel::validateNow()
{
    m_validateTimer.stop();
    // m_sourceText always parses to m_document (setDocument and replaceDocument check it), so
    // the fresh positions line up with the nodes one to one.
    const auto parsed = BehaviourDocument::parse(m_sourceText, m_document.fileName());
    const BehaviourDocument& positioned = parsed ? *parsed : m_document;
    const Validator validator(m_catalog.sharedRegistry(), m_options);
    Diagnostics diagnostics = validator.check(positioned, variablesOrNull());
    if (!parsed)
        diagnostics = parsed.error() + diagnostics;
    if (m_world && !hasErrors(diagnostics)) {
        // What only the world can tell, with the messages `bebal run` gives; the compiler's
        // own diagnostics are already listed.
        auto compiled = compileSetup(positioned, variablesOrNull(), *m_world, m_catalog.sharedRegistry());
        if (!compiled)
            for (const Diagnostic& d : compiled.error())
                if (d.file == positioned.fileName() && !diagnostics.contains(d))
                    diagnostics << d;
    }

    QHash<quint64, Node*> byPosition;
    QHash<int, Node*> byLine;
    const auto note = [&](SourcePos pos, Node* node) {
        if (pos.line <= 0)
            return;
        byPosition.insert(positionKey(pos), node);
        if (!byLine.contains(pos.line))
            byLine.insert(pos.line, node);
    };
    m_tree.forEachPosition(positioned, note);
    m_tree.clearDiagnostics();
    m_diagnostics = diagnostics;
    m_diagnosticItems.clear();
    for (const Diagnostic& d : m_diagnostics) {
        Node* node = byPosition.value(positionKey(SourcePos{d.line, d.column}), nullptr);
        if (!node)
            node = byLine.value(d.line, nullptr);
        if (node)
            node->diagnostics << d;
        m_diagnosticItems << QPersistentModelIndex(node ? indexOfNode(node) : QModelIndex());
    }
    refreshAll();
    Q_EMIT diagnosticsChanged();
}

QModelIndex BehaviourTreeModel::indexForDiagnostic(int i) const
{
    if (i < 0 || i >= m_diagnosticItems.size())
        return {};
    return m_diagnosticItems[i];
}

// ----- addressing ---------------------------------------------------------------------------

BehaviourTreeModel::Node* BehaviourTreeModel::nodeOf(const QModelIndex& index) const
{
    if (!index.isValid())
        return m_tree.root();
    return static_cast<Node*>(index.internalPointer());
}

ItemPath BehaviourTreeModel::pathOfNode(const Node* node) const
{
    return ItemTree::pathOf(node, m_document);
}

ItemPath BehaviourTreeModel::pathOf(const QModelIndex& index) const
{
    if (!index.isValid() || index.model() != this)
        return {};
    return pathOfNode(nodeOf(index));
}

BehaviourTreeModel::Node* BehaviourTreeModel::nodeAt(const ItemPath& path) const
{
    return m_tree.nodeAt(path, m_document);
}

QModelIndex BehaviourTreeModel::indexOfNode(const Node* node, int column) const
{
    if (!node || !node->parent)
        return {};
    return createIndex(node->row(), column, const_cast<Node*>(node));
}

QModelIndex BehaviourTreeModel::indexOf(const ItemPath& path, int column) const
{
    return indexOfNode(nodeAt(path), column);
}

QList<ValueRef>* BehaviourTreeModel::valueList(const ItemPath& path)
{
    return const_cast<QList<ValueRef>*>(std::as_const(*this).valueList(path));
}

const QList<ValueRef>* BehaviourTreeModel::valueList(const ItemPath& path) const
{
    if (!path.isValid() || path.behaviour >= m_document.behaviours.size())
        return nullptr;
    const BehaviourDecl& b = m_document.behaviours[path.behaviour];
    switch (path.kind) {
    case ItemKind::BehaviourArgument:
        return &b.arguments;
    case ItemKind::Constraint:
        return path.child >= 0 && path.child < b.conditions.size() ? &b.conditions[path.child].constraints : nullptr;
    case ItemKind::CallArgument:
        return path.child >= 0 && path.child < b.calls.size() ? &b.calls[path.child].arguments : nullptr;
    default:
        break;
    }
    return nullptr;
}

QModelIndex BehaviourTreeModel::valueParentIndex(const ItemPath& path) const
{
    ItemPath owner = path;
    owner.value = -1;
    switch (path.kind) {
    case ItemKind::BehaviourArgument:
        owner.kind = ItemKind::Behaviour;
        owner.child = -1;
        break;
    case ItemKind::Constraint:
        owner.kind = ItemKind::Condition;
        break;
    case ItemKind::CallArgument:
        owner.kind = ItemKind::Call;
        break;
    default:
        return {};
    }
    return indexOf(owner);
}

std::optional<ArgSpec> BehaviourTreeModel::argSpec(const QModelIndex& index) const
{
    const ItemPath path = pathOf(index);
    if (!nodeAt(path))
        return std::nullopt;
    return ItemText(m_catalog, m_document, variablesOrNull()).argSpec(path);
}

QStringList BehaviourTreeModel::completions(const QModelIndex& index) const
{
    const ItemPath path = pathOf(index);
    if (!nodeAt(path))
        return {};
    switch (path.kind) {
    case ItemKind::Condition:
        return m_catalog.registry().sensorNames();
    case ItemKind::Call: {
        QStringList names = m_catalog.registry().behaviourNames();
        for (const BehaviourDecl& b : m_document.behaviours) {
            if (!names.contains(b.name))
                names << b.name;
        }
        return names;
    }
    case ItemKind::Behaviour:
        return {};
    default:
        break;
    }
    if (const std::optional<ArgSpec> spec = argSpec(index))
        return m_catalog.completions(*spec, variablesOrNull(), m_options);
    // Unknown target: anything a value may name.
    QStringList all = m_variables.names();
    all << m_catalog.registry().constantNames();
    return all;
}

// ----- mutators -------------------------------------------------------------------------------

bool BehaviourTreeModel::insertBehaviourAt(int row, const BehaviourDecl& behaviour)
{
    if (row < 0 || row > m_document.behaviours.size())
        return false;
    beginInsertRows({}, row, row);
    m_document.behaviours.insert(row, behaviour);
    ItemTree::fill(m_tree.root()->insertChild(row), behaviour);
    endInsertRows();
    documentChanged();
    return true;
}

std::optional<BehaviourDecl> BehaviourTreeModel::takeBehaviourAt(int row)
{
    if (row < 0 || row >= m_document.behaviours.size())
        return std::nullopt;
    beginRemoveRows({}, row, row);
    BehaviourDecl taken = m_document.behaviours.takeAt(row);
    m_tree.root()->removeChild(row);
    endRemoveRows();
    documentChanged();
    return taken;
}

bool BehaviourTreeModel::moveBehaviourTo(int from, int to)
{
    const int n = static_cast<int>(m_document.behaviours.size());
    if (from < 0 || from >= n || to < 0 || to >= n || from == to)
        return false;
    if (!beginMoveRows({}, from, from, {}, to > from ? to + 1 : to))
        return false;
    m_document.behaviours.move(from, to);
    m_tree.moveBehaviour(from, to);
    endMoveRows();
    documentChanged();
    return true;
}

bool BehaviourTreeModel::insertConditionAt(int behaviour, int index, const ConditionDecl& condition)
{
    if (behaviour < 0 || behaviour >= m_document.behaviours.size())
        return false;
    BehaviourDecl& b = m_document.behaviours[behaviour];
    if (index < 0 || index > b.conditions.size())
        return false;
    const int row = static_cast<int>(b.arguments.size()) + index;
    beginInsertRows(this->index(behaviour, 0), row, row);
    b.conditions.insert(index, condition);
    ItemTree::fill(m_tree.root()->children[static_cast<size_t>(behaviour)]->insertChild(row), condition);
    endInsertRows();
    documentChanged();
    return true;
}

std::optional<ConditionDecl> BehaviourTreeModel::takeConditionAt(int behaviour, int index)
{
    if (behaviour < 0 || behaviour >= m_document.behaviours.size())
        return std::nullopt;
    BehaviourDecl& b = m_document.behaviours[behaviour];
    if (index < 0 || index >= b.conditions.size())
        return std::nullopt;
    const int row = static_cast<int>(b.arguments.size()) + index;
    beginRemoveRows(this->index(behaviour, 0), row, row);
    ConditionDecl taken = b.conditions.takeAt(index);
    m_tree.root()->children[static_cast<size_t>(behaviour)]->removeChild(row);
    endRemoveRows();
    documentChanged();
    return taken;
}

bool BehaviourTreeModel::insertCallAt(int behaviour, int index, const CallDecl& call)
{
    if (behaviour < 0 || behaviour >= m_document.behaviours.size())
        return false;
    BehaviourDecl& b = m_document.behaviours[behaviour];
    if (index < 0 || index > b.calls.size())
        return false;
    const int row = static_cast<int>(b.arguments.size() + b.conditions.size()) + index;
    beginInsertRows(this->index(behaviour, 0), row, row);
    b.calls.insert(index, call);
    ItemTree::fill(m_tree.root()->children[static_cast<size_t>(behaviour)]->insertChild(row), call);
    endInsertRows();
    documentChanged();
    return true;
}

std::optional<CallDecl> BehaviourTreeModel::takeCallAt(int behaviour, int index)
{
    if (behaviour < 0 || behaviour >= m_document.behaviours.size())
        return std::nullopt;
    BehaviourDecl& b = m_document.behaviours[behaviour];
    if (index < 0 || index >= b.calls.size())
        return std::nullopt;
    const int row = static_cast<int>(b.arguments.size() + b.conditions.size()) + index;
    beginRemoveRows(this->index(behaviour, 0), row, row);
    CallDecl taken = b.calls.takeAt(index);
    m_tree.root()->children[static_cast<size_t>(behaviour)]->removeChild(row);
    endRemoveRows();
    documentChanged();
    return taken;
}

bool BehaviourTreeModel::insertValueAt(const ItemPath& path, const ValueRef& value)
{
    QList<ValueRef>* list = valueList(path);
    const int position = valuePosition(path);
    if (!list || position < 0 || position > list->size())
        return false;
    const QModelIndex parent = valueParentIndex(path);
    beginInsertRows(parent, position, position);
    list->insert(position, ValueRef{value.text, {}, value.comments});
    nodeOf(parent)->insertChild(position);
    endInsertRows();
    documentChanged();
    return true;
}

std::optional<ValueRef> BehaviourTreeModel::takeValueAt(const ItemPath& path)
{
    QList<ValueRef>* list = valueList(path);
    const int position = valuePosition(path);
    if (!list || position < 0 || position >= list->size())
        return std::nullopt;
    const QModelIndex parent = valueParentIndex(path);
    beginRemoveRows(parent, position, position);
    ValueRef taken = list->takeAt(position);
    taken.pos = {};
    nodeOf(parent)->removeChild(position);
    endRemoveRows();
    documentChanged();
    return taken;
}

std::optional<QString> BehaviourTreeModel::valueTextAt(const ItemPath& path) const
{
    const std::optional<ValueRef> value = valueAt(path);
    return value ? std::optional<QString>(value->text) : std::nullopt;
}

std::optional<ValueRef> BehaviourTreeModel::valueAt(const ItemPath& path) const
{
    const QList<ValueRef>* list = valueList(path);
    const int position = valuePosition(path);
    if (!list || position < 0 || position >= list->size())
        return std::nullopt;
    return list->at(position);
}

bool BehaviourTreeModel::setValueTextAt(const ItemPath& path, const QString& text)
{
    QList<ValueRef>* list = valueList(path);
    const int position = valuePosition(path);
    if (!list || position < 0 || position >= list->size())
        return false;
    (*list)[position].text = text;
    documentChanged();
    return true;
}

QVariant BehaviourTreeModel::attributeAt(const ItemPath& path, Attribute attribute) const
{
    if (!nodeAt(path))
        return {};
    const BehaviourDecl& b = m_document.behaviours[path.behaviour];
    switch (attribute) {
    case Attribute::Name:
        return b.name;
    case Attribute::Type:
        return b.type;
    case Attribute::Sensor:
        return path.kind == ItemKind::Condition ? QVariant(b.conditions[path.child].type) : QVariant();
    case Attribute::Negate:
        return path.kind == ItemKind::Condition ? QVariant(b.conditions[path.child].negate) : QVariant();
    case Attribute::Behaviour:
        return path.kind == ItemKind::Call ? QVariant(b.calls[path.child].behaviour) : QVariant();
    case Attribute::Weight:
        return path.kind == ItemKind::Behaviour ? QVariant(b.weight.text) : QVariant();
    }
    return {};
}

bool BehaviourTreeModel::weightEditable(const ItemPath& path) const
{
    return path.kind == ItemKind::Behaviour && nodeAt(path) && m_document.arbiter.trimmed() == QStringLiteral("blend")
           && m_document.behaviours[path.behaviour].isCandidate();
}

bool BehaviourTreeModel::setAttributeAt(const ItemPath& path, Attribute attribute, const QVariant& value)
{
    if (!nodeAt(path))
        return false;
    BehaviourDecl& b = m_document.behaviours[path.behaviour];
    switch (attribute) {
    case Attribute::Name:
        b.name = value.toString();
        break;
    case Attribute::Type:
        b.type = value.toString();
        break;
    case Attribute::Sensor:
        if (path.kind != ItemKind::Condition)
            return false;
        b.conditions[path.child].type = value.toString();
        break;
    case Attribute::Negate:
        if (path.kind != ItemKind::Condition)
            return false;
        b.conditions[path.child].negate = value.toBool();
        break;
    case Attribute::Behaviour:
        if (path.kind != ItemKind::Call)
            return false;
        b.calls[path.child].behaviour = value.toString();
        break;
    case Attribute::Weight:
        if (path.kind != ItemKind::Behaviour)
            return false;
        b.weight.text = value.toString();
        break;
    }
    documentChanged();
    return true;
}

bool BehaviourTreeModel::adoptSourceText(const QString& text)
{
    const auto parsed = BehaviourDocument::parse(text, m_document.fileName());
    if (!parsed || parsed->toXml() != m_document.toXml())
        return false;
    if (text != m_sourceText) {
        m_sourceText = text;
        m_validateTimer.start();
        Q_EMIT sourceTextChanged();
    }
    return true;
}

// ----- QAbstractItemModel ---------------------------------------------------------------------

QModelIndex BehaviourTreeModel::index(int row, int column, const QModelIndex& parent) const
{
    if (column < 0 || column >= ColumnCount || row < 0 || (parent.isValid() && parent.column() != ElementColumn))
        return {};
    const Node* owner = nodeOf(parent);
    if (row >= static_cast<int>(owner->children.size()))
        return {};
    return createIndex(row, column, owner->children[static_cast<size_t>(row)].get());
}

QModelIndex BehaviourTreeModel::parent(const QModelIndex& child) const
{
    if (!child.isValid())
        return {};
    const Node* node = nodeOf(child);
    if (!node->parent || node->parent == m_tree.root())
        return {};
    return indexOfNode(node->parent);
}

int BehaviourTreeModel::rowCount(const QModelIndex& parent) const
{
    if (parent.isValid() && parent.column() != ElementColumn)
        return 0;
    return static_cast<int>(nodeOf(parent)->children.size());
}

int BehaviourTreeModel::columnCount(const QModelIndex&) const
{
    return ColumnCount;
}

QVariant BehaviourTreeModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.model() != this)
        return {};
    const Node* node = nodeOf(index);
    const ItemPath path = pathOfNode(node);
    if (!path.isValid())
        return {};
    const bool element = index.column() == ElementColumn;
    switch (role) {
    case Qt::DisplayRole:
        return element ? ItemText(m_catalog, m_document, variablesOrNull()).display(path)
                       : ItemText(m_catalog, m_document, variablesOrNull()).detail(path);
    case Qt::EditRole:
        if (!element)
            return weightEditable(path) ? QVariant(attributeAt(path, Attribute::Weight).toString().isEmpty()
                                                       ? QStringLiteral("1")
                                                       : attributeAt(path, Attribute::Weight).toString())
                                        : QVariant();
        switch (path.kind) {
        case ItemKind::Behaviour:
            return attributeAt(path, Attribute::Name);
        case ItemKind::Condition:
            return attributeAt(path, Attribute::Sensor);
        case ItemKind::Call:
            return attributeAt(path, Attribute::Behaviour);
        default:
            return valueTextAt(path).value_or(QString());
        }
    case Qt::ToolTipRole: {
        if (node->diagnostics.isEmpty()) {
            const QString text = ItemText(m_catalog, m_document, variablesOrNull()).description(path);
            return text.isEmpty() ? QVariant() : QVariant(text);
        }
        QStringList lines;
        for (const Diagnostic& d : node->diagnostics)
            lines << (d.severity == Diagnostic::Severity::Warning ? tr("warning: %1").arg(d.message) : d.message);
        return lines.join(u'\n');
    }
    case Qt::DecorationRole:
        if (element && !node->diagnostics.isEmpty()) {
            const QIcon icon = severityIcon(worst(node->diagnostics));
            return icon.isNull() ? QVariant() : QVariant::fromValue(icon);
        }
        return {};
    case Qt::ForegroundRole:
        if (node->diagnostics.isEmpty())
            return {};
        return QVariant::fromValue(QBrush(worst(node->diagnostics) == Diagnostic::Severity::Error ? QColor(0xC0, 0x1C, 0x28)
                                                                                                  : QColor(0xB3, 0x5C, 0x00)));
    case KindRole:
        return static_cast<int>(path.kind);
    case DiagnosticsRole: {
        QStringList messages;
        for (const Diagnostic& d : node->diagnostics)
            messages << d.message;
        return messages;
    }
    case SeverityRole:
        return node->diagnostics.isEmpty() ? -1 : static_cast<int>(worst(node->diagnostics));
    case NegateRole:
        return path.kind == ItemKind::Condition ? attributeAt(path, Attribute::Negate) : QVariant();
    case BehaviourTypeRole:
        return path.kind == ItemKind::Behaviour ? attributeAt(path, Attribute::Type) : QVariant();
    default:
        break;
    }
    return {};
}

bool BehaviourTreeModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    if (!index.isValid() || index.model() != this)
        return false;
    switch (role) {
    case NegateRole:
        return m_edits->setNegate(index, value.toBool());
    case BehaviourTypeRole:
        return m_edits->setBehaviourType(index, value.toString());
    case Qt::EditRole:
        if (index.column() == DetailColumn)
            return m_edits->setWeight(index, value.toString());
        return index.column() == ElementColumn && m_edits->setText(index, value.toString());
    default:
        break;
    }
    return false;
}

QVariant BehaviourTreeModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case ElementColumn:
        return tr("Element");
    case DetailColumn:
        return tr("Detail");
    default:
        break;
    }
    return {};
}

Qt::ItemFlags BehaviourTreeModel::flags(const QModelIndex& index) const
{
    if (!index.isValid())
        return Qt::ItemIsDropEnabled;
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsDropEnabled;
    if (index.column() == ElementColumn || (index.column() == DetailColumn && weightEditable(pathOf(index))))
        f |= Qt::ItemIsEditable;
    if (kindOf(index) == ItemKind::Behaviour)
        f |= Qt::ItemIsDragEnabled;
    return f;
}

Qt::DropActions BehaviourTreeModel::supportedDropActions() const
{
    return Qt::MoveAction | Qt::CopyAction;
}

Qt::DropActions BehaviourTreeModel::supportedDragActions() const
{
    return Qt::MoveAction;
}

QString BehaviourTreeModel::behaviourMimeType()
{
    return QStringLiteral("application/x-bebal-behaviour-row");
}

QStringList BehaviourTreeModel::mimeTypes() const
{
    return {behaviourMimeType(), PaletteEntry::mimeType()};
}

QMimeData* BehaviourTreeModel::mimeData(const QModelIndexList& indexes) const
{
    for (const QModelIndex& i : indexes) {
        if (kindOf(i) == ItemKind::Behaviour && i.isValid()) {
            auto* mime = new QMimeData;
            mime->setData(behaviourMimeType(), QByteArray::number(i.row()));
            return mime;
        }
    }
    return nullptr;
}

bool BehaviourTreeModel::canDropMimeData(const QMimeData* data, Qt::DropAction action, int row, int, const QModelIndex& parent) const
{
    return m_edits->canDrop(data, action, row, parent);
}

bool BehaviourTreeModel::dropMimeData(const QMimeData* data, Qt::DropAction action, int row, int, const QModelIndex& parent)
{
    return m_edits->drop(data, action, row, parent);
}

} // namespace bebal
