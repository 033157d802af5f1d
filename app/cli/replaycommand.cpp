#include "app/cli/commands.h"
#include "app/cli/console.h"
#include "app/cli/options.h"
#include "app/cli/pluginoption.h"
#include "core/control/registry.h"
#include "core/evolve/checkpoint.h"
#include "core/evolve/geneticoperators.h"
#include "core/evolve/movementrecorder.h"
#include "core/evolve/runlog.h"
#include "core/evolve/trialevaluator.h"
#include "core/experiment/trialmovementlog.h"

#include <QDir>
#include <QFile>
#include <cmath>
#include <vector>

namespace bebal::cli {

namespace {

const char* kSynopsis = R"(usage: bebal replay RUN_DIR --generation G --individual I [-e experiment.exp] [--log-dir DIR]

Re-runs one logged individual of an evolution run with the same seeds and prints its fitness
next to the logged one (they are equal: runs are deterministic). G is the generation as
results.csv, NNNN.gen and bebal evolve number it (from 1: 0001.gen is the first), I the
individual column of NNNN.gen (from 0). The experiment defaults to the run's own.
Robots with log_movement="true" get GGGG_III_<robot>.csv (trial 0; GGGG_III_tT_<robot>.csv
for trial T) in RUN_DIR/movement, or in --log-dir DIR.)";
const char* kFooter = "exit codes: 0 the fitness matches, 1 it differs or the trial failed, 2 bad input or usage";

} // namespace

