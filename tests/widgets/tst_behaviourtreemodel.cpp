#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/experiment/setup.h"
#include "core/formats/behaviourdocument.h"
#include "core/formats/varfile.h"
#include "tests/widgets/avoidtexts.h"
#include "widgets/behaviouredits.h"
#include "widgets/behaviourtreemodel.h"

#include <QAbstractItemModelTester>
#include <QBrush>
#include <QIcon>
#include <QFile>
#include <QMimeData>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <functional>

using namespace bebal;
using namespace avoidtexts;

namespace {

// A procedure called by a candidate, and an unknown sensor on line 5 of the hand-written text.
const QString kProcedures = QStringLiteral(R"(<bbl><Robots><Robot name="r" host="localhost" port="6665"/></Robots>
<Behaviours>
  <Behaviour name="go"><Conditions>
    <Condition type="sonar"><Constraint value="SONAR_DIRECTION_ALL"/><Constraint value="SONAR_MIN_RANGE_GREATER_THAN"/><Constraint value="0.5"/></Condition>
    <Condition type="sonr"><Constraint value="1"/></Condition>
  </Conditions><Calls><Call behaviour="forward"/></Calls></Behaviour>
  <Behaviour name="forward"><Calls><Call behaviour="move"><Argument value="0.3"/><Argument value="0"/></Call></Calls></Behaviour>
</Behaviours></bbl>
)");

// Numbers where constants belong: SONAR_DIRECTION_NW, SMALLER_THAN, BLOB_NOT_NEAR_COLOR, GRIPPER_OPEN.
const QString kNumbers = QStringLiteral(R"(<bbl><Robots><Robot name="r" host="localhost" port="6665"/></Robots>
<Behaviours>
  <Behaviour name="left"><Conditions>
    <Condition type="sonar"><Constraint value="7"/><Constraint value="0.0"/><Constraint value="1"/></Condition>
    <Condition type="blob"><Constraint value="0x00FF00"/><Constraint value="2"/><Constraint value="COLOR_RED"/></Condition>
  </Conditions><Calls><Call behaviour="gripper"><Argument value="1"/></Call></Calls></Behaviour>
</Behaviours></bbl>
)");

QString avoidPath(const char* file)
{
    return QStringLiteral(BEBAL_SOURCE_DIR "/examples/avoid/") + QLatin1String(file);
}

} // namespace

class TestBehaviourTreeModel : public QObject {
    Q_OBJECT

private:
    std::shared_ptr<Registry> m_registry = Registry::createDefault();
    QString m_fileText;

    void loadAvoid(BehaviourTreeModel& model)
    {
        auto doc = BehaviourDocument::load(avoidPath("avoid.xml"));
        QVERIFY(doc.has_value());
        auto vars = VarFile::load(avoidPath("avoid.var"));
        QVERIFY(vars.has_value());
        QFile f(avoidPath("avoid.xml"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        m_fileText = QString::fromUtf8(f.readAll());
        model.setVariables(*vars);
        model.setDocument(*doc, m_fileText);
    }

    static QString saved(const BehaviourTreeModel& model)
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("out.xml"));
        if (const auto error = model.document().save(path))
            return *error;
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly))
            return QStringLiteral("cannot read back");
        const QByteArray bytes = f.readAll();
        // Saving must never write something the parser rejects.
        const auto reread = BehaviourDocument::parse(QString::fromUtf8(bytes), path);
        if (!reread || !(*reread == model.document()))
            return QStringLiteral("saved file does not read back to the same document");
        return QString::fromUtf8(bytes);
    }

