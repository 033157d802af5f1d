#include "core/control/prioritycontroller.h"

#include "core/control/program.h"
#include "core/control/robotio.h"

#include <cmath>

namespace bebal {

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
}

PriorityController::~PriorityController() = default;
PriorityController::PriorityController(PriorityController&&) noexcept = default;
PriorityController& PriorityController::operator=(PriorityController&&) noexcept = default;

QString PriorityController::activeBehaviourName() const
{
    return m_active < 0 ? QString() : m_program->behaviours[static_cast<size_t>(m_active)].name;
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
    for (int index : m_program->candidates) {
        if (!conditionsHold(index, io, variables))
            continue;
        m_active = index;
        ++m_counts[static_cast<size_t>(index)];
        m_stack.clear();
        const CompiledBehaviour& b = m_program->behaviours[static_cast<size_t>(index)];
        Outcome outcome = Outcome::Completed;
        if (b.custom)
            outcome = startCustom(index, {}, io, variables, dt);
        else {
            m_stack.push_back(Frame{index, 0});
            outcome = runFrames(io, variables, dt);
        }
        if (outcome == Outcome::Suspended)
            m_holder = index;
        return;
    }
    // No candidate fired: the actuators keep their last command (as Player does).
}

} // namespace bebal
