// Faults during an evolution on the real trial path (world, controller, custom C++ behaviours,
// fitness expressions): each gives a clear message, marks the individual failed or stops the
// run with its checkpoint and logs whole (issue 12, items 3 and 6).

#include "core/control/custombehaviour.h"
#include "core/control/registry.h"
#include "core/control/robotio.h"
#include "core/evolve/checkpoint.h"
#include "core/evolve/evolution.h"
#include "core/evolve/trialevaluator.h"
#include "tests/evolve/evolvetestutil.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <stdexcept>

using namespace bebal;
using bebal::test::readLines;
using bebal::test::why;

namespace {

// An open 6 m arena with one robot in the middle; nothing to bump into.
const char* kWorld = R"(# fault test arena
size [6 6]
interval_sim 100
position
(
  name "r1"
  pose [0 0 0 0]
  size [0.4 0.4 0.2]
)
)";

// One custom behaviour with the gene as its argument; it always fires.
const char* kBehaviours = R"(<?xml version="1.0"?>
<bbl>
  <Robots><Robot name="r1" host="localhost" port="6665"/></Robots>
  <Behaviours>
    <Behaviour name="%1" type="custom">
      <Argument value="VAR_X"/>
      <Conditions>
        <Condition type="simulation"><Constraint value="SIM_TIME_GREATER_THAN"/><Constraint value="-1"/></Condition>
      </Conditions>
    </Behaviour>
  </Behaviours>
</bbl>
)";

/// Throws when its argument (the gene) is above 0.5.
struct Explode : CustomBehaviour {
    Status run(CustomContext& context, std::span<const double> args) override
    {
        if (args[0] > 0.5)
            throw std::runtime_error("the sensor array is on fire");
        context.io.setMotion(args[0], 0);
        return Status::Done;
    }
};

/// Blocks until released while armed: a behaviour that never returns, until the test ends.
struct Gate {
    std::mutex mutex;
    std::condition_variable released;
    bool open = false;
    std::atomic<bool> armed{false};
    std::atomic<int> waiting{0};
    void release()
    {
        {
            std::lock_guard lock(mutex);
            open = true;
        }
        released.notify_all();
    }
};
Gate g_gate;

struct Hang : CustomBehaviour {
    Status run(CustomContext&, std::span<const double>) override
    {
        if (g_gate.armed.load()) {
            ++g_gate.waiting;
            std::unique_lock lock(g_gate.mutex);
            g_gate.released.wait(lock, [] { return g_gate.open; });
        }
        return Status::Done;
    }
};

std::shared_ptr<Registry> registryWith(const QString& name)
{
    auto registry = Registry::createDefault();
    const ArgSpec x{u"x"_qs, ArgKind::Number, {}, {}, {}};
    if (name == u"explode")
        registry->registerCustomBehaviour(name, u"throws above 0.5"_qs, {x}, [] { return std::make_unique<Explode>(); });
    else
        registry->registerCustomBehaviour(name, u"never returns while armed"_qs, {x}, [] { return std::make_unique<Hang>(); });
    return registry;
}

void write(const QString& path, const QString& text)
{
    QFile f(path);
    QVERIFY2(f.open(QIODevice::WriteOnly | QIODevice::Truncate), qPrintable(path));
    f.write(text.toUtf8());
}

/// An experiment in `dir`: faults.exp, .world, .xml (custom behaviour `behaviour`), .var.
QString makeExperiment(const QString& dir, const QString& behaviour, const QString& fitness, int generations = 2, const QString& extra = {})
{
    write(dir + u"/faults.world"_qs, QString::fromUtf8(kWorld));
    write(dir + u"/faults.xml"_qs, QString::fromUtf8(kBehaviours).arg(behaviour));
    write(dir + u"/faults.var"_qs, u"VAR_X 0.9\n"_qs);
    const QString exp = dir + u"/faults.exp"_qs;
    write(exp, QStringLiteral("POPULATION_SIZE 8\nGENERATIONS %3\nNUM_ELITE 1\nTOURNAMENT_SIZE 2\nCROSSOVER_RATE 0.5\n"
                              "MUTATION_RATE 0.5\nCREEP 1\nSEED 11\nTHREADS 2\nWORLD faults.world\nBEHAVIOURS-FILE faults.xml\n"
                              "VAR-FILE faults.var\nGENES VAR_X\nGENE_RANGES 0.0-1.0\nMAX_SIM_TIME 1\nLOG_FOLDER log\nFITNESS %1\n%2")
                  .arg(fitness, extra, QString::number(generations)));
    return exp;
}

