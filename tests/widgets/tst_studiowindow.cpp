// The studio's main window (app/studio/mainwindow) at 1280 × 800: default layout, title, live
// behaviour edits wired to the simulation, and the --tab option.
#include "app/studio/documentcontroller.h"
#include "app/studio/editorpanels.h"
#include "app/studio/liveprogramupdater.h"
#include "app/studio/mainwindow.h"
#include "core/control/registry.h"
#include "widgets/behavioureditor.h"
#include "widgets/behaviouredits.h"
#include "widgets/behaviourpalette.h"
#include "widgets/behaviourtreemodel.h"
#include "widgets/experimentpanel.h"
#include "widgets/experimentsettingsform.h"
#include "widgets/fitnesschart.h"
#include "widgets/logconsole.h"
#include "widgets/worldview.h"

#include <QDockWidget>
#include <QImage>
#include <QProcess>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeWidgetItemIterator>
#include <QUndoStack>

using namespace bebal;

namespace {

constexpr int kWait = 20000; // ms

QString example(const char* path) { return QStringLiteral(BEBAL_SOURCE_DIR "/examples/") + QLatin1String(path); }

QDockWidget* dock(const MainWindow& w, const char* name) { return w.findChild<QDockWidget*>(QLatin1String(name)); }

struct Run {
    int exitCode = -1;
    QString out;
    QString err;
};

Run studio(const QStringList& args)
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(BEBAL_BINARY_DIR "/bin/bebal-studio"), args);
    if (!p.waitForFinished(180000)) {
        p.kill();
        p.waitForFinished();
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromLocal8Bit(p.readAllStandardOutput()),
            QString::fromLocal8Bit(p.readAllStandardError())};
}

} // namespace

class TestStudioWindow : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void defaultLayoutAt1280x800();
    void experimentPanelAt1280x800();
    void paletteNamesAreReadable();
    void titleShowsTheProjectAndItsModifiedState();
    void behaviourEditsReachTheSimulation();
    void xmlTabOption();
    void openBestControllerLoadsBestXmlUndoably();
};

void TestStudioWindow::defaultLayoutAt1280x800()
{
    MainWindow w(Registry::createDefault(), false, false);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.documents()->open(example("construction/construction-4.exp")));
    QCoreApplication::processEvents();
    QCOMPARE(w.size(), QSize(1280, 800));
    const int behaviours = dock(w, "behavioursDock")->width();
    const int robot = dock(w, "robotDock")->width();
    const int log = dock(w, "logDock")->height();
    qInfo("behaviours %d, robot %d, log %d, world %dx%d", behaviours, robot, log, w.worldView()->width(), w.worldView()->height());
    QVERIFY2(behaviours >= 380 && behaviours <= 420, qPrintable(QString::number(behaviours)));
    QVERIFY2(robot >= 290 && robot <= 330, qPrintable(QString::number(robot)));
    QVERIFY2(log >= 100 && log <= 160, qPrintable(QString::number(log)));
    QVERIFY(w.worldView()->width() >= 500);
    QVERIFY(w.worldView()->height() >= 500);

    // Tree above, palette below, both at the dock's width; the tree keeps the larger share.
    BehaviourEditor* editor = w.editors()->behaviourEditor();
    QCOMPARE(editor->splitter()->orientation(), Qt::Vertical);
    QCOMPARE(editor->splitter()->count(), 2);
    QCOMPARE(editor->splitter()->widget(0), editor->tabs());
    const QList<int> sizes = editor->splitter()->sizes();
    QVERIFY2(sizes[0] > sizes[1] && sizes[1] >= 180, qPrintable(QStringLiteral("%1 %2").arg(sizes[0]).arg(sizes[1])));
    QVERIFY(editor->palette()->width() >= behaviours - 30);
    QVERIFY(editor->treeView()->width() >= behaviours - 30);
    // No diagnostics: the list under the tree gives its room to the tree.
    QVERIFY(w.editors()->behaviourModel()->diagnostics().isEmpty());
    QVERIFY(!editor->diagnosticsView()->isVisible());
}

