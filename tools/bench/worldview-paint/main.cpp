// World view paint time and GUI responsiveness while a live session runs at full speed, on two
// worlds: the 4-robot construction world (goal: mean paint <= 4 ms per frame) and the
// 1000-robot swarm (examples/swarm; goals: <= 16 ms per frame with rays and trails on, the
// session at >= 25x real time, the GUI thread never blocked > 50 ms).
// Part 1 paints into a 1280 x 800 image for many frames (the whole world, then zoomed in on a
// robot) and prints mean / 95th percentile / max per frame; part 2 runs a LiveSession on its
// thread as fast as possible with the view on screen and prints the simulated speed and the
// GUI thread's worst stall (a 5 ms timer measures the gaps between its ticks).
//   bench_worldview_paint [--frames N] [--seconds S] [--world FILE.exp]... [--image FILE.png]
// Without --world both worlds run; --image saves the last painted frame of each world
// (FILE-<name>.png).
#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/evolve/trialevaluator.h"
#include "core/experiment/livesession.h"
#include "core/sim/simrobot.h"
#include "core/sim/world.h"
#include "widgets/robotinspector.h"
#include "widgets/simcontrols.h"
#include "widgets/worldview.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QEvent>
#include <QEventLoop>
#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QThread>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <numeric>
#include <vector>

using namespace bebal;

