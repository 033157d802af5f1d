#include "core/experiment/experimentloader.h"

#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/experiment/fitnessexpression.h"
#include "core/experiment/trialfunctionvalues.h"
#include "core/experiment/project.h"
#include "core/experiment/runlength.h"
#include "core/formats/behaviourdocument.h"
#include "core/formats/varfile.h"

#include <QDir>
#include <QFileInfo>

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

namespace {

/// The plugins PLUGINS names must be in the registry the run is compiled with: the caller loads
/// them first (PluginLoader::requestsFrom()), as every bebal command and the studio do.
void checkPluginsLoaded(const ExperimentFile& exp, const Registry* registry, Diagnostics& errors)
{
    for (const ExperimentFile::ListedFile& plugin : exp.pluginFiles()) {
        if (registry && !registry->loadedPlugin(plugin.path).isEmpty())
            continue;
        const QFileInfo info(plugin.path);
        errors << makeError(exp.fileName(), plugin.line, plugin.column,
                            info.exists() ? QStringLiteral("PLUGINS names %1, which is not loaded: load the experiment's plugins before "
                                                           "the experiment (PluginLoader::requestsFrom(); bebal and the studio do)")
                                                .arg(QDir::toNativeSeparators(plugin.path))
                                          : QStringLiteral("PLUGINS names %1: no such file (paths are relative to the .exp's folder)")
                                                .arg(QDir::toNativeSeparators(plugin.path)));
    }
}

/// The keys every experiment needs, however its run is loaded: GENES, and FITNESS unless the
/// caller brings a FitnessFunction.
void checkEvolutionKeys(const ExperimentFile& exp, ExperimentLoadOptions options, Diagnostics& errors)
{
    if (exp.genes.isEmpty())
        errors << makeError(exp.fileName(), exp.lineOf(QStringLiteral("GENES")), 0,
                            QStringLiteral("GENES is not set: list the variables to evolve, separated by ':' (in the studio, tick "
                                           "them in the Variables table)"));
    if (exp.fitness.isEmpty() && !options.fitnessInCode)
        errors << makeError(exp.fileName(), 0, 0,
                            QStringLiteral("no fitness: add a FITNESS line, e.g. 'FITNESS NR_OF_BLOCKS_DROPPED * 100' (the thesis set its "
                                           "fitness in C++; a program can still pass a FitnessFunction to TrialEvaluator::create)"));
}

/// The part every loadExperiment() shares once the run is loaded (e.run.setup set) or failed to
/// (null, its errors in `errors`): the genes against the variables (the run's, else the .var
/// alone), the timing, FITNESS and ABORT compiled so that their errors come at load time.
std::expected<LoadedExperiment, Diagnostics> finishExperiment(LoadedExperiment e, const std::optional<VarFile>& variables,
                                                              const QStringList& variableNames, Diagnostics errors)
{
    const ExperimentFile& exp = e.settings;
    if (variables)
        errors << exp.checkGenes(*variables);
    if (e.run.setup) {
        for (const QString& gene : exp.genes)
            e.geneVariables.push_back(e.run.setup->program->variableIndex(gene));
        for (const Diagnostic& d : applyExperimentTiming(exp, *e.run.setup))
            (d.severity == Diagnostic::Severity::Error ? errors : e.notices) << d;
    }
    QStringList names = FitnessExpression::metricNames();
    names << variableNames;
    // Plugins' fitness functions and abort conditions (the registry the run was compiled with).
    if (e.run.setup && e.run.setup->program->registry)
        names << TrialFunctionValues::names(*e.run.setup->program->registry);
    for (const QString& key : {QStringLiteral("FITNESS"), QStringLiteral("ABORT")}) {
        const QString text = key == QStringLiteral("FITNESS") ? exp.fitness : exp.abort;
        if (text.isEmpty())
            continue;
        auto compiled = FitnessExpression::compile(text, names, exp.fileName(), exp.lineOf(key), exp.valueColumnOf(key));
        if (!compiled)
            errors << compiled.error();
    }
    if (!errors.isEmpty())
        return std::unexpected(errors);
    return e;
}

} // namespace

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
    LoadedExperiment e;
    e.notices = experiment.notices();
    e.settings = std::move(experiment);
    const ExperimentFile& exp = e.settings;
    Diagnostics errors;
    auto missing = [&](const QString& key, const QString& what) {
        errors << makeError(expPath, 0, 0, QStringLiteral("%1 is not set: %2").arg(key, what));
    };
    RunFiles files;
    if (!exp.world.isEmpty())
        files.world = exp.resolve(exp.world);
    else if (!exp.playerConfig.isEmpty())
        files.playerConfig = exp.resolve(exp.playerConfig);
    else
        errors << makeError(expPath, 0, 0, QStringLiteral("neither WORLD nor PLAYER_CONFIG is set: the experiment has nothing to simulate "
                                                          "(add e.g. WORLD arena.world)"));
    if (exp.behavioursFile.isEmpty())
        missing(QStringLiteral("BEHAVIOURS-FILE (or RULES-FILE)"), QStringLiteral("name the controller's .xml"));
    if (exp.varFile.isEmpty())
        missing(QStringLiteral("VAR-FILE"), QStringLiteral("name the .var that holds the genes"));
    checkEvolutionKeys(exp, options, errors);
    checkPluginsLoaded(exp, registry.get(), errors);
    if (!exp.behavioursFile.isEmpty())
        files.behaviours = exp.resolve(exp.behavioursFile);
    if (!exp.varFile.isEmpty())
        files.variables = exp.resolve(exp.varFile);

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
    return finishExperiment(std::move(e), variables, variableNames, std::move(errors));
}

std::expected<LoadedExperiment, Diagnostics>
loadExperiment(const ExperimentFile& experiment, const BehaviourDocument& behaviours, const VarFile& variables, const RunBinding& binding,
               const QStringList& inputFiles, std::shared_ptr<const Registry> registry, ExperimentLoadOptions options)
{
    LoadedExperiment e;
    e.settings = experiment;
    e.notices = experiment.notices();
    Diagnostics errors;
    checkEvolutionKeys(experiment, options, errors);
    checkPluginsLoaded(experiment, registry.get(), errors);
    e.run.document = behaviours;
    e.run.variables = variables;
    e.run.binding = binding;
    e.run.inputFiles = inputFiles;
    QStringList variableNames = variables.names();
    // The same compilation as loadRun()'s, against the world already loaded.
    auto setup = compileSetup(e.run.document, &e.run.variables, binding, std::move(registry), &e.run.warnings);
    if (setup) {
        e.run.setup = std::move(*setup);
        e.notices << e.run.warnings;
        variableNames = e.run.setup->program->variableNames;
    } else {
        errors << setup.error();
    }
    return finishExperiment(std::move(e), variables, variableNames, std::move(errors));
}

std::expected<LoadedExperiment, Diagnostics> experimentFromDocuments(const Project& project, const BehaviourDocument& behaviours,
                                                                    const VarFile& variables, const ExperimentFile& experiment,
                                                                    std::shared_ptr<const Registry> registry)
{
    if (!project.run.setup || !project.run.setup->scene)
        return std::unexpected(Diagnostics{makeError(experiment.fileName(), 0, 0, QStringLiteral("the project has no world: open an experiment first"))});
    // The world the project loaded: its scene as it stands, its .cfg (for robots bound by port).
    RunBinding binding = project.run.binding;
    binding.scene = project.run.setup->scene;
    return loadExperiment(experiment, behaviours, variables, binding, project.run.inputFiles, std::move(registry));
}

} // namespace bebal
