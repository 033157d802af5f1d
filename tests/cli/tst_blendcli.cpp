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
};

QTEST_GUILESS_MAIN(TestBlendCli)
#include "tst_blendcli.moc"
