// World view, robot inspector, log console and simulation toolbar (widgets/view-sources.cmake).
#include "core/evolve/trialevaluator.h"
#include "tests/experiment/sessionfixture.h"
#include "widgets/logconsole.h"
#include "widgets/robotinspector.h"
#include "widgets/simcontrols.h"
#include "widgets/worldview.h"

#include <QAction>
#include <QElapsedTimer>
#include <QImage>
#include <QPainter>
#include <QSet>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>
#include <cmath>
#include <limits>

using namespace bebal;
using namespace bebal::testing;

namespace {

constexpr int kWait = 20000;

LoadedRun avoid() { return loadExample("avoid/avoid.cfg", "avoid/avoid.xml", "avoid/avoid.var"); }

/// The first snapshot of a run, as the session sends it.
Snapshot firstSnapshot(const LoadedRun& run, bool rays = false)
{
    SessionFixture f;
    f.load(run);
    f.call([rays](LiveSession& s) {
        s.setRaysEnabled(rays);
        s.selectRobot(0);
    });
    QElapsedTimer t;
    t.start();
    while ((f.snapshots.empty() || !f.last().selected || f.last().raysIncluded != rays) && t.elapsed() < kWait)
        QTest::qWait(5);
    return f.last();
}

/// Distinct colours in an image (sampled on a grid).
int distinctColours(const QImage& image)
{
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 2)
        for (int x = 0; x < image.width(); x += 2)
            colours.insert(image.pixel(x, y));
    return static_cast<int>(colours.size());
}

} // namespace

class TestWorldView : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void guiStaysResponsiveWhileTheSessionRunsAtFullSpeed();
    void initialViewComesFromTheWorldFile();
    void screenAndWorldCoordinatesRoundTrip();
    void wheelZoomKeepsThePointUnderTheCursor();
    void clickSelectsRobotsAndEmptySpaceDeselects();
    void draggingARobotWhilePausedRequestsAMove();
    void draggingIsOffWhileRunning();
    void keyTTogglesTrails();
    void trailsAccumulateAndRestartWithTheEpoch();
    void paintsTheWorld();
    void inspectorShowsTheSelectedRobot();
    void logConsoleLevelsAndFilter();
    void simControlsClockSpeedAndPlayState();
};

void TestWorldView::guiStaysResponsiveWhileTheSessionRunsAtFullSpeed()
{
    // The thesis's headline world: four robots with laser, sonar, camera and gripper.
    auto exp = loadExperiment(QStringLiteral(BEBAL_SOURCE_DIR "/examples/construction/construction-4.exp"), Registry::createDefault());
    LoadedRun run = exp ? exp->run : avoid();
    run.setup->maxSimTime = 0; // keep stepping for the whole measurement
    WorldView view;
    RobotInspector inspector;
    SimControls controls;
    view.resize(1000, 700);
    view.show();
    inspector.show();
    controls.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    SessionFixture f;
    connect(f.session, &LiveSession::snapshotReady, &view, &WorldView::setSnapshot);
    connect(f.session, &LiveSession::snapshotReady, &inspector, &RobotInspector::setSnapshot);
    connect(f.session, &LiveSession::snapshotReady, &controls, &SimControls::setSnapshot);
    view.setSelectedRobot(0);
    inspector.setRobot(0);
    f.load(run);
    f.call([](LiveSession& s) {
        s.setRaysEnabled(true);
        s.selectRobot(0);
        s.setSpeed(0);
    });
    QTest::qWait(500); // the first paints load fonts and build caches

    // An event-loop probe: a 5 ms timer; any longer gap is time the GUI thread could not react.
    auto worstGap = [this](int ms) {
        QElapsedTimer clock;
        clock.start();
        qint64 last = -1, worst = 0;
        QTimer probe;
        probe.setTimerType(Qt::PreciseTimer);
        connect(&probe, &QTimer::timeout, this, [&] {
            const qint64 now = clock.nsecsElapsed();
            if (last >= 0)
                worst = std::max(worst, now - last);
            last = now;
        });
        probe.start(5);
        QTest::qWait(ms);
        return worst;
    };
    auto ms = [](qint64 ns) { return QStringLiteral("%1 ms").arg(double(ns) / 1e6, 0, 'f', 1); };
    // This machine's two virtual cores are shared with other builds and tests, and even an idle
    // GUI thread here sees hiccups of tens of milliseconds. So the same probe first runs with
    // the session loaded but paused (what the machine contributes), then with it at full speed,
    // each over several short windows; the best window of each is compared.
    constexpr qint64 kGoalNs = 50'000'000;
    constexpr qint64 kMarginNs = 15'000'000;
    qint64 idle = std::numeric_limits<qint64>::max();
    QStringList idleWindows;
    for (int i = 0; i < 2; ++i) {
        const qint64 w = worstGap(1500);
        idle = std::min(idle, w);
        idleWindows << ms(w);
    }
    f.call([](LiveSession& s) { s.play(); });
    qint64 best = std::numeric_limits<qint64>::max();
    QStringList busyWindows;
    for (int attempt = 0; attempt < 6 && best >= kGoalNs; ++attempt) {
        const qint64 w = worstGap(1500);
        best = std::min(best, w);
        busyWindows << ms(w);
    }
    f.call([](LiveSession& s) { s.pause(); });
    QTRY_VERIFY_WITH_TIMEOUT(!f.last().running, kWait);

    qInfo("GUI thread worst stall, 1.5 s windows: session at full speed %s; session paused %s; %zu snapshots, %.0f s simulated, %d robots",
          qPrintable(busyWindows.join(QStringLiteral(", "))), qPrintable(idleWindows.join(QStringLiteral(", "))), f.snapshots.size(),
          f.last().time, static_cast<int>(f.last().robots.size()));
    QVERIFY2(best < kGoalNs || best <= idle + kMarginNs,
             qPrintable(QStringLiteral("worst stall %1 with the session running, %2 without")
                            .arg(busyWindows.join(QStringLiteral(", ")), idleWindows.join(QStringLiteral(", ")))));
    QVERIFY(view.paintedSequence() > 10);
    QVERIFY(view.trailLength(0) > 10);
    QVERIFY(f.last().time > 30);
    QVERIFY(!controls.clockText().isEmpty());
}

