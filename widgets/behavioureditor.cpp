#include "widgets/behavioureditor.h"

#include "core/control/registry.h"
#include "widgets/behaviourpalette.h"
#include "widgets/behaviouredits.h"
#include "widgets/behaviourtreemodel.h"
#include "widgets/editcommands.h"
#include "widgets/registrytexts.h"
#include "widgets/valuedelegate.h"
#include "widgets/xmlsourceview.h"
#include "widgets/xmltextedit.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QSplitter>
#include <QStyle>
#include <QSignalBlocker>
#include <QTabWidget>
#include <QToolBar>
#include <QToolButton>
#include <QTreeView>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace bebal {

BehaviourEditor::BehaviourEditor(BehaviourTreeModel* model, QWidget* parent)
    : QWidget(parent), m_model(model), m_toolBar(new QToolBar(tr("Behaviour editing"))), m_tree(new QTreeView),
      m_palette(new BehaviourPalette(model)), m_paletteFilter(new QLineEdit), m_source(new XmlSourceView(model)),
      m_diagnostics(new QTreeWidget), m_tabs(new QTabWidget), m_status(new QLabel)
{
    m_tree->setModel(m_model);
    m_tree->setItemDelegateForColumn(BehaviourTreeModel::ElementColumn, new ValueDelegate(m_model, m_tree));
    m_tree->setSelectionMode(QAbstractItemView::SingleSelection);
    m_tree->setDragEnabled(true);
    m_tree->setAcceptDrops(true);
    m_tree->setDropIndicatorShown(true);
    m_tree->setDragDropMode(QAbstractItemView::DragDrop);
    m_tree->setDefaultDropAction(Qt::MoveAction);
    m_tree->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed | QAbstractItemView::SelectedClicked);
    m_tree->setAlternatingRowColors(true);
    m_tree->setUniformRowHeights(true);
    m_tree->header()->setSectionResizeMode(BehaviourTreeModel::ElementColumn, QHeaderView::Interactive);
    m_tree->header()->resizeSection(BehaviourTreeModel::ElementColumn, kElementColumnWidth);
    m_tree->expandAll();

    m_paletteFilter->setPlaceholderText(tr("Filter palette…"));
    m_paletteFilter->setClearButtonEnabled(true);
    auto* paletteBox = new QWidget;
    auto* paletteLayout = new QVBoxLayout(paletteBox);
    paletteLayout->setContentsMargins(0, 0, 0, 0);
    paletteLayout->addWidget(m_paletteFilter);
    paletteLayout->addWidget(m_palette);

    m_diagnostics->setColumnCount(2);
    m_diagnostics->setHeaderLabels({tr("Location"), tr("Message")});
    m_diagnostics->setRootIsDecorated(false);
    m_diagnostics->setUniformRowHeights(true);

    // The arbiter of <Behaviours> (docs/behaviours.md "Arbiters"): switching it is an undoable edit.
    m_arbiter = new QComboBox;
    m_arbiter->addItem(tr("priority"), QStringLiteral("priority"));
    m_arbiter->addItem(tr("blend"), QStringLiteral("blend"));
    m_arbiter->setToolTip(tr("How the behaviours whose conditions hold are arbitrated: priority (the first one fires) or "
                             "blend (each adds its weighted move)"));
    auto* arbiterRow = new QWidget;
    auto* arbiterLayout = new QHBoxLayout(arbiterRow);
    arbiterLayout->setContentsMargins(0, 0, 0, 0);
    arbiterLayout->addWidget(new QLabel(tr("Arbiter:")));
    arbiterLayout->addWidget(m_arbiter);
    connect(m_arbiter, &QComboBox::activated, this, [this](int i) { setArbiter(m_arbiter->itemData(i).toString()); });
    connect(m_model, &BehaviourTreeModel::changed, this, &BehaviourEditor::showArbiter);
    showArbiter();
    auto* treePage = new QSplitter(Qt::Vertical);
    treePage->addWidget(m_tree);
    treePage->addWidget(m_diagnostics);
    treePage->setStretchFactor(0, 4);
    treePage->setStretchFactor(1, 1);
    treePage->setChildrenCollapsible(false);
    m_tabs->addTab(treePage, tr("Tree"));
    m_tabs->addTab(m_source, tr("XML"));
    // Beside the tabs, where it takes no height from the tree.
    m_tabs->setCornerWidget(arbiterRow, Qt::TopRightCorner);

    // The palette sits under the tree at the dock's full width, so that long sensor, constant
    // and variable names stay readable in a narrow dock; drag its entries up onto the tree.
    auto* splitter = new QSplitter(Qt::Vertical);
    splitter->setObjectName(QStringLiteral("behaviourEditorSplitter"));
    splitter->addWidget(m_tabs);
    splitter->addWidget(paletteBox);
    splitter->setStretchFactor(0, kTreeShare);
    splitter->setStretchFactor(1, kPaletteShare);
    splitter->setChildrenCollapsible(false);
    // Larger than any dock: the first layout shrinks both in proportion.
    splitter->setSizes({kTreeShare * 100, kPaletteShare * 100});
    m_splitter = splitter;

    m_status->setWordWrap(true);
    m_status->setVisible(false);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_toolBar);
    layout->addWidget(splitter, 1);
    layout->addWidget(m_status);

    buildActions();

    connect(m_model, &BehaviourTreeModel::editRejected, this, [this](const QString& message) {
        m_status->setText(message);
        m_status->setVisible(true);
        Q_EMIT statusMessage(message);
    });
    connect(m_model, &BehaviourTreeModel::diagnosticsChanged, this, &BehaviourEditor::updateDiagnostics);
    connect(m_model, &BehaviourTreeModel::changed, this, [this] {
        m_status->clear();
        m_status->setVisible(false); // no empty band under the palette
        updateActions();
    });
    connect(m_model, &QAbstractItemModel::modelReset, m_tree, &QTreeView::expandAll);
    connect(m_model, &QAbstractItemModel::rowsInserted, this, [this](const QModelIndex& owner, int first, int last) {
        m_tree->expand(owner);
        for (int row = first; row <= last; ++row)
            m_tree->expandRecursively(m_model->index(row, 0, owner));
    });
    connect(m_tree->selectionModel(), &QItemSelectionModel::currentChanged, this, &BehaviourEditor::updateActions);
    connect(m_palette, &BehaviourPalette::entryActivated, this, &BehaviourEditor::insertEntry);
    connect(m_paletteFilter, &QLineEdit::textChanged, m_palette, &BehaviourPalette::setFilterText);
    connect(m_diagnostics, &QTreeWidget::itemClicked, this, [this](QTreeWidgetItem* item) {
        showDiagnostic(m_diagnostics->indexOfTopLevelItem(item));
    });
    connect(m_diagnostics, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* item) {
        showDiagnostic(m_diagnostics->indexOfTopLevelItem(item));
    });
    // Leaving the XML tab applies what was typed there (or shows why it cannot be).
    connect(m_tabs, &QTabWidget::currentChanged, this, [this](int tab) {
        if (tab != 1 && m_source->hasPendingEdit())
            m_source->applyNow();
    });
    updateDiagnostics();
    updateActions();
}

