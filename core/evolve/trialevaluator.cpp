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

Diagnostics applyExperimentTiming(const ExperimentFile& experiment, TrialSetup& setup)
{
    Diagnostics out;
    if (experiment.simIntervalSim)
        setup.interval = *experiment.simIntervalSim / 1000.0;
    const RunLength length = runLength(setup, experiment.maxSimTime, QStringLiteral("MAX_SIM_TIME"), 0);
    setup.maxSimTime = length.seconds;
    const QString& file = experiment.fileName();
    if (!(setup.maxSimTime > 0))
        out << makeError(file, 0, 0, QStringLiteral("no time limit: set MAX_SIM_TIME (seconds), a robot's timeout or the world's quit_time"));
    if (const QString note = length.note(QStringLiteral("each trial")); !note.isEmpty())
        out << Diagnostic{file, experiment.lineOf(QStringLiteral("MAX_SIM_TIME")), 0, note, Diagnostic::Severity::Note};
    return out;
}

std::expected<LoadedExperiment, Diagnostics> loadExperiment(const QString& expPath, std::shared_ptr<const Registry> registry,
                                                            ExperimentLoadOptions options)
{
    auto exp = ExperimentFile::load(expPath);
    if (!exp)
        return std::unexpected(exp.error());
    return loadExperiment(std::move(*exp), std::move(registry), options);
}

std::expected<LoadedExperiment, Diagnostics> loadExperiment(ExperimentFile experiment, std::shared_ptr<const Registry> registry,
                                                            ExperimentLoadOptions options)
{
    const QString expPath = experiment.fileName();
    const ExperimentFile* exp = &experiment;
    LoadedExperiment e;
    e.settings = *exp;
    e.notices = exp->notices();
    Diagnostics errors;
    auto missing = [&](const QString& key, const QString& what) {
        errors << makeError(expPath, 0, 0, QStringLiteral("%1 is not set: %2").arg(key, what));
    };
    RunFiles files;
    if (!exp->world.isEmpty())
        files.world = exp->resolve(exp->world);
    else if (!exp->playerConfig.isEmpty())
        files.playerConfig = exp->resolve(exp->playerConfig);
    else
        errors << makeError(expPath, 0, 0, QStringLiteral("neither WORLD nor PLAYER_CONFIG is set: the experiment has nothing to simulate "
                                                          "(add e.g. WORLD arena.world)"));
    if (exp->behavioursFile.isEmpty())
        missing(QStringLiteral("BEHAVIOURS-FILE (or RULES-FILE)"), QStringLiteral("name the controller's .xml"));
    if (exp->varFile.isEmpty())
        missing(QStringLiteral("VAR-FILE"), QStringLiteral("name the .var that holds the genes"));
    if (exp->genes.isEmpty())
        missing(QStringLiteral("GENES"), QStringLiteral("list the variables to evolve, separated by ':'"));
    if (exp->fitness.isEmpty() && !options.fitnessInCode)
        errors << makeError(expPath, 0, 0,
                            QStringLiteral("no fitness: add a FITNESS line, e.g. 'FITNESS NR_OF_BLOCKS_DROPPED * 100' (the thesis set its "
                                           "fitness in C++; a program can still pass a FitnessFunction to TrialEvaluator::create)"));
    if (!exp->behavioursFile.isEmpty())
        files.behaviours = exp->resolve(exp->behavioursFile);
    if (!exp->varFile.isEmpty())
        files.variables = exp->resolve(exp->varFile);

    // The variables the genes and expressions may name: the run's, or the .var alone when the
    // run cannot be loaded (so that its errors and the genes' are reported together).
    QStringList variableNames;
    std::optional<VarFile> variables;
    const bool runnable = !files.behaviours.isEmpty() && !(files.world.isEmpty() && files.playerConfig.isEmpty());
    if (runnable) {
        auto run = loadRun(files, registry);
        if (run) {
            e.run = std::move(*run);
            e.notices << e.run.warnings;
            variables = e.run.variables;
            variableNames = e.run.setup->program->variableNames;
        } else {
            errors << run.error();
        }
    }
    if (!variables && !files.variables.isEmpty()) {
        if (auto vars = VarFile::load(files.variables)) {
            variables = *vars;
            variableNames = vars->names();
        } else if (!runnable) {
            errors << vars.error(); // loadRun() reports them otherwise
        }
    }
    if (variables)
        errors << exp->checkGenes(*variables);
    if (e.run.setup) {
        for (const QString& gene : exp->genes)
            e.geneVariables.push_back(e.run.setup->program->variableIndex(gene));
        TrialSetup& setup = *e.run.setup;
        for (const Diagnostic& d : applyExperimentTiming(*exp, setup))
            (d.severity == Diagnostic::Severity::Error ? errors : e.notices) << d;
    }
    // Compile the expressions once here so their errors are reported at load time.
    QStringList names = FitnessExpression::metricNames();
    names << variableNames;
    for (const QString& key : {QStringLiteral("FITNESS"), QStringLiteral("ABORT")}) {
        const QString text = key == QStringLiteral("FITNESS") ? exp->fitness : exp->abort;
        if (text.isEmpty())
            continue;
        auto compiled = FitnessExpression::compile(text, names, expPath, exp->lineOf(key), exp->valueColumnOf(key));
        if (!compiled)
            errors << compiled.error();
    }
    if (!errors.isEmpty())
        return std::unexpected(errors);
    return e;
}

std::expected<std::shared_ptr<TrialEvaluator>, Diagnostics>
TrialEvaluator::create(const LoadedExperiment& experiment, FitnessFunction fitness, AbortFunction abort)
{
    std::shared_ptr<TrialEvaluator> e(new TrialEvaluator());
    e->m_setup = experiment.run.setup;
    e->m_geneVariables = experiment.geneVariables;
    e->m_baseValues = experiment.run.setup->program->variableValues;
    e->m_fitness = std::move(fitness);
    e->m_abort = std::move(abort);
    QStringList names = FitnessExpression::metricNames();
    names << experiment.run.setup->program->variableNames;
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
    }
    if (!e->m_abort && !exp.abort.isEmpty()) {
        auto a = FitnessExpression::compile(exp.abort, names, exp.fileName(), exp.lineOf(QStringLiteral("ABORT")),
                                            std::max(1, exp.valueColumnOf(QStringLiteral("ABORT"))));
        if (!a)
            return std::unexpected(Diagnostics{a.error()});
        e->m_abortExpression = std::make_unique<FitnessExpression>(std::move(*a));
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
    Trial trial(m_setup, variablesFor(genes), seed);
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
    std::vector<double> values(metricCount + trial.variables().size());
    auto fill = [&](const TrialMetrics& m) {
        m.writeValues(values.data());
        std::copy(trial.variables().begin(), trial.variables().end(), values.begin() + static_cast<std::ptrdiff_t>(metricCount));
    };
    std::function<bool(const TrialMetrics&)> stop;
    if (m_abort)
        stop = [&](const TrialMetrics& m) { return m_abort(m, trial.variables()); };
    else if (abortExpr)
        stop = [&](const TrialMetrics& m) {
            fill(m);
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
        fill(m);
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
