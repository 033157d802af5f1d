#pragma once

#include "core/control/validator.h"
#include "core/experiment/setup.h"
#include "core/formats/behaviourdocument.h"
#include "core/formats/diagnostic.h"
#include "core/formats/varfile.h"
#include "widgets/itempath.h"
#include "widgets/itemtree.h"
#include "widgets/symbolcatalog.h"

#include <QAbstractItemModel>
#include <QPersistentModelIndex>
#include <QTimer>
#include <memory>
#include <optional>

class QUndoStack;

namespace bebal {

class BehaviourEdits;
class Registry;

/// The behaviour priority list as a tree model over a BehaviourDocument (SPEC §11):
/// behaviour → arguments, conditions → constraints, calls → arguments. Two columns: the
/// element (name, sensor, called behaviour or value; editable) and a detail (priority, the
/// argument's name and unit). A number that stands for a constant shows the constant's name
/// (`7 (SONAR_DIRECTION_NW)`) in Qt::DisplayRole; Qt::EditRole is always the file's text. Every user edit (edits(), setData(), drops) goes through the
/// QUndoStack given to the constructor; the document is validated 150 ms after each change
/// and every diagnostic is shown on the item whose element it points to (icon, red text,
/// tooltip).
/// Lives on the GUI thread.
class BehaviourTreeModel : public QAbstractItemModel {
    Q_OBJECT

public:
    enum Column { ElementColumn, DetailColumn, ColumnCount };
    enum Role {
        KindRole = Qt::UserRole + 1, ///< int(ItemKind)
        DiagnosticsRole,             ///< QStringList: messages of the diagnostics on this item
        SeverityRole,                ///< int: -1 none, else int(Diagnostic::Severity) of the worst one
        NegateRole,                  ///< bool, conditions only (editable)
        BehaviourTypeRole,           ///< QString, behaviours only: "" or "custom" (editable)
    };
    /// An attribute that SetAttributeCommand changes.
    enum class Attribute {
        Name,      ///< Behaviour@name (QString)
        Type,      ///< Behaviour@type (QString, "" or "custom")
        Sensor,    ///< Condition@type (QString)
        Behaviour, ///< Call@behaviour (QString)
        Negate,    ///< Condition@negate (bool)
        Weight,    ///< Behaviour@weight (QString: a number or a variable, "" = not written = 1)
    };
    /// Pause after the last change before the document is validated again.
    static constexpr int kValidationDelayMs = 150;

    /// `registry` is shared read-only; `undoStack` (not owned, must outlive the model) receives every edit.
    BehaviourTreeModel(std::shared_ptr<const Registry> registry, QUndoStack* undoStack, QObject* parent = nullptr);
    ~BehaviourTreeModel() override;

    // ----- the document -------------------------------------------------------------------

    [[nodiscard]] const BehaviourDocument& document() const { return m_document; }
    /// Replaces the document (not undoable: clear the undo stack when loading) and marks it saved.
    /// `sourceText` is the text it was parsed from (diagnostics then point into it, as `bebal
    /// validate` reports them); empty or not matching the document = the canonical toXml().
    /// Validates at once.
    void setDocument(BehaviourDocument document, const QString& sourceText = {});
    /// The text the current diagnostics' lines refer to: the loaded or typed XML until the first
    /// edit in the tree, then the canonical toXml().
    [[nodiscard]] const QString& sourceText() const { return m_sourceText; }
    /// True if the document differs from the one last loaded or marked saved.
    [[nodiscard]] bool isModified() const;
    /// Call after saving document(): the current state becomes the unmodified one.
    void markSaved();
    /// The variables values may refer to (copied; validation and completion use them).
    void setVariables(VarFile variables);
    [[nodiscard]] const VarFile& variables() const { return m_variables; }
    /// &variables() once setVariables() was called, else nullptr (values then cannot name variables).
    [[nodiscard]] const VarFile* variablesOrNull() const { return m_hasVariables ? &m_variables : nullptr; }
    /// Zones of the world etc.; revalidates.
    void setValidatorOptions(Validator::Options options);
    [[nodiscard]] const Validator::Options& validatorOptions() const { return m_options; }
    /// The world the document runs in (scene and .cfg, as compileSetup() takes them; the scene
    /// must be set). Once the document alone is valid, each validation also reports what
    /// compileSetup() finds in it — a `<Robot>` the world lacks, a condition on a device a
    /// robot does not carry (core/experiment/devicecheck) — on the items they point to. Revalidates.
    void setWorld(RunBinding world);
    /// Validation checks the document alone again.
    void clearWorld();
    [[nodiscard]] const std::optional<RunBinding>& world() const { return m_world; }
    [[nodiscard]] QUndoStack* undoStack() const { return m_undoStack; }
    [[nodiscard]] const SymbolCatalog& catalog() const { return m_catalog; }

    // ----- validation ---------------------------------------------------------------------

    /// Diagnostics of the last validation (Validator::check), in the validator's order.
    [[nodiscard]] const Diagnostics& diagnostics() const { return m_diagnostics; }
    /// The item diagnostic `i` is shown on, or an invalid index (robots, whole file, item removed since).
    [[nodiscard]] QModelIndex indexForDiagnostic(int i) const;
    /// Validates now instead of after the pause (tests, before saving).
    void validateNow();

    // ----- addressing ---------------------------------------------------------------------

