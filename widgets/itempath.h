#pragma once

namespace bebal {

/// What an item of the behaviour tree stands for.
enum class ItemKind {
    Behaviour,         ///< `<Behaviour>`, a top-level row; row order = priority
    BehaviourArgument, ///< `<Argument>` directly under a (custom) behaviour
    Condition,         ///< `<Condition>`
    Constraint,        ///< `<Constraint>` of a condition
    Call,              ///< `<Call>`
    CallArgument,      ///< `<Argument>` of a call
};

/// Address of an item in the document, by indices (valid until the next structural edit).
struct ItemPath {
    ItemKind kind = ItemKind::Behaviour;
    int behaviour = -1; ///< index in BehaviourDocument::behaviours; -1 = no item
    int child = -1;     ///< index in the behaviour's arguments, conditions or calls (by kind)
    int value = -1;     ///< index in the condition's constraints or the call's arguments
    [[nodiscard]] bool isValid() const { return behaviour >= 0; }
    [[nodiscard]] bool isValue() const
    { return kind == ItemKind::BehaviourArgument || kind == ItemKind::Constraint || kind == ItemKind::CallArgument; }
    friend bool operator==(const ItemPath&, const ItemPath&) = default;
};

/// Index of a value in its list: the child index for behaviour arguments, else `value`.
[[nodiscard]] inline int valuePosition(const ItemPath& path)
{
    return path.kind == ItemKind::BehaviourArgument ? path.child : path.value;
}

} // namespace bebal
