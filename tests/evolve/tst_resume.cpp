#include "core/evolve/checkpoint.h"
#include "core/evolve/evolution.h"

#include "evolvetestutil.h"
#include "syntheticevaluator.h"

#include <QDeadlineTimer>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

using namespace bebal;
using namespace bebal::test;

class TestResume : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void killedRunResumesToTheSameResults()
    {
        constexpr int kGenerations = 30;
        QTemporaryDir tmp;
        const QString killedFolder = tmp.path() + u"/killed"_qs;

        QProcess child;
        child.start(QStringLiteral(EVOLVE_CHILD), {killedFolder, QString::number(kGenerations)});
        QVERIFY2(child.waitForStarted(), qPrintable(child.errorString()));
        // A safety limit for a hung child, not a timing expectation.
        const QDeadlineTimer limit(120000);
        while (!child.canReadLine() && !limit.hasExpired() && child.state() == QProcess::Running)
            child.waitForReadyRead(100);
        const QString runDir = QString::fromLocal8Bit(child.readLine()).trimmed();
        QVERIFY2(!runDir.isEmpty(), child.readAllStandardError().constData());

        int seen = -1;
        while (!limit.hasExpired() && child.state() == QProcess::Running) {
            if (auto cp = Checkpoint::load(runDir); cp && cp->generation >= 2) {
                seen = cp->generation;
                break;
            }
            QThread::msleep(5);
        }
        QVERIFY2(seen >= 2, "the child never checkpointed generation 2");
        child.kill(); // SIGKILL: no chance to tidy up
        QVERIFY(child.waitForFinished(10000));
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);
        auto atKill = Checkpoint::load(runDir);
        QVERIFY2(atKill, why(atKill).constData());
        QVERIFY2(atKill->generation < kGenerations, "the child finished before it was killed");
        qInfo("killed the child after generation %d of %d", atKill->generation, kGenerations);

        ExperimentFile settings = quadraticSettings(killedFolder);
        settings.generations = kGenerations;
        auto resumed = Evolution::resume(runDir, settings, quadraticVars(), std::make_shared<QuadraticEvaluator>());
        QVERIFY2(resumed, why(resumed).constData());
        QCOMPARE(resumed->lastGeneration(), atKill->generation);
        const auto outcome = resumed->run();
        QVERIFY(outcome && *outcome == Evolution::Outcome::Finished);

        ExperimentFile straight = quadraticSettings(tmp.path() + u"/straight"_qs);
        straight.generations = kGenerations;
        auto reference = Evolution::create(straight, quadraticVars(), std::make_shared<QuadraticEvaluator>());
        QVERIFY(reference);
        QVERIFY(reference->run());

        QCOMPARE(fitnessColumns(runDir).size(), kGenerations + 1);
        QCOMPARE(fitnessColumns(runDir), fitnessColumns(reference->runDirectory()));
        QCOMPARE(generations(runDir), generations(reference->runDirectory()));
        QCOMPARE(readLines(runDir + u"/best.var"_qs), readLines(reference->runDirectory() + u"/best.var"_qs));
        QCOMPARE(resumed->best(), reference->best());
    }
};

QTEST_GUILESS_MAIN(TestResume)
#include "tst_resume.moc"
