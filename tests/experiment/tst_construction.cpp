// The headline guarded: the thesis's construction task (examples/construction) still works.
// A change that stops the robots delivering blocks fails here in milliseconds, long before
// anyone runs the benchmark.
#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/experiment/setup.h"
#include "core/experiment/trial.h"

#include <QTest>

using namespace bebal;

class TestConstruction : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void shippedControllerDeliversBlocks_data()
    {
        QTest::addColumn<int>("robots");
        QTest::addColumn<int>("atLeast");
        // The hand-made controller with the shipped .var (generation 1's first individual):
        // 4 robots deliver all 10 blocks within 15 minutes, 2 robots at least 8.
        QTest::newRow("4 robots") << 4 << 8;
        QTest::newRow("2 robots") << 2 << 6;
    }
    void shippedControllerDeliversBlocks()
    {
        QFETCH(int, robots);
        QFETCH(int, atLeast);
        const QString dir = QStringLiteral(BEBAL_SOURCE_DIR "/examples/construction/");
        RunFiles files;
        files.world = dir + QStringLiteral("construction-%1.world").arg(robots);
        files.behaviours = dir + QStringLiteral("construction-%1.xml").arg(robots);
        files.variables = dir + QStringLiteral("construction.var");
        auto run = loadRun(files, Registry::createDefault());
        QVERIFY2(run, run ? "" : qPrintable(run.error().front().toString()));
        run->setup->maxSimTime = 900; // the thesis's 15 simulated minutes
        for (std::uint64_t seed : {1u, 2u, 3u}) {
            Trial trial(run->setup, run->setup->program->variableValues, seed);
            const TrialMetrics m = trial.run([](const TrialMetrics& metrics) { return metrics.blocksDropped >= 10; });
            QVERIFY2(m.blocksDropped >= atLeast, qPrintable(QStringLiteral("seed %1: %2 blocks delivered, expected at least %3")
                                                                .arg(seed).arg(m.blocksDropped).arg(atLeast)));
            QCOMPARE(m.robots, robots);
        }
    }
};

QTEST_GUILESS_MAIN(TestConstruction)
#include "tst_construction.moc"
