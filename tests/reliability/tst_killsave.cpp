// Kill during saves (issue 12, item 3): SIGKILLs save_child at seeded random moments while it
// saves the files users rely on, over and over, and checks after every kill that each file is
// whole: byte for byte one of the two versions the child writes, and accepted by its loader.

#include "runfolder.h"
#include "savecontent.h"

#include "core/evolve/runlog.h"
#include "core/formats/behaviourdocument.h"
#include "core/formats/experimentfile.h"
#include "core/formats/varfile.h"
#include "core/formats/worldfile.h"

#include <QDeadlineTimer>
#include <QProcess>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

using namespace bebal;
using namespace bebal::reliability;

namespace {

constexpr int kRunKills = 30;
constexpr int kStudioKills = 20;

void copyInto(const QString& from, const QString& to)
{
    QDir().mkpath(to);
    for (const QString& f : QDir(from).entryList(QDir::Files))
        QFile::copy(from + u'/' + f, to + u'/' + f);
}

/// Which version (0, 1) `bytes` is, -1 if neither.
int versionOf(const QByteArray& bytes, const QString& snapshots, const QString& name)
{
    for (int v : {0, 1})
        if (!bytes.isEmpty() && bytes == readBytes(QStringLiteral("%1/version%2/%3").arg(snapshots).arg(v).arg(name)))
            return v;
    return -1;
}

/// Starts save_child, waits for "ready", kills it after a random delay; false on a failure.
bool killOnce(QProcess& child, const QStringList& args, QRandomGenerator& rng, int maxDelayMs)
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(u"QT_QPA_PLATFORM"_qs, u"offscreen"_qs); // the studio's documents need a QApplication
    child.setProcessEnvironment(env);
    child.start(QStringLiteral(SAVE_CHILD), args);
    if (!child.waitForStarted())
        return false;
    const QDeadlineTimer limit(60000); // a safety limit for a hung child, not a timing expectation
    while (!child.canReadLine() && child.state() == QProcess::Running && !limit.hasExpired())
        child.waitForReadyRead(50);
    if (child.readLine().trimmed() != "ready") {
        qWarning("save_child did not get ready: %s", child.readAllStandardError().constData());
        child.kill();
        child.waitForFinished();
        return false;
    }
    QThread::usleep(rng.bounded(static_cast<quint32>(maxDelayMs * 1000)));
    const bool running = child.state() == QProcess::Running;
    child.kill();
    child.waitForFinished();
    if (!running)
        qWarning("save_child ended by itself: %s", child.readAllStandardError().constData());
    return running;
}

} // namespace

