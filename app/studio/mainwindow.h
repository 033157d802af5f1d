#pragma once

#include "core/formats/diagnostic.h"

#include <QMainWindow>
#include <memory>

class QAction;
class QDockWidget;
class QLabel;
class QMenu;

namespace bebal {

class BehaviourDocument;
class BreakpointPanel;
class ComparisonDialog;
class HeatMapDialog;
class DocumentController;
class EditorPanels;
class ExperimentController;
class ExperimentPanel;
class LiveProgramUpdater;
class LogConsole;
class ProjectDock;
class Registry;
class RobotInspector;
class SimControls;
class SimulationHost;
class TimelinePanel;
class TrialStatus;
class WatchPanel;
class WorldView;
struct Project;

/// The studio's main window: creates the docks, menus, toolbars and actions and wires them to
/// the document controller and the simulation session. It holds no logic of its own.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    /// Height the Timeline dock gets when showEditorTab("timeline") raises it.
    static constexpr int kTimelineDockHeight = 250;
    /// Default dock sizes, pixels (made for 1280 × 800).
    static constexpr int kBehavioursDockWidth = 400;
    static constexpr int kRobotDockWidth = 310;
    static constexpr int kLogDockHeight = 120;
    /// Height the Experiment dock (tabbed with the Log) grows to at least when a run starts or
    /// its tab is raised; more if the panel needs it for its chart (ExperimentPanel::kMinChartHeight).
    static constexpr int kExperimentDockHeight = 300;
    /// Width of the Behaviours dock when showEditorTab("xml") makes room for the source.
    static constexpr int kWideEditorWidth = 560;

    /// `persistent`: restore and save window state, view options and recent files (QSettings);
    /// off for --screenshot runs. `interactive`: report errors in message boxes.
    MainWindow(std::shared_ptr<const Registry> registry, bool persistent, bool interactive, QWidget* parent = nullptr);
    ~MainWindow() override;

    [[nodiscard]] DocumentController* documents() const { return m_documents; }
    [[nodiscard]] SimulationHost* simulation() const { return m_simulation; }
    [[nodiscard]] WorldView* worldView() const { return m_view; }
    [[nodiscard]] LogConsole* logConsole() const { return m_log; }
    [[nodiscard]] RobotInspector* inspector() const { return m_inspector; }
    [[nodiscard]] SimControls* simControls() const { return m_simControls; }
    [[nodiscard]] EditorPanels* editors() const { return m_editors; }
    [[nodiscard]] LiveProgramUpdater* programUpdater() const { return m_programUpdater; }
    [[nodiscard]] ExperimentPanel* experimentPanel() const { return m_experimentPanel; }
    [[nodiscard]] ExperimentController* experiments() const { return m_experiments; }
    /// The Timeline dock's content (behaviour timeline).
    [[nodiscard]] TimelinePanel* timeline() const { return m_timeline; }
    /// The Breakpoints dock's content.
    [[nodiscard]] BreakpointPanel* breakpoints() const { return m_breakpoints; }
    /// The Watches dock's content.
    [[nodiscard]] WatchPanel* watches() const { return m_watches; }
    /// The live trial's figures in the status bar.
    [[nodiscard]] TrialStatus* trialStatus() const { return m_trialStatus; }
    /// The Project dock's content: the open project's folder and its files.
    [[nodiscard]] ProjectDock* projectDock() const { return m_project; }
    [[nodiscard]] QAction* newControllerAction() const { return m_newControllerAction; }
    [[nodiscard]] QAction* newExperimentAction() const { return m_newExperimentAction; }
    /// Raises the Experiment dock and gives it the height its chart needs (experimentDockHeight()).
    void showExperimentPanel();
    /// The height resizeDocks() gives the Experiment dock's area so that the panel gets its
    /// ExperimentPanel::comfortableHeight() (with the dock's title and tab bar), at least
    /// kExperimentDockHeight.
    [[nodiscard]] int experimentDockHeight() const;

    /// What the studio does once the window is shown: opens `path` (which asks about its
    /// recovery set, if any), or without a path offers to recover a project that was not
    /// closed cleanly.
    void startUp(const QString& path);
    /// Shows the behaviour editor's "tree" or "xml" tab, or raises the "variables" dock, or the
    /// "timeline" dock (at kTimelineDockHeight); "xml" also widens the Behaviours dock so the
    /// source lines fit. False for an unknown name.
    bool showEditorTab(const QString& name);
    /// Loads `bestXml` (a run's best.xml) into the behaviour editor as one undoable edit; false
    /// (with the reasons in the log) if it cannot be read or parsed.
    bool openBestController(const QString& bestXml);

