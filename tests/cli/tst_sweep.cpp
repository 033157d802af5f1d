// bebal sweep and bebal summarize through the real binary on the gripper example (tiny runs).
#include "clitestsupport.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <cmath>

using namespace clitest;

namespace {

QByteArray readFile(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray("<cannot read ") + path.toUtf8() + '>';
}

/// results.csv without its time column.
QStringList fitnessColumns(const QString& runDir)
{
    QStringList rows;
    for (const QString& line : QString::fromUtf8(readFile(runDir + QStringLiteral("/results.csv"))).split(u'\n', Qt::SkipEmptyParts))
        rows << line.section(u',', 0, 3);
    return rows;
}

/// A NNNN.gen without its time_ms column (wall time differs between any two runs).
QStringList genWithoutTimes(const QString& path)
{
    QStringList rows;
    for (const QString& line : QString::fromUtf8(readFile(path)).split(u'\n', Qt::SkipEmptyParts)) {
        QStringList cells = line.split(u',');
        if (cells.size() > 1)
            cells.removeAt(1);
        rows << cells.join(u',');
    }
    return rows;
}

/// Everything of a run that does not depend on wall time: fitness columns, every .gen, best.var.
QStringList runResults(const QString& runDir)
{
    QStringList all = fitnessColumns(runDir);
    for (const QString& gen : QDir(runDir).entryList({QStringLiteral("*.gen")}, QDir::Files, QDir::Name))
        all << gen << genWithoutTimes(runDir + u'/' + gen);
    all << QString::fromUtf8(readFile(runDir + QStringLiteral("/best.var")));
    return all;
}

/// gripper.exp with another population, 4 generations and its own log folder.
QString aloneExperiment(const QString& folder, int population)
{
    QByteArray text = readFile(folder + QStringLiteral("/gripper.exp"));
    text.replace("POPULATION_SIZE     12", "POPULATION_SIZE     " + QByteArray::number(population));
    text.replace("GENERATIONS         50", "GENERATIONS         4");
    text.replace("LOG_FOLDER          log/gripper", "LOG_FOLDER          log/alone-" + QByteArray::number(population));
    const QString path = folder + QStringLiteral("/alone-%1.exp").arg(population);
    write(path, text);
    return path;
}

QString meanSd(const std::vector<double>& v)
{
    double mean = 0;
    for (double x : v)
        mean += x / static_cast<double>(v.size());
    double sq = 0;
    for (double x : v)
        sq += (x - mean) * (x - mean);
    const double sd = v.size() > 1 ? std::sqrt(sq / static_cast<double>(v.size() - 1)) : 0;
    return QStringLiteral("%1 ± %2").arg(mean, 0, 'f', 2).arg(sd, 0, 'f', 2);
}

} // namespace

