// Starter controllers (core/experiment/controllertemplate) and the experiments written from them
// (core/experiment/starterexperiment), on worlds of our own under tests/data/studio: a
// sonar-only, a laser-only and a sensorless robot. Each controller compiles against its world
// and drives its robot round the arena.
#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/evolve/trialevaluator.h"
#include "core/experiment/controllertemplate.h"
#include "core/experiment/setup.h"
#include "core/experiment/starterexperiment.h"
#include "core/experiment/trial.h"
#include "core/sim/scenebuilder.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace bebal;

namespace {

QString data(const char* path) { return QStringLiteral(BEBAL_TEST_DATA "/studio/") + QLatin1String(path); }

QStringList texts(const Diagnostics& d)
{
    QStringList out;
    for (const Diagnostic& x : d)
        out << x.toString();
    return out;
}

QStringList behaviourNames(const BehaviourDocument& doc)
{
    QStringList out;
    for (const BehaviourDecl& b : doc.behaviours)
        out << b.name;
    return out;
}

QStringList conditionTexts(const BehaviourDocument& doc)
{
    QStringList out;
    for (const BehaviourDecl& b : doc.behaviours)
        for (const ConditionDecl& c : b.conditions) {
            QStringList values;
            for (const ValueRef& v : c.constraints)
                values << v.text;
            out << c.type + u' ' + values.join(u' ');
        }
    return out;
}

QStringList robotTexts(const BehaviourDocument& doc)
{
    QStringList out;
    for (const RobotDecl& r : doc.robots)
        out << QStringLiteral("%1@%2:%3").arg(r.name, r.host, r.port);
    return out;
}

struct Outcome {
    TrialMetrics metrics;
    Diagnostics warnings;
    bool compiled = false;
};

/// Compiles `controller` against the world and runs one trial of `seconds`.
Outcome run(const StarterController& controller, const QString& world, double seconds, const QString& cfg = QString())
{
    Outcome out;
    RunBinding binding;
    auto scene = SceneBuilder::load(world);
    if (!scene)
        return out;
    binding.scene = std::make_shared<const Scene>(std::move(*scene));
    binding.worldPath = world;
    if (!cfg.isEmpty())
        binding.playerConfig = *PlayerConfig::load(cfg);
    auto setup = compileSetup(controller.behaviours, &controller.variables, binding, Registry::createDefault(), &out.warnings);
    if (!setup) {
        out.warnings = setup.error();
        return out;
    }
    out.compiled = true;
    (*setup)->maxSimTime = seconds;
    Trial trial(*setup, (*setup)->program->variableValues, 7);
    out.metrics = trial.run();
    return out;
}

StarterController generate(const QString& world, const ControllerChoice& choice = {}, const PlayerConfig* cfg = nullptr)
{
    auto scene = SceneBuilder::load(world);
    if (!scene)
        qFatal("cannot load %s: %s", qPrintable(world), qPrintable(texts(scene.error()).join(u'\n')));
    auto c = ControllerTemplate::generate(*scene, choice, cfg, QStringLiteral("new.xml"), QStringLiteral("new.var"));
    if (!c)
        qFatal("cannot generate: %s", qPrintable(texts(c.error()).join(u'\n')));
    return *c;
}

} // namespace

class TestControllerTemplate : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void sonarOnlyRobot();
    void laserOnlyRobots();
    void robotWithoutSensors();
    void laserPreferredAndCommonDevice();
    void emptyTemplate();
    void portsFromThePlayerConfig();
    void chosenRobotsAndErrors();
    void starterExperimentText();
    void starterExperimentLoadsAndEvaluates();
    void starterExperimentFromAConfig();
    void starterExperimentRefusesToOverwrite();
};