void BehaviourEditor::buildActions()
{
    const auto make = [this](const QString& text, const QString& tip, void (BehaviourEditor::*slot)()) {
        auto* action = new QAction(text, this);
        action->setToolTip(tip);
        connect(action, &QAction::triggered, this, slot);
        return action;
    };
    m_addBehaviour = make(tr("Add Behaviour"), tr("Add a behaviour after the selected one"), &BehaviourEditor::addBehaviour);
    m_addValue = make(tr("Add Value"), tr("Add a constraint or an argument to the selected condition or call"), &BehaviourEditor::addValue);
    m_duplicate = make(tr("Duplicate"), tr("Copy the selected item"), &BehaviourEditor::duplicateCurrent);
    m_remove = make(tr("Remove"), tr("Remove the selected item and everything under it"), &BehaviourEditor::removeCurrent);
    m_moveUp = make(tr("Raise Priority"), tr("Move the selected behaviour up: it is tried earlier"), &BehaviourEditor::moveCurrentUp);
    m_moveDown = make(tr("Lower Priority"), tr("Move the selected behaviour down: it is tried later"), &BehaviourEditor::moveCurrentDown);
    m_negate = make(tr("Negate"), tr("The condition holds when the sensor test fails"), &BehaviourEditor::toggleNegate);
    m_custom = make(tr("Custom"), tr("The behaviour's action is the registered C++ behaviour of that name"), &BehaviourEditor::toggleCustom);
    m_negate->setCheckable(true);
    m_custom->setCheckable(true);
    m_duplicate->setShortcut(QKeySequence(tr("Ctrl+D")));
    m_remove->setShortcut(QKeySequence::Delete);
    m_moveUp->setShortcut(QKeySequence(tr("Ctrl+Up")));
    m_moveDown->setShortcut(QKeySequence(tr("Ctrl+Down")));
    QStyle* style = QApplication::style();
    m_remove->setIcon(style->standardIcon(QStyle::SP_TrashIcon));
    m_moveUp->setIcon(style->standardIcon(QStyle::SP_ArrowUp));
    m_moveDown->setIcon(style->standardIcon(QStyle::SP_ArrowDown));

    // Conditions: one menu entry per sensor form, straight from the registry.
    m_conditionMenu = new QMenu(this);
    for (const SensorInfo& sensor : m_model->catalog().registry().sensors()) {
        for (int form = 0; form < std::max<int>(1, static_cast<int>(sensor.forms.size())); ++form) {
            QAction* a = m_conditionMenu->addAction(SymbolCatalog::formTitle(sensor, form));
            a->setToolTip(RegistryTexts::text(form < sensor.forms.size() ? sensor.forms[form].description : sensor.description));
            const QString name = sensor.name;
            connect(a, &QAction::triggered, this, [this, name, form] { addCondition(name, form); });
        }
    }
    m_addCondition = new QAction(tr("Add Condition"), this);
    m_addCondition->setToolTip(tr("Add a condition on a sensor to the selected behaviour"));
    m_addCondition->setMenu(m_conditionMenu);
    m_callMenu = new QMenu(this);
    connect(m_callMenu, &QMenu::aboutToShow, this, &BehaviourEditor::fillCallMenu);
    m_addCall = new QAction(tr("Add Call"), this);
    m_addCall->setToolTip(tr("Add a call of a behaviour to the selected behaviour"));
    m_addCall->setMenu(m_callMenu);
    fillCallMenu();

    m_toolBar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    m_toolBar->addAction(m_addBehaviour);
    m_toolBar->addAction(m_addCondition);
    m_toolBar->addAction(m_addCall);
    m_toolBar->addAction(m_addValue);
    m_toolBar->addSeparator();
    m_toolBar->addAction(m_duplicate);
    m_toolBar->addAction(m_remove);
    m_toolBar->addSeparator();
    m_toolBar->addAction(m_moveUp);
    m_toolBar->addAction(m_moveDown);
    m_toolBar->addSeparator();
    m_toolBar->addAction(m_negate);
    m_toolBar->addAction(m_custom);
    for (QAction* withMenu : {m_addCondition, m_addCall}) {
        if (auto* button = qobject_cast<QToolButton*>(m_toolBar->widgetForAction(withMenu)))
            button->setPopupMode(QToolButton::InstantPopup);
    }
    // Shortcuts act on the tree only, so Delete in the XML text deletes text.
    for (QAction* a : editActions()) {
        a->setShortcutContext(Qt::WidgetShortcut);
        m_tree->addAction(a);
    }
}

