#include "core/control/registry.h"
#include "core/formats/behaviourdocument.h"
#include "core/formats/varfile.h"
#include "tests/widgets/avoidtexts.h"
#include "widgets/behavioureditor.h"
#include "widgets/behaviourpalette.h"
#include "widgets/behaviourtreemodel.h"
#include "widgets/xmlsourceview.h"
#include "widgets/xmltextedit.h"

#include <QAbstractItemDelegate>
#include <QAction>
#include <QComboBox>
#include <QCompleter>
#include <QFile>
#include <QLineEdit>
#include <QMenu>
#include <QSignalSpy>
#include <QStringListModel>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>
#include <QTreeView>
#include <QTreeWidget>
#include <QUndoStack>

using namespace bebal;
using namespace avoidtexts;

namespace {

QString avoidPath(const char* file)
{
    return QStringLiteral(BEBAL_SOURCE_DIR "/examples/avoid/") + QLatin1String(file);
}

QAction* actionNamed(const QList<QAction*>& actions, const QString& text)
{
    for (QAction* a : actions) {
        if (a->text() == text)
            return a;
    }
    return nullptr;
}

} // namespace

class TestBehaviourEditor : public QObject {
    Q_OBJECT

private:
    std::shared_ptr<Registry> m_registry = Registry::createDefault();

    static void load(BehaviourTreeModel& model)
    {
        auto doc = BehaviourDocument::load(avoidPath("avoid.xml"));
        QVERIFY(doc.has_value());
        auto vars = VarFile::load(avoidPath("avoid.var"));
        QVERIFY(vars.has_value());
        model.setVariables(*vars);
        model.setDocument(*doc);
    }

    static QByteArray savedBytes(const BehaviourTreeModel& model)
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("avoid.xml"));
        if (model.document().save(path))
            return {};
        QFile f(path);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    }

