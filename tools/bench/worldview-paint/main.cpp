// Paints the world view of the 4-robot construction world (rays and trails on) into a
// 1280 x 800 image for many frames and prints the mean / 95th percentile / max paint time per
// frame (goal: mean <= 4 ms); then runs a LiveSession on its thread as fast as possible with the
// view on screen and prints the GUI thread's worst stall (a 5 ms timer measures the gaps).
//   bench_worldview_paint [--frames N] [--seconds S] [--world FILE.exp] [--image FILE.png]
#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/evolve/trialevaluator.h"
#include "core/experiment/livesession.h"
#include "core/sim/simrobot.h"
#include "core/sim/world.h"
#include "widgets/robotinspector.h"
#include "widgets/worldview.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QEvent>
#include <QEventLoop>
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

} // namespace

int main(int argc, char* argv[])
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    TimingApplication app(argc, argv);
    int frames = 600;
    double seconds = 3;
    QString exp = QStringLiteral(BEBAL_SOURCE_DIR "/examples/construction/construction-4.exp");
    QString imagePath; // where to save the last painted frame, if anywhere
    const QStringList args = app.arguments();
    for (qsizetype i = 1; i + 1 < args.size(); i += 2) {
        if (args[i] == QStringLiteral("--frames"))
            frames = std::max(1, args[i + 1].toInt());
        else if (args[i] == QStringLiteral("--seconds"))
            seconds = std::max(0.5, args[i + 1].toDouble());
        else if (args[i] == QStringLiteral("--world"))
            exp = args[i + 1];
        else if (args[i] == QStringLiteral("--image"))
            imagePath = args[i + 1];
    }
    auto loaded = loadExperiment(exp, Registry::createDefault());
    if (!loaded) {
        for (const Diagnostic& d : loaded.error())
            std::fprintf(stderr, "%s\n", qPrintable(d.toString()));
        return 2;
    }
    const auto setup = loaded->run.setup;
    const int robots = static_cast<int>(setup->scene->robots.size());
    std::printf("world: %s, %d robots, %lld objects\n", qPrintable(exp), robots, static_cast<long long>(setup->scene->objects.size()));

    // --- 1. paint time ------------------------------------------------------------------------
    Trial trial(setup, setup->program->variableValues, 1);
    std::vector<std::vector<Vec2>> pending(static_cast<size_t>(robots));
    WorldView view;
    view.resize(1280, 800);
    view.setRaysVisible(true);
    view.setTrailsVisible(true);
    quint64 sequence = 0;
    // Two simulated minutes first, so the trails are long (as after watching for a while).
    for (int i = 0; i < 1200; ++i) {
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
        std::printf("  %-26s wall mean %5.2f  p95 %5.2f  max %6.2f ms | CPU mean %5.2f  p95 %5.2f  max %6.2f ms\n", what, r.wall.mean,
                    r.wall.p95, r.wall.max, r.cpu.mean, r.cpu.p95, r.cpu.max);
    };
    int trailPoints = 0;
    for (int r = 0; r < robots; ++r)
        trailPoints += view.trailLength(r);
    std::printf("paint 1280x800, %d robots, %d trail points, %d frames each\n", robots, trailPoints, frames);
    for (auto [rays, trails] : {std::pair{false, false}, std::pair{true, false}, std::pair{false, true}}) {
        view.setRaysVisible(rays);
        view.setTrailsVisible(trails);
        line(rays ? "rays only" : trails ? "trails only" : "no rays, no trails", measure(false));
    }
    view.setRaysVisible(true);
    view.setTrailsVisible(true);
    const Run still = measure(false);
    const Run follow = measure(true);
    line("rays + trails", still);
    line("rays + trails, following", follow);
    std::printf("  goal: mean <= 4 ms per frame: %s (CPU %.2f ms, wall %.2f ms)\n", still.cpu.mean <= 4 ? "met" : "MISSED", still.cpu.mean,
                still.wall.mean);
    std::printf("  receiving a snapshot (trail append): mean %.3f ms  max %.3f ms\n", still.receive.mean, still.receive.max);
    view.setFollowing(false);
    if (!imagePath.isEmpty())
        image.save(imagePath);

    // --- 2. GUI stall while a session runs at full speed --------------------------------------
    QThread thread;
    auto* session = new LiveSession;
    session->moveToThread(&thread);
    QObject::connect(&thread, &QThread::finished, session, &QObject::deleteLater);
    thread.start();
    WorldView live;
    RobotInspector inspector;
    live.resize(1000, 700);
    live.show();
    inspector.show();
    int received = 0, restarts = 0;
    double lastTime = 0, simulated = 0;
    QObject::connect(session, &LiveSession::snapshotReady, &live, &WorldView::setSnapshot);
    QObject::connect(session, &LiveSession::snapshotReady, &inspector, &RobotInspector::setSnapshot);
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
    qint64 last = 0, worst = 0, ticks = 0, gaps20 = 0;
    QTimer probe;
    probe.setTimerType(Qt::PreciseTimer);
    constexpr qint64 kWarmUpNs = 500'000'000; // the first paints load fonts and build caches
    QObject::connect(&probe, &QTimer::timeout, [&] {
        const qint64 now = clock.nsecsElapsed();
        if (ticks++ > 0 && last >= kWarmUpNs) {
            worst = std::max(worst, now - last);
            gaps20 += now - last > 20'000'000 ? 1 : 0;
        }
        last = now;
    });
    probe.start(5);
    QTimer::singleShot(static_cast<int>(kWarmUpNs / 1'000'000), &app, [&app] { app.setTiming(true); });
    QTimer::singleShot(static_cast<int>(seconds * 1000 + kWarmUpNs / 1'000'000), &app, &QCoreApplication::quit);
    app.exec();
    probe.stop();
    QMetaObject::invokeMethod(session, &LiveSession::pause, Qt::QueuedConnection);
    thread.quit();
    thread.wait();
    simulated += lastTime;
    const double wall = seconds + double(kWarmUpNs) / 1e9;
    std::printf("live session at full speed for %.1f s: %d snapshots (%.0f per second), simulated %.0f s in %d trial(s) (%.0fx real time)\n",
                wall, received, received / wall, simulated, restarts + 1, simulated / wall);
    std::printf("  GUI thread worst stall: %.1f ms (5 ms probe, goal < 50 ms: %s); %lld gaps over 20 ms\n", double(worst) / 1e6,
                worst < 50'000'000 ? "met" : "MISSED", static_cast<long long>(gaps20));
    std::printf("  slowest GUI event: %s\n", qPrintable(app.worst()));
    std::printf("  for comparison, the same probe with nothing running: %.1f ms\n", double(idleStall) / 1e6);
    return 0;
}
