#pragma once

#include "core/formats/behaviourdocument.h"
#include "core/formats/diagnostic.h"
#include "widgets/itempath.h"

#include <functional>
#include <memory>
#include <vector>

namespace bebal {

/// The identity of every item of a behaviour tree: a tree of nodes mirroring the structure of a
/// BehaviourDocument (behaviour → arguments, conditions → constraints, calls → arguments).
/// The document holds the data; a node only holds its place, so a QModelIndex's internal
/// pointer (and so a QPersistentModelIndex) stays valid while rows are inserted, removed or
/// moved above it. The owner keeps the tree and the document in step.
class ItemTree {
public:
    /// One item's place in the tree.
    struct Node {
        Node* parent = nullptr;
        std::vector<std::unique_ptr<Node>> children;
        Diagnostics diagnostics; ///< shown on this item (from the last validation)

        /// Index among the parent's children (0 for the root).
        [[nodiscard]] int row() const;
        /// 0 for the root, 1 for behaviours, 2 for arguments/conditions/calls, 3 for their values.
        [[nodiscard]] int depth() const;
        /// Inserts an empty child at `row` (0 … children.size()).
        Node* insertChild(int row);
        Node* appendChild() { return insertChild(static_cast<int>(children.size())); }
        void removeChild(int row) { children.erase(children.begin() + row); }
    };

    ItemTree();

    [[nodiscard]] Node* root() const { return m_root.get(); }
    /// Rebuilds every node for `document`; all previous Node pointers die.
    void rebuild(const BehaviourDocument& document);
    /// Gives `node` the children that `behaviour` (or `condition`, `call`) needs.
    static void fill(Node* node, const BehaviourDecl& behaviour);
    static void fill(Node* node, const ConditionDecl& condition);
    static void fill(Node* node, const CallDecl& call);
    /// Moves top-level node `from` to index `to`.
    void moveBehaviour(int from, int to);

    /// Where `node` is in `document` (the document this tree mirrors); invalid for the root.
    [[nodiscard]] static ItemPath pathOf(const Node* node, const BehaviourDocument& document);
    /// The node at `path`, or nullptr if the path addresses nothing in `document`.
    [[nodiscard]] Node* nodeAt(const ItemPath& path, const BehaviourDocument& document) const;
    /// Row under its behaviour node of a depth-2 item (or of the owner of a value):
    /// arguments first, then conditions, then calls.
    [[nodiscard]] static int rowInBehaviour(const ItemPath& path, const BehaviourDecl& behaviour);

    /// Calls `visit` with every node and the position of its element in `positioned`, a parse of
    /// the mirrored document's text (same structure); parts whose shape differs are skipped.
    void forEachPosition(const BehaviourDocument& positioned, const std::function<void(SourcePos, Node*)>& visit) const;
    /// Clears every node's diagnostics.
    void clearDiagnostics();

private:
    std::unique_ptr<Node> m_root;
};

} // namespace bebal
