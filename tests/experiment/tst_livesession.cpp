// LiveSession (core/experiment/livesession): a trial stepped on its own thread for the studio.
#include "core/control/custombehaviour.h"
#include "core/experiment/trial.h"
#include "core/sim/simrobot.h"
#include "core/sim/world.h"
#include "tests/experiment/sessionfixture.h"

#include <QElapsedTimer>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <numbers>

using namespace bebal;
using namespace bebal::testing;

namespace {

constexpr int kWait = 20000; // ms; generous for a loaded machine

LoadedRun avoid() { return loadExample("avoid/avoid.cfg", "avoid/avoid.xml", "avoid/avoid.var"); }

/// The avoid example without its time limit: at full speed its 900 s take a few milliseconds.
LoadedRun endlessAvoid()
{
    LoadedRun run = avoid();
    run.setup->maxSimTime = 0;
    return run;
}
LoadedRun gripper() { return loadExample("gripper/gripper.cfg", "gripper/gripper.xml", "gripper/gripper.var"); }

/// The robot's position after `steps` headless steps, variable `name` set to `value` after `switchAt` steps.
Vec2 headless(const LoadedRun& run, int steps, const QString& name = {}, double value = 0, int switchAt = 0)
{
    Trial t(run.setup, run.setup->program->variableValues, 1);
    for (int i = 0; i < steps; ++i) {
        if (!name.isEmpty() && i == switchAt)
            t.variables()[static_cast<size_t>(run.setup->program->variableIndex(name))] = value;
        t.step();
    }
    return t.world().robot(0).position();
}

/// A custom behaviour that throws: a runtime fault inside the trial.
class Boom : public CustomBehaviour {
public:
    Status run(CustomContext&, std::span<const double>) override { throw std::runtime_error("boom"); }
};

} // namespace

class TestLiveSession : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void loadShowsTheStartPaused();
    void stepAdvancesExactlyOneInterval();
    void aBlendedRobotShowsEveryActiveBehaviourWithItsWeight();
    void resetReturnsToTimeZeroAndTheStartPoses();
    void playAndPause();
    void playUntilStopsAtTheTime();
    void variableEditsApplyLive();
    void unknownVariableIsReported();
    void moveRobotWhilePaused();
    void moveIsRefusedWhilePlaying();
    void moveBlockAndHeldBlock();
    void selectedRobotCarriesReadings();
    void raysAreSentOnlyWhenEnabled();
    void snapshotsAreThrottledAtFullSpeed();
    void framesWaitForTheViewToPaintThem();
    void trialOverPausesAndPlayRestarts();
    void exceptionInABehaviourPausesWithAMessage();
};

void TestLiveSession::loadShowsTheStartPaused()
{
    SessionFixture f;
    const LoadedRun run = avoid();
    f.load(run);
    QTRY_VERIFY_WITH_TIMEOUT(!f.snapshots.empty(), kWait);
    const Snapshot& s = f.last();
    QVERIFY(s.scene);
    QCOMPARE(s.time, 0.0);
    QCOMPARE(s.steps, qint64(0));
    QVERIFY(!s.running);
    QVERIFY(!s.over);
    QCOMPARE(s.robots.size(), size_t(1));
    QCOMPARE(s.robots[0].position.x, 1.6);
    QCOMPARE(s.robots[0].position.y, 2.0);
    QCOMPARE(s.robots[0].heading, 30.0 * std::numbers::pi / 180.0);
    QVERIFY(s.robots[0].controlled);
    QCOMPARE(s.robots[0].trail.size(), size_t(1)); // the start of the trail
    QVERIFY(s.robots[0].trailBreak);
}

