// Faults seen through the real `bebal` binary: a disk that fills while logging, robots that
// start inside obstacles, negative counts in worlds, negative fitness and changed files in
// replay (issue 12, items 3 and 6).

#include "core/evolve/checkpoint.h"
#include "clitestsupport.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <csignal>
#include <sys/resource.h>

namespace {

using clitest::Result;
using clitest::source;

/// Runs the CLI; `fileSizeLimit` > 0 runs it under RLIMIT_FSIZE with SIGXFSZ ignored, so that a
/// write past the limit fails with EFBIG as on a full disk.
Result runBebal(const QStringList& args, const QString& workDir = {}, rlim_t fileSizeLimit = 0)
{
    if (fileSizeLimit == 0)
        return clitest::bebal(args, workDir);
    return clitest::bebal(args, workDir, [fileSizeLimit] {
        std::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{fileSizeLimit, fileSizeLimit};
        setrlimit(RLIMIT_FSIZE, &limit);
    });
}

void write(const QString& path, const QByteArray& text)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(text);
}

QByteArray readFile(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray("<cannot read ") + path.toUtf8() + '>';
}

QStringList fitnessColumns(const QString& resultsCsv)
{
    QStringList rows;
    for (const QString& line : QString::fromUtf8(readFile(resultsCsv)).split(u'\n', Qt::SkipEmptyParts))
        rows << line.section(u',', 0, 3);
    return rows;
}

/// The gripper experiment with absolute paths, logging to `dir`/log.
QString gripperExperiment(const QString& dir, const QByteArray& fitness = {})
{
    QByteArray exp = readFile(source("examples/gripper/gripper.exp"));
    const QByteArray folder = source("examples/gripper/").toUtf8();
    for (const char* key : {"PLAYER_CONFIG       ", "BEHAVIOURS-FILE     ", "VAR-FILE            "})
        exp.replace(QByteArray(key) + "gripper", QByteArray(key) + folder + "gripper");
    exp.replace("LOG_FOLDER          log/gripper", "LOG_FOLDER          " + dir.toUtf8() + "/log");
    if (!fitness.isEmpty())
        exp.replace("FITNESS             1000000 / (ACTUAL_RUNTIME * 1000)", "FITNESS             " + fitness);
    const QString path = dir + QStringLiteral("/gripper.exp");
    write(path, exp);
    return path;
}

/// True if every line of a CSV file is complete: `columns` cells, the file ending in a newline.
bool wholeCsv(const QString& path, qsizetype columns, QByteArray* why)
{
    const QByteArray text = readFile(path);
    if (!text.endsWith('\n')) {
        *why = path.toUtf8() + " does not end with a newline";
        return false;
    }
    for (const QByteArray& line : text.split('\n')) {
        if (!line.isEmpty() && line.count(',') + 1 != columns) {
            *why = path.toUtf8() + ": half a row: " + line;
            return false;
        }
    }
    return true;
}

const char* kArena = R"(# start poses
size [8 8]
define box model ( size [1 1 0.5] obstacle_return 1 )
box ( name "pillar" pose [2 2 0 0] )
model ( name "parcel" pose [-2 2 0 0] size [0.3 0.3 0.2] gripper_return 1 )
position ( name "r1" pose [2.1 1.9 0 0] size [0.4 0.4 0.2] )
position ( name "r2" pose [-2.1 2 0 0] size [0.4 0.4 0.2] )
position ( name "r3" pose [-2 -2 0 0] size [0.4 0.4 0.2] )
)";

const char* kDriveAll = R"(<?xml version="1.0"?>
<bbl>
  <Robots><Robot name="r1" host="localhost" port="6665"/><Robot name="r2" host="localhost" port="6666"/><Robot name="r3" host="localhost" port="6667"/></Robots>
  <Behaviours>
    <Behaviour name="drive">
      <Conditions>
        <Condition type="simulation"><Constraint value="SIM_TIME_GREATER_THAN"/><Constraint value="-1"/></Condition>
      </Conditions>
      <Calls><Call behaviour="move"><Argument value="0.5"/><Argument value="20"/></Call></Calls>
    </Behaviour>
  </Behaviours>
