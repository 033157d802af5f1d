#include "core/experiment/behaviourtimeline.h"

#include "core/control/program.h"
#include "core/experiment/trial.h"
#include "core/sim/world.h"

#include <algorithm>

namespace bebal {

void BehaviourTimeline::reset(int robots)
{
    m_runs.assign(static_cast<size_t>(std::max(0, robots)), {});
    for (auto& row : m_runs)
        row.reserve(kReservePerRobot);
    m_cycles = 0;
}

int BehaviourTimeline::nameId(const Trial& trial, int index)
{
    const Program& program = *trial.setup().program;
    if (m_program != trial.setup().program) {
        m_program = trial.setup().program;
        m_idOfBehaviour.assign(program.behaviours.size(), -1);
    }
    int& id = m_idOfBehaviour[static_cast<size_t>(index)];
    if (id < 0) {
        const QString& name = program.behaviours[static_cast<size_t>(index)].name;
        id = static_cast<int>(m_names.indexOf(name));
        if (id < 0) {
            m_names << name;
            id = static_cast<int>(m_names.size()) - 1;
        }
    }
    return id;
}

void BehaviourTimeline::record(const Trial& trial)
{
    const qint64 cycle = trial.world().steps() - 1;
    if (cycle != m_cycles)
        return; // already recorded (a re-simulation), or a gap the record cannot describe
    const TrialSetup& setup = trial.setup();
    m_controlled.assign(m_runs.size(), 0); // same size every cycle: no allocation
    auto extend = [&](size_t r, BehaviourRun run) {
        std::vector<BehaviourRun>& row = m_runs[r];
        if (row.empty() || row.back().behaviour != run.behaviour || row.back().arbitrated != run.arbitrated)
            row.push_back(run);
    };
    for (int c = 0; c < trial.controllerCount(); ++c) {
        const auto r = static_cast<size_t>(setup.robotOfController[static_cast<size_t>(c)]);
        if (r >= m_runs.size())
            continue;
        m_controlled[r] = 1;
        const PriorityController& controller = trial.controller(c);
        const int active = controller.activeBehaviour();
        extend(r, BehaviourRun{cycle, active < 0 ? -1 : nameId(trial, active), controller.arbitrated()});
    }
    for (size_t r = 0; r < m_runs.size(); ++r)
        if (!m_controlled[r])
            extend(r, BehaviourRun{cycle, -1, false});
    m_cycles = cycle + 1;
}

void BehaviourTimeline::truncate(qint64 cycles)
{
    if (cycles >= m_cycles)
        return;
    cycles = std::max<qint64>(0, cycles);
    for (auto& row : m_runs) {
        const auto cut = std::lower_bound(row.begin(), row.end(), cycles, [](const BehaviourRun& r, qint64 c) { return r.cycle < c; });
        row.erase(cut, row.end());
    }
    m_cycles = cycles;
}

void BehaviourTimeline::append(int robot, const BehaviourRun& run)
{
    if (robot < 0)
        return;
    if (static_cast<size_t>(robot) >= m_runs.size())
        m_runs.resize(static_cast<size_t>(robot) + 1);
    std::vector<BehaviourRun>& row = m_runs[static_cast<size_t>(robot)];
    while (!row.empty() && row.back().cycle >= run.cycle)
        row.pop_back();
    row.push_back(run);
}

int BehaviourTimeline::runIndexAt(int robot, qint64 cycle) const
{
    if (robot < 0 || robot >= robots() || cycle < 0 || cycle >= m_cycles)
        return -1;
    const std::vector<BehaviourRun>& row = m_runs[static_cast<size_t>(robot)];
    const auto after = std::upper_bound(row.begin(), row.end(), cycle, [](qint64 c, const BehaviourRun& r) { return c < r.cycle; });
    if (after == row.begin())
        return -1;
    return static_cast<int>(after - row.begin()) - 1;
}

int BehaviourTimeline::behaviourAt(int robot, qint64 cycle) const
{
    const int i = runIndexAt(robot, cycle);
    return i < 0 ? -1 : m_runs[static_cast<size_t>(robot)][static_cast<size_t>(i)].behaviour;
}

qint64 BehaviourTimeline::runEnd(int robot, int index) const
{
    const std::vector<BehaviourRun>& row = m_runs[static_cast<size_t>(robot)];
    return static_cast<size_t>(index) + 1 < row.size() ? row[static_cast<size_t>(index) + 1].cycle : m_cycles;
}

} // namespace bebal
