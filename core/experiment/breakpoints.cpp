#include "core/experiment/breakpoints.h"

#include "core/control/program.h"
#include "core/experiment/livetrace.h"
#include "core/experiment/trial.h"
#include "core/sim/simrobot.h"
#include "core/sim/world.h"

#include <algorithm>

namespace bebal {

std::expected<FitnessExpression, Diagnostic> BreakpointChecker::compileExpression(const QString& text, const QStringList& variables)
{
    QStringList names = FitnessExpression::metricNames();
    names << variables;
    return FitnessExpression::compile(text, names, QString(), 1, 1);
}

void BreakpointChecker::set(const QList<Breakpoint>& breakpoints, const Trial* trial)
{
    m_specs = breakpoints;
    m_compiled.clear();
    m_compiled.resize(static_cast<size_t>(m_specs.size()));
    m_program = trial ? trial->setup().program : nullptr;
    m_active = 0;
    for (qsizetype i = 0; i < m_specs.size(); ++i) {
        const Breakpoint& b = m_specs[i];
        if (!b.enabled || !m_program)
            continue;
        if (b.kind == Breakpoint::Kind::Expression) {
            auto e = compileExpression(b.expression, m_program->variableNames);
            if (!e)
                continue;
            m_compiled[static_cast<size_t>(i)].expression.emplace(std::move(*e));
        } else if (m_program->behaviourIndex(b.behaviour) < 0) {
            continue;
        }
        ++m_active;
    }
    if (trial)
        arm(*trial);
}

void BreakpointChecker::arm(const Trial& trial)
{
    if (trial.setup().program != m_program) {
        set(QList<Breakpoint>(m_specs), &trial); // a program swap: the expressions read other variables
        return;
    }
    const World& world = trial.world();
    m_collisions.resize(static_cast<size_t>(world.robotCount()));
    m_held.resize(static_cast<size_t>(world.robotCount()));
    for (int r = 0; r < world.robotCount(); ++r) {
        m_collisions[static_cast<size_t>(r)] = world.robot(r).collisions();
        m_held[static_cast<size_t>(r)] = world.robot(r).held();
    }
    // At time 0 nothing has run: the state is "nothing holds" except for expressions.
    const bool started = world.steps() > 0;
    for (size_t i = 0; i < m_compiled.size(); ++i) {
        Compiled& c = m_compiled[i];
        c.state.assign(static_cast<size_t>(trial.controllerCount()), 0);
        c.was = false;
        if (started || c.expression)
            (void)evaluate(trial, i, true, nullptr);
    }
}

bool BreakpointChecker::evaluate(const Trial& trial, size_t i, bool update, int* robot)
{
    const Breakpoint& b = m_specs[static_cast<qsizetype>(i)];
    Compiled& c = m_compiled[i];
    if (!b.enabled)
        return false;
    if (b.kind == Breakpoint::Kind::Expression) {
        if (!c.expression)
            return false;
        writeExpressionValues(trial.metrics(), trial.variables(), m_values);
        const bool now = c.expression->holds(m_values);
        const bool became = now && !c.was;
        if (update)
            c.was = now;
        return became;
    }
    const Program& program = *trial.setup().program;
    const int watched = program.behaviourIndex(b.behaviour);
    if (watched < 0)
        return false;
    // Priority rank of every candidate, for "the arbiter checked it and it failed".
    const auto rankOf = [&program](int behaviour) {
        const auto at = std::find(program.candidates.begin(), program.candidates.end(), behaviour);
        return at == program.candidates.end() ? static_cast<int>(program.candidates.size()) : static_cast<int>(at - program.candidates.begin());
    };
    const int watchedRank = rankOf(watched);
    bool became = false;
    for (int k = 0; k < trial.controllerCount(); ++k) {
        const int scene = trial.setup().robotOfController[static_cast<size_t>(k)];
        if (b.robot >= 0 && scene != b.robot)
            continue;
        const PriorityController& controller = trial.controller(k);
        const int active = controller.activeBehaviour();
        signed char now = 0;
        if (b.kind == Breakpoint::Kind::BehaviourFires) {
            now = active == watched ? 1 : 0;
        } else {
            const auto previous = static_cast<size_t>(k) < c.state.size() ? c.state[static_cast<size_t>(k)] : 0;
            if (controller.arbitrated() && active == watched)
                now = 1;
            else if (controller.arbitrated() && (active < 0 || rankOf(active) > watchedRank))
                now = 0;
            else
                now = previous; // not checked in this cycle: what the arbiter last found
        }
        if (static_cast<size_t>(k) >= c.state.size())
            c.state.resize(static_cast<size_t>(k) + 1, 0);
        const bool edge = now && !c.state[static_cast<size_t>(k)];
        if (update)
            c.state[static_cast<size_t>(k)] = now;
        if (edge && !became) {
            became = true;
            if (robot)
                *robot = scene;
        }
    }
    return became;
}

std::optional<BreakpointHit> BreakpointChecker::check(const Trial& trial)
{
    if (m_specs.isEmpty())
        return std::nullopt;
    if (trial.setup().program != m_program)
        set(QList<Breakpoint>(m_specs), &trial); // edges count from this cycle on
    std::optional<BreakpointHit> hit;
    for (size_t i = 0; i < m_compiled.size(); ++i) {
        int robot = -1;
        // Every breakpoint updates its state, so the next cycle's edges are right for all of them.
        if (evaluate(trial, i, true, &robot) && !hit)
            hit = BreakpointHit{static_cast<int>(i), robot, trial.world().steps(), trial.world().time()};
    }
    const World& world = trial.world();
    const auto robots = static_cast<size_t>(world.robotCount());
    m_collisions.resize(robots, 0);
    m_held.resize(robots, -1);
    int changed = -1;
    for (size_t r = 0; r < robots; ++r) {
        const SimRobot& robot = world.robot(static_cast<int>(r));
        if (changed < 0 && (robot.collisions() != m_collisions[r] || robot.held() != m_held[r]))
            changed = static_cast<int>(r);
        m_collisions[r] = robot.collisions();
        m_held[r] = robot.held();
    }
    if (hit && hit->robot < 0 && m_specs[hit->index].kind == Breakpoint::Kind::Expression)
        hit->robot = changed;
    return hit;
}

} // namespace bebal
