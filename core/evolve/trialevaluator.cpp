#include "core/evolve/trialevaluator.h"

#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/experiment/fitnessbreakdown.h"
#include "core/experiment/fitnessexpression.h"
#include "core/experiment/runlength.h"
#include "core/experiment/trial.h"
#include "core/formats/nearestname.h"
#include "core/formats/varfile.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace bebal {

std::expected<std::shared_ptr<TrialEvaluator>, Diagnostics>
TrialEvaluator::create(const LoadedExperiment& experiment, FitnessFunction fitness, AbortFunction abort)
{
    std::shared_ptr<TrialEvaluator> e(new TrialEvaluator());
    e->m_setup = experiment.run.setup;
    e->m_geneVariables = experiment.geneVariables;
    e->m_structure = experiment.structure;
    e->m_baseValues = experiment.run.setup->program->variableValues;
    e->m_fitness = std::move(fitness);
    e->m_abort = std::move(abort);
    QStringList names = FitnessExpression::metricNames();
    names << experiment.run.setup->program->variableNames;
    const Registry* registry = experiment.run.setup->program->registry.get();
    const QStringList functions = registry ? TrialFunctionValues::names(*registry) : QStringList();
    names << functions;
    e->m_functionCount = static_cast<std::size_t>(functions.size());
    const ExperimentFile& exp = experiment.settings;
    if (!e->m_fitness) {
        if (exp.fitness.isEmpty())
            return std::unexpected(Diagnostics{makeError(exp.fileName(), 0, 0, QStringLiteral("no fitness: set FITNESS (e.g. 'FITNESS NR_OF_BLOCKS_DROPPED * 100')"))});
        auto f = FitnessExpression::compile(exp.fitness, names, exp.fileName(), exp.lineOf(QStringLiteral("FITNESS")),
                                            std::max(1, exp.valueColumnOf(QStringLiteral("FITNESS"))));
        if (!f)
            return std::unexpected(Diagnostics{f.error()});
        e->m_fitnessExpression = std::make_unique<FitnessExpression>(std::move(*f));
        e->m_breakdown = std::make_unique<FitnessBreakdown>(FitnessBreakdown::of(*e->m_fitnessExpression));
        if (registry)
            e->m_fitnessFunctions = TrialFunctionValues(*registry, e->m_fitnessExpression->usedVariables());
    }
    if (!e->m_abort && !exp.abort.isEmpty()) {
        auto a = FitnessExpression::compile(exp.abort, names, exp.fileName(), exp.lineOf(QStringLiteral("ABORT")),
                                            std::max(1, exp.valueColumnOf(QStringLiteral("ABORT"))));
        if (!a)
            return std::unexpected(Diagnostics{a.error()});
        e->m_abortExpression = std::make_unique<FitnessExpression>(std::move(*a));
        if (registry)
            e->m_abortFunctions = TrialFunctionValues(*registry, e->m_abortExpression->usedVariables());
    }
    return e;
}

TrialEvaluator::~TrialEvaluator() = default;

std::vector<double> TrialEvaluator::variablesFor(std::span<const double> genes) const
{
    std::vector<double> values = m_baseValues;
    for (size_t i = 0; i < genes.size() && i < m_geneVariables.size(); ++i)
        if (m_geneVariables[i] >= 0)
            values[static_cast<size_t>(m_geneVariables[i])] = genes[i];
    return values;
}

std::shared_ptr<const TrialSetup> TrialEvaluator::setupFor(std::span<const double> genes) const
{
    if (m_structure.empty() || genes.size() <= m_geneVariables.size())
        return m_setup;
    auto setup = std::make_shared<TrialSetup>(*m_setup);
    setup->program = m_structure.apply(*m_setup->program, genes.subspan(m_geneVariables.size()));
    return setup;
}

Evaluation TrialEvaluator::evaluate(std::span<const double> genes, std::uint64_t seed) const
{
    return evaluate(genes, seed, nullptr);
}

namespace {

QString seconds(double s) { return QString::number(s, 'f', 1); }

/// "robot 'r1' (behaviour 'hang')" for the controller in its cycle, or "" between cycles.
QString robotInCycle(const Trial& trial)
{
    const int i = trial.controllerInCycle();
    if (i < 0 || i >= trial.controllerCount())
        return {};
    return QStringLiteral("robot '%1'").arg(trial.controller(i).program().robots.value(i).name);
}

/// "NR_OF_BLOCKS_DROPPED = 0, DISTANCE_TRAVELLED = 3.2": the values an expression read.
QString valuesRead(const FitnessExpression& f, std::span<const double> values)
{
    QStringList parts;
    const QStringList used = f.usedVariables();
    const QStringList& names = f.variableNames();
    for (qsizetype i = 0; i < names.size() && static_cast<std::size_t>(i) < values.size(); ++i)
        if (used.contains(names[i]))
            parts << QStringLiteral("%1 = %2").arg(names[i], VarFile::formatNumber(values[static_cast<std::size_t>(i)]));
    return parts.join(QStringLiteral(", "));
}

QString nonFinite(double v) { return std::isnan(v) ? QStringLiteral("nan") : v > 0 ? QStringLiteral("inf") : QStringLiteral("-inf"); }

} // namespace

