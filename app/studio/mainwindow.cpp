#include "app/studio/mainwindow.h"

#include "widgets/comparisondialog.h"
#include "widgets/heatmapdialog.h"
#include "widgets/heatmapview.h"
#include "widgets/variabletablemodel.h"
#include "widgets/videoexportdialog.h"

#include "app/studio/documentcontroller.h"
#include "app/studio/editorpanels.h"
#include "core/formats/textio.h"
#include "app/studio/evolutionhost.h"
#include "app/studio/experimentcontroller.h"
#include "app/studio/liveprogramupdater.h"
#include "app/studio/simulationhost.h"
#include "core/control/program.h"
#include "core/control/threadhandoff.h"
#include "core/formats/behaviourdocument.h"
#include "widgets/behavioureditor.h"
#include "widgets/behaviouredits.h"
#include "widgets/breakpointpanel.h"
#include "widgets/behaviourtreemodel.h"
#include "widgets/experimentpanel.h"
#include "widgets/logconsole.h"
#include "widgets/newcontrollerdialog.h"
#include "widgets/newexperimentwizard.h"
#include "widgets/pluginsdialog.h"
#include "widgets/projectdock.h"
#include "widgets/robotinspector.h"
#include "widgets/simcontrols.h"
#include "widgets/timelinepanel.h"
#include "widgets/timelineview.h"
#include "widgets/trialstatus.h"
#include "widgets/variabletable.h"
#include "widgets/watchpanel.h"
#include "widgets/worldview.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QStyle>
#include <QTabBar>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <algorithm>

