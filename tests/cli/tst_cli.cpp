#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

namespace {

struct Result {
    int exitCode = -1;
    QString out;
    QString err;
};

Result bebal(const QStringList& args, const QString& workDir = {})
{
    QProcess p;
    if (!workDir.isEmpty())
        p.setWorkingDirectory(workDir);
    p.start(QStringLiteral(BEBAL_CLI), args);
    if (!p.waitForFinished(300000))
        return {};
    return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
}

QString source(const char* relative)
{
    return QStringLiteral(BEBAL_SOURCE_DIR "/") + QLatin1String(relative);
}

void write(const QString& path, const QByteArray& text)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
}

/// Copies an example folder and the resources its worlds include into `dir`.
void copyExample(const QString& dir, const char* example)
{
    const QString from = source("examples/") + QLatin1String(example);
    QDir().mkpath(dir + QStringLiteral("/examples/") + QLatin1String(example));
    for (const QString& f : QDir(from).entryList(QDir::Files))
        QVERIFY(QFile::copy(from + u'/' + f, dir + QStringLiteral("/examples/") + QLatin1String(example) + u'/' + f));
    QDir().mkpath(dir + QStringLiteral("/resources/worlds"));
    for (const QString& f : QDir(source("resources/worlds")).entryList(QDir::Files))
        QFile::copy(source("resources/worlds/") + f, dir + QStringLiteral("/resources/worlds/") + f);
}

/// The fitness columns (generation, min, avg, max) of results.csv, without the time column.
QStringList fitnessColumns(const QString& resultsCsv)
{
    QFile f(resultsCsv);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    QStringList rows;
    for (const QString& line : QString::fromUtf8(f.readAll()).split(u'\n', Qt::SkipEmptyParts))
        rows << line.section(u',', 0, 3);
    return rows;
}

} // namespace

