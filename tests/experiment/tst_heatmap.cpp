#include "core/experiment/heatmap.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace bebal;

namespace {

void write(const QString& path, const QByteArray& text)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
}

} // namespace

class TestHeatMap : public QObject {
    Q_OBJECT
private Q_SLOTS:
    /// A hand-made movement log: each row's position lands in the cell worked out by hand.
    void countsCellsOfAHandMadeLog()
    {
        QTemporaryDir dir;
        const QString log = dir.filePath(u"robot1_movement.csv"_qs);
        write(log, "time,robot,x,y,heading,behaviour\n"
                   "0.100,robot1,-1.5000,-1.5000,0.00,wander\n" // cell (0, 0)
                   "0.200,robot1,-1.0000,-1.9000,0.00,wander\n" // x = -1 is the left edge of column 1: (1, 0)
                   "0.300,robot1,0.2500,0.7500,90.00,\n"        // (2, 2)
                   "0.400,robot1,0.2600,0.9900,90.00,avoid\n"   // (2, 2) again
                   "0.500,robot2,1.9999,1.9999,0.00,wander\n"   // (3, 3), the last cell
                   "0.600,robot2,2.0000,0.0000,0.00,wander\n"); // x = 2 is past the grid: outside
        // A 4 × 4 m arena in 1 m cells: columns and rows 0 … 3 from (-2, -2).
        HeatMapGrid grid = HeatMapGrid::forArena(4, 4, 1);
        QCOMPARE(grid.columns(), 4);
        QCOMPARE(grid.rows(), 4);
        QCOMPARE(grid.minX(), -2.0);
        QCOMPARE(grid.addMovementLog(log), std::nullopt);
        QCOMPARE(grid.count(0, 0), 1);
        QCOMPARE(grid.count(1, 0), 1);
        QCOMPARE(grid.count(2, 2), 2);
        QCOMPARE(grid.count(3, 3), 1);
        QCOMPARE(grid.total(), 5);
        QCOMPARE(grid.outside(), 1);
        QCOMPARE(grid.maxCount(), 2);
        qint64 sum = 0;
        for (int r = 0; r < grid.rows(); ++r)
            for (int c = 0; c < grid.columns(); ++c)
                sum += grid.count(c, r);
        QCOMPARE(sum, 5);
        // A second file adds to the counts.
        QCOMPARE(grid.addMovementLog(log), std::nullopt);
        QCOMPARE(grid.count(2, 2), 4);
        QCOMPARE(grid.files(), 2);

        const QString csv = dir.filePath(u"grid.csv"_qs);
        QCOMPARE(grid.writeCsv(csv), std::nullopt);
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QStringList lines = QString::fromUtf8(f.readAll()).split(u'\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 1 + 16);
        QCOMPARE(lines[0], u"column,row,x_min,y_min,x_max,y_max,count"_qs);
        QCOMPARE(lines[1], u"0,0,-2.0000,-2.0000,-1.0000,-1.0000,2"_qs);
        QCOMPARE(lines[1 + 2 * 4 + 2], u"2,2,0.0000,0.0000,1.0000,1.0000,4"_qs);
    }

    void damagedLogsAreRefusedWithTheirPlace()
    {
        QTemporaryDir dir;
        const QString bad = dir.filePath(u"bad.csv"_qs);
        write(bad, "time,robot,x,y,heading,behaviour\n0.1,r,0.5,0.5,0,a\n0.2,r,0.5,north,0,a\n");
        HeatMapGrid grid = HeatMapGrid::forArena(4, 4, 1);
        QCOMPARE(grid.addMovementLog(bad).value_or(QString()),
                 bad + u":3:11: 'north' is not a position in metres (x and y are the third and fourth cells)"_qs);
        QCOMPARE(grid.total(), 0); // nothing of a damaged file is counted
        write(bad, "generation,min_fitness\n");
        QVERIFY(grid.addMovementLog(bad).value_or(QString()).startsWith(bad + u":1:1: not a movement log"_qs));
    }

    void movementLogsOfARunFolder()
    {
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkpath(u"movement"_qs));
        QVERIFY(!HeatMapGrid::movementLogsOf(dir.path(), 0).has_value());
        for (const char* name : {"0001_robot1.csv", "0001_robot2.csv", "0002_robot1.csv", "notes.txt"})
            write(dir.filePath(u"movement/"_qs + QString::fromLatin1(name)), "time,robot,x,y,heading,behaviour\n");
        QCOMPARE(HeatMapGrid::movementLogsOf(dir.path(), 0)->size(), 3);
        const QStringList first = *HeatMapGrid::movementLogsOf(dir.path(), 1);
        QCOMPARE(first.size(), 2);
        QVERIFY(first[0].endsWith(u"0001_robot1.csv"_qs));
        const auto none = HeatMapGrid::movementLogsOf(dir.path(), 7);
        QVERIFY(!none);
        QVERIFY(none.error().contains(u"no movement log of generation 7"_qs));
    }
};

QTEST_GUILESS_MAIN(TestHeatMap)
#include "tst_heatmap.moc"