private Q_SLOTS:
    void arbiterSwitchIsOneUndoableEdit()
    {
        QUndoStack stack;
        BehaviourTreeModel model(m_registry, &stack);
        load(model);
        BehaviourEditor editor(&model);
        QComboBox* box = editor.arbiterBox();
        QCOMPARE(box->currentData().toString(), u"priority"_qs);
        QCOMPARE(model.index(0, BehaviourTreeModel::DetailColumn).data().toString(), u"priority 1"_qs);
        box->setCurrentIndex(box->findData(u"blend"_qs));
        Q_EMIT box->activated(box->currentIndex());
        QCOMPARE(model.document().arbiter, u"blend"_qs);
        QVERIFY(model.document().toXml().contains(u"<Behaviours arbiter=\"blend\">"_qs));
        QCOMPARE(stack.count(), 1);
        QCOMPARE(stack.undoText(), u"Switch arbiter to blend"_qs);
        // under blend the tree shows each behaviour's weight instead of its priority
        QCOMPARE(model.index(0, BehaviourTreeModel::DetailColumn).data().toString(), u"weight 1"_qs);
        editor.setArbiter(u"blend"_qs); // already: no edit
        QCOMPARE(stack.count(), 1);
        stack.undo();
        QCOMPARE(model.document().arbiter, QString());
        QCOMPARE(box->currentData().toString(), u"priority"_qs);
        QCOMPARE(model.index(0, BehaviourTreeModel::DetailColumn).data().toString(), u"priority 1"_qs);
        stack.redo();
        QCOMPARE(box->currentData().toString(), u"blend"_qs);
    }
    void weightsAreEditedInTheDetailColumnUnderBlend()
    {
        QUndoStack stack;
        BehaviourTreeModel model(m_registry, &stack);
        load(model);
        BehaviourEditor editor(&model);
        // An edit may rebuild the tree: the index is taken afresh each time.
        const auto detail = [&model] { return model.index(0, BehaviourTreeModel::DetailColumn); };
        // priority: the Detail column is not editable
        QVERIFY(!(model.flags(detail()) & Qt::ItemIsEditable));
        QVERIFY(!model.setData(detail(), u"2"_qs, Qt::EditRole));
        editor.setArbiter(u"blend"_qs);
        QVERIFY(model.flags(detail()) & Qt::ItemIsEditable);
        QCOMPARE(model.data(detail(), Qt::EditRole).toString(), u"1"_qs);
        // a number, then a variable, each one undoable edit
        QVERIFY(model.setData(detail(), u" 2.5 "_qs, Qt::EditRole));
        QCOMPARE(model.document().behaviours[0].weight.text, u"2.5"_qs);
        QCOMPARE(stack.undoText(), QStringLiteral("Set weight of '%1' to 2.5").arg(model.document().behaviours[0].name));
        QCOMPARE(detail().data().toString(), u"weight 2.5"_qs);
        QVERIFY(model.setData(detail(), u"VAR_AVOID_WEIGHT"_qs, Qt::EditRole));
        QVERIFY(model.document().toXml().contains(u"weight=\"VAR_AVOID_WEIGHT\""_qs));
        // refused: negative, not a number or a name; nothing is pushed
        const int edits = stack.count();
        QVERIFY(!model.setData(detail(), u"-1"_qs, Qt::EditRole));
        QVERIFY(!model.setData(detail(), u"two words"_qs, Qt::EditRole));
        QCOMPARE(stack.count(), edits);
        // empty = the default 1: the attribute goes
        QVERIFY(model.setData(detail(), QString(), Qt::EditRole));
        QCOMPARE(model.document().behaviours[0].weight.text, QString());
        QVERIFY(!model.document().toXml().contains(u"weight="_qs));
        stack.undo();
        QCOMPARE(model.document().behaviours[0].weight.text, u"VAR_AVOID_WEIGHT"_qs);
    }
    void scenarioAddReorderUndoRedo()
    {
        QUndoStack stack;
        BehaviourTreeModel model(m_registry, &stack);
        load(model);
        BehaviourEditor editor(&model);
        const QString original = document({kAvoidLeft, kAvoidRight, kWander});
        QCOMPARE(model.document().toXml(), original);

        // Add a motor condition to avoid_left through the toolbar's condition menu.
        editor.selectItem(model.index(0, 0, model.index(0, 0)));
        QAction* addCondition = actionNamed(editor.toolBar()->actions(), u"Add Condition"_qs);
        QVERIFY(addCondition && addCondition->menu());
        QAction* motor = actionNamed(addCondition->menu()->actions(), u"motor (state)"_qs);
        QVERIFY(motor);
        motor->trigger();
        const QString added = document({kAvoidLeftWithMotor, kAvoidRight, kWander});
        QCOMPARE(model.document().toXml(), added);
        QCOMPARE(savedBytes(model), added.toUtf8());
        QCOMPARE(editor.currentIndex(), model.index(1, 0, model.index(0, 0)));

        // Raise avoid_right above avoid_left.
        editor.selectItem(model.index(1, 0));
        QAction* raise = actionNamed(editor.editActions(), u"Raise Priority"_qs);
        QVERIFY(raise && raise->isEnabled());
        raise->trigger();
        const QString moved = document({kAvoidRight, kAvoidLeftWithMotor, kWander});
        QCOMPARE(model.document().toXml(), moved);
        QCOMPARE(savedBytes(model), moved.toUtf8());
        QCOMPARE(editor.currentIndex(), model.index(0, 0));
        QCOMPARE(editor.currentIndex().data().toString(), u"avoid_right"_qs);
        QVERIFY(!raise->isEnabled());

        stack.undo();
        QCOMPARE(model.document().toXml(), added);
        stack.undo();
        QCOMPARE(model.document().toXml(), original);
        QCOMPARE(savedBytes(model), original.toUtf8());
        stack.redo();
        QCOMPARE(model.document().toXml(), added);
        stack.redo();
        QCOMPARE(model.document().toXml(), moved);
        QCOMPARE(savedBytes(model), moved.toUtf8());
        // The XML tab follows every step.
        QCOMPARE(editor.sourceView()->editor()->toPlainText(), moved);
    }

    void actionsFollowTheSelection()
    {
        QUndoStack stack;
        BehaviourTreeModel model(m_registry, &stack);
        load(model);
        BehaviourEditor editor(&model);
        const QList<QAction*> actions = editor.editActions();
        QCOMPARE(actions.size(), 8);
        QAction* remove = actionNamed(actions, u"Remove"_qs);
        QAction* negate = actionNamed(actions, u"Negate"_qs);
        QAction* custom = actionNamed(actions, u"Custom"_qs);
        QAction* duplicate = actionNamed(actions, u"Duplicate"_qs);
        QAction* lower = actionNamed(actions, u"Lower Priority"_qs);
        QVERIFY(remove && negate && custom && duplicate && lower);
        QVERIFY(!remove->isEnabled());
        QVERIFY(actions.front()->isEnabled()); // Add Behaviour needs no selection

        const QModelIndex sonar = model.index(0, 0, model.index(0, 0));
        editor.selectItem(sonar);
        QVERIFY(remove->isEnabled());
        QVERIFY(negate->isEnabled());
        QVERIFY(!custom->isEnabled());
        negate->trigger();
        QVERIFY(model.document().behaviours[0].conditions[0].negate);
        QVERIFY(negate->isChecked());
        QCOMPARE(sonar.data().toString(), u"not sonar"_qs);
        QCOMPARE(stack.undoText(), u"Negate condition"_qs);

        editor.selectItem(model.index(2, 0));
        QVERIFY(custom->isEnabled());
        QVERIFY(!lower->isEnabled());
        duplicate->trigger();
        QCOMPARE(model.rowCount(), 4);
        QCOMPARE(model.document().behaviours[3].name, u"wander_copy"_qs);
        QCOMPARE(editor.currentIndex(), model.index(3, 0));
        custom->trigger();
        QCOMPARE(model.document().behaviours[3].type, u"custom"_qs);
        QCOMPARE(model.index(3, 1).data().toString(), u"custom, priority 4"_qs);

        // Removing the call of avoid_left selects the condition left above it.
        editor.selectItem(model.index(1, 0, model.index(0, 0)));
        remove->trigger();
        QVERIFY(model.document().behaviours[0].calls.isEmpty());
        QCOMPARE(editor.currentIndex(), sonar);
        QCOMPARE(stack.count(), 4);
    }

    void valueEditorCompletesAndInvalidValueIsListed()
    {
        QUndoStack stack;
        BehaviourTreeModel model(m_registry, &stack);
        load(model);
        BehaviourEditor editor(&model);
        const QModelIndex direction = model.index(0, 0, model.index(0, 0, model.index(0, 0)));
        QAbstractItemDelegate* delegate = editor.treeView()->itemDelegateForColumn(0);
        QVERIFY(delegate);
        QStyleOptionViewItem option;
        std::unique_ptr<QWidget> widget(delegate->createEditor(editor.treeView()->viewport(), option, direction));
        auto* edit = qobject_cast<QLineEdit*>(widget.get());
        QVERIFY(edit && edit->completer());
        auto* symbols = qobject_cast<QStringListModel*>(edit->completer()->model());
        QVERIFY(symbols);
        QCOMPARE(symbols->stringList(), m_registry->constantsOfGroup(u"SONAR_DIRECTION"_qs));
        QCOMPARE(edit->placeholderText(), u"direction"_qs);
        delegate->setEditorData(edit, direction);
        QCOMPARE(edit->text(), u"SONAR_DIRECTION_NW"_qs);

        QSignalSpy validated(&model, &BehaviourTreeModel::diagnosticsChanged);
        edit->setText(u"SONAR_DIRECTION_NWW"_qs);
        delegate->setModelData(edit, &model, direction);
        QCOMPARE(stack.undoText(), u"Set value 'SONAR_DIRECTION_NWW'"_qs);
        QVERIFY(validated.wait(2000));
        const QString message = u"unknown symbol 'SONAR_DIRECTION_NWW' (did you mean 'SONAR_DIRECTION_NW'?)"_qs;
        QTreeWidget* list = editor.diagnosticsView();
        QCOMPARE(list->topLevelItemCount(), 1);
        // Line 11: avoid.xml's comment is kept on line 2 of the canonical text.
        QCOMPARE(list->topLevelItem(0)->text(0), u"11:11"_qs);
        QCOMPARE(list->topLevelItem(0)->text(1), message);
        QCOMPARE(direction.data(Qt::ToolTipRole).toString(), message);
        // The XML tab marks the same line.
        QCOMPARE(editor.sourceView()->editor()->markers().size(), 1);
        QCOMPARE(editor.sourceView()->editor()->markers().front().line, 11);

        editor.selectItem(model.index(2, 0));
        editor.showDiagnostic(0);
        QCOMPARE(editor.currentIndex(), direction);
        QCOMPARE(editor.tabs()->currentIndex(), 0);

        // An empty value is refused with a message, nothing is pushed.
        QSignalSpy status(&editor, &BehaviourEditor::statusMessage);
        edit->setText(u""_qs);
        delegate->setModelData(edit, &model, direction);
        QCOMPARE(status.size(), 1);
        QCOMPARE(status.at(0).at(0).toString(), u"a value (a number, a variable or a constant) cannot be empty"_qs);
        QCOMPARE(stack.count(), 1);
    }

    void paletteIsGeneratedFromTheRegistry()
    {
        QUndoStack stack;
        BehaviourTreeModel model(m_registry, &stack);
        load(model);
        BehaviourEditor editor(&model);
        BehaviourPalette* palette = editor.palette();

        int sensorEntries = 0;
        int forms = 0;
        for (const SensorInfo& s : m_registry->sensors())
            forms += static_cast<int>(std::max<qsizetype>(1, s.forms.size()));
        for (QTreeWidgetItemIterator it(palette); *it; ++it) {
            const auto entry = BehaviourPalette::entryOf(*it);
            sensorEntries += entry && entry->kind == PaletteEntry::Kind::Sensor ? 1 : 0;
        }
        QCOMPARE(sensorEntries, forms);
        QTreeWidgetItem* nw = palette->findEntry(PaletteEntry::Kind::Constant, u"SONAR_DIRECTION_NW"_qs);
        QVERIFY(nw);
        QCOMPARE(nw->parent()->text(0), u"SONAR_DIRECTION"_qs);
        QVERIFY(palette->findEntry(PaletteEntry::Kind::Variable, u"VAR_AVOID_SONAR_MIN"_qs));
        QTreeWidgetItem* move = palette->findEntry(PaletteEntry::Kind::Behaviour, u"move"_qs);
        QVERIFY(move);
        QCOMPARE(move->text(0), u"move(speed [m/s], turn [deg/s])"_qs);
        QVERIFY(palette->findEntry(PaletteEntry::Kind::Behaviour, u"wander"_qs));

        // Document behaviours follow renames.
        QVERIFY(model.setData(model.index(2, 0), u"roam"_qs));
        QVERIFY(!palette->findEntry(PaletteEntry::Kind::Behaviour, u"wander"_qs));
        QVERIFY(palette->findEntry(PaletteEntry::Kind::Behaviour, u"roam"_qs));

        // Filtering.
        palette->setFilterText(u"direction_n"_qs);
        QVERIFY(!palette->findEntry(PaletteEntry::Kind::Constant, u"SONAR_DIRECTION_NW"_qs)->isHidden());
        QVERIFY(palette->findEntry(PaletteEntry::Kind::Constant, u"SONAR_DIRECTION_SE"_qs)->isHidden());
        QVERIFY(palette->findEntry(PaletteEntry::Kind::Behaviour, u"move"_qs)->isHidden());
        palette->setFilterText(QString());
        QVERIFY(!palette->findEntry(PaletteEntry::Kind::Behaviour, u"move"_qs)->isHidden());

        // Activating an entry puts it at the selected item.
        const QModelIndex direction = model.index(0, 0, model.index(0, 0, model.index(0, 0)));
        editor.selectItem(direction);
        Q_EMIT palette->itemActivated(palette->findEntry(PaletteEntry::Kind::Constant, u"SONAR_DIRECTION_NE"_qs), 0);
        QCOMPARE(model.document().behaviours[0].conditions[0].constraints[0].text, u"SONAR_DIRECTION_NE"_qs);
        editor.selectItem(model.index(1, 0));
        Q_EMIT palette->itemActivated(palette->findEntry(PaletteEntry::Kind::Sensor, u"gripper"_qs), 0);
        QCOMPARE(model.document().behaviours[1].conditions.size(), 2);
        QCOMPARE(model.document().behaviours[1].conditions[1].constraints[0].text, u"GRIPPER_HOLDING_OBJECT"_qs);
        QCOMPARE(editor.currentIndex(), model.index(1, 0, model.index(1, 0)));
    }

    void leavingTheXmlTabAppliesTheText()
    {
        QUndoStack stack;
        BehaviourTreeModel model(m_registry, &stack);
        load(model);
        BehaviourEditor editor(&model);
        editor.tabs()->setCurrentIndex(1);
        QString text = model.sourceText();
        text.replace(u"name=\"wander\""_qs, u"name=\"explore\""_qs);
        editor.sourceView()->editor()->setPlainText(text);
        QVERIFY(editor.sourceView()->hasPendingEdit());
        editor.tabs()->setCurrentIndex(0);
        QCOMPARE(stack.count(), 1);
        QCOMPARE(stack.undoText(), u"Edit XML"_qs);
        QCOMPARE(model.index(2, 0).data().toString(), u"explore"_qs);
        // The tree was rebuilt and expanded.
        QVERIFY(editor.treeView()->isExpanded(model.index(2, 0)));
    }
};

QTEST_MAIN(TestBehaviourEditor)
#include "tst_behavioureditor.moc"
