// `mpirun -np N bebal evolve` and `bebal sweep` under MPI, through the real binary and the real
// mpirun (built and registered only with -DBEBAL_WITH_MPI=ON; docs/cluster.md): results identical
// to the threaded run; a worker rank or rank 0 killed with SIGKILL stops the job with its
// checkpoint, and --resume (with MPI or without) ends identical to the uninterrupted run.
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <csignal>
#include <sys/types.h>

namespace {

struct Result {
    int exitCode = -1;
    QString out;
    QString err;
};

QStringList mpirunArgs(int ranks)
{
    return {QStringLiteral("--allow-run-as-root"), QStringLiteral("--oversubscribe"), QStringLiteral("-np"), QString::number(ranks),
            QStringLiteral(BEBAL_CLI)};
}

Result run(const QString& program, const QStringList& args)
{
    QProcess p;
    p.start(program, args);
    if (!p.waitForFinished(240000)) {
        p.kill();
        p.waitForFinished();
        return {-1, QString::fromUtf8(p.readAllStandardOutput()), QStringLiteral("timed out: ") + QString::fromUtf8(p.readAllStandardError())};
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2, QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

Result bebal(const QStringList& args) { return run(QStringLiteral(BEBAL_CLI), args); }
Result mpirun(int ranks, const QStringList& args) { return run(QStringLiteral(BEBAL_MPIEXEC), mpirunArgs(ranks) + args); }

QByteArray readFile(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray("<cannot read ") + path.toUtf8() + '>';
}

void write(const QString& path, const QByteArray& text)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
}

void copyExample(const QString& dir, const char* example)
{
    const QString from = QStringLiteral(BEBAL_SOURCE_DIR "/examples/") + QLatin1String(example);
    QDir().mkpath(dir + QStringLiteral("/examples/") + QLatin1String(example));
    for (const QString& f : QDir(from).entryList(QDir::Files))
        QVERIFY(QFile::copy(from + u'/' + f, dir + QStringLiteral("/examples/") + QLatin1String(example) + u'/' + f));
}

/// Everything of a run that does not depend on wall time: results.csv's fitness columns, every
/// NNNN.gen without its time_ms, best.var.
QStringList runResults(const QString& runDir)
{
    QStringList all;
    for (const QString& line : QString::fromUtf8(readFile(runDir + QStringLiteral("/results.csv"))).split(u'\n', Qt::SkipEmptyParts))
        all << line.section(u',', 0, 3);
    for (const QString& gen : QDir(runDir).entryList({QStringLiteral("*.gen")}, QDir::Files, QDir::Name)) {
        all << gen;
        for (const QString& line : QString::fromUtf8(readFile(runDir + u'/' + gen)).split(u'\n', Qt::SkipEmptyParts)) {
            QStringList cells = line.split(u',');
            cells.removeAt(1);
            all << cells.join(u',');
        }
    }
    all << QString::fromUtf8(readFile(runDir + QStringLiteral("/best.var")));
    return all;
}

/// gripper.exp with `generations` generations into log/NAME.
QString experiment(const QString& folder, const QString& name, int generations)
{
    QByteArray text = readFile(folder + QStringLiteral("/gripper.exp"));
    text.replace("GENERATIONS         50", "GENERATIONS         " + QByteArray::number(generations));
    text.replace("LOG_FOLDER          log/gripper", "LOG_FOLDER          log/" + name.toUtf8());
    const QString path = folder + u'/' + name + QStringLiteral(".exp");
    write(path, text);
    return path;
}

/// The generation checkpoint.json holds, 0 if none.
int checkpointGeneration(const QString& runDir)
{
    QFile f(runDir + QStringLiteral("/checkpoint.json"));
    if (!f.open(QIODevice::ReadOnly))
        return 0;
    return QJsonDocument::fromJson(f.readAll()).object().value(QStringLiteral("generation")).toInt();
}

/// The pid of the process with OMPI_COMM_WORLD_RANK=`rank` among mpirun's children, or 0.
pid_t rankPid(qint64 mpirun, int rank)
{
    for (const QString& entry : QDir(QStringLiteral("/proc")).entryList(QDir::Dirs)) {
        bool numeric = false;
        const pid_t pid = entry.toInt(&numeric);
        if (!numeric)
            continue;
        const QByteArray stat = readFile(QStringLiteral("/proc/%1/stat").arg(pid));
        const QList<QByteArray> fields = stat.mid(stat.lastIndexOf(')') + 2).split(' ');
        if (fields.size() < 2 || fields[1].toLongLong() != mpirun)
            continue;
        if (readFile(QStringLiteral("/proc/%1/environ").arg(pid)).split('\0').contains("OMPI_COMM_WORLD_RANK=" + QByteArray::number(rank)))
            return pid;
    }
    return 0;
}

} // namespace

class TestMpi : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString m_gripper;

