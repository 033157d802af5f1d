// libFuzzer target "runlog": a run folder as `bebal evolve --resume` finds it after a kill
// (core/evolve/checkpoint, core/evolve/runlog). The input is checkpoint.json, then further
// files after `#%file NAME` lines (results.csv, NNNN.gen, run.log, best.var; other names are
// ignored), written to a scratch folder; then Checkpoint::load and RunLog::reopen, which
// rewrites results.csv from the checkpoint and removes the .gen files of later generations,
// and one more generation is logged.
#include "tests/fuzz/fuzzsupport.h"
#include "tests/fuzz/fuzztargets.h"

#include "core/evolve/checkpoint.h"
#include "core/evolve/runlog.h"

#include <QRegularExpression>

namespace bebal::fuzz {

void feedRunLog(QByteArrayView input)
{
    static const QRegularExpression allowed(QStringLiteral("^(\\d{1,10}\\.gen|results\\.csv|run\\.log|best\\.var)$"));
    clearScratch();
    const QList<InputFile> files = splitFiles(input);
    writeScratch(Checkpoint::fileName(), files.first().data);
    for (qsizetype i = 1; i < files.size(); ++i) {
        if (allowed.match(files[i].name).hasMatch())
            writeScratch(files[i].name, files[i].data);
    }
    auto checkpoint = Checkpoint::load(scratchDirectory());
    if (!checkpoint)
        return;
    auto log = RunLog::reopen(scratchDirectory(), checkpoint->geneNames, checkpoint->history);
    require(log.has_value(), "a run folder with a valid checkpoint reopens");

    // results.csv now holds exactly the checkpoint's generations; no later .gen file is left.
    QFile results(log->path(QStringLiteral("results.csv")));
    require(results.open(QIODevice::ReadOnly), "results.csv exists after reopen");
    QString expected = RunLog::resultsHeader() + u'\n';
    for (const GenerationStats& s : checkpoint->history)
        expected += RunLog::resultsRow(s) + u'\n';
    require(QString::fromUtf8(results.readAll()) == expected, "results.csv is rewritten from the checkpoint");
    static const QRegularExpression genFile(QStringLiteral("^(\\d{4,9})\\.gen$"));
    for (const QString& name : QDir(scratchDirectory()).entryList({QStringLiteral("*.gen")}, QDir::Files)) {
        const auto m = genFile.match(name);
        require(!m.hasMatch() || m.captured(1).toInt() <= checkpoint->generation, "no .gen of a later generation is left");
    }

    // The next generation is logged after the reopened ones.
    GenerationStats next = checkpoint->history.back();
    next.generation = checkpoint->generation + 1;
    std::vector<Evaluation> evaluations;
    for (const double f : checkpoint->fitness)
        evaluations.push_back(Evaluation{f, false, {}, 0, 1, {}, {}});
    require(!log->writeGeneration(next, checkpoint->population, evaluations).has_value(), "the next generation is logged");
}

} // namespace bebal::fuzz

BEBAL_FUZZ_TARGET(bebal::fuzz::feedRunLog)
