// Rule-by-rule tests of the blend arbiter (docs/behaviours.md "Arbiters") with scripted readings.
#include "scriptedrobot.h"

#include "core/control/custombehaviour.h"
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

/// A one-robot file: `behavioursAttrs` go on <Behaviours> (e.g. arbiter="blend").
QString file(const QString& behavioursAttrs, const QString& behaviours)
{
    return QStringLiteral("<?xml version=\"1.0\"?>\n<bbl>\n<Robots><Robot name=\"r1\" host=\"localhost\" port=\"6665\"/></Robots>\n"
                          "<Behaviours %1>\n%2</Behaviours>\n</bbl>\n")
        .arg(behavioursAttrs, behaviours);
}

/// Every diagnostic of validating `xml` with `vars`, as file:line:column strings.
QStringList diagnose(const QString& xml, const QString& vars)
{
    auto doc = BehaviourDocument::parse(xml, u"b.xml"_qs);
    if (!doc) {
        QStringList out;
        for (const Diagnostic& d : doc.error())
            out << d.toString();
        return out;
    }
    auto v = VarFile::parse(vars, u"b.var"_qs);
    QStringList out;
    for (const Diagnostic& d : Validator(Registry::createDefault()).check(*doc, &*v))
        out << d.toString();
    return out;
}

std::shared_ptr<const Program> build(const QString& xml, const QString& vars, std::shared_ptr<Registry> registry = Registry::createDefault())
{
    auto doc = BehaviourDocument::parse(xml, u"b.xml"_qs);
    auto v = VarFile::parse(vars, u"b.var"_qs);
    if (!doc || !v)
        return nullptr;
    auto program = Validator(std::move(registry)).compile(*doc, &*v);
    return program ? *program : nullptr;
}

/// `<Behaviour name weight>` with one sonar condition "group closer than 1 m" and `calls`.
QString near(const char* name, const char* group, const char* weight, const QString& calls)
{
    const QString w = weight ? QStringLiteral(" weight=\"%1\"").arg(QLatin1String(weight)) : QString();
    return QStringLiteral("<Behaviour name=\"%1\"%2><Conditions><Condition type=\"sonar\"><Constraint value=\"SONAR_DIRECTION_%3\"/>"
                          "<Constraint value=\"SONAR_MIN_RANGE_SMALLER_THAN\"/><Constraint value=\"1\"/></Condition></Conditions>"
                          "<Calls>%4</Calls></Behaviour>\n")
        .arg(QLatin1String(name), w, QLatin1String(group), calls);
}

QString moveCall(double speed, double turn)
{
    return QStringLiteral("<Call behaviour=\"move\"><Argument value=\"%1\"/><Argument value=\"%2\"/></Call>").arg(speed).arg(turn);
}

QString gripperCall(const char* command)
{
    return QStringLiteral("<Call behaviour=\"gripper\"><Argument value=\"GRIPPER_%1\"/></Call>").arg(QLatin1String(command));
}

/// Moves at 0.3 m/s, 12 deg/s; keeps running for two cycles after the first.
class Sweeper : public CustomBehaviour {
public:
    int left = 0;
    void start() override { left = 3; }
    Status run(CustomContext& ctx, std::span<const double>) override
    {
        ctx.io.setMotion(0.3, 12);
        return --left > 0 ? Status::Running : Status::Done;
    }
};

/// Turns on the spot once and is done.
class Spinner : public CustomBehaviour {
public:
    Status run(CustomContext& ctx, std::span<const double>) override
    {
        ctx.io.setMotion(0, 40);
        return Status::Done;
    }
};

/// Puts an obstacle 0.5 m from each of `groups` (the `near` behaviours hold below 1 m).
void closeTo(ScriptedRobot& io, std::initializer_list<SonarGroup> groups)
{
    for (SonarGroup g : groups)
        io.sonar[static_cast<int>(g)] = 0.5;
}

