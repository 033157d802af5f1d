// How structure genes change a controller (ControllerStructure): the priority order of chosen
// behaviours, behaviours and conditions switched off, in the compiled program (checked with
// scripted readings) and in the behaviours file written as best.xml.
#include "scriptedrobot.h"

#include "core/control/controllerstructure.h"
#include "core/control/prioritycontroller.h"
#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/control/validator.h"
#include "core/formats/behaviourdocument.h"
#include "core/formats/varfile.h"

#include <QTest>

using namespace bebal;
using bebal::test::ScriptedRobot;

namespace {

/// "name: sonar GROUP < 1 m → move(speed, 0)".
QString candidate(const char* name, const char* group, double speed, const QString& extraCondition = {})
{
    return QStringLiteral("<Behaviour name=\"%1\"><Conditions><Condition type=\"sonar\"><Constraint value=\"SONAR_DIRECTION_%2\"/>"
                          "<Constraint value=\"SONAR_MIN_RANGE_SMALLER_THAN\"/><Constraint value=\"1\"/></Condition>%4</Conditions>"
                          "<Calls><Call behaviour=\"move\"><Argument value=\"%3\"/><Argument value=\"0\"/></Call></Calls></Behaviour>")
        .arg(QLatin1String(name), QLatin1String(group)).arg(speed).arg(extraCondition);
}

const QString kStalled = QStringLiteral("<Condition type=\"motor\"><Constraint value=\"MOTOR_STALLED\"/></Condition>");

/// a (NW), b (NE and stalled), c (FRONT), p (a procedure: stop) and d (stalled: calls p).
BehaviourDocument document()
{
    const QString xml = QStringLiteral("<bbl><Robots><Robot name=\"r\" host=\"h\" port=\"1\"/></Robots><Behaviours>%1%2%3"
                                       "<Behaviour name=\"p\"><Calls><Call behaviour=\"stop\"/></Calls></Behaviour>"
                                       "<Behaviour name=\"d\"><Conditions><Condition type=\"motor\"><Constraint value=\"MOTOR_STALLED\"/></Condition>"
                                       "</Conditions><Calls><Call behaviour=\"p\"/></Calls></Behaviour></Behaviours></bbl>")
                            .arg(candidate("a", "NW", 0.1), candidate("b", "NE", 0.2, kStalled), candidate("c", "FRONT", 0.3));
    auto doc = BehaviourDocument::parse(xml, u"s.xml"_qs);
    Q_ASSERT(doc);
    return *doc;
}

std::shared_ptr<const Program> compile(const BehaviourDocument& doc)
{
    auto vars = VarFile::parse({}, u"s.var"_qs);
    auto p = Validator(Registry::createDefault()).compile(doc, &*vars);
    return p ? *p : nullptr;
}

/// Order a, b, c; switches: c, b's condition 2, a's condition 1.
ControllerStructure structure()
{
    ControllerStructure s;
    s.order = {0, 1, 2};
    s.switches = {{2, -1}, {1, 1}, {0, 0}};
    return s;
}

QString active(const Program& p, ScriptedRobot& io)
{
    PriorityController c(std::make_shared<Program>(p), 0, 1);
    c.cycle(io, p.variableValues.data(), 0.1);
    return c.activeBehaviourName();
}

QStringList names(const BehaviourDocument& d)
{
    QStringList out;
    for (const BehaviourDecl& b : d.behaviours)
        out << b.name;
    return out;
}

} // namespace

