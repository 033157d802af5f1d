#include "core/evolve/checkpoint.h"

#include "core/formats/experimentfile.h"
#include "core/formats/textio.h"
#include "core/formats/varfile.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace bebal {

namespace {

// Version 2 numbers generations from 1 (version 1, from 0, is refused: see oldNumberingMessage()).
constexpr int kVersion = 2;
constexpr int kZeroBasedVersion = 1;
const auto kFormat = QStringLiteral("bebal-checkpoint");
const auto kInputFilesKey = QStringLiteral("input files");
const QStringList kLegacyContentKeys{QStringLiteral("contents of WORLD"), QStringLiteral("contents of PLAYER_CONFIG"),
                                     QStringLiteral("contents of BEHAVIOURS-FILE")};

QString number(double v) { return VarFile::formatNumber(v); }

QJsonArray numbers(std::span<const double> values)
{
    QJsonArray a;
    for (double v : values)
        a.append(number(v));
    return a;
}

QJsonObject statsObject(const GenerationStats& s)
{
    return QJsonObject{{u"generation"_qs, s.generation},
                       {u"min"_qs, number(s.minFitness)},
                       {u"avg"_qs, number(s.avgFitness)},
                       {u"max"_qs, number(s.maxFitness)},
                       {u"time"_qs, number(s.timeSeconds)},
                       {u"best_individual"_qs, s.bestIndividual},
                       {u"best"_qs, numbers(s.best)},
                       {u"failures"_qs, s.failures}};
}

/// Reads the JSON back; the first problem found is kept and everything after it is ignored.
class Reader {
public:
    QString problem;

    double number(const QJsonValue& v, const QString& what)
    {
        const auto d = v.isString() ? VarFile::parseNumber(v.toString()) : std::nullopt;
        if (!d || !std::isfinite(*d)) {
            fail(QStringLiteral("'%1' is not a number").arg(what));
            return 0;
        }
        return *d;
    }
    int integer(const QJsonValue& v, const QString& what)
    {
        if (!v.isDouble() || v.toDouble() != std::floor(v.toDouble()) || std::abs(v.toDouble()) > 1e9) {
            fail(QStringLiteral("'%1' is not an integer").arg(what));
            return 0;
        }
        return v.toInt();
    }
    std::vector<double> numbers(const QJsonValue& v, const QString& what, qsizetype expected = -1)
    {
        std::vector<double> out;
        if (!v.isArray() || (expected >= 0 && v.toArray().size() != expected)) {
            fail(expected >= 0 ? QStringLiteral("'%1' does not have %2 entries").arg(what).arg(expected)
                               : QStringLiteral("'%1' is not a list").arg(what));
            return out;
        }
        for (const QJsonValue& x : v.toArray())
            out.push_back(number(x, what));
        return out;
    }
    void fail(const QString& message)
    {
        if (problem.isEmpty())
            problem = message;
    }
};

} // namespace

QString Checkpoint::fileName() { return QStringLiteral("checkpoint.json"); }

QString Checkpoint::oldNumberingMessage(const QString& runDirectory)
{
    return QStringLiteral("%1: this run numbers its generations from 0 (its first is 0000.gen); this bebal numbers them "
                          "from 1, as the thesis does (0001.gen), and cannot resume or replay it: start a new run")
        .arg(runDirectory);
}

