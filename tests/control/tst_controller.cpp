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

/// Wraps behaviours in a document with two robots and compiles it.
std::shared_ptr<const Program> compile(const QString& behaviours, const QString& vars = {},
                                       std::shared_ptr<Registry> registry = Registry::createDefault(),
                                       const QString& robotAttrs = {})
{
    const QString xml = QStringLiteral(R"(<?xml version="1.0"?>
<bbl><Robots><Robot name="r1" host="localhost" port="6665" %1/><Robot name="r2" host="localhost" port="6666"/></Robots>
<Behaviours>%2</Behaviours></bbl>)").arg(robotAttrs, behaviours);
    auto doc = BehaviourDocument::parse(xml, u"t.xml"_qs);
    if (!doc) {
        qWarning() << doc.error().front().toString();
        return nullptr;
    }
    auto v = VarFile::parse(vars, u"t.var"_qs);
    if (!v)
        return nullptr;
    auto program = Validator(registry).compile(*doc, &*v);
    if (!program) {
        for (const Diagnostic& d : program.error())
            qWarning() << d.toString();
        return nullptr;
    }
    return *program;
}

QString sonarCond(const char* dir, const char* cmp, const char* value)
{
    return QStringLiteral(R"(<Condition type="sonar"><Constraint value="SONAR_DIRECTION_%1"/><Constraint value="SONAR_MIN_RANGE_%2"/><Constraint value="%3"/></Condition>)")
        .arg(QLatin1String(dir), QLatin1String(cmp), QLatin1String(value));
}

QString move(const char* speed, const char* turn)
{
    return QStringLiteral(R"(<Call behaviour="move"><Argument value="%1"/><Argument value="%2"/></Call>)").arg(QLatin1String(speed), QLatin1String(turn));
}

QString behaviour(const char* name, const QString& conditions, const QString& calls)
{
    QString b = QStringLiteral(R"(<Behaviour name="%1">)").arg(QLatin1String(name));
    if (!conditions.isEmpty())
        b += QStringLiteral("<Conditions>") + conditions + QStringLiteral("</Conditions>");
    b += QStringLiteral("<Calls>") + calls + QStringLiteral("</Calls></Behaviour>");
    return b;
}

const QString kAvoid = behaviour("avoid_left", sonarCond("NW", "SMALLER_THAN", "VAR_MIN"), move("0.2", "15"))
                     + behaviour("avoid_right", sonarCond("NE", "SMALLER_THAN", "VAR_MIN"), move("0.2", "-15"))
                     + behaviour("wander", sonarCond("FRONT", "GREATER_THAN", "VAR_MIN"), move("1.0", "0"));

/// Counts runs and holds control for `cycles` cycles.
class Counter : public CustomBehaviour {
public:
    static inline int runs = 0;
    static inline double lastArg = 0;
    int left = 0;
    void start() override { left = 3; }
    Status run(CustomContext& ctx, std::span<const double> args) override
    {
        ++runs;
        lastArg = args.empty() ? -1 : args[0];
        ctx.io.setMotion(0.5, 0);
        return --left > 0 ? Status::Running : Status::Done;
    }
};

} // namespace

