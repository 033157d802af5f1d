#include "core/control/registry.h"
#include "core/formats/behaviourdocument.h"
#include "widgets/behaviouredits.h"
#include "widgets/behaviourtreemodel.h"
#include "widgets/xmlsourceview.h"
#include "widgets/xmltextedit.h"

#include <QListWidget>
#include <QSignalSpy>
#include <QTest>
#include <QTextBlock>
#include <QUndoStack>

using namespace bebal;

namespace {

const QString kStart = QStringLiteral(R"(<bbl>
  <Robots><Robot name="r" host="localhost" port="6665"/></Robots>
  <Behaviours>
    <Behaviour name="go">
      <Conditions><Condition type="motor"><Constraint value="MOTOR_STALLED"/></Condition></Conditions>
      <Calls><Call behaviour="stop"/></Calls>
    </Behaviour>
  </Behaviours>
</bbl>
)");

// Line 5 closes the Condition with the wrong tag.
const QString kBroken = QStringLiteral(R"(<bbl>
  <Robots><Robot name="r" host="localhost" port="6665"/></Robots>
  <Behaviours>
    <Behaviour name="go">
      <Conditions><Condition type="motor"><Constraint value="MOTOR_STALLED"/></Conditon></Conditions>
      <Calls><Call behaviour="stop"/></Calls>
    </Behaviour>
  </Behaviours>
</bbl>
)");

// A second behaviour and a comment, typed by hand.
const QString kEdited = QStringLiteral(R"(<bbl>
  <Robots><Robot name="r" host="localhost" port="6665"/></Robots>
  <Behaviours>
    <!-- typed in the source view -->
    <Behaviour name="go">
      <Conditions><Condition type="motor"><Constraint value="MOTOR_STALLED"/></Condition></Conditions>
      <Calls><Call behaviour="stop"/></Calls>
    </Behaviour>
    <Behaviour name="idle"><Calls><Call behaviour="wait"><Argument value="2"/></Call></Calls></Behaviour>
  </Behaviours>
</bbl>
)");

} // namespace

class TestXmlSourceView : public QObject {
    Q_OBJECT

private:
    std::shared_ptr<Registry> m_registry = Registry::createDefault();

    void load(BehaviourTreeModel& model, const QString& text)
    {
        auto doc = BehaviourDocument::parse(text, u"go.xml"_qs);
        QVERIFY(doc.has_value());
        model.setDocument(*doc, text);
    }

private Q_SLOTS:
    void showsTheModelText()
    {
        QUndoStack stack;
        BehaviourTreeModel model(m_registry, &stack);
        load(model, kStart);
        XmlSourceView view(&model);
        QCOMPARE(view.editor()->toPlainText(), kStart);
        QVERIFY(!view.hasPendingEdit());
        // Edits in the tree regenerate the text.
        QVERIFY(model.edits().addBehaviour(model.index(0, 0)).isValid());
        QCOMPARE(view.editor()->toPlainText(), model.document().toXml());
        QVERIFY(view.editor()->toPlainText().contains(u"<Behaviour name=\"behaviour\"/>"_qs));
        stack.undo();
        QCOMPARE(view.editor()->toPlainText(), model.document().toXml());
    }

    void brokenXmlKeepsTheModelAndReportsTheLine()
    {
        QUndoStack stack;
        BehaviourTreeModel model(m_registry, &stack);
        load(model, kStart);
        XmlSourceView view(&model);
        const QString before = model.document().toXml();
        QSignalSpy failed(&view, &XmlSourceView::parseFailed);
        view.editor()->setPlainText(kBroken);
        QVERIFY(view.hasPendingEdit());
        // Applied by itself after the pause.
        QVERIFY(failed.wait(5000));
        QCOMPARE(view.parseErrors().size(), 1);
        const Diagnostic& error = view.parseErrors().front();
        QCOMPARE(error.toString(), u"go.xml:5:89: not well-formed XML: opening and ending tag mismatch"_qs);
        // Model untouched, nothing on the undo stack, the typed text still there.
        QCOMPARE(model.document().toXml(), before);
        QCOMPARE(stack.count(), 0);
        QCOMPARE(view.editor()->toPlainText(), kBroken);
        // Shown in the list and as a marker on that line.
        QCOMPARE(view.messageList()->count(), 1);
        QCOMPARE(view.messageList()->item(0)->text(), u"line 5, column 89: not well-formed XML: opening and ending tag mismatch"_qs);
        QCOMPARE(view.editor()->markers().size(), 1);
        QCOMPARE(view.editor()->markers().front().line, 5);
        QVERIFY(!view.editor()->extraSelections().isEmpty());
        QCOMPARE(view.editor()->extraSelections().front().cursor.block().blockNumber(), 4);
        // A later validation does not hide the parse error.
        model.validateNow();
        QCOMPARE(view.messageList()->count(), 1);

        // Fixing the text applies it.
        view.editor()->setPlainText(kStart);
        QVERIFY(view.applyNow());
        QVERIFY(view.parseErrors().isEmpty());
        QCOMPARE(view.messageList()->count(), 0);
        QCOMPARE(stack.count(), 0);
    }

