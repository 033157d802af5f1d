// Issue 14's analysis in the studio, on the construction example: a short evolution fills the
// population table's fitness breakdown and the movement logs; the run's heat map, its
// comparison, the chart's Trends box, and File ▸ Export Video… filming the open trial.
#include "app/studio/documentcontroller.h"
#include "app/studio/evolutionhost.h"
#include "app/studio/experimentcontroller.h"
#include "app/studio/mainwindow.h"
#include "core/control/registry.h"
#include "core/experiment/heatmap.h"
#include "core/experiment/videofile.h"
#include "widgets/comparisonchart.h"
#include "widgets/comparisondialog.h"
#include "widgets/experimentpanel.h"
#include "widgets/fitnesschart.h"
#include "widgets/heatmapdialog.h"
#include "widgets/heatmapview.h"
#include "widgets/populationmodel.h"
#include "widgets/videoexportdialog.h"
#include "widgets/worldview.h"

#include <QCheckBox>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QMenuBar>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

using namespace bebal;

namespace {

/// examples/construction copied into `root` (the worlds' includes are found by name), with
/// every robot of construction-4 logging its movement.
QString constructionCopy(const QTemporaryDir& root)
{
    QDir(root.path()).mkpath(u"examples/construction"_qs);
    const QDir d(QStringLiteral(BEBAL_SOURCE_DIR "/examples/construction"));
    for (const QString& f : d.entryList(QDir::Files))
        QFile::copy(d.filePath(f), root.filePath(u"examples/construction/"_qs + f));
    const QString xml = root.filePath(u"examples/construction/construction-4.xml"_qs);
    QFile f(xml);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    QByteArray text = f.readAll();
    f.close();
    text.replace("<Robot name=", "<Robot log_movement=\"true\" name=");
    QFile::remove(xml);
    QFile out(xml);
    if (!out.open(QIODevice::WriteOnly))
        return {};
    out.write(text);
    return root.filePath(u"examples/construction/construction-4.exp"_qs);
}

} // namespace

class TestStudioAnalysis : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void analysisOnTheConstructionExample();
    void screenshotsOfTheComparisonAndTheHeatMap();
};

void TestStudioAnalysis::analysisOnTheConstructionExample()
{
    QTemporaryDir root;
    const QString exp = constructionCopy(root);
    QVERIFY(!exp.isEmpty());
    MainWindow w(Registry::createDefault(), false, false);
    w.show();
    QVERIFY(w.documents()->open(exp));
    QTRY_VERIFY_WITH_TIMEOUT(w.worldView()->snapshot().scene != nullptr, 20000);

    // The menus: File ▸ Export Video…, Analysis ▸ Compare Runs… and Trajectory Heat Map….
    QVERIFY(w.exportVideoAction());
    QStringList menus;
    for (QAction* a : w.menuBar()->actions())
        menus << a->text();
    QVERIFY2(menus.indexOf(u"&Analysis"_qs) == menus.size() - 2, qPrintable(menus.join(u", "_qs)));

    // Two generations: the table's breakdown of construction-4's product (every factor ± f).
    QSignalSpy finished(w.experiments()->host(), &EvolutionHost::finished);
    QVERIFY(w.experiments()->startGenerations(2));
    QVERIFY(finished.wait(120000));
    PopulationModel* model = w.experimentPanel()->populationModel();
    QCOMPARE(model->fitnessParts(), (QStringList{u"MAXIMAL_RUNTIME"_qs, u"ACTUAL_RUNTIME"_qs, u"NR_OF_BLOCKS_DROPPED"_qs}));
    QCOMPARE(model->rowCount(), 12);
    int scored = 0;
    for (int r = 0; r < model->rowCount(); ++r) {
        const Evaluation& e = model->rowAt(r)->evaluation;
        QCOMPARE(e.terms.size(), size_t(3));
        QCOMPARE(e.metrics.size(), size_t(9));
        if (e.fitness > 0) {
            ++scored;
            QVERIFY(std::abs(e.terms[0] - e.fitness) < 1e-6 * e.fitness);
            QVERIFY(std::abs(e.terms[1] + e.fitness) < 1e-6 * e.fitness);
            QVERIFY(std::abs(e.terms[2] - e.fitness) < 1e-6 * e.fitness);
        }
    }
    QVERIFY(scored > 0);
    QVERIFY(model->breakdownText(0).startsWith(u"FITNESS MAXIMAL_RUNTIME / ACTUAL_RUNTIME * 100 * NR_OF_BLOCKS_DROPPED = "_qs));

    // The chart's Trends box.
    auto* trends = w.experimentPanel()->findChild<QCheckBox*>(u"trends"_qs);
    QVERIFY(trends && trends->isChecked());
    QCOMPARE(w.experimentPanel()->chart()->trendPoints(FitnessChart::Line::Max).size(), 2);
    trends->click();
    QVERIFY(w.experimentPanel()->chart()->trendPoints(FitnessChart::Line::Max).isEmpty());

    // The heat map of generation 1: the movement logs of its best individual, over the world.
    const QString run = w.experimentPanel()->runDirectory();
    QSignalSpy heatAsked(w.experimentPanel(), &ExperimentPanel::heatMapRequested);
    w.experimentPanel()->findChild<QPushButton*>(u"heatMap"_qs)->click();
    QCOMPARE(heatAsked.size(), 1);
    QCOMPARE(heatAsked.first().at(0).toString(), run);
    HeatMapDialog* heat = w.openHeatMap(run, 1, 0.5, false);
    QVERIFY(heat->view()->grid().has_value());
    HeatMapGrid byHand = HeatMapGrid::forArena(w.worldView()->snapshot().scene->size.x, w.worldView()->snapshot().scene->size.y, 0.5);
    const auto logs = HeatMapGrid::movementLogsOf(run, 1);
    QVERIFY(logs);
    QCOMPARE(logs->size(), 4); // the best individual's four robots
    for (const QString& f : *logs)
        QCOMPARE(byHand.addMovementLog(f), std::nullopt);
    QCOMPARE(heat->view()->grid()->total(), byHand.total());
    // Every row of the logs is counted, in a cell or outside the arena.
    qint64 rows = 0;
    for (const QString& path : *logs) {
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        rows += QString::fromUtf8(f.readAll()).count(u'\n') - 1;
    }
    QVERIFY(rows > 0);
    QCOMPARE(heat->view()->grid()->total() + heat->view()->grid()->outside(), rows);

    // The comparison with the run: two generations, mean ± sd of one run (sd 0).
    ComparisonDialog* compare = w.openComparison({run}, false);
    QCOMPARE(compare->chart()->runs().size(), size_t(1));
    QCOMPARE(compare->chart()->summary()->generations, 2);
    QCOMPARE(compare->chart()->summary()->perGeneration[1][2].sd, 0.0);

    // File ▸ Export Video…: the open trial, filmed on a worker thread.
    VideoExportDialog* video = w.openVideoExport(false);
    QVERIFY(video);
    TrialVideoSettings s = video->settings();
    QCOMPARE(s.seconds, 900.0); // MAX_SIM_TIME
    QVERIFY(s.path.endsWith(u"examples/construction/construction-4.mp4"_qs));
    s.seconds = 20;
    s.size = QSize(320, 180);
    s.fps = 5;
    s.speed = 4;
    video->setSettings(s);
    QSignalSpy filmed(video, &VideoExportDialog::finished);
    QVERIFY(video->start());
    QVERIFY(filmed.wait(60000));
    QCOMPARE(filmed.first().at(0).toString(), QString());
    const auto probe = VideoFile::probe(s.path);
    QVERIFY(probe);
    QCOMPARE(probe->frames, 26); // 20 · 5 / 4 + 1
    QCOMPARE(probe->size, QSize(320, 180));
}

