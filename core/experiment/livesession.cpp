#include "core/experiment/livesession.h"

#include "core/control/program.h"
#include "core/sim/simrobot.h"
#include "core/sim/world.h"

#include <QFileInfo>
#include <QTimer>
#include <algorithm>
#include <cmath>
#include <exception>

#ifdef Q_OS_LINUX
#include <sys/resource.h>
#include <unistd.h>
#endif

namespace bebal {

namespace {

constexpr qint64 kNsPerSecond = 1'000'000'000;
/// Behind the pace by more than this, the session forgets the debt instead of racing to catch up.
constexpr double kMaxPaceDebtSeconds = 0.25;
/// Window over which the real-time factor is measured.
constexpr qint64 kRateWindowNs = 500'000'000;

/// Makes the calling thread a little nicer than the GUI's, so that when both want the same
/// core the GUI thread runs first and stays responsive (Linux: per-thread nice value; Qt's
/// thread priorities have no effect under the default scheduler there).
void yieldToGui()
{
#ifdef Q_OS_LINUX
    const int current = getpriority(PRIO_PROCESS, static_cast<id_t>(gettid()));
    (void)setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), std::max(current, LiveSession::kNiceness));
#endif
}

} // namespace

LiveSession::LiveSession(QObject* parent) : QObject(parent), m_timer(new QTimer(this))
{
    qRegisterMetaType<bebal::Snapshot>();
    qRegisterMetaType<bebal::LiveRun>();
    qRegisterMetaType<bebal::BodyKind>();
    qRegisterMetaType<QtMsgType>();
    qRegisterMetaType<bebal::LiveTrace>();
    qRegisterMetaType<bebal::Breakpoint>();
    qRegisterMetaType<bebal::BreakpointHit>();
    qRegisterMetaType<QList<bebal::Breakpoint>>();
    m_timer->setSingleShot(true);
    m_timer->setTimerType(Qt::PreciseTimer);
    connect(m_timer, &QTimer::timeout, this, &LiveSession::tick);
    m_clock.start();
}

LiveSession::~LiveSession()
{
    if (m_movement)
        (void)m_movement->commit(); // nobody is listening any more
}

void LiveSession::load(const LiveRun& run)
{
    if (!m_niced) {
        yieldToGui();
        m_niced = true;
    }
    setRunning(false);
    m_stopAt = -1;
    finishMovementLog();
    m_setup = run.setup;
    m_trial.reset();
    if (!m_setup) {
        unload();
        return;
    }
    m_seed = run.seed;
    m_movementFolder = !run.movementFolder.isEmpty() ? run.movementFolder
                       : m_setup->scene->fileName.isEmpty() ? QString()
                                                             : QFileInfo(m_setup->scene->fileName).absolutePath();
    m_movementFileName = run.movementFileName;
    m_fitnessPrototype = run.fitness;
    m_fitness.reset();
    if (m_fitnessPrototype)
        m_fitness.emplace(m_fitnessPrototype->clone());
    const Program& program = *m_setup->program;
    m_variables = program.variableValues;
    m_variables.resize(static_cast<size_t>(program.variableNames.size()), 0);
    for (size_t i = 0; i < run.variables.size() && i < m_variables.size(); ++i)
        m_variables[i] = run.variables[i];
    const Scene& scene = *m_setup->scene;
    m_intervalReal = run.intervalReal > 0 ? run.intervalReal : (scene.intervalReal > 0 ? scene.intervalReal : m_setup->interval);
    m_robotStarts.clear();
    m_robotStartHeadings.clear();
    for (const RobotSpecScene& r : scene.robots) {
        m_robotStarts.push_back(r.position);
        m_robotStartHeadings.push_back(r.heading);
    }
    m_objectStarts.clear();
    m_objectStartHeadings.clear();
    for (const ObjectSpec& o : scene.objects) {
        m_objectStarts.push_back(o.position);
        m_objectStartHeadings.push_back(o.heading);
    }
    m_startsEdited = false;
    m_controllerOfRobot.assign(static_cast<size_t>(scene.robots.size()), -1);
    for (size_t c = 0; c < m_setup->robotOfController.size(); ++c)
        m_controllerOfRobot[static_cast<size_t>(m_setup->robotOfController[c])] = static_cast<int>(c);
    if (m_selected >= scene.robots.size())
        m_selected = -1;
    ++m_loadId;
    rebuildTrial();
    emitSnapshot();
}

