#include "core/formats/behaviourdocument.h"

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

using namespace bebal;

namespace {

const QString kFile = u"t.xml"_qs;

/// Every diagnostic as `file:line:column: message`, or "<no error>" if it parsed.
QStringList errorsOf(const QString& xml)
{
    const auto result = BehaviourDocument::parse(xml, kFile);
    if (result)
        return {u"<no error>"_qs};
    QStringList out;
    for (const Diagnostic& d : result.error())
        out << d.toString();
    return out;
}

/// A valid file with `behaviours` as the content of <Behaviours> (line 4 onwards).
QString withBehaviours(const QString& behaviours)
{
    return u"<bbl>\n"
           "  <Robots><Robot name=\"r\" host=\"h\" port=\"1\"/></Robots>\n"
           "  <Behaviours>\n"_qs
        + behaviours + u"  </Behaviours>\n</bbl>\n"_qs;
}

QString thesisExample()
{
    QFile f(QStringLiteral(BEBAL_TEST_DATA "/xml/avoid_example.xml"));
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QString::fromUtf8(f.readAll());
}

/// Deterministic pseudo-random bytes (no dependence on the platform's generator).
QByteArray garbage(int size, quint32 seed)
{
    QByteArray out(size, '\0');
    for (int i = 0; i < size; ++i) {
        seed = seed * 1664525u + 1013904223u;
        out[i] = static_cast<char>(seed >> 24);
    }
    return out;
}

const char* const kFeatures = R"(<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE bbl SYSTEM "behaviours.dtd">
<!-- every construct of the format -->
<bbl>
  <Robots>
    <Robot name="r1" host="localhost" port="6665" log_movement="true" timeout="900" max_cycles="9000">ignored</Robot>
    <Robot name="r2" host="10.0.0.2" port="6666"/>
  </Robots>
  <Behaviours>
    <Behaviour name="turn" type="custom">
      <Argument value="VAR_X"/>
      <Conditions/>
      <Calls></Calls>
    </Behaviour>
    <Behaviour name="flee">
      <Conditions>
        <Condition type="bumper" negate="true"><Constraint value="0"/></Condition>
        <Condition type="sonar" negate="false"/>
      </Conditions>
      <Calls><Call behaviour="turn"><Argument value="1">text</Argument></Call><Call behaviour="stop"/></Calls>
    </Behaviour>
    <Behaviour name="idle"/>
  </Behaviours>
</bbl>
)";

} // namespace

