// The live session's debugging aids (issue 14): the behaviour timeline it records, the live
// metrics and fitness of its traces, deterministic seeking, and breakpoints — each compared with
// a headless Trial stepped cycle by cycle (or the GA's own TrialEvaluator).
#include "core/evolve/trialevaluator.h"
#include "core/experiment/behaviourtimeline.h"
#include "core/experiment/breakpoints.h"
#include "core/experiment/livetrace.h"
#include "core/experiment/trial.h"
#include "core/formats/experimentfile.h"
#include "core/sim/simrobot.h"
#include "core/sim/world.h"
#include "tests/experiment/sessionfixture.h"

#include <QFile>
#include <QTest>
#include <cmath>

using namespace bebal;
using namespace bebal::testing;

namespace {

constexpr int kWait = 60000; // ms; generous for a loaded machine

LoadedRun construction()
{
    return loadExample("construction/construction-4.world", "construction/construction-4.xml", "construction/construction.var");
}

/// A session fixture that also keeps the traces (applied to a timeline, as the studio does) and breakpoint hits.
struct DebugFixture : SessionFixture {
    DebugFixture()
    {
        QObject::connect(session, &LiveSession::traceReady, this, [this](const LiveTrace& t) {
            t.timeline.applyTo(timeline);
            traces.push_back(t);
        });
        QObject::connect(session, &LiveSession::breakpointHit, this, [this](const BreakpointHit& h) { hits.push_back(h); });
    }
    /// Plays at full speed until the session pauses at `steps` cycles (or earlier, at a breakpoint).
    void playTo(double seconds)
    {
        call([seconds](LiveSession& s) {
            s.setSpeed(0);
            s.playUntil(seconds);
        });
    }
    [[nodiscard]] bool pausedAt(qint64 steps) const
    {
        return !snapshots.empty() && !last().running && last().steps == steps && !traces.empty() && traces.back().steps == steps;
    }
    BehaviourTimeline timeline;
    std::vector<LiveTrace> traces;
    std::vector<BreakpointHit> hits;
};

/// Every robot's pose, for exact comparisons.
std::vector<double> poses(const Snapshot& s)
{
    std::vector<double> v;
    for (const RobotFrame& r : s.robots)
        v.insert(v.end(), {r.position.x, r.position.y, r.heading});
    for (const ObjectFrame& o : s.objects)
        v.insert(v.end(), {o.position.x, o.position.y});
    return v;
}

} // namespace

class TestLiveDebug : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void timelineIsTheControllersActiveBehaviours();
    void timelineTruncateAndAppend();
    void liveFitnessIsTheEvaluatorsAtTheEnd();
    void behaviourCyclesCountEveryCycle();
    void seekIsDeterministic();
    void seekReplaysLiveEdits();
    void expressionBreakpointStopsAtTheFirstCycle();
    void behaviourBreakpointStopsAtTheFirstCycle();
    void conditionBreakpointFollowsTheArbiter();
    void breakpointExpressionErrorsHaveAColumn();
};

void TestLiveDebug::timelineIsTheControllersActiveBehaviours()
{
    const LoadedRun run = construction();
    DebugFixture f;
    f.load(run);
    f.playTo(40);
    QTRY_VERIFY_WITH_TIMEOUT(f.pausedAt(400), kWait);

    // The same trial headless: which behaviour each controller ran in every cycle.
    Trial t(run.setup, run.setup->program->variableValues, 1);
    const BehaviourTimeline& tl = f.timeline;
    QCOMPARE(tl.cycles(), 400);
    QCOMPARE(tl.robots(), t.world().robotCount());
    int changes = 0;
    for (qint64 cycle = 0; cycle < 400; ++cycle) {
        t.step();
        for (int c = 0; c < t.controllerCount(); ++c) {
            const int robot = run.setup->robotOfController[static_cast<size_t>(c)];
            const int id = tl.behaviourAt(robot, cycle);
            const QString recorded = id < 0 ? QString() : tl.behaviourNames()[id];
            if (recorded != t.controller(c).activeBehaviourName())
                QFAIL(qPrintable(QStringLiteral("robot %1 cycle %2: timeline '%3', controller '%4'")
                                     .arg(robot).arg(cycle).arg(recorded, t.controller(c).activeBehaviourName())));
            const int index = tl.runIndexAt(robot, cycle);
            QCOMPARE(tl.runs(robot)[static_cast<size_t>(index)].arbitrated, t.controller(c).arbitrated());
        }
    }
    for (int r = 0; r < tl.robots(); ++r)
        changes += static_cast<int>(tl.runs(r).size());
    qInfo("4 robots, 400 cycles: %d stretches", changes);
    QVERIFY(changes > 8);       // something happens
    QVERIFY(changes < 4 * 400); // and it is run-length encoded
}