/// One cycle with the program's own variable values.
void step(PriorityController& c, ScriptedRobot& io, const Program& p)
{
    c.cycle(io, p.variableValues.data(), 0.1);
}

} // namespace

class TestBlend : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void everyActiveBehaviourContributesItsWeightedMove()
    {
        auto p = build(file(u"arbiter=\"blend\""_qs, near("left", "NW", "1", moveCall(0.2, 15)) + near("right", "NE", "VAR_W", moveCall(0.4, -15))
                                                        + near("front", "FRONT", "3", moveCall(1, 0))),
                       u"VAR_W 2"_qs);
        QVERIFY(p);
        QCOMPARE(p->arbiter, Arbiter::Blend);
        PriorityController c(p, 0, 1);
        ScriptedRobot io;
        closeTo(io, {SonarGroup::NW, SonarGroup::Front});
        step(c, io, *p);
        // left (w 1) and front (w 3) hold: (1·0.2 + 3·1) / 4, (1·15 + 3·0) / 4
        QCOMPARE(io.speed, 0.8);
        QCOMPARE(io.turn, 3.75);
        QCOMPARE(io.motionCommands, 1);
        QCOMPARE(c.activeBehaviourName(), u"left"_qs); // the highest-priority active one
        QVERIFY(c.arbitrated());
        QCOMPARE(c.contributions().size(), size_t(2));
        QCOMPARE(c.contributions()[0].behaviour, 0);
        QCOMPARE(c.contributions()[0].weight, 1.0);
        QCOMPARE(c.contributions()[1].behaviour, 2);
        QCOMPARE(c.contributions()[1].speed, 1.0);
        QVERIFY(c.blendedCommand().sent);
        QCOMPARE(c.blendedCommand().exclusive, -1);
        QCOMPARE(c.blendedCommand().turn, 3.75);
        QCOMPARE(c.activeCounts(), (std::vector<qint64>{1, 0, 1}));
        QCOMPARE(c.cycleSummary(), u"left ×1 + front ×3 → 0.8 m/s, 3.75 deg/s"_qs);

        // all three: the variable weight is read live
        closeTo(io, {SonarGroup::NE});
        std::vector<double> vars = p->variableValues;
        vars[0] = 4;
        c.cycle(io, vars.data(), 0.1);
        QCOMPARE(io.speed, (0.2 + 4 * 0.4 + 3 * 1.0) / 8);
        QCOMPARE(io.turn, (15 - 4 * 15.0) / 8);
        QCOMPARE(c.contributions().size(), size_t(3));
    }
    void withoutWeightsTheMovesAreAveraged()
    {
        auto p = build(file(u"arbiter=\"blend\""_qs, near("a", "NW", nullptr, moveCall(0.2, 30)) + near("b", "NE", nullptr, moveCall(0.6, -10))), {});
        QVERIFY(p);
        PriorityController c(p, 0, 1);
        ScriptedRobot io;
        closeTo(io, {SonarGroup::NW, SonarGroup::NE});
        step(c, io, *p);
        QCOMPARE(io.speed, 0.4);
        QCOMPARE(io.turn, 10.0);
    }
    void withNothingActiveTheLastCommandPersists()
    {
        auto p = build(file(u"arbiter=\"blend\""_qs, near("a", "NW", "2", moveCall(0.5, 5))), {});
        PriorityController c(p, 0, 1);
        ScriptedRobot io;
        closeTo(io, {SonarGroup::NW});
        step(c, io, *p);
        QCOMPARE(io.speed, 0.5); // one active behaviour: its own move, whatever its weight
        io.sonar[int(SonarGroup::NW)] = 3;
        step(c, io, *p);
        QCOMPARE(io.motionCommands, 1);
        QCOMPARE(c.activeBehaviour(), -1);
        QVERIFY(c.contributions().empty());
        QVERIFY(!c.blendedCommand().sent);
    }
    void zeroAndNegativeWeightsDoNotMove()
    {
        auto p = build(file(u"arbiter=\"blend\""_qs, near("a", "NW", "VAR_A", moveCall(0.2, 10)) + near("b", "NE", "VAR_B", moveCall(1, 0))),
                       u"VAR_A -1\nVAR_B 0"_qs);
        PriorityController c(p, 0, 1);
        ScriptedRobot io;
        closeTo(io, {SonarGroup::NW, SonarGroup::NE});
        step(c, io, *p);
        QCOMPARE(io.motionCommands, 0); // weights sum to 0: nothing to execute
        QCOMPARE(c.contributions().size(), size_t(2));
        QCOMPARE(c.contributions()[0].weight, 0.0); // -1 counts as 0
        std::vector<double> vars{-1, 0.5};
        c.cycle(io, vars.data(), 0.1);
        QCOMPARE(io.speed, 1.0); // only b counts
        QCOMPARE(io.turn, 0.0);
    }
    void theFirstGripperCommandWins()
    {
        auto p = build(file(u"arbiter=\"blend\""_qs, near("grab", "NW", nullptr, gripperCall("CLOSE")) + near("drop", "NE", nullptr, gripperCall("OPEN") + moveCall(1, 0))), {});
        PriorityController c(p, 0, 1);
        ScriptedRobot io;
        closeTo(io, {SonarGroup::NW, SonarGroup::NE});
        step(c, io, *p);
        QCOMPARE(io.gripperCommands, 1);
        QCOMPARE(io.open, false);
        // grab has no move: only drop's move is blended (grab does not dilute it)
        QCOMPARE(io.speed, 1.0);
        QVERIFY(!c.contributions()[0].moved);
        io.sonar[int(SonarGroup::NW)] = 3;
        step(c, io, *p);
        QCOMPARE(io.gripperCommands, 2);
        QCOMPARE(io.open, true);
    }
    void stopTakesTheCycleOver()
    {
        auto p = build(file(u"arbiter=\"blend\""_qs, near("go", "NW", nullptr, moveCall(1, 20)) + near("halt", "NE", nullptr, QStringLiteral("<Call behaviour=\"stop\"/>"))
                                                        + near("late", "FRONT", nullptr, gripperCall("CLOSE") + moveCall(0.5, 0))),
                       {});
        PriorityController c(p, 0, 1);
        ScriptedRobot io;
        closeTo(io, {SonarGroup::NW, SonarGroup::NE, SonarGroup::Front});
        step(c, io, *p);
        QCOMPARE(io.speed, 0.0);
        QCOMPARE(io.turn, 0.0);
        QCOMPARE(io.gripperCommands, 0); // "late" comes after the stop: it does not run
        QCOMPARE(c.activeBehaviourName(), u"halt"_qs);
        QCOMPARE(c.blendedCommand().exclusive, 1);
        QCOMPARE(c.cycleSummary(), u"halt (exclusive)"_qs);
        QCOMPARE(c.contributions().size(), size_t(2));
        QCOMPARE(c.activeCounts(), (std::vector<qint64>{1, 1, 0}));
        // without the stop, go and late blend again
        io.sonar[int(SonarGroup::NE)] = 3;
        step(c, io, *p);
        QCOMPARE(io.speed, 0.75);
        QCOMPARE(io.turn, 10.0);
        QCOMPARE(io.gripperCommands, 1);
    }
    void waitSuspendsBlendingLikePriority()
    {
        auto p = build(file(u"arbiter=\"blend\""_qs, near("go", "NW", nullptr, moveCall(1, 0))
                                                        + near("pause", "NE", nullptr, QStringLiteral("<Call behaviour=\"wait\"><Argument value=\"0.3\"/></Call>") + moveCall(-0.5, 0))),
                       {});
        PriorityController c(p, 0, 1);
        ScriptedRobot io;
        closeTo(io, {SonarGroup::NW, SonarGroup::NE});
        step(c, io, *p);
        QCOMPARE(io.speed, 0.0);
        QCOMPARE(c.activeBehaviourName(), u"pause"_qs);
        for (int k = 1; k <= 2; ++k) {
            io.time = 0.1 * k;
            step(c, io, *p);
            QVERIFY(!c.arbitrated());
            QVERIFY(c.contributions().empty());
            QCOMPARE(io.speed, 0.0);
        }
        io.time = 0.3;
        step(c, io, *p); // the wait is over: pause's remaining move runs
        QVERIFY(!c.arbitrated());
        QCOMPARE(io.speed, -0.5);
        io.sonar[int(SonarGroup::NE)] = 3;
        io.time = 0.4;
        step(c, io, *p); // blending again
        QVERIFY(c.arbitrated());
        QCOMPARE(io.speed, 1.0);
    }
    void procedureMovesBelongToTheirCaller()
    {
        auto p = build(file(u"arbiter=\"blend\""_qs, near("a", "NW", "3", QStringLiteral("<Call behaviour=\"veer\"/>"))
                                                        + near("b", "NE", "1", moveCall(0.8, 0))
                                                        + QStringLiteral("<Behaviour name=\"veer\"><Calls>%1%2</Calls></Behaviour>\n").arg(moveCall(9, 9), moveCall(0.4, 40))),
                       {});
        QVERIFY(p);
        PriorityController c(p, 0, 1);
        ScriptedRobot io;
        closeTo(io, {SonarGroup::NW, SonarGroup::NE});
        step(c, io, *p);
        // a's contribution is veer's last move (0.4, 40) with a's weight 3
        QCOMPARE(c.contributions()[0].speed, 0.4);
        QCOMPARE(io.speed, (3 * 0.4 + 0.8) / 4);
        QCOMPARE(io.turn, 30.0);
    }
    void customBehavioursBlendOrTakeOver()
    {
        auto registry = Registry::createDefault();
        registry->registerCustomBehaviour(u"spinner"_qs, u"turns"_qs, {}, [] { return std::make_unique<Spinner>(); });
        registry->registerCustomBehaviour(u"sweeper"_qs, u"runs three cycles"_qs, {}, [] { return std::make_unique<Sweeper>(); });
        const QString spin = QStringLiteral("<Behaviour name=\"spinner\" type=\"custom\"><Conditions><Condition type=\"motor\"><Constraint value=\"MOTOR_STALLED\"/></Condition></Conditions></Behaviour>\n");
        const QString sweep = QStringLiteral("<Behaviour name=\"sweeper\" type=\"custom\"><Conditions><Condition type=\"gripper\"><Constraint value=\"GRIPPER_IS_CLOSED\"/></Condition></Conditions></Behaviour>\n");
        auto p = build(file(u"arbiter=\"blend\""_qs, spin + near("go", "NW", nullptr, moveCall(1, 0)) + sweep), {}, registry);
        QVERIFY(p);
        PriorityController c(p, 0, 1);
        ScriptedRobot io;
        io.stalled = true;
        closeTo(io, {SonarGroup::NW});
        step(c, io, *p);
        // spinner (done at once) contributes its motion like a move
        QCOMPARE(io.speed, 0.5);
        QCOMPARE(io.turn, 20.0);
        io.open = false; // sweeper holds and keeps running: exclusive, it drives alone
        step(c, io, *p);
        QCOMPARE(io.speed, 0.3);
        QCOMPARE(io.turn, 12.0);
        QCOMPARE(c.blendedCommand().exclusive, 2);
        io.speed = 0;
        step(c, io, *p);
        QVERIFY(!c.arbitrated());
        QCOMPARE(io.speed, 0.3);
    }
    void priorityIsTheDefaultAndUnchanged()
    {
        const QString behaviours = near("a", "NW", nullptr, moveCall(0.2, 15)) + near("b", "NE", nullptr, moveCall(1, 0));
        for (const QString& attrs : {QString(), u"arbiter=\"priority\""_qs}) {
            auto p = build(file(attrs, behaviours), {});
            QVERIFY(p);
            QCOMPARE(p->arbiter, Arbiter::Priority);
            PriorityController c(p, 0, 1);
            ScriptedRobot io;
            closeTo(io, {SonarGroup::NW, SonarGroup::NE});
            step(c, io, *p);
            QCOMPARE(io.speed, 0.2);
            QCOMPARE(io.sonarQueries, 1); // the first fired: b's sonar is not read
            QVERIFY(c.contributions().empty());
        }
    }
    void arbiterAndWeightErrorsHavePositions()
    {
        QCOMPARE(diagnose(file(u"arbiter=\"blnd\""_qs, near("a", "NW", nullptr, moveCall(1, 0))), {}),
                 QStringList{u"b.xml:4:13: unknown arbiter 'blnd' on 'Behaviours': use 'priority' (the first behaviour whose conditions "
                             "hold fires) or 'blend' (all of them contribute their moves, weighted) (did you mean 'blend'?)"_qs});
        QCOMPARE(diagnose(file(u"arbiter=\"blend\""_qs, near("a", "NW", "-2", moveCall(1, 0))), {}),
                 QStringList{u"b.xml:5:21: behaviour 'a': weight must be a number ≥ 0, not '-2'"_qs});
        QCOMPARE(diagnose(file(u"arbiter=\"blend\""_qs, near("a", "NW", "VAR_WEIGTH", moveCall(1, 0))), u"VAR_WEIGHT 1"_qs),
                 QStringList{u"b.xml:5:21: unknown symbol 'VAR_WEIGTH' (did you mean 'VAR_WEIGHT'?)"_qs});
        QCOMPARE(diagnose(file({}, near("a", "NW", "2", moveCall(1, 0))), {}),
                 QStringList{u"b.xml:5:21: warning: behaviour 'a': weight is only used by arbiter=\"blend\" on 'Behaviours'; ignored"_qs});
        QCOMPARE(diagnose(file(u"arbiter=\"blend\""_qs, near("a", "NW", nullptr, QStringLiteral("<Call behaviour=\"p\"/>"))
                                                       + QStringLiteral("<Behaviour name=\"p\" weight=\"3\"><Calls>%1</Calls></Behaviour>\n").arg(moveCall(1, 0))),
                          {}),
                 QStringList{u"b.xml:6:21: warning: behaviour 'p' has no conditions: it blends with the weight of the behaviour that calls it, so its own weight is ignored"_qs});
        QCOMPARE(diagnose(file(u"arbitre=\"blend\""_qs, {}), {}),
                 QStringList{u"b.xml:4:13: unknown attribute 'arbitre' on 'Behaviours' (did you mean 'arbiter'?)"_qs});
    }
    void arbiterAndWeightsSurviveARoundTrip()
    {
        const QString xml = file(u"arbiter=\"blend\""_qs, near("a", "NW", "VAR_W", moveCall(1, 0)));
        auto doc = BehaviourDocument::parse(xml, u"b.xml"_qs);
        QVERIFY(doc);
        QCOMPARE(doc->arbiter, u"blend"_qs);
        QCOMPARE(doc->behaviours[0].weight.text, u"VAR_W"_qs);
        const QString saved = doc->toXml();
        QVERIFY(saved.contains(u"<Behaviours arbiter=\"blend\">"_qs));
        QVERIFY(saved.contains(u"<Behaviour name=\"a\" weight=\"VAR_W\">"_qs));
        auto again = BehaviourDocument::parse(saved, u"b.xml"_qs);
        QVERIFY(again);
        QVERIFY(*again == *doc);
        // a file without them is written without them
        auto plain = BehaviourDocument::parse(file({}, near("a", "NW", nullptr, moveCall(1, 0))), u"b.xml"_qs);
        QVERIFY(!plain->toXml().contains(u"arbiter"_qs));
        QVERIFY(!plain->toXml().contains(u"weight"_qs));
    }
};

QTEST_GUILESS_MAIN(TestBlend)
#include "tst_blend.moc"
