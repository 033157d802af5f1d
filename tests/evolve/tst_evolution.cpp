#include "core/evolve/checkpoint.h"
#include "core/evolve/evolution.h"
#include "core/evolve/geneticoperators.h"
#include "core/evolve/movementrecorder.h"
#include "core/evolve/runlog.h"

#include "evolvetestutil.h"
#include "syntheticevaluator.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <atomic>
#include <mutex>

using namespace bebal;
using namespace bebal::test;

namespace {

/// Runs a whole evolution; returns its run folder ("" and a failed check on error).
QString runToEnd(ExperimentFile settings, std::shared_ptr<const Evaluator> evaluator,
                 Evolution::Outcome expected = Evolution::Outcome::Finished)
{
    auto evo = Evolution::create(std::move(settings), quadraticVars(), std::move(evaluator));
    if (!evo) {
        qWarning("%s", qPrintable(evo.error()));
        return {};
    }
    const auto outcome = evo->run();
    if (!outcome || *outcome != expected) {
        qWarning("unexpected outcome %s", outcome ? "" : qPrintable(outcome.error()));
        return {};
    }
    return evo->runDirectory();
}

/// "finished", "target", "stopped" or "error: …", for readable comparisons.
QString outcome(const std::expected<Evolution::Outcome, QString>& o)
{
    if (!o)
        return u"error: "_qs + o.error();
    switch (*o) {
    case Evolution::Outcome::Finished: return u"finished"_qs;
    case Evolution::Outcome::TargetReached: return u"target"_qs;
    case Evolution::Outcome::Stopped: return u"stopped"_qs;
    }
    return {};
}

} // namespace