void LiveSession::unload()
{
    setRunning(false);
    finishMovementLog();
    m_trial.reset();
    m_setup.reset();
    ++m_loadId;
    ++m_epoch;
    Snapshot empty;
    empty.loadId = m_loadId;
    empty.epoch = m_epoch;
    empty.sequence = ++m_sequence;
    Q_EMIT snapshotReady(empty);
}

void LiveSession::rebuildTrial()
{
    if (m_startsEdited) {
        // The start poses moved by hand become part of this session's setup.
        auto scene = std::make_shared<Scene>(*m_setup->scene);
        for (qsizetype i = 0; i < scene->robots.size() && static_cast<size_t>(i) < m_robotStarts.size(); ++i) {
            scene->robots[i].position = m_robotStarts[static_cast<size_t>(i)];
            scene->robots[i].heading = m_robotStartHeadings[static_cast<size_t>(i)];
        }
        for (qsizetype i = 0; i < scene->objects.size() && static_cast<size_t>(i) < m_objectStarts.size(); ++i) {
            scene->objects[i].position = m_objectStarts[static_cast<size_t>(i)];
            scene->objects[i].heading = m_objectStartHeadings[static_cast<size_t>(i)];
        }
        auto setup = std::make_shared<TrialSetup>(*m_setup);
        setup->scene = std::move(scene);
        m_setup = std::move(setup);
        m_startsEdited = false;
    }
    finishMovementLog();
    m_trial = std::make_unique<Trial>(m_setup, m_variables, m_seed);
    if (!m_movementFolder.isEmpty())
        m_movement = std::make_unique<TrialMovementLog>(m_movementFolder, m_movementFileName);
    ++m_epoch;
    // A new trial: a new record, and seek() re-runs it from exactly this setup.
    m_runSetup = m_setup;
    m_runVariables = m_variables;
    m_journal.clear();
    m_journalApplied = 0;
    const int robots = m_trial->world().robotCount();
    m_timeline.reset(robots);
    m_sentRuns.assign(static_cast<size_t>(robots), 0);
    m_timelineRestart = true;
    m_timelineTruncate = -1;
    updateControllerMap();
    m_breakpoints.arm(*m_trial);
    restartTrails();
    restartPacing();
}

void LiveSession::restartTrails()
{
    const World& world = m_trial->world();
    const auto robots = static_cast<size_t>(world.robotCount());
    m_trails.assign(robots, {});
    m_trailLast.resize(robots);
    m_trailBreak.assign(robots, 1);
    for (size_t i = 0; i < robots; ++i) {
        m_trailLast[i] = world.robot(static_cast<int>(i)).position();
        m_trails[i].push_back(m_trailLast[i]);
    }
}

void LiveSession::updateControllerMap()
{
    const TrialSetup& setup = m_trial->setup();
    m_controllerOfRobot.assign(static_cast<size_t>(m_trial->world().robotCount()), -1);
    for (size_t c = 0; c < setup.robotOfController.size(); ++c)
        m_controllerOfRobot[static_cast<size_t>(setup.robotOfController[c])] = static_cast<int>(c);
}

void LiveSession::journal(Edit edit)
{
    edit.steps = m_trial->world().steps();
    // What was recorded after this moment is no longer what the trial does.
    const auto future = std::find_if(m_journal.begin(), m_journal.end(), [&](const Edit& e) { return e.steps > edit.steps; });
    m_journal.erase(future, m_journal.end());
    m_journal.push_back(std::move(edit));
    m_journalApplied = m_journal.size();
    if (m_timeline.cycles() > m_trial->world().steps()) {
        m_timeline.truncate(m_trial->world().steps());
        m_timelineTruncate = m_timelineTruncate < 0 ? m_timeline.cycles() : std::min(m_timelineTruncate, m_timeline.cycles());
        for (int r = 0; r < m_timeline.robots(); ++r)
            m_sentRuns[static_cast<size_t>(r)] = std::min(m_sentRuns[static_cast<size_t>(r)], m_timeline.runs(r).size());
    }
}

