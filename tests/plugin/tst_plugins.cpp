// Plugins (core/plugin): the loader's errors for every kind of bad plugin, registration into
// the registry like built-ins, plugin sensors and behaviours in trials, fitness functions and
// abort conditions reading the world, a throwing plugin failing only its trial, and the
// determinism of the plugins' generators across seeds and thread counts.
#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/control/worldreader.h"
#include "core/evolve/evaluatorpool.h"
#include "core/evolve/trialevaluator.h"
#include "core/experiment/experimentloader.h"
#include "core/experiment/setup.h"
#include "core/experiment/trial.h"
#include "core/experiment/trialfunctionvalues.h"
#include "core/formats/experimentfile.h"
#include "core/plugin/crashreport.h"
#include "core/plugin/pluginloader.h"
#include "core/plugin/pluginsetup.h"

#include <QDir>
#include <QProcess>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <csignal>

using namespace bebal;

namespace {

const QString kGood = QStringLiteral(TP_GOOD_PATH);
const QString kCompass = QStringLiteral(COMPASS_PLUGIN_PATH);
const QString kCompassFolder = QStringLiteral(BEBAL_SOURCE_DIR "/examples/plugin-compass");

std::shared_ptr<Registry> registryWith(const QStringList& plugins)
{
    auto registry = Registry::createDefault();
    PluginLoader loader(*registry);
    for (const QString& p : plugins) {
        auto loaded = loader.load({p});
        if (!loaded)
            qFatal("%s", qPrintable(loaded.error().toString()));
    }
    return registry;
}

void write(const QString& path, const QString& text)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(text.toUtf8());
}

/// A controller with one behaviour calling `calls` (XML) whenever `condition` (XML) holds, for
/// robot1 of the compass example's world.
QString controller(const QString& condition, const QString& calls)
{
    return QStringLiteral(R"(<?xml version="1.0"?>
<bbl><Robots><Robot name="robot1" host="localhost" port="6665"/><Robot name="robot2" host="localhost" port="6666"/></Robots><Behaviours>
<Behaviour name="act"><Conditions>%1</Conditions><Calls>%2</Calls></Behaviour>
<Behaviour name="rest"><Conditions><Condition type="simulation"><Constraint value="SIM_TIME_GREATER_THAN"/><Constraint value="-1"/></Condition></Conditions>
<Calls><Call behaviour="move"><Argument value="0.3"/><Argument value="0"/></Call></Calls></Behaviour>
</Behaviours></bbl>
)").arg(condition, calls);
}

std::shared_ptr<TrialSetup> compile(const QTemporaryDir& dir, const QString& xml, std::shared_ptr<const Registry> registry, double seconds = 5)
{
    write(dir.filePath(QStringLiteral("c.xml")), xml);
    RunFiles files;
    files.world = kCompassFolder + QStringLiteral("/compass.world");
    files.behaviours = dir.filePath(QStringLiteral("c.xml"));
    auto run = loadRun(files, std::move(registry));
    if (!run) {
        for (const Diagnostic& d : run.error())
            qWarning("%s", qPrintable(d.toString()));
        return {};
    }
    run->setup->maxSimTime = seconds;
    return run->setup;
}

