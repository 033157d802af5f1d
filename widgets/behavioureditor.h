#pragma once

#include <QModelIndex>
#include <QWidget>

class QAction;
class QComboBox;
class QLabel;
class QLineEdit;
class QMenu;
class QSplitter;
class QTabWidget;
class QToolBar;
class QTreeView;
class QTreeWidget;

namespace bebal {

class BehaviourPalette;
class BehaviourTreeModel;
class XmlSourceView;
struct PaletteEntry;

/// The behaviour editor (SPEC §11): the priority list as a tree (drag a behaviour to change its
/// priority), a palette of sensors, constants, variables and behaviours generated from the
/// registry, value editors with completion, inline validation (icon, red text and tooltip on the
/// item, plus a diagnostics list under the tree) and an XML source tab kept in sync.
/// Every edit is an undo command on the model's QUndoStack; the owner offers Undo/Redo.
class BehaviourEditor : public QWidget {
    Q_OBJECT

public:
    /// `model` is not owned and must outlive the editor.
    explicit BehaviourEditor(BehaviourTreeModel* model, QWidget* parent = nullptr);

    [[nodiscard]] BehaviourTreeModel* model() const { return m_model; }
    [[nodiscard]] QTreeView* treeView() const { return m_tree; }
    [[nodiscard]] BehaviourPalette* palette() const { return m_palette; }
    [[nodiscard]] XmlSourceView* sourceView() const { return m_source; }
    /// One row per diagnostic of the last validation, in the model's order.
    [[nodiscard]] QTreeWidget* diagnosticsView() const { return m_diagnostics; }
    [[nodiscard]] QToolBar* toolBar() const { return m_toolBar; }
    /// The tabs "Tree" (0) and "XML" (1).
    [[nodiscard]] QTabWidget* tabs() const { return m_tabs; }
    /// Tabs above, palette (with its filter) below.
    [[nodiscard]] QSplitter* splitter() const { return m_splitter; }
    /// Editing actions, for the main window's Edit menu: add behaviour, add value, duplicate,
    /// remove, move up, move down, negate, custom (in that order).
    [[nodiscard]] QList<QAction*> editActions() const;
    /// The selected item of the tree (column 0), or invalid.
    [[nodiscard]] QModelIndex currentIndex() const;
    /// The arbiter selector above the tree (item data "priority" / "blend"; none selected for an
    /// arbiter the file misspells).
    [[nodiscard]] QComboBox* arbiterBox() const { return m_arbiter; }

public Q_SLOTS:
    void addBehaviour();
    /// Adds a condition on `sensor` (form `form`) to the current behaviour.
    void addCondition(const QString& sensor, int form = 0);
    /// Adds a call of `behaviour` to the current behaviour.
    void addCall(const QString& behaviour);
    void addValue();
    void duplicateCurrent();
    void removeCurrent();
    void moveCurrentUp();
    void moveCurrentDown();
    void toggleNegate();
    void toggleCustom();
    /// Switches `<Behaviours arbiter>` to "priority" or "blend" (one undoable edit; none if it is already).
    void setArbiter(const QString& arbiter);
    /// Inserts a palette entry at the current item.
    void insertEntry(const bebal::PaletteEntry& entry);
    /// Selects the item of diagnostic `row` (or shows its line in the XML tab).
    void showDiagnostic(int row);
    /// Selects and reveals an item of the model.
    void selectItem(const QModelIndex& index);

Q_SIGNALS:
    /// Short feedback for the status bar (e.g. why an edit was refused).
    void statusMessage(const QString& message);

private:
    void buildActions();
    void updateActions();
    void updateDiagnostics();
    void fillCallMenu();
    void afterEdit(const QModelIndex& index);

    /// Initial split between the tabs and the palette (proportions, not pixels).
    static constexpr int kTreeShare = 55;
    static constexpr int kPaletteShare = 45;
    /// Room for a nested constant such as SONAR_MIN_RANGE_SMALLER_THAN, pixels; the detail
    /// column (priority, argument name and unit) gets the rest of a 400 px dock.
    static constexpr int kElementColumnWidth = 290;

    BehaviourTreeModel* m_model;
    QSplitter* m_splitter = nullptr;
    QToolBar* m_toolBar;
    QTreeView* m_tree;
    BehaviourPalette* m_palette;
    QLineEdit* m_paletteFilter;
    XmlSourceView* m_source;
    QTreeWidget* m_diagnostics;
    QTabWidget* m_tabs;
    QLabel* m_status;
    QMenu* m_conditionMenu = nullptr;
    QMenu* m_callMenu = nullptr;
    QAction* m_addBehaviour = nullptr;
    QAction* m_addCondition = nullptr;
    QAction* m_addCall = nullptr;
    QAction* m_addValue = nullptr;
    QAction* m_duplicate = nullptr;
    QAction* m_remove = nullptr;
    QAction* m_moveUp = nullptr;
    QAction* m_moveDown = nullptr;
    QAction* m_negate = nullptr;
    QAction* m_custom = nullptr;
    QComboBox* m_arbiter = nullptr; ///< <Behaviours arbiter>: priority or blend
    void showArbiter(); ///< the selector follows the document
};

} // namespace bebal