void LiveSession::applyDueEdits()
{
    const qint64 steps = m_trial->world().steps();
    while (m_journalApplied < m_journal.size() && m_journal[m_journalApplied].steps <= steps)
        applyEdit(m_journal[m_journalApplied++]);
}

void LiveSession::applyEdit(const Edit& edit)
{
    World& world = m_trial->world();
    switch (edit.kind) {
    case Edit::Kind::Variable:
        if (edit.index >= 0 && static_cast<size_t>(edit.index) < m_trial->variables().size())
            m_trial->variables()[static_cast<size_t>(edit.index)] = edit.value;
        break;
    case Edit::Kind::Program:
        m_trial->setProgram(*edit.program);
        updateControllerMap();
        break;
    case Edit::Kind::Move:
        if (edit.body == BodyKind::Robot)
            world.moveRobot(edit.index, edit.position, edit.heading);
        else
            (void)world.moveObject(edit.index, edit.position, edit.heading);
        break;
    }
}

bool LiveSession::stepRecorded()
{
    applyDueEdits();
    const bool more = m_trial->step();
    m_timeline.record(*m_trial);
    recordTrails(false);
    if (m_movement)
        m_movement->record(*m_trial);
    return more;
}

void LiveSession::seek(qint64 steps)
{
    if (!m_trial)
        return;
    m_stopAt = -1;
    setRunning(false);
    steps = std::max<qint64>(0, steps);
    if (steps < m_trial->world().steps()) {
        // Back in time: the same trial again from its start, with the same edits at the same cycles.
        finishMovementLog();
        m_trial = std::make_unique<Trial>(m_runSetup, m_runVariables, m_seed);
        if (!m_movementFolder.isEmpty())
            m_movement = std::make_unique<TrialMovementLog>(m_movementFolder, m_movementFileName);
        m_journalApplied = 0;
        updateControllerMap();
        ++m_epoch;
        restartTrails();
    }
    try {
        while (m_trial->world().steps() < steps && !m_trial->over())
            (void)stepRecorded();
        applyDueEdits();
    } catch (const std::exception& e) {
        Q_EMIT message(QtCriticalMsg, tr("the simulation stopped at %1 s: %2").arg(m_trial->world().time()).arg(QString::fromUtf8(e.what())));
    } catch (...) {
        Q_EMIT message(QtCriticalMsg, tr("the simulation stopped at %1 s: unknown error in a behaviour").arg(m_trial->world().time()));
    }
    if (m_trial->over())
        finishMovementLog();
    m_breakpoints.arm(*m_trial);
    restartPacing();
    emitSnapshot();
}

void LiveSession::setBreakpoints(const QList<Breakpoint>& breakpoints)
{
    m_breakpoints.set(breakpoints, m_trial.get());
}

double LiveSession::secondsPerStep() const
{
    return m_speed > 0 ? m_intervalReal / m_speed : 0;
}

void LiveSession::restartPacing()
{
    m_paceStartNs = m_clock.nsecsElapsed();
    m_paceSteps = 0;
    m_rateStartNs = m_paceStartNs;
    m_rateStartTime = m_trial ? m_trial->world().time() : 0;
    m_rateStartSteps = m_trial ? m_trial->world().steps() : 0;
}

void LiveSession::setRunning(bool running)
{
    if (running == m_running)
        return;
    m_running = running;
    if (running) {
        restartPacing();
        m_realTimeFactor = 0;
        m_stepsPerSecond = 0;
        schedule();
    } else {
        m_timer->stop();
        m_realTimeFactor = 0;
        m_stepsPerSecond = 0;
    }
    Q_EMIT runningChanged(running);
}

