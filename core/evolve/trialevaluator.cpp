#include "core/evolve/trialevaluator.h"

#include "core/control/program.h"
#include "core/control/registry.h"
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

Evaluation TrialEvaluator::evaluate(std::span<const double> genes, std::uint64_t seed, TrialMetrics* metricsOut,
                                    const std::function<void(const Trial&)>& afterStep) const
{
    Trial trial(m_setup, variablesFor(genes), seed);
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
    const TrialMetrics m = trial.run(stop, afterStep);
    if (metricsOut)
        *metricsOut = m;
    Evaluation e;
    e.simTime = m.actualRuntime;
    if (m_fitness) {
        e.fitness = m_fitness(m, trial.variables());
    } else {
        FitnessExpression f = m_fitnessExpression->clone();
        fill(m);
        e.fitness = f.evaluate(values);
    }
    if (!std::isfinite(e.fitness) || e.fitness < 0) {
        e.failed = true;
        e.failure = QStringLiteral("fitness is %1").arg(e.fitness);
    }
    return e;
}

} // namespace bebal