class TestController : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void firstMatchingCandidateFires()
    {
        auto p = compile(kAvoid, u"VAR_MIN 1.0"_qs);
        QVERIFY(p);
        PriorityController c(p, 0, 1);
        ScriptedRobot io;
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(c.activeBehaviourName(), u"wander"_qs);
        QCOMPARE(io.speed, 1.0);
        // both avoid behaviours hold: the first in document order wins
        io.sonar[int(SonarGroup::NW)] = 0.5;
        io.sonar[int(SonarGroup::NE)] = 0.5;
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(c.activeBehaviourName(), u"avoid_left"_qs);
        QCOMPARE(io.turn, 15.0);
        io.sonar[int(SonarGroup::NW)] = 5;
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(c.activeBehaviourName(), u"avoid_right"_qs);
        QCOMPARE(io.turn, -15.0);
        QCOMPARE(c.activeCounts(), (std::vector<qint64>{1, 1, 1}));
    }
    void lastCommandPersistsWhenNothingFires()
    {
        auto p = compile(kAvoid, u"VAR_MIN 1.0"_qs);
        PriorityController c(p, 0, 1);
        ScriptedRobot io;
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(io.motionCommands, 1);
        io.sonar[int(SonarGroup::Front)] = 0.8; // wander no longer holds; avoid does not either
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(c.activeBehaviour(), -1);
        QCOMPARE(io.motionCommands, 1);
        QCOMPARE(io.speed, 1.0);
    }
    void sensorsAreReadLazily()
    {
        auto p = compile(behaviour("a", sonarCond("NW", "SMALLER_THAN", "1") + QStringLiteral(R"(<Condition type="laser"><Constraint value="LASER_DIRECTION_FRONT"/><Constraint value="LASER_MIN_RANGE_SMALLER_THAN"/><Constraint value="2"/></Condition>)"), move("0", "10"))
                         + behaviour("b", QStringLiteral(R"(<Condition type="blob"><Constraint value="COLOR_GREEN"/></Condition>)"), move("1", "0")));
        QVERIFY(p);
        PriorityController c(p, 0, 1);
        ScriptedRobot io;
        io.sonar[int(SonarGroup::NW)] = 0.5;
        io.laser[int(LaserSector::Front)] = 1;
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(c.activeBehaviourName(), u"a"_qs);
        QCOMPARE(io.blobQueries, 0); // "a" fired: "b"'s camera is never computed
        QCOMPARE(io.laserQueries, 1);
        QCOMPARE(io.lastSonarLimit, 1.0); // the threshold is passed down as the cast limit
        io.sonar[int(SonarGroup::NW)] = 3;
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(io.laserQueries, 1); // first condition failed: the laser is not read
        QCOMPARE(io.blobQueries, 1);
    }
    void greaterThanIsStrict()
    {
        auto p = compile(behaviour("far", sonarCond("FRONT", "GREATER_THAN", "2"), move("1", "0")));
        PriorityController c(p, 0, 1);
        ScriptedRobot io;
        io.sonar[0] = 2;
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(c.activeBehaviour(), -1);
        QVERIFY(io.lastSonarLimit > 2.0);
        io.sonar[0] = 2.0001;
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(c.activeBehaviour(), 0);
    }
    void negateInvertsACondition()
    {
        auto p = compile(behaviour("empty", QStringLiteral(R"(<Condition type="gripper" negate="true"><Constraint value="GRIPPER_HOLDING_OBJECT"/></Condition>)"), move("1", "0")));
        PriorityController c(p, 0, 1);
        ScriptedRobot io;
        io.holding = true;
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(c.activeBehaviour(), -1);
        io.holding = false;
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(c.activeBehaviour(), 0);
    }
    void proceduresRunTheirCallsWithoutConditions()
    {
        const QString calls = QStringLiteral(R"(<Call behaviour="turn_around"/><Call behaviour="gripper"><Argument value="GRIPPER_CLOSE"/></Call>)");
        auto p = compile(behaviour("trigger", sonarCond("FRONT", "SMALLER_THAN", "1"), calls)
                         + behaviour("turn_around", {}, QStringLiteral(R"(<Call behaviour="other"/>)"))
                         // a candidate called as a procedure: its conditions (never true here) are not evaluated
                         + behaviour("other", sonarCond("BACK", "SMALLER_THAN", "0"), move("-0.1", "90")));
        QVERIFY(p);
        PriorityController c(p, 0, 1);
        ScriptedRobot io;
        io.sonar[0] = 0.5;
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(c.activeBehaviourName(), u"trigger"_qs);
        QCOMPARE(io.speed, -0.1);
        QCOMPARE(io.turn, 90.0);
        QCOMPARE(io.open, false);
        QCOMPARE(io.sonarQueries, 1);
    }
    void stopAndGripper()
    {
        auto p = compile(behaviour("s", QStringLiteral(R"(<Condition type="motor"><Constraint value="MOTOR_STALLED"/></Condition>)"),
                                   QStringLiteral(R"(<Call behaviour="move"><Argument value="1"/><Argument value="1"/></Call><Call behaviour="stop"/><Call behaviour="gripper"><Argument value="GRIPPER_OPEN"/></Call>)")));
        PriorityController c(p, 0, 1);
        ScriptedRobot io;
        io.open = false;
        io.stalled = true;
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(io.speed, 0.0);
        QCOMPARE(io.turn, 0.0);
        QCOMPARE(io.open, true);
        QCOMPARE(io.motionCommands, 2);
    }
    void waitSuspendsArbitrationThenResumes()
    {
        auto p = compile(behaviour("pause", sonarCond("FRONT", "SMALLER_THAN", "1"),
                                   QStringLiteral(R"(<Call behaviour="wait"><Argument value="0.5"/></Call>)") + move("0.3", "0"))
                         + behaviour("go", sonarCond("FRONT", "GREATER_THAN", "0"), move("1", "0")));
        PriorityController c(p, 0, 1);
        ScriptedRobot io;
        io.sonar[0] = 0.5;
        c.cycle(io, p->variableValues.data(), 0.1); // t = 0: wait starts, robot stops
        QCOMPARE(io.speed, 0.0);
        io.sonar[0] = 4; // "go" would fire now, but arbitration is suspended
        for (int i = 1; i < 5; ++i) {
            io.time = 0.1 * i;
            c.cycle(io, p->variableValues.data(), 0.1);
            QCOMPARE(c.activeBehaviourName(), u"pause"_qs);
            QCOMPARE(io.speed, 0.0);
        }
        io.time = 0.5; // the wait is over: the remaining call runs
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(c.activeBehaviourName(), u"pause"_qs);
        QCOMPARE(io.speed, 0.3);
        io.time = 0.6;
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(c.activeBehaviourName(), u"go"_qs);
        QCOMPARE(c.activeCounts()[0], 6);
    }
    void randomWaitIsBoundedAndSeeded()
    {
        auto p = compile(behaviour("rw", sonarCond("FRONT", "SMALLER_THAN", "1"),
                                   QStringLiteral(R"(<Call behaviour="random_wait"><Argument value="1"/><Argument value="3"/></Call>)")));
        auto waitLength = [&](std::uint64_t seed) {
            PriorityController c(p, 0, seed);
            ScriptedRobot io;
            io.sonar[0] = 0.5;
            c.cycle(io, p->variableValues.data(), 0.1);
            int cycles = 1;
            while (cycles < 1000) {
                io.time += 0.1;
                io.sonar[0] = 4;
                c.cycle(io, p->variableValues.data(), 0.1);
                if (c.activeBehaviour() != 0)
                    break;
                ++cycles;
            }
            return cycles;
        };
        QSet<int> lengths;
        for (std::uint64_t seed = 1; seed <= 20; ++seed) {
            const int n = waitLength(seed);
            QVERIFY2(n >= 10 && n <= 31, qPrintable(QString::number(n)));
            QCOMPARE(waitLength(seed), n); // same seed, same wait
            lengths.insert(n);
        }
        QVERIFY(lengths.size() > 5);
    }
    void timeoutAndMaxCyclesStopTheRobot()
    {
        auto p = compile(behaviour("go", sonarCond("FRONT", "GREATER_THAN", "0"), move("1", "0")), {}, Registry::createDefault(),
                         u"timeout=\"1.0\" max_cycles=\"5\""_qs);
        QVERIFY(p);
        QCOMPARE(p->robots[0].timeout, 1.0);
        QCOMPARE(p->robots[0].maxCycles, 5);
        PriorityController c(p, 0, 1);
        ScriptedRobot io;
        for (int i = 0; i < 5; ++i) {
            c.cycle(io, p->variableValues.data(), 0.1);
            io.time += 0.1;
            QVERIFY(!c.finished());
        }
        c.cycle(io, p->variableValues.data(), 0.1);
        QVERIFY(c.finished());
        QCOMPARE(io.speed, 0.0);
        QCOMPARE(c.cycles(), 5);
        // timeout first: robot 0 with timeout 1 s, large max_cycles
        auto q = compile(behaviour("go", sonarCond("FRONT", "GREATER_THAN", "0"), move("1", "0")), {}, Registry::createDefault(),
                         u"timeout=\"0.35\" max_cycles=\"1000\""_qs);
        PriorityController d(q, 0, 1);
        ScriptedRobot io2;
        while (!d.finished() && d.cycles() < 100) {
            d.cycle(io2, q->variableValues.data(), 0.1);
            io2.time += 0.1;
        }
        QCOMPARE(d.cycles(), 4); // t = 0, 0.1, 0.2, 0.3; stops at 0.4 ≥ 0.35
        // robot 1 has neither: never finishes
        PriorityController e(q, 1, 1);
        for (int i = 0; i < 50; ++i)
            e.cycle(io2, q->variableValues.data(), 0.1);
        QVERIFY(!e.finished());
    }
    void customBehavioursHoldControlWhileRunning()
    {
        auto registry = Registry::createDefault();
        registry->registerCustomBehaviour(u"counter"_qs, u"runs three cycles"_qs,
                                          {ArgSpec{u"x"_qs, ArgKind::Number, {}, {}, {}}}, [] { return std::make_unique<Counter>(); });
        auto p = compile(QStringLiteral(R"(<Behaviour name="counter" type="custom"><Argument value="VAR_X"/><Conditions>)")
                             + sonarCond("FRONT", "SMALLER_THAN", "1") + QStringLiteral("</Conditions></Behaviour>")
                             + behaviour("go", sonarCond("FRONT", "GREATER_THAN", "0"), move("1", "0")),
                         u"VAR_X 7"_qs, registry);
        QVERIFY(p);
        Counter::runs = 0;
        PriorityController c(p, 0, 1);
        ScriptedRobot io;
        io.sonar[0] = 0.5;
        std::vector<double> vars = p->variableValues;
        c.cycle(io, vars.data(), 0.1);
        QCOMPARE(Counter::lastArg, 7.0);
        io.sonar[0] = 4; // "go" holds, but the custom behaviour is still running
        vars[0] = 9;     // variables are live
        c.cycle(io, vars.data(), 0.1);
        c.cycle(io, vars.data(), 0.1);
        QCOMPARE(Counter::runs, 3);
        QCOMPARE(c.activeBehaviourName(), u"counter"_qs);
        QCOMPARE(io.speed, 0.5);
        c.cycle(io, vars.data(), 0.1);
        QCOMPARE(c.activeBehaviourName(), u"go"_qs);
        QCOMPARE(io.speed, 1.0);
    }
    void eachRobotHasItsOwnState()
    {
        auto p = compile(behaviour("pause", sonarCond("FRONT", "SMALLER_THAN", "1"), QStringLiteral(R"(<Call behaviour="wait"><Argument value="1"/></Call>)"))
                         + behaviour("go", sonarCond("FRONT", "GREATER_THAN", "0"), move("1", "0")));
        PriorityController a(p, 0, 1), b(p, 1, 2);
        ScriptedRobot ioA, ioB;
        ioA.sonar[0] = 0.5;
        a.cycle(ioA, p->variableValues.data(), 0.1);
        b.cycle(ioB, p->variableValues.data(), 0.1);
        ioA.sonar[0] = 4;
        ioA.time = ioB.time = 0.1;
        a.cycle(ioA, p->variableValues.data(), 0.1);
        b.cycle(ioB, p->variableValues.data(), 0.1);
        QCOMPARE(a.activeBehaviourName(), u"pause"_qs);
        QCOMPARE(b.activeBehaviourName(), u"go"_qs);
    }
    void liveVariablesChangeThresholds()
    {
        auto p = compile(behaviour("near", sonarCond("FRONT", "SMALLER_THAN", "VAR_MIN"), move("0", "30")), u"VAR_MIN 1"_qs);
        PriorityController c(p, 0, 1);
        ScriptedRobot io;
        io.sonar[0] = 1.5;
        std::vector<double> vars = p->variableValues;
        c.cycle(io, vars.data(), 0.1);
        QCOMPARE(c.activeBehaviour(), -1);
        vars[0] = 2;
        c.cycle(io, vars.data(), 0.1);
        QCOMPARE(c.activeBehaviour(), 0);
    }
    void blobSimulationAndLaserRobots()
    {
        auto p = compile(behaviour("near_green", QStringLiteral(R"(<Condition type="blobfinder"><Constraint value="0x00FF00"/><Constraint value="BLOB_MIN_RANGE_SMALLER_THAN"/><Constraint value="1.5"/></Condition>)"), move("0.1", "0"))
                         + behaviour("site", QStringLiteral(R"(<Condition type="simulation"><Constraint value="SIM_ROBOT_IN_ZONE"/><Constraint value="ZONE_BUILD_SITE"/></Condition>)"), move("0.2", "0"))
                         + behaviour("late", QStringLiteral(R"(<Condition type="simulation"><Constraint value="SIM_TIME_GREATER_THAN"/><Constraint value="10"/></Condition>)"), move("0.3", "0"))
                         + behaviour("robot", QStringLiteral(R"(<Condition type="laser"><Constraint value="LASER_DIRECTION_FRONT"/><Constraint value="LASER_ROBOT_MIN_RANGE_SMALLER_THAN"/><Constraint value="1"/></Condition>)"), move("0.4", "0")));
        QVERIFY(p);
        QCOMPARE(p->zoneNames, QStringList{u"BUILD_SITE"_qs});
        PriorityController c(p, 0, 1);
        ScriptedRobot io;
        io.seen = {Blob{0xFF0000, 40, 30, 10, 0.5, 0}, Blob{0x00FF00, 40, 30, 10, 2.0, 0}};
        io.laser[0] = 0.5; // a wall, not a robot
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(c.activeBehaviour(), -1);
        io.laserRobots[0] = 0.7;
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(c.activeBehaviourName(), u"robot"_qs);
        io.time = 11;
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(c.activeBehaviourName(), u"late"_qs);
        io.zonesInside = {0};
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(c.activeBehaviourName(), u"site"_qs);
        io.seen.push_back(Blob{0x00FF00, 10, 30, 10, 1.0, 20});
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(c.activeBehaviourName(), u"near_green"_qs);
    }
    void blobWithZeroOneAndThreeConstraints()
    {
        // Thesis §5.4, BlobSensor::eval "takes 0/1/3 arguments": any blob, a colour, a colour
        // and a range test (metres).
        auto p = compile(behaviour("near_red", QStringLiteral(R"(<Condition type="blob"><Constraint value="COLOR_RED"/><Constraint value="BLOB_MIN_RANGE_SMALLER_THAN"/><Constraint value="1.5"/></Condition>)"), move("0.3", "0"))
                         + behaviour("green", QStringLiteral(R"(<Condition type="blob"><Constraint value="COLOR_GREEN"/></Condition>)"), move("0.2", "0"))
                         + behaviour("anything", QStringLiteral(R"(<Condition type="blob"/>)"), move("0.1", "0")));
        QVERIFY(p);
        QCOMPARE(p->behaviours[2].conditions[0].args.size(), size_t(0));
        PriorityController c(p, 0, 1);
        ScriptedRobot io;
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(c.activeBehaviour(), -1); // nothing seen: not even "anything" holds
        io.seen = {Blob{0x0000FF, 40, 30, 10, 3.0, 0}};
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(c.activeBehaviourName(), u"anything"_qs); // a blue blob is a blob
        io.seen.push_back(Blob{0x00FF00, 40, 30, 10, 4.0, 0});
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(c.activeBehaviourName(), u"green"_qs);
        io.seen.push_back(Blob{0xFF0000, 40, 30, 10, 2.0, 0});
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(c.activeBehaviourName(), u"green"_qs); // red at 2 m is not closer than 1.5 m
        io.seen.back().range = 1.4;
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(c.activeBehaviourName(), u"near_red"_qs);
    }
    void numbersStandForConstants()
    {
        // <Constraint value="7"/> is SONAR_DIRECTION_NW, 0 SONAR_MIN_RANGE_SMALLER_THAN, gripper 1 GRIPPER_OPEN.
        auto p = compile(behaviour("left", QStringLiteral(R"(<Condition type="sonar"><Constraint value="7"/><Constraint value="0"/><Constraint value="1"/></Condition>)"),
                                   QStringLiteral(R"(<Call behaviour="gripper"><Argument value="1"/></Call>)") + move("0.2", "15"))
                         + behaviour("held", QStringLiteral(R"(<Condition type="gripper"><Constraint value="0"/></Condition>)"),
                                     QStringLiteral(R"(<Call behaviour="gripper"><Argument value="0.0"/></Call>)")));
        QVERIFY(p);
        QCOMPARE(p->behaviours[0].conditions[0].args[0].literal, 7.0);
        PriorityController c(p, 0, 1);
        ScriptedRobot io;
        io.open = false;
        io.sonar[int(SonarGroup::NE)] = 0.5; // the other side: "left" does not hold
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(c.activeBehaviour(), -1);
        io.sonar[int(SonarGroup::NW)] = 0.5;
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(c.activeBehaviourName(), u"left"_qs);
        QCOMPARE(io.open, true);
        QCOMPARE(io.turn, 15.0);
        io.sonar[int(SonarGroup::NW)] = 5;
        io.holding = true; // 0 = GRIPPER_HOLDING_OBJECT
        c.cycle(io, p->variableValues.data(), 0.1);
        QCOMPARE(c.activeBehaviourName(), u"held"_qs);
        QCOMPARE(io.open, false); // 0.0 = GRIPPER_CLOSE
    }
};

QTEST_GUILESS_MAIN(TestController)
#include "tst_controller.moc"