void TestLiveSession::stepAdvancesExactlyOneInterval()
{
    SessionFixture f;
    const LoadedRun run = avoid();
    f.load(run);
    QTRY_VERIFY_WITH_TIMEOUT(!f.snapshots.empty(), kWait);
    f.call([](LiveSession& s) { s.stepOnce(); });
    QTRY_VERIFY_WITH_TIMEOUT(f.last().steps == 1, kWait);
    QCOMPARE(f.last().time, 0.1);
    QCOMPARE(f.last().interval, 0.1);
    QVERIFY(!f.last().running);
    f.call([](LiveSession& s) { s.stepOnce(); });
    QTRY_VERIFY_WITH_TIMEOUT(f.last().steps == 2, kWait);
    QCOMPARE(f.last().time, 0.1 + 0.1);
    // The session steps exactly like a headless trial.
    const Vec2 expected = headless(run, 2);
    QCOMPARE(f.last().robots[0].position.x, expected.x);
    QCOMPARE(f.last().robots[0].position.y, expected.y);
    QCOMPARE(f.last().robots[0].behaviour, QStringLiteral("wander"));
}

void TestLiveSession::aBlendedRobotShowsEveryActiveBehaviourWithItsWeight()
{
    SessionFixture f;
    f.load(loadExample("blend/avoid/avoid.cfg", "blend/avoid/avoid.xml", "blend/avoid/avoid.var"));
    QTRY_VERIFY_WITH_TIMEOUT(!f.snapshots.empty(), kWait);
    f.call([](LiveSession& s) { s.stepOnce(); });
    QTRY_VERIFY_WITH_TIMEOUT(f.last().steps == 1, kWait);
    // its label: each active behaviour with its weight (the .var's), then the blended command
    const QString label = f.last().robots[0].behaviour;
    static const QRegularExpression shape(QStringLiteral("^(avoid_left ×3|avoid_right ×3|avoid_front ×3|wander ×1)"
                                                         "( \\+ (avoid_left ×3|avoid_right ×3|avoid_front ×3|wander ×1))* → -?[0-9.]+ m/s, -?[0-9.e-]+ deg/s$"));
    QVERIFY2(shape.match(label).hasMatch(), qPrintable(label));
}

void TestLiveSession::resetReturnsToTimeZeroAndTheStartPoses()
{
    SessionFixture f;
    f.load(avoid());
    QTRY_VERIFY_WITH_TIMEOUT(!f.snapshots.empty(), kWait);
    const quint64 epoch = f.last().epoch;
    f.call([](LiveSession& s) {
        for (int i = 0; i < 30; ++i)
            s.stepOnce();
    });
    QTRY_VERIFY_WITH_TIMEOUT(f.last().steps == 30, kWait);
    QVERIFY(f.last().robots[0].position.x != 1.6);
    f.call([](LiveSession& s) { s.reset(); });
    QTRY_VERIFY_WITH_TIMEOUT(f.last().steps == 0, kWait);
    QCOMPARE(f.last().time, 0.0);
    QCOMPARE(f.last().robots[0].position.x, 1.6);
    QCOMPARE(f.last().robots[0].position.y, 2.0);
    QCOMPARE(f.last().robots[0].heading, 30.0 * std::numbers::pi / 180.0);
    QVERIFY(f.last().epoch > epoch);
    QVERIFY(f.last().robots[0].trailBreak);
}

void TestLiveSession::playAndPause()
{
    SessionFixture f;
    f.load(endlessAvoid());
    f.call([](LiveSession& s) {
        s.setSpeed(0);
        s.play();
    });
    QTRY_VERIFY_WITH_TIMEOUT(f.last().running && f.last().time > 1.0, kWait);
    f.call([](LiveSession& s) { s.pause(); });
    QTRY_VERIFY_WITH_TIMEOUT(!f.last().running, kWait);
    const double pausedAt = f.last().time;
    const qint64 steps = f.last().steps;
    QTest::qWait(200);
    QCOMPARE(f.last().time, pausedAt);
    QCOMPARE(f.last().steps, steps);
    QVERIFY(f.last().realTimeFactor == 0);
}