void BehaviourEditor::fillCallMenu()
{
    m_callMenu->clear();
    const auto add = [this](const QString& title, const QString& name, const QString& tip) {
        QAction* a = m_callMenu->addAction(title);
        a->setToolTip(tip);
        connect(a, &QAction::triggered, this, [this, name] { addCall(name); });
    };
    bool custom = false;
    for (const BehaviourInfo& b : m_model->catalog().registry().behaviours()) {
        if (b.custom && !custom) {
            m_callMenu->addSeparator();
            custom = true;
        }
        QStringList args;
        for (const ArgSpec& a : b.args)
            args << SymbolCatalog::label(a);
        add(QStringLiteral("%1(%2)").arg(b.name, args.join(QStringLiteral(", "))), b.name, RegistryTexts::text(b.description));
    }
    bool separated = false;
    for (const BehaviourDecl& b : m_model->document().behaviours) {
        if (!b.type.isEmpty())
            continue;
        if (!separated) {
            m_callMenu->addSeparator();
            separated = true;
        }
        add(b.name, b.name, b.isCandidate() ? tr("a candidate behaviour of this document") : tr("a procedure of this document"));
    }
}

QList<QAction*> BehaviourEditor::editActions() const
{
    return {m_addBehaviour, m_addValue, m_duplicate, m_remove, m_moveUp, m_moveDown, m_negate, m_custom};
}