void TestLiveDebug::timelineTruncateAndAppend()
{
    BehaviourTimeline t;
    t.reset(2);
    t.append(0, {0, 0, true});
    t.append(0, {5, 1, true});
    t.append(0, {9, 1, false});
    t.append(1, {0, -1, false});
    t.setCycles(12);
    QCOMPARE(t.behaviourAt(0, 4), 0);
    QCOMPARE(t.behaviourAt(0, 5), 1);
    QCOMPARE(t.runIndexAt(0, 11), 2);
    QCOMPARE(t.runEnd(0, 1), 9);
    QCOMPARE(t.runEnd(0, 2), 12);
    QCOMPARE(t.behaviourAt(0, 12), -1); // not recorded
    QCOMPARE(t.runIndexAt(0, 12), -1);
    t.truncate(7);
    QCOMPARE(t.cycles(), 7);
    QCOMPARE(t.runs(0).size(), size_t(2));
    QCOMPARE(t.runEnd(0, 1), 7);
    t.append(0, {7, 0, true});
    t.setCycles(8);
    QCOMPARE(t.behaviourAt(0, 6), 1);
    QCOMPARE(t.behaviourAt(0, 7), 0);
}

void TestLiveDebug::liveFitnessIsTheEvaluatorsAtTheEnd()
{
    // construction-4.exp with short trials and a fitness that reads every kind of metric.
    const QString dir = QStringLiteral(BEBAL_SOURCE_DIR "/examples/construction/");
    auto exp = ExperimentFile::load(dir + QStringLiteral("construction-4.exp"));
    QVERIFY(exp.has_value());
    exp->maxSimTime = 120;
    exp->fitness = QStringLiteral("DISTANCE_TRAVELLED * 10 + NR_OF_BLOCKS_DROPPED * 100 - COLLISIONS + BLOCKS_HELD * 7 + ACTUAL_RUNTIME / 1000");
    exp->abort.clear();
    auto loaded = loadExperiment(*exp, Registry::createDefault());
    if (!loaded) {
        for (const Diagnostic& d : loaded.error())
            qWarning("%s", qPrintable(d.toString()));
        QFAIL("construction-4.exp does not load");
    }
    auto evaluator = TrialEvaluator::create(*loaded);
    QVERIFY(evaluator.has_value());
    const Program& program = *loaded->run.setup->program;
    std::vector<double> genes;
    for (int v : loaded->geneVariables)
        genes.push_back(program.variableValues[static_cast<size_t>(v)]);
    TrialMetrics endMetrics;
    const Evaluation e = (*evaluator)->evaluate(genes, 7, &endMetrics);
    QVERIFY(!e.failed);

    QStringList names = FitnessExpression::metricNames();
    names << program.variableNames;
    auto fitness = FitnessExpression::compile(exp->fitness, names);
    QVERIFY(fitness.has_value());
    DebugFixture f;
    LiveRun live{loaded->run.setup, (*evaluator)->variablesFor(genes), 7, 0};
    live.fitness = std::make_shared<const FitnessExpression>(std::move(*fitness));
    f.call([live](LiveSession& s) { s.load(live); });
    f.call([](LiveSession& s) {
        s.setSpeed(0);
        s.play();
    });
    QTRY_VERIFY_WITH_TIMEOUT(!f.overAt.isEmpty() && !f.traces.empty() && f.traces.back().steps == 1200 && !f.last().running, kWait);
    const LiveTrace& end = f.traces.back();
    QVERIFY(end.hasFitness);
    qInfo("fitness %.17g (evaluator %.17g), distance %.3f m, %d collisions, %d blocks", end.fitness, e.fitness,
          end.metrics.distance, end.metrics.collisions, end.metrics.blocksDropped);
    QCOMPARE(end.fitness, e.fitness); // the same value, not merely close
    QVERIFY(end.fitness == e.fitness);
    QCOMPARE(end.metrics.distance, endMetrics.distance);
    QCOMPARE(end.metrics.collisions, endMetrics.collisions);
    QCOMPARE(end.metrics.blocksDropped, endMetrics.blocksDropped);
    QVERIFY(end.metrics.distance > 1);
    // Earlier traces show the fitness so far, which grows with the distance.
    QVERIFY(f.traces.front().fitness < end.fitness);
}