void TestLiveSession::playUntilStopsAtTheTime()
{
    SessionFixture f;
    f.load(avoid());
    f.call([](LiveSession& s) {
        s.setSpeed(0);
        s.playUntil(2.0);
    });
    QTRY_VERIFY_WITH_TIMEOUT(f.last().steps > 0 && !f.last().running, kWait);
    QCOMPARE(f.last().steps, qint64(20));
    QVERIFY(std::abs(f.last().time - 2.0) < 1e-9);
}

void TestLiveSession::variableEditsApplyLive()
{
    const LoadedRun run = avoid();
    const QString name = QStringLiteral("VAR_AVOID_SONAR_MIN");
    // A sonar threshold at the sonar's full range makes the robot avoid from the first cycle.
    const Vec2 edited = headless(run, 50, name, 5.0, 20);
    const Vec2 plain = headless(run, 50);
    QVERIFY2((edited - plain).length() > 0.05, "the edit must change the path for this test to mean anything");

    SessionFixture f;
    f.load(run);
    f.call([](LiveSession& s) {
        for (int i = 0; i < 20; ++i)
            s.stepOnce();
    });
    f.call([name](LiveSession& s) { s.setVariable(name, 5.0); });
    f.call([](LiveSession& s) {
        for (int i = 0; i < 30; ++i)
            s.stepOnce();
    });
    QTRY_VERIFY_WITH_TIMEOUT(!f.snapshots.empty() && f.last().steps == 50, kWait);
    QCOMPARE(f.last().robots[0].position.x, edited.x);
    QCOMPARE(f.last().robots[0].position.y, edited.y);

    // Reset keeps the edited value: the run now matches a headless one edited from the start.
    const Vec2 fromStart = headless(run, 50, name, 5.0, 0);
    f.call([](LiveSession& s) {
        s.reset();
        for (int i = 0; i < 50; ++i)
            s.stepOnce();
    });
    QTRY_VERIFY_WITH_TIMEOUT(f.last().epoch > f.snapshots.front().epoch + 0 && f.last().steps == 50 && f.snapshots.size() > 60, kWait);
    QCOMPARE(f.last().robots[0].position.x, fromStart.x);
    QCOMPARE(f.last().robots[0].position.y, fromStart.y);
    QVERIFY(f.messages.isEmpty());
}

void TestLiveSession::unknownVariableIsReported()
{
    SessionFixture f;
    f.load(avoid());
    f.call([](LiveSession& s) {
        s.setVariable(QStringLiteral("VAR_NOPE"), 1.0);
        s.setVariable(QStringLiteral("VAR_AVOID_SONAR_MIN"), std::nan(""));
    });
    QTRY_COMPARE_WITH_TIMEOUT(f.messages.size(), qsizetype(2), kWait);
    QCOMPARE(f.messages[0].level, QtWarningMsg);
    QCOMPARE(f.messages[0].text, QStringLiteral("variable 'VAR_NOPE' is not used by the behaviours: the running simulation is unchanged"));
    QCOMPARE(f.messages[1].text, QStringLiteral("variable 'VAR_AVOID_SONAR_MIN' must be a finite number"));
}

void TestLiveSession::moveRobotWhilePaused()
{
    SessionFixture f;
    f.load(avoid());
    f.call([](LiveSession& s) {
        s.stepOnce();
        s.moveBody(BodyKind::Robot, 0, 0.5, -1.0, 0.25);
    });
    QTRY_VERIFY_WITH_TIMEOUT(f.moved.size() == 1 && f.last().steps == 1 && f.last().robots[0].position.x < 1, kWait);
    const RobotFrame& r = f.last().robots[0];
    QVERIFY(std::abs(r.position.x - 0.5) < 1e-6);
    QVERIFY(std::abs(r.position.y + 1.0) < 1e-6);
    QVERIFY(std::abs(r.heading - 0.25) < 1e-6);
    QVERIFY(r.trailBreak);
    QCOMPARE(f.moved[0].kind, BodyKind::Robot);
    QCOMPARE(f.moved[0].name, QStringLiteral("robot1"));
    QCOMPARE(f.moved[0].x, r.position.x);
    // The moved pose is the new start pose.
    f.call([](LiveSession& s) { s.reset(); });
    QTRY_VERIFY_WITH_TIMEOUT(f.last().steps == 0, kWait);
    QVERIFY(std::abs(f.last().robots[0].position.x - 0.5) < 1e-6);
    QVERIFY(std::abs(f.last().robots[0].heading - 0.25) < 1e-6);
    QCOMPARE(f.last().scene->robots[0].position.x, f.last().robots[0].position.x);
}

