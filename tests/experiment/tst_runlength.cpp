// How long a run lasts (runLength()): --time / MAX_SIM_TIME, the robots' timeout, quit_time,
// the fallback, and the note for robots cut short.
#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/evolve/trialevaluator.h"
#include "core/experiment/runlength.h"
#include "core/experiment/setup.h"
#include "core/experiment/trial.h"
#include "core/sim/world.h"

#include <QTest>

#include <optional>

using namespace bebal;

namespace {

const QString kSource = QStringLiteral(BEBAL_SOURCE_DIR);

/// The avoid example's setup with robots named `names` whose timeouts are `timeouts` (0 = none)
/// and the world's quit_time `quitTime`.
TrialSetup setupWith(const QStringList& names, const QList<double>& timeouts, double quitTime)
{
    RunFiles files;
    files.world = kSource + QStringLiteral("/examples/avoid/avoid.world");
    files.behaviours = kSource + QStringLiteral("/examples/avoid/avoid.xml");
    files.variables = kSource + QStringLiteral("/examples/avoid/avoid.var");
    auto loaded = loadRun(files, Registry::createDefault());
    if (!loaded)
        qFatal("cannot load the avoid example");
    TrialSetup setup = *loaded->setup;
    auto program = std::make_shared<Program>(*setup.program);
    program->robots.clear();
    for (qsizetype i = 0; i < names.size(); ++i) {
        RobotSpec r;
        r.name = names[i];
        r.timeout = timeouts.value(i);
        program->robots << r;
    }
    setup.program = program;
    auto scene = std::make_shared<Scene>(*setup.scene);
    scene->quitTime = quitTime;
    setup.scene = scene;
    return setup;
}

} // namespace

class TestRunLength : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void lengthAndSource_data()
    {
        QTest::addColumn<QList<double>>("timeouts");
        QTest::addColumn<double>("quitTime");
        QTest::addColumn<double>("requested"); // 0 = not given
        QTest::addColumn<double>("fallback");
        QTest::addColumn<double>("seconds");
        QTest::addColumn<int>("source");
        QTest::addColumn<QString>("note");
        using S = RunLength::Source;
        QTest::newRow("timeout before quit_time") << QList<double>{30, 12.5} << 900.0 << 0.0 << 60.0 << 30.0 << int(S::RobotTimeout) << QString();
        QTest::newRow("timeout, no quit_time") << QList<double>{0, 300} << 0.0 << 0.0 << 60.0 << 300.0 << int(S::RobotTimeout) << QString();
        QTest::newRow("timeout after quit_time")
            << QList<double>{300, 200, 5} << 100.0 << 0.0 << 60.0 << 100.0 << int(S::QuitTime)
            << QStringLiteral("robot1's timeout is 300 s, robot2's 200 s, but the run stops at 100 s (quit_time)");
        QTest::newRow("--time before timeout") << QList<double>{30} << 900.0 << 10.0 << 60.0 << 10.0 << int(S::Requested)
                                               << QStringLiteral("robot1's timeout is 30 s but the run stops at 10 s (--time)");
        QTest::newRow("--time after timeout") << QList<double>{30} << 0.0 << 45.5 << 60.0 << 45.5 << int(S::Requested) << QString();
        QTest::newRow("quit_time only") << QList<double>{0} << 900.0 << 0.0 << 60.0 << 900.0 << int(S::QuitTime) << QString();
        QTest::newRow("fallback") << QList<double>{0} << 0.0 << 0.0 << 60.0 << 60.0 << int(S::Fallback) << QString();
        QTest::newRow("nothing") << QList<double>{0} << 0.0 << 0.0 << 0.0 << 0.0 << int(S::None) << QString();
    }
    void lengthAndSource()
    {
        QFETCH(QList<double>, timeouts);
        QFETCH(double, quitTime);
        QFETCH(double, requested);
        QFETCH(double, fallback);
        QFETCH(double, seconds);
        QFETCH(int, source);
        QFETCH(QString, note);
        const QStringList names{QStringLiteral("robot1"), QStringLiteral("robot2"), QStringLiteral("robot3")};
        const TrialSetup setup = setupWith(names.mid(0, timeouts.size()), timeouts, quitTime);
        const RunLength r = runLength(setup, requested > 0 ? std::optional<double>(requested) : std::nullopt, QStringLiteral("--time"), fallback);
        QCOMPARE(r.seconds, seconds);
        QCOMPARE(int(r.source), source);
        QCOMPARE(r.note(QStringLiteral("the run")), note);
    }
    void experimentTimingDefaultsToTheTimeout()
    {
        // MAX_SIM_TIME set: it wins, and a longer timeout is noted at its line.
        TrialSetup setup = setupWith({QStringLiteral("robot1")}, {300}, 900);
        auto exp = ExperimentFile::parse(QStringLiteral("SIM_INTERVAL_SIM 50\nMAX_SIM_TIME 60\n"), QStringLiteral("t.exp"));
        QVERIFY(exp);
        const Diagnostics notes = applyExperimentTiming(*exp, setup);
        QCOMPARE(setup.maxSimTime, 60.0);
        QCOMPARE(setup.interval, 0.05);
        QCOMPARE(notes.size(), 1);
        QCOMPARE(notes[0].toString(), QStringLiteral("t.exp:2: note: robot1's timeout is 300 s but each trial stops at 60 s (MAX_SIM_TIME)"));
        // No MAX_SIM_TIME: the timeout.
        auto none = ExperimentFile::parse(QString(), QStringLiteral("t.exp"));
        QVERIFY(none);
        TrialSetup timed = setupWith({QStringLiteral("robot1")}, {300}, 900);
        QCOMPARE(applyExperimentTiming(*none, timed), Diagnostics{});
        QCOMPARE(timed.maxSimTime, 300.0);
        // … else quit_time; with neither, an error.
        TrialSetup quit = setupWith({QStringLiteral("robot1")}, {0}, 900);
        QCOMPARE(applyExperimentTiming(*none, quit), Diagnostics{});
        QCOMPARE(quit.maxSimTime, 900.0);
        TrialSetup endless = setupWith({QStringLiteral("robot1")}, {0}, 0);
        const Diagnostics error = applyExperimentTiming(*none, endless);
        QCOMPARE(error.size(), 1);
        QCOMPARE(error[0].toString(), QStringLiteral("t.exp: no time limit: set MAX_SIM_TIME (seconds), a robot's timeout or the world's quit_time"));
    }
    void aTimedRunEndsAtTheTimeout()
    {
        // A trial as long as the robot's timeout: the controller acts to the end, and the run stops there.
        TrialSetup setup = setupWith({QStringLiteral("robot1")}, {12.5}, 900);
        setup.maxSimTime = runLength(setup, std::nullopt, QString(), 60).seconds;
        Trial trial(std::make_shared<const TrialSetup>(setup), setup.program->variableValues, 1);
        const TrialMetrics m = trial.run();
        QCOMPARE(m.actualRuntime, 12.5);
        QCOMPARE(m.maximalRuntime, 12.5);
        QCOMPARE(trial.world().steps(), 125);
    }
};

QTEST_GUILESS_MAIN(TestRunLength)
#include "tst_runlength.moc"