void TestStudioWindow::experimentPanelAt1280x800()
{
    MainWindow w(Registry::createDefault(), false, false);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.documents()->open(example("construction/construction-4.exp")));
    QCoreApplication::processEvents();
    QCOMPARE(w.size(), QSize(1280, 800));
    // Raising the tab by hand, as a click on it does: the dock grows for the chart.
    QDockWidget* experiment = dock(w, "experimentDock");
    experiment->raise();
    auto* panel = w.findChild<ExperimentPanel*>();
    QVERIFY(panel);
    QTRY_VERIFY(panel->height() >= panel->comfortableHeight());
    auto* scroll = panel->findChild<QScrollArea*>(QStringLiteral("experimentScroll"));
    QVERIFY(scroll);
    QCoreApplication::processEvents();
    const FitnessChart* chart = panel->chart();
    qInfo("experiment dock %d px, chart %dx%d, world %dx%d", experiment->height(), chart->width(), chart->height(),
          w.worldView()->width(), w.worldView()->height());
    QVERIFY2(chart->height() >= ExperimentPanel::kMinChartHeight, qPrintable(QString::number(chart->height())));
    QVERIFY(chart->width() >= 400);
    // The panel itself does not scroll: the buttons and the status line are in sight.
    QVERIFY2(scroll->widget()->height() <= scroll->viewport()->height(),
             qPrintable(QStringLiteral("%1 > %2").arg(scroll->widget()->height()).arg(scroll->viewport()->height())));
    auto* start = panel->findChild<QPushButton*>(QStringLiteral("start"));
    QVERIFY(start && start->isVisible());
    // The form scrolls in its own pane, its fields at full width.
    ExperimentSettingsForm* form = panel->settingsForm();
    auto* formArea = qobject_cast<QScrollArea*>(form->parentWidget()->parentWidget());
    QVERIFY(formArea);
    QVERIFY(formArea->viewport()->width() >= form->minimumSizeHint().width());
    QVERIFY(formArea->verticalScrollBar()->maximum() > 0 || form->height() <= formArea->viewport()->height());
    // The world stays usable above.
    QVERIFY(w.worldView()->height() >= 250);
    // Back on the Log, the Experiment tab keeps what it got when raised again.
    dock(w, "logDock")->raise();
    w.showExperimentPanel();
    QCoreApplication::processEvents();
    QVERIFY(chart->height() >= ExperimentPanel::kMinChartHeight);
}

void TestStudioWindow::paletteNamesAreReadable()
{
    MainWindow w(Registry::createDefault(), false, false);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.documents()->open(example("construction/construction-4.exp")));
    QCoreApplication::processEvents();
    BehaviourPalette* palette = w.editors()->behaviourEditor()->palette();
    palette->expandAll();
    QCoreApplication::processEvents();
    const int available = palette->viewport()->width();
    int checked = 0;
    QString widest;
    int widestRight = 0;
    for (QTreeWidgetItemIterator it(palette); *it; ++it) {
        const std::optional<PaletteEntry> entry = BehaviourPalette::entryOf(*it);
        if (!entry || entry->kind == PaletteEntry::Kind::Behaviour)
            continue;
        const QRect rect = palette->visualItemRect(*it);
        const int right = rect.x() + palette->fontMetrics().horizontalAdvance((*it)->text(0)) + 2 * palette->style()->pixelMetric(QStyle::PM_FocusFrameHMargin);
        if (right > widestRight) {
            widestRight = right;
            widest = (*it)->text(0);
        }
        ++checked;
    }
    qInfo("%d entries; widest '%s' ends at %d of %d px", checked, qPrintable(widest), widestRight, available);
    QVERIFY(checked > 60);
    QVERIFY(palette->findEntry(PaletteEntry::Kind::Variable, QStringLiteral("VAR_APPROACH_BLOCK_SPEED_COEF")));
    QVERIFY2(widestRight <= available, qPrintable(widest));
}

void TestStudioWindow::titleShowsTheProjectAndItsModifiedState()
{
    MainWindow w(Registry::createDefault(), false, false);
    QCOMPARE(w.windowTitle(), QStringLiteral("Bebal Studio"));
    QVERIFY(w.documents()->open(example("avoid")));
    QCOMPARE(w.windowTitle(), QStringLiteral("avoid.xml[*] — Bebal Studio")); // Qt shows [*] as '*' when modified
    QVERIFY(!w.isWindowModified());
    BehaviourTreeModel* model = w.editors()->behaviourModel();
    QVERIFY(model->edits().moveBehaviour(2, 0));
    QVERIFY(w.isWindowModified());
    w.documents()->undoStack()->undo();
    QVERIFY(!w.isWindowModified());
    w.documents()->undoStack()->redo();
    QVERIFY(w.isWindowModified());
}

