// Issue 14's analysis views: the fitness chart's trend lines and CSV, the run comparison's
// mean ± sd against a hand computation, the trajectory heat map over the world, and the
// population table's fitness breakdown.
#include "core/control/registry.h"
#include "core/evolve/summary.h"
#include "core/experiment/heatmap.h"
#include "core/experiment/setup.h"
#include "core/experiment/trial.h"
#include "widgets/comparisonchart.h"
#include "widgets/comparisondialog.h"
#include "widgets/fitnesschart.h"
#include "widgets/heatmapdialog.h"
#include "widgets/heatmapview.h"
#include "widgets/populationmodel.h"
#include "widgets/viewdetail.h"
#include "widgets/worldpainter.h"

#include <QAbstractItemModelTester>
#include <QApplication>
#include <QAreaSeries>
#include <QChart>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QLineSeries>
#include <QListWidget>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

using namespace bebal;

namespace {

void write(const QString& path, const QByteArray& text)
{
    QDir().mkpath(QFileInfo(path).absolutePath());
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
}

QStringList lines(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QString::fromUtf8(f.readAll()).split(u'\n', Qt::SkipEmptyParts);
}

/// A LOG_FOLDER with three runs of three generations, numbers chosen by hand.
QString threeRuns(const QTemporaryDir& dir)
{
    const QString log = dir.filePath(u"log/construction-4"_qs);
    write(log + u"/run_0001/results.csv"_qs, "generation,min_fitness,avg_fitness,max_fitness,time\n1,0,10,20,1.0\n2,0,20,40,1.0\n3,10,30,60,1.0\n");
    write(log + u"/run_0002/results.csv"_qs, "generation,min_fitness,avg_fitness,max_fitness,time\n1,0,20,40,1.0\n2,10,30,50,1.0\n3,10,40,80,1.0\n");
    write(log + u"/run_0003/results.csv"_qs, "generation,min_fitness,avg_fitness,max_fitness,time\n1,0,30,60,1.0\n2,20,40,60,1.0\n3,10,50,100,1.0\n");
    return log;
}

template <class T>
QList<T*> seriesOf(QChart* chart)
{
    QList<T*> out;
    for (QAbstractSeries* s : chart->series())
        if (auto* t = qobject_cast<T*>(s))
            out << t;
    return out;
}

} // namespace

class TestAnalysis : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void fitnessChartTrends();
    void comparisonMeanSdEqualsHandComputation();
    void comparisonOverlayAndProblems();
    void comparisonDialogAddsFolders();
    void heatMapDrawnOverTheWorld();
    void populationBreakdownColumns();
};

void TestAnalysis::fitnessChartTrends()
{
    FitnessChart chart;
    // avg = 10, 14, 12, 20: least squares over x = 1 … 4: slope 2.8, intercept 7.
    std::vector<GenerationStats> history;
    const double avg[4] = {10, 14, 12, 20};
    for (int g = 0; g < 4; ++g) {
        GenerationStats s;
        s.generation = g + 1;
        s.minFitness = 1;
        s.avgFitness = avg[g];
        s.maxFitness = 30 + g;
        history.push_back(s);
    }
    chart.setHistory(history);
    QVERIFY(chart.trendsVisible());
    const QList<QPointF> trend = chart.trendPoints(FitnessChart::Line::Avg);
    QCOMPARE(trend.size(), 2);
    QCOMPARE(trend[0], QPointF(1, 9.8));
    QCOMPARE(trend[1], QPointF(4, 18.2));
    QCOMPARE(chart.trendPoints(FitnessChart::Line::Max), (QList<QPointF>{{1, 30}, {4, 33}}));
    QCOMPARE(chart.trendPoints(FitnessChart::Line::Min), (QList<QPointF>{{1, 1}, {4, 1}}));
    chart.setTrendsVisible(false);
    QVERIFY(chart.trendPoints(FitnessChart::Line::Avg).isEmpty());
    chart.setTrendsVisible(true);
    QCOMPARE(chart.trendPoints(FitnessChart::Line::Avg).size(), 2);

    QTemporaryDir dir;
    const QString csv = dir.filePath(u"fitness.csv"_qs);
    QCOMPARE(chart.exportTo(csv), std::nullopt);
    const QStringList rows = lines(csv);
    QCOMPARE(rows.size(), 5);
    QCOMPARE(rows[0], u"generation,min_fitness,avg_fitness,max_fitness,min_trend,avg_trend,max_trend"_qs);
    QCOMPARE(rows[1].split(u',').mid(0, 4), (QStringList{u"1"_qs, u"1"_qs, u"10"_qs, u"30"_qs}));
    QCOMPARE(rows[2].split(u',')[5].toDouble(), 7 + 2.8 * 2);
    // PNG and SVG still work through the shared exporter.
    QCOMPARE(chart.exportTo(dir.filePath(u"fitness.png"_qs)), std::nullopt);
    QCOMPARE(QImage(dir.filePath(u"fitness.png"_qs)).size(), FitnessChart::kExportSize);
    QCOMPARE(chart.exportTo(dir.filePath(u"fitness.svg"_qs)), std::nullopt);
    QVERIFY(lines(dir.filePath(u"fitness.svg"_qs)).join(u' ').contains(u"<svg"_qs));
}