class TestControllerStructure : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void theFilesStructureChangesNothing()
    {
        const auto base = compile(document());
        QVERIFY(base);
        const std::vector<double> genes{0, 1, 2, 1, 1, 1};
        const auto same = structure().apply(*base, genes);
        QCOMPARE(same->candidates, base->candidates);
        QCOMPARE(same->behaviours[1].conditions.size(), std::size_t(2));
        QCOMPARE(structure().describe(*base, genes), u"order: a > b > c; all switches on"_qs);
        BehaviourDocument again = structure().apply(document(), genes);
        QVERIFY(again == document());
    }
    void ranksReorderTheChosenBehavioursInTheirSlots()
    {
        const auto base = compile(document());
        // c first, then a, then b; d (not chosen) keeps its slot after them
        const std::vector<double> genes{1, 2, 0, 1, 1, 1};
        const auto p = structure().apply(*base, genes);
        QCOMPARE(p->candidates, (std::vector<int>{2, 0, 1, 4}));
        ScriptedRobot io;
        io.sonar[int(SonarGroup::NW)] = 0.5;
        io.sonar[int(SonarGroup::Front)] = 0.5;
        QCOMPARE(active(*base, io), u"a"_qs);
        QCOMPARE(active(*p, io), u"c"_qs);
        QCOMPARE(structure().describe(*base, genes), u"order: c > a > b; all switches on"_qs);
        QCOMPARE(names(structure().apply(document(), genes)), (QStringList{u"c"_qs, u"a"_qs, u"b"_qs, u"p"_qs, u"d"_qs}));
        // equal ranks keep the listing order
        QCOMPARE(structure().rankedOrder(std::vector<double>{1, 0, 1}), (std::vector<int>{1, 0, 2}));
    }
    void switchesTurnBehavioursAndConditionsOff()
    {
        const auto base = compile(document());
        // c off, b's second condition (stalled) off, a's only condition off
        const std::vector<double> genes{0, 1, 2, 0, 0, 0};
        const auto p = structure().apply(*base, genes);
        QCOMPARE(p->candidates, (std::vector<int>{0, 1, 4}));
        QVERIFY(p->behaviours[0].conditions.empty()); // a always holds now
        QCOMPARE(p->behaviours[1].conditions.size(), std::size_t(1));
        ScriptedRobot io; // nothing near, not stalled
        QCOMPARE(active(*base, io), QString());
        QCOMPARE(active(*p, io), u"a"_qs);
        QCOMPARE(structure().describe(*base, genes), u"order: a > b > c; off: c, b/2, a/1"_qs);
        const auto b = structure().apply(*base, std::vector<double>{0, 1, 2, 1, 0, 1});
        io.sonar[int(SonarGroup::NE)] = 0.5; // b holds without being stalled
        QCOMPARE(active(*base, io), QString());
        QCOMPARE(active(*b, io), u"b"_qs);
    }
    void theFileWrittenHasTheSameStructure()
    {
        const std::vector<double> genes{0, 1, 2, 0, 0, 0};
        const BehaviourDocument d = structure().apply(document(), genes);
        QCOMPARE(names(d), (QStringList{u"a"_qs, u"b"_qs, u"p"_qs, u"d"_qs})); // c is gone
        QCOMPARE(d.behaviours[0].conditions.size(), 1);
        QCOMPARE(d.behaviours[0].conditions[0].type, u"simulation"_qs); // always holds
        QCOMPARE(d.behaviours[1].conditions.size(), 1);
        // it compiles to the program apply() gives, and runs the same
        const auto fromFile = compile(d);
        QVERIFY(fromFile);
        const auto applied = structure().apply(*compile(document()), genes);
        ScriptedRobot io;
        QCOMPARE(active(*fromFile, io), active(*applied, io));
        io.sonar[int(SonarGroup::NE)] = 0.5;
        QCOMPARE(active(*fromFile, io), u"a"_qs);
        // a behaviour that another calls stays, as a procedure
        ControllerStructure offD;
        offD.switches = {{3, -1}, {4, -1}};
        const BehaviourDocument e = offD.apply(document(), std::vector<double>{0, 0});
        QCOMPARE(names(e), (QStringList{u"a"_qs, u"b"_qs, u"c"_qs, u"p"_qs})); // d removed (nobody calls it)
        ControllerStructure offA;
        offA.switches = {{0, -1}};
        BehaviourDocument withCall = document();
        withCall.behaviours[2].calls[0].behaviour = u"a"_qs; // c calls a
        withCall.behaviours[2].calls[0].arguments.clear();
        const BehaviourDocument f = offA.apply(withCall, std::vector<double>{0});
        QCOMPARE(names(f).front(), u"a"_qs);
        QVERIFY(!f.behaviours[0].isCandidate());
        QVERIFY(compile(f));
    }
};

QTEST_GUILESS_MAIN(TestControllerStructure)
#include "tst_controllerstructure.moc"