    void validXmlReplacesTheDocumentInOneUndoStep()
    {
        QUndoStack stack;
        BehaviourTreeModel model(m_registry, &stack);
        load(model, kStart);
        XmlSourceView view(&model);
        QSignalSpy applied(&view, &XmlSourceView::applied);
        view.editor()->setPlainText(kEdited);
        QVERIFY(view.applyNow());
        QCOMPARE(applied.size(), 1);
        QCOMPARE(stack.count(), 1);
        QCOMPARE(stack.undoText(), u"Edit XML"_qs);
        QCOMPARE(model.rowCount(), 2);
        QCOMPARE(model.document(), *BehaviourDocument::parse(kEdited, u"go.xml"_qs));
        // The typed text (with its comment) stays as typed; diagnostics point into it.
        QCOMPARE(view.editor()->toPlainText(), kEdited);
        QCOMPARE(model.sourceText(), kEdited);
        model.validateNow();
        QCOMPARE(model.diagnostics().size(), 1);
        QCOMPARE(model.diagnostics().front().toString(), u"go.xml:9:5: warning: behaviour 'idle' has no conditions and is never called"_qs);
        QCOMPARE(view.messageList()->count(), 1);
        QCOMPARE(view.editor()->markers().front().line, 9);

        stack.undo();
        QCOMPARE(model.rowCount(), 1);
        QCOMPARE(view.editor()->toPlainText(), kStart);
        stack.redo();
        QCOMPARE(model.rowCount(), 2);
        QCOMPARE(view.editor()->toPlainText(), kEdited);
    }

    void layoutOnlyChangesPushNothing()
    {
        QUndoStack stack;
        BehaviourTreeModel model(m_registry, &stack);
        load(model, kStart);
        XmlSourceView view(&model);
        QString text = kStart;
        text.replace(u"<Behaviours>"_qs, u"<Behaviours>\n\n   "_qs);
        view.editor()->setPlainText(text);
        QVERIFY(view.applyNow());
        QCOMPARE(stack.count(), 0);
        QVERIFY(!model.isModified());
        QCOMPARE(model.sourceText(), text);
        QVERIFY(!view.hasPendingEdit());
    }

    void aCommentIsAnEditThatTreeEditsKeep()
    {
        QUndoStack stack;
        BehaviourTreeModel model(m_registry, &stack);
        load(model, kStart);
        XmlSourceView view(&model);
        QString text = kStart;
        text.replace(u"<Behaviours>"_qs, u"<Behaviours>\n    <!-- nothing but a comment -->"_qs);
        view.editor()->setPlainText(text);
        QVERIFY(view.applyNow());
        QCOMPARE(stack.count(), 1);
        QCOMPARE(stack.undoText(), u"Edit XML"_qs);
        QVERIFY(model.isModified());
        QCOMPARE(model.document().behaviours.front().comments, QStringList{u" nothing but a comment "_qs});
        // A later edit in the tree writes the canonical text, comment included.
        QVERIFY(model.edits().addBehaviour(model.index(0, 0)).isValid());
        QVERIFY(view.editor()->toPlainText().contains(u"<!-- nothing but a comment -->"_qs));
        stack.undo();
        stack.undo();
        QVERIFY(!model.isModified());
        QVERIFY(!view.editor()->toPlainText().contains(u"comment"_qs));
    }

    void revertThrowsTypingAway()
    {
        QUndoStack stack;
        BehaviourTreeModel model(m_registry, &stack);
        load(model, kStart);
        XmlSourceView view(&model);
        view.editor()->setPlainText(kBroken);
        QVERIFY(!view.applyNow());
        view.revert();
        QCOMPARE(view.editor()->toPlainText(), kStart);
        QVERIFY(view.parseErrors().isEmpty());
        QVERIFY(!view.hasPendingEdit());
    }
};

QTEST_MAIN(TestXmlSourceView)
#include "tst_xmlsourceview.moc"