void TestLiveDebug::behaviourCyclesCountEveryCycle()
{
    const LoadedRun run = construction();
    DebugFixture f;
    f.load(run);
    f.call([](LiveSession& s) { s.selectRobot(1); });
    f.playTo(25);
    QTRY_VERIFY_WITH_TIMEOUT(f.pausedAt(250), kWait);
    const LiveTrace& t = f.traces.back();
    QCOMPARE(t.robot, 1);
    Trial headless(run.setup, run.setup->program->variableValues, 1);
    for (int i = 0; i < 250; ++i)
        headless.step();
    const int c = static_cast<int>(std::find(run.setup->robotOfController.begin(), run.setup->robotOfController.end(), 1)
                                   - run.setup->robotOfController.begin());
    const PriorityController& controller = headless.controller(c);
    QCOMPARE(t.behaviourCycles.size(), run.setup->program->candidates.size());
    qint64 total = 0;
    for (size_t i = 0; i < t.behaviourCycles.size(); ++i) {
        const int b = run.setup->program->candidates[i];
        QCOMPARE(t.behaviourCycles[i].first, run.setup->program->behaviours[static_cast<size_t>(b)].name);
        QCOMPARE(t.behaviourCycles[i].second, controller.activeCounts()[static_cast<size_t>(b)]);
        total += t.behaviourCycles[i].second;
    }
    QVERIFY(total > 0 && total <= 250);
    QCOMPARE(t.metrics.distance, headless.metrics().distance);
}

void TestLiveDebug::seekIsDeterministic()
{
    const LoadedRun run = construction();
    DebugFixture f;
    f.load(run);
    f.playTo(10);
    QTRY_VERIFY_WITH_TIMEOUT(f.pausedAt(100), kWait);
    const std::vector<double> at100 = poses(f.last());
    const TrialMetrics m100 = f.traces.back().metrics;
    f.playTo(30);
    QTRY_VERIFY_WITH_TIMEOUT(f.pausedAt(300), kWait);
    const std::vector<double> at300 = poses(f.last());
    const qint64 recorded = f.timeline.cycles();
    const std::vector<BehaviourRun> runs0 = f.timeline.runs(0);

    f.call([](LiveSession& s) { s.seek(100); }); // back: re-simulated from the start
    QTRY_VERIFY_WITH_TIMEOUT(f.pausedAt(100), kWait);
    QCOMPARE(poses(f.last()), at100);
    QCOMPARE(f.traces.back().metrics.distance, m100.distance);
    QCOMPARE(f.traces.back().metrics.collisions, m100.collisions);
    QCOMPARE(f.timeline.cycles(), recorded); // the record is kept
    QCOMPARE(f.timeline.runs(0), runs0);

    f.call([](LiveSession& s) { s.seek(300); }); // forward again
    QTRY_VERIFY_WITH_TIMEOUT(f.pausedAt(300), kWait);
    QCOMPARE(poses(f.last()), at300);
    f.call([](LiveSession& s) { s.seek(0); });
    QTRY_VERIFY_WITH_TIMEOUT(f.pausedAt(0), kWait);
    Trial fresh(run.setup, run.setup->program->variableValues, 1);
    Snapshot start;
    start.capture(fresh.world(), false, -1);
    QCOMPARE(poses(f.last()), poses(start));
    // Playing on from a seek gives the recorded run again.
    f.playTo(30);
    QTRY_VERIFY_WITH_TIMEOUT(f.pausedAt(300), kWait);
    QCOMPARE(poses(f.last()), at300);
    QCOMPARE(f.timeline.runs(0), runs0);
}