</bbl>
)";

} // namespace

class TestCliFaults : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void fullDiskStopsTheRunWithEveryFileWholeAndItResumes()
    {
        QTemporaryDir tmp, reference;
        const QString exp = gripperExperiment(tmp.path());
        // 6 KB per file: run.log and checkpoint.json pass it after a dozen generations.
        const Result full = runBebal({QStringLiteral("evolve"), QStringLiteral("-e"), exp, QStringLiteral("--generations"), QStringLiteral("30"),
                                   QStringLiteral("--quiet")},
                                  tmp.path(), 6000);
        QCOMPARE(full.exitCode, 1);
        QVERIFY2(full.err.contains(u"File too large"_qs), qPrintable(full.err));
        static const QRegularExpression stopped(
            QStringLiteral("bebal evolve: cannot write '([^']+)': File too large; the run is stopped: its checkpoint and logs hold "
                           "generation (\\d+), each file whole \\(free some disk space, then resume the run\\)\n"));
        const auto m = stopped.match(full.err);
        QVERIFY2(m.hasMatch(), qPrintable(full.err));
        QVERIFY2(full.err.contains(u"bebal evolve: once that is dealt with, continue with: bebal evolve --resume log/run_0001"_qs),
                 qPrintable(full.err));
        const QString runDir = tmp.path() + QStringLiteral("/log/run_0001");
        const int held = m.captured(2).toInt();
        QVERIFY(held >= 1 && held < 30);

        // Every file is whole: the checkpoint loads and holds that generation, results.csv and
        // each NNNN.gen have only complete rows, run.log only complete lines.
        auto checkpoint = bebal::Checkpoint::load(runDir);
        QVERIFY2(checkpoint, checkpoint ? "" : qPrintable(checkpoint.error()));
        QCOMPARE(checkpoint->generation, held);
        QByteArray why;
        QVERIFY2(wholeCsv(runDir + QStringLiteral("/results.csv"), 5, &why), why.constData());
        const QStringList rows = fitnessColumns(runDir + QStringLiteral("/results.csv"));
        QVERIFY(rows.size() == held + 1 || rows.size() == held + 2); // the header, then 1 … held (+ the one whose checkpoint failed)
        for (const QString& gen : QDir(runDir).entryList({QStringLiteral("*.gen")}, QDir::Files)) {
            QVERIFY2(wholeCsv(runDir + u'/' + gen, 4, &why), why.constData());
            QCOMPARE(readFile(runDir + u'/' + gen).count('\n'), 13);
        }
        const QByteArray log = readFile(runDir + QStringLiteral("/run.log"));
        QVERIFY(log.endsWith('\n'));
        static const QRegularExpression stamped(QStringLiteral("^\\d{4}-\\d\\d-\\d\\dT\\d\\d:\\d\\d:\\d\\d\\.\\d{3}"));
        for (const QByteArray& line : log.split('\n'))
            QVERIFY2(line.isEmpty() || stamped.match(QString::fromUtf8(line)).hasMatch(), line.constData());
        // No temporary file of an unfinished save is left behind.
        static const QRegularExpression known(QStringLiteral("^(\\d{4}\\.gen|results\\.csv|run\\.log|best\\.var|checkpoint\\.json)$"));
        for (const QString& name : QDir(runDir).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot))
            QVERIFY2(known.match(name).hasMatch(), qPrintable(name));

        // With space again, the run resumes and ends exactly as a run that never stopped.
        const Result resumed = runBebal({QStringLiteral("evolve"), QStringLiteral("--resume"), runDir, QStringLiteral("--generations"),
                                      QStringLiteral("30"), QStringLiteral("--quiet")},
                                     tmp.path());
        QVERIFY2(resumed.exitCode == 0, qPrintable(resumed.err));
        const Result straight = runBebal({QStringLiteral("evolve"), QStringLiteral("-e"), gripperExperiment(reference.path()),
                                       QStringLiteral("--generations"), QStringLiteral("30"), QStringLiteral("--quiet")},
                                      reference.path());
        QVERIFY2(straight.exitCode == 0, qPrintable(straight.err));
        QCOMPARE(fitnessColumns(runDir + QStringLiteral("/results.csv")),
                 fitnessColumns(reference.path() + QStringLiteral("/log/run_0001/results.csv")));
        QCOMPARE(readFile(runDir + QStringLiteral("/best.var")), readFile(reference.path() + QStringLiteral("/log/run_0001/best.var")));
    }

    void robotStartingInsideAnObstacleIsAWarningAndStaysFinite()
    {
        QTemporaryDir tmp;
        const QString world = tmp.path() + QStringLiteral("/start.world");
        write(world, kArena);
        write(tmp.path() + QStringLiteral("/start.xml"), kDriveAll);
        const QString wall = QStringLiteral("%1:6:22: warning: robot 'r1' starts inside the wall 'pillar' (its body at (2.10, 1.90) "
                                            "overlaps it): Stage loads such a world, but the simulation pushes the bodies apart or "
                                            "the robot stays stuck; move the robot's pose to free space")
                                 .arg(world);
        const QString block = QStringLiteral("%1:7:22: warning: robot 'r2' starts inside the block 'parcel' at (-2.00, 2.00) (its body "
                                             "at (-2.10, 2.00) overlaps it): Stage loads such a world, but the simulation pushes the "
                                             "bodies apart or the robot stays stuck; move the robot's pose to free space")
                                  .arg(world);
        const Result validate = runBebal({QStringLiteral("validate"), world});
        QCOMPARE(validate.exitCode, 0);
        QVERIFY2(validate.err.contains(wall) || validate.out.contains(wall), qPrintable(validate.out + validate.err));
        QVERIFY2(validate.err.contains(block) || validate.out.contains(block), qPrintable(validate.out + validate.err));
        QVERIFY(!(validate.out + validate.err).contains(u"robot 'r3' starts"_qs));

        const QString trail = tmp.path() + QStringLiteral("/trail.csv");
        const Result run = runBebal({QStringLiteral("run"), QStringLiteral("-w"), world, QStringLiteral("-b"), tmp.path() + QStringLiteral("/start.xml"),
                                  QStringLiteral("--time"), QStringLiteral("20"), QStringLiteral("--trail"), trail});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        QVERIFY2(run.err.contains(wall), qPrintable(run.err));
        QVERIFY2(run.err.contains(block), qPrintable(run.err));
        // Every pose of every step is a finite number, and near the arena (nothing fenced it in).
        const QList<QByteArray> lines = readFile(trail).split('\n');
        QVERIFY(lines.size() > 100);
        for (qsizetype i = 1; i < lines.size(); ++i) {
            if (lines[i].isEmpty())
                continue;
            const QList<QByteArray> cells = lines[i].split(',');
            for (int c : {0, 2, 3, 4}) {
                bool ok = false;
                const double v = cells.value(c).toDouble(&ok);
                QVERIFY2(ok && std::isfinite(v), lines[i].constData());
                if (c == 2 || c == 3)
                    QVERIFY2(std::abs(v) <= 20, lines[i].constData());
            }
        }
    }

    void negativeCountInAWorldIsAnError()
    {
        QTemporaryDir tmp;
        const QString world = tmp.path() + QStringLiteral("/negative.world");
        write(world, "size [8 8]\nmodel ( name \"wall\" polygons 1 polygon[0].points -5 )\nmodel ( name \"w2\" polygons -1 )\n");
        const Result r = runBebal({QStringLiteral("validate"), world});
        QCOMPARE(r.exitCode, 2);
        const QString all = r.out + r.err;
        QVERIFY2(all.contains(QStringLiteral("%1:2:50: 'polygon[0].points' is -5: a count cannot be negative (write the number of "
                                             "point[i] entries that follow, e.g. 4)")
                                  .arg(world)),
                 qPrintable(all));
        QVERIFY2(all.contains(QStringLiteral("%1:3:28: 'polygons' is -1: a count cannot be negative (write the number of "
                                             "polygon[i] groups that follow, e.g. 1)")
                                  .arg(world)),
                 qPrintable(all));
    }

    void replayFindsNegativeFitness()
    {
        QTemporaryDir tmp;
        const QString exp = gripperExperiment(tmp.path(), "-ACTUAL_RUNTIME");
        const Result evolve = runBebal({QStringLiteral("evolve"), QStringLiteral("-e"), exp, QStringLiteral("--generations"), QStringLiteral("1"),
                                     QStringLiteral("--quiet")},
                                    tmp.path());
        QVERIFY2(evolve.exitCode == 0, qPrintable(evolve.err));
        const QString runDir = tmp.path() + QStringLiteral("/log/run_0001");
        const QList<QByteArray> row = readFile(runDir + QStringLiteral("/0001.gen")).split('\n').value(4).split(',');
        QCOMPARE(row.value(0), QByteArray("3"));
        QVERIFY2(row.value(2).toDouble() < 0, row.value(2).constData());
        const Result replay = runBebal({QStringLiteral("replay"), runDir, QStringLiteral("--generation"), QStringLiteral("1"),
                                     QStringLiteral("--individual"), QStringLiteral("3")},
                                    tmp.path());
        QVERIFY2(replay.exitCode == 0, qPrintable(replay.out + replay.err));
        QVERIFY2(replay.out.contains(QStringLiteral("logged %1: identical").arg(QString::number(row.value(2).toDouble(), 'g', 17))),
                 qPrintable(replay.out));
    }

    void replayRefusesAChangedIncludedFile()
    {
        QTemporaryDir tmp;
        const QString exp = gripperExperiment(tmp.path());
        // The gripper world includes "bebal/pioneer.inc" and "bebal/devices.inc": copies of them
        // beside a copy of the world, which are found before the shipped ones, and may be edited.
        QDir().mkpath(tmp.path() + QStringLiteral("/g/examples/gripper/bebal"));
        for (const char* f : {"gripper.cfg", "gripper.world", "gripper.xml", "gripper.var"})
            QVERIFY(QFile::copy(source("examples/gripper/") + QLatin1String(f), tmp.path() + QStringLiteral("/g/examples/gripper/") + QLatin1String(f)));
        for (const QString& f : QDir(source("resources/worlds/bebal")).entryList(QDir::Files))
            QVERIFY(QFile::copy(source("resources/worlds/bebal/") + f, tmp.path() + QStringLiteral("/g/examples/gripper/bebal/") + f));
        QByteArray text = readFile(exp);
        text.replace(source("examples/gripper/").toUtf8(), (tmp.path() + QStringLiteral("/g/examples/gripper/")).toUtf8());
        write(exp, text);
        const Result evolve = runBebal({QStringLiteral("evolve"), QStringLiteral("-e"), exp, QStringLiteral("--generations"), QStringLiteral("1"),
                                     QStringLiteral("--quiet")},
                                    tmp.path());
        QVERIFY2(evolve.exitCode == 0, qPrintable(evolve.err));
        const QString runDir = tmp.path() + QStringLiteral("/log/run_0001");
        const QString inc = tmp.path() + QStringLiteral("/g/examples/gripper/bebal/devices.inc");
        QFile f(inc);
        QVERIFY(f.open(QIODevice::Append));
        f.write("\n# edited after the run\n");
        f.close();
        const Result replay = runBebal({QStringLiteral("replay"), runDir, QStringLiteral("--generation"), QStringLiteral("1"),
                                     QStringLiteral("--individual"), QStringLiteral("0")},
                                    tmp.path());
        QCOMPARE(replay.exitCode, 2);
        QVERIFY2(replay.err.contains(QStringLiteral("bebal replay: %1 differs from the run's experiment in contents of "
                                                    "g/examples/gripper/bebal/devices.inc: the replay would not be of the run "
                                                    "(restore the files as they were when the run started)")
                                         .arg(exp)),
                 qPrintable(replay.err));
        const Result resume = runBebal({QStringLiteral("evolve"), QStringLiteral("--resume"), runDir, QStringLiteral("--generations"),
                                     QStringLiteral("2")},
                                    tmp.path());
        QCOMPARE(resume.exitCode, 2);
        QVERIFY2(resume.err.contains(u"the experiment changed since the run started (contents of g/examples/gripper/bebal/devices.inc)"_qs),
                 qPrintable(resume.err));
    }
};

QTEST_GUILESS_MAIN(TestCliFaults)
#include "tst_clifaults.moc"