class TestKillSave : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void runFilesAreAlwaysWhole()
    {
        QTemporaryDir tmp;
        const QString run = tmp.path() + u"/run_0001"_qs;
        QVERIFY(QDir().mkpath(run));
        QRandomGenerator rng(2026);
        QProcess child;
        child.setProcessChannelMode(QProcess::SeparateChannels);
        int torn = 0, runLogLines = 0, leftovers = 0;
        int versions[2] = {0, 0};
        const Checkpoint expected[2] = {saveCheckpoint(0), saveCheckpoint(1)};
        for (int k = 0; k < kRunKills; ++k) {
            QVERIFY2(killOnce(child, {u"run"_qs, run}, rng, 150), "save_child was not killed in its save loop");
            for (const QString& name : {u"checkpoint.json"_qs, u"0005.gen"_qs, u"best.var"_qs}) {
                const int v = versionOf(readBytes(run + u'/' + name), tmp.path(), name);
                QVERIFY2(v >= 0, qPrintable(QStringLiteral("kill %1: %2 is neither version").arg(k).arg(name)));
                if (name == u"checkpoint.json"_qs) {
                    ++versions[v];
                    auto loaded = Checkpoint::load(run);
                    QVERIFY2(loaded, qPrintable(loaded ? QString() : loaded.error()));
                    loaded->experiment = expected[v].experiment;
                    QVERIFY(*loaded == expected[v]);
                }
            }
            auto best = VarFile::load(run + u"/best.var"_qs);
            QVERIFY(best);
            QCOMPARE(best->names().size(), kSaveGenes + 1);
            // results.csv: rewritten whole (RunLog::reopen), then one row appended (writeGeneration).
            const QByteArray results = readBytes(run + u"/results.csv"_qs);
            bool whole = false;
            for (int v : {0, 1}) {
                const QByteArray full = readBytes(QStringLiteral("%1/version%2/results.csv").arg(tmp.path()).arg(v));
                const QByteArray rewritten = full.left(full.lastIndexOf('\n', full.size() - 2) + 1);
                if (results == full || results == rewritten)
                    whole = true;
                else if (results.startsWith(rewritten) && full.startsWith(results))
                    ++torn; // a row cut short: counted, and a failure below
            }
            QVERIFY2(whole, qPrintable(QStringLiteral("kill %1: results.csv is neither version (%2 bytes)").arg(k).arg(results.size())));
            // run.log is appended to: every line the reader finds is a whole message.
            const RunLogSessions log = RunLogSessions::read(run + u"/run.log"_qs);
            torn += log.tornLines;
            runLogLines = log.lines;
            leftovers = static_cast<int>(saveLeftovers(run).size());
        }
        QVERIFY(runLogLines >= 2 * kRunKills); // at least the two lines before each "ready"
        // Which version a kill finds depends on the machine's speed: both are whole, so seeing
        // only one is no failure, but it says the kills did not spread over the save loop.
        if (versions[0] == 0 || versions[1] == 0)
            qWarning("every kill found the same version of checkpoint.json");
        qInfo("%d kills: checkpoint.json version 0 %d times, version 1 %d times; %d run.log lines, %d torn; "
              "%d QSaveFile leftover(s)",
              kRunKills, versions[0], versions[1], runLogLines, torn, leftovers);
        QCOMPARE(torn, 0);
    }

    void studioSavesAreAlwaysWhole()
    {
#ifndef BEBAL_SAVE_CHILD_STUDIO
        QSKIP("the studio is not built (BEBAL_BUILD_STUDIO=OFF)");
#endif
        QTemporaryDir tmp;
        copyInto(QStringLiteral(BEBAL_SOURCE_DIR "/examples/gripper"), tmp.path() + u"/examples/gripper"_qs);
        const QString folder = tmp.path() + u"/examples/gripper"_qs;
        const QString snapshots = tmp.path() + u"/examples"_qs;
        QRandomGenerator rng(2027);
        QProcess child;
        int versions[2] = {0, 0};
        int leftovers = 0;
        for (int k = 0; k < kStudioKills; ++k) {
            QVERIFY2(killOnce(child, {u"studio"_qs, folder + u"/gripper.exp"_qs}, rng, 40), "save_child was not killed in its save loop");
            for (const QString& name : {u"gripper.xml"_qs, u"gripper.var"_qs, u"gripper.exp"_qs, u"gripper.world"_qs}) {
                const int v = versionOf(readBytes(folder + u'/' + name), snapshots, name);
                QVERIFY2(v >= 0, qPrintable(QStringLiteral("kill %1: %2 is neither version").arg(k).arg(name)));
                if (name == u"gripper.xml"_qs)
                    ++versions[v];
            }
            QVERIFY(BehaviourDocument::load(folder + u"/gripper.xml"_qs));
            QVERIFY(VarFile::load(folder + u"/gripper.var"_qs));
            QVERIFY(ExperimentFile::load(folder + u"/gripper.exp"_qs));
            for (const QString& f : QDir(folder).entryList(QDir::Files))
                leftovers += f.count(u'.') > 1;
        }
        QVERIFY(!readBytes(snapshots + u"/version0/gripper.world"_qs).isEmpty());
        QVERIFY(readBytes(snapshots + u"/version0/gripper.world"_qs) != readBytes(snapshots + u"/version1/gripper.world"_qs));
        QVERIFY(readBytes(snapshots + u"/version0/gripper.exp"_qs) != readBytes(snapshots + u"/version1/gripper.exp"_qs));
        qInfo("%d kills: gripper.xml version 0 %d times, version 1 %d times; %d QSaveFile leftover(s)", kStudioKills,
              versions[0], versions[1], leftovers);
    }

    void runLogReaderSurvivesATornLine()
    {
        // A kill in the middle of an append leaves a line without its end. The next session's
        // first message starts on a line of its own (RunLog::log ends the torn line first), so
        // the reader finds no glued line, and the torn one is no message it knows.
        QTemporaryDir tmp;
        QFile f(tmp.path() + u"/run.log"_qs);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("2026-12-18T05:59:15.499 new run of 'x.exp': population 2, 3 generations, 1 trials, seed 1\n"
                "2026-12-18T05:59:15.500 evaluating generation 1 on 1 thread\n"
                "2026-12-18T05:59:15.519 generation 1: min 1, avg 2, max 3, 0.001 s\n"
                "2026-12-18T05:59:15.520 generation 2: mi");
        f.close();
        auto log = RunLog::reopen(tmp.path(), {}, {});
        QVERIFY(log);
        QVERIFY(!log->log(u"resumed from the checkpoint of generation 1"_qs));
        QVERIFY(!log->log(u"generation 2: min 1, avg 2, max 3, 0.001 s"_qs));
        const RunLogSessions read = RunLogSessions::read(tmp.path() + u"/run.log"_qs);
        QVERIFY(readBytes(tmp.path() + u"/run.log"_qs).contains("generation 2: mi\n2026-"));
        QCOMPARE(read.tornLines, 0);
        QCOMPARE(read.sessions.size(), std::size_t(2));
        QCOMPARE(read.sessions[0].completed, std::vector<int>{1});
        QCOMPARE(read.sessions[1].resumedFrom, 1);
        QCOMPARE(read.sessions[1].completed, std::vector<int>{2});
    }
};

QTEST_GUILESS_MAIN(TestKillSave)
#include "tst_killsave.moc"