void TestWorldView::initialViewComesFromTheWorldFile()
{
    // avoid.world: window ( size [ 700 700 ] center [ 0 0 ] scale 40 )
    WorldView view;
    view.resize(700, 700);
    view.setSnapshot(firstSnapshot(avoid()));
    QCOMPARE(view.scale(), 40.0);
    QCOMPARE(view.centre(), QPointF(0, 0));
    // Twice as much room shows the same part of the world, twice as large.
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.resize(1400, 1600);
    QTRY_COMPARE(view.size(), QSize(1400, 1600));
    QCOMPARE(view.scale(), 80.0);
}

void TestWorldView::screenAndWorldCoordinatesRoundTrip()
{
    WorldView view;
    view.resize(700, 700);
    view.setSnapshot(firstSnapshot(avoid()));
    QCOMPARE(view.toScreen(Vec2{0, 0}), QPointF(350, 350));
    QCOMPARE(view.toScreen(Vec2{1, 1}), QPointF(390, 310)); // y up in the world, down on screen
    const Vec2 w = view.toWorld(QPointF(123, 456));
    QCOMPARE(view.toScreen(w), QPointF(123, 456));
}

void TestWorldView::wheelZoomKeepsThePointUnderTheCursor()
{
    WorldView view;
    view.resize(700, 700);
    view.setSnapshot(firstSnapshot(avoid()));
    const QPointF cursor(200, 500);
    const Vec2 before = view.toWorld(cursor);
    QWheelEvent wheel(cursor, view.mapToGlobal(cursor), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(&view, &wheel);
    QCOMPARE(view.scale(), 48.0);
    const Vec2 after = view.toWorld(cursor);
    QVERIFY(std::abs(after.x - before.x) < 1e-9);
    QVERIFY(std::abs(after.y - before.y) < 1e-9);
}

void TestWorldView::clickSelectsRobotsAndEmptySpaceDeselects()
{
    WorldView view;
    view.resize(700, 700);
    const Snapshot s = firstSnapshot(avoid());
    view.setSnapshot(s);
    QSignalSpy selected(&view, &WorldView::robotSelected);
    const QPoint robot = view.toScreen(s.robots[0].position).toPoint();
    QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, robot);
    QCOMPARE(selected.size(), 1);
    QCOMPARE(selected[0][0].toInt(), 0);
    QCOMPARE(view.selectedRobot(), 0);
    QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, QPoint(20, 20));
    QCOMPARE(selected.size(), 2);
    QCOMPARE(selected[1][0].toInt(), -1);
    QCOMPARE(view.selectedRobot(), -1);
}