void LiveSession::play()
{
    if (!m_trial)
        return;
    if (m_trial->over()) {
        rebuildTrial();
        Q_EMIT message(QtInfoMsg, tr("the trial was over: started again from the beginning"));
    }
    setRunning(true);
    emitSnapshot();
}

void LiveSession::playUntil(double seconds)
{
    if (!m_trial)
        return;
    m_stopAt = std::isfinite(seconds) ? seconds : -1;
    if (m_stopAt >= 0 && m_trial->world().time() + 0.5 * m_trial->world().interval() >= m_stopAt) {
        m_stopAt = -1;
        setRunning(false);
        emitSnapshot();
        return;
    }
    play();
}

void LiveSession::pause()
{
    if (!m_running)
        return;
    m_stopAt = -1;
    setRunning(false);
    emitSnapshot();
}

void LiveSession::togglePlay()
{
    if (m_running)
        pause();
    else
        play();
}

void LiveSession::stepOnce()
{
    if (!m_trial)
        return;
    m_stopAt = -1;
    setRunning(false);
    if (m_trial->over())
        Q_EMIT message(QtInfoMsg, tr("the trial is over at %1 s: reset to run it again").arg(m_trial->world().time()));
    else
        advance();
    emitSnapshot();
}

void LiveSession::reset()
{
    if (!m_setup)
        return;
    const bool wasRunning = m_running;
    m_stopAt = -1;
    setRunning(false);
    rebuildTrial();
    if (wasRunning)
        setRunning(true);
    emitSnapshot();
}

void LiveSession::setSpeed(double multiple)
{
    // 0 = as fast as possible; multiples are capped so the pacing arithmetic stays in range.
    m_speed = std::isfinite(multiple) && multiple >= 0 ? std::min(multiple, 1e4) : 1.0;
    restartPacing();
    if (m_running)
        schedule();
}

void LiveSession::setVariable(const QString& name, double value)
{
    if (!m_setup)
        return;
    const int index = m_setup->program->variableIndex(name);
    if (index < 0) {
        Q_EMIT message(QtWarningMsg, tr("variable '%1' is not used by the behaviours: the running simulation is unchanged").arg(name));
        return;
    }
    if (!std::isfinite(value)) {
        Q_EMIT message(QtWarningMsg, tr("variable '%1' must be a finite number").arg(name));
        return;
    }
    m_variables[static_cast<size_t>(index)] = value;
    if (m_trial) {
        m_trial->variables()[static_cast<size_t>(index)] = value;
        journal(Edit{Edit::Kind::Variable, 0, index, value, {}, BodyKind::Robot, {}, 0});
    }
}

void LiveSession::moveBody(BodyKind kind, int index, double x, double y, double heading)
{
    if (!m_trial)
        return;
    if (m_running) {
        Q_EMIT message(QtWarningMsg, tr("pause the simulation to move robots and blocks"));
        return;
    }
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(heading))
        return;
    World& world = m_trial->world();
    const Scene& scene = *m_setup->scene;
    if (kind == BodyKind::Robot) {
        if (index < 0 || index >= world.robotCount())
            return;
        world.moveRobot(index, Vec2{x, y}, heading);
        const SimRobot& r = world.robot(index);
        const auto i = static_cast<size_t>(index);
        m_robotStarts[i] = r.position();
        m_robotStartHeadings[i] = r.heading();
        m_trailBreak[i] = 1;
        m_trails[i].clear();
        m_trails[i].push_back(r.position());
        m_trailLast[i] = r.position();
        m_startsEdited = true;
        journal(Edit{Edit::Kind::Move, 0, index, 0, {}, kind, Vec2{x, y}, heading});
        Q_EMIT bodyMoved(kind, index, scene.robots[index].name, r.position().x, r.position().y, r.heading());
    } else {
        if (index < 0 || index >= world.objectCount())
            return;
        if (!world.moveObject(index, Vec2{x, y}, heading)) {
            Q_EMIT message(QtWarningMsg, tr("block '%1' is held by a robot: open its gripper first").arg(scene.objects[index].name));
            return;
        }
        const ObjectState& o = world.object(index);
        const auto i = static_cast<size_t>(index);
        m_objectStarts[i] = o.position;
        m_objectStartHeadings[i] = o.heading;
        m_startsEdited = true;
        journal(Edit{Edit::Kind::Move, 0, index, 0, {}, kind, Vec2{x, y}, heading});
        Q_EMIT bodyMoved(kind, index, scene.objects[index].name, o.position.x, o.position.y, o.heading);
    }
    emitSnapshot();
}