void TestStudioWindow::behaviourEditsReachTheSimulation()
{
    MainWindow w(Registry::createDefault(), false, false);
    QVERIFY(w.documents()->open(example("construction/construction-4.exp")));
    LiveProgramUpdater* updater = w.programUpdater();
    QSignalSpy sent(updater, &LiveProgramUpdater::programSent);
    BehaviourTreeModel* model = w.editors()->behaviourModel();
    model->validateNow();
    QCOMPARE(sent.size(), 0); // the opened program runs already

    QVERIFY(model->edits().moveBehaviour(1, 0));
    QTRY_COMPARE_WITH_TIMEOUT(sent.size(), 1, kWait); // after the model's debounced validation
    QCOMPARE(updater->lastSent()->program->behaviours[0].name, model->document().behaviours[0].name);
    QTRY_VERIFY_WITH_TIMEOUT(w.logConsole()->visibleText().contains(QStringLiteral("the robots run the edited behaviours from 0 s")), kWait);

    // A broken edit: the status bar says so once, and nothing is sent.
    const QModelIndex name = model->index(0, 0);
    const QModelIndex firstValue = model->index(0, 0, model->index(0, 0, name));
    QVERIFY(firstValue.isValid());
    const int warnings = w.logConsole()->count(QtWarningMsg);
    QVERIFY(model->edits().setText(firstValue, QStringLiteral("NO_SUCH_SYMBOL")));
    model->validateNow();
    QCOMPARE(sent.size(), 1);
    QVERIFY(updater->isStale());
    QCOMPARE(w.statusBar()->currentMessage(), QStringLiteral("The behaviours have errors: the simulation keeps running the last valid ones"));
    QCOMPARE(w.logConsole()->count(QtWarningMsg), warnings + 1);
    w.documents()->undoStack()->undo();
    QTRY_VERIFY_WITH_TIMEOUT(!updater->isStale(), kWait);
    QCOMPARE(sent.size(), 1); // back to what runs
}

void TestStudioWindow::openBestControllerLoadsBestXmlUndoably()
{
    MainWindow w(Registry::createDefault(), false, false);
    QVERIFY(w.documents()->open(example("gripper/gripper.exp")));
    const BehaviourDocument saved = *w.documents()->behaviours();
    // A run's best.xml: the same controller with its last behaviour moved first.
    BehaviourDocument evolved = saved;
    QVERIFY(evolved.behaviours.size() > 2);
    evolved.behaviours.move(evolved.behaviours.size() - 1, 0);
    QTemporaryDir run;
    const QString bestXml = run.filePath(QStringLiteral("best.xml"));
    QCOMPARE(evolved.save(bestXml), std::nullopt);
    QVERIFY(w.openBestController(bestXml));
    QCOMPARE(w.documents()->behaviours()->behaviours.first().name, evolved.behaviours.first().name);
    QVERIFY(w.documents()->isDirty());
    QVERIFY(w.logConsole()->visibleText().contains(QStringLiteral("loaded the best controller")));
    w.documents()->undoStack()->undo();
    QCOMPARE(w.documents()->behaviours()->behaviours.first().name, saved.behaviours.first().name);
    // A broken or missing file changes nothing and says why.
    QFile broken(run.filePath(QStringLiteral("broken.xml")));
    QVERIFY(broken.open(QIODevice::WriteOnly));
    broken.write("<bbl><Behaviours>");
    broken.close();
    QVERIFY(!w.openBestController(run.filePath(QStringLiteral("broken.xml"))));
    QVERIFY(!w.openBestController(run.filePath(QStringLiteral("missing.xml"))));
    QCOMPARE(w.documents()->behaviours()->behaviours.first().name, saved.behaviours.first().name);
    QVERIFY(w.logConsole()->visibleText().contains(QStringLiteral("could not load")));
}

void TestStudioWindow::xmlTabOption()
{
    MainWindow w(Registry::createDefault(), false, false);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.documents()->open(example("avoid")));
    QVERIFY(w.showEditorTab(QStringLiteral("xml")));
    QCoreApplication::processEvents();
    QCOMPARE(w.editors()->behaviourEditor()->tabs()->currentIndex(), 1);
    const int wide = dock(w, "behavioursDock")->width();
    QVERIFY2(wide >= MainWindow::kWideEditorWidth - 20 && wide <= MainWindow::kWideEditorWidth + 20, qPrintable(QString::number(wide)));
    QVERIFY(w.showEditorTab(QStringLiteral("Tree")));
    QCOMPARE(w.editors()->behaviourEditor()->tabs()->currentIndex(), 0);
    QVERIFY(w.showEditorTab(QStringLiteral("variables")));
    QVERIFY(!w.showEditorTab(QStringLiteral("graph")));

    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("xml.png"));
    const Run ok = studio({QStringLiteral("--screenshot"), png, QStringLiteral("--tab"), QStringLiteral("xml"), QStringLiteral("--sim-seconds"),
                           QStringLiteral("2"), example("avoid")});
    QVERIFY2(ok.exitCode == 0, qPrintable(ok.err));
    QCOMPARE(QImage(png).size(), QSize(1280, 800));
    const Run bad = studio({QStringLiteral("--tab"), QStringLiteral("graph"), example("avoid")});
    QCOMPARE(bad.exitCode, 2);
    QCOMPARE(bad.err, QStringLiteral("bebal-studio: unknown --tab 'graph' (choose tree, xml, variables, timeline, compare, heatmap)\n"));
}

QTEST_MAIN(TestStudioWindow)
#include "tst_studiowindow.moc"