std::optional<QString> Checkpoint::save(const QString& runDirectory) const
{
    QJsonObject settingsObject;
    for (auto it = settings.cbegin(); it != settings.cend(); ++it)
        settingsObject.insert(it.key(), it.value());
    QJsonArray populationArray;
    for (const Genome& g : population)
        populationArray.append(numbers(g));
    QJsonArray historyArray;
    for (const GenerationStats& s : history)
        historyArray.append(statsObject(s));
    QJsonArray failedArray;
    for (std::size_t i = 0; i < failed.size(); ++i)
        if (failed[i])
            failedArray.append(static_cast<int>(i));
    const QJsonObject root{{u"format"_qs, kFormat},
                           {u"version"_qs, kVersion},
                           {u"experiment"_qs, experiment},
                           {u"settings"_qs, settingsObject},
                           {u"genes"_qs, QJsonArray::fromStringList(geneNames)},
                           {u"generation"_qs, generation},
                           {u"population"_qs, populationArray},
                           {u"fitness"_qs, numbers(fitness)},
                           {u"failed"_qs, failedArray},
                           {u"history"_qs, historyArray},
                           {u"best"_qs, QJsonObject{{u"generation"_qs, best.generation},
                                                    {u"individual"_qs, best.individual},
                                                    {u"fitness"_qs, number(best.fitness)},
                                                    {u"genes"_qs, numbers(best.genes)}}}};
    const QString path = runDirectory + u'/' + fileName();
    if (auto saved = saveBytes(path, QJsonDocument(root).toJson(QJsonDocument::Indented)); !saved)
        return saved.error();
    return std::nullopt;
}

std::expected<Checkpoint, QString> Checkpoint::load(const QString& runDirectory)
{
    const QString path = runDirectory + u'/' + fileName();
    // Before anything else: a 0-based run would otherwise be read with every number shifted.
    if (QFile::exists(runDirectory + u"/0000.gen"_qs))
        return std::unexpected(oldNumberingMessage(runDirectory));
    QFile f(path);
    if (!f.exists())
        return std::unexpected(QStringLiteral("%1: no checkpoint (the run did not complete a generation; start it again)").arg(path));
    if (!f.open(QIODevice::ReadOnly))
        return std::unexpected(QStringLiteral("%1: cannot read: %2").arg(path, f.errorString()));
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &parseError);
    if (!doc.isObject())
        return std::unexpected(QStringLiteral("%1: not a checkpoint (%2)").arg(path, parseError.errorString()));
    const QJsonObject root = doc.object();
    if (root.value(u"format"_qs).toString() != kFormat)
        return std::unexpected(QStringLiteral("%1: not a bebal checkpoint").arg(path));
    if (root.value(u"version"_qs).toInt() == kZeroBasedVersion)
        return std::unexpected(oldNumberingMessage(runDirectory));
    if (root.value(u"version"_qs).toInt() != kVersion)
        return std::unexpected(QStringLiteral("%1: checkpoint version %2 is not supported (this build reads %3)")
                                   .arg(path)
                                   .arg(root.value(u"version"_qs).toInt())
                                   .arg(kVersion));

    Reader r;
    Checkpoint c;
    c.experiment = root.value(u"experiment"_qs).toString();
    const QJsonObject settingsObject = root.value(u"settings"_qs).toObject();
    for (auto it = settingsObject.begin(); it != settingsObject.end(); ++it)
        c.settings.insert(it.key(), it.value().toString());
    for (const QJsonValue& g : root.value(u"genes"_qs).toArray())
        c.geneNames << g.toString();
    const auto genes = c.geneNames.size();
    if (genes == 0)
        r.fail(QStringLiteral("'genes' is empty"));
    c.generation = r.integer(root.value(u"generation"_qs), u"generation"_qs);
    if (r.problem.isEmpty() && c.generation < 1)
        r.fail(QStringLiteral("'generation' is not at least 1"));

    const QJsonArray populationArray = root.value(u"population"_qs).toArray();
    if (populationArray.isEmpty())
        r.fail(QStringLiteral("'population' is empty"));
    for (const QJsonValue& g : populationArray)
        c.population.push_back(r.numbers(g, u"population"_qs, genes));
    c.fitness = r.numbers(root.value(u"fitness"_qs), u"fitness"_qs, populationArray.size());
    // "failed" came with negative fitness: a checkpoint without it has no failed individual
    // marked (they had fitness 0 then).
    c.failed.assign(c.fitness.size(), false);
    if (root.contains(u"failed"_qs)) {
        if (!root.value(u"failed"_qs).isArray())
            r.fail(QStringLiteral("'failed' is not a list"));
        for (const QJsonValue& v : root.value(u"failed"_qs).toArray()) {
            const int i = r.integer(v, u"failed"_qs);
            if (r.problem.isEmpty() && (i < 0 || i >= static_cast<int>(c.failed.size())))
                r.fail(QStringLiteral("'failed' names individual %1, the population has %2").arg(i).arg(c.failed.size()));
            else if (r.problem.isEmpty())
                c.failed[static_cast<std::size_t>(i)] = true;
        }
    }

    const QJsonArray historyArray = root.value(u"history"_qs).toArray();
    if (r.problem.isEmpty() && historyArray.size() != c.generation)
        r.fail(QStringLiteral("'history' does not have %1 entries").arg(c.generation));
    for (const QJsonValue& v : historyArray) {
        const QJsonObject o = v.toObject();
        GenerationStats s;
        s.generation = r.integer(o.value(u"generation"_qs), u"history.generation"_qs);
        if (r.problem.isEmpty() && s.generation != static_cast<int>(c.history.size()) + 1)
            r.fail(QStringLiteral("'history' is out of order at generation %1").arg(s.generation));
        s.minFitness = r.number(o.value(u"min"_qs), u"history.min"_qs);
        s.avgFitness = r.number(o.value(u"avg"_qs), u"history.avg"_qs);
        s.maxFitness = r.number(o.value(u"max"_qs), u"history.max"_qs);
        s.timeSeconds = r.number(o.value(u"time"_qs), u"history.time"_qs);
        s.bestIndividual = r.integer(o.value(u"best_individual"_qs), u"history.best_individual"_qs);
        s.best = r.numbers(o.value(u"best"_qs), u"history.best"_qs, genes);
        s.failures = r.integer(o.value(u"failures"_qs), u"history.failures"_qs);
        c.history.push_back(std::move(s));
    }

    const QJsonObject bestObject = root.value(u"best"_qs).toObject();
    c.best.generation = r.integer(bestObject.value(u"generation"_qs), u"best.generation"_qs);
    c.best.individual = r.integer(bestObject.value(u"individual"_qs), u"best.individual"_qs);
    c.best.fitness = r.number(bestObject.value(u"fitness"_qs), u"best.fitness"_qs);
    // Generation 0 with no genes: every individual so far failed.
    const bool noBest = r.problem.isEmpty() && c.best.generation == 0 && bestObject.value(u"genes"_qs).toArray().isEmpty();
    if (!noBest)
        c.best.genes = r.numbers(bestObject.value(u"genes"_qs), u"best.genes"_qs, genes);
    if (r.problem.isEmpty() && !noBest && (c.best.generation < 1 || c.best.generation > c.generation))
        r.fail(QStringLiteral("'best.generation' is not one of generations 1 to %1").arg(c.generation));

    if (!r.problem.isEmpty())
        return std::unexpected(QStringLiteral("%1: %2; the checkpoint is damaged").arg(path, r.problem));
    return c;
}