void TestControllerTemplate::sonarOnlyRobot()
{
    const StarterController c = generate(data("sonar.world"));
    QCOMPARE(c.sensor, QStringLiteral("sonar"));
    QCOMPARE(c.robots, QStringList{QStringLiteral("scout")});
    QCOMPARE(robotTexts(c.behaviours), QStringList{QStringLiteral("scout@localhost:6665")});
    QCOMPARE(behaviourNames(c.behaviours), (QStringList{u"avoid_front"_qs, u"avoid_left"_qs, u"avoid_right"_qs, u"wander"_qs}));
    QCOMPARE(conditionTexts(c.behaviours),
             (QStringList{u"sonar SONAR_DIRECTION_FRONT SONAR_MIN_RANGE_SMALLER_THAN VAR_AVOID_RANGE"_qs,
                          u"sonar SONAR_DIRECTION_NW SONAR_MIN_RANGE_SMALLER_THAN VAR_AVOID_RANGE"_qs,
                          u"sonar SONAR_DIRECTION_NE SONAR_MIN_RANGE_SMALLER_THAN VAR_AVOID_RANGE"_qs,
                          u"sonar SONAR_DIRECTION_FRONT SONAR_MIN_RANGE_GREATER_THAN VAR_AVOID_RANGE"_qs}));
    // The robot's limits: 0.4 m/s, 90 deg/s; the sonar reaches 4 m.
    QCOMPARE(c.variables.names(), (QStringList{u"VAR_AVOID_RANGE"_qs, u"VAR_AVOID_SPEED"_qs, u"VAR_TURN_LEFT"_qs, u"VAR_TURN_RIGHT"_qs,
                                               u"VAR_WANDER_SPEED"_qs}));
    QCOMPARE(c.variables.value(QStringLiteral("VAR_AVOID_RANGE")), 0.8);
    QCOMPARE(c.variables.value(QStringLiteral("VAR_AVOID_SPEED")), 0.04);
    QCOMPARE(c.variables.value(QStringLiteral("VAR_TURN_LEFT")), 45.0);
    QCOMPARE(c.variables.value(QStringLiteral("VAR_TURN_RIGHT")), -45.0);
    QCOMPARE(c.variables.value(QStringLiteral("VAR_WANDER_SPEED")), 0.24);
    QCOMPARE(c.genes, c.variables.names());
    QCOMPARE(c.geneRanges, (QList<GeneRange>{{0.3, 2.0}, {0, 0.2}, {10, 90}, {-90, -10}, {0.04, 0.4}}));
    QCOMPARE(c.fitness, QStringLiteral("DISTANCE_TRAVELLED / (1 + COLLISIONS)"));
    // Every element has the position it has in the document's own text.
    QCOMPARE(c.behaviours.behaviours[0].pos.line, 7);
    QCOMPARE(c.behaviours.fileName(), QStringLiteral("new.xml"));

    const Outcome o = run(c, data("sonar.world"), 120);
    QVERIFY2(o.compiled, qPrintable(texts(o.warnings).join(u'\n')));
    QCOMPARE(texts(o.warnings), QStringList());
    qInfo("sonar: %.2f m, %d collisions", o.metrics.distance, o.metrics.collisions);
    QVERIFY2(o.metrics.distance > 15, qPrintable(QString::number(o.metrics.distance)));
    QVERIFY2(o.metrics.collisions <= 2, qPrintable(QString::number(o.metrics.collisions)));
}

void TestControllerTemplate::laserOnlyRobots()
{
    const StarterController c = generate(data("laser.world"));
    QCOMPARE(c.sensor, QStringLiteral("laser"));
    QCOMPARE(robotTexts(c.behaviours), (QStringList{u"lidar1@localhost:6665"_qs, u"lidar2@localhost:6666"_qs}));
    QCOMPARE(conditionTexts(c.behaviours),
             (QStringList{u"laser LASER_DIRECTION_FRONT LASER_MIN_RANGE_SMALLER_THAN VAR_AVOID_RANGE"_qs,
                          u"laser LASER_DIRECTION_LEFT LASER_MIN_RANGE_SMALLER_THAN VAR_AVOID_RANGE"_qs,
                          u"laser LASER_DIRECTION_RIGHT LASER_MIN_RANGE_SMALLER_THAN VAR_AVOID_RANGE"_qs,
                          u"laser LASER_DIRECTION_FRONT LASER_MIN_RANGE_GREATER_THAN VAR_AVOID_RANGE"_qs}));
    const Outcome o = run(c, data("laser.world"), 120);
    QVERIFY2(o.compiled, qPrintable(texts(o.warnings).join(u'\n')));
    QCOMPARE(texts(o.warnings), QStringList());
    qInfo("laser: %.2f m, %d collisions", o.metrics.distance, o.metrics.collisions);
    QVERIFY2(o.metrics.distance > 30, qPrintable(QString::number(o.metrics.distance))); // two robots
    QVERIFY2(o.metrics.collisions <= 3, qPrintable(QString::number(o.metrics.collisions)));
}