void LiveSession::selectRobot(int index)
{
    m_selected = index;
    if (m_trial)
        emitSnapshot();
}

void LiveSession::setRaysEnabled(bool on)
{
    m_rays = on;
    if (m_trial)
        emitSnapshot();
}

void LiveSession::setProgram(std::shared_ptr<const TrialSetup> compiled)
{
    if (!m_setup || !compiled || !compiled->program)
        return;
    const auto robots = static_cast<int>(m_setup->scene->robots.size());
    for (int r : compiled->robotOfController) {
        if (r < 0 || r >= robots) {
            Q_EMIT message(QtWarningMsg, tr("the edited behaviours control a robot this world does not have: the simulation keeps its program"));
            return;
        }
    }
    const double time = m_trial ? m_trial->world().time() : 0;
    if (m_trial) {
        try {
            m_trial->setProgram(*compiled);
            updateControllerMap();
            journal(Edit{Edit::Kind::Program, 0, -1, 0, compiled, BodyKind::Robot, {}, 0});
            m_breakpoints.arm(*m_trial);
        } catch (const std::exception& e) {
            Q_EMIT message(QtCriticalMsg, tr("the edited behaviours could not start: %1").arg(QString::fromUtf8(e.what())));
            return;
        } catch (...) {
            Q_EMIT message(QtCriticalMsg, tr("the edited behaviours could not start: unknown error in a behaviour"));
            return;
        }
    }
    // The values reset() starts from follow the names too.
    const Program& before = *m_setup->program;
    const Program& after = *compiled->program;
    std::vector<double> values = after.variableValues;
    values.resize(static_cast<size_t>(after.variableNames.size()), 0);
    for (qsizetype i = 0; i < after.variableNames.size(); ++i) {
        const int old = before.variableIndex(after.variableNames[i]);
        if (old >= 0 && static_cast<size_t>(old) < m_variables.size())
            values[static_cast<size_t>(i)] = m_variables[static_cast<size_t>(old)];
    }
    m_variables = std::move(values);
    // Keep this session's scene (start poses moved by hand), interval and time limit.
    auto setup = std::make_shared<TrialSetup>(*m_setup);
    setup->program = compiled->program;
    setup->robotOfController = compiled->robotOfController;
    setup->zoneMap = compiled->zoneMap;
    m_setup = std::move(setup);
    m_controllerOfRobot.assign(static_cast<size_t>(robots), -1);
    for (size_t c = 0; c < m_setup->robotOfController.size(); ++c)
        m_controllerOfRobot[static_cast<size_t>(m_setup->robotOfController[c])] = static_cast<int>(c);
    Q_EMIT programChanged(time);
    Q_EMIT message(QtInfoMsg, tr("the robots run the edited behaviours from %1 s").arg(time));
    emitSnapshot();
}

bool LiveSession::advance()
{
    if (m_trial->over()) {
        setRunning(false);
        return false;
    }
    try {
        (void)stepRecorded();
    } catch (const std::exception& e) {
        setRunning(false);
        Q_EMIT message(QtCriticalMsg, tr("the simulation stopped at %1 s: %2").arg(m_trial->world().time()).arg(QString::fromUtf8(e.what())));
        return false;
    } catch (...) {
        setRunning(false);
        Q_EMIT message(QtCriticalMsg, tr("the simulation stopped at %1 s: unknown error in a behaviour").arg(m_trial->world().time()));
        return false;
    }
    const World& world = m_trial->world();
    const std::optional<BreakpointHit> hit = m_breakpoints.empty() ? std::nullopt : m_breakpoints.check(*m_trial);
    if (hit) {
        m_stopAt = -1;
        setRunning(false);
        Q_EMIT breakpointHit(*hit);
    }
    if (m_trial->over()) {
        m_stopAt = -1;
        setRunning(false);
        Q_EMIT trialOver(world.time());
        Q_EMIT message(QtInfoMsg, tr("the trial is over at %1 s").arg(world.time()));
        finishMovementLog();
        return false;
    }
    if (hit)
        return false;
    if (m_stopAt >= 0 && world.time() + 0.5 * world.interval() >= m_stopAt) {
        m_stopAt = -1;
        setRunning(false);
        return false;
    }
    return true;
}

