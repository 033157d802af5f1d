#include "app/cli/commands.h"
#include "app/cli/console.h"
#include "app/cli/options.h"
#include "app/cli/pluginoption.h"
#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/control/registrymarkdown.h"
#include "core/control/validator.h"
#include "core/evolve/trialevaluator.h"
#include "core/formats/behaviourdocument.h"
#include "core/formats/experimentfile.h"
#include "core/formats/nearestname.h"
#include "core/formats/playerconfig.h"
#include "core/formats/varfile.h"
#include "core/formats/worldfile.h"
#include "core/experiment/startposes.h"
#include "core/sim/scenebuilder.h"
#include "core/sim/scenesummary.h"

#include <QDir>
#include <QFileInfo>
#include <optional>

namespace bebal::cli {

namespace {

const char* kSynopsis = R"(usage: bebal validate FILE…
       bebal validate --list [--markdown]

Checks each file and prints every problem as file:line:column: message.
  .xml  behaviours: resolved against the .var files given on the same command line,
        otherwise against the .var of the same name beside it
  .var  variables
  .exp  experiment: also checks the behaviours and variables files it names, its genes and
        FITNESS/ABORT, exactly as bebal evolve loads them; every error is reported
  .world  a Stage world (2.x to 4.x), with its includes and bitmaps: prints what it holds
  .cfg  a Player config and the world it names: which robot each port drives, and the
        devices the config provides)";
const char* kFooter = "exit codes: 0 all files valid (warnings allowed), 2 errors found or bad usage";

struct Result {
    Diagnostics diagnostics;
    QString summary;
    QStringList details; ///< printed under the summary
};

std::optional<VarFile> loadVars(const QString& path, Diagnostics* sink)
{
    auto vars = VarFile::load(path);
    if (!vars) {
        *sink << vars.error();
        return std::nullopt;
    }
    return *vars;
}

Result checkXml(const QString& path, const VarFile* vars, const std::shared_ptr<const Registry>& registry)
{
    Result r;
    auto doc = BehaviourDocument::load(path);
    if (!doc) {
        r.diagnostics = doc.error();
        return r;
    }
    Validator validator(registry);
    r.diagnostics = validator.check(*doc, vars);
    r.summary = QStringLiteral("%1: %2 robot(s), %3 behaviour(s)").arg(path).arg(doc->robots.size()).arg(doc->behaviours.size());
    return r;
}

Result checkExp(const QString& path, const std::shared_ptr<const Registry>& registry)
{
    // Exactly what `bebal evolve` loads: the files it names, the world, robots and zones, the
    // genes, the time limit and the FITNESS / ABORT expressions.
    Result r;
    auto loaded = loadExperiment(path, registry);
    if (!loaded) {
        r.diagnostics = loaded.error();
        return r;
    }
    r.diagnostics = loaded->notices;
    const ExperimentFile& exp = loaded->settings;
    const QString structure = exp.structureGeneCount() > 0
        ? QStringLiteral(" + %1 structure gene(s) (%2 order, %3 switch)").arg(exp.structureGeneCount()).arg(exp.orderGenes.size()).arg(exp.switchGenes.size())
        : QString();
    r.summary = QStringLiteral("%1: %2 gene(s)%3, population %4, %5 generation(s)")
                    .arg(path).arg(exp.genes.size()).arg(structure).arg(exp.populationSize).arg(exp.generations);
    return r;
}

/// The scene of a world file, with the warnings of bebal run: the builder's and robots that start inside an obstacle.
std::expected<Scene, Diagnostics> loadWorld(const QString& path, Diagnostics* warnings)
{
    auto world = WorldFile::load(path);
    if (!world)
        return std::unexpected(world.error());
    auto scene = SceneBuilder::build(*world, warnings);
    if (scene)
        *warnings << checkStartPoses(*scene, &*world);
    return scene;
}

Result checkWorld(const QString& path)
{
    Result r;
    Diagnostics warnings;
    auto scene = loadWorld(path, &warnings);
    r.diagnostics = warnings;
    if (!scene) {
        r.diagnostics << scene.error();
        return r;
    }
    QStringList lines = describeScene(*scene, path);
    r.summary = lines.takeFirst();
    r.details = lines;
    return r;
}

Result checkCfg(const QString& path)
{
    Result r;
    auto cfg = PlayerConfig::load(path);
    if (!cfg) {
        r.diagnostics = cfg.error();
        return r;
    }
    r.diagnostics = cfg->warnings();
    Diagnostics warnings;
    auto scene = loadWorld(cfg->worldFile(), &warnings);
    r.diagnostics << warnings;
    if (!scene) {
        r.diagnostics << scene.error();
        return r;
    }
    applyPlayerConfig(*scene, *cfg, r.diagnostics);
    // Every model a driver names must be in the world (Player would stop with "no model").
    QStringList known;
    for (const RobotSpecScene& robot : scene->robots)
        known << robot.name << robot.stageName;
    for (const ObjectSpec& o : scene->objects)
        known << o.name;
    for (const BitmapSpec& b : scene->bitmaps)
        known << b.model;
    for (const ZoneSpec& z : scene->zones)
        known << z.name;
    QStringList robots;
    for (const RobotSpecScene& robot : scene->robots)
        robots << robot.name;
    for (const PlayerConfig::Driver& d : cfg->drivers())
        if (!d.model.isEmpty() && !known.contains(d.model))
            r.diagnostics << makeError(d.file, d.line, d.column,
                                       QStringLiteral("driver for model '%1': the world '%2' has no such model%3")
                                           .arg(d.model, cfg->worldFileAsWritten(),
                                                robots.isEmpty() ? QString() : didYouMean(d.model, known)));
    QStringList lines = describeScene(*scene, cfg->worldFile());
    r.summary = QStringLiteral("%1: world %2, %3 port(s) with a robot").arg(path, cfg->worldFileAsWritten()).arg(cfg->ports().size());
    for (int port : cfg->ports())
        for (const QString& model : cfg->positionModels(port))
            r.details << QStringLiteral("  port %1 drives %2 (provides %3)").arg(port).arg(model, cfg->interfacesOf(model).join(QStringLiteral(", ")));
    r.details << lines;
    return r;
}

} // namespace

