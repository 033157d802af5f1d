// The experiment panel (SPEC §11): population model, settings form, and real runs of the
// gripper example driven through the panel, the controller and the evolution host.
#include "app/studio/documentcontroller.h"
#include "app/studio/editorpanels.h"
#include "app/studio/evolutionhost.h"
#include "app/studio/experimentcontroller.h"
#include "app/studio/simulationhost.h"
#include "core/control/registry.h"
#include "core/evolve/checkpoint.h"
#include "core/evolve/geneticoperators.h"
#include "core/formats/varfile.h"
#include "widgets/experimentpanel.h"
#include "widgets/experimentsettingsform.h"
#include "widgets/fitnesschart.h"
#include "widgets/populationmodel.h"
#include "widgets/populationtable.h"
#include "widgets/variabletablemodel.h"

#include <QAbstractItemModelTester>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableView>
#include <QTemporaryDir>
#include <QFileInfo>
#include <QTest>
#include <QTimer>
#include <ctime>
#include <memory>

using namespace bebal;

namespace {

/// Copies examples/<name> into `root` keeping its layout (the worlds' includes are found by
/// name); returns the example folder.
QString copyExample(const QTemporaryDir& root, const QString& name)
{
    QDir(root.path()).mkpath(QStringLiteral("examples/") + name);
    const QDir from(QStringLiteral(BEBAL_SOURCE_DIR "/examples/") + name);
    for (const QString& f : from.entryList(QDir::Files))
        QFile::copy(from.filePath(f), root.filePath(QStringLiteral("examples/%1/%2").arg(name, f)));
    return root.filePath(QStringLiteral("examples/") + name);
}

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// The data rows of a CSV file (header dropped), each split at commas.
QList<QStringList> csvRows(const QString& path)
{
    QList<QStringList> rows;
    const QStringList lines = QString::fromUtf8(readAll(path)).split(u'\n', Qt::SkipEmptyParts);
    for (qsizetype i = 1; i < lines.size(); ++i)
        rows << lines[i].split(u',');
    return rows;
}

Evaluation evaluation(double fitness, double wallMs, bool failed = false)
{
    Evaluation e;
    e.fitness = fitness;
    e.wallMs = wallMs;
    e.simTime = 12.5;
    e.failed = failed;
    e.failure = failed ? QStringLiteral("trial 0: fitness is nan") : QString();
    return e;
}

/// A studio without the main window: documents, editors, simulation, panel, controller.
struct Studio {
    explicit Studio(const QString& expPath)
        : registry(Registry::createDefault()), documents(registry, nullptr, false), editors(new EditorPanels(registry, &documents, &window)),
          panel(new ExperimentPanel(&window)),
          controller(registry, &documents, editors->variableModel(), &simulation, panel, &window, false)
    {
        QObject::connect(&documents, &DocumentController::projectOpened, editors, &EditorPanels::load);
        QObject::connect(controller.host(), &EvolutionHost::finished, &window, [this] { ++finishedCount; });
        QObject::connect(controller.host(), &EvolutionHost::generationStarted, &window,
                         [this](int g, const Population& p) { announced.append({g, p}); });
        QObject::connect(&controller, &ExperimentController::message, &window, [this](QtMsgType, const QString& t) { log << t; });
        opened = documents.open(expPath);
    }
    /// Sets a spin box of the form as the user would.
    void setField(const char* name, int value)
    {
        auto* box = panel->settingsForm()->findChild<QSpinBox*>(QString::fromLatin1(name));
        QVERIFY2(box, name);
        box->setValue(value);
    }
    [[nodiscard]] QPushButton* button(const char* name) const { return panel->findChild<QPushButton*>(QString::fromLatin1(name)); }

    std::shared_ptr<const Registry> registry;
    QWidget window;
    DocumentController documents;
    EditorPanels* editors; ///< owned by the window
    SimulationHost simulation;
    ExperimentPanel* panel;
    ExperimentController controller;
    bool opened = false;
    int finishedCount = 0;
    QList<std::pair<int, Population>> announced;
    QStringList log;
};

} // namespace

class TestExperimentPanel : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void populationModelShowsFinishedIndividuals();
    void populationTableReplaysTheDoubleClickedRow();
    void settingsFormValidatesAndStoresEdits();
    void panelRunsAShortEvolution();
    void stopLeavesACheckpointAndTheGuiResponsive();
    void replayRepeatsTheLoggedTrial();
    void exportsWriteFiles();
    void structureGenesAreColumnsAndReplayed();
};