void TestAnalysis::comparisonMeanSdEqualsHandComputation()
{
    QTemporaryDir dir;
    const QString log = threeRuns(dir);
    ComparisonChart chart;
    QCOMPARE(chart.addFolder(log), std::nullopt); // a LOG_FOLDER brings its runs
    QCOMPARE(chart.runs().size(), size_t(3));
    QVERIFY(chart.runs()[0].folder.endsWith(u"run_0001"_qs));
    const auto s = chart.summary();
    QVERIFY(s);
    QCOMPARE(s->runs, 3);
    QCOMPARE(s->generations, 3);
    // By hand: generation 1 avg = 10, 20, 30 → mean 20, sd = sqrt((100 + 0 + 100) / 2) = 10.
    QCOMPARE(s->perGeneration[0][1].mean, 20.0);
    QCOMPARE(s->perGeneration[0][1].sd, 10.0);
    // Generation 2 min = 0, 10, 20 → mean 10, sd 10; max = 40, 50, 60 → 50, 10.
    QCOMPARE(s->perGeneration[1][0].mean, 10.0);
    QCOMPARE(s->perGeneration[1][0].sd, 10.0);
    QCOMPARE(s->perGeneration[1][2].mean, 50.0);
    QCOMPARE(s->perGeneration[1][2].sd, 10.0);
    // Generation 3 max = 60, 80, 100 → 80, sd = sqrt((400 + 0 + 400) / 2) = 20; min = 10, 10, 10 → 10, 0.
    QCOMPARE(s->perGeneration[2][2].mean, 80.0);
    QCOMPARE(s->perGeneration[2][2].sd, 20.0);
    QCOMPARE(s->perGeneration[2][0].sd, 0.0);

    // The chart draws exactly those bands: the max band's upper edge is mean + sd.
    QCOMPARE(chart.mode(), ComparisonChart::Mode::Bands);
    const QList<QAreaSeries*> bands = seriesOf<QAreaSeries>(chart.chart());
    QCOMPARE(bands.size(), 3);
    QCOMPARE(bands[2]->upperSeries()->points(), (QList<QPointF>{{1, 60}, {2, 60}, {3, 100}}));
    QCOMPARE(bands[2]->lowerSeries()->points(), (QList<QPointF>{{1, 20}, {2, 40}, {3, 60}}));
    // Means (3) and trends (3) as lines; avg means 20, 30, 40: trend 20 → 40.
    const QList<QLineSeries*> lineSeries = seriesOf<QLineSeries>(chart.chart());
    QCOMPARE(lineSeries.size(), 6);
    QCOMPARE(lineSeries[3]->points(), (QList<QPointF>{{1, 20}, {3, 40}}));
    chart.setTrendsVisible(false);
    QCOMPARE(seriesOf<QLineSeries>(chart.chart()).size(), 3);

    // The CSV holds the same numbers.
    const QString csv = dir.filePath(u"bands.csv"_qs);
    QCOMPARE(chart.exportTo(csv), std::nullopt);
    const QStringList rows = lines(csv);
    QCOMPARE(rows.size(), 4);
    QCOMPARE(rows[0], u"generation,min_mean,min_sd,avg_mean,avg_sd,max_mean,max_sd,min_trend,avg_trend,max_trend"_qs);
    QCOMPARE(rows[3].split(u',').mid(0, 7), (QStringList{u"3"_qs, u"10"_qs, u"0"_qs, u"40"_qs, u"10"_qs, u"80"_qs, u"20"_qs}));
    // And the images.
    QCOMPARE(chart.exportTo(dir.filePath(u"bands.png"_qs)), std::nullopt);
    QCOMPARE(QImage(dir.filePath(u"bands.png"_qs)).size(), ComparisonChart::kExportSize);
    QCOMPARE(chart.exportTo(dir.filePath(u"bands.svg"_qs), QSize(600, 400)), std::nullopt);
    QVERIFY(lines(dir.filePath(u"bands.svg"_qs)).join(u' ').contains(u"width=\"600\""_qs));
}