void TestWorldView::draggingARobotWhilePausedRequestsAMove()
{
    WorldView view;
    view.resize(700, 700);
    const Snapshot s = firstSnapshot(avoid());
    view.setSnapshot(s);
    QSignalSpy moves(&view, &WorldView::moveRequested);
    const QPoint from = view.toScreen(s.robots[0].position).toPoint();
    const QPoint to = from + QPoint(40, 80); // 1 m right, 2 m down at 40 px/m
    QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, from);
    QTest::mouseMove(&view, from + QPoint(20, 40));
    QTest::mouseMove(&view, to);
    QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, to);
    QVERIFY(moves.size() >= 1);
    const QList<QVariant> lastMove = moves.back();
    QCOMPARE(lastMove[0].value<BodyKind>(), BodyKind::Robot);
    QCOMPARE(lastMove[1].toInt(), 0);
    // The grab point keeps its offset: the robot moves by exactly the mouse's displacement.
    const Vec2 grabbed = view.toWorld(QPointF(from));
    const Vec2 dropped = view.toWorld(QPointF(to));
    QVERIFY(std::abs(lastMove[2].toDouble() - (s.robots[0].position.x + dropped.x - grabbed.x)) < 1e-9);
    QVERIFY(std::abs(lastMove[3].toDouble() - (s.robots[0].position.y + dropped.y - grabbed.y)) < 1e-9);
    QCOMPARE(lastMove[4].toDouble(), s.robots[0].heading);
}

void TestWorldView::draggingIsOffWhileRunning()
{
    WorldView view;
    view.resize(700, 700);
    Snapshot s = firstSnapshot(avoid());
    s.running = true;
    view.setSnapshot(s);
    QSignalSpy moves(&view, &WorldView::moveRequested);
    const QPoint from = view.toScreen(s.robots[0].position).toPoint();
    QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, from);
    QTest::mouseMove(&view, from + QPoint(40, 40));
    QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, from + QPoint(40, 40));
    QCOMPARE(moves.size(), 0);
}

void TestWorldView::keyTTogglesTrails()
{
    WorldView view;
    view.resize(400, 300);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.activateWindow();
    view.setFocus();
    QTRY_VERIFY(view.hasFocus());
    QSignalSpy trails(&view, &WorldView::trailsVisibleChanged);
    QSignalSpy rays(&view, &WorldView::raysVisibleChanged);
    QVERIFY(view.trailsVisible());
    QTest::keyClick(&view, Qt::Key_T);
    QCOMPARE(trails.size(), 1);
    QVERIFY(!view.trailsVisible());
    QVERIFY(!view.trailsAction()->isChecked());
    QTest::keyClick(&view, Qt::Key_T);
    QVERIFY(view.trailsVisible());
    const bool raysBefore = view.raysVisible();
    QTest::keyClick(&view, Qt::Key_R);
    QCOMPARE(rays.size(), 1);
    QCOMPARE(view.raysVisible(), !raysBefore);
    QTest::keyClick(&view, Qt::Key_F);
    QVERIFY(view.following());
}

void TestWorldView::trailsAccumulateAndRestartWithTheEpoch()
{
    WorldView view;
    Snapshot s = firstSnapshot(avoid());
    s.robots[0].trail = {Vec2{0, 0}, Vec2{0.1, 0}, Vec2{0.2, 0}};
    view.setSnapshot(s);
    QCOMPARE(view.trailLength(0), 3);
    s.robots[0].trail = {Vec2{0.3, 0}};
    s.robots[0].trailBreak = true; // moved by hand: a break, not a point
    view.setSnapshot(s);
    QCOMPARE(view.trailLength(0), 4);
    // The ring buffer drops the oldest points.
    s.robots[0].trailBreak = false;
    s.robots[0].trail.assign(WorldView::kTrailCapacity + 10, Vec2{1, 1});
    view.setSnapshot(s);
    QCOMPARE(view.trailLength(0), WorldView::kTrailCapacity);
    s.epoch += 1; // reset: trails start again
    s.robots[0].trail = {Vec2{2, 2}};
    view.setSnapshot(s);
    QCOMPARE(view.trailLength(0), 1);
}

void TestWorldView::paintsTheWorld()
{
    WorldView view;
    view.resize(640, 480);
    QImage empty(640, 480, QImage::Format_ARGB32_Premultiplied);
    {
        QPainter p(&empty);
        view.paintFrame(p, empty.size());
    }
    Snapshot s = firstSnapshot(avoid(), true);
    s.robots[0].behaviour = QStringLiteral("wander");
    view.setSnapshot(s);
    view.setSelectedRobot(0);
    QImage image(640, 480, QImage::Format_ARGB32_Premultiplied);
    {
        QPainter p(&image);
        view.paintFrame(p, image.size());
    }
    QVERIFY(image != empty);
    QVERIFY2(distinctColours(image) > 30, qPrintable(QString::number(distinctColours(image))));
    // The robot's colour (red) is at the robot.
    const QPoint at = view.toScreen(s.robots[0].position).toPoint() + QPoint(-2, 2);
    const QColor c = image.pixelColor(at);
    QVERIFY2(c.red() > 150 && c.green() < 90, qPrintable(c.name()));
}

