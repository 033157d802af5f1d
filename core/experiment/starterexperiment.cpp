#include "core/experiment/starterexperiment.h"

#include "core/formats/playerconfig.h"
#include "core/sim/scenebuilder.h"

#include <QDir>
#include <QFileInfo>
#include "core/formats/textio.h"
#include <algorithm>
#include <optional>

namespace bebal {

namespace {

/// A path as an .exp value: quoted when it has spaces or '#'.
QString pathValue(const QString& path)
{
    const bool quote = path.contains(u'#') || path.startsWith(u'"') || std::any_of(path.begin(), path.end(), [](QChar c) { return c.isSpace(); });
    return quote ? u'"' + path + u'"' : path;
}

QString line(const QString& key, const QString& value)
{
    return key.leftJustified(19) + u' ' + value + u'\n';
}

QString relative(const QDir& dir, const QString& path)
{
    return QDir::fromNativeSeparators(dir.relativeFilePath(path));
}

} // namespace

StarterFiles StarterExperiment::filesFor(const QString& folder, const QString& name, const QString& worldOrConfig)
{
    const QDir dir(QDir::cleanPath(QFileInfo(folder).absoluteFilePath()));
    StarterFiles f;
    f.experiment = dir.filePath(name + QStringLiteral(".exp"));
    f.behaviours = dir.filePath(name + QStringLiteral(".xml"));
    f.variables = dir.filePath(name + QStringLiteral(".var"));
    const QString source = QDir::cleanPath(QFileInfo(worldOrConfig).absoluteFilePath());
    if (QFileInfo(source).suffix().compare(QStringLiteral("cfg"), Qt::CaseInsensitive) == 0)
        f.playerConfig = source;
    else
        f.world = source;
    return f;
}

QString StarterExperiment::text(const StarterController& controller, const StarterFiles& files, const GaSettings& ga)
{
    const QDir dir = QFileInfo(files.experiment).absoluteDir();
    const QString name = QFileInfo(files.experiment).completeBaseName();
    const int population = std::max(2, ga.populationSize);
    const QString source = QFileInfo(files.playerConfig.isEmpty() ? files.world : files.playerConfig).fileName();
    QString t;
    t += QStringLiteral("# An experiment made by Bebal Studio: the \"%1\" starter controller%2 for %3 of %4.\n")
             .arg(ControllerTemplate::title(controller.templateId),
                  controller.sensor.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(controller.sensor),
                  controller.robots.join(QStringLiteral(", ")), source);
    t += QStringLiteral("# GA: the thesis's rates, elitism and tournaments (section 4.11).\n");
    t += line(QStringLiteral("CROSSOVER_RATE"), QStringLiteral("0.8"));
    t += line(QStringLiteral("MUTATION_RATE"), QStringLiteral("0.5"));
    t += line(QStringLiteral("NUM_ELITE"), QString::number(std::min(2, population - 1)));
    t += line(QStringLiteral("POPULATION_SIZE"), QString::number(population));
    t += line(QStringLiteral("TOURNAMENT_SIZE"), QString::number(std::min(2, population)));
    t += line(QStringLiteral("GENERATIONS"), QString::number(std::max(1, ga.generations)));
    t += line(QStringLiteral("SEED"), QString::number(ga.seed));
    if (!files.playerConfig.isEmpty())
        t += line(QStringLiteral("PLAYER_CONFIG"), pathValue(relative(dir, files.playerConfig)));
    else
        t += line(QStringLiteral("WORLD"), pathValue(relative(dir, files.world)));
    t += line(QStringLiteral("BEHAVIOURS-FILE"), pathValue(relative(dir, files.behaviours)));
    t += line(QStringLiteral("VAR-FILE"), pathValue(relative(dir, files.variables)));
    t += line(QStringLiteral("LOG_FOLDER"), pathValue(QStringLiteral("log/") + name));
    t += QStringLiteral("\n# Genes: every variable of the template, each within what the robots can do.\n");
    QStringList ranges;
    for (const GeneRange& r : controller.geneRanges)
        ranges << VarFile::formatNumber(r.min) + u'-' + VarFile::formatNumber(r.max);
    t += line(QStringLiteral("GENES"), controller.genes.join(u':'));
    t += line(QStringLiteral("GENE_RANGES"), ranges.join(u':'));
    t += QStringLiteral("\n# Trial length (simulated seconds) and fitness: metres driven, divided by 1 + the collisions.\n");
    t += line(QStringLiteral("MAX_SIM_TIME"), VarFile::formatNumber(ga.maxSimTime > 0 ? ga.maxSimTime : 60));
    t += line(QStringLiteral("FITNESS"), controller.fitness);
    return t;
}

std::expected<ExperimentFile, Diagnostics> StarterExperiment::experiment(const StarterController& controller, const StarterFiles& files,
                                                                        const GaSettings& ga)
{
    return ExperimentFile::parse(text(controller, files, ga), files.experiment);
}

std::expected<QStringList, Diagnostics> StarterExperiment::write(const StarterFiles& files, const ControllerChoice& choice, const GaSettings& ga)
{
    Diagnostics errors;
    for (const QString& path : {files.experiment, files.behaviours, files.variables})
        if (QFileInfo::exists(path))
            errors << makeError(path, 0, 0, QStringLiteral("the file exists already: choose another name or folder"));
    if (!errors.isEmpty())
        return std::unexpected(errors);

    std::optional<PlayerConfig> cfg;
    QString world = files.world;
    if (!files.playerConfig.isEmpty()) {
        auto loaded = PlayerConfig::load(files.playerConfig);
        if (!loaded)
            return std::unexpected(loaded.error());
        cfg = std::move(*loaded);
        world = cfg->worldFile();
    }
    auto scene = SceneBuilder::load(world);
    if (!scene)
        return std::unexpected(scene.error());
    auto controller = ControllerTemplate::generate(*scene, choice, cfg ? &*cfg : nullptr, files.behaviours, files.variables);
    if (!controller)
        return std::unexpected(controller.error());
    auto exp = experiment(*controller, files, ga);
    if (!exp)
        return std::unexpected(exp.error());

    const QString folder = QFileInfo(files.experiment).absolutePath();
    if (!QDir().mkpath(folder))
        return std::unexpected(Diagnostics{makeError(folder, 0, 0, QStringLiteral("cannot create the folder"))});
    QStringList written;
    const auto save = [&](const QString& path, const QString& text) {
        if (auto saved = saveText(path, text); !saved)
            errors << makeError(path, 0, 0, saved.error());
        else
            written << path;
    };
    save(files.behaviours, controller->behaviours.toXml());
    save(files.variables, controller->variables.toText());
    save(files.experiment, exp->toText());
    if (!errors.isEmpty()) {
        for (const QString& path : written)
            QFile::remove(path);
        return std::unexpected(errors);
    }
    return written;
}

} // namespace bebal