std::expected<QMap<QString, QString>, QString> Checkpoint::fingerprint(const ExperimentFile& s, const VarFile& vars,
                                                                       const QStringList& inputFiles)
{
    QStringList ranges;
    for (const GeneRange& r : s.geneRanges)
        ranges << number(r.min) + u'-' + number(r.max);
    const auto optional = [](const auto& v) { return v ? number(static_cast<double>(*v)) : QString(); };
    QMap<QString, QString> f{
        {u"CROSSOVER_RATE"_qs, number(s.crossoverRate)},
        {u"MUTATION_RATE"_qs, number(s.mutationRate)},
        {u"NUM_ELITE"_qs, QString::number(s.numElite)},
        {u"POPULATION_SIZE"_qs, QString::number(s.populationSize)},
        {u"TOURNAMENT_SIZE"_qs, QString::number(s.tournamentSize)},
        {u"TOURNAMENT_P"_qs, number(s.tournamentP)},
        {u"CREEP"_qs, number(s.creep)},
        {u"TRIALS"_qs, QString::number(s.trials)},
        {u"SEED"_qs, QString::number(s.seed)},
        {u"GENES"_qs, s.genes.join(u':')},
        {u"GENE_RANGES"_qs, ranges.join(u':')},
        {u"PLAYER_CONFIG"_qs, s.playerConfig},
        {u"WORLD"_qs, s.world},
        {u"BEHAVIOURS-FILE"_qs, s.behavioursFile},
        {u"VAR-FILE"_qs, s.varFile},
        {u"SIM_INTERVAL_SIM"_qs, optional(s.simIntervalSim)},
        {u"MAX_SIM_TIME"_qs, optional(s.maxSimTime)},
        {u"FITNESS"_qs, s.fitness},
        {u"ABORT"_qs, s.abort},
    };
    if (!s.plugins.isEmpty()) // only when set: checkpoints from before the key still match
        f.insert(u"PLUGINS"_qs, s.plugins);
    for (const QString& name : vars.names()) {
        if (!s.genes.contains(name))
            f.insert(u"variable "_qs + name, number(*vars.value(name)));
    }
    // The files' contents, not just their names: an edited controller, world, include or
    // bitmap would score the rest of a resumed run differently. An unreadable file is an error,
    // never the hash of nothing.
    QStringList covered;
    const auto hashOf = [&](const QString& path) -> std::expected<QString, QString> {
        auto hash = contentHash(path);
        if (!hash)
            return std::unexpected(hash.error());
        covered << QDir::cleanPath(QFileInfo(path).absoluteFilePath());
        return QString::fromLatin1(hash->toHex());
    };
    for (const auto& [key, path] : {std::pair{u"WORLD"_qs, s.world}, std::pair{u"PLAYER_CONFIG"_qs, s.playerConfig},
                                    std::pair{u"BEHAVIOURS-FILE"_qs, s.behavioursFile}}) {
        if (path.isEmpty())
            continue;
        auto hash = hashOf(s.resolve(path));
        if (!hash)
            return std::unexpected(hash.error());
        f.insert(u"contents of "_qs + key, *hash);
    }
    // The .var is covered by its values above (gene values may change: they only seed generation 1).
    if (!s.varFile.isEmpty())
        covered << QDir::cleanPath(QFileInfo(s.resolve(s.varFile)).absoluteFilePath());
    const QDir base(s.directory());
    QStringList listed;
    for (const QString& path : inputFiles) {
        if (covered.contains(QDir::cleanPath(QFileInfo(path).absoluteFilePath())))
            continue;
        const QString name = QDir::fromNativeSeparators(base.relativeFilePath(QFileInfo(path).absoluteFilePath()));
        auto hash = hashOf(path);
        if (!hash)
            return std::unexpected(hash.error());
        f.insert(u"contents of "_qs + name, *hash);
        listed << name;
    }
    f.insert(kInputFilesKey, listed.join(u", "_qs));
    return f;
}