namespace bebal {

namespace {

QAction* makeAction(QObject* parent, const QString& text, const QString& icon, const QKeySequence& key, const QString& tip)
{
    auto* a = new QAction(icon.isEmpty() ? QIcon() : QIcon(icon), text, parent);
    a->setShortcut(key);
    a->setToolTip(key.isEmpty() ? tip : QStringLiteral("%1 (%2)").arg(tip, key.toString(QKeySequence::NativeText)));
    a->setStatusTip(tip);
    return a;
}

/// The Open dialog's file name filter (QObject's translation context, as before it moved here).
QString projectFileFilter()
{
    return QObject::tr("Bebal projects (*.exp *.xml *.var *.world *.cfg);;Experiments (*.exp);;Behaviours (*.xml);;"
                       "Variables (*.var);;Stage worlds (*.world);;Player configs (*.cfg);;All files (*)");
}

} // namespace

MainWindow::MainWindow(std::shared_ptr<const Registry> registry, bool persistent, bool interactive, QWidget* parent)
    : QMainWindow(parent), m_persistent(persistent), m_interactive(interactive)
{
    setObjectName(QStringLiteral("mainWindow"));
    m_registry = registry;
    m_documents = new DocumentController(registry, this, persistent, this);
    m_simulation = new SimulationHost(this);
    m_editors = new EditorPanels(registry, m_documents, this);
    // After the editors: the controller's handler of variable-table changes must run after theirs.
    m_experimentPanel = new ExperimentPanel(this);
    m_experiments = new ExperimentController(registry, m_documents, m_editors->variableModel(), m_simulation, m_experimentPanel, this,
                                             interactive, this);
    m_programUpdater = new LiveProgramUpdater(std::move(registry), m_editors->behaviourModel(), m_simulation->session(), this);
    m_view = new WorldView(this);
    setCentralWidget(m_view);
    m_simControls = new SimControls(this);
    createActions();
    createDocks();
    createMenus();
    wire();
    if (m_interactive)
        installPrompts();
    if (m_persistent)
        restoreSettings();
    else
        resize(1280, 800);
    updateTitle();
    m_view->setFocus();
}

MainWindow::~MainWindow() = default;

void MainWindow::createActions()
{
    m_newControllerAction = makeAction(this, tr("New &Controller…"), QString(), QKeySequence::New,
                                       tr("Start a new controller from a template for the open world (or for a world you choose)"));
    m_newExperimentAction = makeAction(this, tr("New &Experiment…"), QString(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N),
                                       tr("Write a new experiment folder for a world: robots, starter controller and GA settings"));
    m_openAction = makeAction(this, tr("&Open…"), QStringLiteral(":/icons/open.svg"), QKeySequence::Open,
                              tr("Open an experiment (.exp) or any of its files (.xml, .var, .world, .cfg)"));
    m_openFolderAction = makeAction(this, tr("Open &Folder…"), QString(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O),
                                    tr("Open an experiment folder"));
    m_reloadAction = makeAction(this, tr("&Reload from Disk"), QString(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R),
                                tr("Open the project's files again"));
    m_saveAction = makeAction(this, tr("&Save"), QStringLiteral(":/icons/save.svg"), QKeySequence::Save,
                              tr("Save the changed behaviours, variables, experiment and world poses"));
    m_saveAsAction = makeAction(this, tr("Save &As…"), QString(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S),
                                tr("Save the behaviours, variables and experiment under a new name"));
    m_closeAction = makeAction(this, tr("&Close Project"), QString(), QKeySequence(Qt::CTRL | Qt::Key_W), tr("Close the project"));
    m_quitAction = makeAction(this, tr("&Quit"), QString(), QKeySequence(Qt::CTRL | Qt::Key_Q), tr("Quit Bebal Studio"));
    m_undoAction = m_documents->undoStack()->createUndoAction(this, tr("&Undo"));
    m_undoAction->setIcon(QIcon(QStringLiteral(":/icons/undo.svg")));
    m_undoAction->setShortcut(QKeySequence::Undo);
    m_redoAction = m_documents->undoStack()->createRedoAction(this, tr("&Redo"));
    m_redoAction->setIcon(QIcon(QStringLiteral(":/icons/redo.svg")));
    m_redoAction->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
    m_shortcutsAction = makeAction(this, tr("&Keyboard Shortcuts"), QString(), QKeySequence(Qt::Key_F1), tr("List the keyboard shortcuts"));
    m_aboutAction = makeAction(this, tr("&About Bebal Studio"), QString(), QKeySequence(), tr("Version and licence"));
    m_pluginsAction = makeAction(this, tr("&Plugins…"), QString(), QKeySequence(), tr("The plugins the studio loads at start-up"));
    m_aboutQtAction = makeAction(this, tr("About &Qt"), QString(), QKeySequence(), tr("The Qt version in use"));
    for (QAction* a : {m_newControllerAction, m_newExperimentAction, m_openAction, m_openFolderAction, m_reloadAction, m_saveAction, m_saveAsAction, m_closeAction, m_quitAction,
                       m_undoAction, m_redoAction, m_shortcutsAction})
        addAction(a);
    // Space plays and pauses while the world view has focus (editors keep their spaces).
    auto* space = new QAction(tr("Play/Pause"), m_view);
    space->setShortcut(QKeySequence(Qt::Key_Space));
    space->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    m_view->addAction(space);
    connect(space, &QAction::triggered, m_simControls->playAction(), &QAction::trigger);
}

void MainWindow::createDocks()
{
    auto dock = [this](const QString& title, const QString& name, QWidget* content, Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(content);
        addDockWidget(area, d);
        return d;
    };
    m_inspector = new RobotInspector(this);
    m_log = new LogConsole(this);
    QDockWidget* behaviours = dock(tr("Behaviours"), QStringLiteral("behavioursDock"), m_editors->behaviourEditor(), Qt::LeftDockWidgetArea);
    QDockWidget* variables = dock(tr("Variables"), QStringLiteral("variablesDock"), m_editors->variableTable(), Qt::LeftDockWidgetArea);
    tabifyDockWidget(behaviours, variables);
    m_project = new ProjectDock(this);
    m_projectDock = dock(tr("Project"), QStringLiteral("projectDock"), m_project, Qt::LeftDockWidgetArea);
    tabifyDockWidget(variables, m_projectDock);
    behaviours->raise();
    m_behavioursDock = behaviours;
    m_variablesDock = variables;
    QDockWidget* robot = dock(tr("Robot"), QStringLiteral("robotDock"), m_inspector, Qt::RightDockWidgetArea);
    QDockWidget* log = dock(tr("Log"), QStringLiteral("logDock"), m_log, Qt::BottomDockWidgetArea);
    m_experimentDock = dock(tr("Experiment"), QStringLiteral("experimentDock"), m_experimentPanel, Qt::BottomDockWidgetArea);
    tabifyDockWidget(log, m_experimentDock);
    // Raising the Experiment tab (by hand or by a run) makes the dock tall enough for its chart.
    connect(m_experimentDock, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        if (visible)
            QTimer::singleShot(0, this, [this] {
                if (m_experimentDock->isVisible() && m_experimentPanel->height() < m_experimentPanel->comfortableHeight())
                    resizeDocks({m_experimentDock}, {experimentDockHeight()}, Qt::Vertical);
            });
    });
    m_timeline = new TimelinePanel(this);
    m_timelineDock = dock(tr("Timeline"), QStringLiteral("timelineDock"), m_timeline, Qt::BottomDockWidgetArea);
    tabifyDockWidget(m_experimentDock, m_timelineDock);
    m_breakpoints = new BreakpointPanel(this);
    m_breakpointsDock = dock(tr("Breakpoints"), QStringLiteral("breakpointsDock"), m_breakpoints, Qt::BottomDockWidgetArea);
    tabifyDockWidget(m_timelineDock, m_breakpointsDock);
    m_watches = new WatchPanel(this);
    QDockWidget* watches = dock(tr("Watches"), QStringLiteral("watchesDock"), m_watches, Qt::BottomDockWidgetArea);
    tabifyDockWidget(m_breakpointsDock, watches);
    log->raise();
    // At 1280 × 800: the editor's tree and palette wide enough for the longest symbol names, the
    // inspector's pose on one line, about 570 × 600 px for the world and four log lines.
    resizeDocks({behaviours, robot}, {kBehavioursDockWidth, kRobotDockWidth}, Qt::Horizontal);
    resizeDocks({log}, {kLogDockHeight}, Qt::Vertical);

    auto* files = addToolBar(tr("File"));
    files->setObjectName(QStringLiteral("fileToolBar"));
    files->addActions({m_openAction, m_saveAction});
    files->addSeparator();
    files->addActions({m_undoAction, m_redoAction});
    addToolBar(m_simControls);
    auto* view = addToolBar(tr("View"));
    view->setObjectName(QStringLiteral("viewToolBar"));
    view->addActions({m_view->zoomInAction(), m_view->zoomOutAction(), m_view->fitAction()});
    view->addSeparator();
    view->addActions({m_view->trailsAction(), m_view->raysAction(), m_view->followAction()});
    for (QToolBar* bar : {files, static_cast<QToolBar*>(m_simControls), view})
        bar->setIconSize(QSize(20, 20));