void TestControllerTemplate::robotWithoutSensors()
{
    const StarterController c = generate(data("plain.world"));
    QCOMPARE(c.sensor, QStringLiteral("motor"));
    QCOMPARE(behaviourNames(c.behaviours), (QStringList{u"back_off"_qs, u"wander"_qs}));
    QCOMPARE(conditionTexts(c.behaviours), (QStringList{u"motor MOTOR_STALLED"_qs, u"simulation SIM_TIME_GREATER_THAN -1"_qs}));
    QCOMPARE(c.variables.names(), (QStringList{u"VAR_BACK_SPEED"_qs, u"VAR_BACK_TURN"_qs, u"VAR_WANDER_SPEED"_qs, u"VAR_WANDER_TURN"_qs}));
    QCOMPARE(c.geneRanges, (QList<GeneRange>{{-0.4, -0.04}, {0, 90}, {0.04, 0.4}, {-45, 45}}));
    const Outcome o = run(c, data("plain.world"), 120);
    QVERIFY2(o.compiled, qPrintable(texts(o.warnings).join(u'\n')));
    qInfo("motor: %.2f m, %d collisions", o.metrics.distance, o.metrics.collisions);
    QVERIFY2(o.metrics.distance > 20, qPrintable(QString::number(o.metrics.distance)));
    QVERIFY2(o.metrics.collisions <= 2, qPrintable(QString::number(o.metrics.collisions)));
    QCOMPARE(c.variables.value(QStringLiteral("VAR_WANDER_TURN")), 20.0);
}

void TestControllerTemplate::laserPreferredAndCommonDevice()
{
    // Pioneers with sonar and a laser: the laser.
    const StarterController both = generate(QStringLiteral(BEBAL_TEST_DATA "/sim/stage4/simple.world"));
    QCOMPARE(both.sensor, QStringLiteral("laser"));
    QCOMPARE(both.robots, (QStringList{u"robot1"_qs, u"robot2"_qs}));
    const Outcome o = run(both, QStringLiteral(BEBAL_TEST_DATA "/sim/stage4/simple.world"), 60);
    QVERIFY2(o.compiled, qPrintable(texts(o.warnings).join(u'\n')));
    QVERIFY(o.metrics.distance > 10);
    // A sonar robot and a laser robot share no range sensor: the motor; each alone its own.
    auto scene = SceneBuilder::load(data("bare/only.world"));
    QVERIFY(scene.has_value());
    QCOMPARE(ControllerTemplate::sensorFor(scene->robots), QStringLiteral("motor"));
    QCOMPARE(ControllerTemplate::sensorFor({scene->robots[0]}), QStringLiteral("sonar"));
    QCOMPARE(ControllerTemplate::sensorFor({scene->robots[1]}), QStringLiteral("laser"));
    QCOMPARE(ControllerTemplate::devicesOf(scene->robots[0]), QStringLiteral("sonar"));
    QCOMPARE(ControllerTemplate::devicesOf(scene->robots[1]), QStringLiteral("laser"));
    QCOMPARE(ControllerTemplate::devicesOf(RobotSpecScene()), QStringLiteral("no sensors"));
    const StarterController sweep = generate(data("bare/only.world"), {QStringLiteral("wander-avoid"), {QStringLiteral("sweep")}});
    QCOMPARE(sweep.sensor, QStringLiteral("laser"));
    QCOMPARE(robotTexts(sweep.behaviours), QStringList{QStringLiteral("sweep@localhost:6665")});
}