    /// Analysis ▸ Compare Runs…: the run comparison (made on first use), with the runs of
    /// `folders` added (run folders, LOG_FOLDERs, sweep folders); shown unless `show` is false.
    ComparisonDialog* openComparison(const QStringList& folders, bool show = true);
    /// Analysis ▸ Trajectory Heat Map…: the heat map over the open world (made on first use),
    /// of `runDirectory`'s generation `generation` (0 = all) if given.
    HeatMapDialog* openHeatMap(const QString& runDirectory, int generation = 0, double cell = 0.25, bool show = true);
    /// File ▸ Export Video…: the dialog filming the open project's trial (nullptr without one).
    class VideoExportDialog* openVideoExport(bool show = true);
    [[nodiscard]] QAction* exportVideoAction() const { return m_exportVideoAction; }
    /// The plugins' load errors at start-up: logged, and shown by Preferences ▸ Plugins.
    void setPluginErrors(const Diagnostics& errors);
    /// Edit ▸ Preferences ▸ Plugins…: the plugin list (QSettings PluginsDialog::kSettingsKey);
    /// saved when accepted. Not shown if `show` is false (tests drive the returned dialog).
    class PluginsDialog* openPluginsDialog(bool show = true);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void createActions();
    void createMenus();
    void createDocks();
    void wire();
    void restoreSettings();
    void saveSettings() const;
    void rebuildRecentMenu();
    void onProjectOpened(const Project& project);
    void onOpenFailed(const QString& path, const Diagnostics& diagnostics);
    /// An experiment names PLUGINS this session has not loaded: offers to restart the studio
    /// with them (after asking about unsaved changes), or says which files do not exist.
    void offerRestartWithPlugins(const QString& path, const QStringList& missing);
    void openDialog();
    void openFolderDialog();
    void saveAsDialog();
    void newControllerDialog();
    void newExperimentWizard();
    void installPrompts();
    [[nodiscard]] QString dialogFolder() const;
    void showShortcuts();
    void showAbout();
    void updateTitle();
    /// The behaviours' conditions and candidates for the timeline's hover and the breakpoints.
    void setBehaviourContext(const BehaviourDocument& document);
    void onBreakpointHit(int robot);
    /// Selects a robot everywhere (view, inspector, timeline, session).
    void selectRobot(int robot);
    /// File ▸ Export Video… and the Analysis menu (issue 14), before Help; the experiment
    /// panel's Compare Runs… and Heat Map… buttons.
    void createAnalysisMenu(QMenu* file);

    bool m_persistent = true;
    bool m_interactive = true;
    DocumentController* m_documents = nullptr;
    SimulationHost* m_simulation = nullptr;
    EditorPanels* m_editors = nullptr;
    LiveProgramUpdater* m_programUpdater = nullptr;
    ExperimentPanel* m_experimentPanel = nullptr;
    ExperimentController* m_experiments = nullptr;
    QDockWidget* m_experimentDock = nullptr;
    QDockWidget* m_behavioursDock = nullptr;
    QDockWidget* m_variablesDock = nullptr;
    QDockWidget* m_projectDock = nullptr;
    ProjectDock* m_project = nullptr;
    TimelinePanel* m_timeline = nullptr;
    QDockWidget* m_timelineDock = nullptr;
    BreakpointPanel* m_breakpoints = nullptr;
    QDockWidget* m_breakpointsDock = nullptr;
    TrialStatus* m_trialStatus = nullptr;
    WatchPanel* m_watches = nullptr;
    WorldView* m_view = nullptr;
    RobotInspector* m_inspector = nullptr;
    LogConsole* m_log = nullptr;
    SimControls* m_simControls = nullptr;
    QLabel* m_cursorLabel = nullptr;
    QMenu* m_recentMenu = nullptr;
    QMenu* m_viewMenu = nullptr;

    QAction* m_newControllerAction = nullptr;
    QAction* m_newExperimentAction = nullptr;
    QAction* m_openAction = nullptr;
    QAction* m_openFolderAction = nullptr;
    QAction* m_reloadAction = nullptr;
    QAction* m_saveAction = nullptr;
    QAction* m_saveAsAction = nullptr;
    QAction* m_closeAction = nullptr;
    QAction* m_quitAction = nullptr;
    QAction* m_undoAction = nullptr;
    QAction* m_redoAction = nullptr;
    QAction* m_shortcutsAction = nullptr;
    QAction* m_aboutAction = nullptr;
    QAction* m_pluginsAction = nullptr;
    std::shared_ptr<const Registry> m_registry;
    Diagnostics m_pluginErrors;
    QAction* m_aboutQtAction = nullptr;
    QAction* m_exportVideoAction = nullptr;
    QMenu* m_analysisMenu = nullptr; ///< made by createAnalysisMenu(), added before Help
    ComparisonDialog* m_comparison = nullptr;
    HeatMapDialog* m_heatMap = nullptr;
    class VideoExportDialog* m_videoExport = nullptr;
};

} // namespace bebal