void LiveSession::finishMovementLog()
{
    if (!m_movement)
        return;
    const std::unique_ptr<TrialMovementLog> log = std::move(m_movement);
    const auto error = log->commit();
    const QStringList paths = log->paths();
    if (error)
        Q_EMIT message(QtWarningMsg, tr("the movement log could not be written: %1").arg(*error));
    else if (!paths.isEmpty())
        Q_EMIT message(QtInfoMsg, tr("movement log of the trial up to %1 s written to %2")
                                      .arg(m_trial ? m_trial->world().time() : 0.0)
                                      .arg(paths.join(QStringLiteral(", "))));
}

void LiveSession::recordTrails(bool force)
{
    const World& world = m_trial->world();
    const double spacing2 = kTrailSpacing * kTrailSpacing;
    for (int i = 0; i < world.robotCount(); ++i) {
        const auto k = static_cast<size_t>(i);
        const Vec2 p = world.robot(i).position();
        if (force || (p - m_trailLast[k]).lengthSquared() >= spacing2) {
            m_trails[k].push_back(p);
            m_trailLast[k] = p;
        }
    }
}

void LiveSession::tick()
{
    if (!m_running || !m_trial)
        return;
    const qint64 start = m_clock.nsecsElapsed();
    const qint64 sliceEnd = start + qint64(kSliceMs) * 1'000'000;
    if (m_speed <= 0) {
        while (m_running && advance() && m_clock.nsecsElapsed() < sliceEnd) {
        }
    } else {
        const double period = secondsPerStep() * double(kNsPerSecond);
        auto due = static_cast<qint64>(double(start - m_paceStartNs) / period) - m_paceSteps;
        if (double(due) * period > kMaxPaceDebtSeconds * double(kNsPerSecond)) {
            // Too slow to keep the pace (a heavy world at a high multiple): forget the debt.
            m_paceStartNs = start - static_cast<qint64>(period);
            m_paceSteps = 0;
            due = 1;
        }
        while (due-- > 0 && m_running) {
            if (!advance())
                break;
            ++m_paceSteps;
            if (m_clock.nsecsElapsed() >= sliceEnd)
                break;
        }
    }
    const qint64 now = m_clock.nsecsElapsed();
    const bool due = m_lastEmitNs < 0 || double(now - m_lastEmitNs) >= double(kNsPerSecond) / kMaxFramesPerSecond;
    // The view has not painted the last frame yet: a newer one would only wait in its queue.
    const bool viewBehind = m_paintAcks && m_paintedSequence < m_sequence && now - m_lastEmitNs < qint64(kMaxUnpaintedMs) * 1'000'000;
    if (!m_running || (due && !viewBehind))
        emitSnapshot();
    schedule();
}

void LiveSession::framePainted(quint64 sequence)
{
    m_paintAcks = true;
    m_paintedSequence = std::max(m_paintedSequence, sequence);
}

void LiveSession::schedule()
{
    if (!m_running)
        return;
    if (m_speed <= 0) {
        m_timer->start(0);
        return;
    }
    const double period = secondsPerStep() * double(kNsPerSecond);
    const double next = double(m_paceStartNs) + double(m_paceSteps + 1) * period;
    const double waitMs = (next - double(m_clock.nsecsElapsed())) / 1e6;
    m_timer->start(waitMs > 0 ? static_cast<int>(std::ceil(waitMs)) : 0);
}

