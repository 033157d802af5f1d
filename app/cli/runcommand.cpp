#include "app/cli/commands.h"
#include "app/cli/console.h"
#include "app/cli/options.h"
#include "app/cli/pluginoption.h"
#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/experiment/movementlog.h"
#include "core/experiment/runlength.h"
#include "core/experiment/setup.h"
#include "core/experiment/trial.h"
#include "core/experiment/trialmovementlog.h"
#include "core/sim/simrobot.h"
#include "core/sim/world.h"

#include "core/experiment/videofile.h"
#ifdef BEBAL_WITH_VIDEO
#include "widgets/trialvideo.h"
#endif

#include <QElapsedTimer>
#include <QFileInfo>
#include <QSize>
#include <memory>
#include <optional>

namespace bebal::cli {

namespace {

const char* kSynopsis = R"(usage: bebal run [-c player.cfg | -w file.world] -b behaviours.xml [-v vars.var]
                 [-d [LEVEL]] [--time S] [--seed N] [--trail out.csv] [--log-dir DIR]
                 [--all-sensors] [--video out.mp4 [--video-size WxH] [--video-fps N]
                 [--video-speed X]]

Runs the controller in the embedded simulator, headless and as fast as possible.)";
const char* kFooter = "exit codes: 0 ok, 1 runtime failure, 2 bad input or usage";

/// A number from `text` in (0, max], else nothing.
std::optional<double> positive(const QString& text, double max)
{
    bool ok = false;
    const double x = text.toDouble(&ok);
    return ok && x > 0 && x <= max ? std::optional(x) : std::nullopt;
}

#ifndef BEBAL_WITH_VIDEO
/// What --video's options say (the studio's TrialVideoSettings, which this build lacks).
struct TrialVideoSettings {
    QString path;
    QSize size{1280, 720};
    double fps = 25;
    double speed = 1;
};
#endif

/// `bebal run --video`: films the same trial again (it is deterministic) with the studio's
/// painter; says which codec was used or why none works.
int filmRun(std::shared_ptr<const TrialSetup> setup, const std::vector<double>& variables, quint64 seed, TrialVideoSettings video,
            double seconds)
{
#ifdef BEBAL_WITH_VIDEO
    video.seconds = seconds;
    video.title = QFileInfo(setup->scene->fileName).fileName();
    const int frames = TrialVideo::frameCount(seconds, video.fps, video.speed);
    int lastPercent = -1;
    auto result = TrialVideo::render(std::move(setup), variables, seed, video, [&](int frame, int total) {
        const int percent = frame * 100 / std::max(1, total);
        if (percent / 10 != lastPercent / 10)
            err(QStringLiteral("video: %1 % (%2 of %3 frames)").arg(percent).arg(frame).arg(total));
        lastPercent = percent;
        return true;
    });
    if (!result) {
        err(QStringLiteral("bebal run: --video: %1").arg(result.error()));
        return kExitRuntime;
    }
    out(QStringLiteral("video: %1, %2 frames (%3 expected) of %4x%5 at %6 frames/s, %7 simulated s per video s, codec %8")
            .arg(video.path).arg(result->frames).arg(frames).arg(video.size.width()).arg(video.size.height()).arg(video.fps).arg(video.speed)
            .arg(result->codec));
    return kExitOk;
#else
    Q_UNUSED(setup);
    Q_UNUSED(variables);
    Q_UNUSED(seed);
    Q_UNUSED(seconds);
    err(QStringLiteral("bebal run: --video needs the studio's painter, and this bebal was built without the studio "
                       "(BEBAL_BUILD_STUDIO=OFF, the headless preset): build the default preset (cmake --preset release)"));
    Q_UNUSED(video);
    return kExitBadInput;
#endif
}

/// `bebal run`'s length when neither --time, a robot's timeout nor the world's quit_time sets one.
constexpr double kDefaultRunSeconds = 60.0;

} // namespace