class TestSweep : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString m_gripper;

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        copyExample(m_dir.path(), "gripper");
        m_gripper = m_dir.filePath(QStringLiteral("examples/gripper"));
    }

    void sweepEqualsEachRunAlone()
    {
        const QString out = m_dir.filePath(QStringLiteral("sw"));
        const Result r = bebal({QStringLiteral("sweep"), QStringLiteral("-e"), m_gripper + QStringLiteral("/gripper.exp"), QStringLiteral("--seeds"),
                                QStringLiteral("1-3"), QStringLiteral("--set"), QStringLiteral("POPULATION_SIZE=6,8"), QStringLiteral("--set"),
                                QStringLiteral("GENERATIONS=4"), QStringLiteral("--out"), out, QStringLiteral("--jobs"), QStringLiteral("2")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.out));
        QVERIFY2(r.out.contains(QStringLiteral("sweep: 6 run(s) (2 setting(s) × 3 seed(s)), 2 at a time × 1 thread(s) each")), qPrintable(r.out));
        QVERIFY2(r.out.contains(QStringLiteral("run 4 (gripper.exp POPULATION_SIZE=8 GENERATIONS=4, seed 1): best fitness")), qPrintable(r.out));
        QVERIFY2(r.out.contains(QStringLiteral("sweep done: 6 run(s)")), qPrintable(r.out));
        const QStringList csv = QString::fromUtf8(readFile(out + QStringLiteral("/sweep.csv"))).split(u'\n', Qt::SkipEmptyParts);
        QCOMPARE(csv.size(), 7);
        QCOMPARE(csv[0], QStringLiteral("run,folder,experiment,POPULATION_SIZE,GENERATIONS,seed,status,generations,best_fitness,"
                                        "first10_min,first10_avg,first10_max,last10_min,last10_avg,last10_max"));
        for (int p : {6, 8}) {
            const QString exp = aloneExperiment(m_gripper, p);
            for (int seed = 1; seed <= 3; ++seed) {
                const Result alone = bebal({QStringLiteral("evolve"), QStringLiteral("-e"), exp, QStringLiteral("--seed"), QString::number(seed),
                                            QStringLiteral("--quiet")});
                QVERIFY2(alone.exitCode == 0, qPrintable(alone.err + alone.out));
                const int run = (p == 6 ? 0 : 3) + seed;
                const QString swept = out + QStringLiteral("/%1/run_0001").arg(run, 4, 10, QLatin1Char('0'));
                const QString own = m_gripper + QStringLiteral("/log/alone-%1/run_%2").arg(p).arg(seed, 4, 10, QLatin1Char('0'));
                const QStringList a = runResults(swept), b = runResults(own);
                QCOMPARE(fitnessColumns(swept).size(), 5);
                QCOMPARE(genWithoutTimes(swept + QStringLiteral("/0001.gen")).size(), p + 1);
                QCOMPARE(a, b);
                // The sweep.csv row: its settings, status, and the means of results.csv (4 < 10 generations: all of them).
                const QStringList row = csv[run].split(u',');
                QCOMPARE(row.mid(0, 8), (QStringList{QString::number(run), QStringLiteral("%1/run_0001").arg(run, 4, 10, QLatin1Char('0')),
                                                     QStringLiteral("../examples/gripper/gripper.exp"), QString::number(p), QStringLiteral("4"),
                                                     QString::number(seed), QStringLiteral("done"), QStringLiteral("4")}));
                double maxMean = 0, best = 0;
                for (int g = 1; g <= 4; ++g) {
                    const double m = fitnessColumns(swept)[g].section(u',', 3, 3).toDouble();
                    maxMean += m / 4;
                    best = std::max(best, m);
                }
                QCOMPARE(row[8].toDouble(), best);
                QVERIFY2(std::abs(row[11].toDouble() - maxMean) < 1e-9 * std::max(1.0, maxMean), qPrintable(csv[run]));
            }
        }

        // bebal summarize on the sweep: mean ± sd per setting as computed here from results.csv.
        const Result s = bebal({QStringLiteral("summarize"), out});
        QVERIFY2(s.exitCode == 0, qPrintable(s.err + s.out));
        for (int p : {6, 8}) {
            const QString label = QStringLiteral("gripper.exp POPULATION_SIZE=%1 GENERATIONS=4: 3 run(s), 4 generation(s)").arg(p);
            QVERIFY2(s.out.contains(label), qPrintable(s.out));
            const QString block = s.out.mid(s.out.indexOf(label));
            for (int column = 1; column <= 3; ++column) {
                std::vector<double> means;
                for (int seed = 1; seed <= 3; ++seed) {
                    const QStringList rows = fitnessColumns(out + QStringLiteral("/%1/run_0001").arg((p == 6 ? 0 : 3) + seed, 4, 10, QLatin1Char('0')));
                    double m = 0;
                    for (int g = 1; g <= 4; ++g)
                        m += rows[g].section(u',', column, column).toDouble() / 4;
                    means.push_back(m);
                }
                const QString name = column == 1 ? QStringLiteral("min") : column == 2 ? QStringLiteral("avg") : QStringLiteral("max");
                const QString line = block.section(u'\n', column + 1, column + 1);
                QVERIFY2(line.startsWith(QStringLiteral("  %1  %2").arg(name, meanSd(means))), qPrintable(line + u'\n' + s.out));
                QVERIFY2(line.contains(QStringLiteral("  ") + meanSd(means)), qPrintable(line)); // last 4 = first 4
            }
        }
        QVERIFY(readFile(out + QStringLiteral("/summary.png")).startsWith("\x89PNG"));
        QVERIFY(readFile(out + QStringLiteral("/summary.svg")).contains("<polygon"));

        // The runs made alone, given as run folders, group into the same two settings with the same numbers.
        QStringList folders{QStringLiteral("summarize")};
        for (int p : {6, 8})
            for (int seed = 1; seed <= 3; ++seed)
                folders << m_gripper + QStringLiteral("/log/alone-%1/run_%2").arg(p).arg(seed, 4, 10, QLatin1Char('0'));
        folders << QStringLiteral("--no-chart");
        const Result loose = bebal(folders);
        QVERIFY2(loose.exitCode == 0, qPrintable(loose.err + loose.out));
        QVERIFY2(loose.out.contains(QStringLiteral("alone-6.exp POPULATION_SIZE=6: 3 run(s), 4 generation(s)")), qPrintable(loose.out));
        auto numbers = [](const QString& text, const QString& label) {
            const QString block = text.mid(text.indexOf(label));
            return block.section(u'\n', 1, 4);
        };
        QCOMPARE(numbers(loose.out, QStringLiteral("alone-8.exp POPULATION_SIZE=8")), numbers(s.out, QStringLiteral("POPULATION_SIZE=8 GENERATIONS=4")));

        // A run of the same setting with another length does not mix in.
        const Result shorter = bebal({QStringLiteral("evolve"), QStringLiteral("-e"), aloneExperiment(m_gripper, 6), QStringLiteral("--seed"),
                                      QStringLiteral("9"), QStringLiteral("--generations"), QStringLiteral("2"), QStringLiteral("--quiet")});
        QVERIFY2(shorter.exitCode == 0, qPrintable(shorter.err));
        const Result mixed = bebal({QStringLiteral("summarize"), m_gripper + QStringLiteral("/log/alone-6/run_0001"),
                                    m_gripper + QStringLiteral("/log/alone-6/run_0004")});
        QCOMPARE(mixed.exitCode, 2);
        QVERIFY2(mixed.err.contains(QStringLiteral("the runs have different numbers of generations")) && mixed.err.contains(QStringLiteral("run_0004 has 2")),
                 qPrintable(mixed.err));

        // The same command again: nothing to do, the runs are kept. Another sweep into the folder is refused.
        const Result again = bebal({QStringLiteral("sweep"), QStringLiteral("-e"), m_gripper + QStringLiteral("/gripper.exp"), QStringLiteral("--seeds"),
                                    QStringLiteral("1-3"), QStringLiteral("--set"), QStringLiteral("POPULATION_SIZE=6,8"), QStringLiteral("--set"),
                                    QStringLiteral("GENERATIONS=4"), QStringLiteral("--out"), out});
        QVERIFY2(again.exitCode == 0 && again.out.contains(QStringLiteral("6 done already")), qPrintable(again.err + again.out));
        const Result other = bebal({QStringLiteral("sweep"), QStringLiteral("-e"), m_gripper + QStringLiteral("/gripper.exp"), QStringLiteral("--seeds"),
                                    QStringLiteral("1-2"), QStringLiteral("--out"), out});
        QCOMPARE(other.exitCode, 2);
        QVERIFY2(other.err.contains(QStringLiteral("this folder holds another sweep")) && other.err.contains(QStringLiteral("--resume")), qPrintable(other.err));
    }

    void killedSweepContinues()
    {
        const QString killed = m_dir.filePath(QStringLiteral("killed")), whole = m_dir.filePath(QStringLiteral("whole"));
        const QStringList args{QStringLiteral("sweep"), QStringLiteral("-e"), m_gripper + QStringLiteral("/gripper.exp"), QStringLiteral("--seeds"),
                               QStringLiteral("1-4"), QStringLiteral("--set"), QStringLiteral("GENERATIONS=60"), QStringLiteral("--jobs"), QStringLiteral("2")};
        QProcess p;
        p.start(QStringLiteral(BEBAL_CLI), args + QStringList{QStringLiteral("--out"), killed});
        QVERIFY(p.waitForStarted());
        // Kill it once run 3 has a checkpoint: run 1 or 2 is done, run 3 (and maybe 2) in flight.
        const QString third = killed + QStringLiteral("/0003/run_0001/checkpoint.json");
        for (int i = 0; i < 60000 && !QFile::exists(third) && p.state() == QProcess::Running; ++i)
            QThread::msleep(1);
        p.kill();
        p.waitForFinished();
        QVERIFY2(QFile::exists(third), qPrintable(QString::fromUtf8(p.readAllStandardError())));
        const int at = QString::fromUtf8(readFile(third)).section(QStringLiteral("\"generation\":"), 1).section(u',', 0, 0).trimmed().toInt();
        QVERIFY2(at >= 1 && at < 60, qPrintable(QString::number(at)));
        // Run 4 may have started too (runs 1 and 2 end close together): the resume below handles
        // whatever state it was killed in.

        const Result resumed = bebal({QStringLiteral("sweep"), QStringLiteral("--resume"), killed, QStringLiteral("--jobs"), QStringLiteral("2")});
        QVERIFY2(resumed.exitCode == 0, qPrintable(resumed.err + resumed.out));
        QVERIFY2(resumed.out.contains(QStringLiteral("done already")), qPrintable(resumed.out));
        QVERIFY2(readFile(killed + QStringLiteral("/0003/run_0001/run.log")).contains("resumed from the checkpoint of generation"), "run 3 was not resumed");
        // An uninterrupted sweep, one run at a time with 2 threads each: the same results.
        const Result uninterrupted = bebal(args.mid(0, 7) + QStringList{QStringLiteral("--jobs"), QStringLiteral("1"), QStringLiteral("--threads"),
                                                                       QStringLiteral("2"), QStringLiteral("--out"), whole});
        QVERIFY2(uninterrupted.exitCode == 0, qPrintable(uninterrupted.err + uninterrupted.out));
        for (int run = 1; run <= 4; ++run) {
            const QString folder = QStringLiteral("/%1/run_0001").arg(run, 4, 10, QLatin1Char('0'));
            QCOMPARE(fitnessColumns(killed + folder).size(), 61);
            QCOMPARE(runResults(killed + folder), runResults(whole + folder));
        }
        auto rows = [](const QString& dir) {
            QStringList r;
            for (const QString& line : QString::fromUtf8(readFile(dir + QStringLiteral("/sweep.csv"))).split(u'\n', Qt::SkipEmptyParts))
                r << line;
            return r;
        };
        QCOMPARE(rows(killed), rows(whole));
    }

    void specFile()
    {
        const QString spec = m_dir.filePath(QStringLiteral("two.sweep"));
        write(spec, "# two seeds of the gripper, 2 generations\nEXPERIMENT examples/gripper/gripper.exp\nSEEDS 5,7\nSET GENERATIONS=2\n");
        const Result r = bebal({QStringLiteral("sweep"), spec, QStringLiteral("--quiet")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.out));
        QVERIFY(QFile::exists(m_dir.filePath(QStringLiteral("two/0002/run_0001/0002.gen"))));
        QVERIFY(readFile(m_dir.filePath(QStringLiteral("two/sweep.csv"))).contains("\n2,0002/run_0001,../examples/gripper/gripper.exp,2,7,done,2,"));
        write(spec, "EXPERIMENT examples/gripper/gripper.exp\nSEEDS 1-2\nSET POPULATION_SIZE=0\nSET GENERATONS=2\n");
        const Result bad = bebal({QStringLiteral("sweep"), spec});
        QCOMPARE(bad.exitCode, 2);
        QVERIFY2(bad.err.contains(spec + QStringLiteral(":4:5: 'GENERATONS' is not an .exp key (did you mean 'GENERATIONS'?)")), qPrintable(bad.err));
    }

    void badInputs_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        const QString exp = QStringLiteral(BEBAL_SOURCE_DIR "/examples/gripper/gripper.exp");
        auto sweep = [&](QStringList more) { return QStringList{QStringLiteral("sweep"), QStringLiteral("-e"), exp} + more; };
        QTest::newRow("unknown key") << sweep({QStringLiteral("--seeds"), QStringLiteral("1"), QStringLiteral("--set"), QStringLiteral("POPULATON_SIZE=6")})
                                     << QStringLiteral("--set POPULATON_SIZE=6: 'POPULATON_SIZE' is not an .exp key (did you mean 'POPULATION_SIZE'?)");
        QTest::newRow("bad value") << sweep({QStringLiteral("--seeds"), QStringLiteral("1"), QStringLiteral("--set"), QStringLiteral("POPULATION_SIZE=6,many"),
                                            QStringLiteral("--out"), QStringLiteral("/nonexistent/x")})
                                   << QStringLiteral("gripper.exp: --set POPULATION_SIZE=many: POPULATION_SIZE must be");
        QTest::newRow("backwards seeds") << sweep({QStringLiteral("--seeds"), QStringLiteral("30-1")})
                                         << QStringLiteral("--seeds 30-1: the seed range '30-1' runs backwards (write '1-30')");
        QTest::newRow("no seeds") << sweep({}) << QStringLiteral("need --seeds, e.g. --seeds 1-30");
        QTest::newRow("seed text") << sweep({QStringLiteral("--seeds"), QStringLiteral("one")}) << QStringLiteral("'one' is not a seed or a seed range");
        QTest::newRow("seed via set") << sweep({QStringLiteral("--seeds"), QStringLiteral("1"), QStringLiteral("--set"), QStringLiteral("SEED=1,2")})
                                      << QStringLiteral("give the seeds with --seeds");
        QTest::newRow("missing exp") << QStringList{QStringLiteral("sweep"), QStringLiteral("-e"), QStringLiteral("/nonexistent.exp"), QStringLiteral("--seeds"), QStringLiteral("1")}
                                     << QStringLiteral("/nonexistent.exp: cannot read file");
        QTest::newRow("unknown option") << sweep({QStringLiteral("--seed"), QStringLiteral("1")}) << QStringLiteral("unknown option '--seed'");
        QTest::newRow("no sweep") << QStringList{QStringLiteral("sweep")} << QStringLiteral("need a spec file, or -e experiment.exp and --seeds");
        QTest::newRow("resume non-sweep") << QStringList{QStringLiteral("sweep"), QStringLiteral("--resume"), QStringLiteral(BEBAL_SOURCE_DIR)}
                                          << QStringLiteral("not a sweep folder: it has no sweep.json");
        QTest::newRow("summarize not a run") << QStringList{QStringLiteral("summarize"), QStringLiteral(BEBAL_SOURCE_DIR "/docs")}
                                             << QStringLiteral("docs: not a run folder: it has no results.csv");
        QTest::newRow("summarize nothing") << QStringList{QStringLiteral("summarize")} << QStringLiteral("need run folders or a sweep folder");
        QTest::newRow("summarize missing") << QStringList{QStringLiteral("summarize"), QStringLiteral("/nonexistent/run_0001")} << QStringLiteral("no such folder");
    }
    void badInputs()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const Result r = bebal(args, m_dir.path());
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        QVERIFY(!QFile::exists(m_dir.filePath(QStringLiteral("sweep"))));
    }
    void nonEmptyFolderIsNotTaken()
    {
        const Result r = bebal({QStringLiteral("sweep"), QStringLiteral("-e"), m_gripper + QStringLiteral("/gripper.exp"), QStringLiteral("--seeds"),
                                QStringLiteral("1"), QStringLiteral("--out"), m_gripper});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(QStringLiteral("the folder is not empty and is not a sweep folder")), qPrintable(r.err));
    }
    void help()
    {
        for (const char* command : {"sweep", "summarize"}) {
            const Result r = bebal({QLatin1String(command), QStringLiteral("--help")});
            QCOMPARE(r.exitCode, 0);
            QVERIFY(r.out.startsWith(QStringLiteral("usage: bebal ") + QLatin1String(command)));
        }
        QVERIFY(bebal({QStringLiteral("--help")}).out.contains(QStringLiteral("  sweep ")));
    }
};

QTEST_GUILESS_MAIN(TestSweep)
#include "tst_sweep.moc"