void TestAnalysis::comparisonOverlayAndProblems()
{
    QTemporaryDir dir;
    const QString log = threeRuns(dir);
    ComparisonChart chart;
    QCOMPARE(chart.addFolder(log + u"/run_0002"_qs), std::nullopt);
    QCOMPARE(chart.addFolder(log), std::nullopt); // run_0002 is not added twice
    QCOMPARE(chart.runs().size(), size_t(3));
    chart.setMode(ComparisonChart::Mode::Overlay);
    chart.setLine(ComparisonChart::Line::Max);
    chart.setTrendsVisible(false);
    const QList<QLineSeries*> runs = seriesOf<QLineSeries>(chart.chart());
    QCOMPARE(runs.size(), 3);
    QCOMPARE(runs[0]->points(), (QList<QPointF>{{1, 40}, {2, 50}, {3, 80}})); // run_0002 first, as added
    const QString csv = dir.filePath(u"overlay.csv"_qs);
    QCOMPARE(chart.exportTo(csv), std::nullopt);
    QCOMPARE(lines(csv).value(1), u"1,40,20,60"_qs);

    // A run of another length: overlaid fine, but no bands (SettingSummary's message).
    write(log + u"/run_0004/results.csv"_qs, "generation,min_fitness,avg_fitness,max_fitness,time\n1,0,10,20,1.0\n");
    QCOMPARE(chart.addFolder(log + u"/run_0004"_qs), std::nullopt);
    QCOMPARE(seriesOf<QLineSeries>(chart.chart()).size(), 4);
    chart.setMode(ComparisonChart::Mode::Bands);
    QVERIFY2(chart.problem().contains(u"different numbers of generations"_qs), qPrintable(chart.problem()));
    QVERIFY(chart.exportTo(dir.filePath(u"x.csv"_qs)).value_or(QString()).startsWith(u"cannot export the bands"_qs));
    chart.removeRun(3);
    QVERIFY(chart.problem().isEmpty());

    // Errors name the file and line, or say what a folder lacks.
    write(dir.filePath(u"bad/results.csv"_qs), "generation,min_fitness,avg_fitness,max_fitness,time\n1,0,x,20,1.0\n");
    QVERIFY(chart.addFolder(dir.filePath(u"bad"_qs)).value_or(QString()).contains(u"results.csv:2:1:"_qs));
    QVERIFY(chart.addFolder(dir.filePath(u"nothing"_qs)).value_or(QString()).contains(u"no such folder"_qs));
    QDir().mkpath(dir.filePath(u"empty"_qs));
    QVERIFY(chart.addFolder(dir.filePath(u"empty"_qs)).value_or(QString()).contains(u"holds no run"_qs));
    QCOMPARE(chart.runs().size(), size_t(3));
}

void TestAnalysis::comparisonDialogAddsFolders()
{
    QTemporaryDir dir;
    const QString log = threeRuns(dir);
    ComparisonDialog dialog;
    QCOMPARE(dialog.addFolder(log), std::nullopt);
    QVERIFY2(dialog.statusText().startsWith(u"3 run(s) added"_qs), qPrintable(dialog.statusText()));
    QCOMPARE(dialog.findChild<QListWidget*>(u"runs"_qs) != nullptr, true);
    QVERIFY(dialog.addFolder(dir.filePath(u"nothing"_qs)).has_value());
    QVERIFY(dialog.statusText().contains(u"no such folder"_qs));
}

