// The studio's debugging aids (issue 14): the behaviour timeline view, the trial status line,
// the inspector's cycles per behaviour, the Breakpoints panel, and in the main window a
// breakpoint hit that pauses, selects and centres on the robot.
#include "app/studio/documentcontroller.h"
#include "app/studio/mainwindow.h"
#include "app/studio/simulationhost.h"
#include "core/control/registry.h"
#include "core/experiment/trial.h"
#include "core/sim/simrobot.h"
#include "core/sim/world.h"
#include "tests/experiment/sessionfixture.h"
#include "widgets/breakpointpanel.h"
#include "widgets/robotinspector.h"
#include "widgets/simcontrols.h"
#include "widgets/timelinepanel.h"
#include "widgets/timelineview.h"
#include "widgets/trialstatus.h"
#include "widgets/watchpanel.h"
#include "widgets/worldview.h"

#include <QImage>
#include <QSignalSpy>
#include <QTest>
#include <cmath>
#include <vector>

using namespace bebal;
using namespace bebal::testing;

namespace {

constexpr int kWait = 60000; // ms

QString example(const char* path) { return QStringLiteral(BEBAL_SOURCE_DIR "/examples/") + QLatin1String(path); }

LoadedRun construction()
{
    return loadExample("construction/construction-4.world", "construction/construction-4.xml", "construction/construction.var");
}

/// A session on its thread wired to a timeline view as the main window wires it.
struct TimelineFixture : SessionFixture {
    TimelineFixture()
    {
        view.resize(900, 200);
        QObject::connect(session, &LiveSession::traceReady, &view, &TimelineView::setTrace);
        QObject::connect(session, &LiveSession::snapshotReady, &view, &TimelineView::setSnapshot);
        QObject::connect(session, &LiveSession::traceReady, this, [this](const LiveTrace& t) { lastTrace = t; });
        QObject::connect(&view, &TimelineView::seekRequested, session, &LiveSession::seek);
    }
    [[nodiscard]] bool pausedAt(qint64 steps) const
    {
        return !snapshots.empty() && !last().running && last().steps == steps && view.cursorSteps() == steps;
    }
    TimelineView view;
    LiveTrace lastTrace;
};

} // namespace

class TestTimeline : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void bandsAreTheControllersBehaviours();
    void clickSeeksToThatMoment();
    void hoverTellsBehaviourAndConditions();
    void trialStatusText();
    void inspectorCountsCyclesPerBehaviour();
    void breakpointPanelChecksExpressions();
    void breakpointHitCentresOnTheRobot();
    void watchesSampleTheFrames();
};

void TestTimeline::bandsAreTheControllersBehaviours()
{
    const LoadedRun run = construction();
    TimelineFixture f;
    f.load(run);
    f.call([](LiveSession& s) {
        s.setSpeed(0);
        s.playUntil(40);
    });
    QTRY_VERIFY_WITH_TIMEOUT(f.pausedAt(400), kWait);
    QCOMPARE(f.view.rowRobots().size(), qsizetype(run.setup->robotOfController.size()));

    // What the view holds is what the controllers did, cycle by cycle.
    Trial t(run.setup, run.setup->program->variableValues, 1);
    const BehaviourTimeline& tl = f.view.timeline();
    for (qint64 cycle = 0; cycle < 400; ++cycle) {
        t.step();
        for (int c = 0; c < t.controllerCount(); ++c) {
            const int id = tl.behaviourAt(run.setup->robotOfController[static_cast<size_t>(c)], cycle);
            QCOMPARE(id < 0 ? QString() : tl.behaviourNames()[id], t.controller(c).activeBehaviourName());
        }
    }

    // And what it paints: each stretch at least 4 px wide in its behaviour's colour.
    const QImage image = f.view.viewport()->grab().toImage();
    int checked = 0;
    for (int row = 0; row < f.view.rowRobots().size(); ++row) {
        const int robot = f.view.rowRobots()[row];
        const int y = f.view.yOfRow(row) + TimelineView::kRowHeight / 2;
        const std::vector<BehaviourRun>& runs = tl.runs(robot);
        for (int i = 0; i < static_cast<int>(runs.size()); ++i) {
            if (!runs[static_cast<size_t>(i)].arbitrated)
                continue; // hatched
            const double x0 = f.view.xOfTime(double(runs[static_cast<size_t>(i)].cycle) * f.view.interval());
            const double x1 = f.view.xOfTime(double(tl.runEnd(robot, i)) * f.view.interval());
            if (x1 - x0 < 4)
                continue;
            const QColor painted = image.pixelColor(static_cast<int>((x0 + x1) / 2), y);
            if (std::abs((x0 + x1) / 2 - f.view.xOfTime(40.0)) < 3)
                continue; // under the cursor
            QCOMPARE(painted.rgb(), TimelineView::behaviourColour(runs[static_cast<size_t>(i)].behaviour).rgb());
            ++checked;
        }
    }
    qInfo("%d stretches checked by colour", checked);
    QVERIFY(checked >= 4);
}