void TestControllerTemplate::emptyTemplate()
{
    const StarterController c = generate(data("laser.world"), {QStringLiteral("empty"), {}});
    QCOMPARE(c.sensor, QString());
    QCOMPARE(behaviourNames(c.behaviours), QStringList{QStringLiteral("drive")});
    QCOMPARE(c.genes, (QStringList{u"VAR_SPEED"_qs, u"VAR_TURN"_qs}));
    QCOMPARE(c.geneRanges, (QList<GeneRange>{{0, 0.4}, {-90, 90}}));
    QCOMPARE(c.variables.toText(),
             QStringLiteral("# Variables of the \"empty\" starter controller, made by Bebal Studio.\n"
                            "# m/s: forward speed of the drive behaviour (0 = stand still)\nVAR_SPEED 0\n"
                            "# deg/s: turn rate of the drive behaviour (positive = left)\nVAR_TURN 0\n"));
    const Outcome o = run(c, data("laser.world"), 10);
    QVERIFY2(o.compiled, qPrintable(texts(o.warnings).join(u'\n')));
    QCOMPARE(o.metrics.distance, 0.0); // it runs, and stands still until told otherwise
    QCOMPARE(o.metrics.actualRuntime, 10.0);
}

void TestControllerTemplate::portsFromThePlayerConfig()
{
    auto cfg = PlayerConfig::load(data("laser.cfg"));
    QVERIFY(cfg.has_value());
    const StarterController c = generate(data("laser.world"), {}, &*cfg);
    QCOMPARE(robotTexts(c.behaviours), (QStringList{u"lidar1@localhost:6665"_qs, u"lidar2@localhost:6670"_qs}));
    const Outcome o = run(c, data("laser.world"), 5, data("laser.cfg"));
    QVERIFY2(o.compiled, qPrintable(texts(o.warnings).join(u'\n')));
    // A config that drives only lidar2 on 6665: lidar1 gets a port that names no model.
    auto partial = PlayerConfig::parse(QStringLiteral("driver( name \"stage\" provides [\"simulation:0\"] worldfile \"laser.world\" )\n"
                                                      "driver( name \"stage\" provides [\"6665:position2d:0\"] model \"lidar2\" )\n"),
                                       data("partial.cfg"));
    QVERIFY(partial.has_value());
    const StarterController p = generate(data("laser.world"), {}, &*partial);
    QCOMPARE(robotTexts(p.behaviours), (QStringList{u"lidar1@localhost:6666"_qs, u"lidar2@localhost:6665"_qs}));
    // lidar2's driver provides no laser (nor a ranger): the robots share no range sensor, as Player would see them.
    QCOMPARE(p.sensor, QStringLiteral("motor"));
    QCOMPARE(c.sensor, QStringLiteral("laser"));
    auto ranger = PlayerConfig::parse(QStringLiteral("driver( name \"stage\" provides [\"simulation:0\"] worldfile \"laser.world\" )\n"
                                                     "driver( name \"stage\" provides [\"6665:position2d:0\" \"6665:ranger:0\"] model \"lidar2\" )\n"),
                                      data("ranger.cfg"));
    QVERIFY(ranger.has_value());
    QCOMPARE(generate(data("laser.world"), {}, &*ranger).sensor, QStringLiteral("laser"));
}

void TestControllerTemplate::chosenRobotsAndErrors()
{
    const StarterController two = generate(data("laser.world"), {QStringLiteral("wander-avoid"), {QStringLiteral("lidar2")}});
    QCOMPARE(two.robots, QStringList{QStringLiteral("lidar2")});
    QCOMPARE(robotTexts(two.behaviours), QStringList{QStringLiteral("lidar2@localhost:6665")});
    const Outcome o = run(two, data("laser.world"), 5);
    QVERIFY(o.compiled);
    QCOMPARE(texts(o.warnings), QStringList{data("laser.world") + QStringLiteral(":5: warning: robot 'lidar1' is not listed in 'new.xml': it stays uncontrolled")});

    auto scene = SceneBuilder::load(data("laser.world"));
    auto bad = ControllerTemplate::generate(*scene, {QStringLiteral("wander-avoit"), {QStringLiteral("lidar3")}}, nullptr, {}, {});
    QVERIFY(!bad.has_value());
    QCOMPARE(texts(bad.error()), (QStringList{data("laser.world") + QStringLiteral(": unknown controller template 'wander-avoit' (did you mean 'wander-avoid'?)"),
                                              data("laser.world") + QStringLiteral(": robot 'lidar3' is not in the world (did you mean 'lidar1'?)")}));
    Scene none;
    none.fileName = QStringLiteral("none.world");
    auto nobody = ControllerTemplate::generate(none, {}, nullptr, {}, {});
    QCOMPARE(texts(nobody.error()), QStringList{QStringLiteral("none.world: the world has no robots (position models) to control")});
    QCOMPARE(ControllerTemplate::ids(), (QStringList{u"wander-avoid"_qs, u"empty"_qs}));
    QCOMPARE(ControllerTemplate::title(QStringLiteral("wander-avoid")), QStringLiteral("wander and avoid"));
}

