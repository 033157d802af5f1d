// Test helper for tst_killsave: saves the same files over and over, alternating two versions,
// until it is killed. Every iteration is nothing but saves, so a kill at any moment lands in one.
//   save_child run RUN_DIR      the files of a run folder, through the functions Evolution uses,
//                               in its order: results.csv (rewritten by RunLog::reopen, as a resume does),
//                               0005.gen + a results.csv row (RunLog::writeGeneration), best.var
//                               (RunLog::writeBest), checkpoint.json (Checkpoint::save), a run.log line
//   save_child studio EXP       the studio's Save of an opened experiment (DocumentController::save):
//                               its .xml, .var, .exp and .world (a moved robot)
// Before the loop it saves version 0 and version 1 once and copies each file to
// DIR/version0/ and DIR/version1/ (the studio: beside EXP); then prints "ready".

#include "savecontent.h"

#ifdef BEBAL_SAVE_CHILD_STUDIO
#include "app/studio/documentcontroller.h"
#include "core/control/registry.h"
#include <QApplication>
#endif
#include "core/evolve/runlog.h"
#include "core/formats/behaviourdocument.h"
#include "core/formats/experimentfile.h"
#include "core/formats/varfile.h"
#include "core/sim/snapshot.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include <cstdio>

using namespace bebal;
using namespace bebal::reliability;

namespace {

bool check(const std::optional<QString>& error)
{
    if (error)
        std::fprintf(stderr, "save_child: %s\n", qPrintable(*error));
    return !error;
}

void snapshot(const QStringList& files, const QString& to)
{
    QDir().mkpath(to);
    for (const QString& f : files) {
        const QString target = to + u'/' + QFileInfo(f).fileName();
        QFile::remove(target);
        QFile::copy(f, target);
    }
}

int saveRun(const QString& runDir)
{
    auto vars = VarFile::parse(saveVarText(), runDir + u"/genes.var"_qs);
    auto log = RunLog::reopen(runDir, saveGeneNames(), saveHistory(0));
    if (!vars || !log) {
        std::fprintf(stderr, "save_child: cannot set up %s\n", qPrintable(runDir));
        return 2;
    }
    const std::vector<GenerationStats> history[2] = {saveHistory(0), saveHistory(1)};
    const Population population[2] = {savePopulation(0), savePopulation(1)};
    const std::vector<Evaluation> evaluations[2] = {saveEvaluations(0), saveEvaluations(1)};
    const Checkpoint checkpoints[2] = {saveCheckpoint(0), saveCheckpoint(1)};
    auto once = [&](int v) {
        // As a resumed run does: reopen (rewrites results.csv from the history), then that log
        // writes the next generation (results.csv is rewritten whole, its rows kept in the RunLog).
        auto reopened = RunLog::reopen(runDir, saveGeneNames(), history[v]);
        return check(reopened ? std::nullopt : std::optional<QString>(reopened.error())) &&
               check(reopened->writeGeneration(saveStats(v, kSaveGeneration), population[v], evaluations[v])) &&
               check(log->writeBest(*vars, saveBest(v))) && check(checkpoints[v].save(runDir)) &&
               check(log->log(QStringLiteral("version %1 saved; a line long enough to be worth cutting: %2").arg(v).arg(QString(200, u'x'))));
    };
    const QStringList files = {runDir + u"/results.csv"_qs, runDir + u"/0005.gen"_qs, runDir + u"/best.var"_qs,
                               runDir + u"/checkpoint.json"_qs};
    for (int v : {0, 1}) {
        if (!once(v))
            return 1;
        snapshot(files, runDir + QStringLiteral("/../version%1").arg(v));
    }
    std::printf("ready\n");
    std::fflush(stdout);
    for (int i = 0;; ++i)
        if (!once(i % 2))
            return 1;
}

#ifdef BEBAL_SAVE_CHILD_STUDIO
int saveStudio(const QString& exp)
{
    DocumentController documents(Registry::createDefault(), nullptr, false);
    if (!documents.open(exp)) {
        std::fprintf(stderr, "save_child: cannot open %s\n", qPrintable(exp));
        return 2;
    }
    const ProjectFiles& f = documents.project().files;
    const QStringList files = {f.behaviours, f.variables, f.experiment, f.world};
    const QString firstVariable = documents.variables()->names().value(0);
    auto once = [&](int v) {
        // An edit in each document, as the editors make them, then File > Save.
        documents.behaviours()->robots[0].timeout = v ? u"321"_qs : u"123"_qs;
        documents.variables()->setValue(firstVariable, v ? 0.75 : 0.25);
        documents.experiment()->generations = v ? 77 : 66;
        documents.recordMovedBody(BodyKind::Robot, 0, documents.project().run.binding.scene->robots[0].name, v ? 1.5 : -1.5,
                                  v ? 0.5 : -0.5, v ? 0.3 : -0.3);
        documents.documentsChanged();
        return documents.save();
    };
    for (int v : {0, 1}) {
        if (!once(v))
            return 1;
        snapshot(files, QFileInfo(exp).path() + QStringLiteral("/../version%1").arg(v));
    }
    std::printf("ready\n");
    std::fflush(stdout);
    for (int i = 0;; ++i)
        if (!once(i % 2))
            return 1;
}
#endif

} // namespace

int main(int argc, char** argv)
{
    QStringList args;
    for (int i = 0; i < argc; ++i)
        args << QString::fromLocal8Bit(argv[i]);
    if (args.size() == 3 && args[1] == u"run"_qs) {
        QCoreApplication app(argc, argv);
        return saveRun(args[2]);
    }
#ifdef BEBAL_SAVE_CHILD_STUDIO
    if (args.size() == 3 && args[1] == u"studio"_qs) {
        QApplication app(argc, argv);
        return saveStudio(args[2]);
    }
#endif
    std::fprintf(stderr, "usage: save_child run RUN_DIR | studio EXP\n");
    return 2;
}