struct Loaded {
    LoadedExperiment experiment;
    std::shared_ptr<TrialEvaluator> evaluator;
};

std::optional<Loaded> load(const QString& exp, std::shared_ptr<Registry> registry)
{
    auto e = loadExperiment(exp, std::move(registry));
    if (!e) {
        for (const Diagnostic& d : e.error())
            qWarning() << d.toString();
        return std::nullopt;
    }
    auto evaluator = TrialEvaluator::create(*e);
    if (!evaluator)
        return std::nullopt;
    return Loaded{std::move(*e), std::move(*evaluator)};
}

/// The rows of NNNN.gen as {gene, fitness text}.
QList<std::pair<double, QString>> rows(const QString& genFile)
{
    QList<std::pair<double, QString>> out;
    const QStringList lines = readLines(genFile);
    for (qsizetype i = 1; i < lines.size(); ++i) {
        const QStringList cells = lines[i].split(u',');
        out.append({cells.value(3).toDouble(), cells.value(2)});
    }
    return out;
}

} // namespace

class TestFaults : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void throwingBehaviourFailsItsIndividualAndTheRunGoesOn()
    {
        QTemporaryDir tmp;
        auto loaded = load(makeExperiment(tmp.path(), u"explode"_qs, u"1 + DISTANCE_TRAVELLED"_qs), registryWith(u"explode"_qs));
        QVERIFY(loaded);
        QStringList log;
        auto evo = Evolution::create(loaded->experiment.settings, loaded->experiment.run.variables, loaded->evaluator,
                                     loaded->experiment.run.inputFiles);
        QVERIFY2(evo, why(evo).constData());
        evo->setOnLog([&](const QString& m) { log << m; });
        auto outcome = evo->run();
        QVERIFY2(outcome, why(outcome).constData());
        QCOMPARE(*outcome, Evolution::Outcome::Finished);
        QCOMPARE(evo->lastGeneration(), 2);

        // Individual 0 is the .var's 0.9: it throws, and run.log says who, where and what.
        const QString expected = u"generation 1, individual 0 failed: robot 'r1', behaviour 'explode', at 0.0 s of simulated time "
                                 "threw: the sensor array is on fire; it ranks below every individual that did not fail"_qs;
        QVERIFY2(log.contains(expected), qPrintable(log.join(u'\n')));
        const QStringList runLog = readLines(evo->runDirectory() + u"/run.log"_qs);
        QVERIFY(std::any_of(runLog.begin(), runLog.end(), [&](const QString& l) { return l.endsWith(expected); }));
        // In every generation, exactly the individuals whose gene is above 0.5 failed (NaN in .gen).
        int failed = 0, succeeded = 0;
        for (int g = 1; g <= 2; ++g) {
            for (const auto& [gene, fitness] : rows(evo->runDirectory() + QStringLiteral("/%1.gen").arg(g, 4, 10, QLatin1Char('0')))) {
                QCOMPARE(fitness == u"NaN"_qs, gene > 0.5);
                (gene > 0.5 ? failed : succeeded)++;
            }
            QCOMPARE(evo->history()[static_cast<std::size_t>(g - 1)].failures,
                     static_cast<int>(std::count_if(log.begin(), log.end(), [&](const QString& l) {
                         return l.startsWith(QStringLiteral("generation %1, individual").arg(g)) && l.contains(u" failed: "_qs);
                     })));
        }
        QVERIFY(failed > 0);
        QVERIFY(succeeded > 0);
        QVERIFY(evo->best().generation >= 1);
        QVERIFY(evo->best().genes[0] <= 0.5);
    }

    void nanFitnessNamesTheExpressionAndItsValues()
    {
        QTemporaryDir tmp;
        // The robot stands still (speed = gene ≤ 0.5 … it moves; the fitness divides by COLLISIONS = 0).
        auto loaded = load(makeExperiment(tmp.path(), u"hang"_qs, u"NR_OF_BLOCKS_DROPPED / COLLISIONS"_qs), registryWith(u"hang"_qs));
        QVERIFY(loaded);
        const Evaluation e = loaded->evaluator->evaluate(std::vector<double>{0.2}, 1);
        QVERIFY(e.failed);
        QCOMPARE(e.failure, u"FITNESS 'NR_OF_BLOCKS_DROPPED / COLLISIONS' is nan (NR_OF_BLOCKS_DROPPED = 0, COLLISIONS = 0)"_qs);
        QCOMPARE(e.fitness, 0.0);

        QTemporaryDir tmp2;
        auto inf = load(makeExperiment(tmp2.path(), u"hang"_qs, u"VAR_X / NR_OF_BLOCKS_DROPPED"_qs), registryWith(u"hang"_qs));
        QVERIFY(inf);
        const Evaluation i = inf->evaluator->evaluate(std::vector<double>{0.25}, 1);
        QVERIFY(i.failed);
        QCOMPARE(i.failure, u"FITNESS 'VAR_X / NR_OF_BLOCKS_DROPPED' is inf (NR_OF_BLOCKS_DROPPED = 0, VAR_X = 0.25)"_qs);

        // Through the GA: every individual failed, the run still completes and says so.
        auto evo = Evolution::create(loaded->experiment.settings, loaded->experiment.run.variables, loaded->evaluator);
        QVERIFY2(evo, why(evo).constData());
        auto outcome = evo->run();
        QVERIFY2(outcome, why(outcome).constData());
        QCOMPARE(evo->history().front().failures, 8);
        QCOMPARE(evo->best().generation, 0); // nobody succeeded: no best individual
        QVERIFY(!QFile::exists(evo->runDirectory() + u"/best.var"_qs));
        auto checkpoint = Checkpoint::load(evo->runDirectory());
        QVERIFY2(checkpoint, why(checkpoint).constData());
        QCOMPARE(checkpoint->failed, std::vector<bool>(8, true));
        QCOMPARE(checkpoint->best.generation, 0);
    }

    void negativeFitnessCountsAsFitness()
    {
        QTemporaryDir tmp;
        // Larger genes are worse: the best individual has the smallest gene, all fitness < 0.
        auto loaded = load(makeExperiment(tmp.path(), u"hang"_qs, u"-1 - VAR_X"_qs), registryWith(u"hang"_qs));
        QVERIFY(loaded);
        auto evo = Evolution::create(loaded->experiment.settings, loaded->experiment.run.variables, loaded->evaluator);
        QVERIFY2(evo, why(evo).constData());
        QStringList log;
        evo->setOnLog([&](const QString& m) { log << m; });
        QVERIFY(evo->run());
        QVERIFY2(!log.join(u'\n').contains(u"failed"_qs), qPrintable(log.join(u'\n')));
        for (const GenerationStats& s : evo->history()) {
            QCOMPARE(s.failures, 0);
            QVERIFY(s.maxFitness < 0);
            QVERIFY(s.minFitness <= s.avgFitness && s.avgFitness <= s.maxFitness);
            QCOMPARE(s.maxFitness, -1 - s.best[0]);
        }
        QCOMPARE(evo->best().fitness, -1 - evo->best().genes[0]);
        const QList<std::pair<double, QString>> first = rows(evo->runDirectory() + u"/0001.gen"_qs);
        QCOMPARE(first.size(), 8);
        for (const auto& [gene, fitness] : first)
            QCOMPARE(fitness.toDouble(), -1 - gene);
    }

    void trialThatNeverReturnsStopsTheRunAtTheWallLimit()
    {
        QTemporaryDir tmp;
        auto loaded = load(makeExperiment(tmp.path(), u"hang"_qs, u"1"_qs, 3, u"TRIAL_WALL_LIMIT 0.5\n"_qs),
                           registryWith(u"hang"_qs));
        QVERIFY(loaded);
        QCOMPARE(loaded->experiment.settings.trialWallLimitSeconds(), 0.5);
        std::weak_ptr<const TrialEvaluator> alive = loaded->evaluator;
        QString runDir;
        std::expected<Evolution::Outcome, QString> outcome;
        QStringList log;
        {
            auto evo = Evolution::create(loaded->experiment.settings, loaded->experiment.run.variables, loaded->evaluator);
            QVERIFY2(evo, why(evo).constData());
            loaded.reset();
            runDir = evo->runDirectory();
            evo->setOnLog([&](const QString& m) { log << m; });
            // Generation 1 completes; from generation 2 on, the behaviour never returns.
            evo->setOnGeneration([](const GenerationStats&) { g_gate.armed = true; });
            outcome = evo->run();
        }
        QVERIFY(!outcome);
        QVERIFY2(outcome.error().startsWith(u"generation 2, individual "_qs), qPrintable(outcome.error()));
        QVERIFY2(outcome.error().contains(u"of wall-clock time, more than TRIAL_WALL_LIMIT (0.5 s): robot 'r1' is in its control "
                                          "cycle at 0.0 s of simulated time: its custom behaviour 'hang' did not return; the run "
                                          "is stopped and its checkpoint and logs hold generation 1, the last completed one"_qs),
                 qPrintable(outcome.error()));
        QVERIFY(log.contains(outcome.error()));
        QVERIFY(readLines(runDir + u"/run.log"_qs).last().endsWith(outcome.error()));
        // What is on disk is generation 1, whole.
        auto checkpoint = Checkpoint::load(runDir);
        QVERIFY2(checkpoint, why(checkpoint).constData());
        QCOMPARE(checkpoint->generation, 1);
        QCOMPARE(readLines(runDir + u"/results.csv"_qs).size(), 2);
        QVERIFY(!QFile::exists(runDir + u"/0002.gen"_qs));
        QVERIFY(g_gate.waiting.load() >= 1);

        // Let the abandoned trials finish: the pool and evaluator they hold are then released.
        g_gate.release();
        QTRY_VERIFY_WITH_TIMEOUT(alive.expired(), 60000);
    }

    void wallLimitIsAnExpKey()
    {
        auto bad = ExperimentFile::parse(u"TRIAL_WALL_LIMIT -1\n"_qs, u"x.exp"_qs);
        QVERIFY(!bad);
        QCOMPARE(bad.error().front().toString(),
                 u"x.exp:1:18: TRIAL_WALL_LIMIT must be at least 0 (seconds of wall-clock time per trial; 0 = no limit), not '-1'"_qs);
        auto unset = ExperimentFile::parse(QString(), u"x.exp"_qs);
        QVERIFY(unset);
        QCOMPARE(unset->trialWallLimitSeconds(), ExperimentFile::kDefaultTrialWallLimit);
        auto off = ExperimentFile::parse(u"TRIAL_WALL_LIMIT 0\n"_qs, u"x.exp"_qs);
        QVERIFY(off);
        QCOMPARE(off->trialWallLimitSeconds(), 0.0);
        // Not part of the experiment's identity: a run may be resumed with another limit.
        VarFile vars = *VarFile::parse(u"VAR_X 1\n"_qs, u"x.var"_qs);
        QCOMPARE(*Checkpoint::fingerprint(*unset, vars), *Checkpoint::fingerprint(*off, vars));
    }

    void fileChangedDuringTheRunIsReportedOnceAndTheRunKeepsItsVersion()
    {
        QTemporaryDir tmp, reference;
        const QString fitness = u"1 + DISTANCE_TRAVELLED"_qs;
        auto straight = load(makeExperiment(reference.path(), u"explode"_qs, fitness, 3), registryWith(u"explode"_qs));
        QVERIFY(straight);
        auto ref = Evolution::create(straight->experiment.settings, straight->experiment.run.variables, straight->evaluator,
                                     straight->experiment.run.inputFiles);
        QVERIFY(ref && ref->run());

        const QString exp = makeExperiment(tmp.path(), u"explode"_qs, fitness, 3);
        auto loaded = load(exp, registryWith(u"explode"_qs));
        QVERIFY(loaded);
        auto evo = Evolution::create(loaded->experiment.settings, loaded->experiment.run.variables, loaded->evaluator,
                                     loaded->experiment.run.inputFiles);
        QVERIFY2(evo, why(evo).constData());
        QStringList log;
        evo->setOnLog([&](const QString& m) { log << m; });
        const QString world = tmp.path() + u"/faults.world"_qs;
        // After generation 1 the world gets a wall across the robot's path.
        evo->setOnGeneration([&](const GenerationStats& g) {
            if (g.generation == 1)
                write(world, QString::fromUtf8(kWorld) + u"model ( pose [0.5 0 0 0] size [0.2 4 0.5] )\n"_qs);
        });
        QVERIFY(evo->run());
        const QString notice = QStringLiteral("'%1' changed on disk since the run loaded it; the run goes on with the version it "
                                              "loaded (a resume or replay checks it against the run's fingerprint)")
                                   .arg(world);
        QCOMPARE(log.count(notice), 1);
        // The run kept the world it loaded: the same results as the run that saw no change.
        QCOMPARE(test::fitnessColumns(evo->runDirectory()), test::fitnessColumns(ref->runDirectory()));
        QCOMPARE(test::generations(evo->runDirectory()), test::generations(ref->runDirectory()));

        // Resuming (or extending) the run with the changed world is refused, naming it.
        auto again = load(exp, registryWith(u"explode"_qs));
        QVERIFY(again);
        ExperimentFile more = again->experiment.settings;
        more.generations = 4;
        auto resumed = Evolution::resume(evo->runDirectory(), more, again->experiment.run.variables, again->evaluator,
                                         again->experiment.run.inputFiles);
        QVERIFY(!resumed);
        QCOMPARE(resumed.error(), QStringLiteral("cannot resume '%1': the experiment changed since the run started (contents of WORLD); "
                                                 "restore the old values or start a new run")
                                      .arg(evo->runDirectory()));
    }

    void fingerprintCoversEveryFileTheRunReads_data()
    {
        QTest::addColumn<QString>("edited");
        QTest::addColumn<QString>("key");
        // The thesis example: PLAYER_CONFIG names the world, which includes three files and a bitmap.
        QTest::newRow("world named by the cfg") << u"avoid_example.world"_qs << u"contents of avoid_example.world"_qs;
        QTest::newRow("included file") << u"include/pioneer.inc"_qs << u"contents of include/pioneer.inc"_qs;
        QTest::newRow("bitmap") << u"bitmaps/cave.png"_qs << u"contents of bitmaps/cave.png"_qs;
        QTest::newRow("cfg") << u"avoid_example.cfg"_qs << u"contents of PLAYER_CONFIG"_qs;
        QTest::newRow("behaviours") << u"avoid_example.xml"_qs << u"contents of BEHAVIOURS-FILE"_qs;
    }
    void fingerprintCoversEveryFileTheRunReads()
    {
        QFETCH(QString, edited);
        QFETCH(QString, key);
        QTemporaryDir tmp;
        const QString dir = tmp.path();
        const QString source = QStringLiteral(BEBAL_TEST_DATA "/thesis");
        for (const QString& name : {u"avoid_example.cfg"_qs, u"avoid_example.world"_qs, u"avoid_example.xml"_qs, u"avoid_example.var"_qs,
                                    u"include/pioneer.inc"_qs, u"include/map.inc"_qs, u"include/sick.inc"_qs, u"bitmaps/cave.png"_qs}) {
            QDir().mkpath(QFileInfo(dir + u'/' + name).absolutePath());
            QVERIFY(QFile::copy(source + u'/' + name, dir + u'/' + name));
        }
        const QString exp = dir + u"/avoid.exp"_qs;
        write(exp, u"POPULATION_SIZE 3\nNUM_ELITE 1\nGENERATIONS 1\nPLAYER_CONFIG avoid_example.cfg\nBEHAVIOURS-FILE avoid_example.xml\n"
                   "VAR-FILE avoid_example.var\nGENES VAR_AVOID_SONAR_MIN\nGENE_RANGES 0.1-2.0\nMAX_SIM_TIME 1\n"
                   "FITNESS DISTANCE_TRAVELLED\nLOG_FOLDER log\n"_qs);
        auto loaded = load(exp, Registry::createDefault());
        QVERIFY(loaded);
        QStringList relative;
        for (const QString& f : loaded->experiment.run.inputFiles)
            relative << QDir(dir).relativeFilePath(f);
        QCOMPARE(relative, (QStringList{u"avoid_example.cfg"_qs, u"avoid_example.world"_qs, u"include/pioneer.inc"_qs, u"include/map.inc"_qs,
                                        u"include/sick.inc"_qs, u"bitmaps/cave.png"_qs, u"avoid_example.xml"_qs, u"avoid_example.var"_qs}));
        auto evo = Evolution::create(loaded->experiment.settings, loaded->experiment.run.variables, loaded->evaluator,
                                     loaded->experiment.run.inputFiles);
        QVERIFY2(evo, why(evo).constData());
        QVERIFY(evo->run());
        const QString runDir = evo->runDirectory();

        QFile f(dir + u'/' + edited);
        QVERIFY(f.open(QIODevice::Append));
        f.write(edited.endsWith(u".png"_qs)   ? QByteArray("trailing bytes after IEND")
                : edited.endsWith(u".xml"_qs) ? QByteArray("<!-- edited -->\n")
                                              : QByteArray("\n# edited\n"));
        f.close();
        auto again = load(exp, Registry::createDefault());
        QVERIFY(again);
        ExperimentFile more = again->experiment.settings;
        more.generations = 2;
        auto resumed = Evolution::resume(runDir, more, again->experiment.run.variables, again->evaluator, again->experiment.run.inputFiles);
        QVERIFY(!resumed);
        QCOMPARE(resumed.error(), QStringLiteral("cannot resume '%1': the experiment changed since the run started (%2); "
                                                 "restore the old values or start a new run")
                                      .arg(runDir, key));
    }

    void unreadableFileIsAnErrorNotAnEmptyHash()
    {
        auto settings = ExperimentFile::parse(u"GENES VAR_X\nGENE_RANGES 0-1\n"_qs, u"/tmp/x.exp"_qs);
        QVERIFY(settings);
        const VarFile vars = *VarFile::parse(u"VAR_X 1\n"_qs, u"x.var"_qs);
        auto f = Checkpoint::fingerprint(*settings, vars, {u"/nonexistent/bitmaps/cave.png"_qs});
        QVERIFY(!f);
        QCOMPARE(f.error(), u"cannot read '/nonexistent/bitmaps/cave.png': No such file or directory"_qs);
        auto world = ExperimentFile::parse(u"WORLD /nonexistent/arena.world\n"_qs, u"/tmp/x.exp"_qs);
        QVERIFY(world);
        QCOMPARE(Checkpoint::fingerprint(*world, vars).error(), u"cannot read '/nonexistent/arena.world': No such file or directory"_qs);
    }

    void olderFingerprintsAreComparedOnWhatTheyHave()
    {
        const QMap<QString, QString> old{{u"SEED"_qs, u"1"_qs}, {u"contents of WORLD"_qs, u"aa"_qs}};
        QMap<QString, QString> now = old;
        now.insert(u"input files"_qs, u"walls.inc"_qs);
        now.insert(u"contents of walls.inc"_qs, u"bb"_qs);
        QCOMPARE(Checkpoint::differences(old, now), QStringList());
        now.insert(u"contents of WORLD"_qs, u"cc"_qs);
        QCOMPARE(Checkpoint::differences(old, now), QStringList{u"contents of WORLD"_qs});
        // Between two new fingerprints, a file in one only is a difference.
        QMap<QString, QString> later = now;
        later.remove(u"contents of walls.inc"_qs);
        QCOMPARE(Checkpoint::differences(now, later), QStringList{u"contents of walls.inc"_qs});
    }
};

QTEST_GUILESS_MAIN(TestFaults)
#include "tst_faults.moc"
