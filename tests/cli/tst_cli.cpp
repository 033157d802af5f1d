#include "clitestsupport.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

using namespace clitest;

namespace {

/// Replaces `from` by `to` in the file at `path` (which must contain it).
void replaceIn(const QString& path, const QByteArray& from, const QByteArray& to)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QByteArray text = f.readAll();
    f.close();
    QVERIFY2(text.contains(from), from.constData());
    write(path, text.replace(from, to));
}

QByteArray readFile(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray("<cannot read ") + path.toUtf8() + '>';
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
    void anExampleFolderCopiedAnywhereRuns()
    {
        // Only the example's own files: Bebal's includes ("bebal/pioneer.inc" …) are found by
        // name through the search path, wherever the folder is.
        QTemporaryDir tmp;
        const QString dir = tmp.path() + QStringLiteral("/somewhere/else");
        QDir().mkpath(dir);
        for (const QString& f : QDir(source("examples/construction")).entryList(QDir::Files))
            QVERIFY(QFile::copy(source("examples/construction/") + f, dir + u'/' + f));
        for (const char* exp : {"construction-1.exp", "construction-stage-4.exp"}) {
            const Result v = bebal({QStringLiteral("validate"), QLatin1String(exp)}, dir);
            QVERIFY2(v.exitCode == 0, qPrintable(v.err));
        }
        const Result r = bebal({QStringLiteral("run"), QStringLiteral("-w"), QStringLiteral("construction-4.world"), QStringLiteral("-b"),
                                QStringLiteral("construction-4.xml"), QStringLiteral("-v"), QStringLiteral("construction.var"),
                                QStringLiteral("--time"), QStringLiteral("20")},
                               dir);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        // An include found nowhere names where it was looked for.
        write(dir + QStringLiteral("/lost.world"), "include \"bebal/pioneer.inc\"\ninclude \"mine/robots.inc\"\n");
        const Result lost = bebal({QStringLiteral("validate"), QStringLiteral("lost.world")}, dir);
        QCOMPARE(lost.exitCode, 2);
        QVERIFY2(lost.err.contains(QStringLiteral("lost.world:2:1: cannot include 'mine/robots.inc': no such file beside lost.world, "
                                                  "nor in BEBAL_WORLD_PATH (not set), nor in Bebal's shipped worlds (")),
                 qPrintable(lost.err));
        // BEBAL_WORLD_PATH: a folder of the user's own includes, found after the world's folder.
        QDir().mkpath(tmp.path() + QStringLiteral("/lib/mine"));
        write(tmp.path() + QStringLiteral("/lib/mine/robots.inc"), "# my robots\n");
        QProcess p;
        p.setWorkingDirectory(dir);
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("BEBAL_WORLD_PATH"), tmp.path() + QStringLiteral("/nothing:") + tmp.path() + QStringLiteral("/lib"));
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(BEBAL_CLI), {QStringLiteral("validate"), QStringLiteral("lost.world")});
        QVERIFY(p.waitForFinished(60000));
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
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
        // Generations are numbered from 1, as in the thesis: results.csv's first row, 0001.gen.
        QCOMPARE(a[1].section(u',', 0, 0), QStringLiteral("1"));
        QCOMPARE(a[6].section(u',', 0, 0), QStringLiteral("6"));
        QCOMPARE(a, b);
        // The best fitness rises over the generations.
        QVERIFY2(a.back().section(u',', 3, 3).toDouble() > a[1].section(u',', 3, 3).toDouble(), qPrintable(a.join(u'\n')));
        for (const char* f : {"run_0001/0001.gen", "run_0001/0006.gen", "run_0001/run.log", "run_0001/best.var", "run_0001/checkpoint.json"})
            QVERIFY2(QFile::exists(log + QLatin1String(f)), f);
        for (const char* f : {"run_0001/0000.gen", "run_0001/0007.gen"})
            QVERIFY2(!QFile::exists(log + QLatin1String(f)), f);

        // What the console prints pastes into replay: the same generation and individual.
        const QRegularExpressionMatch best =
            QRegularExpression(QStringLiteral("best fitness ([0-9.]+) \\(generation (\\d+), individual (\\d+)\\)\n")).match(one.out);
        QVERIFY2(best.hasMatch(), qPrintable(one.out));
        const QString g = best.captured(2), ind = best.captured(3);
        QVERIFY(g.toInt() >= 1 && g.toInt() <= 6);
        const Result pasted = bebal({QStringLiteral("replay"), log + QStringLiteral("run_0001"), QStringLiteral("--generation"), g,
                                     QStringLiteral("--individual"), ind});
        QVERIFY2(pasted.exitCode == 0, qPrintable(pasted.out + pasted.err));
        QVERIFY2(pasted.out.contains(QStringLiteral(": identical\n")), qPrintable(pasted.out));
        QCOMPARE(QString::number(pasted.out.section(QStringLiteral("replayed fitness "), 1).section(u',', 0, 0).toDouble(), 'f', 2),
                 best.captured(1));
        // run.log and best.var name the same individual.
        QFile runLog(log + QStringLiteral("run_0001/run.log"));
        QVERIFY(runLog.open(QIODevice::ReadOnly));
        const QStringList logLines = QString::fromUtf8(runLog.readAll()).split(u'\n', Qt::SkipEmptyParts);
        QVERIFY2(logLines.back().endsWith(QStringLiteral("finished after 6 generations; best fitness %1 (generation %2, individual %3)")
                                              .arg(logLines.back().section(QStringLiteral("best fitness "), 1).section(u' ', 0, 0), g, ind)),
                 qPrintable(logLines.back()));
        QVERIFY2(logLines[1].endsWith(QStringLiteral(" evaluating generation 1 on 1 thread")), qPrintable(logLines[1]));
        QFile bestVar(log + QStringLiteral("run_0001/best.var"));
        QVERIFY(bestVar.open(QIODevice::ReadOnly));
        QVERIFY(bestVar.readLine().startsWith(QStringLiteral("# best individual of the run: generation %1, individual %2, fitness ").arg(g, ind).toUtf8()));
        // Generation 0 does not exist, nor does one after the last.
        const Result zero = bebal({QStringLiteral("replay"), log + QStringLiteral("run_0001"), QStringLiteral("--generation"), QStringLiteral("0"),
                                   QStringLiteral("--individual"), QStringLiteral("0")});
        QCOMPARE(zero.exitCode, 2);
        QCOMPARE(zero.err, QStringLiteral("bebal replay: --generation needs a whole number ≥ 1 (generations are numbered from 1: 0001.gen is the first)\n"));
        const Result seventh = bebal({QStringLiteral("replay"), log + QStringLiteral("run_0001"), QStringLiteral("--generation"), QStringLiteral("7"),
                                      QStringLiteral("--individual"), QStringLiteral("0")});
        QCOMPARE(seventh.exitCode, 2);
        QCOMPARE(seventh.err, QStringLiteral("bebal replay: %1run_0001/0007.gen: no such generation log (the run has generations 1 to 6)\n").arg(log));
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
    void runLastsTheRobotsTimeout()
    {
        QTemporaryDir dir;
        copyExample(dir.path(), "avoid");
        const QString folder = dir.filePath(QStringLiteral("examples/avoid/"));
        const QString xml = folder + QStringLiteral("avoid.xml");
        replaceIn(xml, R"(<Robot name="robot1" host="localhost" port="6665"/>)",
                  R"(<Robot name="robot1" host="localhost" port="6665" timeout="30"/>)");
        const QStringList run{QStringLiteral("run"), QStringLiteral("-c"), folder + QStringLiteral("avoid.cfg"), QStringLiteral("-b"), xml,
                              QStringLiteral("-v"), folder + QStringLiteral("avoid.var")};
        // No --time: the robot's timeout (shorter than the world's quit_time 900) is the run.
        const Result thirty = bebal(run);
        QCOMPARE(thirty.exitCode, 0);
        QVERIFY2(thirty.out.startsWith(QStringLiteral("simulated 30.0 s in ")), qPrintable(thirty.out));
        QVERIFY2(thirty.out.contains(QStringLiteral(" wall (")) && thirty.out.contains(QStringLiteral("), 300 step(s)\n")), qPrintable(thirty.out));
        QVERIFY2(!thirty.err.contains(QStringLiteral("note:")), qPrintable(thirty.err));
        // --time cuts it short, and says so in one line.
        const Result ten = bebal(run + QStringList{QStringLiteral("--time"), QStringLiteral("10")});
        QCOMPARE(ten.exitCode, 0);
        QVERIFY2(ten.out.startsWith(QStringLiteral("simulated 10.0 s in ")), qPrintable(ten.out));
        QCOMPARE(ten.err, QStringLiteral("note: robot1's timeout is 30 s but the run stops at 10 s (--time)\n"));
        // So does the world's quit_time, when it comes before the timeout.
        replaceIn(xml, R"(timeout="30")", R"(timeout="300")");
        replaceIn(folder + QStringLiteral("avoid.world"), "quit_time 900", "quit_time 20");
        const Result quit = bebal(run);
        QCOMPARE(quit.exitCode, 0);
        QVERIFY2(quit.out.startsWith(QStringLiteral("simulated 20.0 s in ")), qPrintable(quit.out));
        QCOMPARE(quit.err, QStringLiteral("note: robot1's timeout is 300 s but the run stops at 20 s (quit_time)\n"));
        // Neither a timeout nor quit_time: 60 s.
        replaceIn(xml, R"( timeout="300")", "");
        replaceIn(folder + QStringLiteral("avoid.world"), "quit_time 20", "");
        const Result plain = bebal(run);
        QCOMPARE(plain.exitCode, 0);
        QVERIFY2(plain.out.startsWith(QStringLiteral("simulated 60.0 s in ")), qPrintable(plain.out));
        QCOMPARE(plain.err, QString());
    }
    void runWritesTheMovementLog()
    {
        QTemporaryDir dir;
        copyExample(dir.path(), "avoid");
        const QString folder = dir.filePath(QStringLiteral("examples/avoid/"));
        const QString xml = folder + QStringLiteral("avoid.xml");
        replaceIn(xml, R"(<Robot name="robot1" host="localhost" port="6665"/>)",
                  R"(<Robot name="robot1" host="localhost" port="6665" log_movement="true" timeout="12.5"/>)");
        const QString logs = dir.filePath(QStringLiteral("logs/avoid")); // made as needed
        const QString trail = dir.filePath(QStringLiteral("trail.csv"));
        const Result r = bebal({QStringLiteral("run"), QStringLiteral("-c"), folder + QStringLiteral("avoid.cfg"), QStringLiteral("-b"), xml,
                                QStringLiteral("-v"), folder + QStringLiteral("avoid.var"), QStringLiteral("--log-dir"), logs,
                                QStringLiteral("--trail"), trail});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.out.startsWith(QStringLiteral("simulated 12.5 s in ")), qPrintable(r.out));
        const QList<QByteArray> rows = readFile(logs + QStringLiteral("/robot1_movement.csv")).split('\n');
        QCOMPARE(rows.size(), 1 + 125 + 1); // header, one row per step, the last newline
        QCOMPARE(rows[0], QByteArray("time,robot,x,y,heading,behaviour"));
        QVERIFY2(rows[1].startsWith("0.100,robot1,"), rows[1].constData());
        QVERIFY2(rows[125].startsWith("12.500,robot1,"), rows[125].constData());
        QCOMPARE(rows[126], QByteArray());
        QVERIFY(QRegularExpression(QStringLiteral("^\\d+\\.\\d{3},robot1,-?\\d+\\.\\d{4},-?\\d+\\.\\d{4},-?\\d+\\.\\d{2},[a-z_]+$"))
                    .match(QString::fromUtf8(rows[60])).hasMatch());
        // The same rows as --trail, which logs every robot.
        QCOMPARE(readFile(trail), readFile(logs + QStringLiteral("/robot1_movement.csv")));
    }
    void evolveAndReplayWriteMovementLogs()
    {
        QTemporaryDir dir;
        copyExample(dir.path(), "gripper");
        const QString folder = dir.filePath(QStringLiteral("examples/gripper/"));
        replaceIn(folder + QStringLiteral("gripper.xml"), R"(<Robot name="robot1" host="localhost" port="6665"/>)",
                  R"(<Robot name="robot1" host="localhost" port="6665" log_movement="true"/>)");
        const QString exp = folder + QStringLiteral("gripper.exp");
        // LOG_MOVEMENT unset = best: the best individual of every generation.
        const Result best = bebal({QStringLiteral("evolve"), QStringLiteral("-e"), exp, QStringLiteral("--generations"), QStringLiteral("2")}, folder);
        QVERIFY2(best.exitCode == 0, qPrintable(best.err + best.out));
        QVERIFY2(best.out.contains(QStringLiteral("\nmovement logs (LOG_MOVEMENT best) in log/gripper/run_0001/movement\n")), qPrintable(best.out));
        const QString run = folder + QStringLiteral("log/gripper/run_0001");
        QCOMPARE(QDir(run + QStringLiteral("/movement")).entryList(QDir::Files, QDir::Name),
                 (QStringList{QStringLiteral("0001_robot1.csv"), QStringLiteral("0002_robot1.csv")}));
        // The best of generation 2 (the highest fitness, the lowest individual on a tie), replayed:
        // its movement log is the one evolve wrote, row for row.
        const QList<QByteArray> gen = readFile(run + QStringLiteral("/0002.gen")).split('\n');
        int bestIndividual = -1;
        double bestFitness = -1;
        for (qsizetype i = 1; i < gen.size(); ++i) {
            const QList<QByteArray> cells = gen[i].split(',');
            if (cells.size() > 2 && cells[2].toDouble() > bestFitness) {
                bestFitness = cells[2].toDouble();
                bestIndividual = cells[0].toInt();
            }
        }
        QVERIFY(bestIndividual >= 0);
        const Result replay = bebal({QStringLiteral("replay"), run, QStringLiteral("--generation"), QStringLiteral("2"), QStringLiteral("--individual"),
                                     QString::number(bestIndividual)});
        QVERIFY2(replay.exitCode == 0, qPrintable(replay.err + replay.out));
        const QString replayed = QStringLiteral("%1/movement/0002_%2_robot1.csv").arg(run).arg(bestIndividual, 3, 10, QLatin1Char('0'));
        QVERIFY2(replay.out.contains(QStringLiteral("movement log: %1\n").arg(QDir::current().relativeFilePath(replayed))), qPrintable(replay.out));
        const QByteArray logged = readFile(run + QStringLiteral("/movement/0002_robot1.csv"));
        QVERIFY(logged.startsWith("time,robot,x,y,heading,behaviour\n0.100,robot1,"));
        QVERIFY(logged.count('\n') > 10);
        QCOMPARE(readFile(replayed), logged);
        // --log-dir puts a replay's logs elsewhere.
        const QString elsewhere = dir.filePath(QStringLiteral("elsewhere"));
        const Result moved = bebal({QStringLiteral("replay"), run, QStringLiteral("--generation"), QStringLiteral("1"), QStringLiteral("--individual"),
                                    QStringLiteral("0"), QStringLiteral("--log-dir"), elsewhere});
        QVERIFY2(moved.exitCode == 0, qPrintable(moved.err + moved.out));
        QCOMPARE(QDir(elsewhere).entryList(QDir::Files), QStringList{QStringLiteral("0001_000_robot1.csv")});

        // LOG_MOVEMENT all: every individual of every generation.
        QFile e(exp);
        QVERIFY(e.open(QIODevice::Append));
        e.write("LOG_MOVEMENT        all\n");
        e.close();
        const Result all = bebal({QStringLiteral("evolve"), QStringLiteral("-e"), exp, QStringLiteral("--generations"), QStringLiteral("1")}, folder);
        QVERIFY2(all.exitCode == 0, qPrintable(all.err + all.out));
        QStringList twelve;
        for (int i = 0; i < 12; ++i)
            twelve << QStringLiteral("0001_%1_robot1.csv").arg(i, 3, 10, QLatin1Char('0'));
        QCOMPARE(QDir(folder + QStringLiteral("log/gripper/run_0002/movement")).entryList(QDir::Files, QDir::Name), twelve);
        // The replay of individual 0 of generation 1 wrote what LOG_MOVEMENT all wrote for it.
        QCOMPARE(readFile(elsewhere + QStringLiteral("/0001_000_robot1.csv")),
                 readFile(folder + QStringLiteral("log/gripper/run_0002/movement/0001_000_robot1.csv")));

        // LOG_MOVEMENT none: nothing; a value it does not know is an error at its position.
        replaceIn(exp, "LOG_MOVEMENT        all", "LOG_MOVEMENT        none");
        const Result none = bebal({QStringLiteral("evolve"), QStringLiteral("-e"), exp, QStringLiteral("--generations"), QStringLiteral("1")}, folder);
        QVERIFY2(none.exitCode == 0, qPrintable(none.err + none.out));
        QVERIFY(!none.out.contains(QStringLiteral("movement")));
        QVERIFY(!QFile::exists(folder + QStringLiteral("log/gripper/run_0003/movement")));
        replaceIn(exp, "LOG_MOVEMENT        none", "LOG_MOVEMENT        every");
        const Result bad = bebal({QStringLiteral("evolve"), QStringLiteral("-e"), exp}, folder);
        QCOMPARE(bad.exitCode, 2);
        QVERIFY2(bad.err.contains(QStringLiteral("gripper.exp:24:21: LOG_MOVEMENT must be best, all or none, not 'every'")), qPrintable(bad.err));
    }
    void replayAndResumeRefuseARunNumberedFromZero()
    {
        QTemporaryDir dir;
        copyExample(dir.path(), "gripper");
        const QString exp = dir.filePath(QStringLiteral("examples/gripper/gripper.exp"));
        const Result first = bebal({QStringLiteral("evolve"), QStringLiteral("-e"), exp, QStringLiteral("--generations"), QStringLiteral("2")});
        QVERIFY2(first.exitCode == 0, qPrintable(first.err + first.out));
        // What the 0-based versions wrote: 0000.gen is the first generation.
        const QString run = dir.filePath(QStringLiteral("examples/gripper/log/gripper/run_0001"));
        QVERIFY(QFile::copy(run + QStringLiteral("/0001.gen"), run + QStringLiteral("/0000.gen")));
        const QString refusal = run + QStringLiteral(": this run numbers its generations from 0 (its first is 0000.gen); this bebal numbers "
                                                     "them from 1, as the thesis does (0001.gen), and cannot resume or replay it: start a new run\n");
        const Result replay = bebal({QStringLiteral("replay"), run, QStringLiteral("--generation"), QStringLiteral("1"), QStringLiteral("--individual"),
                                     QStringLiteral("0")});
        QCOMPARE(replay.exitCode, 2);
        QCOMPARE(replay.err, QStringLiteral("bebal replay: ") + refusal);
        QCOMPARE(replay.out, QString());
        const Result resume = bebal({QStringLiteral("evolve"), QStringLiteral("--resume"), run, QStringLiteral("--generations"), QStringLiteral("3")});
        QCOMPARE(resume.exitCode, 2);
        QCOMPARE(resume.err, QStringLiteral("bebal evolve: cannot resume: ") + refusal);
        QVERIFY(!QFile::exists(run + QStringLiteral("/0003.gen")));
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