    [[nodiscard]] ItemPath pathOf(const QModelIndex& index) const;
    [[nodiscard]] QModelIndex indexOf(const ItemPath& path, int column = ElementColumn) const;
    [[nodiscard]] ItemKind kindOf(const QModelIndex& index) const { return pathOf(index).kind; }
    /// What a value item stands for (from the registry), if known.
    [[nodiscard]] std::optional<ArgSpec> argSpec(const QModelIndex& index) const;
    /// Symbols valid for the item: values → its ArgSpec's constants/variables, condition →
    /// sensor names, call → behaviour names (registry and document), behaviour → none.
    [[nodiscard]] QStringList completions(const QModelIndex& index) const;

    // ----- editing -----------------------------------------------------------------------

    /// The user-level edits (add, remove, duplicate, move, palette, XML): each pushes one undo
    /// command and refuses bad input with editRejected(). setData() and drops go through it too.
    [[nodiscard]] BehaviourEdits& edits() const { return *m_edits; }

    // ----- mutators for the edit commands (no undo, bounds-checked, false = nothing done) ----

    bool insertBehaviourAt(int row, const BehaviourDecl& behaviour);
    std::optional<BehaviourDecl> takeBehaviourAt(int row);
    bool moveBehaviourTo(int from, int to);
    bool insertConditionAt(int behaviour, int index, const ConditionDecl& condition);
    std::optional<ConditionDecl> takeConditionAt(int behaviour, int index);
    bool insertCallAt(int behaviour, int index, const CallDecl& call);
    std::optional<CallDecl> takeCallAt(int behaviour, int index);
    /// Inserts a value at `path` (a value path: its child/value index is the position).
    bool insertValueAt(const ItemPath& path, const QString& text) { return insertValueAt(path, ValueRef{text, {}}); }
    /// The same with the value's comments (undoing a removal).
    bool insertValueAt(const ItemPath& path, const ValueRef& value);
    /// Removes the value at `path`; returns it with its comments.
    std::optional<ValueRef> takeValueAt(const ItemPath& path);
    [[nodiscard]] std::optional<ValueRef> valueAt(const ItemPath& path) const;
    bool setValueTextAt(const ItemPath& path, const QString& text);
    [[nodiscard]] std::optional<QString> valueTextAt(const ItemPath& path) const;
    bool setAttributeAt(const ItemPath& path, Attribute attribute, const QVariant& value);
    /// Under arbiter="blend", a candidate behaviour's weight is edited in the Detail column.
    [[nodiscard]] bool weightEditable(const ItemPath& path) const;
    [[nodiscard]] QVariant attributeAt(const ItemPath& path, Attribute attribute) const;
    /// Replaces the whole document (the "Edit XML" command); `sourceText` as in setDocument().
    void replaceDocument(const BehaviourDocument& document, const QString& sourceText);
    /// Takes `text` as sourceText() if it describes the current document (layout changed only:
    /// comments are part of the document); false (nothing done) otherwise.
    bool adoptSourceText(const QString& text);

    // ----- QAbstractItemModel -------------------------------------------------------------

    [[nodiscard]] QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    [[nodiscard]] QModelIndex parent(const QModelIndex& child) const override;
    [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    [[nodiscard]] Qt::ItemFlags flags(const QModelIndex& index) const override;
    [[nodiscard]] Qt::DropActions supportedDropActions() const override;
    [[nodiscard]] Qt::DropActions supportedDragActions() const override;
    [[nodiscard]] QStringList mimeTypes() const override;
    [[nodiscard]] QMimeData* mimeData(const QModelIndexList& indexes) const override;
    [[nodiscard]] bool canDropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column,
                                       const QModelIndex& parent) const override;
    bool dropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column, const QModelIndex& parent) override;

    /// MIME type of a dragged behaviour row.
    [[nodiscard]] static QString behaviourMimeType();

Q_SIGNALS:
    /// The document changed (any edit, undo, redo or replacement).
    void changed();
    /// sourceText() changed.
    void sourceTextChanged();
    /// A validation finished; diagnostics() and the items' roles are up to date.
    void diagnosticsChanged();
    /// isModified() flipped.
    void modifiedChanged(bool modified);
    /// Variables, validator options or the document's behaviour names changed (palettes refresh).
    void symbolsChanged();
    /// A user edit was refused; `message` says why and what to do.
    void editRejected(const QString& message);

private:
    using Node = ItemTree::Node;

    [[nodiscard]] Node* nodeOf(const QModelIndex& index) const;
    [[nodiscard]] Node* nodeAt(const ItemPath& path) const;
    [[nodiscard]] ItemPath pathOfNode(const Node* node) const;
    [[nodiscard]] QModelIndex indexOfNode(const Node* node, int column = ElementColumn) const;
    [[nodiscard]] QModelIndex valueParentIndex(const ItemPath& path) const;
    [[nodiscard]] QList<ValueRef>* valueList(const ItemPath& path);
    [[nodiscard]] const QList<ValueRef>* valueList(const ItemPath& path) const;
    void refreshAll();
    void refreshChildren(const Node* node);
    void documentChanged(const QString& sourceText = {});
    void updateModified();

    SymbolCatalog m_catalog;
    QUndoStack* m_undoStack;
    BehaviourDocument m_document;
    QString m_sourceText;
    QString m_savedXml;
    bool m_modified = false;
    VarFile m_variables;
    bool m_hasVariables = false; ///< setVariables() was called (else values cannot name variables)
    Validator::Options m_options;
    std::optional<RunBinding> m_world;
    Diagnostics m_diagnostics;
    QList<QPersistentModelIndex> m_diagnosticItems; ///< parallel to m_diagnostics
    QStringList m_behaviourNames;                   ///< for symbolsChanged()
    ItemTree m_tree;
    QTimer m_validateTimer;
    std::unique_ptr<BehaviourEdits> m_edits;
};

} // namespace bebal