void TestControllerTemplate::starterExperimentText()
{
    const StarterController c = generate(data("sonar.world"));
    const StarterFiles files = StarterExperiment::filesFor(QStringLiteral("/tmp/exp/my scout"), QStringLiteral("scout"), data("sonar.world"));
    QCOMPARE(files.experiment, QStringLiteral("/tmp/exp/my scout/scout.exp"));
    QCOMPARE(files.behaviours, QStringLiteral("/tmp/exp/my scout/scout.xml"));
    QCOMPARE(files.variables, QStringLiteral("/tmp/exp/my scout/scout.var"));
    QCOMPARE(files.world, data("sonar.world"));
    QCOMPARE(files.playerConfig, QString());
    GaSettings ga;
    ga.populationSize = 8;
    ga.generations = 5;
    ga.seed = 42;
    ga.maxSimTime = 90;
    const QString relativeWorld = QDir(QStringLiteral("/tmp/exp/my scout")).relativeFilePath(data("sonar.world"));
    QCOMPARE(StarterExperiment::text(c, files, ga),
             QStringLiteral("# An experiment made by Bebal Studio: the \"wander and avoid\" starter controller (sonar) for scout of sonar.world.\n"
                            "# GA: the thesis's rates, elitism and tournaments (section 4.11).\n"
                            "CROSSOVER_RATE      0.8\n"
                            "MUTATION_RATE       0.5\n"
                            "NUM_ELITE           2\n"
                            "POPULATION_SIZE     8\n"
                            "TOURNAMENT_SIZE     2\n"
                            "GENERATIONS         5\n"
                            "SEED                42\n"
                            "WORLD               %1\n"
                            "BEHAVIOURS-FILE     scout.xml\n"
                            "VAR-FILE            scout.var\n"
                            "LOG_FOLDER          log/scout\n"
                            "\n"
                            "# Genes: every variable of the template, each within what the robots can do.\n"
                            "GENES               VAR_AVOID_RANGE:VAR_AVOID_SPEED:VAR_TURN_LEFT:VAR_TURN_RIGHT:VAR_WANDER_SPEED\n"
                            "GENE_RANGES         0.3-2:0-0.2:10-90:-90--10:0.04-0.4\n"
                            "\n"
                            "# Trial length (simulated seconds) and fitness: metres driven, divided by 1 + the collisions.\n"
                            "MAX_SIM_TIME        90\n"
                            "FITNESS             DISTANCE_TRAVELLED / (1 + COLLISIONS)\n")
                 .arg(relativeWorld));
    // A population of 2 keeps one elite and tournaments of 2.
    ga.populationSize = 2;
    auto exp = StarterExperiment::experiment(c, files, ga);
    QVERIFY(exp.has_value());
    QCOMPARE(exp->numElite, 1);
    QCOMPARE(exp->tournamentSize, 2);
    QCOMPARE(exp->geneRanges[3], (GeneRange{-90, -10}));
}