void TestLiveDebug::seekReplaysLiveEdits()
{
    const LoadedRun run = construction();
    const QString name = QStringLiteral("VAR_WANDER_SPEED");
    QVERIFY(run.setup->program->variableIndex(name) >= 0);
    DebugFixture f;
    f.load(run);
    f.playTo(5);
    QTRY_VERIFY_WITH_TIMEOUT(f.pausedAt(50), kWait);
    f.call([name](LiveSession& s) { s.setVariable(name, 0.05); });
    f.call([](LiveSession& s) { s.moveBody(BodyKind::Robot, 2, 1.0, 1.0, 0.5); });
    f.playTo(15);
    QTRY_VERIFY_WITH_TIMEOUT(f.pausedAt(150), kWait);
    const std::vector<double> at150 = poses(f.last());
    f.playTo(20);
    QTRY_VERIFY_WITH_TIMEOUT(f.pausedAt(200), kWait);
    f.call([](LiveSession& s) { s.seek(150); });
    QTRY_VERIFY_WITH_TIMEOUT(f.pausedAt(150), kWait);
    QCOMPARE(poses(f.last()), at150);

    // An edit after seeking back replaces the recorded future from that cycle on.
    QCOMPARE(f.timeline.cycles(), 200);
    f.call([name](LiveSession& s) { s.setVariable(name, 0.5); });
    f.call([](LiveSession& s) { s.stepOnce(); });
    QTRY_VERIFY_WITH_TIMEOUT(f.pausedAt(151), kWait);
    QCOMPARE(f.timeline.cycles(), 151);
}

void TestLiveDebug::expressionBreakpointStopsAtTheFirstCycle()
{
    const LoadedRun run = construction();
    const QString text = QStringLiteral("COLLISIONS > 0 || NR_OF_BLOCKS_DROPPED >= 1 || BLOCKS_HELD >= 1");
    // Headless: the first cycle after which the expression holds.
    auto expression = BreakpointChecker::compileExpression(text, run.setup->program->variableNames);
    QVERIFY(expression.has_value());
    Trial t(run.setup, run.setup->program->variableValues, 1);
    std::vector<double> values;
    qint64 expected = -1;
    while (expected < 0 && t.world().steps() < 20000 && t.step()) {
        writeExpressionValues(t.metrics(), t.variables(), values);
        if (expression->holds(values))
            expected = t.world().steps();
    }
    QVERIFY2(expected > 1, "the expression never holds in the headless run");
    qInfo("'%s' first holds after %lld cycles", qPrintable(text), static_cast<long long>(expected));

    DebugFixture f;
    f.load(run);
    Breakpoint b;
    b.kind = Breakpoint::Kind::Expression;
    b.expression = text;
    f.call([b](LiveSession& s) { s.setBreakpoints({b}); });
    f.call([](LiveSession& s) {
        s.setSpeed(0);
        s.play();
    });
    QTRY_VERIFY_WITH_TIMEOUT(!f.hits.empty() && f.pausedAt(expected), kWait);
    QCOMPARE(f.hits.size(), size_t(1));
    QCOMPARE(f.hits[0].steps, expected);
    QCOMPARE(f.hits[0].index, 0);
    // Edge-triggered: playing on does not stop again while it stays true.
    f.playTo(double(expected) * f.last().interval + 5);
    QTRY_VERIFY_WITH_TIMEOUT(f.pausedAt(expected + 50), kWait);
    QCOMPARE(f.hits.size(), size_t(1));
}

