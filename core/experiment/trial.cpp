#include "core/experiment/trial.h"

#include "core/control/program.h"
#include "core/sim/simrobot.h"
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
    : m_setup(std::move(setup)), m_variables(std::move(variables))
{
    m_world = std::make_unique<World>(*m_setup->scene, seed);
    m_world->setInterval(m_setup->interval);
    m_controllers.reserve(m_setup->robotOfController.size());
    for (size_t i = 0; i < m_setup->robotOfController.size(); ++i) {
        m_controllers.emplace_back(m_setup->program, static_cast<int>(i), Random::mix(seed, 0xC0, i));
        m_world->robot(m_setup->robotOfController[i]).setZoneMap(m_setup->zoneMap);
    }
    const auto names = static_cast<size_t>(m_setup->program->variableNames.size());
    if (m_variables.size() < names)
        m_variables.resize(names, 0);
}

Trial::~Trial() = default;

bool Trial::step()
{
    if (m_over)
        return false;
    const double dt = m_world->interval();
    bool anyRunning = m_controllers.empty();
    for (size_t i = 0; i < m_controllers.size(); ++i) {
        PriorityController& c = m_controllers[i];
        c.cycle(m_world->robot(m_setup->robotOfController[i]), m_variables.data(), dt);
        anyRunning = anyRunning || !c.finished();
    }
    m_world->step();
    // Compare with half a step of slack: 900 s at 0.1 s is exactly 9000 steps.
    if (!anyRunning || (m_setup->maxSimTime > 0 && m_world->time() + 0.5 * dt >= m_setup->maxSimTime))
        m_over = true;
    return !m_over;
}

TrialMetrics Trial::run(const std::function<bool(const TrialMetrics&)>& abort)
{
    while (step()) {
        if (abort && abort(metrics()))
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