    m_cursorLabel = new QLabel(this);
    m_cursorLabel->setMinimumWidth(fontMetrics().horizontalAdvance(QStringLiteral("x -000.00 m  y -000.00 m")));
    m_trialStatus = new TrialStatus(this);
    statusBar()->addPermanentWidget(m_trialStatus);
    statusBar()->addPermanentWidget(m_cursorLabel);
}

void MainWindow::createMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addActions({m_newControllerAction, m_newExperimentAction});
    file->addSeparator();
    file->addActions({m_openAction, m_openFolderAction});
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    file->addAction(m_reloadAction);
    file->addSeparator();
    file->addActions({m_saveAction, m_saveAsAction});
    file->addSeparator();
    createAnalysisMenu(file);
    file->addActions({m_closeAction, m_quitAction});
    rebuildRecentMenu();

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->addActions({m_undoAction, m_redoAction});
    edit->addSeparator();
    edit->addActions(m_editors->behaviourEditor()->editActions());
    edit->addSeparator();
    edit->addMenu(tr("P&references"))->addAction(m_pluginsAction);

    m_viewMenu = menuBar()->addMenu(tr("&View"));
    m_viewMenu->addActions({m_view->zoomInAction(), m_view->zoomOutAction(), m_view->fitAction()});
    m_viewMenu->addSeparator();
    m_viewMenu->addActions({m_view->trailsAction(), m_view->raysAction(), m_view->followAction()});
    m_viewMenu->addSeparator();
    for (QDockWidget* d : findChildren<QDockWidget*>())
        m_viewMenu->addAction(d->toggleViewAction());

    QMenu* sim = menuBar()->addMenu(tr("&Simulation"));
    sim->addActions({m_simControls->playAction(), m_simControls->stepAction(), m_simControls->resetAction()});
    sim->addSeparator();
    sim->addActions({m_simControls->fasterAction(), m_simControls->slowerAction()});
    addActions({m_simControls->fasterAction(), m_simControls->slowerAction()});

    menuBar()->addMenu(m_analysisMenu);
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addActions({m_shortcutsAction, m_aboutAction, m_aboutQtAction});
}