void TestTimeline::clickSeeksToThatMoment()
{
    const LoadedRun run = construction();
    TimelineFixture f;
    f.load(run);
    f.call([](LiveSession& s) {
        s.setSpeed(0);
        s.playUntil(30);
    });
    QTRY_VERIFY_WITH_TIMEOUT(f.pausedAt(300), kWait);
    QSignalSpy chosen(&f.view, &TimelineView::robotChosen);
    const int row = 1;
    const QPoint at(static_cast<int>(std::lround(f.view.xOfTime(12.34))), f.view.yOfRow(row) + 5);
    const qint64 steps = f.view.stepsAt(at.x());
    QVERIFY(steps > 110 && steps < 135);
    QTest::mouseClick(f.view.viewport(), Qt::LeftButton, {}, at);
    QTRY_VERIFY_WITH_TIMEOUT(f.pausedAt(steps), kWait);
    QCOMPARE(chosen.size(), 1);
    QCOMPARE(chosen[0][0].toInt(), f.view.rowRobots()[row]);
    // The world view's frame is that moment of the trial, as a headless run has it.
    Trial t(run.setup, run.setup->program->variableValues, 1);
    for (qint64 i = 0; i < steps; ++i)
        t.step();
    for (int r = 0; r < t.world().robotCount(); ++r) {
        QCOMPARE(f.last().robots[static_cast<size_t>(r)].position.x, t.world().robot(r).position().x);
        QCOMPARE(f.last().robots[static_cast<size_t>(r)].position.y, t.world().robot(r).position().y);
    }
    QCOMPARE(f.view.timeline().cycles(), 300); // the recorded future stays
}

void TestTimeline::hoverTellsBehaviourAndConditions()
{
    TimelineView view;
    Scene* scene = new Scene;
    scene->robots.append(RobotSpecScene{});
    scene->robots[0].name = QStringLiteral("pioneer");
    Snapshot s;
    s.scene.reset(scene);
    s.robots.resize(1);
    s.robots[0].controlled = true;
    view.setSnapshot(s);
    LiveTrace t;
    t.interval = 0.1;
    t.steps = 30;
    t.timeline.restart = true;
    t.timeline.robots = 1;
    t.timeline.cycles = 30;
    t.timeline.names = {QStringLiteral("avoid"), QStringLiteral("wander")};
    t.timeline.added = {{0, {0, 1, true}}, {0, {10, 0, true}}, {0, {20, 0, false}}, {0, {25, -1, true}}};
    view.setTrace(t);
    view.setConditions({{QStringLiteral("avoid"), {QStringLiteral("laser FRONT LESS_THAN 0.5")}}, {QStringLiteral("wander"), {}}},
                       {QStringLiteral("wander"), QStringLiteral("avoid")});
    const QString fired = view.describe(0, 12);
    QVERIFY2(fired == (QStringLiteral("pioneer, cycle 12 (1.20–1.30 s)\nBehaviour: avoid — it fired: its conditions held:\n"
                                             "  ✓ laser FRONT LESS_THAN 0.5\n  (the conditions of wander, of higher priority, did not hold)\n"
                                             "This stretch: 1.00–2.00 s, cycles 10–19.\nClick to show the trial at this moment.")),
             qPrintable(fired));
    QVERIFY(view.describe(0, 22).contains(QStringLiteral("avoid — it kept control from an earlier cycle")));
    QVERIFY(view.describe(0, 27).contains(QStringLiteral("no candidate's conditions held")));
    QVERIFY(view.describe(0, 30).isEmpty()); // not recorded yet
}