class TestEvolution : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void combineTrialsAveragesAndFails()
    {
        const Evaluation ok[] = {{10, false, {}, 1, 2, {}, {}}, {20, false, {}, 3, 4, {}, {}}};
        const Evaluation c = combineTrials(ok);
        QCOMPARE(c.fitness, 15.0);
        QVERIFY(!c.failed);
        QCOMPARE(c.simTime, 4.0);
        QCOMPARE(c.wallMs, 6.0);
        const Evaluation bad[] = {{10, false, {}, 0, 1, {}, {}}, {-1, false, {}, 0, 1, {}, {}}, {qInf(), false, {}, 0, 1, {}, {}}};
        const Evaluation b = combineTrials(bad);
        QVERIFY(b.failed);
        QCOMPARE(b.fitness, 0.0);
        QCOMPARE(b.failure, u"trial 2: fitness is inf"_qs); // a negative fitness is a fitness
        const Evaluation negative[] = {{10, false, {}, 0, 1, {}, {}}, {-1, false, {}, 0, 1, {}, {}}};
        QVERIFY(!combineTrials(negative).failed);
        QCOMPARE(combineTrials(negative).fitness, 4.5);
        QCOMPARE(b.wallMs, 3.0);
        const Evaluation one[] = {{qQNaN(), false, {}, 0, 0, {}, {}}};
        QCOMPARE(combineTrials(one).failure, u"fitness is nan"_qs);
        const Evaluation inf[] = {{qInf(), false, {}, 0, 0, {}, {}}};
        QCOMPARE(combineTrials(inf).failure, u"fitness is inf"_qs);
        const Evaluation failed[] = {{5, false, {}, 0, 0, {}, {}}, {5, true, u"no world"_qs, 0, 0, {}, {}}};
        QCOMPARE(combineTrials(failed).failure, u"trial 1: no world"_qs);
        QCOMPARE(combineTrials({}).failure, u"no trials"_qs);
        const double big = std::numeric_limits<double>::max();
        const Evaluation huge[] = {{big, false, {}, 0, 0, {}, {}}, {big, false, {}, 0, 0, {}, {}}};
        QCOMPARE(combineTrials(huge).failure, u"the mean fitness overflows"_qs);
    }
    void writesTheRunFolder()
    {
        QTemporaryDir tmp;
        ExperimentFile s = quadraticSettings(tmp.path() + u"/logs/quadratic"_qs);
        s.generations = 3;
        std::vector<GenerationStats> seen;
        QStringList messages;
        auto evo = Evolution::create(s, quadraticVars(), std::make_shared<QuadraticEvaluator>());
        QVERIFY2(evo, why(evo).constData());
        QCOMPARE(evo->runDirectory(), tmp.path() + u"/logs/quadratic/run_0001"_qs);
        evo->setOnGeneration([&](const GenerationStats& g) { seen.push_back(g); });
        evo->setOnLog([&](const QString& m) { messages << m; });
        QCOMPARE(outcome(evo->run()), u"finished"_qs);
        const QString dir = evo->runDirectory();

        // results.csv: the exact header, one row per generation (numbered from 1, as in the
        // thesis), values as the engine saw them.
        const QStringList results = readLines(dir + u"/results.csv"_qs);
        QCOMPARE(results.size(), 4);
        QCOMPARE(results[0], u"generation,min_fitness,avg_fitness,max_fitness,time"_qs);
        QCOMPARE(seen.size(), std::size_t{3});
        QCOMPARE(evo->history(), seen);
        for (int g = 0; g < 3; ++g) {
            const QStringList cells = results[g + 1].split(u',');
            QCOMPARE(cells.size(), 5);
            QCOMPARE(cells[0], QString::number(g + 1));
            QCOMPARE(seen[std::size_t(g)].generation, g + 1);
            QCOMPARE(cells[1].toDouble(), seen[std::size_t(g)].minFitness);
            QCOMPARE(cells[2].toDouble(), seen[std::size_t(g)].avgFitness);
            QCOMPARE(cells[3].toDouble(), seen[std::size_t(g)].maxFitness);
            QVERIFY(seen[std::size_t(g)].minFitness <= seen[std::size_t(g)].avgFitness);
            QVERIFY(seen[std::size_t(g)].avgFitness <= seen[std::size_t(g)].maxFitness);
        }

        // 0001.gen is generation 1 (thesis §5.7): its first individual (0) is the .var's values,
        // its fitness the mean of its trials, seeded as generation 1, individual 0.
        QCOMPARE(QDir(dir).entryList({u"*.gen"_qs}, QDir::Files, QDir::Name),
                 (QStringList{u"0001.gen"_qs, u"0002.gen"_qs, u"0003.gen"_qs}));
        const QStringList gen1 = readLines(dir + u"/0001.gen"_qs);
        QCOMPARE(gen1.size(), 13);
        QCOMPARE(gen1[0], u"individual,time_ms,fitness,A,B,C"_qs);
        const QStringList first = gen1[1].split(u',');
        QCOMPARE(first[0], u"0"_qs);
        QCOMPARE(gen1[12].section(u',', 0, 0), u"11"_qs);
        QCOMPARE(first.mid(3), (QStringList{u"0"_qs, u"1"_qs, u"-2"_qs}));
        const QuadraticEvaluator q;
        const std::vector<double> genes{0, 1, -2};
        const double expected = (q.evaluate(genes, trialSeed(42, 1, 0, 0)).fitness +
                                 q.evaluate(genes, trialSeed(42, 1, 0, 1)).fitness) / 2;
        QCOMPARE(first[2].toDouble(), expected);

        // best.var: the .var's text with the best genes, comments kept.
        auto best = VarFile::load(dir + u"/best.var"_qs);
        QVERIFY(best);
        QCOMPARE(best->names(), (QStringList{u"A"_qs, u"B"_qs, u"OTHER"_qs, u"C"_qs}));
        QCOMPARE(*best->value(u"A"_qs), evo->best().genes[0]);
        QCOMPARE(*best->value(u"B"_qs), evo->best().genes[1]);
        QCOMPARE(*best->value(u"C"_qs), evo->best().genes[2]);
        const BestIndividual& b = evo->best();
        const QStringList bestText = readLines(dir + u"/best.var"_qs);
        QCOMPARE(bestText[0], u"# best individual of the run: generation %1, individual %2, fitness %3"_qs
                                  .arg(b.generation)
                                  .arg(b.individual)
                                  .arg(VarFile::formatNumber(b.fitness)));
        QCOMPARE(bestText[1], u"# start values"_qs);
        QCOMPARE(bestText[4], u"OTHER 5 # not a gene"_qs);
        double bestMax = 0;
        int bestGeneration = 0;
        for (const auto& g : seen) {
            if (g.maxFitness > bestMax) {
                bestMax = g.maxFitness;
                bestGeneration = g.generation;
            }
        }
        QCOMPARE(b.fitness, bestMax);
        QCOMPARE(b.generation, bestGeneration);
        QCOMPARE(b.individual, seen[std::size_t(bestGeneration - 1)].bestIndividual);
        // The best's row in its generation's file is the one the messages name.
        const QStringList row = readLines(dir + u'/' + RunLog::generationFileName(b.generation))[b.individual + 1].split(u',');
        QCOMPARE(row[0], QString::number(b.individual));
        QCOMPARE(row[2].toDouble(), b.fitness);

        // run.log: timestamped copies of the log messages.
        const QStringList log = readLines(dir + u"/run.log"_qs);
        QVERIFY(log.size() >= messages.size());
        QVERIFY(log.back().endsWith(messages.back()));
        QCOMPARE(messages.back(), u"finished after 3 generations; best fitness %1 (generation %2, individual %3)"_qs
                                      .arg(VarFile::formatNumber(b.fitness))
                                      .arg(b.generation)
                                      .arg(b.individual));
        QCOMPARE(messages.first(), u"evaluating generation 1 on 1 thread"_qs);
        QVERIFY(log.first().endsWith(u" new run: population 12, 3 generations, 2 trials, seed 42"_qs));
        QVERIFY(messages.contains(u"new best fitness %1 (generation %2, individual %3); best.var updated"_qs
                                      .arg(VarFile::formatNumber(b.fitness))
                                      .arg(b.generation)
                                      .arg(b.individual)));
        QVERIFY(messages.contains(u"generation 2: min %1, avg %2, max %3, %4 s"_qs
                                      .arg(VarFile::formatNumber(seen[1].minFitness),
                                           VarFile::formatNumber(seen[1].avgFitness),
                                           VarFile::formatNumber(seen[1].maxFitness),
                                           QString::number(seen[1].timeSeconds, 'f', 3))));
        QVERIFY(!messages.join(u'\n').contains(u"generation 0"_qs));

        // checkpoint.json: the last generation exactly.
        auto cp = Checkpoint::load(dir);
        QVERIFY2(cp, why(cp).constData());
        QCOMPARE(cp->generation, 3);
        QCOMPARE(evo->lastGeneration(), 3);
        QCOMPARE(cp->history.front().generation, 1);
        QCOMPARE(cp->population, evo->population());
        QCOMPARE(cp->history, evo->history());
        QCOMPARE(cp->best, evo->best());
        QCOMPARE(cp->geneNames, s.genes);
        QCOMPARE(cp->settings, *Checkpoint::fingerprint(s, quadraticVars()));

        // The next run in the same folder gets the next number; numbering follows the highest.
        QVERIFY(QDir().mkpath(tmp.path() + u"/logs/quadratic/run_0007"_qs));
        auto next = Evolution::create(s, quadraticVars(), std::make_shared<QuadraticEvaluator>());
        QVERIFY(next);
        QCOMPARE(next->runDirectory(), tmp.path() + u"/logs/quadratic/run_0008"_qs);
    }
    void sameResultsForAnyThreadsAndCompletionOrder()
    {
        QTemporaryDir tmp;
        ExperimentFile s = quadraticSettings(tmp.path());
        const QString one = runToEnd(s, std::make_shared<QuadraticEvaluator>());
        s.threads = 4;
        const QString four = runToEnd(s, std::make_shared<QuadraticEvaluator>(1500)); // shuffled finishing order
        s.threads = 3;
        const QString three = runToEnd(s, std::make_shared<QuadraticEvaluator>(700));
        QVERIFY(!one.isEmpty() && !four.isEmpty() && !three.isEmpty());
        QCOMPARE(fitnessColumns(four), fitnessColumns(one));
        QCOMPARE(fitnessColumns(three), fitnessColumns(one));
        QCOMPARE(generations(four), generations(one));
        QCOMPARE(generations(three), generations(one));
        QCOMPARE(readLines(four + u"/best.var"_qs), readLines(one + u"/best.var"_qs));
        QCOMPARE(fitnessColumns(one).size(), 9);
        QCOMPARE(generations(one).size(), 8 * 14); // 8 files: name + header + 12 rows
        QCOMPARE(generations(one).front(), u"0001.gen"_qs);
        QCOMPARE(generations(one)[7 * 14], u"0008.gen"_qs);
        // The GA makes progress on this easy landscape.
        const QStringList rows = fitnessColumns(one);
        QVERIFY(rows.last().section(u',', 3).toDouble() > rows[1].section(u',', 3).toDouble());
        // A different seed gives a different run.
        s.seed = 43;
        const QString other = runToEnd(s, std::make_shared<QuadraticEvaluator>());
        QVERIFY(fitnessColumns(other) != fitnessColumns(one));
    }
    void failingIndividualsGetZeroAndAReason_data()
    {
        QTest::addColumn<double>("a");
        QTest::addColumn<double>("b");
        QTest::addColumn<QString>("reason");
        QTest::newRow("nan") << 6.0 << 1.0 << u"trial 0: fitness is nan"_qs;
        QTest::newRow("throws") << -6.0 << 1.0 << u"trial 0: evaluation threw: robot left the world"_qs;
        QTest::newRow("failure") << 0.0 << 7.0 << u"trial 0: world file missing"_qs;
    }
    void failingIndividualsGetZeroAndAReason()
    {
        QFETCH(double, a);
        QFETCH(double, b);
        QFETCH(QString, reason);
        QTemporaryDir tmp;
        ExperimentFile s = quadraticSettings(tmp.path());
        s.generations = 3;
        s.threads = 2;
        VarFile vars = quadraticVars();
        vars.setValue(u"A"_qs, a);
        vars.setValue(u"B"_qs, b);
        std::mutex m;
        std::vector<Evaluation> reported;
        auto evo = Evolution::create(s, vars, std::make_shared<FaultyEvaluator>());
        QVERIFY(evo);
        evo->setOnIndividual([&](int generation, int individual, const Evaluation& e) {
            std::lock_guard lock(m);
            if (generation == 1 && individual == 0)
                reported.push_back(e);
        });
        QCOMPARE(outcome(evo->run()), u"finished"_qs); // the run completes
        const QString dir = evo->runDirectory();
        // Individual 0 of generation 1 is the .var's values unchanged, so it fails.
        QCOMPARE(readLines(dir + u"/0001.gen"_qs)[1].section(u',', 2, 2), u"NaN"_qs);
        QCOMPARE(reported.size(), std::size_t{1});
        QVERIFY(reported[0].failed);
        QCOMPARE(reported[0].failure, reason);
        QVERIFY(evo->history()[0].failures >= 1);
        const QString line = u"generation 1, individual 0 failed: %1; it ranks below every individual that did not fail"_qs.arg(reason);
        bool found = false;
        for (const QString& l : readLines(dir + u"/run.log"_qs))
            found = found || l.endsWith(line);
        QVERIFY2(found, qPrintable(line));
    }
    void negativeFitnessIsAFitness()
    {
        QTemporaryDir tmp;
        ExperimentFile s = quadraticSettings(tmp.path());
        s.generations = 1;
        VarFile vars = quadraticVars();
        vars.setValue(u"A"_qs, 0.0);
        vars.setValue(u"B"_qs, -7.0);
        auto evo = Evolution::create(s, vars, std::make_shared<FaultyEvaluator>());
        QVERIFY(evo);
        QCOMPARE(outcome(evo->run()), u"finished"_qs);
        // Individual 0 (the .var's values) scores -2.5 in both trials: logged, not failed.
        QCOMPARE(readLines(evo->runDirectory() + u"/0001.gen"_qs)[1].section(u',', 2, 2), u"-2.5"_qs);
        for (const QString& l : readLines(evo->runDirectory() + u"/run.log"_qs))
            QVERIFY2(!l.contains(u"individual 0 failed"_qs), qPrintable(l));
        QVERIFY(evo->history()[0].minFitness <= -2.5);
    }
    void stopsAtTheTargetFitness()
    {
        QTemporaryDir tmp;
        ExperimentFile s = quadraticSettings(tmp.path());
        s.generations = 200;
        s.targetFitness = 97.5;
        auto evo = Evolution::create(s, quadraticVars(), std::make_shared<QuadraticEvaluator>());
        QVERIFY(evo);
        QCOMPARE(outcome(evo->run()), u"target"_qs);
        const auto& h = evo->history();
        QVERIFY(h.size() < 200);
        QVERIFY(h.back().maxFitness >= 97.5);
        for (std::size_t g = 0; g + 1 < h.size(); ++g)
            QVERIFY(h[g].maxFitness < 97.5);
        // Resuming a run that reached its target has nothing left to do.
        auto again = Evolution::resume(evo->runDirectory(), s, quadraticVars(), std::make_shared<QuadraticEvaluator>());
        QVERIFY2(again, why(again).constData());
        QCOMPARE(outcome(again->run()), u"target"_qs);
        QCOMPARE(again->history(), h);
    }
    void stopAndContinueGiveTheSameRun()
    {
        QTemporaryDir tmp;
        ExperimentFile s = quadraticSettings(tmp.path());
        s.threads = 2;
        const QString reference = runToEnd(s, std::make_shared<QuadraticEvaluator>());

        auto evo = Evolution::create(s, quadraticVars(), std::make_shared<QuadraticEvaluator>(300));
        QVERIFY(evo);
        Evolution* e = &*evo;
        // Stop after generation 3 from the engine thread …
        evo->setOnGeneration([e](const GenerationStats& g) {
            if (g.generation == 3)
                e->requestStop();
        });
        QCOMPARE(outcome(evo->run()), u"stopped"_qs);
        QCOMPARE(evo->lastGeneration(), 3);
        evo->setOnGeneration({});
        // … and in the middle of generation 6 from a worker thread: generation 6 is abandoned.
        std::atomic<int> inGeneration6{0};
        evo->setOnIndividual([&inGeneration6, e](int generation, int, const Evaluation&) {
            if (generation == 6 && ++inGeneration6 == 3)
                e->requestStop();
        });
        QCOMPARE(outcome(evo->run()), u"stopped"_qs);
        QCOMPARE(evo->lastGeneration(), 5);
        QVERIFY(QFile::exists(evo->runDirectory() + u"/0005.gen"_qs));
        QVERIFY(!QFile::exists(evo->runDirectory() + u"/0006.gen"_qs));
        evo->setOnIndividual({});
        QCOMPARE(outcome(evo->run()), u"finished"_qs);
        QCOMPARE(fitnessColumns(evo->runDirectory()), fitnessColumns(reference));
        QCOMPARE(generations(evo->runDirectory()), generations(reference));
    }
    void pausedEvolutionEvaluatesNothing()
    {
        QTemporaryDir tmp;
        ExperimentFile s = quadraticSettings(tmp.path());
        s.generations = 2;
        auto evo = Evolution::create(s, quadraticVars(), std::make_shared<QuadraticEvaluator>());
        QVERIFY(evo);
        std::atomic<int> evaluated{0};
        evo->setOnIndividual([&](int, int, const Evaluation&) { ++evaluated; });
        evo->setPaused(true);
        QVERIFY(evo->isPaused());
        std::expected<Evolution::Outcome, QString> result = std::unexpected(u"not run"_qs);
        std::thread runner([&] { result = evo->run(); });
        for (int i = 0; i < 50; ++i)
            std::this_thread::yield();
        QCOMPARE(evaluated.load(), 0);
        evo->setPaused(false);
        runner.join();
        QCOMPARE(outcome(result), u"finished"_qs);
        QCOMPARE(evaluated.load(), 24);
    }
    void resumeAfterAKillBetweenGenAndCheckpoint()
    {
        QTemporaryDir tmp;
        ExperimentFile s = quadraticSettings(tmp.path());
        const QString reference = runToEnd(s, std::make_shared<QuadraticEvaluator>());
        // A run of 4 generations, then the debris a kill after writing 0005.gen leaves behind.
        s.generations = 4;
        const QString dir = runToEnd(s, std::make_shared<QuadraticEvaluator>());
        QVERIFY(!dir.isEmpty());
        QFile results(dir + u"/results.csv"_qs);
        QVERIFY(results.open(QIODevice::Append));
        results.write("5,1,2,3,0.5\n6,1,2");
        results.close();
        QFile stale(dir + u"/0005.gen"_qs);
        QVERIFY(stale.open(QIODevice::WriteOnly));
        stale.close();
        // QSaveFile's temporary, left when a kill falls between its link and rename, and a run.log
        // line torn by the kill.
        QFile leftover(dir + u"/checkpoint.json.aB3xYz"_qs);
        QVERIFY(leftover.open(QIODevice::WriteOnly));
        leftover.write("{\"format\": \"bebal-chec");
        leftover.close();
        QFile runLog(dir + u"/run.log"_qs);
        QVERIFY(runLog.open(QIODevice::Append));
        runLog.write("2026-01-01T00:00:00.000 torn by a ki");
        runLog.close();
        // GENERATIONS may grow: the run goes on to 8 as if it had been asked for 8 from the start.
        s.generations = 8;
        s.threads = 3;
        auto evo = Evolution::resume(dir, s, quadraticVars(), std::make_shared<QuadraticEvaluator>(500));
        QVERIFY2(evo, why(evo).constData());
        QCOMPARE(evo->lastGeneration(), 4);
        QCOMPARE(readLines(dir + u"/results.csv"_qs).size(), 5); // cut back to the checkpoint
        QCOMPARE(readLines(dir + u"/results.csv"_qs).back().section(u',', 0, 0), u"4"_qs);
        QVERIFY(QFile::exists(dir + u"/0004.gen"_qs));
        QVERIFY(!QFile::exists(dir + u"/0005.gen"_qs));
        QVERIFY(!QFile::exists(leftover.fileName()));
        QCOMPARE(outcome(evo->run()), u"finished"_qs);
        QCOMPARE(fitnessColumns(dir), fitnessColumns(reference));
        QCOMPARE(generations(dir), generations(reference));
        QCOMPARE(readLines(dir + u"/best.var"_qs), readLines(reference + u"/best.var"_qs));
        bool resumed = false;
        const QStringList logLines = readLines(dir + u"/run.log"_qs);
        for (const QString& l : logLines)
            resumed = resumed || l.endsWith(u"resumed from the checkpoint of generation 4"_qs);
        QVERIFY(resumed);
        QVERIFY(logLines.contains(u"2026-01-01T00:00:00.000 torn by a ki"_qs)); // the next line starts anew
    }
    void resumeRefusesAChangedExperiment()
    {
        QTemporaryDir tmp;
        ExperimentFile s = quadraticSettings(tmp.path());
        s.generations = 2;
        const QString dir = runToEnd(s, std::make_shared<QuadraticEvaluator>());
        QVERIFY(!dir.isEmpty());
        ExperimentFile changed = s;
        changed.seed = 7;
        changed.creep = 0.3;
        VarFile vars = quadraticVars();
        vars.setValue(u"OTHER"_qs, 6);
        vars.setValue(u"A"_qs, 2); // a gene's start value does not matter any more
        auto evo = Evolution::resume(dir, changed, vars, std::make_shared<QuadraticEvaluator>());
        QVERIFY(!evo);
        QCOMPARE(evo.error(), u"cannot resume '%1': the experiment changed since the run started "
                              "(CREEP, SEED, variable OTHER); restore the old values or start a new run"_qs.arg(dir));
        // THREADS, GENERATIONS and TARGET_FITNESS may change.
        ExperimentFile fine = s;
        fine.threads = 2;
        fine.generations = 3;
        fine.targetFitness = 1000;
        QVERIFY(Evolution::resume(dir, fine, quadraticVars(), std::make_shared<QuadraticEvaluator>()));

        auto missing = Evolution::resume(tmp.path() + u"/nothing"_qs, s, quadraticVars(), std::make_shared<QuadraticEvaluator>());
        QVERIFY(!missing);
        QCOMPARE(missing.error(), tmp.path() + u"/nothing/checkpoint.json: no checkpoint (the run did not complete a "
                                                "generation; start it again)"_qs);
        QFile damaged(dir + u"/checkpoint.json"_qs);
        QVERIFY(damaged.open(QIODevice::ReadOnly));
        QJsonObject root = QJsonDocument::fromJson(damaged.readAll()).object();
        damaged.close();
        QCOMPARE(root.value(u"generation"_qs).toInt(), 2);
        QCOMPARE(root.value(u"version"_qs).toInt(), 2);
        root.insert(u"generation"_qs, 5);
        QVERIFY(damaged.open(QIODevice::WriteOnly | QIODevice::Truncate));
        damaged.write(QJsonDocument(root).toJson());
        damaged.close();
        auto broken = Evolution::resume(dir, s, quadraticVars(), std::make_shared<QuadraticEvaluator>());
        QVERIFY(!broken);
        QCOMPARE(broken.error(), dir + u"/checkpoint.json: 'history' does not have 5 entries; the checkpoint is damaged"_qs);
    }
    void resumeRefusesARunNumberedFromZero()
    {
        // A run folder written when generations were numbered from 0 is refused, never read
        // with every generation shifted by one: by its 0000.gen, or its version 1 checkpoint.
        QTemporaryDir tmp;
        ExperimentFile s = quadraticSettings(tmp.path());
        s.generations = 2;
        const QString dir = runToEnd(s, std::make_shared<QuadraticEvaluator>());
        QVERIFY(!dir.isEmpty());
        const QString refusal = dir + u": this run numbers its generations from 0 (its first is 0000.gen); this bebal "
                                      "numbers them from 1, as the thesis does (0001.gen), and cannot resume or replay it: "
                                      "start a new run"_qs;
        QCOMPARE(Checkpoint::oldNumberingMessage(dir), refusal);

        QVERIFY(QFile::copy(dir + u"/0001.gen"_qs, dir + u"/0000.gen"_qs));
        auto withZero = Evolution::resume(dir, s, quadraticVars(), std::make_shared<QuadraticEvaluator>());
        QVERIFY(!withZero);
        QCOMPARE(withZero.error(), refusal);
        QVERIFY(QFile::remove(dir + u"/0000.gen"_qs));
        QVERIFY(Checkpoint::load(dir));

        QFile file(dir + u"/checkpoint.json"_qs);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QJsonObject root = QJsonDocument::fromJson(file.readAll()).object();
        file.close();
        root.insert(u"version"_qs, 1);
        QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        file.write(QJsonDocument(root).toJson());
        file.close();
        auto version1 = Evolution::resume(dir, s, quadraticVars(), std::make_shared<QuadraticEvaluator>());
        QVERIFY(!version1);
        QCOMPARE(version1.error(), refusal);
        // Nothing was touched: results.csv still has its two generations.
        QCOMPARE(readLines(dir + u"/results.csv"_qs).size(), 3);
    }
    void movementRecorderNamesItsFiles()
    {
        QCOMPARE(MovementRecorder::bestFileName(3, u"robot1"_qs), u"0003_robot1.csv"_qs);
        QCOMPARE(MovementRecorder::individualFileName(12, 5, 0, u"robot1"_qs), u"0012_005_robot1.csv"_qs);
        QCOMPARE(MovementRecorder::individualFileName(1, 0, 2, u"position_0"_qs), u"0001_000_t2_position_0.csv"_qs);
        QCOMPARE(MovementRecorder::folder(u"/x/run_0001"_qs), u"/x/run_0001/movement"_qs);
        QCOMPARE(MovementRecorder::mode(QString()), MovementRecorder::Mode::Best);
        QCOMPARE(MovementRecorder::mode(u"all"_qs), MovementRecorder::Mode::All);
        QCOMPARE(MovementRecorder::mode(u"None"_qs), MovementRecorder::Mode::None);
        QCOMPARE(RunLog::generationFileName(1), u"0001.gen"_qs);
        QCOMPARE(RunLog::generationFileName(12345), u"12345.gen"_qs);
    }
    void createChecksTheSettings()
    {
        QTemporaryDir tmp;
        ExperimentFile s = quadraticSettings(tmp.path());
        s.genes[1] = u"OTHR"_qs;
        auto a = Evolution::create(s, quadraticVars(), std::make_shared<QuadraticEvaluator>());
        QVERIFY(!a);
        QCOMPARE(a.error(), u"gene 'OTHR' is not a variable of the .var file (did you mean 'OTHER'?)"_qs);
        s = quadraticSettings(tmp.path());
        s.geneRanges.removeLast();
        QCOMPARE(Evolution::create(s, quadraticVars(), std::make_shared<QuadraticEvaluator>()).error(),
                 u"GENE_RANGES has 2 ranges for 3 genes: give one range per gene"_qs);
        QCOMPARE(QDir(tmp.path()).entryList(QDir::Dirs | QDir::NoDotAndDotDot), QStringList{}); // nothing made
    }
};

QTEST_GUILESS_MAIN(TestEvolution)
#include "tst_evolution.moc"