void MainWindow::wire()
{
    LiveSession* session = m_simulation->session();
    // Frames from the simulation thread (queued: the session lives there).
    connect(session, &LiveSession::snapshotReady, m_view, &WorldView::setSnapshot);
    connect(session, &LiveSession::snapshotReady, m_inspector, &RobotInspector::setSnapshot);
    connect(session, &LiveSession::snapshotReady, m_simControls, &SimControls::setSnapshot);
    connect(session, &LiveSession::message, m_log, &LogConsole::append);
    // The trial's metrics and behaviour record, with every frame.
    TimelineView* timeline = m_timeline->view();
    // One queued copy of each trace (a swarm's timeline delta can be long), handed to all four here.
    connect(session, &LiveSession::traceReady, this, [this, timeline](const LiveTrace& trace) {
        m_trialStatus->setTrace(trace);
        m_inspector->setTrace(trace);
        timeline->setTrace(trace);
        m_watches->setTrace(trace);
    });
    connect(session, &LiveSession::snapshotReady, timeline, &TimelineView::setSnapshot);
    connect(session, &LiveSession::snapshotReady, m_watches, &WatchPanel::setSnapshot);
    connect(timeline, &TimelineView::seekRequested, session, &LiveSession::seek);
    connect(timeline, &TimelineView::robotChosen, this, &MainWindow::selectRobot);
    connect(m_breakpoints, &BreakpointPanel::breakpointsChanged, this, [session](const QList<Breakpoint>& list) {
        postTo(session, [session, list] { session->setBreakpoints(list); });
    });
    connect(session, &LiveSession::breakpointHit, m_breakpoints, &BreakpointPanel::showHit);
    connect(session, &LiveSession::breakpointHit, this, [this](const BreakpointHit& hit) {
        statusBar()->showMessage(m_breakpoints->hitText(), 8000);
        m_log->append(QtInfoMsg, m_breakpoints->hitText());
        onBreakpointHit(hit.robot);
    });
    connect(m_programUpdater, &LiveProgramUpdater::programSent, this,
            [this] { setBehaviourContext(m_editors->behaviourModel()->document()); });
    connect(session, &LiveSession::bodyMoved, m_documents, &DocumentController::recordMovedBody);
    connect(m_editors, &EditorPanels::variableEdited, session, &LiveSession::setVariable); // live, SPEC §11
    connect(m_editors, &EditorPanels::statusMessage, this, [this](const QString& m) { statusBar()->showMessage(m, 5000); });
    connect(session, &LiveSession::trialOver, this,
            [this](double t) { statusBar()->showMessage(tr("The trial is over at %1 s (reset to run it again)").arg(t), 8000); });

    // Requests to the simulation thread.
    connect(m_simControls, &SimControls::playRequested, session, &LiveSession::play);
    connect(m_simControls, &SimControls::pauseRequested, session, &LiveSession::pause);
    connect(m_simControls, &SimControls::stepRequested, session, &LiveSession::stepOnce);
    connect(m_simControls, &SimControls::resetRequested, session, &LiveSession::reset);
    connect(m_simControls, &SimControls::speedChanged, session, &LiveSession::setSpeed);
    connect(m_view, &WorldView::moveRequested, session, &LiveSession::moveBody);
    connect(m_view, &WorldView::raysVisibleChanged, session, &LiveSession::setRaysEnabled);
    // Painted frames pace the session's frames: a busy view never queues stale snapshots.
    connect(m_view, &WorldView::framePainted, session, &LiveSession::framePainted);
    connect(m_view, &WorldView::robotSelected, session, &LiveSession::selectRobot);
    connect(m_view, &WorldView::robotSelected, m_inspector, &RobotInspector::setRobot);
    connect(m_view, &WorldView::robotSelected, timeline, &TimelineView::setSelectedRobot);
    connect(m_view, &WorldView::robotSelected, m_watches, &WatchPanel::setRobot);
    connect(m_inspector, &RobotInspector::robotChosen, m_watches, &WatchPanel::setRobot);
    connect(m_inspector, &RobotInspector::robotChosen, timeline, &TimelineView::setSelectedRobot);
    connect(m_inspector, &RobotInspector::robotChosen, session, &LiveSession::selectRobot);
    connect(m_inspector, &RobotInspector::robotChosen, m_view, &WorldView::setSelectedRobot);
    connect(m_view, &WorldView::cursorMoved, this,
            [this](QPointF p) { m_cursorLabel->setText(tr("x %1 m  y %2 m").arg(p.x(), 0, 'f', 2).arg(p.y(), 0, 'f', 2)); });

    // Behaviour edits reach the running simulation once they validate (SPEC §11).
    connect(m_programUpdater, &LiveProgramUpdater::message, m_log, &LogConsole::append);
    connect(m_programUpdater, &LiveProgramUpdater::statusMessage, this, [this](const QString& m) { statusBar()->showMessage(m, 6000); });

    // Evolution (SPEC §11 experiment panel): progress and outcomes to the log and status bar.
    connect(m_experiments, &ExperimentController::message, m_log, &LogConsole::append);
    connect(m_experiments, &ExperimentController::statusMessage, this, [this](const QString& m) { statusBar()->showMessage(m, 6000); });
    connect(m_experiments->host(), &EvolutionHost::runStarted, this, &MainWindow::showExperimentPanel);

    // Documents. The updater learns the project before the editors load (and validate) it.
    connect(m_documents, &DocumentController::projectOpened, m_programUpdater, &LiveProgramUpdater::setProject);
    connect(m_documents, &DocumentController::projectOpened, m_editors, &EditorPanels::load);
    connect(m_documents, &DocumentController::projectOpened, this, &MainWindow::onProjectOpened);
    connect(m_documents, &DocumentController::projectClosed, this, [this] {
        m_project->clear();
        m_programUpdater->clear();
        m_simulation->unload();
        m_simControls->setSessionLoaded(false);
        m_trialStatus->clear();
        m_breakpoints->clearContext();
        m_watches->clearContext();
        updateTitle();
    });
    connect(m_documents, &DocumentController::openFailed, this, &MainWindow::onOpenFailed);
    connect(m_documents, &DocumentController::saveFailed, this, [this](const QString& message) {
        m_log->append(QtCriticalMsg, message);
        if (m_interactive)
            QMessageBox::critical(this, tr("Could not save"), message);
    });
    connect(m_documents, &DocumentController::saved, this, [this](const QStringList& files) {
        for (const QString& f : files)
            m_log->append(QtInfoMsg, tr("saved %1").arg(f));
        statusBar()->showMessage(files.isEmpty() ? tr("Nothing to save") : tr("Saved %n file(s)", nullptr, int(files.size())), 4000);
    });
    // The title with it: the first change may come before the title names the project.
    connect(m_documents, &DocumentController::dirtyChanged, this, &MainWindow::updateTitle);
    connect(m_documents, &DocumentController::recentFilesChanged, this, &MainWindow::rebuildRecentMenu);
    connect(m_documents, &DocumentController::notice, m_log, &LogConsole::append);

    connect(m_project, &ProjectDock::openRequested, m_documents, &DocumentController::open);

    // Actions.
    connect(m_newControllerAction, &QAction::triggered, this, &MainWindow::newControllerDialog);
    connect(m_newExperimentAction, &QAction::triggered, this, &MainWindow::newExperimentWizard);
    connect(m_openAction, &QAction::triggered, this, &MainWindow::openDialog);
    connect(m_openFolderAction, &QAction::triggered, this, &MainWindow::openFolderDialog);
    connect(m_reloadAction, &QAction::triggered, m_documents, &DocumentController::reload);
    connect(m_saveAction, &QAction::triggered, this, [this] {
        m_editors->commitPendingEdits();
        m_documents->save();
    });
    connect(m_saveAsAction, &QAction::triggered, this, &MainWindow::saveAsDialog);
    connect(m_closeAction, &QAction::triggered, m_documents, &DocumentController::close);
    connect(m_quitAction, &QAction::triggered, this, &QWidget::close);
    connect(m_shortcutsAction, &QAction::triggered, this, &MainWindow::showShortcuts);
    connect(m_aboutAction, &QAction::triggered, this, &MainWindow::showAbout);
    connect(m_pluginsAction, &QAction::triggered, this, [this] { openPluginsDialog(); });
    connect(m_aboutQtAction, &QAction::triggered, qApp, &QApplication::aboutQt);
    for (QAction* a : {m_reloadAction, m_saveAction, m_saveAsAction, m_closeAction})
        a->setEnabled(false);
}