void TestExperimentPanel::populationModelShowsFinishedIndividuals()
{
    PopulationModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    model.setGeneNames({QStringLiteral("VAR_A"), QStringLiteral("VAR_B")});
    QCOMPARE(model.columnCount(), PopulationModel::FirstGeneColumn + 2);
    QCOMPARE(model.headerData(PopulationModel::FirstGeneColumn + 1, Qt::Horizontal).toString(), QStringLiteral("VAR_B"));
    const Population genomes{{1, 2}, {3, 4}, {5, 6}};
    model.startGeneration(1, genomes); // generations are numbered from 1
    QCOMPARE(model.rowCount(), 0);
    // Individuals arrive in any order; rows stay in individual order.
    QVERIFY(model.addResult(1, 2, evaluation(7.5, 1.25)));
    QVERIFY(model.addResult(1, 0, evaluation(3.0, 2.0, true)));
    QVERIFY(!model.addResult(2, 1, evaluation(1, 1))); // not the announced generation
    QVERIFY(!model.addResult(1, 3, evaluation(1, 1))); // no such individual
    QCOMPARE(model.rowCount(), 2);
    QCOMPARE(model.generation(), 1);
    QCOMPARE(model.index(1, 0).data(Qt::ToolTipRole).toString(),
             QStringLiteral("double-click to replay individual 2 of generation 1 in the world view"));
    QCOMPARE(model.index(0, PopulationModel::IndividualColumn).data().toString(), QStringLiteral("0"));
    QCOMPARE(model.index(0, PopulationModel::FitnessColumn).data().toString(), QStringLiteral("failed"));
    QCOMPARE(model.index(0, PopulationModel::FitnessColumn).data(PopulationModel::SortRole).toDouble(), 0.0);
    QCOMPARE(model.index(0, 0).data(Qt::ToolTipRole).toString(), QStringLiteral("failed: trial 0: fitness is nan (fitness 0)"));
    QCOMPARE(model.index(1, PopulationModel::FitnessColumn).data().toString(), QStringLiteral("7.5"));
    QCOMPARE(model.index(1, PopulationModel::TimeColumn).data().toString(), QStringLiteral("1.3"));
    QCOMPARE(model.index(1, PopulationModel::FirstGeneColumn + 1).data().toString(), QStringLiteral("6"));
    QCOMPARE(model.rowOf(2), 1);
    QCOMPARE(model.rowAt(1)->genes, (Genome{5, 6}));

    // A new generation replaces the rows only when its first individual finishes.
    model.startGeneration(2, {{9, 9}, {8, 8}, {7, 7}});
    QCOMPARE(model.rowCount(), 2);
    QCOMPARE(model.generation(), 1);
    QVERIFY(model.addResult(2, 1, evaluation(4, 1)));
    QCOMPARE(model.rowCount(), 1);
    QCOMPARE(model.generation(), 2);
    QCOMPARE(model.rowAt(0)->genes, (Genome{8, 8}));
    QVERIFY(model.addResult(2, 1, evaluation(5, 1))); // reported again: replaced, not added
    QCOMPARE(model.rowCount(), 1);
    QCOMPARE(model.index(0, PopulationModel::FitnessColumn).data().toString(), QStringLiteral("5"));
    model.clear();
    QCOMPARE(model.rowCount(), 0);
    QCOMPARE(model.generation(), 0);
    QCOMPARE(model.columnCount(), PopulationModel::FirstGeneColumn + 2);
}

void TestExperimentPanel::populationTableReplaysTheDoubleClickedRow()
{
    PopulationModel model;
    PopulationTable table(&model);
    model.setGeneNames({QStringLiteral("VAR_A")});
    QCOMPARE(table.caption(), QStringLiteral("Population: no generation evaluated yet"));
    model.startGeneration(4, {{0.5}, {1.5}, {2.5}});
    model.addResult(4, 0, evaluation(1, 1));
    model.addResult(4, 1, evaluation(30, 1));
    model.addResult(4, 2, evaluation(20, 1));
    QCOMPARE(table.caption(), QStringLiteral("Population of generation 4: 3 individual(s) evaluated"));
    table.view()->sortByColumn(PopulationModel::FitnessColumn, Qt::DescendingOrder);
    QSignalSpy replay(&table, &PopulationTable::replayRequested);
    table.resize(400, 300);
    table.show();
    QVERIFY(QTest::qWaitForWindowExposed(&table));
    // Row 0 of the view is now the fittest: individual 1.
    const QRect cell = table.view()->visualRect(table.view()->model()->index(0, PopulationModel::FitnessColumn));
    QTest::mouseClick(table.view()->viewport(), Qt::LeftButton, {}, cell.center());
    QTest::mouseDClick(table.view()->viewport(), Qt::LeftButton, {}, cell.center());
    QCOMPARE(replay.size(), 1);
    QCOMPARE(replay[0][0].toInt(), 4);
    QCOMPARE(replay[0][1].toInt(), 1);
    QCOMPARE(replay[0][2].value<Genome>(), Genome{1.5});
    QVERIFY(table.replayRow(2));
    QCOMPARE(replay.size(), 2);
    QCOMPARE(replay[1][1].toInt(), 0);
    QVERIFY(!table.replayRow(3));
}