class TestCli : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void validateAcceptsTheThesisExamples()
    {
        const Result r = bebal({QStringLiteral("validate"), source("tests/data/xml/avoid_example.xml"), source("tests/data/var/avoid_example.var")});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.err.isEmpty(), qPrintable(r.err));
        QVERIFY(r.out.contains(QStringLiteral("avoid_example.xml: 1 robot(s), 3 behaviour(s)")));
        for (const char* exp : {"examples/gripper/gripper.exp", "examples/construction/construction-1.exp",
                                "examples/construction/construction-2.exp", "examples/construction/construction-4.exp"}) {
            const Result e = bebal({QStringLiteral("validate"), source(exp)});
            QVERIFY2(e.exitCode == 0, qPrintable(e.err));
        }
    }
    void validateRejectsEveryBrokenFileWithPositions()
    {
        QTemporaryDir dir;
        const QString xml = dir.filePath(QStringLiteral("a.xml"));
        const QString var = dir.filePath(QStringLiteral("a.var"));
        const QString exp = dir.filePath(QStringLiteral("a.exp"));
        QFile::copy(source("tests/data/xml/avoid_example.xml"), xml);
        write(var, "VAR_AVOID_SONAR_MIN 1.0\nVAR_AVOID_LEFT_MOVE_SPEED 0.2\nVAR_AVOID_LEFT_MOVE_ANGLE nan\n");
        write(exp, "POPULATON_SIZE 12\nCROSSOVER_RATE 1.5\n");
        const Result r = bebal({QStringLiteral("validate"), xml, var, exp});
        QCOMPARE(r.exitCode, 2);
        const QStringList lines = r.err.split(u'\n', Qt::SkipEmptyParts);
        QVERIFY2(lines.contains(var + QStringLiteral(":3:27: value of 'VAR_AVOID_LEFT_MOVE_ANGLE' must be a finite number, not 'nan'")), qPrintable(r.err));
        QVERIFY2(lines.contains(exp + QStringLiteral(":1:1: unknown key 'POPULATON_SIZE' (did you mean 'POPULATION_SIZE'?)")), qPrintable(r.err));
        QVERIFY2(lines.contains(exp + QStringLiteral(":2:16: CROSSOVER_RATE must be between 0 and 1, not '1.5'")), qPrintable(r.err));
        // Every line has the file:line:column shape.
        for (const QString& l : lines)
            QVERIFY2(QRegularExpression(QStringLiteral("^[^:]+:\\d+(:\\d+)?: ")).match(l).hasMatch(), qPrintable(l));
        // An unknown symbol in the XML, resolved against the .var beside it.
        const QString xml2 = dir.filePath(QStringLiteral("b.xml"));
        QFile in(source("tests/data/xml/avoid_example.xml"));
        QVERIFY(in.open(QIODevice::ReadOnly));
        write(xml2, in.readAll().replace("VAR_AVOID_RIGHT_MOVE_SPEED", "VAR_AVOID_RIGHT_MOVE_SPED"));
        QFile::copy(source("tests/data/var/avoid_example.var"), dir.filePath(QStringLiteral("b.var")));
        const Result u = bebal({QStringLiteral("validate"), xml2});
        QCOMPARE(u.exitCode, 2);
        QVERIFY2(u.err.contains(QStringLiteral("unknown symbol 'VAR_AVOID_RIGHT_MOVE_SPED' (did you mean 'VAR_AVOID_RIGHT_MOVE_SPEED'?)")), qPrintable(u.err));
    }
    void validateChecksAnExperimentLikeEvolve()
    {
        QTemporaryDir dir;
        copyExample(dir.path(), "gripper");
        const QString exp = dir.filePath(QStringLiteral("examples/gripper/gripper.exp"));
        QFile f(exp);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QByteArray text = f.readAll();
        f.close();
        write(exp, text.replace("FITNESS             1000000 / (ACTUAL_RUNTIME * 1000)", "FITNESS             1000000 / (ACTUAL_RUNTME * 1000)"));
        const Result r = bebal({QStringLiteral("validate"), exp});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(QStringLiteral("gripper.exp:21:32: unknown variable 'ACTUAL_RUNTME' (did you mean 'ACTUAL_RUNTIME'?)")), qPrintable(r.err));
    }
    void usageErrorsExitWithTwo()
    {
        QCOMPARE(bebal({}).exitCode, 2);
        QCOMPARE(bebal({QStringLiteral("frobnicate")}).exitCode, 2);
        QCOMPARE(bebal({QStringLiteral("run"), QStringLiteral("--time"), QStringLiteral("-5")}).exitCode, 2);
        QCOMPARE(bebal({QStringLiteral("evolve")}).exitCode, 2);
        QCOMPARE(bebal({QStringLiteral("run"), QStringLiteral("--help")}).exitCode, 0);
        const Result missing = bebal({QStringLiteral("run"), QStringLiteral("-w"), QStringLiteral("/nonexistent.world"), QStringLiteral("-b"), source("examples/avoid/avoid.xml")});
        QCOMPARE(missing.exitCode, 2);
        QVERIFY(missing.err.startsWith(QStringLiteral("/nonexistent.world")));
    }
    void avoidRunsFifteenMinutesAndExplores()
    {
        QTemporaryDir dir;
        const QString trail = dir.filePath(QStringLiteral("trail.csv"));
        const Result r = bebal({QStringLiteral("run"), QStringLiteral("-c"), source("examples/avoid/avoid.cfg"), QStringLiteral("-b"), source("examples/avoid/avoid.xml"),
                                QStringLiteral("-v"), source("examples/avoid/avoid.var"), QStringLiteral("--time"), QStringLiteral("900"), QStringLiteral("--trail"), trail});
        QCOMPARE(r.exitCode, 0);
        const QRegularExpressionMatch m = QRegularExpression(QStringLiteral("robot robot1: distance ([0-9.]+) m, collisions (\\d+)")).match(r.out);
        QVERIFY2(m.hasMatch(), qPrintable(r.out));
        QVERIFY2(m.captured(1).toDouble() > 50, qPrintable(r.out));
        QVERIFY2(m.captured(2).toInt() <= 2, qPrintable(r.out));
        QVERIFY(r.out.contains(QStringLiteral("simulated 900.0 s")));
        QFile t(trail);
        QVERIFY(t.open(QIODevice::ReadOnly));
        QCOMPARE(t.readLine().trimmed(), QByteArray("time,robot,x,y,heading,behaviour"));
        int rows = 0;
        while (!t.readLine().isEmpty())
            ++rows;
        QCOMPARE(rows, 9000);
    }
    void evolveIsIdenticalOnOneAndTwoThreadsAndReplays()
    {
        QTemporaryDir dir;
        copyExample(dir.path(), "gripper");
        const QString exp = dir.filePath(QStringLiteral("examples/gripper/gripper.exp"));
        const Result one = bebal({QStringLiteral("evolve"), QStringLiteral("-e"), exp, QStringLiteral("--threads"), QStringLiteral("1"), QStringLiteral("--generations"), QStringLiteral("6")});
        QVERIFY2(one.exitCode == 0, qPrintable(one.err + one.out));
        const Result two = bebal({QStringLiteral("evolve"), QStringLiteral("-e"), exp, QStringLiteral("--threads"), QStringLiteral("2"), QStringLiteral("--generations"), QStringLiteral("6")});
        QVERIFY2(two.exitCode == 0, qPrintable(two.err + two.out));
        const QString log = dir.filePath(QStringLiteral("examples/gripper/log/gripper/"));
        const QStringList a = fitnessColumns(log + QStringLiteral("run_0001/results.csv"));
        const QStringList b = fitnessColumns(log + QStringLiteral("run_0002/results.csv"));
        QCOMPARE(a.size(), 7);
        QCOMPARE(a.front(), QStringLiteral("generation,min_fitness,avg_fitness,max_fitness"));
        QCOMPARE(a, b);
        // The best fitness rises over the generations.
        QVERIFY2(a.back().section(u',', 3, 3).toDouble() > a[1].section(u',', 3, 3).toDouble(), qPrintable(a.join(u'\n')));
        for (const char* f : {"run_0001/0005.gen", "run_0001/run.log", "run_0001/best.var", "run_0001/checkpoint.json"})
            QVERIFY2(QFile::exists(log + QLatin1String(f)), f);
        const Result replay = bebal({QStringLiteral("replay"), log + QStringLiteral("run_0001"), QStringLiteral("--generation"), QStringLiteral("3"),
                                     QStringLiteral("--individual"), QStringLiteral("5")});
        QVERIFY2(replay.exitCode == 0, qPrintable(replay.out + replay.err));
        QVERIFY(replay.out.contains(QStringLiteral(": identical")));
        // A changed experiment is refused, naming what changed.
        QFile e(exp);
        QVERIFY(e.open(QIODevice::ReadOnly));
        QByteArray text = e.readAll();
        e.close();
        write(exp, text.replace("CREEP               0.05", "CREEP               0.07"));
        const Result changed = bebal({QStringLiteral("replay"), log + QStringLiteral("run_0001"), QStringLiteral("--generation"), QStringLiteral("3"),
                                      QStringLiteral("--individual"), QStringLiteral("5")});
        QCOMPARE(changed.exitCode, 2);
        QVERIFY2(changed.err.contains(QStringLiteral("differs from the run's experiment in CREEP")), qPrintable(changed.err));
    }
    void resumeRefusesAnEditedController()
    {
        QTemporaryDir dir;
        copyExample(dir.path(), "gripper");
        const QString exp = dir.filePath(QStringLiteral("examples/gripper/gripper.exp"));
        const Result first = bebal({QStringLiteral("evolve"), QStringLiteral("-e"), exp, QStringLiteral("--generations"), QStringLiteral("2")});
        QVERIFY2(first.exitCode == 0, qPrintable(first.err + first.out));
        const QString xml = dir.filePath(QStringLiteral("examples/gripper/gripper.xml"));
        QFile f(xml);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QByteArray text = f.readAll();
        f.close();
        write(xml, text.replace("VAR_WANDER_SPEED", "VAR_AVOID_SPEED"));
        const Result resumed = bebal({QStringLiteral("evolve"), QStringLiteral("--resume"), dir.filePath(QStringLiteral("examples/gripper/log/gripper/run_0001")),
                                      QStringLiteral("--generations"), QStringLiteral("3")});
        QCOMPARE(resumed.exitCode, 2);
        QVERIFY2(resumed.err.contains(QStringLiteral("contents of BEHAVIOURS-FILE")), qPrintable(resumed.err));
    }
    void badExperimentWritesNothing()
    {
        QTemporaryDir dir;
        copyExample(dir.path(), "gripper");
        const QString exp = dir.filePath(QStringLiteral("examples/gripper/gripper.exp"));
        QFile f(exp);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QByteArray text = f.readAll();
        f.close();
        write(exp, text.replace("GENES               VAR_APPROACH_BLOCK_SPEED_COEF", "GENES               VAR_APPROACH_BLOCK_SPEED_COEFF"));
        const Result r = bebal({QStringLiteral("evolve"), QStringLiteral("-e"), exp});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(QStringLiteral("gripper.exp:9:21: gene 'VAR_APPROACH_BLOCK_SPEED_COEFF' is not a variable of")), qPrintable(r.err));
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("examples/gripper/log"))));
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