/// The compass example's world in `dir`, its includes made absolute (so that an .exp there runs).
void copyCompassWorld(const QTemporaryDir& dir)
{
    QFile f(kCompassFolder + QStringLiteral("/compass.world"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    // Its includes ("bebal/pioneer.inc" …) are found by name through the world search path.
    write(dir.filePath(QStringLiteral("compass.world")), QString::fromUtf8(f.readAll()));
}

/// Every robot's pose after the trial, as text (exact doubles).
QString poses(Trial& trial)
{
    QStringList out;
    const WorldReader& w = trial.worldReader();
    for (int r = 0; r < w.robotCount(); ++r) {
        const WorldPose p = w.robot(r).pose;
        out << QStringLiteral("%1 %2 %3").arg(p.x, 0, 'g', 17).arg(p.y, 0, 'g', 17).arg(p.heading, 0, 'g', 17);
    }
    return out.join(u'\n');
}

} // namespace

class TestPlugins : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void aMissingFileIsNamed()
    {
        auto registry = Registry::createDefault();
        auto loaded = PluginLoader(*registry).load({QStringLiteral("/nowhere/libcompass.so")});
        QVERIFY(!loaded);
        QCOMPARE(loaded.error().toString(),
                 u"/nowhere/libcompass.so: no such file (give the plugin's .so; a relative path is relative to the working folder)"_qs);
    }
    void aFileThatIsNoLibraryIsRefused()
    {
        QTemporaryDir dir;
        const QString text = dir.filePath(QStringLiteral("libnotes.so"));
        write(text, QStringLiteral("just some notes\n"));
        auto registry = Registry::createDefault();
        auto loaded = PluginLoader(*registry).load({text});
        QVERIFY(!loaded);
        QCOMPARE(loaded.error().file, text);
        QVERIFY2(loaded.error().message.startsWith(u"cannot be loaded: "_qs), qPrintable(loaded.error().message));
        QVERIFY2(loaded.error().message.contains(u"invalid ELF header"_qs) || loaded.error().message.contains(u"file too short"_qs),
                 qPrintable(loaded.error().message));
    }
    void aLibraryWithoutTheEntryPointIsNotAPlugin()
    {
        auto registry = Registry::createDefault();
        auto loaded = PluginLoader(*registry).load({QStringLiteral(TP_NOENTRY_PATH)});
        QVERIFY(!loaded);
        QCOMPARE(loaded.error().toString(),
                 QStringLiteral(TP_NOENTRY_PATH ": not a Bebal plugin: it exports no bebal_plugin_register "
                                "(define it with BEBAL_PLUGIN(yourRegisterFunction), core/plugin/plugin.h)"));
    }
    void aWrongApiVersionIsRefusedBeforeAnythingRuns()
    {
        // The plugin's register function aborts the process: it must never be called.
        auto registry = Registry::createDefault();
        auto loaded = PluginLoader(*registry).load({QStringLiteral(TP_WRONGVERSION_PATH)});
        QVERIFY(!loaded);
        QCOMPARE(loaded.error().message,
                 u"built for plugin API version 99, but this Bebal has version 1: rebuild the plugin against this Bebal's SDK"_qs);
    }
    void takenNamesFailTheWholeRegistration()
    {
        auto registry = Registry::createDefault();
        const qsizetype constants = registry->constants().size();
        auto loaded = PluginLoader(*registry).load({QStringLiteral(TP_DUPLICATE_PATH)});
        QVERIFY(!loaded);
        QCOMPARE(loaded.error().message,
                 u"registration failed: sensor 'sonar' is already registered (built in); behaviour 'move' is already registered (built in); "
                 "fitness function 'COLLISIONS' has the name of a built-in metric"_qs);
        // Nothing of it was added, not even its one good constant.
        QCOMPARE(registry->constants().size(), constants);
        QVERIFY(!registry->constant(u"UNIQUE_TO_DUPLICATE"_qs));
        QVERIFY(!registry->extended());
        QVERIFY(registry->pluginFiles().isEmpty());
    }
    void aSecondPluginCannotTakeAFirstPluginsNames()
    {
        QTemporaryDir dir;
        const QString copy = dir.filePath(QStringLiteral("libother.so"));
        QVERIFY(QFile::copy(kGood, copy));
        auto registry = registryWith({kGood});
        auto loaded = PluginLoader(*registry).load({copy});
        QVERIFY(!loaded);
        QVERIFY2(loaded.error().message.startsWith(u"registration failed: constant 'COIN_HEADS' is already registered (by libtp_good.so); "
                                                   "sensor 'coin' is already registered (by libtp_good.so)"_qs),
                 qPrintable(loaded.error().message));
    }
    void aThrowingOrFailingRegistrationIsAnError()
    {
        auto registry = Registry::createDefault();
        PluginLoader loader(*registry);
        auto threw = loader.load({QStringLiteral(TP_THROWS_PATH)});
        QVERIFY(!threw);
        QCOMPARE(threw.error().message, u"its registration threw: cannot open compass.cal"_qs);
        QVERIFY(!registry->constant(u"NEVER_ADDED"_qs));
        auto failed = loader.load({QStringLiteral(TP_FAILS_PATH)});
        QVERIFY(!failed);
        QCOMPARE(failed.error().message, u"registration failed: needs a licence file"_qs);
        auto bad = loader.load({QStringLiteral(TP_BADGROUP_PATH)});
        QVERIFY(!bad);
        QCOMPARE(bad.error().message,
                 u"registration failed: sensor name '9lives' is not a name (letters, digits and '_', not starting with a digit); "
                 "sensor 'thermo' has no evaluate function; sensor 'thermo''s argument 'mode' takes constants of group 'THERMO_MODE', "
                 "which has none (add them with addConstant() first)"_qs);
    }
    void errorsFromAnExpPointAtItsLine()
    {
        const auto exp = ExperimentFile::parse(u"# plugins\nSEED 1\n\nPLUGINS \"libcompass.so : sub/libmissing.so\"\n"_qs, u"/data/x/run.exp"_qs);
        QVERIFY(exp);
        const auto requests = PluginLoader::requestsFrom(*exp);
        QCOMPARE(requests.size(), 2);
        QCOMPARE(requests[0].path, u"/data/x/libcompass.so"_qs);
        QCOMPARE(requests[0].line, 4);
        QCOMPARE(requests[0].column, 10);
        QCOMPARE(requests[1].path, u"/data/x/sub/libmissing.so"_qs);
        QCOMPARE(requests[1].column, 26);
        auto registry = Registry::createDefault();
        auto loaded = PluginLoader(*registry).load(requests[1]);
        QVERIFY(!loaded);
        QCOMPARE(loaded.error().toString(), u"/data/x/run.exp:4:26: plugin '/data/x/sub/libmissing.so': no such file (give the plugin's .so; "
                                             "a relative path is relative to the .exp's folder)"_qs);
        // An absolute path stays as written; empty parts are ignored; a changed value has no column.
        auto edited = *exp;
        edited.plugins = u"::/opt/p/libx.so:"_qs;
        const auto moved = PluginLoader::requestsFrom(edited);
        QCOMPARE(moved.size(), 1);
        QCOMPARE(moved[0].path, u"/opt/p/libx.so"_qs);
        QCOMPARE(moved[0].column, 0);
        QVERIFY(PluginLoader::requestsFromFile(u"/no/such/run.exp"_qs).isEmpty());
    }
    void thePluginPathIsScannedInOrder()
    {
        QTemporaryDir a, b;
        QVERIFY(QFile::copy(kGood, a.filePath(u"libz.so"_qs)));
        QVERIFY(QFile::copy(kGood, a.filePath(u"liba.so"_qs)));
        write(a.filePath(u"readme.txt"_qs), u"not a plugin"_qs);
        QVERIFY(QFile::copy(kGood, b.filePath(u"libm.so"_qs)));
        const auto requests = PluginLoader::scanPath(b.path() + u"::"_qs + a.path() + u":/no/such/folder"_qs);
        QStringList paths;
        for (const PluginRequest& r : requests)
            paths << r.path;
        QCOMPARE(paths, (QStringList{b.filePath(u"libm.so"_qs), a.filePath(u"liba.so"_qs), a.filePath(u"libz.so"_qs), u"/no/such/folder"_qs}));
        QCOMPARE(requests.last().from, u"BEBAL_PLUGIN_PATH"_qs);
    }
    void aCommandLoadsItsOptionsThenThePathThenTheExps()
    {
        QTemporaryDir folder;
        QVERIFY(QFile::copy(kGood, folder.filePath(u"libgood.so"_qs)));
        qputenv("BEBAL_PLUGIN_PATH", folder.path().toLocal8Bit());
        const auto exp = ExperimentFile::parse(u"SEED 2\nGENERATIONS 3\nPLUGINS libmissing.so\n"_qs, u"/data/run.exp"_qs);
        QVERIFY(exp);
        const auto fromExp = PluginLoader::requestsFrom(*exp);
        const auto requests = pluginRequests({kCompass}, fromExp);
        qunsetenv("BEBAL_PLUGIN_PATH");
        QStringList paths;
        for (const PluginRequest& r : requests)
            paths << r.path;
        QCOMPARE(paths, (QStringList{kCompass, folder.filePath(u"libgood.so"_qs), u"/data/libmissing.so"_qs}));
        Diagnostics errors;
        auto registry = registryWithPlugins(requests, errors);
        QCOMPARE(errors.size(), 1);
        QCOMPARE(errors[0].toString(), u"/data/run.exp:3:9: plugin '/data/libmissing.so': no such file (give the plugin's .so; "
                                        "a relative path is relative to the .exp's folder)"_qs);
        QVERIFY(registry->sensor(u"compass"_qs) && registry->sensor(u"coin"_qs)); // the others loaded
    }
    void loadingTheSameFileTwiceIsANoOp()
    {
        auto registry = Registry::createDefault();
        PluginLoader loader(*registry);
        auto first = loader.load({kGood});
        QVERIFY(first);
        QCOMPARE(*first, u"2 sensors, 2 behaviours, 1 constant, 3 fitness functions, 1 abort condition"_qs);
        auto second = loader.load({QDir(QFileInfo(kGood).absolutePath()).filePath(u"./"_qs + QFileInfo(kGood).fileName())});
        QVERIFY(second);
        QCOMPARE(*second, u"already loaded"_qs);
        QCOMPARE(registry->pluginFiles(), QStringList{QFileInfo(kGood).canonicalFilePath()});
    }
    void whatAPluginRegistersIsListedLikeBuiltIns()
    {
        auto registry = registryWith({kCompass});
        QVERIFY(registry->extended());
        const SensorInfo* compass = registry->sensor(u"compass"_qs);
        QVERIFY(compass);
        QCOMPARE(compass->forms[0].args[1].unit, u"deg"_qs);
        QCOMPARE(registry->origin(u"sensor", u"compass"_qs), u"libbebal_compass.so"_qs);
        QCOMPARE(registry->origin(u"sensor", u"sonar"_qs), QString());
        QVERIFY(registry->behaviour(u"head_towards"_qs)->custom);
        QCOMPARE(registry->constant(u"COMPASS_WEST"_qs)->value, 180.0);
        const QString listing = registry->describe();
        QVERIFY2(listing.contains(u"  compass — magnetic compass: the robot's heading, 1° noise [from libbebal_compass.so]\n"
                                  "      [direction: COMPASS_EAST | COMPASS_NORTH | COMPASS_WEST | COMPASS_SOUTH, tolerance [deg]] — "
                                  "the robot faces the direction within the tolerance\n"_qs),
                 qPrintable(listing));
        QVERIFY(listing.contains(u"  head_towards(direction: COMPASS_EAST | COMPASS_NORTH | COMPASS_WEST | COMPASS_SOUTH, speed [m/s]) [custom] — "
                                 "turn towards a compass direction (VAR_COMPASS_GAIN deg/s per degree) and drive [from libbebal_compass.so]\n"_qs));
        QVERIFY(listing.contains(u"\nTrial values (names for FITNESS and ABORT, besides the metrics):\n"
                                 "  NORTHNESS [fitness function] — how far north the controlled robots are, on average: 0 = south edge, "
                                 "1 = north edge [from libbebal_compass.so]\n"
                                 "  ALL_IN_GOAL [abort condition] — every controlled robot is inside the world's first zone [from libbebal_compass.so]\n"_qs));
        // Without plugins the listing is what it always was.
        QVERIFY(!Registry::createDefault()->describe().contains(u"Trial values"_qs));
    }
    void validationKnowsPluginSensorsAndBehaviours()
    {
        QTemporaryDir dir;
        auto without = Registry::createDefault();
        write(dir.filePath(u"c.xml"_qs), controller(u"<Condition type=\"compass\"><Constraint value=\"COMPASS_NORTH\"/><Constraint value=\"5\"/></Condition>"_qs,
                                                     u"<Call behaviour=\"head_towards\"><Argument value=\"COMPASS_NORTH\"/><Argument value=\"0.3\"/></Call>"_qs));
        RunFiles files;
        files.world = kCompassFolder + u"/compass.world"_qs;
        files.behaviours = dir.filePath(u"c.xml"_qs);
        auto refused = loadRun(files, without);
        QVERIFY(!refused);
        QVERIFY2(refused.error().first().message.startsWith(u"unknown sensor 'compass'"_qs), qPrintable(refused.error().first().toString()));
        auto accepted = loadRun(files, registryWith({kCompass}));
        QVERIFY(accepted);
        // A wrong constant for a plugin's argument gets the same message as for a built-in.
        write(dir.filePath(u"c.xml"_qs), controller(u"<Condition type=\"compass\"><Constraint value=\"COMPASS_NORHT\"/><Constraint value=\"5\"/></Condition>"_qs,
                                                     u"<Call behaviour=\"stop\"/>"_qs));
        auto typo = loadRun(files, registryWith({kCompass}));
        QVERIFY(!typo);
        QVERIFY2(typo.error().first().message.contains(u"(did you mean 'COMPASS_NORTH'?)"_qs), qPrintable(typo.error().first().toString()));
    }
    void aPluginSensorReadsTheWorld()
    {
        QTemporaryDir dir;
        auto registry = registryWith({kGood});
        // robot1 starts at x = -1.5 facing east: once in the east half it spins.
        auto setup = compile(dir, controller(u"<Condition type=\"east_half\"/>"_qs, u"<Call behaviour=\"stop\"/>"_qs), registry, 10);
        QVERIFY(setup);
        Trial trial(setup, setup->program->variableValues, 7);
        trial.run();
        const WorldReader& w = trial.worldReader();
        QVERIFY(w.robot(0).controlled);
        // It drove east at 0.3 m/s until its centre crossed x = 0, then stopped there.
        QVERIFY2(w.robot(0).pose.x > 0 && w.robot(0).pose.x < 0.1, qPrintable(poses(trial)));
        // robot2 starts in the east half: it never moved.
        QCOMPARE(w.robot(1).pose.x, 1.5);
        QCOMPARE(w.zoneCount(), 1);
        QCOMPARE(w.zone(0).name, u"goal"_qs);
        QVERIFY(w.inZone(0, 0, 3.3));
        QVERIFY(!w.inZone(0, 0, 0));
        QCOMPARE(w.castWalls(0, 0, M_PI / 2, 10), 4.0 - 0.05);
    }
    void pluginsDrawFromTheTrialsGenerator()
    {
        QTemporaryDir dir;
        auto registry = registryWith({kGood});
        auto setup = compile(dir, controller(u"<Condition type=\"coin\"><Constraint value=\"0.5\"/></Condition>"_qs, u"<Call behaviour=\"spin\"/>"_qs),
                             registry);
        QVERIFY(setup);
        auto runOnce = [&](std::uint64_t seed) {
            Trial trial(setup, setup->program->variableValues, seed);
            trial.run();
            return poses(trial);
        };
        QCOMPARE(runOnce(3), runOnce(3));
        QVERIFY(runOnce(3) != runOnce(4));
    }
    void loadingAPluginDoesNotChangeABuiltInController()
    {
        // The sonar avoidance of the compass example without its compass: with a plugin loaded,
        // the robots reach the controller through TrialRobotIO, and must do exactly the same.
        QTemporaryDir dir;
        const QString xml = controller(u"<Condition type=\"sonar\"><Constraint value=\"SONAR_DIRECTION_FRONT\"/>"
                                       "<Constraint value=\"SONAR_MIN_RANGE_SMALLER_THAN\"/><Constraint value=\"0.8\"/></Condition>"_qs,
                                       u"<Call behaviour=\"random_wait\"><Argument value=\"0.1\"/><Argument value=\"1\"/></Call>"
                                       "<Call behaviour=\"move\"><Argument value=\"0\"/><Argument value=\"60\"/></Call>"_qs);
        auto plain = compile(dir, xml, Registry::createDefault(), 30);
        auto extended = compile(dir, xml, registryWith({kGood, kCompass}), 30);
        QVERIFY(plain && extended);
        Trial a(plain, plain->program->variableValues, 9);
        Trial b(extended, extended->program->variableValues, 9);
        a.run();
        b.run();
        QCOMPARE(poses(b), poses(a));
        QVERIFY(a.metrics().distance > 5); // it did drive around
    }
    void fitnessFunctionsAndAbortConditionsReadTheWorld()
    {
        QTemporaryDir dir;
        auto registry = registryWith({kGood});
        auto setup = compile(dir, controller(u"<Condition type=\"coin\"><Constraint value=\"0\"/></Condition>"_qs, u"<Call behaviour=\"stop\"/>"_qs),
                             registry);
        QVERIFY(setup);
        const QStringList names = TrialFunctionValues::names(*registry);
        QCOMPARE(names, (QStringList{u"EAST_SUM"_qs, u"LOTTERY"_qs, u"FAULTY"_qs, u"PAST_TWO_SECONDS"_qs}));
        const TrialFunctionValues abort(*registry, {u"PAST_TWO_SECONDS"_qs});
        const TrialFunctionValues fitness(*registry, {u"EAST_SUM"_qs, u"LOTTERY"_qs, u"NR_OF_ROBOTS"_qs});
        auto runOnce = [&](std::uint64_t seed) {
            Trial trial(setup, setup->program->variableValues, seed);
            std::vector<double> values(static_cast<std::size_t>(names.size()), -1);
            const TrialMetrics m = trial.run([&](const TrialMetrics&) {
                abort.write(trial, values);
                return values[3] != 0;
            });
            fitness.write(trial, values);
            values.push_back(m.actualRuntime);
            return values;
        };
        const std::vector<double> a = runOnce(11);
        // robot1 drove east and robot2 west, mirrored: the sum of their x stays 0.
        QVERIFY2(std::abs(a[0]) < 1e-4, qPrintable(QString::number(a[0])));
        QVERIFY(a[1] >= 0 && a[1] < 1);
        QCOMPARE(a[2], -1.0); // FAULTY is not used: never called
        QCOMPARE(a[3], 1.0);
        QVERIFY2(a[4] > 2.0 && a[4] < 2.15, qPrintable(QString::number(a[4]))); // stopped by the abort condition after the step that passed 2 s
        QCOMPARE(runOnce(11), a);
        QVERIFY(runOnce(12)[1] != a[1]);
        // A throwing fitness function propagates (the evaluator fails the trial).
        Trial trial(setup, setup->program->variableValues, 1);
        trial.run();
        std::vector<double> values(4);
        QVERIFY_THROWS_EXCEPTION(std::runtime_error, TrialFunctionValues(*registry, {u"FAULTY"_qs}).write(trial, values));
    }
    void aThrowingPluginBehaviourFailsOnlyItsTrial()
    {
        QTemporaryDir dir;
        write(dir.filePath(u"c.xml"_qs), controller(u"<Condition type=\"east_half\"/>"_qs, u"<Call behaviour=\"explode\"/>"_qs));
        write(dir.filePath(u"c.var"_qs), u"VAR_X 1\n"_qs);
        copyCompassWorld(dir);
        write(dir.filePath(u"c.exp"_qs), u"WORLD compass.world\nBEHAVIOURS-FILE c.xml\nVAR-FILE c.var\nGENES VAR_X\nGENE_RANGES 0-2\n"
                                          "MAX_SIM_TIME 10\nFITNESS DISTANCE_TRAVELLED\n"_qs);
        auto registry = registryWith({kGood});
        auto loaded = loadExperiment(dir.filePath(u"c.exp"_qs), registry);
        QVERIFY2(loaded, loaded ? "" : qPrintable(loaded.error().first().toString()));
        auto evaluator = TrialEvaluator::create(*loaded);
        QVERIFY(evaluator);
        const double genes[] = {1.0};
        const Evaluation e = (*evaluator)->evaluate(genes, 5);
        QVERIFY(e.failed);
        QCOMPARE(e.fitness, 0.0);
        // robot2 starts in the east half: its first cycle calls explode.
        QCOMPARE(e.failure, u"robot 'robot2', behaviour 'act', at 0.0 s of simulated time threw: boom"_qs);
        // The pool runs on: every job has its result, the failures among them.
        EvaluatorPool pool(*evaluator, 2);
        std::vector<EvaluatorPool::Job> jobs;
        for (std::uint64_t s = 0; s < 4; ++s)
            jobs.push_back({genes, s});
        std::vector<Evaluation> results(jobs.size());
        QVERIFY(pool.run(jobs, results));
        for (const Evaluation& r : results)
            QVERIFY(r.failed);
    }
    void fitnessAndAbortExpressionsNamePluginFunctions()
    {
        QTemporaryDir dir;
        write(dir.filePath(u"c.xml"_qs), controller(u"<Condition type=\"coin\"><Constraint value=\"0\"/></Condition>"_qs, u"<Call behaviour=\"stop\"/>"_qs));
        write(dir.filePath(u"c.var"_qs), u"VAR_X 1\n"_qs);
        copyCompassWorld(dir);
        const QString head = u"WORLD compass.world\nBEHAVIOURS-FILE c.xml\nVAR-FILE c.var\nGENES VAR_X\nGENE_RANGES 0-2\nMAX_SIM_TIME 10\n"_qs;
        write(dir.filePath(u"c.exp"_qs), head + u"FITNESS EAST_SUM * 10 + NR_OF_ROBOTS\nABORT PAST_TWO_SECONDS\n"_qs);
        // Without the plugin the names are unknown, at their place in the .exp.
        auto refused = loadExperiment(dir.filePath(u"c.exp"_qs), Registry::createDefault());
        QVERIFY(!refused);
        auto loaded = loadExperiment(dir.filePath(u"c.exp"_qs), registryWith({kGood}));
        QVERIFY2(loaded, loaded ? "" : qPrintable(loaded.error().first().toString()));
        auto evaluator = TrialEvaluator::create(*loaded);
        QVERIFY(evaluator);
        const double genes[] = {1.0};
        const Evaluation e = (*evaluator)->evaluate(genes, 5);
        QVERIFY2(!e.failed, qPrintable(e.failure));
        QVERIFY2(e.simTime > 2.0 && e.simTime < 2.15, qPrintable(QString::number(e.simTime))); // ABORT PAST_TWO_SECONDS
        QVERIFY2(std::abs(e.fitness - 2.0) < 1e-3, qPrintable(QString::number(e.fitness)));   // EAST_SUM ≈ 0 (mirrored), 2 robots
        // A throwing fitness function fails the trial, with the reason.
        write(dir.filePath(u"c.exp"_qs), head + u"FITNESS FAULTY + 1\n"_qs);
        auto faulty = loadExperiment(dir.filePath(u"c.exp"_qs), registryWith({kGood}));
        QVERIFY(faulty);
        auto faultyEvaluator = TrialEvaluator::create(*faulty);
        QVERIFY(faultyEvaluator);
        const Evaluation f = (*faultyEvaluator)->evaluate(genes, 5);
        QVERIFY(f.failed);
        QCOMPARE(f.fitness, 0.0);
        QCOMPARE(f.failure, u"a fitness function of FITNESS 'FAULTY + 1' threw: no score today"_qs);
    }
    void pluginDrawsAreTheSameOnAnyThreadCount()
    {
        QTemporaryDir dir;
        write(dir.filePath(u"c.xml"_qs), controller(u"<Condition type=\"coin\"><Constraint value=\"VAR_X\"/></Condition>"_qs,
                                                     u"<Call behaviour=\"spin\"/>"_qs));
        write(dir.filePath(u"c.var"_qs), u"VAR_X 0.5\n"_qs);
        copyCompassWorld(dir);
        write(dir.filePath(u"c.exp"_qs), u"WORLD compass.world\nBEHAVIOURS-FILE c.xml\nVAR-FILE c.var\nGENES VAR_X\nGENE_RANGES 0-1\n"
                                          "MAX_SIM_TIME 5\nFITNESS DISTANCE_TRAVELLED * 1000 + COLLISIONS\n"_qs);
        auto loaded = loadExperiment(dir.filePath(u"c.exp"_qs), registryWith({kGood}));
        QVERIFY2(loaded, loaded ? "" : qPrintable(loaded.error().first().toString()));
        auto evaluator = TrialEvaluator::create(*loaded);
        QVERIFY(evaluator);
        std::vector<double> genomes{0.1, 0.3, 0.5, 0.7, 0.9, 0.2, 0.4, 0.6};
        std::vector<EvaluatorPool::Job> jobs;
        for (std::size_t i = 0; i < genomes.size(); ++i)
            jobs.push_back({std::span<const double>(&genomes[i], 1), 100 + i});
        auto fitnesses = [&](int threads) {
            EvaluatorPool pool(*evaluator, threads);
            std::vector<Evaluation> results(jobs.size());
            pool.run(jobs, results);
            std::vector<double> out;
            for (const Evaluation& r : results)
                out.push_back(r.failed ? -1 : r.fitness);
            return out;
        };
        const std::vector<double> one = fitnesses(1);
        QCOMPARE(fitnesses(2), one);
        QCOMPARE(fitnesses(3), one);
        // The draws matter: not every genome ends the same.
        QVERIFY(std::adjacent_find(one.begin(), one.end(), std::not_equal_to<>()) != one.end());
    }
    void theCompassExampleSteersNorth()
    {
        // examples/plugin-compass as its .exp runs it: the .var's values, 30 s.
        auto registry = registryWith({kCompass});
        RunFiles files;
        files.world = kCompassFolder + u"/compass.world"_qs;
        files.behaviours = kCompassFolder + u"/compass.xml"_qs;
        files.variables = kCompassFolder + u"/compass.var"_qs;
        auto run = loadRun(files, registry);
        QVERIFY2(run, run ? "" : qPrintable(run.error().first().toString()));
        run->setup->maxSimTime = 30;
        const TrialFunctionInfo* northness = registry->trialFunction(u"NORTHNESS"_qs);
        const TrialFunctionInfo* home = registry->trialFunction(u"ALL_IN_GOAL"_qs);
        QVERIFY(northness && home);
        Trial trial(run->setup, run->setup->program->variableValues, 1);
        QCOMPARE(trial.trialValue(*northness), 0.125); // both start at y = -3 of a world from -4 to 4
        QCOMPARE(trial.trialValue(*home), 0.0);
        const TrialMetrics m = trial.run([&](const TrialMetrics&) { return trial.trialValue(*home) != 0; });
        const double end = trial.trialValue(*northness);
        qInfo("NORTHNESS after %.1f s: %.3f", m.actualRuntime, end);
        QVERIFY2(end > 0.8, qPrintable(poses(trial)));
        QCOMPARE(trial.trialValue(*home), 1.0);
        QVERIFY(m.actualRuntime < 30);
    }
    void theCliLoadsPluginsAndEvolvesWithThem()
    {
        auto bebal = [](const QStringList& args, QString* output = nullptr) {
            QProcess p;
            QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
            env.remove(QStringLiteral("BEBAL_PLUGIN_PATH"));
            p.setProcessEnvironment(env);
            p.start(QStringLiteral(BEBAL_BINARY_DIR "/bin/bebal"), args);
            p.waitForFinished(300000);
            if (output)
                *output = QString::fromLocal8Bit(p.readAllStandardOutput() + p.readAllStandardError());
            return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
        };
        QString text;
        QCOMPARE(bebal({u"validate"_qs, u"--list"_qs, u"--plugin"_qs, kCompass}, &text), 0);
        QVERIFY2(text.contains(u"  compass — magnetic compass: the robot's heading, 1° noise [from libbebal_compass.so]"_qs), qPrintable(text));
        QVERIFY(text.contains(u"  NORTHNESS [fitness function]"_qs));
        QCOMPARE(bebal({u"validate"_qs, u"--plugin"_qs, u"/nowhere/libx.so"_qs, kCompassFolder + u"/compass.xml"_qs}, &text), 2);
        QVERIFY2(text.contains(u"/nowhere/libx.so: no such file"_qs), qPrintable(text));
        // The example as shipped, evolved for one generation from a copy.
        QTemporaryDir dir;
        copyCompassWorld(dir);
        for (const char* f : {"compass.xml", "compass.var", "compass.exp"})
            QVERIFY(QFile::copy(kCompassFolder + u'/' + QLatin1String(f), dir.filePath(QLatin1String(f))));
        QCOMPARE(bebal({u"evolve"_qs, u"--plugin"_qs, kCompass, u"-e"_qs, dir.filePath(u"compass.exp"_qs), u"--generations"_qs, u"1"_qs,
                        u"--threads"_qs, u"2"_qs, u"--quiet"_qs}, &text), 0);
        QVERIFY2(QFileInfo::exists(dir.filePath(u"log/compass/run_0001/run.log"_qs)), qPrintable(text));
        QFile runLog(dir.filePath(u"log/compass/run_0001/run.log"_qs));
        QVERIFY(runLog.open(QIODevice::ReadOnly));
        QVERIFY2(!runLog.readAll().contains("failed"), "a trial failed");
        // bebal run and replay take --plugin too.
        QCOMPARE(bebal({u"run"_qs, u"--plugin"_qs, kCompass, u"-w"_qs, dir.filePath(u"compass.world"_qs), u"-b"_qs,
                        dir.filePath(u"compass.xml"_qs), u"-v"_qs, dir.filePath(u"compass.var"_qs), u"--time"_qs, u"5"_qs}, &text), 0);
        QCOMPARE(bebal({u"replay"_qs, u"--plugin"_qs, kCompass, dir.filePath(u"log/compass/run_0001"_qs), u"--generation"_qs, u"1"_qs,
                        u"--individual"_qs, u"0"_qs}, &text), 0);
        QVERIFY2(text.contains(u"identical"_qs), qPrintable(text));
        // Without the plugin the experiment is refused: PLUGINS names a file that is not there.
        QCOMPARE(bebal({u"evolve"_qs, u"-e"_qs, dir.filePath(u"compass.exp"_qs), u"--generations"_qs, u"1"_qs, u"--quiet"_qs}, &text), 2);
        QVERIFY2(text.contains(dir.filePath(u"compass.exp:5:21: plugin '"_qs) + dir.filePath(u"build/libbebal_compass.so': no such file"_qs)),
                 qPrintable(text));
        // Built where PLUGINS says (as the example's CMakeLists builds it), no --plugin is needed.
        QVERIFY(QDir(dir.path()).mkpath(u"build"_qs));
        QVERIFY(QFile::copy(kCompass, dir.filePath(u"build/libbebal_compass.so"_qs)));
        QCOMPARE(bebal({u"validate"_qs, u"--list"_qs, dir.filePath(u"compass.exp"_qs)}, &text), 0);
        QVERIFY2(text.contains(u"  compass — magnetic compass"_qs), qPrintable(text));
        QCOMPARE(bebal({u"validate"_qs, dir.filePath(u"compass.exp"_qs)}, &text), 0);
        QCOMPARE(bebal({u"evolve"_qs, u"-e"_qs, dir.filePath(u"compass.exp"_qs), u"--generations"_qs, u"1"_qs, u"--quiet"_qs}, &text), 0);
        QVERIFY2(QFileInfo::exists(dir.filePath(u"log/compass/run_0002/best.var"_qs)), qPrintable(text));
        QCOMPARE(bebal({u"replay"_qs, dir.filePath(u"log/compass/run_0002"_qs), u"--generation"_qs, u"1"_qs, u"--individual"_qs, u"0"_qs}, &text), 0);
        QVERIFY2(text.contains(u"identical"_qs), qPrintable(text));
        QTemporaryDir sweep;
        QCOMPARE(bebal({u"sweep"_qs, u"-e"_qs, dir.filePath(u"compass.exp"_qs), u"--seeds"_qs, u"1"_qs, u"--set"_qs, u"GENERATIONS=1"_qs,
                        u"--out"_qs, sweep.filePath(u"s"_qs)}, &text), 0);
    }
    void anExpsPluginsMustBeLoadedBeforeTheExperiment()
    {
        QTemporaryDir dir;
        copyCompassWorld(dir);
        for (const char* f : {"compass.xml", "compass.var", "compass.exp"})
            QVERIFY(QFile::copy(kCompassFolder + u'/' + QLatin1String(f), dir.filePath(QLatin1String(f))));
        const QString exp = dir.filePath(u"compass.exp"_qs);
        // Not loaded: the experiment says which PLUGINS entry is missing, at its line and column.
        auto refused = loadExperiment(exp, Registry::createDefault());
        QVERIFY(!refused);
        QStringList messages;
        for (const Diagnostic& d : refused.error())
            messages << d.toString();
        QVERIFY2(messages.contains(exp + u":5:21: PLUGINS names "_qs + dir.filePath(u"build/libbebal_compass.so"_qs)
                                   + u": no such file (paths are relative to the .exp's folder)"_qs),
                 qPrintable(messages.join(u'\n')));
        // The same file name loaded from elsewhere (--plugin) counts.
        QVERIFY(loadExperiment(exp, registryWith({kCompass})));
        // Loaded through the .exp's own requests once the file is where PLUGINS says.
        QVERIFY(QDir(dir.path()).mkpath(u"build"_qs));
        QVERIFY(QFile::copy(kCompass, dir.filePath(u"build/libbebal_compass.so"_qs)));
        auto registry = Registry::createDefault();
        const auto requests = PluginLoader::requestsFromFile(exp);
        QCOMPARE(requests.size(), 1);
        QVERIFY(PluginLoader(*registry).loadAll(requests).isEmpty());
        QVERIFY(loadExperiment(exp, registry));
        // A copy at the named place that is not the file loaded is "not loaded".
        auto other = registryWith({kCompass});
        auto notThatOne = loadExperiment(exp, other);
        QVERIFY(!notThatOne);
        QVERIFY(notThatOne.error().first().message.contains(u"which is not loaded"_qs));
        // A missing .exp names no plugins.
        QVERIFY(PluginLoader::requestsFromFile(dir.filePath(u"nothing.exp"_qs)).isEmpty());
    }
    void aCrashingPluginIsNamed()
    {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
        QSKIP("the sanitizer keeps its own SIGSEGV handler (CrashReport installs none over it) and reports the crash itself");
#endif
        QTemporaryDir dir;
        write(dir.filePath(u"c.xml"_qs), controller(u"<Condition type=\"crash\"/>"_qs, u"<Call behaviour=\"stop\"/>"_qs));
        QProcess child;
        child.start(QStringLiteral(PLUGIN_TRIAL_CHILD),
                    {QStringLiteral(TP_CRASH_PATH), kCompassFolder + u"/compass.world"_qs, dir.filePath(u"c.xml"_qs)});
        QVERIFY(child.waitForFinished(60000));
        const QString err = QString::fromLocal8Bit(child.readAllStandardError());
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);
        QCOMPARE(err, u"bebal: plugin 'libtp_crash.so' crashed (SIGSEGV): the fault is in its code\n"_qs);
    }
    void aCrashOutsideThePluginsCodeNamesThemAll()
    {
        auto registry = registryWith({kGood});
        char line[256];
        const int n = CrashReport::describe(SIGBUS, reinterpret_cast<const void*>(&CrashReport::describe), line, sizeof line);
        QCOMPARE(QString::fromLatin1(line, n), u"bebal: crashed (SIGBUS) with plugins loaded: libtp_good.so, libbebal_compass.so, libgood.so\n"_qs);
    }
};

QTEST_GUILESS_MAIN(TestPlugins)
#include "tst_plugins.moc"