void MainWindow::onProjectOpened(const Project& project)
{
    m_log->append(QtInfoMsg, tr("opened %1").arg(m_documents->openedPath()));
    m_log->appendDiagnostics(project.notices);
    m_simulation->load(project);
    m_simControls->setSessionLoaded(true);
    // Inspect the first controlled robot (or none) from the start.
    const auto& controlled = project.run.setup->robotOfController;
    const int first = controlled.empty() ? -1 : controlled.front();
    m_view->setSelectedRobot(first);
    m_inspector->setRobot(first);
    m_timeline->view()->setSelectedRobot(first);
    m_breakpoints->setContext({}, project.run.setup->program->variableNames, *project.run.setup->scene, controlled);
    setBehaviourContext(project.run.document);
    m_watches->setContext(project.run.setup->scene, project.run.setup->program->variableNames, SimulationHost::compileFitness(project) != nullptr);
    m_watches->setRobot(first);
    postTo(m_simulation->session(), [s = m_simulation->session(), list = m_breakpoints->breakpoints()] { s->setBreakpoints(list); });
    postTo(m_simulation->session(), [s = m_simulation->session(), first, rays = m_view->raysVisible(), speed = m_simControls->speed()] {
        s->setRaysEnabled(rays);
        s->setSpeed(speed);
        s->selectRobot(first);
    });
    for (QAction* a : {m_reloadAction, m_saveAction, m_saveAsAction, m_closeAction})
        a->setEnabled(true);
    const ProjectFiles& f = project.files;
    m_project->setProject(f.folder, {f.experiment, f.behaviours, f.variables, f.world, f.playerConfig});
    updateTitle();
    statusBar()->showMessage(tr("Opened %1").arg(QFileInfo(m_documents->openedPath()).fileName()), 4000);
}

void MainWindow::onOpenFailed(const QString& path, const Diagnostics& diagnostics)
{
    m_log->append(QtCriticalMsg, tr("could not open %1:").arg(path));
    m_log->appendDiagnostics(diagnostics);
    if (!m_interactive)
        return;
    QStringList lines;
    for (const Diagnostic& d : diagnostics)
        lines << d.toString();
    QMessageBox box(QMessageBox::Critical, tr("Could not open"), tr("%1 could not be opened; nothing was changed.").arg(QFileInfo(path).fileName()),
                    QMessageBox::Ok, this);
    const QStringList head = lines.mid(0, 8);
    box.setInformativeText(head.join(u'\n') + (lines.size() > head.size() ? tr("\n… and %1 more").arg(lines.size() - head.size()) : QString()));
    box.setDetailedText(lines.join(u'\n'));
    box.exec();
}

void MainWindow::offerRestartWithPlugins(const QString& path, const QStringList& missing)
{
    QStringList names, absent;
    for (const QString& file : missing) {
        names << QDir::toNativeSeparators(file);
        if (!QFileInfo(file).isFile())
            absent << QDir::toNativeSeparators(file);
    }
    m_log->append(QtWarningMsg, tr("%1 needs plugins the studio has not loaded: %2").arg(QFileInfo(path).fileName(), names.join(QStringLiteral(", "))));
    if (!absent.isEmpty()) {
        QMessageBox::warning(this, tr("Plugins missing"),
                             tr("%1 names plugins in its PLUGINS line that do not exist:\n%2\n\nBuild them first (docs/extending.md); "
                                "nothing was opened.")
                                 .arg(QFileInfo(path).fileName(), absent.join(u'\n')));
        return;
    }
    QMessageBox box(QMessageBox::Question, tr("Load plugins"),
                    tr("%1 needs plugins the studio has not loaded:\n%2").arg(QFileInfo(path).fileName(), names.join(u'\n')), QMessageBox::Cancel, this);
    box.setInformativeText(tr("Plugins are loaded when the studio starts. Restart the studio with them and open %1?").arg(QFileInfo(path).fileName()));
    QPushButton* restart = box.addButton(tr("Restart with Plugins"), QMessageBox::AcceptRole);
    box.setDefaultButton(restart);
    box.exec();
    if (box.clickedButton() != restart)
        return;
    // The plugins of this session come along (those of the preferences and BEBAL_PLUGIN_PATH
    // load again anyway); the experiment's own are loaded from its PLUGINS line at start-up.
    QStringList arguments;
    for (const QString& file : m_registry->pluginFiles())
        arguments << QStringLiteral("--plugin") << file;
    arguments << path;
    if (close()) // unsaved changes are asked about first; a cancel keeps this session
        QProcess::startDetached(QCoreApplication::applicationFilePath(), arguments);
}

void MainWindow::openDialog()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Open"), QFileInfo(m_documents->openedPath()).absolutePath(), projectFileFilter());
    if (!path.isEmpty())
        m_documents->open(path);
}

void MainWindow::openFolderDialog()
{
    const QString path = QFileDialog::getExistingDirectory(this, tr("Open Experiment Folder"), QFileInfo(m_documents->openedPath()).absolutePath());
    if (!path.isEmpty())
        m_documents->open(path);
}

void MainWindow::saveAsDialog()
{
    if (!m_documents->hasProject())
        return;
    const Project& p = m_documents->project();
    const QString start = m_documents->isNew() ? p.suggestedExperiment : p.files.experiment.isEmpty() ? p.files.folder : p.files.experiment;
    const QString path = QFileDialog::getSaveFileName(this, tr("Save Project As"), start, tr("Experiments (*.exp)"));
    if (!path.isEmpty()) {
        m_editors->commitPendingEdits();
        m_documents->saveAs(path);
    }
}