QModelIndex BehaviourEditor::currentIndex() const
{
    const QModelIndex current = m_tree->currentIndex();
    return current.isValid() ? current.siblingAtColumn(BehaviourTreeModel::ElementColumn) : QModelIndex();
}

void BehaviourEditor::updateActions()
{
    const ItemPath path = m_model->pathOf(currentIndex());
    const bool selected = path.isValid();
    const int behaviours = m_model->rowCount();
    for (QAction* a : {m_addCondition, m_addCall, m_addValue, m_duplicate, m_remove})
        a->setEnabled(selected);
    m_moveUp->setEnabled(selected && path.behaviour > 0);
    m_moveDown->setEnabled(selected && path.behaviour + 1 < behaviours);
    const bool condition = selected && path.kind == ItemKind::Condition;
    m_negate->setEnabled(condition);
    m_negate->setChecked(condition && currentIndex().data(BehaviourTreeModel::NegateRole).toBool());
    const bool behaviour = selected && path.kind == ItemKind::Behaviour;
    m_custom->setEnabled(behaviour);
    m_custom->setChecked(behaviour && currentIndex().data(BehaviourTreeModel::BehaviourTypeRole).toString() == QStringLiteral("custom"));
}

void BehaviourEditor::updateDiagnostics()
{
    m_diagnostics->clear();
    // The list takes room from the tree only while there is something to show.
    m_diagnostics->setVisible(!m_model->diagnostics().isEmpty());
    QStyle* style = QApplication::style();
    for (const Diagnostic& d : m_model->diagnostics()) {
        auto* item = new QTreeWidgetItem(m_diagnostics);
        item->setText(0, d.line > 0 ? QStringLiteral("%1:%2").arg(d.line).arg(d.column) : QString());
        item->setText(1, d.message);
        item->setToolTip(1, d.toString());
        item->setIcon(0, style->standardIcon(d.severity == Diagnostic::Severity::Error ? QStyle::SP_MessageBoxCritical
                                                                                       : QStyle::SP_MessageBoxWarning));
    }
    m_diagnostics->resizeColumnToContents(0);
}

void BehaviourEditor::selectItem(const QModelIndex& index)
{
    if (!index.isValid())
        return;
    for (QModelIndex p = index.parent(); p.isValid(); p = p.parent())
        m_tree->expand(p);
    m_tree->setCurrentIndex(index);
    m_tree->scrollTo(index);
}

void BehaviourEditor::afterEdit(const QModelIndex& index)
{
    selectItem(index);
    updateActions();
}

void BehaviourEditor::addBehaviour()
{
    const QModelIndex added = m_model->edits().addBehaviour(currentIndex());
    afterEdit(added);
    if (added.isValid() && m_tree->isVisible())
        m_tree->edit(added);
}

void BehaviourEditor::addCondition(const QString& sensor, int form)
{
    afterEdit(m_model->edits().addCondition(currentIndex(), sensor, form));
}