int validateCommand(const QStringList& args)
{
    QStringList paths;
    bool list = false, markdown = false;
    QStringList plugins;
    Options options(u"validate"_qs, QString::fromUtf8(kSynopsis), QString::fromUtf8(kFooter));
    options.flag(u"--list"_qs, u"every sensor, behaviour and constant the controller language knows"_qs, &list)
        .flag(u"--markdown"_qs, u"with --list: as the Markdown tables of docs/behaviours.md"_qs, &markdown)
        .positionals(&paths);
    addPluginOption(options, &plugins);
    if (args.isEmpty()) {
        err(options.help());
        return kExitBadInput;
    }
    if (const auto exit = options.parse(args))
        return *exit;
    // The .exp files' PLUGINS are loaded for every file checked (and listed by --list).
    QList<PluginRequest> experimentPlugins;
    for (const QString& path : std::as_const(paths))
        if (QFileInfo(path).suffix().toLower() == QStringLiteral("exp"))
            experimentPlugins << PluginLoader::requestsFromFile(path);
    const std::shared_ptr<Registry> registry = registryForCommand(plugins, experimentPlugins);
    if (!registry)
        return kExitBadInput;
    if (list) {
        out(markdown ? registryMarkdown(*registry) : registry->describe());
        return kExitOk;
    }
    if (paths.isEmpty())
        return options.fail(u"need files to check, or --list (see bebal validate --help)"_qs);

    Diagnostics all;
    QStringList summaries;
    // Variables given on the command line resolve every .xml given with them.
    std::optional<VarFile> sharedVars;
    for (const QString& path : std::as_const(paths)) {
        if (QFileInfo(path).suffix().toLower() != QStringLiteral("var"))
            continue;
        Diagnostics d;
        auto vars = loadVars(path, &d);
        all << d;
        if (vars) {
            summaries << QStringLiteral("ok: %1: %2 variable(s)").arg(path).arg(vars->names().size());
            if (!sharedVars)
                sharedVars = std::move(vars);
            else
                for (const QString& n : vars->names())
                    if (!sharedVars->contains(n))
                        sharedVars->setValue(n, *vars->value(n));
        }
    }
    for (const QString& path : std::as_const(paths)) {
        const QString suffix = QFileInfo(path).suffix().toLower();
        Result r;
        if (suffix == QStringLiteral("var")) {
            continue;
        } else if (suffix == QStringLiteral("xml")) {
            std::optional<VarFile> beside;
            const VarFile* vars = sharedVars ? &*sharedVars : nullptr;
            if (!vars) {
                const QFileInfo info(path);
                const QString besidePath = info.dir().filePath(info.completeBaseName() + QStringLiteral(".var"));
                if (QFileInfo::exists(besidePath)) {
                    beside = loadVars(besidePath, &r.diagnostics);
                    vars = beside ? &*beside : nullptr;
                }
            }
            const Result x = checkXml(path, vars, registry);
            r.diagnostics << x.diagnostics;
            r.summary = x.summary;
        } else if (suffix == QStringLiteral("exp")) {
            r = checkExp(path, registry);
        } else if (suffix == QStringLiteral("world") || suffix == QStringLiteral("inc")) {
            r = checkWorld(path);
        } else if (suffix == QStringLiteral("cfg")) {
            r = checkCfg(path);
        } else {
            r.diagnostics << makeError(path, 0, 0, QStringLiteral("unknown file type '.%1': expected .xml, .var, .exp, .world or .cfg").arg(suffix));
        }
        all << r.diagnostics;
        if (!hasErrors(r.diagnostics) && !r.summary.isEmpty()) {
            summaries << QStringLiteral("ok: ") + r.summary;
            summaries << r.details;
        }
    }
    printDiagnostics(all);
    if (hasErrors(all))
        return kExitBadInput;
    for (const QString& s : summaries)
        out(s);
    return kExitOk;
}

} // namespace bebal::cli