namespace {

/// CPU time of the calling thread (not counting time other threads or processes had the core).
qint64 threadCpuNs()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return qint64(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

/// A snapshot of `trial` as the live session makes it, with the trail points passed since `last`.
Snapshot frameOf(Trial& trial, std::vector<std::vector<Vec2>>& pending, quint64 sequence)
{
    Snapshot s;
    s.scene = trial.setup().scene;
    s.loadId = 1;
    s.epoch = 1;
    s.sequence = sequence;
    s.time = trial.world().time();
    s.steps = trial.world().steps();
    s.interval = trial.world().interval();
    s.running = true;
    s.capture(trial.world(), true, 0);
    for (size_t i = 0; i < s.robots.size(); ++i) {
        s.robots[i].controlled = true;
        s.robots[i].behaviour = trial.controller(static_cast<int>(i)).activeBehaviourName();
        s.robots[i].trail = std::move(pending[i]);
        pending[i].clear();
    }
    return s;
}

void stepAndRecord(Trial& trial, std::vector<std::vector<Vec2>>& pending)
{
    trial.step();
    for (int r = 0; r < trial.world().robotCount(); ++r) {
        const Vec2 p = trial.world().robot(r).position();
        auto& v = pending[static_cast<size_t>(r)];
        if (v.empty() || (p - v.back()).length() >= LiveSession::kTrailSpacing)
            v.push_back(p);
    }
}

struct Stats {
    double mean = 0, p95 = 0, max = 0;
};

/// The longest gap between ticks of a 5 ms timer while the event loop runs for `ms` milliseconds.
qint64 worstGap(int ms)
{
    QElapsedTimer clock;
    clock.start();
    qint64 last = -1, worst = 0;
    QTimer probe;
    probe.setTimerType(Qt::PreciseTimer);
    QObject::connect(&probe, &QTimer::timeout, [&] {
        const qint64 now = clock.nsecsElapsed();
        if (last >= 0)
            worst = std::max(worst, now - last);
        last = now;
    });
    probe.start(5);
    QEventLoop loop;
    QTimer::singleShot(ms, &loop, &QEventLoop::quit);
    loop.exec();
    return worst;
}

Stats statsOf(std::vector<double> ms)
{
    Stats s;
    if (ms.empty())
        return s;
    s.mean = std::accumulate(ms.begin(), ms.end(), 0.0) / double(ms.size());
    std::sort(ms.begin(), ms.end());
    s.p95 = ms[static_cast<size_t>(0.95 * double(ms.size() - 1))];
    s.max = ms.back();
    return s;
}

/// Times every event the GUI thread dispatches, to name the slowest one.
class TimingApplication : public QApplication {
public:
    using QApplication::QApplication;
    bool notify(QObject* receiver, QEvent* event) override
    {
        if (!m_on || QThread::currentThread() != thread())
            return QApplication::notify(receiver, event);
        QElapsedTimer t;
        t.start();
        const qint64 cpu0 = threadCpuNs();
        const int type = event->type();
        const bool done = QApplication::notify(receiver, event);
        const qint64 ns = t.nsecsElapsed();
        const qint64 cpu = threadCpuNs() - cpu0;
        if (ns > m_worstNs) {
            m_worstNs = ns;
            m_worstCpuNs = cpu;
            m_worstType = type;
            m_worstReceiver = QString::fromLatin1(receiver->metaObject()->className());
        }
        m_maxCpuNs = std::max(m_maxCpuNs, cpu);
        return done;
    }
    void setTiming(bool on) { m_on = on; }
    void resetTiming()
    {
        m_worstNs = m_worstCpuNs = m_maxCpuNs = 0;
        m_worstType = 0;
        m_worstReceiver.clear();
    }
    [[nodiscard]] QString worst() const
    {
        return QStringLiteral("%1 ms wall, %2 ms on the GUI thread's CPU clock (event type %3 to %4); most CPU in one event: %5 ms")
            .arg(double(m_worstNs) / 1e6, 0, 'f', 1)
            .arg(double(m_worstCpuNs) / 1e6, 0, 'f', 1)
            .arg(m_worstType)
            .arg(m_worstReceiver)
            .arg(double(m_maxCpuNs) / 1e6, 0, 'f', 1);
    }

private:
    bool m_on = false;
    qint64 m_worstNs = 0;
    qint64 m_worstCpuNs = 0;
    qint64 m_maxCpuNs = 0;
    int m_worstType = 0;
    QString m_worstReceiver;
};

/// Parts 1 and 2 for one experiment; false if it cannot be loaded.
bool benchWorld(TimingApplication& app, const QString& exp, int frames, double seconds, const QString& imagePath)
{
    auto loaded = loadExperiment(exp, Registry::createDefault());
    if (!loaded) {
        for (const Diagnostic& d : loaded.error())
            std::fprintf(stderr, "%s\n", qPrintable(d.toString()));
        return false;
    }
    const auto setup = loaded->run.setup;
    const int robots = static_cast<int>(setup->scene->robots.size());
    const bool swarm = robots >= 100;
    // The goals: a few robots paint in 4 ms; a swarm in a frame of 60 Hz, playing at 25x.
    const double paintGoalMs = swarm ? 16 : 4;
    std::printf("\nworld: %s, %d robots, %lld objects, %zu wall edges\n", qPrintable(exp), robots,
                static_cast<long long>(setup->scene->objects.size()), setup->scene->walls.size());

    // --- 1. paint time ------------------------------------------------------------------------
    Trial trial(setup, setup->program->variableValues, 1);
    std::vector<std::vector<Vec2>> pending(static_cast<size_t>(robots));
    WorldView view;
    view.resize(1280, 800);
    view.setRaysVisible(true);
    view.setTrailsVisible(true);
    quint64 sequence = 0;
    // Two simulated minutes first (one for a swarm), so the trails are long (as after watching
    // for a while).
    const int warmSteps = swarm ? 600 : 1200;
    for (int i = 0; i < warmSteps; ++i) {
        stepAndRecord(trial, pending);
        if (i % 4 == 3)
            view.setSnapshot(frameOf(trial, pending, ++sequence));
    }
    view.fitToWorld();
    view.setSelectedRobot(0);
    QImage image(1280, 800, QImage::Format_ARGB32_Premultiplied);
    struct Run {
        Stats wall, cpu, receive;
    };
    auto measure = [&](bool follow) {
        view.setFollowing(follow);
        std::vector<double> paint, receive, cpu;
        QElapsedTimer t;
        for (int f = 0; f < frames; ++f) {
            stepAndRecord(trial, pending);
            stepAndRecord(trial, pending);
            Snapshot s = frameOf(trial, pending, ++sequence);
            t.start();
            view.setSnapshot(s);
            receive.push_back(double(t.nsecsElapsed()) / 1e6);
            t.start();
            const qint64 cpu0 = threadCpuNs();
            QPainter p(&image);
            view.paintFrame(p, image.size());
            p.end();
            paint.push_back(double(t.nsecsElapsed()) / 1e6);
            cpu.push_back(double(threadCpuNs() - cpu0) / 1e6);
        }
        return Run{statsOf(paint), statsOf(cpu), statsOf(receive)};
    };
    // Wall time counts whatever else the machine did meanwhile (other processes, a virtual
    // machine's host); the thread's CPU clock counts only the painting.
    auto line = [](const char* what, const Run& r) {
        std::printf("  %-30s wall mean %5.2f  p95 %5.2f  max %6.2f ms | CPU mean %5.2f  p95 %5.2f  max %6.2f ms\n", what, r.wall.mean,
                    r.wall.p95, r.wall.max, r.cpu.mean, r.cpu.p95, r.cpu.max);
    };
    auto detail = [&view] {
        const WorldPainter& p = view.painter();
        std::printf("  %30s (%d robots on screen, %zu labels; labels %s, rays %s%s)\n", "", p.robotsInView(), p.labelled().size(),
                    p.detail().allLabels ? "all" : p.detail().crowdLabels ? "thinned" : "selected/hovered only",
                    p.detail().allRays ? "all" : "selected/hovered only", p.detail().dots ? ", robots as dots" : "");
    };
    int trailPoints = 0;
    for (int r = 0; r < robots; ++r)
        trailPoints += view.trailLength(r);
    std::printf("paint 1280x800 at %.1f px/m, %d robots, %d trail points, %d frames each\n", view.scale(), robots, trailPoints, frames);
    for (auto [rays, trails] : {std::pair{false, false}, std::pair{true, false}, std::pair{false, true}}) {
        view.setRaysVisible(rays);
        view.setTrailsVisible(trails);
        line(rays ? "rays only" : trails ? "trails only" : "no rays, no trails", measure(false));
    }
    view.setRaysVisible(true);
    view.setTrailsVisible(true);
    const Run still = measure(false);
    line("rays + trails, whole world", still);
    detail();
    const Run follow = measure(true);
    line("rays + trails, following", follow);
    Run zoomed;
    if (swarm) {
        // Closer: a 0.1 m robot 8 pixels across, its neighbours' labels thinned out.
        const double fitted = view.scale();
        for (int k = 0; k < 30 && view.scale() < 8 / (2 * setup->scene->robots[0].radius); ++k)
            view.zoomIn();
        zoomed = measure(true);
        line("rays + trails, zoomed in", zoomed);
        detail();
        view.fitToWorld();
        (void)fitted;
    }
    const Run& worst = swarm && zoomed.cpu.mean > still.cpu.mean ? zoomed : still;
    std::printf("  goal: mean <= %.0f ms per frame with rays and trails: %s (CPU %.2f ms, wall %.2f ms)\n", paintGoalMs,
                worst.cpu.mean <= paintGoalMs ? "met" : "MISSED", worst.cpu.mean, worst.wall.mean);
    std::printf("  receiving a snapshot (trail append): mean %.3f ms  max %.3f ms\n", still.receive.mean, still.receive.max);
    view.setFollowing(false);
    if (!imagePath.isEmpty()) {
        QPainter p(&image);
        view.paintFrame(p, image.size());
        p.end();
        const QString file = QStringLiteral("%1-%2.png").arg(imagePath.endsWith(QStringLiteral(".png")) ? imagePath.chopped(4) : imagePath,
                                                           QFileInfo(exp).completeBaseName());
        image.save(file);
        std::printf("  last frame written to %s\n", qPrintable(file));
    }

    // --- 2. GUI stall while a session runs at full speed --------------------------------------
    QThread thread;
    auto* session = new LiveSession;
    session->moveToThread(&thread);
    QObject::connect(&thread, &QThread::finished, session, &QObject::deleteLater);
    thread.start();
    WorldView live;
    RobotInspector inspector;
    SimControls controls;
    live.resize(1280, 800);
    live.show();
    inspector.show();
    int received = 0, restarts = 0;
    double lastTime = 0, simulated = 0;
    // The studio's connections (MainWindow::connectSession).
    QObject::connect(session, &LiveSession::snapshotReady, &live, &WorldView::setSnapshot);
    QObject::connect(session, &LiveSession::snapshotReady, &inspector, &RobotInspector::setSnapshot);
    QObject::connect(session, &LiveSession::snapshotReady, &controls, &SimControls::setSnapshot);
    QObject::connect(&live, &WorldView::framePainted, session, &LiveSession::framePainted);
    QObject::connect(session, &LiveSession::snapshotReady, &live, [&](const Snapshot& s) {
        ++received;
        if (s.time < lastTime) {
            simulated += lastTime;
            ++restarts;
        }
        lastTime = s.time;
    });
    // A 4-robot trial of 900 simulated seconds is over in a fraction of a second at full speed:
    // start it again each time, so the session keeps stepping for the whole measurement.
    QObject::connect(session, &LiveSession::trialOver, session, &LiveSession::play);
    LiveRun run{setup, setup->program->variableValues, 1, 0};
    inspector.setRobot(0);
    live.setSelectedRobot(0);
    // What this machine contributes by itself: the same probe, the views shown, nothing running.
    const qint64 idleStall = worstGap(1500);
    QMetaObject::invokeMethod(session, [session, run] {
        session->load(run);
        session->setRaysEnabled(true);
        session->selectRobot(0);
        session->setSpeed(0);
        session->play();
    }, Qt::QueuedConnection);

    QElapsedTimer clock;
    clock.start();
    qint64 last = 0, worstGapNs = 0, ticks = 0, gaps20 = 0;
    int painted = 0;
    QObject::connect(&live, &WorldView::framePainted, &live, [&] { ++painted; });
    QTimer probe;
    probe.setTimerType(Qt::PreciseTimer);
    constexpr qint64 kWarmUpNs = 500'000'000; // the first paints load fonts and build caches
    double warmTime = -1;
    QObject::connect(&probe, &QTimer::timeout, [&] {
        const qint64 now = clock.nsecsElapsed();
        if (ticks++ > 0 && last >= kWarmUpNs) {
            worstGapNs = std::max(worstGapNs, now - last);
            gaps20 += now - last > 20'000'000 ? 1 : 0;
        }
        if (warmTime < 0 && now >= kWarmUpNs)
            warmTime = simulated + lastTime;
        last = now;
    });
    probe.start(5);
    app.resetTiming();
    QTimer::singleShot(static_cast<int>(kWarmUpNs / 1'000'000), &app, [&app] { app.setTiming(true); });
    QEventLoop loop;
    QTimer::singleShot(static_cast<int>(seconds * 1000 + kWarmUpNs / 1'000'000), &loop, &QEventLoop::quit);
    loop.exec();
    app.setTiming(false);
    probe.stop();
    QMetaObject::invokeMethod(session, &LiveSession::pause, Qt::QueuedConnection);
    thread.quit();
    thread.wait();
    simulated += lastTime;
    const double wall = seconds + double(kWarmUpNs) / 1e9;
    // The speed after the warm-up (the first trial's load is in the warm-up).
    const double speed = (simulated - std::max(0.0, warmTime)) / seconds;
    std::printf("live session at full speed for %.1f s: %d snapshots (%.0f per second), %d frames painted; simulated %.0f s in %d trial(s)\n",
                wall, received, received / wall, painted, simulated, restarts + 1);
    std::printf("  simulated speed after the warm-up: %.1fx real time%s\n", speed,
                swarm ? (speed >= 25 ? " (goal >= 25x: met)" : " (goal >= 25x: MISSED)") : "");
    std::printf("  GUI thread worst stall: %.1f ms (5 ms probe, goal < 50 ms: %s); %lld gaps over 20 ms\n", double(worstGapNs) / 1e6,
                worstGapNs < 50'000'000 ? "met" : "MISSED", static_cast<long long>(gaps20));
    std::printf("  slowest GUI event: %s\n", qPrintable(app.worst()));
    std::printf("  for comparison, the same probe with nothing running: %.1f ms\n", double(idleStall) / 1e6);
    return true;
}

} // namespace

int main(int argc, char* argv[])
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    TimingApplication app(argc, argv);
    int frames = 300;
    double seconds = 4;
    QStringList worlds;
    QString imagePath; // where to save the last painted frame, if anywhere
    const QStringList args = app.arguments();
    for (qsizetype i = 1; i + 1 < args.size(); i += 2) {
        if (args[i] == QStringLiteral("--frames"))
            frames = std::max(1, args[i + 1].toInt());
        else if (args[i] == QStringLiteral("--seconds"))
            seconds = std::max(0.5, args[i + 1].toDouble());
        else if (args[i] == QStringLiteral("--world"))
            worlds << args[i + 1];
        else if (args[i] == QStringLiteral("--image"))
            imagePath = args[i + 1];
    }
    if (worlds.isEmpty())
        worlds = {QStringLiteral(BEBAL_SOURCE_DIR "/examples/construction/construction-4.exp"),
                  QStringLiteral(BEBAL_SOURCE_DIR "/examples/swarm/swarm.exp")};
    for (const QString& exp : worlds)
        if (!benchWorld(app, exp, frames, seconds, imagePath))
            return 2;
    return 0;
}
