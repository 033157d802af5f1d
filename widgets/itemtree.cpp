#include "widgets/itemtree.h"

namespace bebal {

int ItemTree::Node::row() const
{
    if (!parent)
        return 0;
    for (size_t i = 0; i < parent->children.size(); ++i) {
        if (parent->children[i].get() == this)
            return static_cast<int>(i);
    }
    return -1;
}

int ItemTree::Node::depth() const
{
    int d = 0;
    for (const Node* n = this; n->parent; n = n->parent)
        ++d;
    return d;
}

ItemTree::Node* ItemTree::Node::insertChild(int row)
{
    auto node = std::make_unique<Node>();
    node->parent = this;
    Node* raw = node.get();
    children.insert(children.begin() + row, std::move(node));
    return raw;
}

ItemTree::ItemTree()
    : m_root(std::make_unique<Node>())
{
}

void ItemTree::rebuild(const BehaviourDocument& document)
{
    m_root = std::make_unique<Node>();
    for (const BehaviourDecl& b : document.behaviours)
        fill(m_root->appendChild(), b);
}

void ItemTree::fill(Node* node, const ConditionDecl& condition)
{
    for (qsizetype i = 0; i < condition.constraints.size(); ++i)
        node->appendChild();
}

void ItemTree::fill(Node* node, const CallDecl& call)
{
    for (qsizetype i = 0; i < call.arguments.size(); ++i)
        node->appendChild();
}

void ItemTree::fill(Node* node, const BehaviourDecl& behaviour)
{
    for (qsizetype i = 0; i < behaviour.arguments.size(); ++i)
        node->appendChild();
    for (const ConditionDecl& c : behaviour.conditions)
        fill(node->appendChild(), c);
    for (const CallDecl& c : behaviour.calls)
        fill(node->appendChild(), c);
}

void ItemTree::moveBehaviour(int from, int to)
{
    std::unique_ptr<Node> node = std::move(m_root->children[static_cast<size_t>(from)]);
    m_root->children.erase(m_root->children.begin() + from);
    m_root->children.insert(m_root->children.begin() + to, std::move(node));
}

ItemPath ItemTree::pathOf(const Node* node, const BehaviourDocument& document)
{
    ItemPath path;
    if (!node || !node->parent)
        return path;
    switch (node->depth()) {
    case 1:
        path.kind = ItemKind::Behaviour;
        path.behaviour = node->row();
        return path;
    case 2: {
        path.behaviour = node->parent->row();
        const BehaviourDecl& b = document.behaviours[path.behaviour];
        const int row = node->row();
        const int arguments = static_cast<int>(b.arguments.size());
        const int conditions = static_cast<int>(b.conditions.size());
        if (row < arguments) {
            path.kind = ItemKind::BehaviourArgument;
            path.child = row;
        } else if (row < arguments + conditions) {
            path.kind = ItemKind::Condition;
            path.child = row - arguments;
        } else {
            path.kind = ItemKind::Call;
            path.child = row - arguments - conditions;
        }
        return path;
    }
    default: {
        const ItemPath owner = pathOf(node->parent, document);
        path = owner;
        path.kind = owner.kind == ItemKind::Condition ? ItemKind::Constraint : ItemKind::CallArgument;
        path.value = node->row();
        return path;
    }
    }
}

int ItemTree::rowInBehaviour(const ItemPath& path, const BehaviourDecl& behaviour)
{
    switch (path.kind) {
    case ItemKind::BehaviourArgument:
        return path.child;
    case ItemKind::Condition:
    case ItemKind::Constraint:
        return static_cast<int>(behaviour.arguments.size()) + path.child;
    case ItemKind::Call:
    case ItemKind::CallArgument:
        return static_cast<int>(behaviour.arguments.size() + behaviour.conditions.size()) + path.child;
    case ItemKind::Behaviour:
        break;
    }
    return -1;
}

ItemTree::Node* ItemTree::nodeAt(const ItemPath& path, const BehaviourDocument& document) const
{
    if (!path.isValid() || path.behaviour >= document.behaviours.size()
        || path.behaviour >= static_cast<int>(m_root->children.size()))
        return nullptr;
    Node* bn = m_root->children[static_cast<size_t>(path.behaviour)].get();
    if (path.kind == ItemKind::Behaviour)
        return bn;
    const BehaviourDecl& b = document.behaviours[path.behaviour];
    qsizetype count = 0;
    switch (path.kind) {
    case ItemKind::BehaviourArgument:
        count = b.arguments.size();
        break;
    case ItemKind::Condition:
    case ItemKind::Constraint:
        count = b.conditions.size();
        break;
    case ItemKind::Call:
    case ItemKind::CallArgument:
        count = b.calls.size();
        break;
    case ItemKind::Behaviour:
        break;
    }
    if (path.child < 0 || path.child >= count)
        return nullptr;
    Node* owner = bn->children[static_cast<size_t>(rowInBehaviour(path, b))].get();
    if (path.kind != ItemKind::Constraint && path.kind != ItemKind::CallArgument)
        return owner;
    if (path.value < 0 || path.value >= static_cast<int>(owner->children.size()))
        return nullptr;
    return owner->children[static_cast<size_t>(path.value)].get();
}

void ItemTree::forEachPosition(const BehaviourDocument& positioned, const std::function<void(SourcePos, Node*)>& visit) const
{
    const auto values = [&visit](const QList<ValueRef>& list, const Node* owner) {
        for (qsizetype k = 0; k < list.size() && k < static_cast<qsizetype>(owner->children.size()); ++k)
            visit(list[k].pos, owner->children[static_cast<size_t>(k)].get());
    };
    const auto& behaviours = positioned.behaviours;
    for (qsizetype i = 0; i < behaviours.size() && i < static_cast<qsizetype>(m_root->children.size()); ++i) {
        const BehaviourDecl& b = behaviours[i];
        Node* bn = m_root->children[static_cast<size_t>(i)].get();
        visit(b.pos, bn);
        if (bn->children.size() != static_cast<size_t>(b.arguments.size() + b.conditions.size() + b.calls.size()))
            continue;
        size_t row = 0;
        for (const ValueRef& a : b.arguments)
            visit(a.pos, bn->children[row++].get());
        for (const ConditionDecl& c : b.conditions) {
            Node* cn = bn->children[row++].get();
            visit(c.pos, cn);
            values(c.constraints, cn);
        }
        for (const CallDecl& c : b.calls) {
            Node* cn = bn->children[row++].get();
            visit(c.pos, cn);
            values(c.arguments, cn);
        }
    }
}

void ItemTree::clearDiagnostics()
{
    const std::function<void(Node*)> clear = [&clear](Node* node) {
        node->diagnostics.clear();
        for (const auto& child : node->children)
            clear(child.get());
    };
    clear(m_root.get());
}

} // namespace bebal