QString MainWindow::dialogFolder() const
{
    return m_documents->hasProject() ? m_documents->project().files.folder : QFileInfo(m_documents->openedPath()).absolutePath();
}

void MainWindow::installPrompts()
{
    m_documents->setControllerPrompt([this](const Project& draft) -> std::optional<ControllerChoice> {
        // The robots are the world's (a .cfg beside it only gives their ports).
        NewControllerDialog dialog(*draft.run.setup->scene, QFileInfo(draft.files.world).fileName(), draft.starter.value_or(ControllerChoice{}),
                                   this);
        if (dialog.exec() != QDialog::Accepted)
            return std::nullopt;
        return dialog.choice();
    });
    m_documents->setPluginsPrompt([this](const QString& path, const QStringList& missing) { offerRestartWithPlugins(path, missing); });
    m_documents->setSavePathPrompt([this](const QString& suggested) {
        m_editors->commitPendingEdits();
        return QFileDialog::getSaveFileName(this, tr("Save the New Controller As"), suggested, tr("Experiments (*.exp)"));
    });
}

void MainWindow::newControllerDialog()
{
    m_editors->commitPendingEdits();
    if (m_documents->hasProject()) {
        m_documents->newController();
        return;
    }
    const QString path = QFileDialog::getOpenFileName(this, tr("New Controller for a World"), dialogFolder(),
                                                      tr("Stage worlds and Player configs (*.world *.cfg);;All files (*)"));
    if (!path.isEmpty())
        m_documents->newController(path);
}

void MainWindow::newExperimentWizard()
{
    NewExperimentWizard wizard(dialogFolder(), m_interactive, this);
    if (m_documents->hasProject()) {
        const ProjectFiles& f = m_documents->project().files;
        wizard.setWorld(f.playerConfig.isEmpty() ? f.world : f.playerConfig);
    }
    if (wizard.exec() == QDialog::Accepted && !wizard.experimentPath().isEmpty()) {
        m_editors->commitPendingEdits();
        m_documents->open(wizard.experimentPath());
    }
}

void MainWindow::rebuildRecentMenu()
{
    m_recentMenu->clear();
    const QStringList recent = m_documents->recentFiles();
    for (int i = 0; i < recent.size(); ++i) {
        const QString path = recent[i];
        QAction* a = m_recentMenu->addAction(QStringLiteral("&%1 %2").arg(i + 1).arg(QFileInfo(path).fileName()));
        a->setToolTip(path);
        a->setStatusTip(path);
        connect(a, &QAction::triggered, this, [this, path] { m_documents->open(path); });
    }
    if (!recent.isEmpty())
        m_recentMenu->addSeparator();
    QAction* clear = m_recentMenu->addAction(tr("Clear List"));
    clear->setEnabled(!recent.isEmpty());
    connect(clear, &QAction::triggered, m_documents, &DocumentController::clearRecentFiles);
}

void MainWindow::startUp(const QString& path)
{
    if (!path.isEmpty())
        m_documents->open(path);
    else
        m_documents->offerStartupRecovery();
}

void MainWindow::setBehaviourContext(const BehaviourDocument& document)
{
    QHash<QString, QStringList> conditions;
    QStringList priority;
    for (const BehaviourDecl& b : document.behaviours) {
        if (!b.isCandidate())
            continue;
        priority << b.name;
        QStringList texts;
        for (const ConditionDecl& c : b.conditions) {
            QStringList parts;
            if (c.negate)
                parts << QStringLiteral("not");
            parts << c.type;
            for (const ValueRef& v : c.constraints)
                parts << v.text;
            texts << parts.join(u' ');
        }
        conditions.insert(b.name, texts);
    }
    m_timeline->view()->setConditions(conditions, priority);
    m_breakpoints->setCandidates(priority);
}

void MainWindow::selectRobot(int robot)
{
    m_view->setSelectedRobot(robot);
    m_inspector->setRobot(robot);
    m_timeline->view()->setSelectedRobot(robot);
    m_watches->setRobot(robot);
    postTo(m_simulation->session(), [s = m_simulation->session(), robot] { s->selectRobot(robot); });
}

void MainWindow::onBreakpointHit(int robot)
{
    m_breakpointsDock->show();
    m_breakpointsDock->raise();
    if (robot < 0)
        return;
    selectRobot(robot);
    m_view->centreOnRobot(robot);
}

bool MainWindow::showEditorTab(const QString& name)
{
    const QString tab = name.toLower();
    if (tab == QStringLiteral("timeline")) {
        m_timelineDock->show();
        m_timelineDock->raise();
        resizeDocks({m_timelineDock}, {kTimelineDockHeight}, Qt::Vertical);
        return true;
    }
    if (tab == QStringLiteral("variables")) {
        m_variablesDock->raise();
        return true;
    }
    if (tab != QStringLiteral("tree") && tab != QStringLiteral("xml"))
        return false;
    m_behavioursDock->raise();
    m_editors->behaviourEditor()->tabs()->setCurrentIndex(tab == QStringLiteral("xml") ? 1 : 0);
    if (tab == QStringLiteral("xml")) {
        resizeDocks({m_behavioursDock}, {kWideEditorWidth}, Qt::Horizontal);
        // The source wants height more than the palette does.
        QSplitter* split = m_editors->behaviourEditor()->splitter();
        const int total = split->height() > 0 ? split->height() : 1000;
        split->setSizes({total * 7 / 10, total - total * 7 / 10});
    }
    return true;
}

