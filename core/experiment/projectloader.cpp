#include "core/experiment/projectloader.h"

#include "core/control/registry.h"
#include "core/experiment/experimentloader.h"
#include "core/experiment/starterexperiment.h"
#include "core/formats/playerconfig.h"
#include "core/sim/scenebuilder.h"

#include <QDir>
#include <QFileInfo>
#include <QHash>
#include <algorithm>

namespace bebal {

namespace {

QString clean(const QString& path)
{
    return path.isEmpty() ? QString() : QDir::cleanPath(QFileInfo(path).absoluteFilePath());
}

bool sameFile(const QString& a, const QString& b)
{
    if (a.isEmpty() || b.isEmpty())
        return false;
    const QString ca = QFileInfo(a).canonicalFilePath(), cb = QFileInfo(b).canonicalFilePath();
    return !ca.isEmpty() && ca == cb;
}

QStringList filesOf(const QDir& dir, const QString& extension)
{
    QStringList out;
    const QStringList names = dir.entryList({QStringLiteral("*.") + extension}, QDir::Files | QDir::Readable, QDir::Name);
    for (const QString& n : names)
        out << clean(dir.filePath(n));
    return out;
}

/// The file of a kind that belongs with `base`: `base.ext`, else the only one, else one named
/// after the folder. Empty if there is none; an error message if several could be meant.
std::expected<QString, QString> pick(const QDir& dir, const QString& extension, const QString& base)
{
    const QString byBase = dir.filePath(base + u'.' + extension);
    if (QFileInfo(byBase).isFile())
        return clean(byBase);
    const QStringList all = filesOf(dir, extension);
    if (all.isEmpty())
        return QString();
    if (all.size() == 1)
        return all.first();
    const QString byFolder = dir.filePath(dir.dirName() + u'.' + extension);
    if (QFileInfo(byFolder).isFile())
        return clean(byFolder);
    QStringList names;
    for (const QString& f : all)
        names << QFileInfo(f).fileName();
    return std::unexpected(QStringLiteral("several .%1 files in '%2' (%3): open the one you mean")
                               .arg(extension, QDir::toNativeSeparators(dir.path()), names.join(QStringLiteral(", "))));
}

QString worldOfConfig(const QString& cfg)
{
    auto loaded = PlayerConfig::load(cfg);
    return loaded ? clean(loaded->worldFile()) : QString();
}

std::expected<ProjectFiles, Diagnostics> fromExperiment(const QString& path)
{
    auto exp = ExperimentFile::load(path);
    if (!exp)
        return std::unexpected(exp.error());
    ProjectFiles f;
    f.experiment = clean(path);
    f.folder = QFileInfo(f.experiment).absolutePath();
    if (!exp->world.isEmpty())
        f.world = clean(exp->resolve(exp->world));
    else if (!exp->playerConfig.isEmpty()) {
        f.playerConfig = clean(exp->resolve(exp->playerConfig));
        f.world = worldOfConfig(f.playerConfig);
    }
    f.behaviours = clean(exp->resolve(exp->behavioursFile));
    f.variables = clean(exp->resolve(exp->varFile));
    return f;
}

/// True if the .exp at `exp` names `file` (directly, or as its .cfg's world).
bool experimentNames(const QString& exp, const QString& file)
{
    auto loaded = ExperimentFile::load(exp);
    if (!loaded)
        return false;
    for (const QString& key : {loaded->world, loaded->playerConfig, loaded->behavioursFile, loaded->varFile})
        if (!key.isEmpty() && sameFile(loaded->resolve(key), file))
            return true;
    return !loaded->playerConfig.isEmpty() && sameFile(worldOfConfig(loaded->resolve(loaded->playerConfig)), file);
}

std::expected<ProjectFiles, Diagnostics> byName(const QString& folder, const QString& base, const QString& opened)
{
    const QDir dir(folder);
    const QString ext = QFileInfo(opened).suffix().toLower();
    QHash<QString, QString> several; // kind → "several files" message
    auto find = [&](const QString& extension) -> QString {
        if (ext == extension)
            return clean(opened);
        auto found = pick(dir, extension, base);
        if (!found) {
            several.insert(extension, found.error());
            return QString();
        }
        return *found;
    };
    ProjectFiles f;
    f.folder = clean(folder);
    f.behaviours = find(QStringLiteral("xml"));
    f.variables = find(QStringLiteral("var"));
    f.playerConfig = find(QStringLiteral("cfg"));
    f.world = find(QStringLiteral("world"));
    // Several worlds and nothing to choose by: the first in name order (the Project dock lists
    // the others). Several configs and none chosen: the world is simulated without one.
    if (several.contains(QStringLiteral("world")) && f.playerConfig.isEmpty())
        f.world = filesOf(dir, QStringLiteral("world")).value(0);
    if (!f.playerConfig.isEmpty()) {
        const QString cfgWorld = worldOfConfig(f.playerConfig);
        if (ext == QStringLiteral("world") && !sameFile(cfgWorld, f.world))
            f.playerConfig.clear(); // the user opened a world this config does not simulate
        else if (!cfgWorld.isEmpty())
            f.world = cfgWorld;
    }
    const bool hasWorld = !f.world.isEmpty() || !f.playerConfig.isEmpty();
    if (f.behaviours.isEmpty() && hasWorld && ext != QStringLiteral("var")) {
        // No behaviours file (or several, and none named like the world or the folder): the
        // world opens with a new controller.
        f.variables.clear();
        return f;
    }
    const QString where = QDir::toNativeSeparators(f.folder);
    const QString subject = opened.isEmpty() ? folder : opened;
    Diagnostics errors;
    for (const QString& kind : {QStringLiteral("xml"), QStringLiteral("var")})
        if (several.contains(kind))
            errors << makeError(folder, 0, 0, several.value(kind));
    if (f.behaviours.isEmpty() && errors.isEmpty())
        errors << makeError(subject, 0, 0,
                            QStringLiteral("no behaviours file (.xml) in '%1': add one, or open an .exp that names it").arg(where));
    if (!hasWorld && errors.isEmpty())
        errors << makeError(subject, 0, 0,
                            QStringLiteral("no world (.world or Player .cfg) in '%1': add one, or open an .exp that names it").arg(where));
    if (!errors.isEmpty())
        return std::unexpected(errors);
    return f;
}

/// A base name for a new controller's files in `folder`: `base`, else `base-2`, `base-3` …,
/// the first for which none of .exp, .xml and .var exists.
QString freeBaseName(const QDir& folder, const QString& base)
{
    for (int i = 1;; ++i) {
        const QString name = i == 1 ? base : QStringLiteral("%1-%2").arg(base).arg(i);
        static const QStringList kinds = {QStringLiteral(".exp"), QStringLiteral(".xml"), QStringLiteral(".var")};
        const bool taken = std::any_of(kinds.begin(), kinds.end(), [&](const QString& ext) { return QFileInfo::exists(folder.filePath(name + ext)); });
        if (!taken)
            return name;
    }
}

} // namespace

ProjectLoader::ProjectLoader(std::shared_ptr<const Registry> registry) : m_registry(std::move(registry)) {}

std::expected<ProjectFiles, Diagnostics> ProjectLoader::locate(const QString& path) const
{
    const QFileInfo fi(path);
    if (path.isEmpty() || !fi.exists())
        return std::unexpected(Diagnostics{makeError(path, 0, 0, QStringLiteral("no such file or folder"))});
    if (fi.isDir()) {
        const QDir dir(fi.absoluteFilePath());
        // Several experiments: the one named after the folder, else the first in name order.
        const QStringList experiments = filesOf(dir, QStringLiteral("exp"));
        if (!experiments.isEmpty()) {
            const QString byFolder = clean(dir.filePath(dir.dirName() + QStringLiteral(".exp")));
            return fromExperiment(experiments.contains(byFolder) ? byFolder : experiments.first());
        }
        return byName(dir.absolutePath(), dir.dirName(), QString());
    }
    const QString ext = fi.suffix().toLower();
    if (ext == QStringLiteral("exp"))
        return fromExperiment(fi.absoluteFilePath());
    static const QStringList kinds = {QStringLiteral("xml"), QStringLiteral("var"), QStringLiteral("world"), QStringLiteral("cfg")};
    if (!kinds.contains(ext))
        return std::unexpected(Diagnostics{makeError(path, 0, 0,
            QStringLiteral("cannot open a '.%1' file: open an experiment folder or an .exp, .xml, .var, .world or .cfg file").arg(fi.suffix()))});
    const QDir dir = fi.absoluteDir();
    for (const QString& exp : filesOf(dir, QStringLiteral("exp")))
        if (experimentNames(exp, fi.absoluteFilePath()))
            return fromExperiment(exp);
    return byName(dir.absolutePath(), fi.completeBaseName(), fi.absoluteFilePath());
}

std::expected<Project, Diagnostics> ProjectLoader::load(const ProjectFiles& files) const
{
    if (files.isNew())
        return loadNew(files, ControllerChoice{});
    Project p;
    p.files = files;
    RunFiles run;
    run.world = files.world;
    run.playerConfig = files.playerConfig;
    run.behaviours = files.behaviours;
    run.variables = files.variables;
    if (files.experiment.isEmpty()) {
        auto loaded = loadRun(run, m_registry);
        if (!loaded)
            return std::unexpected(loaded.error());
        p.run = std::move(*loaded);
        p.notices = p.run.warnings;
        return p;
    }

    auto full = loadExperiment(files.experiment, m_registry);
    if (full) {
        p.experiment = full->settings;
        p.run = std::move(full->run);
        p.notices = full->notices;
        p.evolvable = true;
    } else {
        // An experiment whose GA part is incomplete can still be watched and edited: the run's
        // own files must load, the rest becomes warnings.
        auto exp = ExperimentFile::load(files.experiment);
        if (!exp)
            return std::unexpected(exp.error());
        if (files.behaviours.isEmpty() || (files.world.isEmpty() && files.playerConfig.isEmpty()))
            return std::unexpected(full.error());
        auto loaded = loadRun(run, m_registry);
        if (!loaded)
            return std::unexpected(loaded.error());
        p.experiment = *exp;
        p.run = std::move(*loaded);
        p.notices = exp->notices();
        p.notices << p.run.warnings;
        p.notices << makeWarning(files.experiment, 0, 0, QStringLiteral("the experiment can be watched but not evolved until this is fixed:"));
        for (Diagnostic d : full.error()) {
            if (d.severity == Diagnostic::Severity::Error)
                d.severity = Diagnostic::Severity::Warning;
            p.notices << d;
        }
        if (exp->simIntervalSim)
            p.run.setup->interval = *exp->simIntervalSim / 1000.0;
        if (exp->maxSimTime)
            p.run.setup->maxSimTime = *exp->maxSimTime;
    }
    if (p.experiment->simIntervalReal)
        p.intervalReal = *p.experiment->simIntervalReal / 1000.0;
    p.seed = p.experiment->seed;
    return p;
}

std::expected<Project, Diagnostics> ProjectLoader::loadNew(const ProjectFiles& given, const ControllerChoice& choice) const
{
    ProjectFiles files;
    files.playerConfig = clean(given.playerConfig);
    files.world = clean(given.world);
    std::optional<PlayerConfig> cfg;
    if (!files.playerConfig.isEmpty()) {
        auto loaded = PlayerConfig::load(files.playerConfig);
        if (!loaded)
            return std::unexpected(loaded.error());
        cfg = std::move(*loaded);
        files.world = clean(cfg->worldFile());
    }
    if (files.world.isEmpty())
        return std::unexpected(Diagnostics{makeError(given.folder, 0, 0, QStringLiteral("no world (.world or Player .cfg) to make a controller for"))});
    const QString source = files.playerConfig.isEmpty() ? files.world : files.playerConfig;
    files.folder = given.folder.isEmpty() ? QFileInfo(source).absolutePath() : clean(given.folder);

    Project p;
    p.files = files;
    p.starter = choice;
    auto scene = SceneBuilder::load(files.world, &p.run.warnings);
    if (!scene)
        return std::unexpected(scene.error());
    p.run.binding.scene = std::make_shared<const Scene>(std::move(*scene));
    p.run.binding.playerConfig = cfg;
    p.run.binding.worldPath = files.world;

    // The names Save suggests: the world's, in its folder, unless those files exist already.
    const QDir folder(files.folder);
    const QString base = freeBaseName(folder, QFileInfo(source).completeBaseName());
    const StarterFiles suggested = StarterExperiment::filesFor(files.folder, base, source);
    p.suggestedExperiment = suggested.experiment;
    auto controller = ControllerTemplate::generate(*p.run.binding.scene, choice, cfg ? &*cfg : nullptr, suggested.behaviours, suggested.variables);
    if (!controller)
        return std::unexpected(controller.error());
    auto experiment = StarterExperiment::experiment(*controller, suggested, GaSettings{});
    if (!experiment)
        return std::unexpected(experiment.error());
    auto setup = compileSetup(controller->behaviours, &controller->variables, p.run.binding, m_registry, &p.run.warnings);
    if (!setup)
        return std::unexpected(setup.error());
    p.run.setup = std::move(*setup);
    if (experiment->maxSimTime)
        p.run.setup->maxSimTime = *experiment->maxSimTime;
    p.run.document = std::move(controller->behaviours);
    p.run.variables = std::move(controller->variables);
    p.experiment = std::move(*experiment);
    p.notices = p.run.warnings;
    p.evolvable = true;
    p.seed = p.experiment->seed;
    return p;
}

std::expected<Project, Diagnostics> ProjectLoader::open(const QString& path) const
{
    auto files = locate(path);
    if (!files)
        return std::unexpected(files.error());
    return load(*files);
}

} // namespace bebal