private Q_SLOTS:
    void structureAndRoles()
    {
        QUndoStack stack;
        BehaviourTreeModel model(m_registry, &stack);
        loadAvoid(model);
        QCOMPARE(model.rowCount(), 3);
        const QModelIndex left = model.index(0, 0);
        QCOMPARE(left.data().toString(), u"avoid_left"_qs);
        QCOMPARE(model.index(0, 1).data().toString(), u"priority 1"_qs);
        QCOMPARE(model.index(2, 1).data().toString(), u"priority 3"_qs);
        QCOMPARE(model.rowCount(left), 2); // one condition, one call
        const QModelIndex sonar = model.index(0, 0, left);
        QCOMPARE(sonar.data().toString(), u"sonar"_qs);
        QCOMPARE(model.kindOf(sonar), ItemKind::Condition);
        QCOMPARE(model.rowCount(sonar), 3);
        QCOMPARE(model.index(0, 1, sonar).data().toString(), u"direction"_qs);
        QCOMPARE(model.index(2, 1, sonar).data().toString(), u"range [m]"_qs);
        const QModelIndex move = model.index(1, 0, left);
        QCOMPARE(model.kindOf(move), ItemKind::Call);
        QCOMPARE(model.index(1, 1, move).data().toString(), u"turn [deg/s]"_qs);
        QCOMPARE(model.pathOf(model.index(1, 0, move)), (ItemPath{ItemKind::CallArgument, 0, 0, 1}));
        QCOMPARE(model.indexOf(ItemPath{ItemKind::Constraint, 0, 0, 2}), model.index(2, 0, sonar));
        QCOMPARE(model.completions(model.index(0, 0, sonar)), m_registry->constantsOfGroup(u"SONAR_DIRECTION"_qs));
        QVERIFY(model.completions(model.index(2, 0, sonar)).contains(u"VAR_AVOID_SONAR_MIN"_qs));
        QVERIFY(model.completions(move).contains(u"random_wait"_qs));
        QVERIFY(model.diagnostics().isEmpty());
        QCOMPARE(model.index(0, 0, sonar).data(BehaviourTreeModel::SeverityRole).toInt(), -1);
        QVERIFY(!model.isModified());
        QCOMPARE(model.sourceText(), m_fileText);
    }

    void passesModelTesterThroughEdits()
    {
        QUndoStack stack;
        BehaviourTreeModel model(m_registry, &stack);
        QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
        loadAvoid(model);
        const QModelIndex left = model.index(0, 0);
        QVERIFY(model.edits().addBehaviour(left).isValid());
        QVERIFY(model.edits().addCondition(model.index(1, 0), u"laser"_qs).isValid());
        QVERIFY(model.edits().addCall(model.index(1, 0), u"random_wait"_qs).isValid());
        QVERIFY(model.edits().addValue(model.index(0, 0, model.index(1, 0))).isValid());
        QVERIFY(model.edits().duplicateItem(model.index(0, 0)).isValid());
        QVERIFY(model.edits().duplicateItem(model.index(0, 0, model.index(0, 0, model.index(0, 0)))).isValid());
        QVERIFY(model.edits().removeItem(model.index(1, 0, model.index(0, 0))));
        QVERIFY(model.edits().moveBehaviour(0, 3));
        QVERIFY(model.edits().moveBehaviour(4, 0));
        QVERIFY(model.setData(model.index(0, 0), u"renamed"_qs));
        QVERIFY(model.setData(model.index(0, 0, model.index(0, 0)), true, BehaviourTreeModel::NegateRole));
        model.validateNow();
        const int edits = stack.count();
        QCOMPARE(edits, 11);
        while (stack.canUndo())
            stack.undo();
        QCOMPARE(model.document().toXml(), kAvoidBehavioursHead + kAvoidLeft + kAvoidRight + kWander + kTail);
        QVERIFY(!model.isModified());
        while (stack.canRedo())
            stack.redo();
        QVERIFY(model.isModified());
        QVERIFY(model.edits().applyXml(kProcedures).has_value());
        QCOMPARE(model.rowCount(), 2);
        stack.undo();
        QCOMPARE(model.rowCount(), 5);
        model.setDocument(BehaviourDocument{});
        QCOMPARE(model.rowCount(), 0);
    }

    void addReorderUndoRedoScenario()
    {
        QUndoStack stack;
        BehaviourTreeModel model(m_registry, &stack);
        loadAvoid(model);
        const QString original = kAvoidBehavioursHead + kAvoidLeft + kAvoidRight + kWander + kTail;
        QCOMPARE(model.document().toXml(), original);

        // Add a condition to avoid_left (after its sonar condition).
        const QModelIndex sonar = model.index(0, 0, model.index(0, 0));
        const QModelIndex motor = model.edits().addCondition(sonar, u"motor"_qs);
        QCOMPARE(motor, model.index(1, 0, model.index(0, 0)));
        QCOMPARE(motor.data().toString(), u"motor"_qs);
        const QString added = kAvoidBehavioursHead + kAvoidLeftWithMotor + kAvoidRight + kWander + kTail;
        QCOMPARE(model.document().toXml(), added);
        QCOMPARE(saved(model), added);
        QVERIFY(model.isModified());

        // Move avoid_right above avoid_left.
        QVERIFY(model.edits().moveBehaviour(1, 0));
        const QString moved = kAvoidBehavioursHead + kAvoidRight + kAvoidLeftWithMotor + kWander + kTail;
        QCOMPARE(model.document().toXml(), moved);
        QCOMPARE(saved(model), moved);
        QCOMPARE(model.index(0, 1).data().toString(), u"priority 1"_qs);
        QCOMPARE(model.index(1, 1).data().toString(), u"priority 2"_qs);
        QCOMPARE(stack.undoText(), u"Raise priority of 'avoid_right'"_qs);

        stack.undo();
        QCOMPARE(model.document().toXml(), added);
        QCOMPARE(saved(model), added);
        stack.undo();
        QCOMPARE(model.document().toXml(), original);
        QVERIFY(!model.isModified());
        stack.redo();
        QCOMPARE(model.document().toXml(), added);
        stack.redo();
        QCOMPARE(model.document().toXml(), moved);
        QCOMPARE(saved(model), moved);
        model.markSaved();
        QVERIFY(!model.isModified());
    }

    void invalidValueShowsOnExactlyThatItem()
    {
        QUndoStack stack;
        BehaviourTreeModel model(m_registry, &stack);
        loadAvoid(model);
        QSignalSpy validated(&model, &BehaviourTreeModel::diagnosticsChanged);
        const QModelIndex sonar = model.index(0, 0, model.index(0, 0));
        const QModelIndex direction = model.index(0, 0, sonar);
        QVERIFY(model.setData(direction, u"SONAR_DIRECTION_NWW"_qs));
        QCOMPARE(direction.data().toString(), u"SONAR_DIRECTION_NWW"_qs);
        // Validation runs after the pause, on its own.
        QVERIFY(validated.wait(2000));

        const QString message = u"unknown symbol 'SONAR_DIRECTION_NWW' (did you mean 'SONAR_DIRECTION_NW'?)"_qs;
        QCOMPARE(model.diagnostics().size(), 1);
        const Diagnostic& d = model.diagnostics().front();
        QCOMPARE(d.message, message);
        // Line 11 of the canonical text (the file's comment kept on line 2): the <Constraint> element.
        QCOMPARE(d.line, 11);
        QCOMPARE(d.column, 11);
        QCOMPARE(model.sourceText().split(u'\n').at(10).trimmed(), u"<Constraint value=\"SONAR_DIRECTION_NWW\"/>"_qs);
        QCOMPARE(model.indexForDiagnostic(0), direction);
        QCOMPARE(direction.data(Qt::ToolTipRole).toString(), message);
        QCOMPARE(direction.data(BehaviourTreeModel::DiagnosticsRole).toStringList(), QStringList{message});
        QCOMPARE(direction.data(BehaviourTreeModel::SeverityRole).toInt(), int(Diagnostic::Severity::Error));
        QVERIFY(!direction.data(Qt::DecorationRole).value<QIcon>().isNull());
        QCOMPARE(direction.data(Qt::ForegroundRole).value<QBrush>().color(), QColor(0xC0, 0x1C, 0x28));
        // Nothing else is marked.
        QModelIndexList marked;
        const std::function<void(const QModelIndex&)> collect = [&](const QModelIndex& parent) {
            for (int r = 0; r < model.rowCount(parent); ++r) {
                const QModelIndex i = model.index(r, 0, parent);
                if (i.data(BehaviourTreeModel::SeverityRole).toInt() >= 0 || i.data(Qt::DecorationRole).isValid()
                    || i.data(Qt::ForegroundRole).isValid())
                    marked << i;
                collect(i);
            }
        };
        collect(QModelIndex());
        QCOMPARE(marked, QModelIndexList{direction});
        // The document stays well-formed and round-trips.
        const QString text = saved(model);
        QVERIFY2(text.contains(u"<Constraint value=\"SONAR_DIRECTION_NWW\"/>"_qs), qPrintable(text));

        // Undo clears it again.
        stack.undo();
        model.validateNow();
        QVERIFY(model.diagnostics().isEmpty());
        QCOMPARE(direction.data(BehaviourTreeModel::SeverityRole).toInt(), -1);
        QVERIFY(!direction.data(Qt::DecorationRole).isValid());
    }

    void diagnosticsPointIntoTheLoadedText()
    {
        QUndoStack stack;
        BehaviourTreeModel model(m_registry, &stack);
        auto doc = BehaviourDocument::parse(kProcedures, u"procs.xml"_qs);
        QVERIFY(doc.has_value());
        model.setDocument(*doc, kProcedures);
        QCOMPARE(model.diagnostics().size(), 1);
        const Diagnostic& d = model.diagnostics().front();
        QCOMPARE(d.toString(), u"procs.xml:5:5: unknown sensor 'sonr' (did you mean 'sonar'?)"_qs);
        const QModelIndex sonr = model.index(1, 0, model.index(0, 0));
        QCOMPARE(model.indexForDiagnostic(0), sonr);
        QCOMPARE(sonr.data(Qt::ToolTipRole).toString(), u"unknown sensor 'sonr' (did you mean 'sonar'?)"_qs);

        // Fixing it in the tree: the error goes, positions now refer to the canonical text.
        QVERIFY(model.setData(sonr, u"motor"_qs));
        model.validateNow();
        QCOMPARE(model.diagnostics().size(), 1);
        QCOMPARE(model.diagnostics().front().message, u"the state argument 1 does not stand for a constant: use one of MOTOR_STALLED (0)"_qs);
        QCOMPARE(model.indexForDiagnostic(0), model.index(0, 0, sonr));
        QCOMPARE(model.sourceText(), model.document().toXml());
    }

    void renameFollowsCallsInOneStep()
    {
        QUndoStack stack;
        BehaviourTreeModel model(m_registry, &stack);
        model.setDocument(*BehaviourDocument::parse(kProcedures, u"procs.xml"_qs));
        QVERIFY(model.setData(model.index(1, 0), u"  ahead "_qs));
        QCOMPARE(model.document().behaviours[1].name, u"ahead"_qs);
        QCOMPARE(model.document().behaviours[0].calls[0].behaviour, u"ahead"_qs);
        QCOMPARE(stack.count(), 1);
        QCOMPARE(stack.undoText(), u"Rename behaviour 'forward' to 'ahead'"_qs);
        stack.undo();
        QCOMPARE(model.document().behaviours[1].name, u"forward"_qs);
        QCOMPARE(model.document().behaviours[0].calls[0].behaviour, u"forward"_qs);
    }

    void rejectsTextXmlCannotStore()
    {
        QUndoStack stack;
        BehaviourTreeModel model(m_registry, &stack);
        loadAvoid(model);
        QSignalSpy rejected(&model, &BehaviourTreeModel::editRejected);
        const QModelIndex range = model.index(2, 0, model.index(0, 0, model.index(0, 0)));
        QVERIFY(!model.setData(range, u"   "_qs));
        QCOMPARE(rejected.size(), 1);
        QCOMPARE(rejected.at(0).at(0).toString(), u"a value (a number, a variable or a constant) cannot be empty"_qs);
        QVERIFY(!model.setData(range, QString(u"1\u0001"_qs)));
        QCOMPARE(rejected.at(1).at(0).toString(), u"'1\\x01' contains a character that XML cannot store (U+0001); remove it"_qs);
        QVERIFY(!model.setData(model.index(0, 0), u""_qs));
        QCOMPARE(rejected.at(2).at(0).toString(), u"a behaviour name cannot be empty"_qs);
        QCOMPARE(stack.count(), 0);
        QVERIFY(!model.isModified());
        QVERIFY(!model.edits().addCondition(QModelIndex(), u"sonar"_qs).isValid());
        QCOMPARE(rejected.at(3).at(0).toString(), u"select a behaviour to add the condition to"_qs);
        QVERIFY(!model.edits().addCall(model.index(0, 0), u"mvoe"_qs).isValid());
        QCOMPARE(rejected.at(4).at(0).toString(), u"unknown behaviour 'mvoe' (did you mean 'move'?)"_qs);
    }

    void dragToReorder()
    {
        QUndoStack stack;
        BehaviourTreeModel model(m_registry, &stack);
        loadAvoid(model);
        const QPersistentModelIndex range = model.index(2, 0, model.index(0, 0, model.index(0, 0)));
        std::unique_ptr<QMimeData> mime(model.mimeData({model.index(1, 0)}));
        QVERIFY(mime);
        QVERIFY(mime->hasFormat(BehaviourTreeModel::behaviourMimeType()));
        QVERIFY(model.canDropMimeData(mime.get(), Qt::MoveAction, 0, 0, QModelIndex()));
        QVERIFY(!model.canDropMimeData(mime.get(), Qt::MoveAction, 0, 0, model.index(0, 0, model.index(0, 0))));
        QVERIFY(model.dropMimeData(mime.get(), Qt::MoveAction, 0, 0, QModelIndex()));
        QCOMPARE(model.document().toXml(), kAvoidBehavioursHead + kAvoidRight + kAvoidLeft + kWander + kTail);
        // A persistent index follows its item.
        QCOMPARE(range.parent().parent().row(), 1);
        QCOMPARE(range.data().toString(), u"VAR_AVOID_SONAR_MIN"_qs);
        // Dropping on the end of the list moves to the bottom.
        std::unique_ptr<QMimeData> first(model.mimeData({model.index(0, 0)}));
        QVERIFY(model.dropMimeData(first.get(), Qt::MoveAction, -1, -1, QModelIndex()));
        QCOMPARE(model.document().toXml(), kAvoidBehavioursHead + kAvoidLeft + kWander + kAvoidRight + kTail);
        stack.undo();
        stack.undo();
        QCOMPARE(model.document().toXml(), kAvoidBehavioursHead + kAvoidLeft + kAvoidRight + kWander + kTail);
    }

    void commentsSurviveDragReorderAndSave()
    {
        const QString text = QStringLiteral(R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- priorities -->
<bbl>
  <Robots>
    <Robot name="r" host="localhost" port="6665"/>
  </Robots>
  <Behaviours>
    <!-- A: back off when stalled -->
    <Behaviour name="unstick">
      <Conditions>
        <Condition type="motor">
          <!-- stalled for a cycle -->
          <Constraint value="MOTOR_STALLED"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move">
          <Argument value="-0.2"/>
          <Argument value="0"/>
        </Call>
      </Calls>
    </Behaviour>
    <!-- B: the default -->
    <Behaviour name="forward">
      <Conditions>
        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_ALL"/>
          <Constraint value="SONAR_MIN_RANGE_GREATER_THAN"/>
          <Constraint value="0.5"/>
        </Condition>
      </Conditions>
      <Calls>
        <!-- slowly -->
        <Call behaviour="move">
          <Argument value="0.3"/>
          <Argument value="0"/>
        </Call>
      </Calls>
      <!-- end of B -->
    </Behaviour>
    <!-- nothing after this -->
  </Behaviours>
</bbl>
)");
        QUndoStack stack;
        BehaviourTreeModel model(m_registry, &stack);
        const auto doc = BehaviourDocument::parse(text, u"c.xml"_qs);
        QVERIFY(doc.has_value());
        model.setDocument(*doc, text);
        QCOMPARE(model.document().toXml(), text);

        // Drag B above A: each comment goes with the behaviour it precedes.
        std::unique_ptr<QMimeData> mime(model.mimeData({model.index(1, 0)}));
        QVERIFY(mime);
        QVERIFY(model.dropMimeData(mime.get(), Qt::MoveAction, 0, 0, QModelIndex()));
        QCOMPARE(model.document().behaviours[0].name, u"forward"_qs);
        QCOMPARE(model.document().behaviours[0].comments, QStringList{u" B: the default "_qs});
        QCOMPARE(model.document().behaviours[0].endComments, QStringList{u" end of B "_qs});
        QCOMPARE(model.document().behaviours[0].calls[0].comments, QStringList{u" slowly "_qs});
        QCOMPARE(model.document().behaviours[1].comments, QStringList{u" A: back off when stalled "_qs});
        QCOMPARE(model.document().behaviours[1].conditions[0].constraints[0].comments,
                 QStringList{u" stalled for a cycle "_qs});
        const qsizetype b = text.indexOf(u"    <!-- B"_qs);
        const qsizetype tail = text.indexOf(u"    <!-- nothing"_qs);
        const qsizetype a = text.indexOf(u"    <!-- A"_qs);
        QString reordered = text;
        reordered = text.left(a) + text.mid(b, tail - b) + text.mid(a, b - a) + text.mid(tail);
        QCOMPARE(model.document().toXml(), reordered);
        QCOMPARE(model.sourceText(), reordered);

        // Saved and reloaded, the comments are still where they were.
        const QString file = saved(model);
        QCOMPARE(file, reordered);
        const auto reloaded = BehaviourDocument::parse(file, u"c.xml"_qs);
        QVERIFY(reloaded.has_value());
        QCOMPARE(*reloaded, model.document());

        // Editing a value keeps the comment above it.
        const QModelIndex stalled = model.index(0, 0, model.index(0, 0, model.index(1, 0)));
        QCOMPARE(stalled.data(Qt::EditRole).toString(), u"MOTOR_STALLED"_qs);
        QVERIFY(model.setData(stalled, u"MOTOR_NOT_STALLED"_qs));
        QCOMPARE(model.document().behaviours[1].conditions[0].constraints[0].comments,
                 QStringList{u" stalled for a cycle "_qs});
        stack.undo();

        // A deleted element takes its comment along; undo brings both back.
        QVERIFY(model.edits().removeItem(model.index(0, 0, model.index(0, 0, model.index(1, 0)))));
        QVERIFY(!model.document().toXml().contains(u"stalled for a cycle"_qs));
        stack.undo();
        QCOMPARE(model.document().toXml(), reordered);
        QVERIFY(model.edits().removeItem(model.index(0, 0)));
        QVERIFY(!model.document().toXml().contains(u"B: the default"_qs));
        QVERIFY(!model.document().toXml().contains(u"slowly"_qs));
        QVERIFY(model.document().toXml().contains(u"nothing after this"_qs));
        stack.undo();
        QCOMPARE(model.document().toXml(), reordered);
        // Undoing the move restores the original order with every comment.
        stack.undo();
        QCOMPARE(model.document().toXml(), text);
        stack.redo();
        QCOMPARE(model.document().toXml(), reordered);
    }

    void paletteEntriesInsert()
    {
        QUndoStack stack;
        BehaviourTreeModel model(m_registry, &stack);
        loadAvoid(model);
        const QModelIndex wander = model.index(2, 0);
        QModelIndex condition = model.edits().insertPaletteEntry({PaletteEntry::Kind::Sensor, u"blob"_qs, 2}, wander);
        QCOMPARE(model.document().behaviours[2].conditions.size(), 2);
        const ConditionDecl& blob = model.document().behaviours[2].conditions[1];
        QCOMPARE(blob.type, u"blob"_qs);
        QCOMPARE(blob.constraints.size(), 3);
        QCOMPARE(blob.constraints[0].text, u"COLOR_RED"_qs);
        QCOMPARE(blob.constraints[1].text, u"BLOB_MIN_RANGE_SMALLER_THAN"_qs);
        QCOMPARE(blob.constraints[2].text, u"0"_qs);
        // A variable dropped on a value replaces it.
        QModelIndex range = model.index(2, 0, condition);
        QCOMPARE(model.edits().insertPaletteEntry({PaletteEntry::Kind::Variable, u"VAR_AVOID_SONAR_MIN"_qs, 0}, range), range);
        QCOMPARE(model.document().behaviours[2].conditions[1].constraints[2].text, u"VAR_AVOID_SONAR_MIN"_qs);
        // A behaviour dropped through the MIME route adds a call.
        QMimeData mime;
        mime.setData(PaletteEntry::mimeType(), PaletteEntry{PaletteEntry::Kind::Behaviour, u"stop"_qs, 0}.encode());
        QVERIFY(model.dropMimeData(&mime, Qt::CopyAction, -1, -1, wander));
        QCOMPARE(model.document().behaviours[2].calls.size(), 2);
        QCOMPARE(model.document().behaviours[2].calls[1].behaviour, u"stop"_qs);
        // A constant dropped between two constraints is inserted there.
        QMimeData constant;
        constant.setData(PaletteEntry::mimeType(), PaletteEntry{PaletteEntry::Kind::Constant, u"COLOR_BLUE"_qs, 0}.encode());
        QVERIFY(model.dropMimeData(&constant, Qt::CopyAction, 1, 0, condition));
        QCOMPARE(model.document().behaviours[2].conditions[1].constraints[1].text, u"COLOR_BLUE"_qs);
        QCOMPARE(stack.count(), 4);
        model.validateNow();
        QCOMPARE(model.diagnostics().size(), 1);
        QCOMPARE(model.diagnostics().front().message,
                 u"sensor 'blob' takes 0, 1 or 3 constraints [] or [colour] or [colour, comparison, range] or [colour, relation, other colour], got 4"_qs);
        QCOMPARE(model.indexForDiagnostic(0), condition);
    }

    void numbersShowTheConstantTheyStandFor()
    {
        QUndoStack stack;
        BehaviourTreeModel model(m_registry, &stack);
        auto doc = BehaviourDocument::parse(kNumbers, u"numbers.xml"_qs);
        QVERIFY(doc);
        model.setDocument(*doc, kNumbers);
        QCOMPARE(model.diagnostics(), Diagnostics{});
        const QModelIndex sonar = model.index(0, 0, model.index(0, 0));
        QCOMPARE(model.index(0, 0, sonar).data().toString(), u"7 (SONAR_DIRECTION_NW)"_qs);
        QCOMPARE(model.index(0, 0, sonar).data(Qt::EditRole).toString(), u"7"_qs);
        QCOMPARE(model.index(1, 0, sonar).data().toString(), u"0.0 (SONAR_MIN_RANGE_SMALLER_THAN)"_qs);
        QCOMPARE(model.index(1, 0, sonar).data(Qt::EditRole).toString(), u"0.0"_qs);
        QCOMPARE(model.index(2, 0, sonar).data().toString(), u"1"_qs); // a range: just a number
        const QModelIndex blob = model.index(1, 0, model.index(0, 0));
        QCOMPARE(model.index(0, 0, blob).data().toString(), u"0x00FF00"_qs); // a colour, not a constant group
        QCOMPARE(model.index(1, 0, blob).data().toString(), u"2 (BLOB_NOT_NEAR_COLOR)"_qs);
        const QModelIndex gripper = model.index(2, 0, model.index(0, 0));
        QCOMPARE(model.kindOf(gripper), ItemKind::Call);
        QCOMPARE(model.index(0, 0, gripper).data().toString(), u"1 (GRIPPER_OPEN)"_qs);
        QCOMPARE(model.index(0, 0, gripper).data(Qt::EditRole).toString(), u"1"_qs);
        QCOMPARE(model.index(0, 1, gripper).data().toString(), u"command"_qs);

        // A number that is no constant of the group stays as written, and is an error on the item.
        QVERIFY(model.setData(model.index(0, 0, sonar), u"12"_qs));
        model.validateNow();
        QCOMPARE(model.index(0, 0, sonar).data().toString(), u"12"_qs);
        QCOMPARE(model.index(0, 0, sonar).data(BehaviourTreeModel::DiagnosticsRole).toStringList(),
                 QStringList{u"the direction argument 12 does not stand for a constant: use one of SONAR_DIRECTION_FRONT (0), "
                             "SONAR_DIRECTION_NE (1), SONAR_DIRECTION_E (2), SONAR_DIRECTION_SE (3), SONAR_DIRECTION_BACK (4), "
                             "SONAR_DIRECTION_SW (5), SONAR_DIRECTION_W (6), SONAR_DIRECTION_NW (7), SONAR_DIRECTION_ALL (8)"_qs});
        // Saving keeps the number the user wrote.
        stack.undo();
        QVERIFY(saved(model).contains(u"<Constraint value=\"7\"/>"_qs));
    }

    void aDeviceTheRobotLacksIsAnErrorOnTheCondition()
    {
        // The avoid example's robot has sonars only (its .cfg provides position2d and sonar).
        RunFiles files;
        files.playerConfig = avoidPath("avoid.cfg");
        files.behaviours = avoidPath("avoid.xml");
        files.variables = avoidPath("avoid.var");
        auto run = loadRun(files, m_registry);
        QVERIFY(run);
        QUndoStack stack;
        BehaviourTreeModel model(m_registry, &stack);
        loadAvoid(model);
        RunBinding world = run->binding;
        world.scene = run->setup->scene;
        model.setWorld(world);
        model.validateNow();
        QCOMPARE(model.diagnostics(), Diagnostics{});

        const QModelIndex wander = model.index(2, 0);
        const QModelIndex laser = model.edits().addCondition(wander, u"laser"_qs);
        QVERIFY(laser.isValid());
        model.validateNow();
        QCOMPARE(model.diagnostics().size(), 1);
        const Diagnostic& d = model.diagnostics().front();
        QCOMPARE(d.message, u"robot1 has no laser: add one to its model, or remove this condition"_qs);
        QCOMPARE(d.file, avoidPath("avoid.xml"));
        QCOMPARE(model.indexForDiagnostic(0), laser);
        QCOMPARE(laser.data(BehaviourTreeModel::SeverityRole).toInt(), int(Diagnostic::Severity::Error));
        QCOMPARE(laser.data(BehaviourTreeModel::DiagnosticsRole).toStringList(), QStringList{d.message});

        // Without the world, the document alone is valid.
        model.clearWorld();
        model.validateNow();
        QCOMPARE(model.diagnostics(), Diagnostics{});
        QCOMPARE(laser.data(BehaviourTreeModel::SeverityRole).toInt(), -1);
    }
};

QTEST_MAIN(TestBehaviourTreeModel)
#include "tst_behaviourtreemodel.moc"