void MainWindow::showExperimentPanel()
{
    m_experimentDock->show();
    m_experimentDock->raise();
    if (m_experimentPanel->height() < m_experimentPanel->comfortableHeight())
        resizeDocks({m_experimentDock}, {experimentDockHeight()}, Qt::Vertical);
}

int MainWindow::experimentDockHeight() const
{
    // resizeDocks() sizes the dock area: the panel, the dock's title bar and, when the dock is
    // tabbed with others (the Log, the Timeline …), the tab bar below them.
    int extra = m_experimentDock->style()->pixelMetric(QStyle::PM_TitleBarHeight, nullptr, m_experimentDock);
    if (!tabifiedDockWidgets(m_experimentDock).isEmpty()) {
        for (const QTabBar* bar : findChildren<QTabBar*>(Qt::FindDirectChildrenOnly)) {
            for (int i = 0; i < bar->count(); ++i) {
                if (bar->tabText(i) == m_experimentDock->windowTitle()) {
                    extra += bar->sizeHint().height();
                    i = bar->count();
                }
            }
        }
    }
    return std::max(kExperimentDockHeight, m_experimentPanel->comfortableHeight() + extra);
}

void MainWindow::updateTitle()
{
    const QString name = m_documents->title();
    setWindowTitle(name.isEmpty() ? tr("Bebal Studio") : tr("%1 — Bebal Studio").arg(name));
    setWindowModified(m_documents->isDirty());
}

void MainWindow::showShortcuts()
{
    QString rows;
    QList<QAction*> all = actions();
    all << m_view->actions() << m_simControls->actions();
    QStringList seen;
    for (QAction* a : all) {
        if (a->shortcuts().isEmpty() || a->text().isEmpty() || seen.contains(a->text()))
            continue;
        seen << a->text();
        QStringList keys;
        for (const QKeySequence& k : a->shortcuts())
            keys << k.toString(QKeySequence::NativeText).toHtmlEscaped();
        rows += QStringLiteral("<tr><td>%1</td><td style=\"padding-left:16px\"><b>%2</b></td></tr>")
                    .arg(QString(a->text()).remove(u'&').toHtmlEscaped(), keys.join(QStringLiteral(", ")));
    }
    QMessageBox::information(this, tr("Keyboard Shortcuts"),
                             tr("<table>%1</table><p>In the world view: wheel zooms around the cursor, dragging empty space pans, "
                                "clicking a robot inspects it, dragging a robot or block moves it while paused "
                                "(Shift+drag turns it).</p>").arg(rows));
}

void MainWindow::setPluginErrors(const Diagnostics& errors)
{
    m_pluginErrors = errors;
    m_log->appendDiagnostics(errors);
}

PluginsDialog* MainWindow::openPluginsDialog(bool show)
{
    auto* dialog = new PluginsDialog(QSettings().value(QLatin1String(PluginsDialog::kSettingsKey)).toStringList(), m_registry->pluginFiles(),
                                     m_pluginErrors, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this, [this, dialog] {
        QSettings().setValue(QLatin1String(PluginsDialog::kSettingsKey), dialog->files());
        m_log->append(QtInfoMsg, tr("plugin list saved: it takes effect when the studio starts again"));
    });
    if (show)
        dialog->open();
    return dialog;
}

void MainWindow::showAbout()
{
    QMessageBox::about(this, tr("About Bebal Studio"),
                       tr("<h3>Bebal Studio %1</h3><p>Design behaviour-based robot controllers, watch them in an embedded "
                          "2D simulator and evolve their parameters with a genetic algorithm.</p>"
                          "<p>A re-creation of the 2009 Bebal library.</p>").arg(QStringLiteral(BEBAL_VERSION)));
}

void MainWindow::restoreSettings()
{
    QSettings s;
    if (!restoreGeometry(s.value(QStringLiteral("mainWindow/geometry")).toByteArray()))
        resize(1280, 800);
    restoreState(s.value(QStringLiteral("mainWindow/state")).toByteArray());
    m_view->setTrailsVisible(s.value(QStringLiteral("view/trails"), m_view->trailsVisible()).toBool());
    m_view->setRaysVisible(s.value(QStringLiteral("view/rays"), m_view->raysVisible()).toBool());
    m_simControls->setSpeed(s.value(QStringLiteral("simulation/speed"), 1.0).toDouble());
}

void MainWindow::saveSettings() const
{
    if (!m_persistent)
        return;
    QSettings s;
    s.setValue(QStringLiteral("mainWindow/geometry"), saveGeometry());
    s.setValue(QStringLiteral("mainWindow/state"), saveState());
    s.setValue(QStringLiteral("view/trails"), m_view->trailsVisible());
    s.setValue(QStringLiteral("view/rays"), m_view->raysVisible());
    s.setValue(QStringLiteral("simulation/speed"), m_simControls->speed());
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (m_interactive && m_experiments->host()->isBusy()
        && QMessageBox::question(this, tr("Evolution Running"),
                                 tr("An evolution is running. Quit anyway? It stops after the running trials; Resume… "
                                    "continues it from its last completed generation.")) != QMessageBox::Yes) {
        event->ignore();
        return;
    }
    m_editors->commitPendingEdits();
    if (!m_documents->maybeSave()) {
        event->ignore();
        return;
    }
    m_documents->discardRecovery(); // a clean end: nothing to recover next time
    saveSettings();
    event->accept();
}