void TestTimeline::trialStatusText()
{
    LiveTrace t;
    t.time = 12.34;
    t.metrics.blocksDropped = 2;
    t.metrics.collisions = 1;
    QCOMPARE(TrialStatus::format(t), QStringLiteral("12.3 s · blocks delivered: 2 · collisions: 1"));
    t.hasFitness = true;
    t.fitness = 133.25;
    t.metrics.blocksDropped = 1;
    t.metrics.collisions = 0;
    QCOMPARE(TrialStatus::format(t), QStringLiteral("12.3 s · blocks delivered: 1 · collisions: 0 · fitness: 133.25"));
    QCOMPARE(TrialStatus::fitnessText(std::nan("")), QStringLiteral("nan"));
    QCOMPARE(TrialStatus::fitnessText(-HUGE_VAL), QStringLiteral("-inf"));
}

void TestTimeline::inspectorCountsCyclesPerBehaviour()
{
    RobotInspector inspector;
    inspector.setRobot(0);
    LiveTrace t;
    t.robot = 0;
    t.behaviourCycles = {{QStringLiteral("avoid"), 30}, {QStringLiteral("wander"), 90}};
    inspector.setTrace(t);
    QCOMPARE(inspector.behaviourCycleRows(), QStringList({QStringLiteral("avoid 30 25.0 %"), QStringLiteral("wander 90 75.0 %")}));
    t.robot = 1; // another robot's trace: nothing to show for robot 0
    inspector.setTrace(t);
    QVERIFY(inspector.behaviourCycleRows().isEmpty());
}

void TestTimeline::breakpointPanelChecksExpressions()
{
    BreakpointPanel panel;
    Scene scene;
    scene.robots.append(RobotSpecScene{});
    scene.robots[0].name = QStringLiteral("r1");
    panel.setContext({QStringLiteral("avoid"), QStringLiteral("wander")}, {QStringLiteral("VAR_SPEED")}, scene, {0});
    QSignalSpy changed(&panel, &BreakpointPanel::breakpointsChanged);
    Breakpoint bad;
    bad.kind = Breakpoint::Kind::Expression;
    bad.expression = QStringLiteral("COLLISONS > 0");
    QVERIFY(!panel.addBreakpoint(bad));
    QVERIFY2(panel.errorText().startsWith(QStringLiteral("column 1: ")) && panel.errorText().contains(QStringLiteral("'COLLISIONS'")),
             qPrintable(panel.errorText()));
    QCOMPARE(changed.size(), 0);
    Breakpoint good = bad;
    good.expression = QStringLiteral("COLLISIONS > 0 && VAR_SPEED > 0.1");
    QVERIFY(panel.addBreakpoint(good));
    QVERIFY(panel.errorText().isEmpty());
    Breakpoint fires;
    fires.behaviour = QStringLiteral("avoid");
    fires.robot = 0;
    QVERIFY(panel.addBreakpoint(fires));
    QCOMPARE(changed.size(), 2);
    QCOMPARE(panel.breakpoints().size(), 2);
    QCOMPARE(panel.describe(fires), QStringLiteral("avoid fires (r1)"));
    QCOMPARE(panel.describe(good), QStringLiteral("COLLISIONS > 0 && VAR_SPEED > 0.1 becomes true"));
    panel.showHit(BreakpointHit{1, 0, 57, 5.7});
    QCOMPARE(panel.hitText(), QStringLiteral("Stopped at 5.70 s (cycle 56, r1): avoid fires (r1)"));
    panel.setCandidates({QStringLiteral("wander")}); // a live edit removed 'avoid'
    QCOMPARE(panel.describe(fires), QStringLiteral("avoid fires (r1) — never stops: the behaviours have no 'avoid'"));
    panel.setBreakpointEnabled(0, false);
    QCOMPARE(changed.size(), 3);
    QVERIFY(!changed.last()[0].value<QList<Breakpoint>>()[0].enabled);
    panel.removeBreakpoint(0);
    QCOMPARE(panel.breakpoints().size(), 1);
}