QString TrialEvaluator::activity(std::uint64_t seed) const
{
    const std::lock_guard lock(m_runningMutex);
    const auto it = m_running.find(seed);
    if (it == m_running.end())
        return {};
    const Trial& trial = *it->second;
    const QString robot = robotInCycle(trial);
    QStringList custom;
    for (const CompiledBehaviour& b : m_setup->program->behaviours)
        if (b.custom)
            custom << QStringLiteral("'%1'").arg(b.name);
    const QString at = QStringLiteral("at %1 s of simulated time").arg(seconds(trial.stepStartTime()));
    if (robot.isEmpty())
        return QStringLiteral("the trial is between control cycles %1 (in the physics step or the metrics)").arg(at);
    if (custom.isEmpty())
        return QStringLiteral("%1 is in its control cycle %2").arg(robot, at);
    return QStringLiteral("%1 is in its control cycle %2: its custom behaviour %3 did not return").arg(robot, at, custom.join(QStringLiteral(" or ")));
}

Evaluation TrialEvaluator::evaluate(std::span<const double> genes, std::uint64_t seed, TrialMetrics* metricsOut,
                                    const std::function<void(const Trial&)>& afterStep) const
{
    Trial trial(setupFor(genes), variablesFor(genes), seed);
    // Registered so that activity() can say where a trial that does not return is stuck.
    struct Registration {
        const TrialEvaluator& e;
        std::unordered_multimap<std::uint64_t, const Trial*>::iterator at;
        Registration(const TrialEvaluator& evaluator, std::uint64_t seed, const Trial* trial) : e(evaluator)
        {
            const std::lock_guard lock(e.m_runningMutex);
            at = e.m_running.emplace(seed, trial);
        }
        ~Registration()
        {
            const std::lock_guard lock(e.m_runningMutex);
            e.m_running.erase(at);
        }
        Registration(const Registration&) = delete;
        Registration& operator=(const Registration&) = delete;
    } registration(*this, seed, &trial);
    constexpr size_t metricCount = TrialMetrics::kCount;
    // Each trial has its own expression instances: muparser binds values by pointer.
    std::optional<FitnessExpression> abortExpr;
    if (m_abortExpression)
        abortExpr.emplace(m_abortExpression->clone());
    std::vector<double> values(metricCount + trial.variables().size() + m_functionCount);
    auto fill = [&](const TrialMetrics& m, const TrialFunctionValues& functions) {
        m.writeValues(values.data());
        std::copy(trial.variables().begin(), trial.variables().end(), values.begin() + static_cast<std::ptrdiff_t>(metricCount));
        // Plugins' functions the expression reads; they may throw (the trial then fails).
        functions.write(trial, std::span<double>(values).subspan(metricCount + trial.variables().size()));
    };
    std::function<bool(const TrialMetrics&)> stop;
    if (m_abort)
        stop = [&](const TrialMetrics& m) { return m_abort(m, trial.variables()); };
    else if (abortExpr)
        stop = [&](const TrialMetrics& m) {
            fill(m, m_abortFunctions);
            return abortExpr->holds(values);
        };
    Evaluation e;
    TrialMetrics m;
    try {
        m = trial.run(stop, afterStep);
    } catch (const std::exception& ex) {
        // A custom behaviour (or a sensor it reads) threw: say which robot and behaviour, and when.
        const QString robot = robotInCycle(trial);
        const int i = trial.controllerInCycle();
        const QString behaviour = robot.isEmpty() ? QString() : trial.controller(i).activeBehaviourName();
        e.failed = true;
        e.failure = QStringLiteral("%1%2 at %3 s of simulated time threw: %4")
                        .arg(robot.isEmpty() ? QStringLiteral("the trial") : robot,
                             behaviour.isEmpty() ? QString() : QStringLiteral(", behaviour '%1',").arg(behaviour),
                             seconds(trial.stepStartTime()), QString::fromLocal8Bit(ex.what()));
        e.simTime = trial.stepStartTime();
        return e;
    }
    if (metricsOut)
        *metricsOut = m;
    e.simTime = m.actualRuntime;
    e.metrics.resize(metricCount);
    m.writeValues(e.metrics.data());
    if (m_fitness) {
        e.fitness = m_fitness(m, trial.variables());
        if (!std::isfinite(e.fitness)) {
            e.failed = true;
            e.failure = QStringLiteral("the fitness function returned %1").arg(nonFinite(e.fitness));
        }
    } else {
        FitnessExpression f = m_fitnessExpression->clone();
        try {
            fill(m, m_fitnessFunctions);
        } catch (const std::exception& ex) {
            e.failed = true;
            e.failure = QStringLiteral("a fitness function of FITNESS '%1' threw: %2").arg(f.expression(), QString::fromLocal8Bit(ex.what()));
            e.fitness = 0;
            return e;
        }
        e.fitness = f.evaluate(values);
        e.terms = m_breakdown->clone().evaluate(values);
        if (!std::isfinite(e.fitness)) {
            e.failed = true;
            const QString read = valuesRead(f, values);
            e.failure = QStringLiteral("FITNESS '%1' is %2%3")
                            .arg(f.expression(), nonFinite(e.fitness), read.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(read));
        }
    }
    if (e.failed)
        e.fitness = 0;
    return e;
}

} // namespace bebal