/// `--screenshot F --tab compare|heatmap --run DIR` grabs that window, for the docs.
void TestStudioAnalysis::screenshotsOfTheComparisonAndTheHeatMap()
{
    QTemporaryDir root;
    const QString exp = constructionCopy(root);
    const QString log = root.filePath(u"examples/construction/log/construction-4"_qs);
    for (int r = 1; r <= 2; ++r) {
        QDir().mkpath(log + u"/run_000%1/movement"_qs.arg(r));
        QFile results(log + u"/run_000%1/results.csv"_qs.arg(r));
        QVERIFY(results.open(QIODevice::WriteOnly));
        results.write(r == 1 ? "generation,min_fitness,avg_fitness,max_fitness,time\n1,0,10,20,1\n2,5,15,30,1\n"
                             : "generation,min_fitness,avg_fitness,max_fitness,time\n1,0,20,40,1\n2,5,25,50,1\n");
        QFile movement(log + u"/run_000%1/movement/0001_robot1.csv"_qs.arg(r));
        QVERIFY(movement.open(QIODevice::WriteOnly));
        movement.write("time,robot,x,y,heading,behaviour\n0.1,robot1,1.0,1.0,0,wander\n");
    }
    auto studio = [](const QStringList& args) {
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(u"QT_QPA_PLATFORM"_qs, u"offscreen"_qs);
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(BEBAL_BINARY_DIR "/bin/bebal-studio"), args);
        p.waitForFinished(120000);
        return std::pair{p.exitCode(), QString::fromLocal8Bit(p.readAllStandardError())};
    };
    const QString compare = root.filePath(u"compare.png"_qs), heat = root.filePath(u"heat.png"_qs);
    auto [code, err] = studio({u"--screenshot"_qs, compare, u"--tab"_qs, u"compare"_qs, u"--run"_qs, log, u"--sim-seconds"_qs, u"0.5"_qs, exp});
    QVERIFY2(code == 0, qPrintable(err));
    QCOMPARE(QImage(compare).size(), QSize(1100, 640));
    std::tie(code, err) = studio({u"--screenshot"_qs, heat, u"--tab"_qs, u"heatmap"_qs, u"--run"_qs, log + u"/run_0001"_qs,
                                  u"--generation"_qs, u"1"_qs, u"--sim-seconds"_qs, u"0.5"_qs, exp});
    QVERIFY2(code == 0, qPrintable(err));
    QCOMPARE(QImage(heat).size(), QSize(1000, 720));
    std::tie(code, err) = studio({u"--screenshot"_qs, heat, u"--tab"_qs, u"heatmap"_qs, exp});
    QCOMPARE(code, 2);
    QVERIFY2(err.contains(u"--tab heatmap needs --run DIR"_qs), qPrintable(err));
}

QTEST_MAIN(TestStudioAnalysis)
#include "tst_studioanalysis.moc"
