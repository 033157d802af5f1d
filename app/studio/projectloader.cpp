#include "app/studio/projectloader.h"

#include "core/control/registry.h"
#include "core/evolve/trialevaluator.h"
#include "core/formats/playerconfig.h"

#include <QDir>
#include <QFileInfo>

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
    Diagnostics errors;
    auto find = [&](const QString& extension) -> QString {
        if (ext == extension)
            return clean(opened);
        auto found = pick(dir, extension, base);
        if (!found) {
            errors << makeError(folder, 0, 0, found.error());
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
    if (!f.playerConfig.isEmpty()) {
        const QString cfgWorld = worldOfConfig(f.playerConfig);
        if (ext == QStringLiteral("world") && !sameFile(cfgWorld, f.world))
            f.playerConfig.clear(); // the user opened a world this config does not simulate
        else if (!cfgWorld.isEmpty())
            f.world = cfgWorld;
    }
    const QString where = QDir::toNativeSeparators(f.folder);
    if (f.behaviours.isEmpty() && errors.isEmpty())
        errors << makeError(opened.isEmpty() ? folder : opened, 0, 0,
                            QStringLiteral("no behaviours file (.xml) in '%1': add one, or open an .exp that names it").arg(where));
    if (f.world.isEmpty() && f.playerConfig.isEmpty() && errors.isEmpty())
        errors << makeError(opened.isEmpty() ? folder : opened, 0, 0,
                            QStringLiteral("no world (.world or Player .cfg) in '%1': add one, or open an .exp that names it").arg(where));
    if (!errors.isEmpty())
        return std::unexpected(errors);
    return f;
}

} // namespace

ProjectLoader::ProjectLoader(std::shared_ptr<const Registry> registry) : m_registry(std::move(registry)) {}

QString ProjectLoader::fileFilter()
{
    return QObject::tr("Bebal projects (*.exp *.xml *.var *.world *.cfg);;Experiments (*.exp);;Behaviours (*.xml);;"
                       "Variables (*.var);;Stage worlds (*.world);;Player configs (*.cfg);;All files (*)");
}

std::expected<ProjectFiles, Diagnostics> ProjectLoader::locate(const QString& path) const
{
    const QFileInfo fi(path);
    if (path.isEmpty() || !fi.exists())
        return std::unexpected(Diagnostics{makeError(path, 0, 0, QStringLiteral("no such file or folder"))});
    if (fi.isDir()) {
        const QDir dir(fi.absoluteFilePath());
        auto exp = pick(dir, QStringLiteral("exp"), dir.dirName());
        if (!exp)
            return std::unexpected(Diagnostics{makeError(path, 0, 0, exp.error())});
        if (!exp->isEmpty())
            return fromExperiment(*exp);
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

std::expected<Project, Diagnostics> ProjectLoader::open(const QString& path) const
{
    auto files = locate(path);
    if (!files)
        return std::unexpected(files.error());
    return load(*files);
}

} // namespace bebal