class TestBehaviourDocument : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void loadsThesisExample()
    {
        const auto doc = BehaviourDocument::load(QStringLiteral(BEBAL_TEST_DATA "/xml/avoid_example.xml"));
        QVERIFY(doc.has_value());
        QCOMPARE(doc->fileName(), QStringLiteral(BEBAL_TEST_DATA "/xml/avoid_example.xml"));
        QCOMPARE(doc->robots.size(), 1);
        const RobotDecl& robot = doc->robots[0];
        QCOMPARE(robot.name, u"robot1"_qs);
        QCOMPARE(robot.host, u"localhost"_qs);
        QCOMPARE(robot.port, u"6665"_qs);
        QCOMPARE(robot.logMovement, QString());
        QCOMPARE(robot.timeout, QString());
        QCOMPARE(robot.maxCycles, QString());
        QCOMPARE(robot.pos, (SourcePos{4, 3}));

        QCOMPARE(doc->behaviours.size(), 3);
        QCOMPARE(doc->behaviours[0].name, u"avoid_left"_qs);
        QCOMPARE(doc->behaviours[1].name, u"avoid_right"_qs);
        QCOMPARE(doc->behaviours[2].name, u"wander"_qs);
        QCOMPARE(doc->indexOf(u"wander"_qs), 2);
        QCOMPARE(doc->indexOf(u"missing"_qs), -1);

        const BehaviourDecl& left = doc->behaviours[0];
        QCOMPARE(left.pos, (SourcePos{7, 3}));
        QCOMPARE(left.type, QString());
        QVERIFY(left.isCandidate());
        QVERIFY(left.hasConditionsElement);
        QVERIFY(left.hasCallsElement);
        QVERIFY(left.arguments.isEmpty());
        QCOMPARE(left.conditions.size(), 1);
        QCOMPARE(left.conditions[0].type, u"sonar"_qs);
        QCOMPARE(left.conditions[0].negate, false);
        QCOMPARE(left.conditions[0].pos, (SourcePos{9, 7}));
        QCOMPARE(left.conditions[0].constraints.size(), 3);
        QCOMPARE(left.conditions[0].constraints[0].text, u"SONAR_DIRECTION_NW"_qs);
        QCOMPARE(left.conditions[0].constraints[0].pos, (SourcePos{10, 9}));
        QCOMPARE(left.conditions[0].constraints[1].text, u"SONAR_MIN_RANGE_SMALLER_THAN"_qs);
        QCOMPARE(left.conditions[0].constraints[2].text, u"VAR_AVOID_SONAR_MIN"_qs);
        QCOMPARE(left.calls.size(), 1);
        QCOMPARE(left.calls[0].behaviour, u"move"_qs);
        QCOMPARE(left.calls[0].pos, (SourcePos{16, 3}));
        QCOMPARE(left.calls[0].arguments.size(), 2);
        QCOMPARE(left.calls[0].arguments[0].text, u"VAR_AVOID_LEFT_MOVE_SPEED"_qs);
        QCOMPARE(left.calls[0].arguments[1].text, u"VAR_AVOID_LEFT_MOVE_ANGLE"_qs);
        QCOMPARE(left.calls[0].arguments[1].pos, (SourcePos{18, 5}));

        QCOMPARE(doc->behaviours[1].conditions[0].constraints[0].text, u"SONAR_DIRECTION_NE"_qs);
        const BehaviourDecl& wander = doc->behaviours[2];
        QCOMPARE(wander.pos, (SourcePos{37, 1}));
        QCOMPARE(wander.conditions[0].constraints[0].text, u"SONAR_DIRECTION_FRONT"_qs);
        QCOMPARE(wander.conditions[0].constraints[1].text, u"SONAR_MIN_RANGE_GREATER_THAN"_qs);
        QCOMPARE(wander.calls[0].arguments[0].text, u"1.0"_qs);
        QCOMPARE(wander.calls[0].arguments[0].pos, (SourcePos{47, 7}));
        QCOMPARE(wander.calls[0].arguments[1].text, u"0.0"_qs);
    }

    void readsEveryConstruct()
    {
        const auto doc = BehaviourDocument::parse(QString::fromUtf8(kFeatures), kFile);
        QVERIFY2(doc.has_value(), qPrintable(errorsOf(QString::fromUtf8(kFeatures)).join(u'\n')));
        QCOMPARE(doc->fileName(), kFile);
        QCOMPARE(doc->robots.size(), 2);
        QCOMPARE(doc->robots[0].logMovement, u"true"_qs);
        QCOMPARE(doc->robots[0].timeout, u"900"_qs);
        QCOMPARE(doc->robots[0].maxCycles, u"9000"_qs);
        QCOMPARE(doc->robots[1].pos, (SourcePos{7, 5}));
        QCOMPARE(doc->behaviours.size(), 3);

        const BehaviourDecl& turn = doc->behaviours[0];
        QCOMPARE(turn.type, u"custom"_qs);
        QCOMPARE(turn.arguments.size(), 1);
        QCOMPARE(turn.arguments[0].text, u"VAR_X"_qs);
        QCOMPARE(turn.arguments[0].pos, (SourcePos{11, 7}));
        QVERIFY(turn.hasConditionsElement);
        QVERIFY(turn.hasCallsElement);
        QVERIFY(turn.conditions.isEmpty());
        QVERIFY(turn.calls.isEmpty());
        QVERIFY(!turn.isCandidate());

        const BehaviourDecl& flee = doc->behaviours[1];
        QCOMPARE(flee.conditions.size(), 2);
        QCOMPARE(flee.conditions[0].negate, true);
        QCOMPARE(flee.conditions[0].constraints[0].pos, (SourcePos{17, 48}));
        QCOMPARE(flee.conditions[1].negate, false);
        QVERIFY(flee.conditions[1].constraints.isEmpty());
        QCOMPARE(flee.calls.size(), 2);
        QCOMPARE(flee.calls[0].pos, (SourcePos{20, 14}));
        QCOMPARE(flee.calls[0].arguments[0].text, u"1"_qs);
        QCOMPARE(flee.calls[0].arguments[0].pos, (SourcePos{20, 37}));
        QCOMPARE(flee.calls[1].behaviour, u"stop"_qs);
        QCOMPARE(flee.calls[1].pos, (SourcePos{20, 79}));

        const BehaviourDecl& idle = doc->behaviours[2];
        QVERIFY(!idle.hasConditionsElement);
        QVERIFY(!idle.hasCallsElement);
    }

    void acceptsInternalDtdAndBom()
    {
        const QString xml = QChar(0xFEFF) + u"<!DOCTYPE bbl [\n<!ELEMENT bbl (Robots,Behaviours)>\n]>\n"
                                            "<bbl><Robots><Robot name=\"a\" host=\"h\" port=\"1\"/></Robots>\n"
                                            "<Behaviours><Foo/></Behaviours></bbl>"_qs;
        // The BOM is not a column: <Foo/> is at column 13 of line 5.
        QCOMPARE(errorsOf(xml), QStringList{
            u"t.xml:5:13: unknown element 'Foo' in 'Behaviours' (expected 'Behaviour')"_qs});
    }

    void reportsStructuralErrors_data()
    {
        QTest::addColumn<QString>("xml");
        QTest::addColumn<QStringList>("expected");

        QTest::newRow("wrong root typo") << u"<bb1>\n  <Robots><Robot name=\"r\" host=\"h\" port=\"1\"/></Robots>\n"
                                            "  <Behaviours/>\n</bb1>\n"_qs
                                         << QStringList{u"t.xml:1:1: root element must be 'bbl', not 'bb1'"_qs};
        // An unrelated root is not examined further: its content would only add noise.
        QTest::newRow("wrong root unrelated") << u"<?xml version=\"1.0\"?>\n<html><body><p/></body></html>"_qs
                                              << QStringList{u"t.xml:2:1: root element must be 'bbl', not 'html'"_qs};
        QTest::newRow("unknown element, did you mean")
            << withBehaviours(u"    <Behavior name=\"x\"/>\n"_qs)
            << QStringList{u"t.xml:4:5: unknown element 'Behavior' in 'Behaviours' (did you mean 'Behaviour'?)"_qs};
        QTest::newRow("unknown element, expected list")
            << withBehaviours(u"    <Behaviour name=\"x\">\n      <Foo/>\n    </Behaviour>\n"_qs)
            << QStringList{u"t.xml:5:7: unknown element 'Foo' in 'Behaviour' (expected 'Argument', 'Conditions' or 'Calls')"_qs};
        QTest::newRow("unknown element skips its content")
            << withBehaviours(u"    <Foo><Behaviour/><Bar/></Foo>\n"_qs)
            << QStringList{u"t.xml:4:5: unknown element 'Foo' in 'Behaviours' (expected 'Behaviour')"_qs};
        QTest::newRow("element not allowed here")
            << withBehaviours(u"    <Behaviour name=\"x\">\n      <Condition type=\"sonar\"/>\n    </Behaviour>\n"_qs)
            << QStringList{u"t.xml:5:7: element 'Condition' is not allowed in 'Behaviour' (it belongs in 'Conditions')"_qs};
        QTest::newRow("argument not allowed in conditions")
            << withBehaviours(u"    <Behaviour name=\"x\"><Conditions><Argument value=\"1\"/></Conditions></Behaviour>\n"_qs)
            << QStringList{u"t.xml:4:37: element 'Argument' is not allowed in 'Conditions' (it belongs in 'Behaviour' or 'Call')"_qs};
        QTest::newRow("nested bbl")
            << withBehaviours(u"    <bbl/>\n"_qs)
            << QStringList{u"t.xml:4:5: element 'bbl' is not allowed in 'Behaviours' (it must be the root element)"_qs};
        QTest::newRow("element inside #PCDATA element")
            << withBehaviours(u"    <Behaviour name=\"x\">\n      <Argument value=\"1\"><Argument value=\"2\"/></Argument>\n"
                              "    </Behaviour>\n"_qs)
            << QStringList{u"t.xml:5:27: element 'Argument' is not allowed in 'Argument' (it takes no child elements)"_qs};
        QTest::newRow("unknown attribute, did you mean")
            << u"<bbl>\n  <Robots>\n    <Robot name=\"r\" host=\"h\" prot=\"1\"/>\n  </Robots>\n  <Behaviours/>\n</bbl>"_qs
            << QStringList{u"t.xml:3:5: missing required attribute 'port' on 'Robot'"_qs,
                           u"t.xml:3:30: unknown attribute 'prot' on 'Robot' (did you mean 'port'?)"_qs};
        QTest::newRow("unknown attribute, allowed list")
            << withBehaviours(u"    <Behaviour name=\"x\" priority=\"2\"/>\n"_qs)
            << QStringList{u"t.xml:4:25: unknown attribute 'priority' on 'Behaviour' (allowed: name, type, weight)"_qs};
        QTest::newRow("attribute on element without attributes")
            << u"<bbl version='1'>\n  <Robots><Robot name=\"r\" host=\"h\" port=\"1\"/></Robots>\n  <Behaviours/>\n</bbl>"_qs
            << QStringList{u"t.xml:1:6: unknown attribute 'version' on 'bbl' ('bbl' takes no attributes)"_qs};
        QTest::newRow("missing required attributes")
            << withBehaviours(u"    <Behaviour>\n      <Conditions><Condition type=\"s\"><Constraint/></Condition></Conditions>\n"
                              "      <Calls><Call/></Calls>\n    </Behaviour>\n"_qs)
            << QStringList{u"t.xml:4:5: missing required attribute 'name' on 'Behaviour'"_qs,
                           u"t.xml:5:39: missing required attribute 'value' on 'Constraint'"_qs,
                           u"t.xml:6:14: missing required attribute 'behaviour' on 'Call'"_qs};
        QTest::newRow("empty names")
            << withBehaviours(u"    <Behaviour name=\"  \">\n      <Conditions><Condition type=\"\"/></Conditions>\n"
                              "      <Calls><Call behaviour=\"\"/></Calls>\n    </Behaviour>\n"_qs)
            << QStringList{u"t.xml:4:16: empty 'name' attribute on 'Behaviour'"_qs,
                           u"t.xml:5:30: empty 'type' attribute on 'Condition'"_qs,
                           u"t.xml:6:20: empty 'behaviour' attribute on 'Call'"_qs};
        QTest::newRow("empty robot name")
            << u"<bbl><Robots>\n<Robot name='' host='h' port='1'/>\n</Robots><Behaviours/></bbl>"_qs
            << QStringList{u"t.xml:2:8: empty 'name' attribute on 'Robot'"_qs};
        QTest::newRow("duplicate robots")
            << u"<bbl>\n<Robots><Robot name='a' host='h' port='1'/></Robots>\n"
               "<Robots><Robot name='b' host='h' port='1'/></Robots>\n<Behaviours/>\n</bbl>"_qs
            << QStringList{u"t.xml:3:1: duplicate 'Robots' section (a file has exactly one)"_qs};
        QTest::newRow("duplicate behaviours")
            << u"<bbl>\n<Robots><Robot name='a' host='h' port='1'/></Robots>\n<Behaviours/>\n<Behaviours/>\n</bbl>"_qs
            << QStringList{u"t.xml:4:1: duplicate 'Behaviours' section (a file has exactly one)"_qs};
        QTest::newRow("missing robots")
            << u"<bbl>\n  <Behaviours/>\n</bbl>"_qs
            << QStringList{u"t.xml:1:1: missing 'Robots' section in 'bbl' (add one before 'Behaviours')"_qs};
        QTest::newRow("missing behaviours")
            << u"<bbl>\n  <Robots><Robot name='a' host='h' port='1'/></Robots>\n</bbl>"_qs
            << QStringList{u"t.xml:1:1: missing 'Behaviours' section in 'bbl' (add one after 'Robots')"_qs};
        QTest::newRow("empty bbl")
            << u"<bbl/>"_qs
            << QStringList{u"t.xml:1:1: missing 'Robots' section in 'bbl' (add one before 'Behaviours')"_qs,
                           u"t.xml:1:1: missing 'Behaviours' section in 'bbl' (add one after 'Robots')"_qs};
        QTest::newRow("robots without robot")
            << u"<bbl>\n  <Robots>\n  </Robots>\n  <Behaviours/>\n</bbl>"_qs
            << QStringList{u"t.xml:2:3: 'Robots' has no 'Robot' (add at least one)"_qs};
        QTest::newRow("sections out of order")
            << u"<bbl>\n  <Behaviours/>\n  <Robots><Robot name='a' host='h' port='1'/></Robots>\n</bbl>"_qs
            << QStringList{u"t.xml:3:3: 'Robots' must come before 'Behaviours' in 'bbl'"_qs};
        QTest::newRow("argument after conditions")
            << withBehaviours(u"    <Behaviour name=\"x\">\n      <Conditions/>\n      <Argument value=\"1\"/>\n"
                              "    </Behaviour>\n"_qs)
            << QStringList{u"t.xml:6:7: 'Argument' must come before 'Conditions' in 'Behaviour'"_qs};
        QTest::newRow("argument after calls")
            << withBehaviours(u"    <Behaviour name=\"x\"><Calls/><Argument value=\"1\"/></Behaviour>\n"_qs)
            << QStringList{u"t.xml:4:33: 'Argument' must come before 'Calls' in 'Behaviour'"_qs};
        QTest::newRow("conditions after calls")
            << withBehaviours(u"    <Behaviour name=\"x\">\n      <Calls/>\n      <Conditions/>\n    </Behaviour>\n"_qs)
            << QStringList{u"t.xml:6:7: 'Conditions' must come before 'Calls' in 'Behaviour'"_qs};
        QTest::newRow("duplicate conditions and calls")
            << withBehaviours(u"    <Behaviour name=\"x\">\n      <Conditions/>\n      <Conditions/>\n      <Calls/>\n"
                              "      <Calls/>\n    </Behaviour>\n"_qs)
            << QStringList{u"t.xml:6:7: duplicate 'Conditions' in 'Behaviour' (merge them into one)"_qs,
                           u"t.xml:8:7: duplicate 'Calls' in 'Behaviour' (merge them into one)"_qs};
        QTest::newRow("text where only elements are allowed")
            << withBehaviours(u"    hello   world\n    <Behaviour name=\"x\">more text that is quite long</Behaviour>\n"_qs)
            << QStringList{u"t.xml:4:5: unexpected text 'hello world' in 'Behaviours' (only elements are allowed here)"_qs,
                           u"t.xml:5:25: unexpected text 'more text that is qu...' in 'Behaviour' (only elements are allowed here)"_qs};
        QTest::newRow("cdata where only elements are allowed")
            << u"<bbl><![CDATA[x]]><Robots><Robot name='a' host='h' port='1'/></Robots><Behaviours/></bbl>"_qs
            << QStringList{u"t.xml:1:6: unexpected text 'x' in 'bbl' (only elements are allowed here)"_qs};
        QTest::newRow("invalid negate")
            << withBehaviours(u"    <Behaviour name=\"x\"><Conditions>\n      <Condition type=\"bumper\" negate=\"yes\"/>\n"
                              "    </Conditions></Behaviour>\n"_qs)
            << QStringList{u"t.xml:5:32: invalid value 'yes' for 'negate' on 'Condition' (use 'true' or 'false')"_qs};
        QTest::newRow("not well-formed")
            << u"<bbl>\n  <Robots>\n    <Robot name=\"r\" host=\"h\" port=\"1\">\n  </Robots>\n"_qs
            << QStringList{u"t.xml:4:12: not well-formed XML: opening and ending tag mismatch"_qs};
        QTest::newRow("duplicate attribute")
            << u"<bbl>\n<Robots><Robot name='a' name='b' host='h' port='1'/></Robots>"_qs
            << QStringList{u"t.xml:2:53: not well-formed XML: attribute 'name' redefined"_qs};
        QTest::newRow("undeclared entity")
            << withBehaviours(u"    <Behaviour name=\"a&b;\"/>\n"_qs)
            << QStringList{u"t.xml:4:26: not well-formed XML: entity 'b' not declared"_qs};
        // With an external DTD the reader cannot know the entity, so it reaches us as text.
        QTest::newRow("unresolved entity")
            << u"<!DOCTYPE bbl SYSTEM \"behaviours.dtd\">\n<bbl><Robots><Robot name='a' host='h' port='1'>&foo;</Robot>"
               "</Robots>\n<Behaviours> &bar; </Behaviours></bbl>"_qs
            << QStringList{u"t.xml:3:14: unexpected text '&bar;' in 'Behaviours' (only elements are allowed here)"_qs};
        QTest::newRow("structural errors, then a syntax error")
            << u"<bbl>\n  <Robots>\n    <Robt name=\"r\"/>\n  </Robots>\n  <Behaviours>\n    <Behaviour name=\"a\" x=\"1\">\n"
               "  </Behaviours>\n</bbl>\n"_qs
            << QStringList{u"t.xml:2:3: 'Robots' has no 'Robot' (add at least one)"_qs,
                           u"t.xml:3:5: unknown element 'Robt' in 'Robots' (did you mean 'Robot'?)"_qs,
                           u"t.xml:6:25: unknown attribute 'x' on 'Behaviour' (allowed: name, type, weight)"_qs,
                           u"t.xml:7:16: not well-formed XML: opening and ending tag mismatch"_qs};
        QTest::newRow("text after the root")
            << u"<bbl><Robots><Robot name='a' host='h' port='1'/></Robots><Behaviours/></bbl>\n<bbl/>"_qs
            << QStringList{u"t.xml:2:7: not well-formed XML: extra content at end of document"_qs};
        QTest::newRow("declaration only")
            << u"<?xml version=\"1.0\"?>\n<!-- nothing -->\n"_qs
            << QStringList{u"t.xml:3:1: missing root element: expected a <bbl> document"_qs};
        QTest::newRow("empty")
            << QString() << QStringList{u"t.xml: empty file: expected a <bbl> document"_qs};
        QTest::newRow("blank")
            << u" \n\t\r\n"_qs << QStringList{u"t.xml: empty file: expected a <bbl> document"_qs};
        QTest::newRow("control character")
            << u"<bbl>\u0001</bbl>"_qs << QStringList{u"t.xml:1:6: not well-formed XML: invalid character U+0001"_qs};
        QTest::newRow("unpaired surrogate")
            << withBehaviours(u"    <Behaviour name=\"x\"/>"_qs + QChar(0xD800) + u"\n"_qs)
            << QStringList{u"t.xml:4:26: not well-formed XML: invalid character U+D800"_qs};
    }
    void reportsStructuralErrors()
    {
        QFETCH(QString, xml);
        QFETCH(QStringList, expected);
        QCOMPARE(errorsOf(xml), expected);
    }

    void columnsCountTabsAndUtf16Units()
    {
        // Tabs are one column; CRLF and a lone CR both end a line; '😀' is two UTF-16 units.
        const QString xml = u"<bbl>\r\n  <Robots>\r"
                            "\t<Robot name=\"r\"\n"
                            "\t       host=\"h\" port=\"1\"\r\n"
                            "\t       colour=\"red\"/>\n"
                            "  </Robots>\n"
                            "  <Behaviours><Behaviour name=\"\u00e4\U0001F600\"><Foo/></Behaviour></Behaviours>\n"
                            "</bbl>\n"_qs;
        QCOMPARE(errorsOf(xml), (QStringList{
            u"t.xml:5:9: unknown attribute 'colour' on 'Robot' (allowed: name, host, port, log_movement, timeout, max_cycles)"_qs,
            u"t.xml:7:37: unknown element 'Foo' in 'Behaviour' (expected 'Argument', 'Conditions' or 'Calls')"_qs}));
        const auto doc = BehaviourDocument::parse(QString(xml).replace(u" colour=\"red\""_qs, QString()), kFile);
        QVERIFY(!doc.has_value());
        QCOMPARE(doc.error().size(), 1);
        QCOMPARE(doc.error()[0].line, 7);
    }

    void textInPcdataElementsIsIgnored()
    {
        const auto doc = BehaviourDocument::parse(
            withBehaviours(u"    <Behaviour name=\"b\"><Argument value=\"1\">one &amp; <![CDATA[two]]></Argument>"
                           "<Calls><Call behaviour=\"move\"><Argument value=\"2\">x</Argument></Call></Calls></Behaviour>\n"_qs),
            kFile);
        QVERIFY(doc.has_value());
        QCOMPARE(doc->behaviours[0].arguments[0].text, u"1"_qs);
        QCOMPARE(doc->behaviours[0].calls[0].arguments[0].text, u"2"_qs);
    }

    void negateValues()
    {
        const auto doc = BehaviourDocument::parse(
            withBehaviours(u"    <Behaviour name=\"b\"><Conditions><Condition type=\"a\" negate=\"true\"/>"
                           "<Condition type=\"b\" negate=\"false\"/><Condition type=\"c\"/></Conditions></Behaviour>\n"_qs),
            kFile);
        QVERIFY(doc.has_value());
        QCOMPARE(doc->behaviours[0].conditions.size(), 3);
        QCOMPARE(doc->behaviours[0].conditions[0].negate, true);
        QCOMPARE(doc->behaviours[0].conditions[1].negate, false);
        QCOMPARE(doc->behaviours[0].conditions[2].negate, false);
        QVERIFY(doc->toXml().contains(u"<Condition type=\"a\" negate=\"true\"/>"_qs));
        QVERIFY(!doc->toXml().contains(u"negate=\"false\""_qs));
    }

    void collectsErrorsUpToALimit()
    {
        QString body;
        for (int i = 0; i < 150; ++i)
            body += u"    <Foo/>\n"_qs;
        const QStringList errors = errorsOf(withBehaviours(body));
        QCOMPARE(errors.size(), 101);
        QCOMPARE(errors[0], u"t.xml:4:5: unknown element 'Foo' in 'Behaviours' (expected 'Behaviour')"_qs);
        QCOMPARE(errors[99], u"t.xml:103:5: unknown element 'Foo' in 'Behaviours' (expected 'Behaviour')"_qs);
        QCOMPARE(errors[100], u"t.xml:104:5: too many errors, stopped after 100"_qs);
    }

    void canonicalOutput()
    {
        BehaviourDocument d;
        d.robots.append(RobotDecl{u"r1"_qs, u"localhost"_qs, u"6665"_qs, u"true"_qs, QString(), u"500"_qs, {}});
        BehaviourDecl avoid;
        avoid.name = u"avoid"_qs;
        ConditionDecl c;
        c.type = u"sonar"_qs;
        c.negate = true;
        c.constraints = {ValueRef{u"SONAR_DIRECTION_NW"_qs, {}}, ValueRef{u"1.0"_qs, {}}};
        avoid.conditions.append(c);
        avoid.calls.append(CallDecl{u"move"_qs, {ValueRef{u"0.2"_qs, {}}, ValueRef{u"15"_qs, {}}}, {}});
        avoid.calls.append(CallDecl{u"stop"_qs, {}, {}});
        d.behaviours.append(avoid);
        BehaviourDecl proc;
        proc.name = u"spin"_qs;
        proc.type = u"custom"_qs;
        proc.arguments = {ValueRef{u"3"_qs, {}}};
        proc.hasCallsElement = true;
        d.behaviours.append(proc);
        BehaviourDecl idle;
        idle.name = u"idle"_qs;
        d.behaviours.append(idle);

        const QString expected = QString::fromUtf8(R"(<?xml version="1.0" encoding="UTF-8"?>
<bbl>
  <Robots>
    <Robot name="r1" host="localhost" port="6665" log_movement="true" max_cycles="500"/>
  </Robots>
  <Behaviours>
    <Behaviour name="avoid">
      <Conditions>
        <Condition type="sonar" negate="true">
          <Constraint value="SONAR_DIRECTION_NW"/>
          <Constraint value="1.0"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move">
          <Argument value="0.2"/>
          <Argument value="15"/>
        </Call>
        <Call behaviour="stop"/>
      </Calls>
    </Behaviour>
    <Behaviour name="spin" type="custom">
      <Argument value="3"/>
      <Calls/>
    </Behaviour>
    <Behaviour name="idle"/>
  </Behaviours>
</bbl>
)");
        QCOMPARE(d.toXml(), expected);
        QCOMPARE(BehaviourDocument().toXml(),
                 u"<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<bbl>\n  <Robots/>\n  <Behaviours/>\n</bbl>\n"_qs);
        const auto back = BehaviourDocument::parse(expected, kFile);
        QVERIFY(back.has_value());
        QCOMPARE(*back, d);
        QCOMPARE(back->toXml(), expected);
    }

    void commentsStayWithTheirElements()
    {
        const QString xml = QString::fromUtf8(R"(<?xml version="1.0"?>
<!-- head -->
<bbl>
  <!-- robots -->
  <Robots>
    <!-- r1 --><Robot name="r1" host="localhost" port="6665"><!-- inside r1 --></Robot>
    <!-- end of robots -->
  </Robots>
  <Behaviours>
    <!-- first: flee -->
    <Behaviour name="flee">
      <!-- arg --><Argument value="1"/>
      <!-- conditions -->
      <Conditions>
        <!-- bumper -->
        <Condition type="bumper"><!-- zero --><Constraint value="0"/><!-- end of bumper --></Condition>
        <!-- end of conditions -->
      </Conditions>
      <!-- calls -->
      <Calls><!-- stop --><Call behaviour="stop"><!-- end of stop --></Call><!-- end of calls --></Calls>
      <!-- end of flee -->
    </Behaviour>
    <!-- second:
         idle -->
    <Behaviour name="idle"/>
    <!-- end of behaviours -->
  </Behaviours>
  <!-- end of bbl -->
</bbl>
<!-- tail -->
)");
        const auto doc = BehaviourDocument::parse(xml, kFile);
        QVERIFY2(doc.has_value(), qPrintable(doc ? QString() : doc.error().front().toString()));
        QCOMPARE(doc->leadingComments, QStringList{u" head "_qs});
        QCOMPARE(doc->robotsComments, QStringList{u" robots "_qs});
        QCOMPARE(doc->robots[0].comments, (QStringList{u" r1 "_qs, u" inside r1 "_qs}));
        QCOMPARE(doc->robotsEndComments, QStringList{u" end of robots "_qs});
        const BehaviourDecl& flee = doc->behaviours[0];
        QCOMPARE(flee.comments, QStringList{u" first: flee "_qs});
        QCOMPARE(flee.arguments[0].comments, QStringList{u" arg "_qs});
        QCOMPARE(flee.conditionsComments, QStringList{u" conditions "_qs});
        QCOMPARE(flee.conditions[0].comments, QStringList{u" bumper "_qs});
        QCOMPARE(flee.conditions[0].constraints[0].comments, QStringList{u" zero "_qs});
        QCOMPARE(flee.conditions[0].endComments, QStringList{u" end of bumper "_qs});
        QCOMPARE(flee.conditionsEndComments, QStringList{u" end of conditions "_qs});
        QCOMPARE(flee.callsComments, QStringList{u" calls "_qs});
        QCOMPARE(flee.calls[0].comments, QStringList{u" stop "_qs});
        QCOMPARE(flee.calls[0].endComments, QStringList{u" end of stop "_qs});
        QCOMPARE(flee.callsEndComments, QStringList{u" end of calls "_qs});
        QCOMPARE(flee.endComments, QStringList{u" end of flee "_qs});
        QCOMPARE(doc->behaviours[1].comments, QStringList{u" second:\n         idle "_qs});
        QCOMPARE(doc->behavioursEndComments, QStringList{u" end of behaviours "_qs});
        QCOMPARE(doc->endComments, QStringList{u" end of bbl "_qs});
        QCOMPARE(doc->trailingComments, QStringList{u" tail "_qs});

        const QString expected = QString::fromUtf8(R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- head -->
<bbl>
  <!-- robots -->
  <Robots>
    <!-- r1 -->
    <!-- inside r1 -->
    <Robot name="r1" host="localhost" port="6665"/>
    <!-- end of robots -->
  </Robots>
  <Behaviours>
    <!-- first: flee -->
    <Behaviour name="flee">
      <!-- arg -->
      <Argument value="1"/>
      <!-- conditions -->
      <Conditions>
        <!-- bumper -->
        <Condition type="bumper">
          <!-- zero -->
          <Constraint value="0"/>
          <!-- end of bumper -->
        </Condition>
        <!-- end of conditions -->
      </Conditions>
      <!-- calls -->
      <Calls>
        <!-- stop -->
        <Call behaviour="stop">
          <!-- end of stop -->
        </Call>
        <!-- end of calls -->
      </Calls>
      <!-- end of flee -->
    </Behaviour>
    <!-- second:
         idle -->
    <Behaviour name="idle"/>
    <!-- end of behaviours -->
  </Behaviours>
  <!-- end of bbl -->
</bbl>
<!-- tail -->
)");
        QCOMPARE(doc->toXml(), expected);
        const auto back = BehaviourDocument::parse(expected, kFile);
        QVERIFY(back.has_value());
        QCOMPARE(*back, *doc);
        QCOMPARE(back->toXml(), expected);

        // Comments are content: a document without them is a different one.
        BehaviourDocument bare = *doc;
        bare.behaviours[0].conditions[0].constraints[0].comments.clear();
        QVERIFY(!(bare == *doc));
        // Without its comments, it is the document the same text without them gives.
        QString stripped = xml;
        stripped.remove(QRegularExpression(QStringLiteral("<!--.*?-->"), QRegularExpression::DotMatchesEverythingOption));
        const auto plain = BehaviourDocument::parse(stripped, kFile);
        QVERIFY(plain.has_value());
        QCOMPARE(doc->withoutComments(), *plain);
        QVERIFY(!plain->toXml().contains(u"<!--"_qs));
        // Only an empty container gets the empty-element form.
        BehaviourDocument empty;
        empty.behavioursEndComments << u" none yet "_qs;
        QCOMPARE(empty.toXml(), u"<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<bbl>\n  <Robots/>\n  <Behaviours>\n"
                                "    <!-- none yet -->\n  </Behaviours>\n</bbl>\n"_qs);
    }

    void roundTrips_data()
    {
        QTest::addColumn<QString>("xml");
        QTest::newRow("thesis") << thesisExample();
        QTest::newRow("features") << QString::fromUtf8(kFeatures);
    }
    void roundTrips()
    {
        QFETCH(QString, xml);
        const auto original = BehaviourDocument::parse(xml, kFile);
        QVERIFY(original.has_value());
        const QString canonical = original->toXml();
        const auto reloaded = BehaviourDocument::parse(canonical, kFile);
        QVERIFY(reloaded.has_value());
        QCOMPARE(*reloaded, *original);
        QCOMPARE(reloaded->toXml(), canonical); // idempotent
        for (qsizetype i = 0; i < original->behaviours.size(); ++i) {
            QCOMPARE(reloaded->behaviours[i].hasConditionsElement, original->behaviours[i].hasConditionsElement);
            QCOMPARE(reloaded->behaviours[i].hasCallsElement, original->behaviours[i].hasCallsElement);
        }
    }

    void escapesAttributes()
    {
        const QString nasty = u"a & b < c \" d ' e > f\tg\nh"_qs;
        BehaviourDocument d;
        d.robots.append(RobotDecl{nasty, u"h&h"_qs, u"<1>"_qs, {}, {}, {}, {}});
        BehaviourDecl b;
        b.name = u"x\"y"_qs;
        b.arguments = {ValueRef{nasty, {}}};
        b.conditions.append(ConditionDecl{u"s<"_qs, false, {ValueRef{nasty, {}}}, {}});
        b.calls.append(CallDecl{u"&amp;"_qs, {ValueRef{nasty, {}}}, {}});
        d.behaviours.append(b);
        const QString xml = d.toXml();
        QVERIFY(xml.contains(u"name=\"a &amp; b &lt; c &quot; d ' e &gt; f&#9;g&#10;h\""_qs));
        QVERIFY(xml.contains(u"behaviour=\"&amp;amp;\""_qs));
        const auto back = BehaviourDocument::parse(xml, kFile);
        QVERIFY(back.has_value());
        QCOMPARE(*back, d);
        QCOMPARE(back->robots[0].name, nasty);
        QCOMPARE(back->behaviours[0].calls[0].behaviour, u"&amp;"_qs);
        QCOMPARE(back->toXml(), xml);
    }

    void deepNestingStops()
    {
        constexpr int kLevels = 100000;
        QString xml = u"<bbl>"_qs;
        xml.reserve(5 + kLevels * 7 + 6);
        for (int i = 0; i < kLevels; ++i)
            xml += u"<x>"_qs;
        for (int i = 0; i < kLevels; ++i)
            xml += u"</x>"_qs;
        xml += u"</bbl>"_qs;
        // bbl is level 1, so the 64th <x> is the 65th level: offset 5 + 63 * 3 = 194.
        QCOMPARE(errorsOf(xml), (QStringList{u"t.xml:1:6: unknown element 'x' in 'bbl' (expected 'Robots' or 'Behaviours')"_qs,
                                             u"t.xml:1:195: nesting too deep: more than 64 levels of elements"_qs}));
        // Unterminated, and made of elements the format knows.
        QString open = u"<bbl>"_qs;
        for (int i = 0; i < kLevels; ++i)
            open += u"<bbl>"_qs;
        QCOMPARE(errorsOf(open), (QStringList{u"t.xml:1:6: element 'bbl' is not allowed in 'bbl' (it must be the root element)"_qs,
                                              u"t.xml:1:321: nesting too deep: more than 64 levels of elements"_qs}));
    }

    void garbageNeverCrashes()
    {
        for (quint32 seed = 1; seed <= 200; ++seed) {
            const QByteArray bytes = garbage(static_cast<int>(seed * 37 % 4096) + 1, seed);
            for (const QString& text : {QString::fromLatin1(bytes), QString::fromUtf8(bytes)}) {
                const auto result = BehaviourDocument::parse(text, kFile);
                QVERIFY(!result.has_value());
                QVERIFY(!result.error().isEmpty());
                QVERIFY(hasErrors(result.error()));
            }
        }
        // Every strict prefix of a valid file is an error, never a half-loaded document.
        const QString thesis = thesisExample();
        const qsizetype end = thesis.lastIndexOf(u"</bbl>"_qs) + 6;
        for (qsizetype n = 0; n < end; ++n) {
            const auto result = BehaviourDocument::parse(thesis.left(n), kFile);
            QVERIFY2(!result.has_value(), qPrintable(QString::number(n)));
        }
        // Mutations: any outcome is fine as long as a success round-trips.
        for (quint32 seed = 1; seed <= 500; ++seed) {
            QString text = thesis;
            const QByteArray noise = garbage(8, seed);
            for (int k = 0; k < 4; ++k) {
                const auto at = static_cast<qsizetype>(static_cast<quint8>(noise[k * 2]) * 7 % text.size());
                text[at] = QChar(u"<>/=\"' &;xX\n"[static_cast<quint8>(noise[k * 2 + 1]) % 12]);
            }
            const auto result = BehaviourDocument::parse(text, kFile);
            if (result) {
                const auto again = BehaviourDocument::parse(result->toXml(), kFile);
                QVERIFY(again.has_value());
                QCOMPARE(*again, *result);
            } else {
                QVERIFY(!result.error().isEmpty());
            }
        }
    }

    void entityExpansionIsBounded()
    {
        QString xml = u"<!DOCTYPE bbl [\n<!ENTITY a \"aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa\">\n"_qs;
        QChar prev = u'a';
        for (char16_t c = u'b'; c <= u'k'; ++c) {
            xml += QStringLiteral("<!ENTITY %1 \"").arg(QChar(c));
            for (int i = 0; i < 10; ++i)
                xml += u'&' + QString(prev) + u';';
            xml += u"\">\n"_qs;
            prev = QChar(c);
        }
        xml += u"]>\n<bbl><Robots><Robot name='a' host='h' port='1'/></Robots><Behaviours>"
               "<Behaviour name=\"&k;\"/></Behaviours></bbl>"_qs;
        const auto result = BehaviourDocument::parse(xml, kFile);
        QVERIFY(!result.has_value());
        QCOMPARE(result.error().size(), 1);
        QVERIFY(result.error()[0].message.startsWith(u"not well-formed XML: "_qs));
    }

    void handlesLargeFiles()
    {
        QString body;
        for (int i = 0; i < 20000; ++i)
            body += QStringLiteral("    <Behaviour name=\"b%1\"><Calls><Call behaviour=\"stop\"/></Calls></Behaviour>\n").arg(i);
        const auto doc = BehaviourDocument::parse(withBehaviours(body), kFile);
        QVERIFY(doc.has_value());
        QCOMPARE(doc->behaviours.size(), 20000);
        QCOMPARE(doc->behaviours.last().pos, (SourcePos{20003, 5}));
        QCOMPARE(doc->indexOf(u"b19999"_qs), 19999);
    }

    void loadReportsUnreadableFiles()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString missing = dir.filePath(u"missing.xml"_qs);
        auto result = BehaviourDocument::load(missing);
        QVERIFY(!result.has_value());
        QCOMPARE(result.error().size(), 1);
        QCOMPARE(result.error()[0].line, 0);
        QCOMPARE(result.error()[0].toString(), missing + u": cannot read the file: No such file or directory"_qs);

        result = BehaviourDocument::load(dir.path());
        QVERIFY(!result.has_value());
        QCOMPARE(result.error()[0].toString(), dir.path() + u": cannot read the file: it is a directory"_qs);

        const QString empty = dir.filePath(u"empty.xml"_qs);
        QFile(empty).open(QIODevice::WriteOnly);
        result = BehaviourDocument::load(empty);
        QVERIFY(!result.has_value());
        QCOMPARE(result.error()[0].toString(), empty + u": empty file: expected a <bbl> document"_qs);
    }

    void loadChecksEncoding()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(u"bad.xml"_qs);
        const auto write = [&path](const QByteArray& bytes) {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
            f.write(bytes);
        };
        write(QByteArray("<bbl>\n  \xC3\x28 ") + garbage(3000, 7));
        auto result = BehaviourDocument::load(path);
        QVERIFY(!result.has_value());
        QCOMPARE(result.error()[0].toString(), path + u":2:3: invalid UTF-8 byte sequence (save the file as UTF-8)"_qs);

        write("<?xml version='1.0' encoding='EBCDIC-XYZ'?><bbl/>");
        result = BehaviourDocument::load(path);
        QVERIFY(!result.has_value());
        QCOMPARE(result.error()[0].toString(), path + u":1:1: unsupported encoding 'EBCDIC-XYZ' (save the file as UTF-8)"_qs);

        // Latin-1 declared: 'é' (0xE9) decodes to the right character.
        write("<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n<bbl><Robots><Robot name=\"caf\xE9\" host=\"h\" port=\"1\"/>"
              "</Robots><Behaviours/></bbl>");
        result = BehaviourDocument::load(path);
        QVERIFY(result.has_value());
        QCOMPARE(result->robots[0].name, u"caf\u00e9"_qs);

        // UTF-8 with a BOM.
        write("\xEF\xBB\xBF<bbl><Robots><Robot name=\"\xC3\xA9\" host=\"h\" port=\"1\"/></Robots><Behaviours/></bbl>");
        result = BehaviourDocument::load(path);
        QVERIFY(result.has_value());
        QCOMPARE(result->robots[0].name, u"\u00e9"_qs);
    }

    void savesAtomically()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const auto doc = BehaviourDocument::parse(thesisExample(), kFile);
        QVERIFY(doc.has_value());

        const QString path = dir.filePath(u"out.xml"_qs);
        QCOMPARE(doc->save(path), std::nullopt);
        QFile written(path);
        QVERIFY(written.open(QIODevice::ReadOnly));
        QCOMPARE(QString::fromUtf8(written.readAll()), doc->toXml());
        const auto loaded = BehaviourDocument::load(path);
        QVERIFY(loaded.has_value());
        QCOMPARE(*loaded, *doc);

        // The parent directory does not exist.
        const QString noDir = dir.filePath(u"no/such/dir/out.xml"_qs);
        std::optional<QString> error = doc->save(noDir);
        QVERIFY(error.has_value());
        QVERIFY2(error->startsWith(u"cannot write '"_qs + noDir + u"': "_qs), qPrintable(*error));
        QVERIFY(!QFile::exists(noDir));

        // The target is a directory: nothing replaces it and no temporary file is left behind.
        const QString sub = dir.filePath(u"sub"_qs);
        QVERIFY(QDir(dir.path()).mkdir(u"sub"_qs));
        error = doc->save(sub);
        QVERIFY(error.has_value());
        QVERIFY(error->startsWith(u"cannot write '"_qs + sub + u"': "_qs));
        QVERIFY(QFileInfo(sub).isDir());
        QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden),
                 (QStringList{u"out.xml"_qs, u"sub"_qs}));

        // A character XML cannot hold: the existing file survives untouched.
        BehaviourDocument bad = *doc;
        bad.behaviours[0].name = u"a\u0001b"_qs;
        error = bad.save(path);
        QCOMPARE(error, std::optional<QString>(u"cannot save '"_qs + path + u"': a value contains a character that XML cannot store"_qs));
        QFile again(path);
        QVERIFY(again.open(QIODevice::ReadOnly));
        QCOMPARE(QString::fromUtf8(again.readAll()), doc->toXml());
    }

    void inMemoryDocuments()
    {
        BehaviourDocument d;
        QCOMPARE(d.indexOf(u"x"_qs), -1);
        QCOMPARE(d.fileName(), QString());
        d.setFileName(u"a.xml"_qs);
        QCOMPARE(d.fileName(), u"a.xml"_qs);
        // An in-memory document need not be valid to be written, but it does not load back.
        QCOMPARE(errorsOf(d.toXml()), QStringList{u"t.xml:3:3: 'Robots' has no 'Robot' (add at least one)"_qs});
    }
};

QTEST_GUILESS_MAIN(TestBehaviourDocument)
#include "tst_behaviourdocument.moc"
