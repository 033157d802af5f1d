#include "core/experiment/setup.h"

#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/control/validator.h"
#include "core/experiment/devicecheck.h"
#include "core/experiment/startposes.h"
#include "core/formats/nearestname.h"
#include "core/formats/worldfile.h"
#include "core/sim/scenebuilder.h"

#include <algorithm>

namespace bebal {

std::expected<LoadedRun, Diagnostics> loadRun(const RunFiles& files, std::shared_ptr<const Registry> registry)
{
    Diagnostics errors;
    LoadedRun run;
    QString worldPath = files.world;
    if (!files.playerConfig.isEmpty()) {
        auto loaded = PlayerConfig::load(files.playerConfig);
        if (!loaded)
            return std::unexpected(loaded.error());
        run.binding.playerConfig = *loaded;
        if (worldPath.isEmpty())
            worldPath = run.binding.playerConfig->worldFile();
    }
    if (worldPath.isEmpty())
        return std::unexpected(Diagnostics{makeError(files.behaviours, 0, 0, QStringLiteral("no world: give a .world file or a Player .cfg"))});

    if (!files.playerConfig.isEmpty())
        run.inputFiles << files.playerConfig;
    run.inputFiles << worldPath;
    // Parsed here rather than through SceneBuilder::load() to learn which files it includes.
    std::expected<Scene, Diagnostics> scene = std::unexpected(Diagnostics{});
    if (auto world = WorldFile::load(worldPath)) {
        run.inputFiles << world->includedFiles();
        scene = SceneBuilder::build(*world, &run.warnings);
        if (scene)
            run.warnings << checkStartPoses(*scene, &*world);
    } else {
        scene = std::unexpected(world.error());
    }
    if (!scene) {
        errors << scene.error();
    } else {
        for (const BitmapSpec& b : scene->bitmaps)
            if (!run.inputFiles.contains(b.path))
                run.inputFiles << b.path;
        if (run.binding.playerConfig)
            applyPlayerConfig(*scene, *run.binding.playerConfig, run.warnings);
    }
    run.inputFiles << files.behaviours;
    if (!files.variables.isEmpty())
        run.inputFiles << files.variables;
    if (!files.variables.isEmpty()) {
        auto vars = VarFile::load(files.variables);
        if (!vars)
            errors << vars.error();
        else
            run.variables = *vars;
    }
    auto doc = BehaviourDocument::load(files.behaviours);
    if (!doc)
        errors << doc.error();
    if (!errors.isEmpty())
        return std::unexpected(errors);
    run.document = *doc;
    run.binding.scene = std::make_shared<const Scene>(std::move(*scene));
    run.binding.worldPath = worldPath;

    auto setup = compileSetup(run.document, &run.variables, run.binding, std::move(registry), &run.warnings);
    if (!setup)
        return std::unexpected(setup.error());
    run.setup = std::move(*setup);
    return run;
}

namespace {

/// " (its robots: a, b, c; did you mean 'a'?)", at most kShown names.
QString robotsHint(const QString& name, const QStringList& robots)
{
    constexpr qsizetype kShown = 12;
    if (robots.isEmpty())
        return QStringLiteral(" (it has no robots: add a position model, e.g. pioneer2dx ( name \"%1\" ))").arg(name);
    QStringList shown = robots.mid(0, kShown);
    QString list = shown.join(QStringLiteral(", "));
    if (robots.size() > kShown)
        list += QStringLiteral(" and %1 more").arg(robots.size() - kShown);
    const QString nearest = nearestName(name, robots);
    return QStringLiteral(" (its robots: %1%2)").arg(list, nearest.isEmpty() ? QString() : QStringLiteral("; did you mean '%1'?").arg(nearest));
}

} // namespace

void bindRobots(const BehaviourDocument& document, const RunBinding& binding, TrialSetup& setup, Diagnostics& errors,
                Diagnostics& warnings)
{
    const Scene& scene = *binding.scene;
    QStringList sceneRobots;
    for (const RobotSpecScene& r : scene.robots)
        sceneRobots << r.name;
    std::vector<bool> controlled(static_cast<size_t>(scene.robots.size()), false);
    const PlayerConfig* cfg = binding.playerConfig ? &*binding.playerConfig : nullptr;
    for (const RobotDecl& r : document.robots) {
        QString model = r.name;
        bool ok = false;
        const int port = r.port.trimmed().toInt(&ok);
        if (cfg && ok) {
            const QStringList onPort = cfg->positionModels(port);
            if (onPort.contains(r.name))
                model = r.name;
            else if (!onPort.isEmpty())
                model = onPort.first();
            else if (scene.robotIndex(r.name) < 0) {
                QStringList ports;
                for (int p : cfg->ports())
                    ports << QStringLiteral("%1 (%2)").arg(p).arg(cfg->positionModels(p).join(QStringLiteral(", ")));
                errors << makeError(document.fileName(), r.pos.line, r.pos.column,
                                    QStringLiteral("robot '%1': no driver in '%2' provides position2d on port %3, and the world '%4' "
                                                   "has no robot of that name%5")
                                        .arg(r.name, cfg->fileName()).arg(port).arg(binding.worldPath,
                                             ports.isEmpty() ? QStringLiteral(" (the .cfg provides no position2d at all)")
                                                             : QStringLiteral(" (position2d ports: %1)").arg(ports.join(QStringLiteral("; ")))));
                continue;
            }
        }
        const int index = scene.robotIndex(model);
        if (index < 0) {
            const QString via = model == r.name ? QString() : QStringLiteral(" (the model of port %1 in '%2')").arg(port).arg(cfg->fileName());
            errors << makeError(document.fileName(), r.pos.line, r.pos.column,
                                QStringLiteral("robot '%1'%2 is not in the world '%3'%4").arg(model, via, binding.worldPath, robotsHint(model, sceneRobots)));
            continue;
        }
        if (controlled[static_cast<size_t>(index)]) {
            errors << makeError(document.fileName(), r.pos.line, r.pos.column, QStringLiteral("robot '%1' is controlled twice").arg(model));
            continue;
        }
        controlled[static_cast<size_t>(index)] = true;
        setup.robotOfController.push_back(index);
    }
    for (int i = 0; i < scene.robots.size(); ++i)
        if (!controlled[static_cast<size_t>(i)])
            warnings << makeWarning(scene.robots[i].file, scene.robots[i].line, 0,
                                    QStringLiteral("robot '%1' is not listed in '%2': it stays uncontrolled").arg(scene.robots[i].name, document.fileName()));
}

void limitToProvided(RobotSpecScene& r, const PlayerConfig& config, Diagnostics* warnings)
{
    // A driver may name the robot by its name or by the name Stage gives it.
    QStringList provided = config.interfacesOf(r.name);
    if (r.stageName != r.name)
        provided << config.interfacesOf(r.stageName);
    if (provided.isEmpty())
        return;
    auto limit = [&](bool& present, const QString& device, const QStringList& interfaces) {
        if (!present || std::any_of(interfaces.begin(), interfaces.end(), [&](const QString& i) { return provided.contains(i); }))
            return;
        present = false;
        if (warnings)
            *warnings << makeWarning(r.file, r.line, 0,
                                     QStringLiteral("robot '%1' has a %2 in the world, but '%3' provides no %4 for it: the %2 is off, as under Player")
                                         .arg(r.name, device, config.fileName(), interfaces.join(QStringLiteral(" or "))));
    };
    limit(r.sonar.present, QStringLiteral("sonar"), {QStringLiteral("sonar"), QStringLiteral("ranger")});
    limit(r.laser.present, QStringLiteral("laser"), {QStringLiteral("laser"), QStringLiteral("ranger")});
    limit(r.camera.present, QStringLiteral("camera"), {QStringLiteral("blobfinder")});
    limit(r.gripper.present, QStringLiteral("gripper"), {QStringLiteral("gripper")});
}

void applyPlayerConfig(Scene& scene, const PlayerConfig& config, Diagnostics& warnings)
{
    for (RobotSpecScene& r : scene.robots)
        limitToProvided(r, config, &warnings);
}

std::expected<std::shared_ptr<TrialSetup>, Diagnostics>
compileSetup(const BehaviourDocument& document, const VarFile* variables, const RunBinding& binding,
             std::shared_ptr<const Registry> registry, Diagnostics* warnings)
{
    Q_ASSERT(binding.scene);
    const Scene& scene = *binding.scene;
    Diagnostics found;
    Validator::Options options;
    options.zonesKnown = true;
    for (const ZoneSpec& z : scene.zones)
        options.zones << z.name.toUpper();
    auto program = Validator(std::move(registry), options).compile(document, variables, &found);
    if (!program)
        return std::unexpected(program.error());

    Diagnostics errors;
    auto setup = std::make_shared<TrialSetup>();
    setup->scene = binding.scene;
    setup->program = *program;
    setup->interval = scene.intervalSim;
    setup->maxSimTime = scene.quitTime;
    bindRobots(document, binding, *setup, errors, found);
    for (const QString& zone : setup->program->zoneNames)
        setup->zoneMap.push_back(scene.zoneIndex(zone));
    errors << checkDevices(document, *setup->program->registry, scene, setup->robotOfController);
    if (!errors.isEmpty())
        return std::unexpected(errors);
    if (warnings)
        *warnings << found;
    return setup;
}

} // namespace bebal