void TestAnalysis::heatMapDrawnOverTheWorld()
{
    // The gripper example's world, as the world view would show it at time 0.
    RunFiles files;
    files.playerConfig = QStringLiteral(BEBAL_SOURCE_DIR "/examples/gripper/gripper.cfg");
    files.behaviours = QStringLiteral(BEBAL_SOURCE_DIR "/examples/gripper/gripper.xml");
    files.variables = QStringLiteral(BEBAL_SOURCE_DIR "/examples/gripper/gripper.var");
    auto loaded = loadRun(files, Registry::createDefault());
    QVERIFY(loaded);
    Trial trial(loaded->setup, loaded->setup->program->variableValues, 1);
    Snapshot world;
    world.scene = loaded->setup->scene;
    world.capture(trial.world(), false, -1);

    QTemporaryDir dir;
    // One robot sat for 40 cycles at (1.1, 1.1), and passed (−1.1, 0.6) once, in generation 1.
    QByteArray log = "time,robot,x,y,heading,behaviour\n";
    for (int i = 0; i < 40; ++i)
        log += "0.1,robot1,1.1000,1.1000,0.00,wait\n";
    log += "4.1,robot1,-1.1000,0.6000,0.00,wander\n";
    write(dir.filePath(u"movement/0001_robot1.csv"_qs), log);
    write(dir.filePath(u"movement/0002_robot1.csv"_qs), "time,robot,x,y,heading,behaviour\n0.1,robot1,0.0,0.0,0,a\n");

    HeatMapDialog dialog(world);
    QCOMPARE(dialog.load(dir.path(), 1, 0.5), std::nullopt);
    QVERIFY2(dialog.statusText().startsWith(u"1 movement log(s), 41 positions"_qs), qPrintable(dialog.statusText()));
    const HeatMapGrid grid = *dialog.view()->grid(); // a copy: the view drops its grid below
    const Scene& scene = *world.scene;
    const HeatMapGrid expected = HeatMapGrid::forArena(scene.size.x, scene.size.y, 0.5);
    QCOMPARE(grid.columns(), expected.columns());
    const int hotColumn = static_cast<int>(std::floor((1.1 - grid.minX()) / 0.5)), hotRow = static_cast<int>(std::floor((1.1 - grid.minY()) / 0.5));
    QCOMPARE(grid.count(hotColumn, hotRow), 40);
    QCOMPARE(grid.maxCount(), 40);
    QCOMPARE(grid.total(), 41);

    // The picture: the hot cell's centre is dark red over the world, a cold spot keeps the floor.
    const QSize size(600, 450);
    const QImage heat = dialog.view()->render(size);
    dialog.view()->setGrid(std::nullopt);
    const QImage plain = dialog.view()->render(size);
    WorldPainter::View view;
    view.size = size;
    const FittedView fit = fitView(scene, QSizeF(size));
    view.scale = fit.scale;
    view.centre = fit.centre;
    const QTransform t = WorldPainter::worldToScreen(view);
    const QPoint hot = t.map(QPointF(grid.minX() + (hotColumn + 0.5) * 0.5, grid.minY() + (hotRow + 0.5) * 0.5)).toPoint();
    const QColor h = heat.pixelColor(hot), p = plain.pixelColor(hot);
    QVERIFY2(h != p && h.red() > h.green() + 60 && h.red() > h.blue() + 60, qPrintable(u"%1 over %2"_qs.arg(h.name(), p.name())));
    const QPoint cold = t.map(QPointF(grid.minX() + 0.25, grid.minY() + 0.25)).toPoint();
    QCOMPARE(heat.pixelColor(cold), plain.pixelColor(cold));
    QCOMPARE(HeatMapView::colourFor(0, 40).alpha(), 0);

    dialog.view()->setGrid(grid);
    const QString png = dir.filePath(u"heat.png"_qs);
    QCOMPARE(dialog.view()->exportPng(png, size), std::nullopt);
    QCOMPARE(QImage(png).size(), size);
    QVERIFY(dialog.load(dir.path(), 9, 0.5).value_or(QString()).contains(u"no movement log of generation 9"_qs));
}

void TestAnalysis::populationBreakdownColumns()
{
    PopulationModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    model.setGeneNames({u"VAR_A"_qs});
    model.setFitnessBreakdown(u"NR_OF_BLOCKS_DROPPED * 100 - COLLISIONS"_qs,
                              {u"+ NR_OF_BLOCKS_DROPPED * 100"_qs, u"− COLLISIONS"_qs}, true);
    QCOMPARE(model.columnCount(), PopulationModel::FirstGeneColumn + 1 + 2);
    QCOMPARE(model.firstPartColumn(), PopulationModel::FirstGeneColumn + 1);
    QCOMPARE(model.headerData(model.firstPartColumn() + 1, Qt::Horizontal).toString(), u"− COLLISIONS"_qs);
    model.startGeneration(1, Population{{0.5}});
    Evaluation e;
    e.fitness = 197;
    e.terms = {200, -3};
    e.metrics = {60, 60, 60, 2, 2, 0, 12.5, 3, 0};
    QVERIFY(model.addResult(1, 0, e));
    QCOMPARE(model.data(model.index(0, model.firstPartColumn())).toString(), u"200"_qs);
    QCOMPARE(model.data(model.index(0, model.firstPartColumn() + 1), PopulationModel::SortRole).toDouble(), -3.0);
    const QString tip = model.data(model.index(0, PopulationModel::FitnessColumn), Qt::ToolTipRole).toString();
    QVERIFY2(tip.contains(u"terms (they add up to the fitness):\n  + NR_OF_BLOCKS_DROPPED * 100: 200\n  − COLLISIONS: -3"_qs), qPrintable(tip));
    QVERIFY(tip.contains(u"COLLISIONS = 3"_qs));
    QCOMPARE(model.breakdownText(0), tip);
    // An evaluation without terms (an MPI worker's): empty cells, no crash.
    Evaluation bare;
    bare.fitness = 1;
    QVERIFY(model.addResult(1, 0, bare));
    QCOMPARE(model.data(model.index(0, model.firstPartColumn())).toString(), QString());
}

QTEST_MAIN(TestAnalysis)
#include "tst_analysis.moc"
