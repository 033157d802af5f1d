// The blend arbiter and structure genes through the real `bebal` binary: run, evolve on one and
// two threads (identical), replay (identical).
#include "clitestsupport.h"

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

using namespace clitest;

namespace {

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// Every .gen file and results.csv of a run without its wall-clock columns (time_ms, time).
QStringList withoutTimes(const QString& run)
{
    QStringList rows;
    for (const QString& name : QDir(run).entryList({u"*.gen"_qs, u"results.csv"_qs}, QDir::Files, QDir::Name)) {
        const bool gen = name.endsWith(u".gen"_qs);
        for (const QString& line : QString::fromUtf8(readAll(run + u'/' + name)).split(u'\n', Qt::SkipEmptyParts)) {
            QStringList cells = line.split(u',');
            cells.removeAt(gen ? 1 : cells.size() - 1);
            rows << name + u':' + cells.join(u',');
        }
    }
    return rows;
}

struct Best {
    QString generation;
    QString individual;
};

/// The "(generation G, individual I)" evolve prints for the best individual.
Best bestOf(const QString& out)
{
    const QRegularExpressionMatch m = QRegularExpression(u"best fitness [-0-9.e]+ \\(generation (\\d+), individual (\\d+)\\)"_qs).match(out);
    return m.hasMatch() ? Best{m.captured(1), m.captured(2)} : Best{};
}

} // namespace