void BehaviourEditor::addCall(const QString& behaviour)
{
    afterEdit(m_model->edits().addCall(currentIndex(), behaviour));
}

void BehaviourEditor::addValue()
{
    afterEdit(m_model->edits().addValue(currentIndex()));
}

void BehaviourEditor::duplicateCurrent()
{
    afterEdit(m_model->edits().duplicateItem(currentIndex()));
}

void BehaviourEditor::removeCurrent()
{
    const QModelIndex current = currentIndex();
    if (!current.isValid())
        return;
    const QPersistentModelIndex parent = current.parent();
    const int row = current.row();
    if (!m_model->edits().removeItem(current))
        return;
    // Select the next item in the same list, else the one before, else the parent.
    const int rows = m_model->rowCount(parent);
    afterEdit(rows > 0 ? m_model->index(std::min(row, rows - 1), 0, parent) : QModelIndex(parent));
}

void BehaviourEditor::moveCurrentUp()
{
    const ItemPath path = m_model->pathOf(currentIndex());
    if (path.isValid() && m_model->edits().moveBehaviour(path.behaviour, path.behaviour - 1))
        afterEdit(m_model->index(path.behaviour - 1, 0));
}

void BehaviourEditor::moveCurrentDown()
{
    const ItemPath path = m_model->pathOf(currentIndex());
    if (path.isValid() && m_model->edits().moveBehaviour(path.behaviour, path.behaviour + 1))
        afterEdit(m_model->index(path.behaviour + 1, 0));
}

void BehaviourEditor::showArbiter()
{
    const QSignalBlocker blocker(m_arbiter);
    const int i = m_arbiter->findData(m_model->document().arbiter.trimmed().isEmpty() ? QStringLiteral("priority")
                                                                                     : m_model->document().arbiter.trimmed());
    // An arbiter the editor does not know (a typo in the XML) shows as none; the validator explains it.
    m_arbiter->setCurrentIndex(i);
}

void BehaviourEditor::setArbiter(const QString& arbiter)
{
    const QString current = m_model->document().arbiter.trimmed();
    if (current == arbiter || (current.isEmpty() && arbiter == QStringLiteral("priority")))
        return;
    BehaviourDocument document = m_model->document();
    document.arbiter = arbiter;
    auto* command = new ReplaceDocumentCommand(m_model, document, document.toXml());
    command->setText(tr("Switch arbiter to %1").arg(arbiter));
    m_model->undoStack()->push(command);
}

void BehaviourEditor::toggleNegate()
{
    const QModelIndex current = currentIndex();
    if (m_model->kindOf(current) == ItemKind::Condition && current.isValid())
        m_model->setData(current, !current.data(BehaviourTreeModel::NegateRole).toBool(), BehaviourTreeModel::NegateRole);
    updateActions();
}

void BehaviourEditor::toggleCustom()
{
    const QModelIndex current = currentIndex();
    if (m_model->kindOf(current) != ItemKind::Behaviour || !current.isValid())
        return;
    const bool custom = current.data(BehaviourTreeModel::BehaviourTypeRole).toString() == QStringLiteral("custom");
    m_model->setData(current, custom ? QString() : QStringLiteral("custom"), BehaviourTreeModel::BehaviourTypeRole);
    updateActions();
}

void BehaviourEditor::insertEntry(const PaletteEntry& entry)
{
    afterEdit(m_model->edits().insertPaletteEntry(entry, currentIndex()));
}

void BehaviourEditor::showDiagnostic(int row)
{
    if (row < 0 || row >= m_model->diagnostics().size())
        return;
    const QModelIndex item = m_model->indexForDiagnostic(row);
    if (item.isValid()) {
        m_tabs->setCurrentIndex(0);
        selectItem(item);
        return;
    }
    const Diagnostic& d = m_model->diagnostics()[row];
    m_tabs->setCurrentIndex(1);
    m_source->editor()->goTo(d.line, d.column);
}

} // namespace bebal
