#include "core/control/prioritycontroller.h"

#include "core/control/program.h"
#include "core/control/robotio.h"

#include <QStringList>

#include <cmath>

namespace bebal {

namespace {

/// Stands between a blended behaviour and the robot: sensors pass through; the motion command
/// is kept (the behaviour's contribution); only the cycle's first gripper command reaches the
/// robot (the highest-priority behaviour that issues one wins, as under priority arbitration).
class BlendSink final : public RobotIO {
public:
    explicit BlendSink(RobotIO& io) : m_io(io) {}
    bool moved = false;  ///< the current behaviour issued a motion command
    double speed = 0;    ///< its last motion command
    double turn = 0;     ///< its last turn command
    bool gripperSent = false; ///< a gripper command already reached the robot this cycle

    double sonarMin(SonarGroup group, double limit) override { return m_io.sonarMin(group, limit); }
    double laserMin(LaserSector sector, double limit, bool robotsOnly) override { return m_io.laserMin(sector, limit, robotsOnly); }
    std::span<const Blob> blobs() override { return m_io.blobs(); }
    int cameraWidth() const override { return m_io.cameraWidth(); }
    bool gripper(GripperQuery query) override { return m_io.gripper(query); }
    bool motorStalled() override { return m_io.motorStalled(); }
    double simTime() const override { return m_io.simTime(); }
    bool inZone(int zone) override { return m_io.inZone(zone); }
    void setMotion(double s, double t) override
    {
        moved = true;
        speed = s;
        turn = t;
    }
    void setGripper(bool open) override
    {
        if (gripperSent)
            return;
        gripperSent = true;
        m_io.setGripper(open);
    }
    const WorldReader* world() const override { return m_io.world(); }
    int worldIndex() const override { return m_io.worldIndex(); }
    Random* random() override { return m_io.random(); }

private:
    RobotIO& m_io;
};

} // namespace

PriorityController::PriorityController(std::shared_ptr<const Program> program, int robotIndex, std::uint64_t seed)
    : m_program(std::move(program)), m_robot(robotIndex), m_random(seed)
{
    const size_t n = m_program->behaviours.size();
    m_stack.reserve(n + 1);
    m_counts.assign(n, 0);
    m_custom.resize(n);
    size_t maxArgs = 4;
    for (size_t i = 0; i < n; ++i) {
        const CompiledBehaviour& b = m_program->behaviours[i];
        if (b.custom && b.custom->create)
            m_custom[i] = b.custom->create();
        maxArgs = std::max(maxArgs, b.arguments.size());
        for (const CompiledCall& c : b.calls)
            maxArgs = std::max(maxArgs, c.args.size());
        for (const CompiledCondition& c : b.conditions)
            maxArgs = std::max(maxArgs, c.args.size());
    }
    m_argBuffer.reserve(maxArgs);
    m_runningArgs.reserve(maxArgs);
    m_contributions.reserve(m_program->candidates.size());
}

PriorityController::~PriorityController() = default;
PriorityController::PriorityController(PriorityController&&) noexcept = default;
PriorityController& PriorityController::operator=(PriorityController&&) noexcept = default;

QString PriorityController::activeBehaviourName() const
{
    return m_active < 0 ? QString() : m_program->behaviours[static_cast<size_t>(m_active)].name;
}

QString PriorityController::cycleSummary() const
{
    if (m_program->arbiter != Arbiter::Blend || m_contributions.empty())
        return activeBehaviourName();
    if (m_blended.exclusive >= 0)
        return QStringLiteral("%1 (exclusive)").arg(m_program->behaviours[static_cast<size_t>(m_blended.exclusive)].name);
    QStringList parts;
    for (const Contribution& c : m_contributions)
        parts << QStringLiteral("%1 ×%2").arg(m_program->behaviours[static_cast<size_t>(c.behaviour)].name, QString::number(c.weight, 'g', 4));
    QString text = parts.join(QStringLiteral(" + "));
    if (m_blended.sent)
        text += QStringLiteral(" → %1 m/s, %2 deg/s").arg(QString::number(m_blended.speed, 'g', 3), QString::number(m_blended.turn, 'g', 3));
    return text;
}

void PriorityController::loadArgs(const std::vector<Operand>& args, const double* variables)
{
    m_argBuffer.clear();
    for (const Operand& op : args)
        m_argBuffer.push_back(op.value(variables));
}

bool PriorityController::conditionsHold(int behaviour, RobotIO& io, const double* variables) const
{
    // Conditions are evaluated in order and stop at the first that fails, so a sensor is only
    // computed when a condition actually reads it.
    double args[8];
    for (const CompiledCondition& c : m_program->behaviours[static_cast<size_t>(behaviour)].conditions) {
        const size_t n = std::min<size_t>(c.args.size(), 8);
        for (size_t i = 0; i < n; ++i)
            args[i] = c.args[i].value(variables);
        const bool holds = c.sensor->evaluate(io, std::span<const double>(args, n));
        if (holds == c.negate)
            return false;
    }
    return true;
}

PriorityController::Outcome PriorityController::startCustom(int behaviour, const std::vector<Operand>& args, RobotIO& io,
                                                            const double* variables, double dt)
{
    CustomBehaviour* custom = m_custom[static_cast<size_t>(behaviour)].get();
    const std::vector<Operand>& source = args.empty() ? m_program->behaviours[static_cast<size_t>(behaviour)].arguments : args;
    m_runningArgs.clear();
    for (const Operand& op : source)
        m_runningArgs.push_back(op.value(variables));
    if (!custom)
        return Outcome::Completed;
    custom->start();
    CustomContext context{io, VariableView(std::span<const double>(variables, m_program->variableNames.size()), &m_program->variableNames), dt};
    if (custom->run(context, m_runningArgs) == CustomBehaviour::Status::Running) {
        m_runningCustom = behaviour;
        return Outcome::Suspended;
    }
    return Outcome::Completed;
}

PriorityController::Outcome PriorityController::runFrames(RobotIO& io, const double* variables, double dt)
{
    while (!m_stack.empty()) {
        Frame& frame = m_stack.back();
        const CompiledBehaviour& b = m_program->behaviours[static_cast<size_t>(frame.behaviour)];
        if (frame.nextCall >= static_cast<int>(b.calls.size())) {
            m_stack.pop_back();
            continue;
        }
        const CompiledCall& call = b.calls[static_cast<size_t>(frame.nextCall++)];
        switch (call.kind) {
        case CompiledCall::Kind::Procedure:
            m_stack.push_back(Frame{call.target, 0});
            break;
        case CompiledCall::Kind::Custom:
            if (startCustom(call.target, call.args, io, variables, dt) == Outcome::Suspended)
                return Outcome::Suspended;
            break;
        case CompiledCall::Kind::Builtin: {
            loadArgs(call.args, variables);
            const double* a = m_argBuffer.data();
            switch (call.action) {
            case BuiltinAction::Move:
                io.setMotion(a[0], a[1]);
                break;
            case BuiltinAction::Gripper:
                io.setGripper(std::lround(a[0]) != 0);
                break;
            case BuiltinAction::Stop:
                io.setMotion(0, 0);
                m_stopped = true;
                break;
            case BuiltinAction::Wait:
            case BuiltinAction::RandomWait: {
                double duration = a[0];
                if (call.action == BuiltinAction::RandomWait) {
                    const double lo = std::min(a[0], a[1]);
                    const double hi = std::max(a[0], a[1]);
                    duration = m_random.uniform(lo, hi);
                }
                if (!(duration > 0)) // also catches NaN
                    break;
                io.setMotion(0, 0);
                m_waitUntil = io.simTime() + duration;
                return Outcome::Suspended;
            }
            }
            break;
        }
        }
    }
    return Outcome::Completed;
}

void PriorityController::cycle(RobotIO& io, const double* variables, double dt)
{
    if (m_finished)
        return;
    const RobotSpec* spec = m_robot >= 0 && m_robot < m_program->robots.size() ? &m_program->robots[m_robot] : nullptr;
    if (spec && ((spec->maxCycles > 0 && m_cycles >= spec->maxCycles) || (spec->timeout > 0 && io.simTime() >= spec->timeout))) {
        m_finished = true;
        m_active = -1;
        m_arbitrated = false;
        io.setMotion(0, 0);
        return;
    }
    ++m_cycles;
    m_arbitrated = false;
    m_contributions.clear();

    // A behaviour that suspended arbitration (wait, random_wait, running custom code) keeps control.
    if (m_holder >= 0) {
        m_active = m_holder;
        ++m_counts[static_cast<size_t>(m_holder)];
        if (m_waitUntil >= 0) {
            // Compare with half a step of slack so a wait of k steps ends after exactly k cycles.
            if (io.simTime() + 0.5 * dt < m_waitUntil)
                return;
            m_waitUntil = -1;
        } else if (m_runningCustom >= 0) {
            CustomContext context{io, VariableView(std::span<const double>(variables, m_program->variableNames.size()), &m_program->variableNames), dt};
            CustomBehaviour* custom = m_custom[static_cast<size_t>(m_runningCustom)].get();
            if (custom->run(context, m_runningArgs) == CustomBehaviour::Status::Running)
                return;
            m_runningCustom = -1;
        }
        if (runFrames(io, variables, dt) == Outcome::Completed)
            m_holder = -1;
        return;
    }

    m_active = -1;
    m_arbitrated = true;
    if (m_program->arbiter == Arbiter::Blend) {
        blend(io, variables, dt);
        return;
    }
    for (int index : m_program->candidates) {
        if (!conditionsHold(index, io, variables))
            continue;
        m_active = index;
        ++m_counts[static_cast<size_t>(index)];
        if (fire(index, io, variables, dt) == Outcome::Suspended)
            m_holder = index;
        return;
    }
    // No candidate fired: the actuators keep their last command (as Player does).
}

PriorityController::Outcome PriorityController::fire(int index, RobotIO& io, const double* variables, double dt)
{
    m_stack.clear();
    m_stopped = false;
    if (m_program->behaviours[static_cast<size_t>(index)].custom)
        return startCustom(index, {}, io, variables, dt);
    m_stack.push_back(Frame{index, 0});
    return runFrames(io, variables, dt);
}

void PriorityController::blend(RobotIO& io, const double* variables, double dt)
{
    // Every candidate whose conditions hold runs, in priority order, against a sink that keeps
    // its move; the robot then gets the weighted mean of the moves. A stop, a wait or custom
    // code that keeps running takes the cycle over exclusively (see docs/behaviours.md).
    m_contributions.clear();
    m_blended = BlendedCommand{};
    BlendSink sink(io);
    double sumWeight = 0, sumSpeed = 0, sumTurn = 0;
    for (int index : m_program->candidates) {
        if (!conditionsHold(index, io, variables))
            continue;
        if (m_active < 0)
            m_active = index;
        ++m_counts[static_cast<size_t>(index)];
        sink.moved = false;
        sink.speed = 0;
        sink.turn = 0;
        const Outcome outcome = fire(index, sink, variables, dt);
        const double w = m_program->behaviours[static_cast<size_t>(index)].weight.value(variables);
        Contribution c{index, w > 0 ? w : 0.0, sink.moved, sink.speed, sink.turn};
        m_contributions.push_back(c);
        if (outcome == Outcome::Suspended || m_stopped) {
            if (outcome == Outcome::Suspended)
                m_holder = index;
            m_active = index;
            m_blended = BlendedCommand{sink.moved, sink.speed, sink.turn, index};
            if (sink.moved)
                io.setMotion(sink.speed, sink.turn);
            return;
        }
        if (c.moved && c.weight > 0) {
            sumWeight += c.weight;
            sumSpeed += c.weight * c.speed;
            sumTurn += c.weight * c.turn;
        }
    }
    if (sumWeight > 0) {
        m_blended = BlendedCommand{true, sumSpeed / sumWeight, sumTurn / sumWeight, -1};
        io.setMotion(m_blended.speed, m_blended.turn);
    }
    // Otherwise nothing moved: the actuators keep their last command, as under priority.
}

} // namespace bebal