void TestLiveSession::moveIsRefusedWhilePlaying()
{
    SessionFixture f;
    f.load(avoid());
    f.call([](LiveSession& s) {
        s.setSpeed(1);
        s.play();
        s.moveBody(BodyKind::Robot, 0, -3, -3, 0);
    });
    QTRY_VERIFY_WITH_TIMEOUT(!f.messages.isEmpty(), kWait);
    QCOMPARE(f.messages[0].text, QStringLiteral("pause the simulation to move robots and blocks"));
    QVERIFY(f.moved.isEmpty());
    QVERIFY(std::abs(f.last().robots[0].position.x - 1.6) < 0.5);
}

void TestLiveSession::moveBlockAndHeldBlock()
{
    SessionFixture f;
    f.load(gripper());
    f.call([](LiveSession& s) { s.moveBody(BodyKind::Object, 0, 1.0, -1.5, 0.5); });
    QTRY_VERIFY_WITH_TIMEOUT(f.moved.size() == 1, kWait);
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(f.last().objects[0].position.x - 1.0) < 1e-6, kWait);
    QVERIFY(std::abs(f.last().objects[0].position.y + 1.5) < 1e-6);
    QCOMPARE(f.moved[0].kind, BodyKind::Object);
    QCOMPARE(f.moved[0].name, QStringLiteral("block1"));
    // Run until the robot holds the block; a held block cannot be moved by hand.
    f.call([](LiveSession& s) {
        s.setSpeed(0);
        s.play();
    });
    QTRY_VERIFY_WITH_TIMEOUT(f.last().objects[0].heldBy == 0, 60000);
    f.call([](LiveSession& s) {
        s.pause();
        s.moveBody(BodyKind::Object, 0, 3, 3, 0);
    });
    const QString refused = QStringLiteral("block 'block1' is held by a robot: open its gripper first");
    QTRY_VERIFY_WITH_TIMEOUT(std::any_of(f.messages.begin(), f.messages.end(), [&](const Message& m) { return m.text == refused; }), kWait);
    QCOMPARE(f.moved.size(), qsizetype(1));
}

void TestLiveSession::selectedRobotCarriesReadings()
{
    SessionFixture f;
    f.load(avoid());
    f.call([](LiveSession& s) { s.selectRobot(0); });
    QTRY_VERIFY_WITH_TIMEOUT(!f.snapshots.empty() && f.last().selected.has_value(), kWait);
    const SensorReadings& r = *f.last().selected;
    QCOMPARE(r.robot, 0);
    QCOMPARE(r.sonar.size(), size_t(16));
    for (double v : r.sonar)
        QVERIFY(v >= 0 && v <= 5);
    QVERIFY(!r.laserPresent);
    QVERIFY(!r.cameraPresent);
    QVERIFY(!r.gripperPresent);
    f.call([](LiveSession& s) { s.selectRobot(-1); });
    QTRY_VERIFY_WITH_TIMEOUT(!f.last().selected.has_value(), kWait);

    SessionFixture g;
    g.load(gripper());
    g.call([](LiveSession& s) { s.selectRobot(0); });
    QTRY_VERIFY_WITH_TIMEOUT(!g.snapshots.empty() && g.last().selected.has_value(), kWait);
    QVERIFY(g.last().selected->gripperPresent);
    QVERIFY(g.last().selected->gripperOpen);
    QVERIFY(g.last().selected->cameraPresent);
    QCOMPARE(g.last().selected->held, -1);
}

