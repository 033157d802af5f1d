#include "app/cli/commands.h"
#include "app/cli/console.h"
#include "core/control/registry.h"
#include "core/evolve/checkpoint.h"
#include "core/evolve/geneticoperators.h"
#include "core/evolve/trialevaluator.h"

#include <QDir>
#include <QFile>
#include <vector>

namespace bebal::cli {

namespace {

const char* kHelp = R"(usage: bebal replay RUN_DIR --generation G --individual I [-e experiment.exp]

Re-runs one logged individual of an evolution run with the same seeds and prints its fitness
next to the logged one (they are equal: runs are deterministic). G is the generation number of
results.csv (0-based), I the individual of NNNN.gen. The experiment defaults to the run's own.
exit codes: 0 the fitness matches, 1 it differs or the trial failed, 2 bad input or usage)";

} // namespace

int replayCommand(const QStringList& args)
{
    QString runDir, expPath;
    int generation = -1, individual = -1;
    for (qsizetype i = 0; i < args.size(); ++i) {
        const QString& a = args[i];
        auto number = [&](int* out) {
            bool ok = false;
            if (i + 1 < args.size())
                *out = args[++i].toInt(&ok);
            if (!ok || *out < 0)
                err(QStringLiteral("bebal replay: %1 needs a whole number ≥ 0").arg(a));
            return ok && *out >= 0;
        };
        if (a == QStringLiteral("--help") || a == QStringLiteral("-h")) {
            out(QString::fromUtf8(kHelp));
            return kExitOk;
        } else if (a == QStringLiteral("--generation") || a == QStringLiteral("-g")) {
            if (!number(&generation)) return kExitBadInput;
        } else if (a == QStringLiteral("--individual") || a == QStringLiteral("-i")) {
            if (!number(&individual)) return kExitBadInput;
        } else if (a == QStringLiteral("-e")) {
            if (i + 1 >= args.size()) {
                err(QStringLiteral("bebal replay: -e needs a file"));
                return kExitBadInput;
            }
            expPath = args[++i];
        } else if (!a.startsWith(u'-') && runDir.isEmpty()) {
            runDir = a;
        } else {
            err(QStringLiteral("bebal replay: unexpected argument '%1' (see bebal replay --help)").arg(a));
            return kExitBadInput;
        }
    }
    if (runDir.isEmpty() || generation < 0 || individual < 0) {
        err(QString::fromUtf8(kHelp));
        return kExitBadInput;
    }
    auto checkpoint = Checkpoint::load(runDir);
    if (!checkpoint) {
        err(QStringLiteral("bebal replay: '%1' is not a run folder: %2").arg(runDir, checkpoint.error()));
        return kExitBadInput;
    }
    if (expPath.isEmpty())
        expPath = checkpoint->experiment;
    const QString genPath = QDir(runDir).filePath(QStringLiteral("%1.gen").arg(generation, 4, 10, QLatin1Char('0')));
    QFile gen(genPath);
    if (!gen.open(QIODevice::ReadOnly | QIODevice::Text)) {
        err(QStringLiteral("bebal replay: %1: no such generation log (the run has generations 0 to %2)").arg(genPath).arg(checkpoint->generation));
        return kExitBadInput;
    }
    const QStringList lines = QString::fromUtf8(gen.readAll()).split(u'\n', Qt::SkipEmptyParts);
    std::vector<double> genes;
    double loggedFitness = -1;
    for (qsizetype l = 1; l < lines.size(); ++l) {
        const QStringList cells = lines[l].split(u',');
        if (cells.size() < 3 || cells[0].toInt() != individual)
            continue;
        bool ok = false;
        loggedFitness = cells[2].toDouble(&ok);
        for (qsizetype c = 3; ok && c < cells.size(); ++c)
            genes.push_back(cells[c].toDouble(&ok));
        if (!ok) {
            err(QStringLiteral("%1:%2: not a number in the row of individual %3").arg(genPath).arg(l + 1).arg(individual));
            return kExitBadInput;
        }
    }
    if (loggedFitness < 0) {
        err(QStringLiteral("%1: no individual %2 (the generation has %3)").arg(genPath).arg(individual).arg(lines.size() - 1));
        return kExitBadInput;
    }
    auto loaded = loadExperiment(expPath, Registry::createDefault());
    if (!loaded) {
        printDiagnostics(loaded.error());
        return kExitBadInput;
    }
    // `bebal evolve --seed N` overrides SEED: the run's own seed is in its checkpoint.
    if (const QString seed = checkpoint->settings.value(QStringLiteral("SEED")); !seed.isEmpty())
        loaded->settings.seed = seed.toULongLong();
    // The experiment must be the one the run was made with, or the replay means nothing.
    const QStringList changed = Checkpoint::differences(checkpoint->settings, Checkpoint::fingerprint(loaded->settings, loaded->run.variables));
    if (!changed.isEmpty()) {
        err(QStringLiteral("bebal replay: %1 differs from the run's experiment in %2").arg(expPath, changed.join(QStringLiteral(", "))));
        return kExitBadInput;
    }
    if (genes.size() != static_cast<size_t>(loaded->settings.genes.size())) {
        err(QStringLiteral("%1: individual %2 has %3 gene(s), the experiment %4").arg(genPath).arg(individual).arg(genes.size()).arg(loaded->settings.genes.size()));
        return kExitBadInput;
    }
    auto evaluator = TrialEvaluator::create(*loaded);
    if (!evaluator) {
        printDiagnostics(evaluator.error());
        return kExitBadInput;
    }
    const ExperimentFile& s = loaded->settings;
    std::vector<Evaluation> trials;
    for (int t = 0; t < s.trials; ++t) {
        TrialMetrics m;
        Evaluation e = (*evaluator)->evaluate(genes, trialSeed(s.seed, generation, individual, t), &m);
        out(QStringLiteral("trial %1: fitness %2, sim time %3 s, blocks dropped %4, distance %5 m, collisions %6")
                .arg(t).arg(e.fitness, 0, 'g', 10).arg(m.actualRuntime, 0, 'f', 1).arg(m.blocksDropped).arg(m.distance, 0, 'f', 1).arg(m.collisions));
        trials.push_back(e);
    }
    const Evaluation combined = combineTrials(trials);
    out(QStringLiteral("replayed fitness %1, logged %2: %3").arg(combined.fitness, 0, 'g', 17).arg(loggedFitness, 0, 'g', 17)
            .arg(combined.fitness == loggedFitness ? QStringLiteral("identical") : QStringLiteral("DIFFERENT")));
    return combined.fitness == loggedFitness && !combined.failed ? kExitOk : kExitRuntime;
}

} // namespace bebal::cli
