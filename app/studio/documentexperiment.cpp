#include "app/studio/documentexperiment.h"

#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/control/validator.h"
#include "core/experiment/devicecheck.h"
#include "core/experiment/fitnessexpression.h"
#include "core/formats/behaviourdocument.h"
#include "core/formats/nearestname.h"
#include "core/formats/playerconfig.h"
#include "core/formats/varfile.h"

namespace bebal {

namespace {

/// 1-based column where `key`'s value starts on line `line` of `text`, 1 if not found.
int valueColumn(const QString& text, int line, const QString& key)
{
    const QStringList lines = text.split(u'\n');
    if (line <= 0 || line > lines.size())
        return 1;
    const QString& l = lines[line - 1];
    qsizetype i = l.indexOf(key);
    if (i < 0)
        return 1;
    i += key.size();
    while (i < l.size() && l[i].isSpace())
        ++i;
    return static_cast<int>(i) + 1;
}

} // namespace

std::expected<LoadedExperiment, Diagnostics> experimentFromDocuments(const Project& project, const BehaviourDocument& behaviours,
                                                                    const VarFile& variables, const ExperimentFile& experiment,
                                                                    std::shared_ptr<const Registry> registry)
{
    const QString expPath = experiment.fileName();
    if (!project.run.setup || !project.run.setup->scene)
        return std::unexpected(Diagnostics{makeError(expPath, 0, 0, QStringLiteral("the project has no world: open an experiment first"))});
    const std::shared_ptr<const Scene> scene = project.run.setup->scene;
    Diagnostics errors;
    if (experiment.genes.isEmpty())
        errors << makeError(expPath, experiment.lineOf(QStringLiteral("GENES")), 0,
                            QStringLiteral("GENES is not set: tick the variables to evolve in the Variables table"));

    LoadedExperiment e;
    e.settings = experiment;
    e.notices = experiment.notices();
    e.run.document = behaviours;
    e.run.variables = variables;
    // The files the project's load read (world, includes, bitmaps …): the run's fingerprint
    // covers them as it does for `bebal evolve`, so either can resume the other's runs.
    e.run.inputFiles = project.run.inputFiles;
    Validator::Options options;
    options.zonesKnown = true;
    for (const ZoneSpec& z : scene->zones)
        options.zones << z.name.toUpper();
    auto program = Validator(registry, options).compile(e.run.document, &e.run.variables, &e.run.warnings);
    if (!program)
        return std::unexpected(program.error());

    auto setup = std::make_shared<TrialSetup>();
    setup->scene = scene;
    setup->program = *program;
    setup->interval = scene->intervalSim;

    // Robots as loadRun() matches them: by name, or by port through the .cfg.
    RunBinding binding = project.run.binding;
    binding.scene = scene;
    bindRobots(e.run.document, binding, *setup, errors, e.run.warnings);
    for (const QString& zone : setup->program->zoneNames)
        setup->zoneMap.push_back(scene->zoneIndex(zone));
    errors << checkDevices(e.run.document, *registry, *scene, setup->robotOfController);

    errors << experiment.checkGenes(e.run.variables);
    for (const QString& gene : experiment.genes)
        e.geneVariables.push_back(setup->program->variableIndex(gene));
    // SIM_INTERVAL_SIM and the trials' length (MAX_SIM_TIME, else the robots' timeout, else quit_time) as loadExperiment() applies them.
    for (const Diagnostic& d : applyExperimentTiming(experiment, *setup))
        (d.severity == Diagnostic::Severity::Error ? errors : e.notices) << d;
    if (experiment.fitness.isEmpty())
        errors << makeError(expPath, 0, 0, QStringLiteral("no fitness: set FITNESS (e.g. 'FITNESS NR_OF_BLOCKS_DROPPED * 100')"));
    QStringList names = FitnessExpression::metricNames();
    names << setup->program->variableNames;
    const QString text = experiment.toText();
    for (const QString& key : {QStringLiteral("FITNESS"), QStringLiteral("ABORT")}) {
        const QString expression = key == QStringLiteral("FITNESS") ? experiment.fitness : experiment.abort;
        if (expression.isEmpty())
            continue;
        const int line = experiment.lineOf(key);
        auto compiled = FitnessExpression::compile(expression, names, expPath, line, valueColumn(text, line, key));
        if (!compiled)
            errors << compiled.error();
    }
    if (!errors.isEmpty())
        return std::unexpected(errors);
    e.notices << e.run.warnings;
    e.run.setup = std::move(setup);
    return e;
}

} // namespace bebal