void TestLiveDebug::behaviourBreakpointStopsAtTheFirstCycle()
{
    const LoadedRun run = construction();
    const Program& program = *run.setup->program;
    // Headless: the first cycle in which some behaviour other than the first one to run takes control of robot 2.
    const int robot = run.setup->robotOfController[2];
    Trial t(run.setup, program.variableValues, 1);
    int previous = -1;
    int first = -2;
    qint64 expected = -1;
    QString behaviour;
    while (expected < 0 && t.world().steps() < 20000 && t.step()) {
        const int active = t.controller(2).activeBehaviour();
        if (first == -2)
            first = active;
        if (active >= 0 && active != previous && active != first) {
            expected = t.world().steps();
            behaviour = program.behaviours[static_cast<size_t>(active)].name;
        }
        previous = active;
    }
    QVERIFY(expected > 1);
    qInfo("robot %d: '%s' first takes control after %lld cycles", robot, qPrintable(behaviour), static_cast<long long>(expected));

    DebugFixture f;
    f.load(run);
    Breakpoint b;
    b.kind = Breakpoint::Kind::BehaviourFires;
    b.behaviour = behaviour;
    b.robot = robot;
    Breakpoint other = b;
    other.behaviour = QStringLiteral("no_such_behaviour"); // kept, never hits
    f.call([b, other](LiveSession& s) { s.setBreakpoints({other, b}); });
    f.call([](LiveSession& s) {
        s.setSpeed(0);
        s.play();
    });
    QTRY_VERIFY_WITH_TIMEOUT(!f.hits.empty() && f.pausedAt(expected), kWait);
    QCOMPARE(f.hits[0].index, 1);
    QCOMPARE(f.hits[0].robot, robot);
    QCOMPARE(f.hits[0].steps, expected);
    QCOMPARE(f.last().robots[static_cast<size_t>(robot)].behaviour, behaviour);
}

void TestLiveDebug::conditionBreakpointFollowsTheArbiter()
{
    const LoadedRun run = construction();
    const Program& program = *run.setup->program;
    // The lowest-priority candidate: its conditions are checked only when nothing above fired.
    const int watched = program.candidates.back();
    const QString name = program.behaviours[static_cast<size_t>(watched)].name;
    Trial t(run.setup, program.variableValues, 1);
    qint64 expected = -1;
    while (expected < 0 && t.world().steps() < 20000 && t.step())
        for (int c = 0; c < t.controllerCount() && expected < 0; ++c)
            if (t.controller(c).arbitrated() && t.controller(c).activeBehaviour() == watched)
                expected = t.world().steps();
    QVERIFY(expected >= 1);
    DebugFixture f;
    f.load(run);
    Breakpoint b;
    b.kind = Breakpoint::Kind::ConditionsHold;
    b.behaviour = name;
    f.call([b](LiveSession& s) { s.setBreakpoints({b}); });
    f.call([](LiveSession& s) {
        s.setSpeed(0);
        s.play();
    });
    QTRY_VERIFY_WITH_TIMEOUT(!f.hits.empty() && f.pausedAt(expected), kWait);
    QCOMPARE(f.hits[0].steps, expected);
}

void TestLiveDebug::breakpointExpressionErrorsHaveAColumn()
{
    const LoadedRun run = construction();
    auto bad = BreakpointChecker::compileExpression(QStringLiteral("COLLISONS > 0"), run.setup->program->variableNames);
    QVERIFY(!bad.has_value());
    QCOMPARE(bad.error().line, 1);
    QCOMPARE(bad.error().column, 1);
    QVERIFY2(bad.error().message.contains(QStringLiteral("did you mean 'COLLISIONS'")), qPrintable(bad.error().message));
    auto syntax = BreakpointChecker::compileExpression(QStringLiteral("COLLISIONS > > 0"), run.setup->program->variableNames);
    QVERIFY(!syntax.has_value());
    QCOMPARE(syntax.error().column, 14);
    QVERIFY(BreakpointChecker::compileExpression(QStringLiteral("NR_OF_BLOCKS_DROPPED >= 3"), run.setup->program->variableNames).has_value());
}

QTEST_GUILESS_MAIN(TestLiveDebug)
#include "tst_livedebug.moc"