void TestTimeline::breakpointHitCentresOnTheRobot()
{
    MainWindow w(Registry::createDefault(), false, false);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.documents()->open(example("construction/construction-4.exp")));
    QTRY_VERIFY_WITH_TIMEOUT(w.worldView()->snapshot().scene != nullptr, kWait);
    const int robot = w.documents()->project().run.setup->robotOfController[3];
    Breakpoint b;
    b.behaviour = w.documents()->project().run.setup->program->behaviours[static_cast<size_t>(
                                                                                w.documents()->project().run.setup->program->candidates.back())]
                      .name;
    b.robot = robot;
    QVERIFY(w.breakpoints()->addBreakpoint(b));
    // Received on this thread (a queued connection): a QSignalSpy on the session would append
    // on the simulation thread while this one reads it.
    std::vector<BreakpointHit> hits;
    QObject receiver;
    QObject::connect(w.simulation()->session(), &LiveSession::breakpointHit, &receiver, [&hits](const BreakpointHit& h) { hits.push_back(h); });
    w.simControls()->setSpeed(0);
    w.simControls()->playAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(hits.size() == 1, kWait);
    const BreakpointHit h = hits.front();
    QCOMPARE(h.robot, robot);
    QTRY_VERIFY_WITH_TIMEOUT(!w.worldView()->snapshot().running && w.worldView()->snapshot().steps == h.steps, kWait);
    QCOMPARE(w.worldView()->selectedRobot(), robot);
    QCOMPARE(w.inspector()->robot(), robot);
    const Vec2 p = w.worldView()->snapshot().robots[static_cast<size_t>(robot)].position;
    QVERIFY(std::abs(w.worldView()->centre().x() - p.x) < 1e-9 && std::abs(w.worldView()->centre().y() - p.y) < 1e-9);
    QVERIFY(w.breakpoints()->hitText().startsWith(QStringLiteral("Stopped at ")));
    QVERIFY(w.trialStatus()->text().startsWith(QString::number(h.time, 'f', 1) + QStringLiteral(" s · ")));
    QVERIFY(w.trialStatus()->text().contains(QStringLiteral(" · fitness: ")));
}

void TestTimeline::watchesSampleTheFrames()
{
    const LoadedRun run = construction();
    SessionFixture f;
    WatchPanel watches;
    QObject::connect(f.session, &LiveSession::traceReady, &watches, &WatchPanel::setTrace);
    QObject::connect(f.session, &LiveSession::snapshotReady, &watches, &WatchPanel::setSnapshot);
    watches.setContext(run.setup->scene, run.setup->program->variableNames, false);
    const int robot = run.setup->robotOfController[0];
    watches.setRobot(robot);
    const QStringList offered = watches.offered();
    const QString name = run.setup->scene->robots[robot].name;
    const auto distance = static_cast<int>(offered.indexOf(name + QStringLiteral(": distance travelled [m]")));
    const auto metric = static_cast<int>(offered.indexOf(QStringLiteral("DISTANCE_TRAVELLED")));
    QVERIFY(distance >= 0 && metric >= 0);
    QVERIFY(!offered.contains(QStringLiteral("fitness so far")));
    QVERIFY(watches.addWatch(distance));
    QVERIFY(watches.addWatch(metric));
    QCOMPARE(watches.watchCount(), 2);
    f.load(run);
    f.call([robot](LiveSession& s) {
        s.selectRobot(robot);
        s.setSpeed(0);
        s.playUntil(20);
    });
    QTRY_VERIFY_WITH_TIMEOUT(!f.snapshots.empty() && !f.last().running && f.last().steps == 200, kWait);
    QCoreApplication::processEvents();
    // The last sample is the robot's distance at 20 s, as a headless run has it; samples only grow in time.
    Trial t(run.setup, run.setup->program->variableValues, 1);
    for (int i = 0; i < 200; ++i)
        t.step();
    const QList<QPointF>& d = watches.samples(0);
    QVERIFY(d.size() >= 2);
    QCOMPARE(d.back().x(), 20.0);
    QCOMPARE(d.back().y(), t.world().robot(robot).distance());
    QCOMPARE(watches.samples(1).back().y(), t.metrics().distance);
    for (qsizetype i = 1; i < d.size(); ++i)
        QVERIFY(d[i].x() > d[i - 1].x());
    // Back in time: the samples after the new moment go.
    f.call([](LiveSession& s) { s.seek(50); });
    QTRY_VERIFY_WITH_TIMEOUT(f.last().steps == 50, kWait);
    QCoreApplication::processEvents();
    QCOMPARE(watches.samples(0).back().x(), 5.0);
}

QTEST_MAIN(TestTimeline)
#include "tst_timeline.moc"