void TestExperimentPanel::settingsFormValidatesAndStoresEdits()
{
    auto exp = ExperimentFile::parse(QStringLiteral(R"(POPULATION_SIZE 6
NUM_ELITE 4
TOURNAMENT_SIZE 5
CROSSOVER_RATE 0.123456
GENES VAR_SPEED
GENE_RANGES 0-1
FITNESS DISTANCE_TRAVELLED
)"), QStringLiteral("t.exp"));
    QVERIFY(exp);
    ExperimentSettingsForm form;
    QSignalSpy edited(&form, &ExperimentSettingsForm::edited);
    form.setExperiment(*exp, {QStringLiteral("VAR_SPEED")});
    QCOMPARE(edited.size(), 0);
    QVERIFY(form.problems().isEmpty());
    auto* population = form.findChild<QSpinBox*>(QStringLiteral("POPULATION_SIZE"));
    auto* elite = form.findChild<QSpinBox*>(QStringLiteral("NUM_ELITE"));
    auto* tournament = form.findChild<QSpinBox*>(QStringLiteral("TOURNAMENT_SIZE"));
    auto* fitness = form.findChild<QLineEdit*>(QStringLiteral("FITNESS"));
    auto* seed = form.findChild<QLineEdit*>(QStringLiteral("SEED"));
    auto* target = form.findChild<QLineEdit*>(QStringLiteral("TARGET_FITNESS"));
    QVERIFY(population && elite && tournament && fitness && seed && target);
    QCOMPARE(elite->maximum(), 5);

    // Shrinking the population clamps the elite (< population) and the tournament (<= population).
    population->setValue(3);
    QCOMPARE(form.experiment().populationSize, 3);
    QCOMPARE(form.experiment().numElite, 2);
    QCOMPARE(form.experiment().tournamentSize, 3);
    // Only the edited keys change: the crossover rate keeps its exact value.
    QCOMPARE(form.experiment().crossoverRate, 0.123456);
    QVERIFY(edited.size() >= 1);

    // A wrong expression is shown under the field and never stored.
    fitness->selectAll();
    QTest::keyClicks(fitness, QStringLiteral("DISTANCE_TRAVELED * 2"));
    QCOMPARE(form.problem(QStringLiteral("FITNESS")),
             QStringLiteral("column 1: unknown variable 'DISTANCE_TRAVELED' (did you mean 'DISTANCE_TRAVELLED'?)"));
    QCOMPARE(form.experiment().fitness, QStringLiteral("DISTANCE_TRAVELLED"));
    auto* error = form.findChild<QLabel*>(QStringLiteral("FITNESS_error"));
    QVERIFY(error && !error->isHidden());
    QCOMPARE(form.problems(), QStringList{QStringLiteral("FITNESS: column 1: unknown variable 'DISTANCE_TRAVELED' (did you mean 'DISTANCE_TRAVELLED'?)")});
    QTest::keyClick(fitness, Qt::Key_Home);
    for (int i = 0; i < 15; ++i)
        QTest::keyClick(fitness, Qt::Key_Right);
    QTest::keyClicks(fitness, QStringLiteral("L"));
    QCOMPARE(fitness->text(), QStringLiteral("DISTANCE_TRAVELLED * 2"));
    QVERIFY(form.problems().isEmpty());
    QVERIFY(error->isHidden());
    QCOMPARE(form.experiment().fitness, QStringLiteral("DISTANCE_TRAVELLED * 2"));
    // Variables count too.
    fitness->selectAll();
    QTest::keyClicks(fitness, QStringLiteral("VAR_SPEED + VAR_SPED"));
    QCOMPARE(form.problem(QStringLiteral("FITNESS")), QStringLiteral("column 13: unknown variable 'VAR_SPED' (did you mean 'VAR_SPEED'?)"));
    // So do a plugin's fitness functions, once the studio has told the form their names.
    fitness->selectAll();
    QTest::keyClicks(fitness, QStringLiteral("NORTHNESS * 100"));
    QCOMPARE(form.problem(QStringLiteral("FITNESS")), QStringLiteral("column 1: unknown variable 'NORTHNESS'"));
    form.setTrialFunctionNames({QStringLiteral("NORTHNESS")});
    QCOMPARE(form.problem(QStringLiteral("FITNESS")), QString());
    QCOMPARE(form.experiment().fitness, QStringLiteral("NORTHNESS * 100"));

    seed->selectAll();
    QTest::keyClicks(seed, QStringLiteral("99999999999999999999"));
    QCOMPARE(form.problem(QStringLiteral("SEED")), QStringLiteral("SEED must be a whole number from 0 to 18446744073709551615"));
    QCOMPARE(form.experiment().seed, quint64(9999999999999999999ULL)); // the last valid text typed, not the 20th digit
    seed->selectAll();
    QTest::keyClicks(seed, QStringLiteral("42"));
    QCOMPARE(form.experiment().seed, quint64(42));
    QCOMPARE(form.problem(QStringLiteral("SEED")), QString());

    QTest::keyClicks(target, QStringLiteral("9x"));
    QCOMPARE(form.problem(QStringLiteral("TARGET_FITNESS")), QStringLiteral("TARGET_FITNESS must be a number such as 95.5, or empty for none"));
    QCOMPARE(form.experiment().targetFitness, std::optional<double>(9)); // "9" was stored, "9x" is not
    QTest::keyClicks(target, QStringLiteral("e"));
    QCOMPARE(form.experiment().targetFitness, std::optional<double>(9));
    target->selectAll();
    QTest::keyClicks(target, QStringLiteral("1e2"));
    QCOMPARE(form.problem(QStringLiteral("TARGET_FITNESS")), QString());
    QCOMPARE(form.experiment().targetFitness, std::optional<double>(100));
    target->selectAll();
    QTest::keyClick(target, Qt::Key_Backspace); // empty: no target
    QVERIFY(!form.experiment().targetFitness);

    // applyTo copies the form's keys only.
    ExperimentFile other;
    other.genes = {QStringLiteral("VAR_X")};
    form.applyTo(other);
    QCOMPARE(other.populationSize, 3);
    QCOMPARE(other.seed, quint64(42));
    QCOMPARE(other.genes, QStringList{QStringLiteral("VAR_X")});
    QCOMPARE(other.crossoverRate, 0.123456);

    // Without an experiment the form is disabled.
    form.setExperiment(std::nullopt, {});
    QVERIFY(!population->isEnabled());
    QVERIFY(form.problems().isEmpty());
}

void TestExperimentPanel::panelRunsAShortEvolution()
{
    QTemporaryDir root;
    const QString folder = copyExample(root, QStringLiteral("gripper"));
    Studio studio(folder + QStringLiteral("/gripper.exp"));
    QVERIFY(studio.opened);
    QVERIFY(studio.button("start")->isEnabled());
    QVERIFY(!studio.button("stop")->isEnabled());
    // Through the form, like a user: the documents' experiment follows (saved with the project).
    studio.setField("GENERATIONS", 3);
    studio.setField("THREADS", 2);
    QCOMPARE(studio.documents.experiment()->generations, 3);
    QVERIFY(studio.documents.isDirty());
    // A gene edit in the variable table must not undo the form's edits.
    QVERIFY(studio.editors->variableModel()->editBound(QStringLiteral("VAR_APPROACH_BLOCK_SPEED_COEF"), VariableTableModel::MaxColumn,
                                                      QStringLiteral("9000")));
    QCOMPARE(studio.documents.experiment()->generations, 3);
    QCOMPARE(studio.documents.experiment()->geneRanges.value(0).max, 9000.0);

    QTest::mouseClick(studio.button("start"), Qt::LeftButton);
    QCOMPARE(studio.panel->runState(), ExperimentPanel::RunState::Running);
    QVERIFY(!studio.button("start")->isEnabled());
    QVERIFY(studio.button("stop")->isEnabled());
    QTRY_COMPARE_WITH_TIMEOUT(studio.finishedCount, 1, 60000);
    QCOMPARE(studio.panel->runState(), ExperimentPanel::RunState::Idle);

    const QString runDir = studio.panel->runDirectory();
    QCOMPARE(QDir(runDir).dirName(), QStringLiteral("run_0001"));
    QCOMPARE(QFileInfo(runDir).absolutePath(), QDir(folder).filePath(QStringLiteral("log/gripper")));
    const QList<QStringList> results = csvRows(runDir + QStringLiteral("/results.csv"));
    QCOMPARE(results.size(), 3);
    FitnessChart* chart = studio.panel->chart();
    QCOMPARE(chart->pointCount(), 3);
    const QList<QPointF> mins = chart->points(FitnessChart::Line::Min);
    const QList<QPointF> avgs = chart->points(FitnessChart::Line::Avg);
    const QList<QPointF> maxs = chart->points(FitnessChart::Line::Max);
    // Generations 1 … 3, as results.csv numbers them, on the chart's x axis.
    for (int g = 0; g < 3; ++g) {
        QCOMPARE(results[g][0].toInt(), g + 1);
        QCOMPARE(mins[g], QPointF(g + 1, results[g][1].toDouble()));
        QCOMPARE(avgs[g], QPointF(g + 1, results[g][2].toDouble()));
        QCOMPARE(maxs[g], QPointF(g + 1, results[g][3].toDouble()));
    }
    // The genes announced before each generation are the ones the engine logged in 0001.gen …
    QCOMPARE(studio.announced.size(), 3);
    for (int g = 0; g < 3; ++g) {
        QCOMPARE(studio.announced[g].first, g + 1);
        const QList<QStringList> gen = csvRows(QStringLiteral("%1/%2.gen").arg(runDir).arg(g + 1, 4, 10, QLatin1Char('0')));
        QCOMPARE(gen.size(), 12);
        for (int i = 0; i < 12; ++i)
            QCOMPARE(studio.announced[g].second[static_cast<size_t>(i)][0], gen[i][3].toDouble());
    }
    // The table shows the last generation with the logged fitness and genes.
    PopulationModel* model = studio.panel->populationModel();
    QCOMPARE(model->generation(), 3);
    QCOMPARE(model->rowCount(), 12);
    QCOMPARE(studio.panel->populationTable()->caption(), QStringLiteral("Population of generation 3: 12 individual(s) evaluated"));
    const QList<QStringList> last = csvRows(runDir + QStringLiteral("/0003.gen"));
    for (int i = 0; i < 12; ++i) {
        QCOMPARE(model->rowAt(i)->individual, i);
        QCOMPARE(model->rowAt(i)->evaluation.fitness, last[i][2].toDouble());
        QCOMPARE(model->rowAt(i)->genes[0], last[i][3].toDouble());
    }
    QCOMPARE(studio.panel->progress(), 1.0);
    QCOMPARE(studio.panel->progressText(), QStringLiteral("generation 3/3 · individual 12/12"));
    const BestIndividual& best = studio.panel->best();
    QVERIFY(best.generation >= 1 && best.generation <= 3);
    QCOMPARE(studio.panel->statusText(), QStringLiteral("finished after 3 generation(s): best fitness %1 (generation %2, individual %3)")
                                             .arg(best.fitness, 0, 'g', 6)
                                             .arg(best.generation)
                                             .arg(best.individual));
    QCOMPARE(csvRows(QStringLiteral("%1/%2.gen").arg(runDir).arg(best.generation, 4, 10, QLatin1Char('0')))[best.individual][2].toDouble(),
             best.fitness);
    QVERIFY(studio.log.contains(QStringLiteral("evolution: generation 3: min %1, avg %2, max %3, %4 s")
                                    .arg(results[2][1], results[2][2], results[2][3])
                                    .arg(results[2][4].toDouble(), 0, 'f', 3)));
    QVERIFY(studio.button("exportBest")->isEnabled());
    QVERIFY(studio.button("start")->isEnabled());

    // Saving the project writes the form's settings and the table's genes into the .exp.
    QVERIFY(studio.documents.save());
    auto saved = ExperimentFile::load(folder + QStringLiteral("/gripper.exp"));
    QVERIFY(saved);
    QCOMPARE(saved->generations, 3);
    QCOMPARE(saved->threads, 2);
    QCOMPARE(saved->geneRanges.value(0), (GeneRange{10, 9000}));
    QCOMPARE(saved->fitness, QStringLiteral("1000000 / (ACTUAL_RUNTIME * 1000)"));
    QVERIFY(QString::fromUtf8(readAll(folder + QStringLiteral("/gripper.exp"))).contains(QStringLiteral("\nGENERATIONS         3\n")));
}

void TestExperimentPanel::stopLeavesACheckpointAndTheGuiResponsive()
{
    QTemporaryDir root;
    const QString folder = copyExample(root, QStringLiteral("gripper"));
    Studio studio(folder + QStringLiteral("/gripper.exp"));
    QVERIFY(studio.opened);
    // Long enough to be stopped in the middle: 20 trials per individual, many generations.
    studio.setField("GENERATIONS", 1000);
    studio.setField("TRIALS", 20);
    studio.setField("THREADS", 2);

    // The GUI thread's responsiveness: the longest gap between ticks of a 5 ms timer, first
    // idle for a second (what the machine gives anyway), then while evolving.
    QElapsedTimer clock;
    qint64 last = 0, maxGap = 0;
    int ticks = 0;
    QTimer beat;
    beat.setInterval(5);
    beat.setTimerType(Qt::PreciseTimer);
    QObject::connect(&beat, &QTimer::timeout, &beat, [&] {
        const qint64 now = clock.nsecsElapsed();
        if (ticks++ > 0)
            maxGap = std::max(maxGap, now - last);
        last = now;
    });
    const auto threadCpuNs = [] {
        timespec t{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
        return qint64(t.tv_sec) * 1000000000 + t.tv_nsec;
    };
    // A real event loop (QTest::qWait sleeps in slices, which would hide or fake gaps).
    QEventLoop loop;
    QTimer deadline;
    deadline.setSingleShot(true);
    QObject::connect(&deadline, &QTimer::timeout, &loop, &QEventLoop::quit);
    clock.start();
    beat.start();
    QTimer::singleShot(1000, &loop, &QEventLoop::quit);
    loop.exec();
    const qint64 idleGap = maxGap;
    const int idleTicks = ticks;
    ticks = 0;
    maxGap = 0;
    const qint64 cpuBefore = threadCpuNs();
    QVERIFY(studio.controller.start());
    clock.start();
    // Evolve for three seconds (and at least three generations), then pause, continue and stop.
    QElapsedTimer stopCall;
    qint64 stopNs = -1;
    QObject::connect(studio.controller.host(), &EvolutionHost::generationDone, &loop, [&] {
        if (stopNs >= 0 || clock.elapsed() < 3000 || studio.panel->chart()->pointCount() < 3)
            return;
        QTest::mouseClick(studio.button("pause"), Qt::LeftButton);
        QCOMPARE(studio.panel->runState(), ExperimentPanel::RunState::Paused);
        QVERIFY(studio.panel->progressText().endsWith(QStringLiteral(" · paused")));
        QTest::mouseClick(studio.button("pause"), Qt::LeftButton);
        QCOMPARE(studio.panel->runState(), ExperimentPanel::RunState::Running);
        stopCall.start();
        QTest::mouseClick(studio.button("stop"), Qt::LeftButton);
        stopNs = stopCall.nsecsElapsed(); // returns at once; the run ends later
        QCOMPARE(studio.panel->runState(), ExperimentPanel::RunState::Stopping);
    });
    QObject::connect(studio.controller.host(), &EvolutionHost::finished, &loop, &QEventLoop::quit);
    deadline.start(60000);
    loop.exec();
    beat.stop();
    QVERIFY(deadline.isActive());
    QCOMPARE(studio.finishedCount, 1);
    QVERIFY(stopNs >= 0);
    const double evolving = clock.nsecsElapsed() / 1e9;
    std::printf("GUI thread while idle: %d ticks of a 5 ms timer in 1.00 s, longest gap %.1f ms\n"
                "GUI thread while evolving (%d generations x 12 individuals x 20 trials, 2 threads): %d ticks in %.2f s, "
                "longest gap %.1f ms, GUI thread busy %.0f%% of the time; stop() returned in %.3f ms\n",
                idleTicks, idleGap / 1e6, studio.panel->chart()->pointCount(), ticks, evolving, maxGap / 1e6,
                100.0 * (threadCpuNs() - cpuBefore) / 1e9 / evolving, stopNs / 1e6);
    std::fflush(stdout);

    const QString runDir = studio.panel->runDirectory();
    auto checkpoint = Checkpoint::load(runDir);
    QVERIFY2(checkpoint, qPrintable(checkpoint.error()));
    const int points = studio.panel->chart()->pointCount();
    QCOMPARE(checkpoint->generation, points); // generations 1 … points
    QVERIFY(checkpoint->generation < 1000);
    QCOMPARE(csvRows(runDir + QStringLiteral("/results.csv")).size(), points);
    QCOMPARE(studio.panel->statusText(),
             QStringLiteral("stopped; the checkpoint holds generation %1 (Resume… continues it): best fitness %2 (generation %3, individual %4)")
                 .arg(checkpoint->generation)
                 .arg(checkpoint->best.fitness, 0, 'g', 6)
                 .arg(checkpoint->best.generation)
                 .arg(checkpoint->best.individual));

    // Resume for two more generations (GENERATIONS may change on resume).
    studio.setField("GENERATIONS", checkpoint->generation + 2);
    const int announcedBefore = static_cast<int>(studio.announced.size());
    QVERIFY(studio.controller.resume(runDir));
    QCOMPARE(studio.panel->chart()->pointCount(), points); // the history, shown at once
    QTRY_COMPARE_WITH_TIMEOUT(studio.finishedCount, 2, 60000);
    QCOMPARE(studio.panel->chart()->pointCount(), points + 2);
    const QList<QStringList> results = csvRows(runDir + QStringLiteral("/results.csv"));
    QCOMPARE(results.size(), points + 2);
    QCOMPARE(studio.panel->chart()->points(FitnessChart::Line::Max).back().y(), results.back()[3].toDouble());
    // The resumed generation's genes were announced as the engine bred them.
    QCOMPARE(studio.announced[announcedBefore].first, points + 1);
    const QList<QStringList> gen = csvRows(QStringLiteral("%1/%2.gen").arg(runDir).arg(points + 1, 4, 10, QLatin1Char('0')));
    QCOMPARE(studio.announced[announcedBefore].second[5][0], gen[5][3].toDouble());
    QVERIFY(studio.panel->statusText().startsWith(QStringLiteral("finished after %1 generation(s)").arg(points + 2)));

    // A changed experiment cannot resume the run.
    studio.setField("POPULATION_SIZE", 10);
    QVERIFY(!studio.controller.resume(runDir));
    QVERIFY2(studio.panel->statusText().contains(QStringLiteral("the experiment changed since the run started (POPULATION_SIZE)")),
             qPrintable(studio.panel->statusText()));
}

void TestExperimentPanel::replayRepeatsTheLoggedTrial()
{
    QTemporaryDir root;
    const QString folder = copyExample(root, QStringLiteral("gripper"));
    Studio studio(folder + QStringLiteral("/gripper.exp"));
    QVERIFY(studio.opened);
    studio.setField("GENERATIONS", 2);
    QVERIFY(!studio.controller.replay(1, 0, {100.0})); // nothing run yet
    QCOMPARE(studio.panel->statusText(), QStringLiteral("nothing to replay: run an evolution first"));
    QVERIFY(studio.controller.start());
    QTRY_COMPARE_WITH_TIMEOUT(studio.finishedCount, 1, 60000);

    std::vector<Snapshot> frames;
    QObject::connect(studio.simulation.session(), &LiveSession::snapshotReady, &studio.window,
                     [&](const Snapshot& s) { frames.push_back(s); });
    PopulationModel* model = studio.panel->populationModel();
    const PopulationModel::Row row = *model->rowAt(7);
    QSignalSpy replay(studio.panel, &ExperimentPanel::replayRequested);
    QVERIFY(studio.panel->populationTable()->replayRow(7));
    QCOMPARE(replay.size(), 1);
    // The table shows generation 2, the last of the run: the one the replay names.
    QCOMPARE(model->generation(), 2);
    QCOMPARE(studio.panel->statusText(), QStringLiteral("replaying generation 2, individual 7 (trial seed %1) in the world view")
                                             .arg(trialSeed(1, 2, 7, 0)));

    // The live session runs exactly the logged trial: same setup, variables and seed.
    auto run = studio.controller.host()->replayRun(2, 7, row.genes);
    QVERIFY(run);
    QCOMPARE(run->seed, trialSeed(1, 2, 7, 0));
    QCOMPARE(run->movementFolder, studio.panel->runDirectory() + QStringLiteral("/movement"));
    QCOMPARE(run->movementFileName(QStringLiteral("robot1")), QStringLiteral("0002_007_robot1.csv"));
    QCOMPARE(run->setup, studio.controller.host()->experiment()->run.setup);
    auto evaluator = TrialEvaluator::create(*studio.controller.host()->experiment());
    QVERIFY(evaluator);
    QCOMPARE(run->variables, (*evaluator)->variablesFor(row.genes));
    QCOMPARE((*evaluator)->evaluate(row.genes, run->seed).fitness, row.evaluation.fitness);
    // … and it plays: frames of the replayed trial arrive.
    QTRY_VERIFY_WITH_TIMEOUT(!frames.empty() && frames.back().time > 0, 10000);
}

void TestExperimentPanel::exportsWriteFiles()
{
    QTemporaryDir root;
    const QString folder = copyExample(root, QStringLiteral("gripper"));
    Studio studio(folder + QStringLiteral("/gripper.exp"));
    QVERIFY(studio.opened);
    QCOMPARE(*studio.panel->exportBestVar(root.filePath(QStringLiteral("x.var"))),
             QStringLiteral("no generation has been evaluated yet: start a run first"));
    // Three generations for this run only (as --evolve-generations does): the document keeps 50.
    QVERIFY(studio.controller.startGenerations(3));
    QTRY_COMPARE_WITH_TIMEOUT(studio.finishedCount, 1, 60000);
    QCOMPARE(studio.documents.experiment()->generations, 50);
    QVERIFY(!studio.documents.isDirty());

    FitnessChart* chart = studio.panel->chart();
    QCOMPARE(chart->pointCount(), 3);
    const QString png = root.filePath(QStringLiteral("out/chart.png"));
    QDir().mkpath(root.filePath(QStringLiteral("out")));
    QCOMPARE(chart->exportPng(png), std::nullopt);
    QImage image(png);
    QCOMPARE(image.size(), FitnessChart::kExportSize);
    // Not a blank image: the lines are drawn.
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 3)
        for (int x = 0; x < image.width(); x += 3)
            colours.insert(image.pixel(x, y));
    QVERIFY2(colours.size() > 10, qPrintable(QString::number(colours.size())));
    const QString svg = root.filePath(QStringLiteral("out/chart.svg"));
    QCOMPARE(chart->exportTo(svg), std::nullopt);
    const QByteArray svgText = readAll(svg);
    QVERIFY(svgText.size() > 1000);
    QVERIFY(svgText.contains("<svg"));
    QVERIFY(svgText.contains("<title>Fitness per generation</title>"));
    QCOMPARE(*chart->exportPng(root.filePath(QStringLiteral("missing/dir/chart.png"))),
             QStringLiteral("cannot write '%1': No such file or directory").arg(root.filePath(QStringLiteral("missing/dir/chart.png"))));

    const QString best = root.filePath(QStringLiteral("out/best.var"));
    QCOMPARE(studio.panel->exportBestVar(best), std::nullopt);
    auto vars = VarFile::load(best);
    QVERIFY(vars);
    QCOMPARE(vars->value(QStringLiteral("VAR_APPROACH_BLOCK_SPEED_COEF")), std::optional<double>(studio.panel->best().genes[0]));
    QCOMPARE(vars->names(), VarFile::load(folder + QStringLiteral("/gripper.var"))->names());
    // The same as the engine's own best.var.
    QCOMPARE(*vars, *VarFile::load(studio.panel->runDirectory() + QStringLiteral("/best.var")));
    const QString csv = root.filePath(QStringLiteral("out/results.csv"));
    QCOMPARE(studio.panel->exportResultsCsv(csv), std::nullopt);
    QCOMPARE(readAll(csv), readAll(studio.panel->runDirectory() + QStringLiteral("/results.csv")));
}

void TestExperimentPanel::structureGenesAreColumnsAndReplayed()
{
    QTemporaryDir root;
    const QString folder = copyExample(root, QStringLiteral("gripper"));
    QFile exp(folder + QStringLiteral("/gripper.exp"));
    QVERIFY(exp.open(QIODevice::Append));
    exp.write("ORDER_GENES approach_block:avoid_left:wander\n");
    exp.close();
    Studio studio(folder + QStringLiteral("/gripper.exp"));
    QVERIFY(studio.opened);
    QVERIFY(studio.controller.startGenerations(1));
    QTRY_COMPARE_WITH_TIMEOUT(studio.finishedCount, 1, 60000);
    PopulationModel* model = studio.panel->populationModel();
    QCOMPARE(model->geneNames(), (QStringList{u"VAR_APPROACH_BLOCK_SPEED_COEF"_qs, u"rank:approach_block"_qs, u"rank:avoid_left"_qs, u"rank:wander"_qs}));
    QCOMPARE(model->headerData(model->firstPartColumn() - 1, Qt::Horizontal).toString(), u"rank:wander"_qs);
    // the replay runs each individual's own structure, as the evolution evaluated it
    const PopulationModel::Row row = *model->rowAt(3);
    QCOMPARE(row.genes.size(), std::size_t(4));
    auto run = studio.controller.host()->replayRun(1, 3, row.genes);
    QVERIFY(run);
    auto evaluator = TrialEvaluator::create(*studio.controller.host()->experiment());
    QVERIFY(evaluator);
    QCOMPARE(run->setup->program->candidates, (*evaluator)->setupFor(row.genes)->program->candidates);
    QCOMPARE((*evaluator)->evaluate(row.genes, run->seed).fitness, row.evaluation.fitness);
    // Open Best Controller asks for the run's best.xml (the structure run wrote it)
    auto* openBest = studio.panel->findChild<QPushButton*>(QStringLiteral("openBest"));
    QVERIFY(openBest && openBest->isEnabled());
    QSignalSpy asked(studio.panel, &ExperimentPanel::openBestControllerRequested);
    openBest->click();
    QCOMPARE(asked.size(), 1);
    QCOMPARE(asked.first().first().toString(), studio.panel->runDirectory() + QStringLiteral("/best.xml"));
    QVERIFY(QFileInfo::exists(asked.first().first().toString()));
    // best.var gets the numeric gene only
    const QString best = root.filePath(QStringLiteral("best.var"));
    QCOMPARE(studio.panel->exportBestVar(best), std::nullopt);
    QCOMPARE(VarFile::load(best)->names(), VarFile::load(folder + QStringLiteral("/gripper.var"))->names());
}

QTEST_MAIN(TestExperimentPanel)
#include "tst_experimentpanel.moc"