void TestControllerTemplate::starterExperimentLoadsAndEvaluates()
{
    QTemporaryDir dir;
    const StarterFiles files = StarterExperiment::filesFor(dir.filePath(QStringLiteral("new")), QStringLiteral("lidar"), data("laser.world"));
    GaSettings ga;
    ga.populationSize = 4;
    ga.generations = 2;
    ga.maxSimTime = 20;
    auto written = StarterExperiment::write(files, {}, ga);
    QVERIFY2(written.has_value(), written ? "" : qPrintable(texts(written.error()).join(u'\n')));
    QCOMPARE(*written, (QStringList{files.behaviours, files.variables, files.experiment}));
    auto loaded = loadExperiment(files.experiment, Registry::createDefault());
    QVERIFY2(loaded.has_value(), loaded ? "" : qPrintable(texts(loaded.error()).join(u'\n')));
    QCOMPARE(loaded->settings.populationSize, 4);
    QCOMPARE(loaded->settings.generations, 2);
    QCOMPARE(loaded->run.setup->maxSimTime, 20.0);
    QCOMPARE(loaded->run.setup->robotOfController, (std::vector<int>{0, 1}));
    QCOMPARE(loaded->geneVariables.size(), size_t(5));
    // Only notes about the look-alike includes' Stage GUI settings (gui_move, gui_nose).
    for (const Diagnostic& d : loaded->notices)
        QVERIFY2(d.severity == Diagnostic::Severity::Note && d.message.contains(QStringLiteral("is accepted and not needed here")),
                 qPrintable(d.toString()));
    QCOMPARE(loaded->notices.size(), 2);
    auto evaluator = TrialEvaluator::create(*loaded);
    QVERIFY(evaluator.has_value());
    const Evaluation e = (*evaluator)->evaluate(std::vector<double>{0.8, 0.04, 45, -45, 0.24}, 3);
    qInfo("fitness of the template's own values: %g", e.fitness);
    QVERIFY(e.fitness > 5);
}

void TestControllerTemplate::starterExperimentFromAConfig()
{
    QTemporaryDir dir;
    const StarterFiles files = StarterExperiment::filesFor(dir.path(), QStringLiteral("cfg"), data("laser.cfg"));
    QCOMPARE(files.world, QString());
    QCOMPARE(files.playerConfig, data("laser.cfg"));
    auto written = StarterExperiment::write(files, {QStringLiteral("empty"), {}}, GaSettings{});
    QVERIFY2(written.has_value(), written ? "" : qPrintable(texts(written.error()).join(u'\n')));
    auto exp = ExperimentFile::load(files.experiment);
    QVERIFY(exp.has_value());
    QCOMPARE(exp->playerConfig, QDir(dir.path()).relativeFilePath(data("laser.cfg")));
    QCOMPARE(exp->world, QString());
    QCOMPARE(exp->genes, (QStringList{u"VAR_SPEED"_qs, u"VAR_TURN"_qs}));
    auto loaded = loadExperiment(files.experiment, Registry::createDefault());
    QVERIFY2(loaded.has_value(), loaded ? "" : qPrintable(texts(loaded.error()).join(u'\n')));
    auto doc = BehaviourDocument::load(files.behaviours);
    QCOMPARE(robotTexts(*doc), (QStringList{u"lidar1@localhost:6665"_qs, u"lidar2@localhost:6670"_qs}));
}

void TestControllerTemplate::starterExperimentRefusesToOverwrite()
{
    QTemporaryDir dir;
    const StarterFiles files = StarterExperiment::filesFor(dir.path(), QStringLiteral("x"), data("plain.world"));
    QFile f(files.variables);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("VAR_MINE 1\n");
    f.close();
    auto written = StarterExperiment::write(files, {}, GaSettings{});
    QVERIFY(!written.has_value());
    QCOMPARE(texts(written.error()), QStringList{files.variables + QStringLiteral(": the file exists already: choose another name or folder")});
    QVERIFY(!QFile::exists(files.experiment));
    QVERIFY(!QFile::exists(files.behaviours));
    auto missing = StarterExperiment::write(StarterExperiment::filesFor(dir.path(), QStringLiteral("y"), data("nowhere.world")), {}, GaSettings{});
    QVERIFY(!missing.has_value());
    QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("y.exp"))));
}

QTEST_GUILESS_MAIN(TestControllerTemplate)
#include "tst_controllertemplate.moc"