void LiveSession::emitSnapshot()
{
    if (!m_trial)
        return;
    World& world = m_trial->world();
    const qint64 now = m_clock.nsecsElapsed();
    if (m_running && now - m_rateStartNs >= kRateWindowNs) {
        const double wall = double(now - m_rateStartNs) / double(kNsPerSecond);
        m_realTimeFactor = (world.time() - m_rateStartTime) / wall;
        m_stepsPerSecond = double(world.steps() - m_rateStartSteps) / wall;
        m_rateStartNs = now;
        m_rateStartTime = world.time();
        m_rateStartSteps = world.steps();
    }
    Snapshot s;
    s.scene = m_setup->scene;
    s.loadId = m_loadId;
    s.epoch = m_epoch;
    s.sequence = ++m_sequence;
    s.time = world.time();
    s.steps = world.steps();
    s.interval = world.interval();
    s.running = m_running;
    s.over = m_trial->over();
    s.speed = m_speed;
    s.realTimeFactor = m_running ? m_realTimeFactor : 0;
    s.stepsPerSecond = m_running ? m_stepsPerSecond : 0;
    s.capture(world, m_rays, m_selected);
    for (size_t i = 0; i < s.robots.size(); ++i) {
        RobotFrame& f = s.robots[i];
        const int c = i < m_controllerOfRobot.size() ? m_controllerOfRobot[i] : -1;
        f.controlled = c >= 0;
        if (c >= 0)
            f.behaviour = m_trial->controller(c).cycleSummary(); // blend: every active behaviour with its weight
        if (i < m_trails.size()) {
            f.trail = std::move(m_trails[i]);
            m_trails[i].clear();
            f.trailBreak = m_trailBreak[i] != 0;
            m_trailBreak[i] = 0;
        }
    }
    m_lastEmitNs = now;
    LiveTrace trace;
    trace.loadId = s.loadId;
    trace.epoch = s.epoch;
    trace.sequence = s.sequence;
    fillTrace(trace);
    Q_EMIT traceReady(trace);
    Q_EMIT snapshotReady(s);
}

void LiveSession::fillTrace(LiveTrace& trace)
{
    const World& world = m_trial->world();
    trace.steps = world.steps();
    trace.time = world.time();
    trace.interval = world.interval();
    trace.running = m_running;
    trace.metrics = m_trial->metrics();
    if (m_fitness) {
        // The evaluator's values and expression: at the trial's end this is its fitness.
        writeExpressionValues(trace.metrics, m_trial->variables(), m_values);
        trace.hasFitness = true;
        trace.fitness = m_fitness->evaluate(m_values);
        trace.fitnessExpression = m_fitness->expression();
    }
    trace.variables = m_trial->variables();
    trace.robot = m_selected;
    const int c = m_selected >= 0 && static_cast<size_t>(m_selected) < m_controllerOfRobot.size() ? m_controllerOfRobot[static_cast<size_t>(m_selected)] : -1;
    if (c >= 0 && c < m_trial->controllerCount()) {
        const PriorityController& controller = m_trial->controller(c);
        const Program& program = controller.program();
        for (int b : program.candidates)
            trace.behaviourCycles.emplace_back(program.behaviours[static_cast<size_t>(b)].name, controller.activeCounts()[static_cast<size_t>(b)]);
    }
    TimelineDelta& d = trace.timeline;
    d.restart = m_timelineRestart;
    d.robots = m_timeline.robots();
    d.truncateTo = m_timelineRestart ? -1 : m_timelineTruncate;
    d.cycles = m_timeline.cycles();
    d.names = m_timeline.behaviourNames();
    for (int r = 0; r < m_timeline.robots(); ++r) {
        const std::vector<BehaviourRun>& runs = m_timeline.runs(r);
        size_t& sent = m_sentRuns[static_cast<size_t>(r)];
        for (; sent < runs.size(); ++sent)
            d.added.push_back({r, runs[sent]});
    }
    m_timelineRestart = false;
    m_timelineTruncate = -1;
}

} // namespace bebal