int runCommand(const QStringList& args)
{
    RunFiles files;
    QString trailPath, logDir = QStringLiteral(".");
    std::optional<double> time;
    quint64 seed = 1;
    bool debug = false;
    bool allSensors = false;
    TrialVideoSettings video;
    video.speed = 4;
    QString ignored;
    QStringList plugins;
    Options options(u"run"_qs, QString::fromUtf8(kSynopsis), QString::fromUtf8(kFooter));
    options.text(u"-c"_qs, u"FILE"_qs, u"Player config: its worldfile is simulated, Robot@port maps to its models"_qs, &files.playerConfig)
        .text(u"-w"_qs, u"FILE"_qs, u"a Stage world file (instead of -c)"_qs, &files.world)
        .text(u"-b"_qs, u"FILE"_qs, u"behaviours (.xml)"_qs, &files.behaviours)
        .text(u"-v"_qs, u"FILE"_qs, u"variables (.var)"_qs, &files.variables)
        .optionalValue(u"-d"_qs, u"LEVEL"_qs, u"debug: print every change of active behaviour"_qs, [&](const QString&) -> std::optional<QString> {
            debug = true;
            return std::nullopt;
        })
        .value(u"--time"_qs, u"S"_qs,
               u"simulated seconds to run (default: the longest robot timeout, but\nat most the world's quit_time; else quit_time; else 60)"_qs,
               [&](const QString& v) -> std::optional<QString> {
                   time = positive(v, 1e7);
                   if (!time)
                       return QStringLiteral("--time must be a positive number of seconds, not '%1'").arg(v);
                   return std::nullopt;
               })
        .value(u"--seed"_qs, u"N"_qs, u"seed for sensor noise and random_wait (default 1)"_qs, [&](const QString& v) -> std::optional<QString> {
            bool ok = false;
            seed = v.toULongLong(&ok);
            if (!ok)
                return QStringLiteral("--seed must be a whole number ≥ 0, not '%1'").arg(v);
            return std::nullopt;
        })
        .text(u"--trail"_qs, u"FILE"_qs, u"write every robot's pose each step: time,robot,x,y,heading,behaviour"_qs, &trailPath)
        .text(u"--log-dir"_qs, u"DIR"_qs, u"where log_movement=\"true\" robots write <robot>_movement.csv (default .;\nmade if missing)"_qs, &logDir)
        .flag(u"--all-sensors"_qs,
              u"compute every sensor of every robot every step to its full range, noise\nas configured (as Stage and Enki do), not only what "
              u"the controller reads;\nslower; the world key bebal_all_sensors 1 does the same"_qs,
              &allSensors)
        .text(u"--video"_qs, u"FILE"_qs,
              u"film the run as .mp4 (H.264 avc1, else mp4v) or .avi (MJPG, else XVID),\nwhichever this machine's OpenCV can encode, as the "
              u"studio's world view\ndraws it: trails, behaviour labels, clock (re-runs the trial: the same run)"_qs,
              &video.path)
        .value(u"--video-size"_qs, u"WxH"_qs, u"frame size in pixels, even numbers (default 1280x720)"_qs, [&](const QString& v) -> std::optional<QString> {
            const QStringList wh = v.toLower().split(u'x');
            bool okW = false, okH = false;
            const int w = wh.size() == 2 ? wh[0].toInt(&okW) : 0, h = wh.size() == 2 ? wh[1].toInt(&okH) : 0;
            if (!okW || !okH || w < 16 || h < 16 || w % 2 || h % 2 || w > 7680 || h > 4320)
                return QStringLiteral("--video-size must be WIDTHxHEIGHT in even pixels from 16x16 to 7680x4320, e.g. 1280x720, not '%1'").arg(v);
            video.size = QSize(w, h);
            return std::nullopt;
        })
        .value(u"--video-fps"_qs, u"N"_qs, u"frames per second (default 25)"_qs, [&](const QString& v) -> std::optional<QString> {
            const auto x = positive(v, 240);
            if (!x)
                return QStringLiteral("--video-fps must be a number of frames per second from 0.1 to 240, not '%1'").arg(v);
            video.fps = *x;
            return std::nullopt;
        })
        .value(u"--video-speed"_qs, u"X"_qs, u"simulated seconds per second of video (default 4)"_qs, [&](const QString& v) -> std::optional<QString> {
            const auto x = positive(v, 1000);
            if (!x)
                return QStringLiteral("--video-speed must be simulated seconds per video second, more than 0 and at most 1000, not '%1'").arg(v);
            video.speed = *x;
            return std::nullopt;
        })
        // Player's host and port: nothing to connect to. -h is therefore no short --help here.
        .text(u"-h"_qs, u"HOST"_qs, u"accepted for compatibility with the thesis's programs, ignored"_qs, &ignored)
        .text(u"-p"_qs, u"PORT"_qs, u"accepted for compatibility with the thesis's programs, ignored"_qs, &ignored);
    addPluginOption(options, &plugins);
    if (const auto exit = options.parse(args))
        return *exit;
    if (files.behaviours.isEmpty() || (files.world.isEmpty() && files.playerConfig.isEmpty())) {
        err(QStringLiteral("bebal run: need -b behaviours.xml and -c player.cfg or -w file.world"));
        err(options.help());
        return kExitBadInput;
    }

    if (!video.path.isEmpty()) {
#ifndef BEBAL_WITH_VIDEO
        return filmRun(nullptr, {}, seed, video, 0);
#endif
        if (VideoFile::codecsFor(video.path).isEmpty()) {
            err(QStringLiteral("bebal run: --video writes .mp4 or .avi, not '%1'").arg(video.path));
            return kExitBadInput;
        }
    }

    const std::shared_ptr<Registry> registry = registryForCommand(plugins);
    if (!registry)
        return kExitBadInput;
    auto loaded = loadRun(files, registry);
    if (!loaded) {
        printDiagnostics(loaded.error());
        return kExitBadInput;
    }
    printDiagnostics(loaded->warnings, true);
    TrialSetup& setup = *loaded->setup;
    if (allSensors && !setup.scene->allSensors) {
        auto scene = std::make_shared<Scene>(*setup.scene);
        scene->allSensors = true;
        setup.scene = std::move(scene);
    }
    // The thesis's <Robot timeout> is how long the robot acts: the run lasts that long unless told otherwise.
    const RunLength length = runLength(setup, time, QStringLiteral("--time"), kDefaultRunSeconds);
    setup.maxSimTime = length.seconds;
    if (const QString note = length.note(QStringLiteral("the run")); !note.isEmpty())
        err(QStringLiteral("note: ") + note);
    const Program& program = *setup.program;

    std::unique_ptr<MovementLog> trail;
    if (!trailPath.isEmpty()) {
        auto opened = MovementLog::open(trailPath);
        if (!opened) {
            err(QStringLiteral("bebal run: %1").arg(opened.error()));
            return kExitRuntime;
        }
        trail = std::move(*opened);
    }
    TrialMovementLog movement(logDir);
    if (auto error = movement.open(setup)) {
        err(QStringLiteral("bebal run: %1").arg(*error));
        return kExitRuntime;
    }

    Trial trialRun(loaded->setup, program.variableValues, seed);
    const World& world = trialRun.world();
    std::vector<int> lastActive(setup.robotOfController.size(), -2);
    QElapsedTimer clock;
    clock.start();
    try {
        // step() returns false after the last step; that step is still logged.
        for (bool more = true; more;) {
            more = trialRun.step();
            for (int i = 0; i < trialRun.controllerCount(); ++i) {
                const PriorityController& c = trialRun.controller(i);
                const SimRobot& robot = world.robot(setup.robotOfController[static_cast<size_t>(i)]);
                const QString name = program.robots[i].name;
                if (trail)
                    trail->write(world.time(), name, robot, c.activeBehaviourName());
                if (debug && c.activeBehaviour() != lastActive[static_cast<size_t>(i)]) {
                    lastActive[static_cast<size_t>(i)] = c.activeBehaviour();
                    out(QStringLiteral("%1 s  %2: %3").arg(world.time(), 8, 'f', 1).arg(name, c.activeBehaviour() < 0 ? QStringLiteral("(none)") : c.cycleSummary()));
                }
            }
            movement.record(trialRun);
        }
    } catch (const std::exception& e) {
        err(QStringLiteral("bebal run: the controller failed at %1 s: %2").arg(world.time()).arg(QString::fromUtf8(e.what())));
        return kExitRuntime;
    }
    const double wall = static_cast<double>(clock.nsecsElapsed()) / 1e9;
    if (trail) {
        if (auto error = trail->commit()) {
            err(QStringLiteral("bebal run: %1").arg(*error));
            return kExitRuntime;
        }
    }
    if (auto error = movement.commit()) {
        err(QStringLiteral("bebal run: %1").arg(*error));
        return kExitRuntime;
    }

    const TrialMetrics m = trialRun.metrics();
    out(QStringLiteral("simulated %1 s in %2 s wall (%3× real time), %4 step(s)")
            .arg(m.actualRuntime, 0, 'f', 1).arg(wall, 0, 'f', 3).arg(wall > 0 ? m.actualRuntime / wall : 0, 0, 'f', 0).arg(world.steps()));
    for (int i = 0; i < trialRun.controllerCount(); ++i) {
        const PriorityController& c = trialRun.controller(i);
        const SimRobot& robot = world.robot(setup.robotOfController[static_cast<size_t>(i)]);
        out(QStringLiteral("robot %1: distance %2 m, collisions %3, holding %4")
                .arg(program.robots[i].name).arg(robot.distance(), 0, 'f', 2).arg(robot.collisions()).arg(robot.held() >= 0 ? QStringLiteral("yes") : QStringLiteral("no")));
        if (program.arbiter == Arbiter::Blend)
            out(QStringLiteral("  arbiter blend: a cycle counts for every behaviour whose conditions held"));
        for (size_t b = 0; b < c.activeCounts().size(); ++b)
            if (c.activeCounts()[b] > 0)
                out(QStringLiteral("  %1: %2 cycle(s)").arg(program.behaviours[b].name, -24).arg(c.activeCounts()[b]));
    }
    out(QStringLiteral("blocks dropped in a zone: %1, held: %2").arg(m.blocksDropped).arg(m.blocksHeld));
    if (!video.path.isEmpty())
        return filmRun(loaded->setup, program.variableValues, seed, video, m.actualRuntime);
    return kExitOk;
}

} // namespace bebal::cli
