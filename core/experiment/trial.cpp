#include "core/experiment/trial.h"

#include "core/control/custombehaviour.h"
#include "core/control/program.h"
#include "core/experiment/trialrobotio.h"
#include "core/sim/simrobot.h"
#include "core/sim/simworldreader.h"
#include "core/sim/world.h"

#include <algorithm>

namespace bebal {

void TrialMetrics::writeValues(double* out) const
{
    const double v[kCount] = {maximalRuntime, actualRuntime, actualRuntime, double(robots), double(blocksDropped),
                              double(blocksHeld), distance, double(collisions), gripperHolding ? 1.0 : 0.0};
    std::copy(v, v + kCount, out);
}

Trial::Trial(std::shared_ptr<const TrialSetup> setup, std::vector<double> variables, std::uint64_t seed)
    : m_setup(std::move(setup)), m_variables(std::move(variables)), m_functionRandom(Random::mix(seed, 0xF17)), m_seed(seed)
{
    m_world = std::make_unique<World>(*m_setup->scene, seed);
    m_world->setInterval(m_setup->interval);
    m_reader = std::make_unique<SimWorldReader>(*m_world, m_setup->robotOfController);
    m_controllers.reserve(m_setup->robotOfController.size());
    for (size_t i = 0; i < m_setup->robotOfController.size(); ++i) {
        m_controllers.emplace_back(m_setup->program, static_cast<int>(i), Random::mix(seed, 0xC0, i));
        m_world->robot(m_setup->robotOfController[i]).setZoneMap(m_setup->zoneMap);
    }
    const auto names = static_cast<size_t>(m_setup->program->variableNames.size());
    if (m_variables.size() < names)
        m_variables.resize(names, 0);
    makeRobotIOs();
}

Trial::~Trial() = default;

void Trial::makeRobotIOs()
{
    m_robotIOs.clear();
    const Registry* registry = m_setup->program->registry.get();
    if (!registry || !registry->extended())
        return;
    m_robotIOs.reserve(m_setup->robotOfController.size());
    for (size_t i = 0; i < m_setup->robotOfController.size(); ++i) {
        const int r = m_setup->robotOfController[i];
        m_robotIOs.emplace_back(m_world->robot(r), *m_reader, r,
                                Random::mix(m_seed, 0x9106, i, static_cast<std::uint64_t>(m_programChanges)));
    }
}

const WorldReader& Trial::worldReader() const
{
    return *m_reader;
}

double Trial::trialValue(const TrialFunctionInfo& function)
{
    const VariableView variables(m_variables, &m_setup->program->variableNames);
    const TrialContext context{*m_reader, variables, m_functionRandom};
    return function.evaluate(context);
}

void Trial::setProgram(const TrialSetup& compiled)
{
    Q_ASSERT(compiled.program);
    const int robots = m_world->robotCount();
    for (int r : compiled.robotOfController)
        Q_ASSERT(r >= 0 && r < robots);
    const int changes = m_programChanges + 1;
    // Build everything first: a custom behaviour's constructor may throw, and then nothing changed.
    std::vector<PriorityController> controllers;
    controllers.reserve(compiled.robotOfController.size());
    for (size_t i = 0; i < compiled.robotOfController.size(); ++i)
        controllers.emplace_back(compiled.program, static_cast<int>(i), Random::mix(m_seed, 0xC0, i, static_cast<std::uint64_t>(changes)));

    const Program& before = *m_setup->program;
    const Program& after = *compiled.program;
    std::vector<double> values = after.variableValues;
    values.resize(static_cast<size_t>(after.variableNames.size()), 0);
    for (qsizetype i = 0; i < after.variableNames.size(); ++i) {
        const int old = before.variableIndex(after.variableNames[i]);
        if (old >= 0 && static_cast<size_t>(old) < m_variables.size())
            values[static_cast<size_t>(i)] = m_variables[static_cast<size_t>(old)];
    }

    std::vector<bool> stillControlled(static_cast<size_t>(robots), false);
    for (int r : compiled.robotOfController)
        stillControlled[static_cast<size_t>(r)] = true;
    for (int r : m_setup->robotOfController)
        if (!stillControlled[static_cast<size_t>(r)])
            m_world->robot(r).setMotion(0, 0);

    auto setup = std::make_shared<TrialSetup>(*m_setup);
    setup->program = compiled.program;
    setup->robotOfController = compiled.robotOfController;
    setup->zoneMap = compiled.zoneMap;
    m_setup = std::move(setup);
    m_variables = std::move(values);
    m_controllers = std::move(controllers);
    for (int r : m_setup->robotOfController)
        m_world->robot(r).setZoneMap(m_setup->zoneMap);
    m_programChanges = changes;
    m_reader->setControlled(m_setup->robotOfController);
    makeRobotIOs();
}

bool Trial::step()
{
    if (m_over)
        return false;
    const double dt = m_world->interval();
    bool anyRunning = m_controllers.empty();
    m_stepStart.store(m_world->time(), std::memory_order_relaxed);
    for (size_t i = 0; i < m_controllers.size(); ++i) {
        PriorityController& c = m_controllers[i];
        m_inCycle.store(static_cast<int>(i), std::memory_order_relaxed);
        RobotIO& io = m_robotIOs.empty() ? static_cast<RobotIO&>(m_world->robot(m_setup->robotOfController[i])) : m_robotIOs[i];
        c.cycle(io, m_variables.data(), dt);
        anyRunning = anyRunning || !c.finished();
    }
    m_inCycle.store(-1, std::memory_order_relaxed);
    m_world->step();
    // Compare with half a step of slack: 900 s at 0.1 s is exactly 9000 steps.
    if (!anyRunning || (m_setup->maxSimTime > 0 && m_world->time() + 0.5 * dt >= m_setup->maxSimTime))
        m_over = true;
    return !m_over;
}

TrialMetrics Trial::run(const std::function<bool(const TrialMetrics&)>& abort, const std::function<void(const Trial&)>& afterStep)
{
    for (bool more = !m_over; more;) {
        more = step();
        if (afterStep)
            afterStep(*this);
        if (more && abort && abort(metrics()))
            break;
    }
    m_over = true;
    return metrics();
}

TrialMetrics Trial::metrics() const
{
    TrialMetrics m;
    m.maximalRuntime = m_setup->maxSimTime;
    m.actualRuntime = m_world->time();
    m.robots = static_cast<int>(m_controllers.size());
    m.blocksDropped = m_world->blocksDropped();
    m.blocksHeld = m_world->blocksHeld();
    for (int r : m_setup->robotOfController) {
        const SimRobot& robot = m_world->robot(r);
        m.distance += robot.distance();
        m.collisions += robot.collisions();
        m.gripperHolding = m.gripperHolding || robot.held() >= 0;
    }
    return m;
}

} // namespace bebal