class TestBlendCli : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void aBlendedControllerRuns()
    {
        const QString folder = source("examples/blend/avoid");
        const Result r = bebal({u"run"_qs, u"-c"_qs, u"avoid.cfg"_qs, u"-b"_qs, u"avoid.xml"_qs, u"-v"_qs, u"avoid.var"_qs, u"--time"_qs, u"60"_qs}, folder);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains(u"  arbiter blend: a cycle counts for every behaviour whose conditions held\n"_qs), qPrintable(r.out));
        // several behaviours are active in one cycle: the counts add up to more than the 600 steps
        qint64 cycles = 0;
        for (const QRegularExpressionMatch& m : QRegularExpression(u": (\\d+) cycle\\(s\\)"_qs).globalMatch(r.out))
            cycles += m.captured(1).toLongLong();
        QVERIFY2(cycles > 600, qPrintable(r.out));
        const Result v = bebal({u"validate"_qs, u"gripper.exp"_qs}, source("examples/blend/gripper"));
        QVERIFY2(v.exitCode == 0, qPrintable(v.err));
    }
    void aBlendedEvolutionIsIdenticalOnOneAndTwoThreadsAndReplays()
    {
        QTemporaryDir dir;
        copyExample(dir.path(), "blend/avoid");
        const QString exp = dir.filePath(u"examples/blend/avoid/avoid.exp"_qs);
        const Result one = bebal({u"evolve"_qs, u"-e"_qs, exp, u"--threads"_qs, u"1"_qs, u"--generations"_qs, u"3"_qs});
        QVERIFY2(one.exitCode == 0, qPrintable(one.err + one.out));
        const Result two = bebal({u"evolve"_qs, u"-e"_qs, exp, u"--threads"_qs, u"2"_qs, u"--generations"_qs, u"3"_qs});
        QVERIFY2(two.exitCode == 0, qPrintable(two.err + two.out));
        const QString log = dir.filePath(u"examples/blend/avoid/log/avoid/"_qs);
        const QStringList a = withoutTimes(log + u"run_0001"_qs);
        QCOMPARE(a.size(), 3 * 7 + 4);
        QCOMPARE(a, withoutTimes(log + u"run_0002"_qs));
        const Best best = bestOf(one.out);
        QVERIFY2(!best.generation.isEmpty(), qPrintable(one.out));
        const Result replay = bebal({u"replay"_qs, log + u"run_0001"_qs, u"--generation"_qs, best.generation, u"--individual"_qs, best.individual});
        QVERIFY2(replay.exitCode == 0, qPrintable(replay.out + replay.err));
        QVERIFY2(replay.out.contains(u": identical\n"_qs), qPrintable(replay.out));
    }
    void aStructureEvolvingRunIsIdenticalOnOneAndTwoThreadsAndReplays()
    {
        QTemporaryDir dir;
        copyExample(dir.path(), "gripper");
        const QString exp = dir.filePath(u"examples/gripper/gripper.exp"_qs);
        QFile f(exp);
        QVERIFY(f.open(QIODevice::Append));
        f.write("ORDER_GENES         approach_block:avoid_left:avoid_right:avoid_front\n"
                "SWITCH_GENES        avoid_front:grab/2\n"
                "ORDER_MUTATION      insert\n"
                "STRUCTURE_MUTATION_RATE 0.3\n");
        f.close();
        const Result v = bebal({u"validate"_qs, exp});
        QVERIFY2(v.out.contains(u"gripper.exp: 1 gene(s) + 6 structure gene(s) (4 order, 2 switch), population 12"_qs), qPrintable(v.out + v.err));
        const Result one = bebal({u"evolve"_qs, u"-e"_qs, exp, u"--threads"_qs, u"1"_qs, u"--generations"_qs, u"4"_qs});
        QVERIFY2(one.exitCode == 0, qPrintable(one.err + one.out));
        const Result two = bebal({u"evolve"_qs, u"-e"_qs, exp, u"--threads"_qs, u"2"_qs, u"--generations"_qs, u"4"_qs});
        QVERIFY2(two.exitCode == 0, qPrintable(two.err + two.out));
        QVERIFY2(one.out.contains(u"best structure: order: "_qs), qPrintable(one.out));
        QVERIFY2(one.out.contains(u"(results.csv, best.var, best.xml)"_qs), qPrintable(one.out));
        const QString log = dir.filePath(u"examples/gripper/log/gripper/"_qs);
        const QStringList a = withoutTimes(log + u"run_0001"_qs);
        QCOMPARE(a, withoutTimes(log + u"run_0002"_qs));
        QCOMPARE(a.front(), u"0001.gen:individual,fitness,VAR_APPROACH_BLOCK_SPEED_COEF,rank:approach_block,rank:avoid_left,rank:avoid_right,"
                            "rank:avoid_front,on:avoid_front,on:grab/2"_qs);
        QCOMPARE(a[1], u"0001.gen:"_qs + a[1].section(u':', 1).section(u',', 0, 2) + u",0,1,2,3,1,1"_qs); // individual 0: the file's structure
        // the structures differ between individuals
        QStringList structures;
        for (const QString& row : a)
            if (row.startsWith(u"0004.gen:"_qs) && !row.contains(u"individual"_qs))
                structures << row.section(u',', 3);
        structures.removeDuplicates();
        QVERIFY2(structures.size() >= 2, qPrintable(a.join(u'\n')));
        // replay of the best says identical; best.xml is a valid file that runs with best.var
        const Best best = bestOf(one.out);
        const Result replay = bebal({u"replay"_qs, log + u"run_0001"_qs, u"--generation"_qs, best.generation, u"--individual"_qs, best.individual});
        QVERIFY2(replay.exitCode == 0, qPrintable(replay.out + replay.err));
        QVERIFY2(replay.out.contains(u": identical\n"_qs), qPrintable(replay.out));
        const QString run = log + u"run_0001/"_qs;
        QVERIFY(QFile::exists(run + u"best.xml"_qs));
        const Result checked = bebal({u"validate"_qs, run + u"best.xml"_qs, run + u"best.var"_qs});
        QVERIFY2(checked.exitCode == 0, qPrintable(checked.out + checked.err));
        const Result ran = bebal({u"run"_qs, u"-c"_qs, dir.filePath(u"examples/gripper/gripper.cfg"_qs), u"-b"_qs, run + u"best.xml"_qs,
                                  u"-v"_qs, run + u"best.var"_qs, u"--time"_qs, u"30"_qs});
        QVERIFY2(ran.exitCode == 0, qPrintable(ran.out + ran.err));
        // the order in best.xml is the one printed
        const QString order = one.out.section(u"best structure: order: "_qs, 1).section(u';', 0, 0);
        QStringList inFile;
        for (const QRegularExpressionMatch& m : QRegularExpression(u"<Behaviour name=\"(\\w+)\""_qs).globalMatch(QString::fromUtf8(readAll(run + u"best.xml"_qs))))
            if (order.contains(m.captured(1)))
                inFile << m.captured(1);
        QCOMPARE(inFile.join(u" > "_qs), order);
    }
    void structureKeysAreCheckedAgainstTheBehaviours_data()
    {
        QTest::addColumn<QByteArray>("lines");
        QTest::addColumn<QString>("error");
        QTest::newRow("unknown behaviour") << QByteArray("ORDER_GENES avoid_left:avoid_rigth\n")
                                           << u"gripper.exp:25:24: ORDER_GENES: 'gripper.xml' has no behaviour 'avoid_rigth' (did you mean 'avoid_right'?)"_qs;
        QTest::newRow("one behaviour") << QByteArray("ORDER_GENES avoid_left\n")
                                       << u"gripper.exp:25:13: ORDER_GENES needs at least two behaviours (their priority order is the gene)"_qs;
        QTest::newRow("no such condition") << QByteArray("SWITCH_GENES grab:grab/3\n")
                                           << u"gripper.exp:25:19: SWITCH_GENES: behaviour 'grab' has 2 condition(s), so there is no condition 3"_qs;
        QTest::newRow("bad condition number") << QByteArray("SWITCH_GENES grab/0\n")
                                              << u"gripper.exp:25:14: 'grab/0' in SWITCH_GENES: write a behaviour's name, or name/N for its Nth condition (N ≥ 1)"_qs;
        QTest::newRow("bad mutation") << QByteArray("ORDER_MUTATION scramble\n")
                                      << u"gripper.exp:25:16: ORDER_MUTATION must be swap or insert, not 'scramble'"_qs;
    }
    void structureKeysAreCheckedAgainstTheBehaviours()
    {
        QFETCH(QByteArray, lines);
        QFETCH(QString, error);
        QTemporaryDir dir;
        copyExample(dir.path(), "gripper");
        const QString exp = dir.filePath(u"examples/gripper/gripper.exp"_qs);
        QFile f(exp);
        QVERIFY(f.open(QIODevice::Append));
        f.write("\n" + lines);
        f.close();
        const Result v = bebal({u"validate"_qs, u"gripper.exp"_qs}, dir.filePath(u"examples/gripper"_qs));
        QCOMPARE(v.exitCode, 2);
        QVERIFY2(v.err.contains(error + u'\n'), qPrintable(v.err));
    }
};

QTEST_GUILESS_MAIN(TestBlendCli)
#include "tst_blendcli.moc"
