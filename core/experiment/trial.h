#pragma once

#include "core/control/prioritycontroller.h"
#include "core/sim/scene.h"

#include <atomic>
#include <functional>
#include <memory>
#include <vector>

namespace bebal {

class Program;
class SimWorldReader;
class TrialRobotIO;
struct TrialFunctionInfo;
class World;
class WorldReader;

/// Everything a trial needs that does not change between trials: shared read-only by every
/// trial on every thread.
struct TrialSetup {
    std::shared_ptr<const Scene> scene; ///< the world, shared read-only
    std::shared_ptr<const Program> program; ///< the compiled controller, shared read-only
    std::vector<int> robotOfController; ///< program robot i → scene robot index
    std::vector<int> zoneMap;           ///< program zone i → scene zone index
    double interval = 0.1;              ///< seconds per step (SIM_INTERVAL_SIM or the world's)
    double maxSimTime = 0;              ///< seconds, 0 = until every controller finished (see runLength())
};

/// The metrics of SPEC §4, as the fitness and abort expressions read them.
struct TrialMetrics {
    double maximalRuntime = 0; ///< MAXIMAL_RUNTIME: the trial's time limit, s
    double actualRuntime = 0;  ///< ACTUAL_RUNTIME: simulated time when it ended, s
    int robots = 0;            ///< NR_OF_ROBOTS (controlled robots)
    int blocksDropped = 0;     ///< NR_OF_BLOCKS_DROPPED
    int blocksHeld = 0;        ///< BLOCKS_HELD
    double distance = 0;       ///< DISTANCE_TRAVELLED, summed over robots, m
    int collisions = 0;        ///< COLLISIONS, summed over robots
    bool gripperHolding = false; ///< GRIPPER_HOLDING: any robot holds something

    static constexpr int kCount = 9; ///< the number of metrics (FitnessExpression::metricNames())
    /// Writes the kCount values in FitnessExpression::metricNames() order (no allocation).
    void writeValues(double* out) const;
};

/// One run of a world with one controller per robot, stepped on the caller's thread.
/// Each control cycle: every controller reads its robot's sensors and commands it, then the
/// world advances one step. Owns its world; shares only the read-only setup.
class Trial {
public:
    /// `variables` are the values of Program::variableNames (the GA's genes applied). `seed`
    /// drives sensor noise and random_wait.
    Trial(std::shared_ptr<const TrialSetup> setup, std::vector<double> variables, std::uint64_t seed);
    ~Trial();

    /// One control cycle and one physics step. Returns false once the trial is over (time
    /// limit, or every controller finished); then it does nothing.
    bool step();
    /// Steps until over or `abort` returns true (checked after every step). `afterStep`, if
    /// given, sees the trial after every step, the last one included (movement logs). Returns
    /// the metrics.
    TrialMetrics run(const std::function<bool(const TrialMetrics&)>& abort = {},
                     const std::function<void(const Trial&)>& afterStep = {});

    /// The metrics so far (SPEC §4).
    [[nodiscard]] TrialMetrics metrics() const;
    /// True once step() found the trial over (time limit, or every controller finished).
    [[nodiscard]] bool over() const { return m_over; }
    /// The trial's world.
    [[nodiscard]] World& world() { return *m_world; }
    /// The trial's world (read access: robots, objects, zones).
    [[nodiscard]] const World& world() const { return *m_world; }
    /// The setup the trial runs.
    [[nodiscard]] const TrialSetup& setup() const { return *m_setup; }
    /// The number of controllers (controlled robots).
    [[nodiscard]] int controllerCount() const { return static_cast<int>(m_controllers.size()); }
    /// Controller `i` (Program::robots order).
    [[nodiscard]] const PriorityController& controller(int i) const { return m_controllers[static_cast<size_t>(i)]; }
    /// Live variables (the studio edits them while the trial runs; same thread only).
    [[nodiscard]] std::vector<double>& variables() { return m_variables; }
    /// The trial's variable values (Program::variableNames order).
    [[nodiscard]] const std::vector<double>& variables() const { return m_variables; }

    /// Hot swap (the studio's live edits): takes `compiled`'s program, controller → robot
    /// mapping and zone map, and replaces every controller by a fresh one on the new program,
    /// while the world keeps running (poses, blocks, gripper state, time and metrics kept).
    /// Variable values are carried over by name; variables new to the program start at its
    /// .var values. Robots that lose their controller are stopped. The scene, interval and
    /// time limit stay this trial's own. `compiled` must belong to the same world (e.g.
    /// compileSetup() with this trial's scene): its robot indices must exist in it. The new
    /// controllers are seeded from the trial's seed and the number of swaps so far, so the
    /// same swaps at the same steps give the same run. Exceptions from custom behaviours'
    /// constructors propagate (the trial is then unchanged).
    void setProgram(const TrialSetup& compiled);
    /// The world as plugins read it (robot and object poses, zones, blocks, per-robot metrics).
    [[nodiscard]] const WorldReader& worldReader() const;
    /// Evaluates a plugin's fitness function or abort condition on the trial as it is now, with
    /// the trial's own generator for plugins (seeded from the trial's seed). Exceptions from the
    /// function propagate (the evaluator fails the trial).
    [[nodiscard]] double trialValue(const TrialFunctionInfo& function);

    /// How many times setProgram() replaced the program.
    [[nodiscard]] int programChanges() const { return m_programChanges; }

    /// The controller whose control cycle is running (0-based, Program robot order), or -1
    /// between cycles (physics, metrics). Any thread may read it while the trial runs on its
    /// own: a watchdog names the robot stuck in a custom behaviour that never returns.
    [[nodiscard]] int controllerInCycle() const { return m_inCycle.load(std::memory_order_relaxed); }
    /// Simulated time at the start of the current step, s; readable from any thread like controllerInCycle().
    [[nodiscard]] double stepStartTime() const { return m_stepStart.load(std::memory_order_relaxed); }

private:
    std::shared_ptr<const TrialSetup> m_setup;
    std::vector<double> m_variables;
    std::unique_ptr<World> m_world;
    std::vector<PriorityController> m_controllers;
    std::unique_ptr<SimWorldReader> m_reader;
    /// One per controller when the registry has plugins (their sensors read the world); else empty
    /// and the controllers get the simulator's robots directly.
    std::vector<TrialRobotIO> m_robotIOs;
    Random m_functionRandom;
    bool m_over = false;
    std::atomic<int> m_inCycle{-1};
    std::atomic<double> m_stepStart{0};
    std::uint64_t m_seed = 1;
    int m_programChanges = 0;

    void makeRobotIOs();
};

} // namespace bebal