    /// The reference: `name`.exp evolved threaded (2 threads), its run folder.
    QString threaded(const QString& name, int generations)
    {
        const QString exp = experiment(m_gripper, name + QStringLiteral("-threaded"), generations);
        const Result r = bebal({QStringLiteral("evolve"), QStringLiteral("-e"), exp, QStringLiteral("--threads"), QStringLiteral("2"),
                                QStringLiteral("--quiet")});
        if (r.exitCode != 0)
            qWarning("%s", qPrintable(r.err + r.out));
        return m_gripper + QStringLiteral("/log/%1-threaded/run_0001").arg(name);
    }

    /// Kills rank `victim` of `mpirun -np 3 bebal evolve` with SIGKILL once generation 2 is checkpointed.
    /// Returns the run folder (stopped mid-run).
    QString killedRun(const QString& name, int generations, int victim)
    {
        const QString exp = experiment(m_gripper, name, generations);
        const QString runDir = m_gripper + QStringLiteral("/log/%1/run_0001").arg(name);
        QProcess p;
        p.start(QStringLiteral(BEBAL_MPIEXEC), mpirunArgs(3) + QStringList{QStringLiteral("evolve"), QStringLiteral("-e"), exp,
                                                                           QStringLiteral("--threads"), QStringLiteral("1"), QStringLiteral("--quiet")});
        [&] { QVERIFY(p.waitForStarted()); }();
        pid_t pid = 0;
        for (int i = 0; i < 6000 && p.state() == QProcess::Running; ++i) {
            if (!pid)
                pid = rankPid(p.processId(), victim);
            if (pid && checkpointGeneration(runDir) >= 2)
                break;
            QThread::msleep(5);
        }
        [&] { QVERIFY2(pid != 0 && p.state() == QProcess::Running, "the run ended before the rank could be killed"); }();
        ::kill(pid, SIGKILL);
        [&] { QVERIFY(p.waitForFinished(120000)); }();
        const QString output = QString::fromUtf8(p.readAllStandardOutput() + p.readAllStandardError());
        // Open MPI ends the whole job when a rank dies; mpirun says so and fails.
        [&] {
            QVERIFY2(p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0, qPrintable(output));
            QVERIFY2(checkpointGeneration(runDir) >= 2 && checkpointGeneration(runDir) < generations,
                     qPrintable(QStringLiteral("checkpoint of generation %1").arg(checkpointGeneration(runDir))));
        }();
        return runDir;
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        copyExample(m_dir.path(), "gripper");
        m_gripper = m_dir.filePath(QStringLiteral("examples/gripper"));
    }

    void threeRanksEqualTheThreadedRun()
    {
        const QString reference = threaded(QStringLiteral("same"), 6);
        const QString exp = experiment(m_gripper, QStringLiteral("same-mpi"), 6);
        const Result r = mpirun(3, {QStringLiteral("evolve"), QStringLiteral("-e"), exp, QStringLiteral("--threads"), QStringLiteral("2")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.out));
        QVERIFY2(r.out.contains(QStringLiteral("2 MPI worker rank(s) with 4 thread(s) in all")), qPrintable(r.out));
        // Only rank 0 talks: one summary line, not three.
        QCOMPARE(r.out.count(QStringLiteral("done in ")), 1);
        const QString runDir = m_gripper + QStringLiteral("/log/same-mpi/run_0001");
        QCOMPARE(runResults(runDir).size(), runResults(reference).size());
        QCOMPARE(runResults(runDir), runResults(reference));
        QVERIFY(!QDir(m_gripper + QStringLiteral("/log/same-mpi/run_0002")).exists()); // the workers write nothing
    }