std::expected<QByteArray, QString> Checkpoint::contentHash(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return std::unexpected(QStringLiteral("cannot read '%1': %2").arg(path, file.errorString()));
    QCryptographicHash hash(QCryptographicHash::Sha256);
    if (!hash.addData(&file) || file.error() != QFileDevice::NoError)
        return std::unexpected(QStringLiteral("cannot read '%1': %2").arg(path, file.errorString()));
    return hash.result();
}

QStringList Checkpoint::differences(const QMap<QString, QString>& a, const QMap<QString, QString>& b)
{
    // A fingerprint from before included files and bitmaps were covered has no list of them:
    // compare what it has.
    const auto older = [](const QMap<QString, QString>& x, const QMap<QString, QString>& y) {
        return !x.contains(kInputFilesKey) && y.contains(kInputFilesKey);
    };
    const auto onlyNewer = [&](const QString& key) {
        return key == kInputFilesKey || (key.startsWith(u"contents of "_qs) && !kLegacyContentKeys.contains(key));
    };
    QStringList keys;
    for (const QString& k : a.keys())
        if (!(older(b, a) && !b.contains(k) && onlyNewer(k)))
            keys << k;
    for (const QString& k : b.keys()) {
        if (!a.contains(k) && !(older(a, b) && onlyNewer(k)))
            keys << k;
    }
    keys.sort();
    QStringList out;
    for (const QString& k : keys) {
        if (!a.contains(k) || !b.contains(k) || a.value(k) != b.value(k))
            out << k;
    }
    return out;
}

} // namespace bebal