void MainWindow::createAnalysisMenu(QMenu* file)
{
    m_exportVideoAction = new QAction(tr("Export &Video…"), this);
    m_exportVideoAction->setObjectName(QStringLiteral("exportVideo"));
    m_exportVideoAction->setToolTip(tr("Film the trial as the world view shows it (.mp4 or .avi)"));
    connect(m_exportVideoAction, &QAction::triggered, this, [this] { openVideoExport(); });
    file->addAction(m_exportVideoAction);
    file->addSeparator();

    auto* analysis = m_analysisMenu = new QMenu(tr("&Analysis"), this);
    QAction* compare = analysis->addAction(tr("&Compare Runs…"));
    compare->setObjectName(QStringLiteral("compareRuns"));
    connect(compare, &QAction::triggered, this, [this] {
        const QString run = m_experimentPanel->runDirectory();
        openComparison(run.isEmpty() ? QStringList() : QStringList{run});
    });
    QAction* heat = analysis->addAction(tr("Trajectory &Heat Map…"));
    heat->setObjectName(QStringLiteral("heatMap"));
    connect(heat, &QAction::triggered, this, [this] { openHeatMap(m_experimentPanel->runDirectory()); });

    connect(m_experimentPanel, &ExperimentPanel::compareRequested, this,
            [this](const QString& run) { openComparison(run.isEmpty() ? QStringList() : QStringList{run}); });
    connect(m_experimentPanel, &ExperimentPanel::heatMapRequested, this, [this](const QString& run) { openHeatMap(run); });
    connect(m_experimentPanel, &ExperimentPanel::openBestControllerRequested, this, &MainWindow::openBestController);
}

bool MainWindow::openBestController(const QString& bestXml)
{
    auto text = readTextFile(bestXml);
    if (!text) {
        m_log->appendDiagnostics({readError(bestXml, text.error())});
        return false;
    }
    // One undoable "Edit XML" over the open behaviours: unsaved until the user saves.
    BehaviourEdits edits(*m_editors->behaviourEditor()->model());
    if (auto applied = edits.applyXml(*text); !applied) {
        m_log->append(QtCriticalMsg, tr("could not load %1 into the editor:").arg(QDir::toNativeSeparators(bestXml)));
        m_log->appendDiagnostics(applied.error());
        return false;
    }
    showEditorTab(QStringLiteral("tree"));
    m_log->append(QtInfoMsg, tr("loaded the best controller %1 into the editor (unsaved: Save writes it as the project's behaviours; Undo takes it back)")
                                 .arg(QDir::toNativeSeparators(bestXml)));
    return true;
}

ComparisonDialog* MainWindow::openComparison(const QStringList& folders, bool show)
{
    if (!m_comparison)
        m_comparison = new ComparisonDialog(this);
    for (const QString& f : folders)
        if (auto error = m_comparison->addFolder(f))
            m_log->append(QtWarningMsg, tr("compare runs: %1").arg(*error));
    if (show) {
        m_comparison->show();
        m_comparison->raise();
    }
    return m_comparison;
}

HeatMapDialog* MainWindow::openHeatMap(const QString& runDirectory, int generation, double cell, bool show)
{
    if (!m_heatMap)
        m_heatMap = new HeatMapDialog(m_view->snapshot(), this);
    else
        m_heatMap->view()->setWorld(m_view->snapshot());
    if (!runDirectory.isEmpty())
        if (auto error = m_heatMap->load(runDirectory, generation, cell))
            m_log->append(QtWarningMsg, tr("heat map: %1").arg(*error));
    if (show) {
        m_heatMap->show();
        m_heatMap->raise();
    }
    return m_heatMap;
}

VideoExportDialog* MainWindow::openVideoExport(bool show)
{
    if (!m_documents->hasProject()) {
        m_log->append(QtWarningMsg, tr("export video: open a world or an experiment first"));
        return nullptr;
    }
    if (m_videoExport && m_videoExport->isRendering()) {
        m_videoExport->show();
        m_videoExport->raise();
        return m_videoExport;
    }
    // The trial the world view runs after Reset: the edited behaviours (what the session was
    // last sent), the Variables table's values, the project's seed.
    const Project& project = m_documents->project();
    std::shared_ptr<const TrialSetup> setup = m_programUpdater->lastSent();
    if (!setup)
        setup = project.run.setup;
    std::vector<double> variables = setup->program->variableValues;
    const VarFile& table = m_editors->variableModel()->varFile();
    for (qsizetype i = 0; i < setup->program->variableNames.size(); ++i)
        if (const auto v = table.value(setup->program->variableNames[i]))
            variables[static_cast<size_t>(i)] = *v;
    const QFileInfo named(project.files.experiment.isEmpty() ? project.files.world : project.files.experiment);
    const QString path = named.dir().filePath(named.completeBaseName() + QStringLiteral(".mp4"));
    delete m_videoExport;
    m_videoExport = new VideoExportDialog(setup, std::move(variables), project.seed, named.fileName(), path, this);
    connect(m_videoExport, &VideoExportDialog::finished, this, [this](const QString& error, const TrialVideoResult& result) {
        if (error.isEmpty())
            m_log->append(QtInfoMsg, tr("export video: %1 frames, codec %2").arg(result.frames).arg(result.codec));
        else
            m_log->append(QtWarningMsg, tr("export video: %1").arg(error));
    });
    if (show) {
        m_videoExport->show();
        m_videoExport->raise();
    }
    return m_videoExport;
}

} // namespace bebal