    void oneRankIsTheThreadedRun()
    {
        const QString reference = threaded(QStringLiteral("one"), 3);
        const QString exp = experiment(m_gripper, QStringLiteral("one-mpi"), 3);
        const Result r = mpirun(1, {QStringLiteral("evolve"), QStringLiteral("-e"), exp, QStringLiteral("--threads"), QStringLiteral("2")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.out));
        QVERIFY2(r.out.contains(QStringLiteral("× 1 trial(s), 2 thread(s), logs in")), qPrintable(r.out));
        QCOMPARE(runResults(m_gripper + QStringLiteral("/log/one-mpi/run_0001")), runResults(reference));
    }

    void killedWorkerResumesToTheSameResults_data()
    {
        QTest::addColumn<bool>("resumeWithMpi");
        QTest::newRow("resumed threaded") << false;
        QTest::newRow("resumed with mpirun -np 3") << true;
    }
    void killedWorkerResumesToTheSameResults()
    {
        QFETCH(bool, resumeWithMpi);
        const int generations = 60;
        const QString reference = threaded(QStringLiteral("worker"), generations);
        const QString name = resumeWithMpi ? QStringLiteral("worker-mpi") : QStringLiteral("worker-plain");
        const QString runDir = killedRun(name, generations, 1);
        if (QTest::currentTestFailed())
            return;
        const QStringList resume{QStringLiteral("evolve"), QStringLiteral("--resume"), runDir, QStringLiteral("--quiet")};
        const Result r = resumeWithMpi ? mpirun(3, resume) : bebal(resume);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.out));
        QVERIFY(readFile(runDir + QStringLiteral("/run.log")).contains("resumed from the checkpoint of generation"));
        QCOMPARE(checkpointGeneration(runDir), generations);
        QCOMPARE(runResults(runDir), runResults(reference));
    }

    void killedMasterLeavesAResumableCheckpoint()
    {
        const int generations = 60;
        const QString reference = threaded(QStringLiteral("master"), generations);
        const QString runDir = killedRun(QStringLiteral("master-killed"), generations, 0);
        if (QTest::currentTestFailed())
            return;
        const Result r = bebal({QStringLiteral("evolve"), QStringLiteral("--resume"), runDir, QStringLiteral("--quiet")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.out));
        QCOMPARE(runResults(runDir), runResults(reference));
    }

    void badInputEndsEveryRank()
    {
        // Rank 0 refuses (exit 2) and the workers, waiting for it, quit instead of hanging.
        const Result r = mpirun(3, {QStringLiteral("evolve"), QStringLiteral("-e"), m_gripper + QStringLiteral("/missing.exp")});
        QVERIFY2(r.exitCode != 0 && r.exitCode != -1, qPrintable(r.err + r.out));
        QVERIFY2(r.err.contains(QStringLiteral("missing.exp")), qPrintable(r.err));
        const Result usage = mpirun(2, {QStringLiteral("evolve"), QStringLiteral("--threads"), QStringLiteral("x")});
        QVERIFY2(usage.exitCode != 0 && usage.exitCode != -1, qPrintable(usage.err + usage.out));
        QVERIFY2(usage.err.contains(QStringLiteral("--threads must be a whole number")), qPrintable(usage.err));
    }

    void pluginsReachEveryRank()
    {
        // rank 0 loads --plugin (the compass example's PLUGINS file is not built in the copy:
        // the plugin of the same name counts) and sends its file to the workers.
        copyExample(m_dir.path(), "plugin-compass");
        const QString folder = m_dir.filePath(QStringLiteral("examples/plugin-compass"));
        const QString exp = folder + QStringLiteral("/compass.exp");
        const QStringList evolve{QStringLiteral("evolve"), QStringLiteral("--plugin"), QStringLiteral(COMPASS_PLUGIN_PATH), QStringLiteral("-e"),
                                 exp, QStringLiteral("--generations"), QStringLiteral("2"), QStringLiteral("--quiet")};
        const Result threadedRun = bebal(evolve + QStringList{QStringLiteral("--threads"), QStringLiteral("2")});
        QVERIFY2(threadedRun.exitCode == 0, qPrintable(threadedRun.err + threadedRun.out));
        const Result ranks = mpirun(3, evolve + QStringList{QStringLiteral("--threads"), QStringLiteral("1")});
        QVERIFY2(ranks.exitCode == 0, qPrintable(ranks.err + ranks.out));
        const QStringList reference = runResults(folder + QStringLiteral("/log/compass/run_0001"));
        QVERIFY(reference.size() > 2);
        QCOMPARE(runResults(folder + QStringLiteral("/log/compass/run_0002")), reference);
        // Without the plugin rank 0 refuses and no rank hangs.
        const Result missing = mpirun(3, {QStringLiteral("evolve"), QStringLiteral("-e"), exp, QStringLiteral("--generations"), QStringLiteral("1")});
        QVERIFY2(missing.exitCode == 2, qPrintable(missing.err + missing.out));
        QVERIFY2(missing.err.contains(QStringLiteral("build/libbebal_compass.so': no such file")), qPrintable(missing.err));
        const Result sweep = mpirun(3, {QStringLiteral("sweep"), QStringLiteral("--plugin"), QStringLiteral(COMPASS_PLUGIN_PATH), QStringLiteral("-e"), exp,
                                        QStringLiteral("--seeds"), QStringLiteral("1-2"), QStringLiteral("--set"), QStringLiteral("GENERATIONS=2"),
                                        QStringLiteral("--out"), m_dir.filePath(QStringLiteral("sweep-plugin"))});
        QVERIFY2(sweep.exitCode == 0, qPrintable(sweep.err + sweep.out));
        QVERIFY2(sweep.out.contains(QStringLiteral("sweep done: 2 run(s)")), qPrintable(sweep.out));
    }

    void sweepOverRanksEqualsTheLocalSweep()
    {
        const QStringList sweep{QStringLiteral("sweep"), QStringLiteral("-e"), m_gripper + QStringLiteral("/gripper.exp"), QStringLiteral("--seeds"),
                                QStringLiteral("1-2"), QStringLiteral("--set"), QStringLiteral("POPULATION_SIZE=6,8"), QStringLiteral("--set"),
                                QStringLiteral("GENERATIONS=3")};
        const QString local = m_dir.filePath(QStringLiteral("sweep-local")), ranks = m_dir.filePath(QStringLiteral("sweep-mpi"));
        const Result a = bebal(sweep + QStringList{QStringLiteral("--out"), local, QStringLiteral("--jobs"), QStringLiteral("2")});
        QVERIFY2(a.exitCode == 0, qPrintable(a.err + a.out));
        const Result b = mpirun(3, sweep + QStringList{QStringLiteral("--out"), ranks});
        QVERIFY2(b.exitCode == 0, qPrintable(b.err + b.out));
        QVERIFY2(b.out.contains(QStringLiteral("over 2 MPI worker rank(s), 1 at a time × 1 thread(s) each per rank")), qPrintable(b.out));
        QVERIFY2(b.out.contains(QStringLiteral("sweep done: 4 run(s)")), qPrintable(b.out));
        for (int run = 1; run <= 4; ++run) {
            const QString folder = QStringLiteral("/%1/run_0001").arg(run, 4, 10, QLatin1Char('0'));
            QCOMPARE(runResults(ranks + folder), runResults(local + folder));
        }
        QCOMPARE(readFile(ranks + QStringLiteral("/sweep.csv")).replace("sweep-mpi", "X"),
                 readFile(local + QStringLiteral("/sweep.csv")).replace("sweep-local", "X"));
    }
};

QTEST_GUILESS_MAIN(TestMpi)
#include "tst_mpi.moc"