int replayCommand(const QStringList& args)
{
    QString runDir, expPath, logDir;
    int generation = -1, individual = -1;
    QStringList positionals;
    // Whole numbers ≥ min; the message says why (and is the same when the value is missing).
    auto number = [](int* into, int min, const QString& name, const QString& why) {
        return [=](const QString& v) -> std::optional<QString> {
            bool ok = false;
            *into = v.toInt(&ok);
            if (!ok || *into < min)
                return QStringLiteral("%1 needs a whole number ≥ %2%3").arg(name).arg(min).arg(why);
            return std::nullopt;
        };
    };
    const QString generationWhy = QStringLiteral(" (generations are numbered from 1: 0001.gen is the first)");
    const QString individualWhy = QStringLiteral(" (the individual column of NNNN.gen)");
    QStringList plugins;
    Options options(u"replay"_qs, QString::fromUtf8(kSynopsis), QString::fromUtf8(kFooter));
    options.value(u"-g, --generation"_qs, u"G"_qs, u"the generation (from 1)"_qs, number(&generation, 1, u"--generation"_qs, generationWhy))
        .needs(u"--generation needs a whole number ≥ 1"_qs + generationWhy)
        .value(u"-i, --individual"_qs, u"I"_qs, u"the individual (from 0)"_qs, number(&individual, 0, u"--individual"_qs, individualWhy))
        .needs(u"--individual needs a whole number ≥ 0"_qs + individualWhy)
        .text(u"-e"_qs, u"FILE"_qs, u"the experiment (default: the run's own)"_qs, &expPath)
        .needs(u"-e needs a file"_qs)
        .text(u"--log-dir"_qs, u"DIR"_qs, u"where the movement logs go (default: RUN_DIR/movement)"_qs, &logDir)
        .needs(u"--log-dir needs a folder"_qs)
        .positionals(&positionals, 1);
    addPluginOption(options, &plugins);
    if (const auto exit = options.parse(args))
        return *exit;
    if (!positionals.isEmpty())
        runDir = positionals.front();
    if (runDir.isEmpty() || generation < 0 || individual < 0) {
        err(options.help());
        return kExitBadInput;
    }
    auto checkpoint = Checkpoint::load(runDir);
    if (!checkpoint) {
        err(QStringLiteral("bebal replay: %1").arg(checkpoint.error()));
        return kExitBadInput;
    }
    if (expPath.isEmpty())
        expPath = checkpoint->experiment;
    const QString genPath = QDir(runDir).filePath(RunLog::generationFileName(generation));
    QFile gen(genPath);
    if (!gen.open(QIODevice::ReadOnly | QIODevice::Text)) {
        err(QStringLiteral("bebal replay: %1: no such generation log (the run has generations 1 to %2)").arg(genPath).arg(checkpoint->generation));
        return kExitBadInput;
    }
    const QStringList lines = QString::fromUtf8(gen.readAll()).split(u'\n', Qt::SkipEmptyParts);
    std::vector<double> genes;
    // Found or not is its own flag: a logged fitness may be negative, and a failed
    // individual's is NaN.
    bool found = false;
    bool loggedFailed = false;
    double loggedFitness = 0;
    for (qsizetype l = 1; l < lines.size() && !found; ++l) {
        const QStringList cells = lines[l].split(u',');
        bool isRow = false;
        if (cells.size() < 3 || cells[0].toInt(&isRow) != individual || !isRow)
            continue;
        found = true;
        bool ok = true;
        if (cells[2].trimmed().compare(QStringLiteral("nan"), Qt::CaseInsensitive) == 0)
            loggedFailed = true;
        else
            loggedFitness = cells[2].toDouble(&ok);
        ok = ok && std::isfinite(loggedFitness);
        for (qsizetype c = 3; ok && c < cells.size(); ++c)
            genes.push_back(cells[c].toDouble(&ok));
        if (!ok) {
            err(QStringLiteral("%1:%2: not a number in the row of individual %3").arg(genPath).arg(l + 1).arg(individual));
            return kExitBadInput;
        }
    }
    if (!found) {
        err(QStringLiteral("%1: no individual %2 (the generation has %3)").arg(genPath).arg(individual).arg(lines.size() - 1));
        return kExitBadInput;
    }
    const std::shared_ptr<Registry> registry = registryForCommand(plugins, PluginLoader::requestsFromFile(expPath));
    if (!registry)
        return kExitBadInput;
    auto loaded = loadExperiment(expPath, registry);
    if (!loaded) {
        printDiagnostics(loaded.error());
        return kExitBadInput;
    }
    // `bebal evolve --seed N` overrides SEED: the run's own seed is in its checkpoint.
    if (const QString seed = checkpoint->settings.value(QStringLiteral("SEED")); !seed.isEmpty())
        loaded->settings.seed = seed.toULongLong();
    // The experiment must be the one the run was made with, or the replay means nothing.
    const auto fingerprint = Checkpoint::fingerprint(loaded->settings, loaded->run.variables, loaded->run.inputFiles);
    if (!fingerprint) {
        err(QStringLiteral("bebal replay: %1").arg(fingerprint.error()));
        return kExitBadInput;
    }
    const QStringList changed = Checkpoint::differences(checkpoint->settings, *fingerprint);
    if (!changed.isEmpty()) {
        err(QStringLiteral("bebal replay: %1 differs from the run's experiment in %2: the replay would not be of the run "
                           "(restore the files as they were when the run started)")
                .arg(expPath, changed.join(QStringLiteral(", "))));
        return kExitBadInput;
    }
    if (genes.size() != static_cast<size_t>(loaded->settings.genomeNames().size())) {
        err(QStringLiteral("%1: individual %2 has %3 gene(s), the experiment %4").arg(genPath).arg(individual).arg(genes.size()).arg(loaded->settings.genomeNames().size()));
        return kExitBadInput;
    }
    auto evaluator = TrialEvaluator::create(*loaded);
    if (!evaluator) {
        printDiagnostics(evaluator.error());
        return kExitBadInput;
    }
    const ExperimentFile& s = loaded->settings;
    const bool logMovement = TrialMovementLog::wanted((*evaluator)->setup());
    const QString movementFolder = logDir.isEmpty() ? MovementRecorder::folder(runDir) : logDir;
    QStringList movementFiles;
    std::vector<Evaluation> trials;
    for (int t = 0; t < s.trials; ++t) {
        TrialMetrics m;
        TrialMovementLog movement(movementFolder, [&](const QString& robot) {
            return MovementRecorder::individualFileName(generation, individual, t, robot);
        });
        std::function<void(const Trial&)> afterStep;
        if (logMovement) {
            if (auto error = movement.open((*evaluator)->setup())) {
                err(QStringLiteral("bebal replay: %1").arg(*error));
                return kExitRuntime;
            }
            afterStep = [&movement](const Trial& trial) { movement.record(trial); };
        }
        Evaluation e = (*evaluator)->evaluate(genes, trialSeed(s.seed, generation, individual, t), &m, afterStep);
        if (logMovement) {
            if (auto error = movement.commit()) {
                err(QStringLiteral("bebal replay: %1").arg(*error));
                return kExitRuntime;
            }
            movementFiles << movement.paths();
        }
        out(QStringLiteral("trial %1: fitness %2, sim time %3 s, blocks dropped %4, distance %5 m, collisions %6")
                .arg(t).arg(e.failed ? QStringLiteral("failed (%1)").arg(e.failure) : QString::number(e.fitness, 'g', 10)).arg(m.actualRuntime, 0, 'f', 1).arg(m.blocksDropped).arg(m.distance, 0, 'f', 1).arg(m.collisions));
        trials.push_back(e);
    }
    for (const QString& file : movementFiles)
        out(QStringLiteral("movement log: %1").arg(QDir::current().relativeFilePath(file)));
    const Evaluation combined = combineTrials(trials);
    const QString replayed = combined.failed ? QStringLiteral("failed (%1)").arg(combined.failure)
                                             : QString::number(combined.fitness, 'g', 17);
    const QString logged = loggedFailed ? QStringLiteral("failed") : QString::number(loggedFitness, 'g', 17);
    const bool same = combined.failed ? loggedFailed : !loggedFailed && combined.fitness == loggedFitness;
    out(QStringLiteral("replayed fitness %1, logged %2: %3").arg(replayed, logged, same ? QStringLiteral("identical") : QStringLiteral("DIFFERENT")));
    return same && !combined.failed ? kExitOk : kExitRuntime;
}

} // namespace bebal::cli