void TestLiveSession::raysAreSentOnlyWhenEnabled()
{
    SessionFixture f;
    f.load(avoid());
    QTRY_VERIFY_WITH_TIMEOUT(!f.snapshots.empty(), kWait);
    QVERIFY(!f.last().raysIncluded);
    QVERIFY(f.last().robots[0].sonarHits.empty());
    f.call([](LiveSession& s) {
        s.setRaysEnabled(true);
        s.selectRobot(0);
    });
    QTRY_VERIFY_WITH_TIMEOUT(f.last().raysIncluded && f.last().selected, kWait);
    const RobotFrame& r = f.last().robots[0];
    QCOMPARE(r.sonarHits.size(), size_t(16));
    QVERIFY(r.laserHits.empty());
    // Each ray ends as far from its transducer as the reading says.
    const RobotSpecScene& spec = f.last().scene->robots[0];
    for (size_t k = 0; k < 16; ++k) {
        const Vec2 o = spec.sonar.beams[k].origin;
        const double c = std::cos(r.heading), s = std::sin(r.heading);
        const Vec2 origin{r.position.x + c * o.x - s * o.y, r.position.y + s * o.x + c * o.y};
        QVERIFY(std::abs((r.sonarHits[k] - origin).length() - f.last().selected->sonar[k]) < 1e-9);
    }
}

/// Plays at full speed for one second of wall time, then pauses: the snapshots sent meanwhile
/// and the wall seconds it took.
void playFlatOutForASecond(SessionFixture& f, double& frames, double& seconds)
{
    const size_t before = f.snapshots.size();
    QElapsedTimer wall;
    wall.start();
    f.call([](LiveSession& s) {
        s.setSpeed(0);
        s.play();
    });
    QTest::qWait(1000);
    f.call([](LiveSession& s) { s.pause(); });
    QTRY_VERIFY_WITH_TIMEOUT(!f.last().running, kWait);
    seconds = double(wall.elapsed()) / 1000.0;
    frames = double(f.snapshots.size() - before);
}

void TestLiveSession::snapshotsAreThrottledAtFullSpeed()
{
    SessionFixture f;
    f.load(endlessAvoid());
    QTRY_VERIFY_WITH_TIMEOUT(!f.snapshots.empty(), kWait);
    double frames = 0, seconds = 0;
    playFlatOutForASecond(f, frames, seconds);
    if (QTest::currentTestFailed())
        return;
    qInfo("%.0f snapshots in %.2f s while simulating %.0f s", frames, seconds, f.last().time);
    QVERIFY2(frames <= seconds * LiveSession::kMaxFramesPerSecond * 1.2 + 5, qPrintable(QString::number(frames)));
    QVERIFY(frames >= 2);
    QVERIFY(f.last().time > 10); // far faster than the ~1 s of real time
}

void TestLiveSession::framesWaitForTheViewToPaintThem()
{
    // A view that acknowledged one frame and then paints nothing (hidden, or busy): the session
    // sends a frame only every kMaxUnpaintedMs, and keeps stepping at full speed meanwhile.
    SessionFixture f;
    f.load(endlessAvoid());
    QTRY_VERIFY_WITH_TIMEOUT(!f.snapshots.empty(), kWait);
    f.call([](LiveSession& s) { s.framePainted(0); });
    double frames = 0, seconds = 0;
    playFlatOutForASecond(f, frames, seconds);
    if (QTest::currentTestFailed())
        return;
    qInfo("%.0f snapshots in %.2f s without paints, %.0f s simulated", frames, seconds, f.last().time);
    // play() and pause() send one each; in between at most one per kMaxUnpaintedMs.
    QVERIFY2(frames <= seconds * 1000.0 / LiveSession::kMaxUnpaintedMs + 3, qPrintable(QString::number(frames)));
    QVERIFY(f.last().time > 10);
    // User actions are never held back: three steps, three frames.
    const size_t paused = f.snapshots.size();
    for (int i = 0; i < 3; ++i)
        f.call([](LiveSession& s) { s.stepOnce(); });
    QTRY_COMPARE_WITH_TIMEOUT(f.snapshots.size(), paused + 3, kWait);
}