void TestWorldView::inspectorShowsTheSelectedRobot()
{
    RobotInspector inspector;
    Snapshot s = firstSnapshot(avoid());
    s.robots[0].behaviour = QStringLiteral("wander");
    inspector.setSnapshot(s);
    QCOMPARE(inspector.robot(), -1);
    QVERIFY(inspector.sonarText(0).isEmpty());
    inspector.setRobot(0);
    inspector.setSnapshot(s);
    QCOMPARE(inspector.behaviourText(), QStringLiteral("wander"));
    QCOMPARE(inspector.sonarText(0), QStringLiteral("%1 m").arg(s.selected->sonar[0], 0, 'f', 2));
    QCOMPARE(inspector.sonarText(15), QStringLiteral("%1 m").arg(s.selected->sonar[15], 0, 'f', 2));
    QCOMPARE(inspector.laserText(0), QStringLiteral("no laser"));
}

void TestWorldView::logConsoleLevelsAndFilter()
{
    LogConsole log;
    log.append(QtDebugMsg, QStringLiteral("a detail"));
    log.append(QtInfoMsg, QStringLiteral("opened avoid"));
    log.appendDiagnostics({makeWarning(QStringLiteral("avoid.world"), 3, 1, QStringLiteral("unknown property 'foo': ignored")),
                           makeError(QStringLiteral("avoid.xml"), 12, 7, QStringLiteral("unknown symbol 'X'"))});
    QCOMPARE(log.entryCount(), 4);
    QCOMPARE(log.count(QtWarningMsg), 1);
    QCOMPARE(log.count(QtCriticalMsg), 1);
    // Info and above by default: the debug line is hidden.
    QVERIFY(!log.visibleText().contains(QStringLiteral("a detail")));
    QVERIFY(log.visibleText().contains(QStringLiteral("info     opened avoid")));
    QVERIFY(log.visibleText().contains(QStringLiteral("warning  avoid.world:3:1: warning: unknown property 'foo': ignored")));
    QVERIFY(log.visibleText().contains(QStringLiteral("error    avoid.xml:12:7: unknown symbol 'X'")));
    log.setMinimumLevel(QtCriticalMsg);
    QCOMPARE(log.visibleText().count(u'\n'), 0); // one line left
    QVERIFY(log.visibleText().contains(QStringLiteral("unknown symbol 'X'")));
    log.setMinimumLevel(QtDebugMsg);
    QVERIFY(log.visibleText().contains(QStringLiteral("a detail")));
    log.clear();
    QCOMPARE(log.entryCount(), 0);
    QVERIFY(log.visibleText().isEmpty());
}

void TestWorldView::simControlsClockSpeedAndPlayState()
{
    SimControls controls;
    controls.setSessionLoaded(true);
    QSignalSpy play(&controls, &SimControls::playRequested);
    QSignalSpy pause(&controls, &SimControls::pauseRequested);
    QSignalSpy speed(&controls, &SimControls::speedChanged);
    Snapshot s;
    s.scene = std::make_shared<Scene>();
    s.time = 12.34;
    controls.setSnapshot(s);
    QCOMPARE(controls.clockText(), QStringLiteral(" t = 12.3 s "));
    QCOMPARE(controls.rateText(), QStringLiteral("paused"));
    controls.playAction()->trigger();
    QCOMPARE(play.size(), 1);
    s.running = true;
    s.realTimeFactor = 5.04;
    s.time = 125.24;
    controls.setSnapshot(s);
    QCOMPARE(controls.clockText(), QStringLiteral(" t = 2:05.2 "));
    QCOMPARE(controls.rateText(), QStringLiteral("5.0× real time"));
    controls.playAction()->trigger();
    QCOMPARE(pause.size(), 1);
    s.time = 119.96;
    controls.setSnapshot(s);
    QCOMPARE(controls.clockText(), QStringLiteral(" t = 2:00.0 "));
    controls.setSpeed(3); // the nearest offered speed
    QCOMPARE(controls.speed(), 2.0);
    QCOMPARE(speed.back()[0].toDouble(), 2.0);
    controls.setSpeed(0);
    QCOMPARE(controls.speed(), 0.0);
    controls.fasterAction()->trigger(); // already the fastest
    QCOMPARE(controls.speed(), 0.0);
    controls.slowerAction()->trigger();
    QCOMPARE(controls.speed(), 50.0);
}

QTEST_MAIN(TestWorldView)
#include "tst_worldview.moc"
