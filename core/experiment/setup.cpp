#include "core/experiment/setup.h"

#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/control/validator.h"
#include "core/experiment/devicecheck.h"
#include "core/formats/nearestname.h"
#include "core/sim/scenebuilder.h"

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

    auto scene = SceneBuilder::load(worldPath, &run.warnings);
    if (!scene)
        errors << scene.error();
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
    QStringList sceneRobots;
    for (const RobotSpecScene& r : scene.robots)
        sceneRobots << r.name;
    std::vector<bool> controlled(static_cast<size_t>(scene.robots.size()), false);
    for (const RobotDecl& r : document.robots) {
        QString model = r.name;
        if (binding.playerConfig) {
            bool ok = false;
            const int port = r.port.toInt(&ok);
            const QString byPort = ok ? binding.playerConfig->modelForPort(port) : QString();
            if (!byPort.isEmpty())
                model = byPort;
        }
        const int index = scene.robotIndex(model);
        if (index < 0) {
            errors << makeError(document.fileName(), r.pos.line, r.pos.column,
                                QStringLiteral("robot '%1' is not in the world '%2'%3")
                                    .arg(model, binding.worldPath, sceneRobots.isEmpty() ? QStringLiteral(" (it has no robots)") : didYouMean(model, sceneRobots)));
            continue;
        }
        if (controlled[static_cast<size_t>(index)]) {
            errors << makeError(document.fileName(), r.pos.line, r.pos.column,
                                QStringLiteral("robot '%1' is controlled twice").arg(model));
            continue;
        }
        controlled[static_cast<size_t>(index)] = true;
        setup->robotOfController.push_back(index);
    }
    for (int i = 0; i < scene.robots.size(); ++i)
        if (!controlled[static_cast<size_t>(i)])
            found << makeWarning(scene.robots[i].file, scene.robots[i].line, 0,
                                 QStringLiteral("robot '%1' is not listed in '%2': it stays uncontrolled").arg(scene.robots[i].name, document.fileName()));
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
