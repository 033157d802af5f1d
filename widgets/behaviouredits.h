#pragma once

#include "core/formats/diagnostic.h"
#include "widgets/behaviourtreemodel.h"
#include "widgets/paletteentry.h"

#include <QCoreApplication>
#include <QModelIndex>
#include <expected>
#include <optional>

class QMimeData;

namespace bebal {

/// The user's edits of a behaviour tree (toolbar, palette, drag and drop, inline editing, XML
/// view). Each checks its input, then pushes one command (or one macro) on the model's undo
/// stack; a refused edit pushes nothing and emits BehaviourTreeModel::editRejected with a
/// message saying why. Owned by its BehaviourTreeModel (see BehaviourTreeModel::edits()).
class BehaviourEdits {
    Q_DECLARE_TR_FUNCTIONS(BehaviourEdits)

public:
    /// `model` owns this object.
    explicit BehaviourEdits(BehaviourTreeModel& model);

    // All return the new or changed item, or an invalid index when refused.

    /// New procedure "behaviour" (or "behaviour_N") after `current`'s behaviour, at the end if none.
    QModelIndex addBehaviour(const QModelIndex& current);
    /// New condition on `sensor` with the default constraints of form `form`, in `current`'s
    /// behaviour: after `current` if it is a condition or constraint, else last.
    QModelIndex addCondition(const QModelIndex& current, const QString& sensor, int form = 0);
    /// New call of `behaviour` with default arguments, in `current`'s behaviour: after `current`
    /// if it is a call or call argument, else last.
    QModelIndex addCall(const QModelIndex& current, const QString& behaviour);
    /// New constraint / argument under `current` (a condition, call or behaviour: last) or right
    /// after it (a value). Empty `text` = the default value of the argument at that position.
    QModelIndex addValue(const QModelIndex& current, const QString& text = {});
    /// Removes the item and everything under it.
    bool removeItem(const QModelIndex& index);
    /// Copies the item right after itself (a behaviour gets a unique "<name>_copy").
    QModelIndex duplicateItem(const QModelIndex& index);
    /// Moves behaviour `from` to index `to` (priority reorder).
    bool moveBehaviour(int from, int to);
    /// A palette entry activated for or dropped on `target`: a sensor adds a condition, a
    /// behaviour a call, a constant or variable replaces a value (or is added to a condition/call).
    QModelIndex insertPaletteEntry(const PaletteEntry& entry, const QModelIndex& target);
    /// Text from the XML source view: valid → the document is replaced by one "Edit XML"
    /// command (nothing is pushed if only layout changed; comments are content); invalid → nothing
    /// changes and the parse errors come back.
    std::expected<void, Diagnostics> applyXml(const QString& text);

    /// Sets the element column's text: a behaviour's name (its callers follow, in one macro),
    /// a condition's sensor, a call's behaviour or a value. Trimmed; refused if empty or not storable.
    bool setText(const QModelIndex& index, const QString& text);
    /// Sets a condition's `negate`.
    bool setNegate(const QModelIndex& index, bool negate);
    /// Sets a behaviour's `type` ("" or "custom").
    bool setBehaviourType(const QModelIndex& index, const QString& type);
    /// Sets a behaviour's blend `weight`: a number ≥ 0 or a variable name; empty = the default 1
    /// (the attribute is removed). Refused (with a message) for anything else.
    bool setWeight(const QModelIndex& index, const QString& weight);

    /// Drag and drop (BehaviourTreeModel forwards canDropMimeData / dropMimeData): a behaviour
    /// row moves between top-level rows or onto another behaviour; palette entries insert.
    [[nodiscard]] bool canDrop(const QMimeData* data, Qt::DropAction action, int row, const QModelIndex& parent) const;
    bool drop(const QMimeData* data, Qt::DropAction action, int row, const QModelIndex& parent);

    /// Why `text` cannot be stored as `what` (empty, or a character XML 1.0 cannot hold), or nullopt.
    [[nodiscard]] static std::optional<QString> textProblem(const QString& text, const QString& what);

private:
    QModelIndex reject(const QString& message);
    QModelIndex pushAddValue(const ItemPath& path, const QString& text);
    bool rename(const ItemPath& path, const QString& name);
    [[nodiscard]] QString uniqueBehaviourName(const QString& base) const;

    BehaviourTreeModel& m_model;
};

} // namespace bebal