void TestLiveSession::trialOverPausesAndPlayRestarts()
{
    SessionFixture f;
    LoadedRun run = gripper();
    run.setup->maxSimTime = 3.0;
    f.load(run);
    f.call([](LiveSession& s) {
        s.setSpeed(0);
        s.play();
    });
    QTRY_COMPARE_WITH_TIMEOUT(f.overAt.size(), qsizetype(1), kWait);
    QTRY_VERIFY_WITH_TIMEOUT(f.last().over && !f.last().running, kWait);
    QVERIFY(std::abs(f.last().time - 3.0) < 1e-9);
    QCOMPARE(f.messages.back().text, QStringLiteral("the trial is over at 3 s"));
    f.call([](LiveSession& s) { s.stepOnce(); });
    QTRY_COMPARE_WITH_TIMEOUT(f.messages.back().text, QStringLiteral("the trial is over at 3 s: reset to run it again"), kWait);
    f.call([](LiveSession& s) { s.play(); });
    QTRY_VERIFY_WITH_TIMEOUT(f.messages.size() >= 3 && f.messages[2].text == QStringLiteral("the trial was over: started again from the beginning"), kWait);
    QTRY_COMPARE_WITH_TIMEOUT(f.overAt.size(), qsizetype(2), kWait);
}

void TestLiveSession::exceptionInABehaviourPausesWithAMessage()
{
    QTemporaryDir dir;
    auto write = [&](const char* name, const QString& text) {
        QFile file(dir.filePath(QLatin1String(name)));
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(text.toUtf8());
    };
    write("boom.world", QStringLiteral(R"(include "%1/resources/worlds/bebal/pioneer.inc"
size [ 8 8 ]
bebal_pioneer ( name "robot1" pose [ 0 0 0 0 ] )
)").arg(QStringLiteral(BEBAL_SOURCE_DIR)));
    write("boom.xml", QStringLiteral(R"(<bbl><Robots><Robot name="robot1" host="localhost" port="6665"/></Robots><Behaviours>
<Behaviour name="boom" type="custom"><Conditions><Condition type="simulation"><Constraint value="SIM_TIME_GREATER_THAN"/><Constraint value="0.5"/></Condition></Conditions></Behaviour>
<Behaviour name="go"><Conditions><Condition type="simulation"><Constraint value="SIM_TIME_GREATER_THAN"/><Constraint value="-1"/></Condition></Conditions>
<Calls><Call behaviour="move"><Argument value="0.2"/><Argument value="0"/></Call></Calls></Behaviour>
</Behaviours></bbl>)"));
    auto registry = Registry::createDefault();
    registry->registerCustomBehaviour(QStringLiteral("boom"), QStringLiteral("throws"), {}, [] { return std::make_unique<Boom>(); });
    RunFiles files{dir.filePath(QStringLiteral("boom.world")), {}, dir.filePath(QStringLiteral("boom.xml")), {}};
    auto run = loadRun(files, registry);
    QVERIFY2(run.has_value(), run ? "" : qPrintable(run.error().first().toString()));
    SessionFixture f;
    f.load(*run);
    f.call([](LiveSession& s) {
        s.setSpeed(0);
        s.play();
    });
    QTRY_VERIFY_WITH_TIMEOUT(!f.messages.isEmpty(), kWait);
    QCOMPARE(f.messages[0].level, QtCriticalMsg);
    QCOMPARE(f.messages[0].text, QStringLiteral("the simulation stopped at 0.6 s: boom"));
    QTRY_VERIFY_WITH_TIMEOUT(!f.last().running, kWait);
    QCOMPARE(f.last().steps, qint64(6));
}

QTEST_GUILESS_MAIN(TestLiveSession)
#include "tst_livesession.moc"
