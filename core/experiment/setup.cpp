#include "core/experiment/setup.h"

#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/control/validator.h"
#include "core/formats/nearestname.h"
#include "core/formats/playerconfig.h"
#include "core/sim/scenebuilder.h"

namespace bebal {

std::expected<LoadedRun, Diagnostics> loadRun(const RunFiles& files, std::shared_ptr<const Registry> registry)
{
    Diagnostics errors;
    LoadedRun run;
    QString worldPath = files.world;
    std::optional<PlayerConfig> cfg;
    if (!files.playerConfig.isEmpty()) {
        auto loaded = PlayerConfig::load(files.playerConfig);
        if (!loaded)
            return std::unexpected(loaded.error());
        cfg = *loaded;
        if (worldPath.isEmpty())
            worldPath = cfg->worldFile();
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

    Validator::Options options;
    options.zonesKnown = true;
    for (const ZoneSpec& z : scene->zones)
        options.zones << z.name.toUpper();
    auto program = Validator(registry, options).compile(run.document, &run.variables, &run.warnings);
    if (!program)
        return std::unexpected(program.error());

    auto setup = std::make_shared<TrialSetup>();
    setup->scene = std::make_shared<const Scene>(*scene);
    setup->program = *program;
    setup->interval = scene->intervalSim;
    setup->maxSimTime = scene->quitTime;
    QStringList sceneRobots;
    for (const RobotSpecScene& r : scene->robots)
        sceneRobots << r.name;
    std::vector<bool> controlled(static_cast<size_t>(scene->robots.size()), false);
    for (const RobotDecl& r : run.document.robots) {
        QString model = r.name;
        if (cfg) {
            bool ok = false;
            const int port = r.port.toInt(&ok);
            const QString byPort = ok ? cfg->modelForPort(port) : QString();
            if (!byPort.isEmpty())
                model = byPort;
        }
        const int index = scene->robotIndex(model);
        if (index < 0) {
            errors << makeError(run.document.fileName(), r.pos.line, r.pos.column,
                                QStringLiteral("robot '%1' is not in the world '%2'%3")
                                    .arg(model, worldPath, sceneRobots.isEmpty() ? QStringLiteral(" (it has no robots)") : didYouMean(model, sceneRobots)));
            continue;
        }
        if (controlled[static_cast<size_t>(index)]) {
            errors << makeError(run.document.fileName(), r.pos.line, r.pos.column,
                                QStringLiteral("robot '%1' is controlled twice").arg(model));
            continue;
        }
        controlled[static_cast<size_t>(index)] = true;
        setup->robotOfController.push_back(index);
    }
    for (int i = 0; i < scene->robots.size(); ++i)
        if (!controlled[static_cast<size_t>(i)])
            run.warnings << makeWarning(scene->robots[i].file, scene->robots[i].line, 0,
                                        QStringLiteral("robot '%1' is not listed in '%2': it stays uncontrolled").arg(scene->robots[i].name, files.behaviours));
    for (const QString& zone : setup->program->zoneNames)
        setup->zoneMap.push_back(scene->zoneIndex(zone));
    if (!errors.isEmpty())
        return std::unexpected(errors);
    run.setup = setup;
    return run;
}

} // namespace bebal
