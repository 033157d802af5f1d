#pragma once

#include "core/formats/diagnostic.h"

#include <QMainWindow>
#include <memory>

class QAction;
class QLabel;
class QMenu;

namespace bebal {

class DocumentController;
class EditorPanels;
class LogConsole;
class Registry;
class RobotInspector;
class SimControls;
class SimulationHost;
class WorldView;
struct Project;

/// The studio's main window: creates the docks, menus, toolbars and actions and wires them to
/// the document controller and the simulation session. It holds no logic of its own.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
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
    void openDialog();
    void openFolderDialog();
    void saveAsDialog();
    void showShortcuts();
    void showAbout();
    void updateTitle();

    bool m_persistent = true;
    bool m_interactive = true;
    DocumentController* m_documents = nullptr;
    SimulationHost* m_simulation = nullptr;
    EditorPanels* m_editors = nullptr;
    WorldView* m_view = nullptr;
    RobotInspector* m_inspector = nullptr;
    LogConsole* m_log = nullptr;
    SimControls* m_simControls = nullptr;
    QLabel* m_cursorLabel = nullptr;
    QMenu* m_recentMenu = nullptr;
    QMenu* m_viewMenu = nullptr;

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
    QAction* m_aboutQtAction = nullptr;
};

} // namespace bebal
