#pragma once

#include "core/experiment/starterexperiment.h"
#include "core/sim/scene.h"

#include <QWizard>
#include <optional>

class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace bebal {

class RobotChecklist;
class TemplateList;

/// File ▸ New Experiment…: four short pages — the world (a .world or Player .cfg) with the
/// experiment's name and folder; the robots to control; the starter template; the GA settings
/// (population, generations, seed, simulated seconds per trial). Finish writes a complete,
/// runnable experiment folder with StarterExperiment::write() (.xml, .var and an .exp that
/// names the world where it is) and closes; experimentPath() then names the .exp to open.
/// If writing fails the wizard stays open and says why.
class NewExperimentWizard : public QWizard {
    Q_OBJECT
public:
    enum PageId { WorldPage, RobotsPage, TemplatePage, EvolutionPage };
    /// A typed world path is loaded once the typing has paused this long.
    static constexpr int kLoadDelayMs = 400;

    /// `startFolder`: where Browse… starts; `interactive` = report a failed write in a message box too.
    explicit NewExperimentWizard(const QString& startFolder, bool interactive, QWidget* parent = nullptr);

    /// Sets the world file and loads it (as if chosen with Browse…).
    void setWorld(const QString& path);
    /// The loaded world, if the world file loads.
    [[nodiscard]] const std::optional<Scene>& scene() const { return m_scene; }
    /// What Finish writes (valid once the world is loaded).
    [[nodiscard]] StarterFiles files() const;
    [[nodiscard]] ControllerChoice choice() const;
    [[nodiscard]] GaSettings gaSettings() const;
    /// After a successful Finish: the .exp written.
    [[nodiscard]] QString experimentPath() const { return m_written; }
    /// Why the world cannot be used, or why writing failed (empty if nothing is wrong).
    [[nodiscard]] QString problem() const { return m_problem; }

    [[nodiscard]] QLineEdit* worldEdit() const { return m_world; }
    [[nodiscard]] QLineEdit* nameEdit() const { return m_name; }
    [[nodiscard]] QLineEdit* folderEdit() const { return m_folder; }
    [[nodiscard]] QLabel* worldSummary() const { return m_summary; }
    [[nodiscard]] RobotChecklist* robots() const { return m_robots; }
    [[nodiscard]] TemplateList* templates() const { return m_templates; }
    [[nodiscard]] QSpinBox* populationBox() const { return m_population; }
    [[nodiscard]] QSpinBox* generationsBox() const { return m_generations; }
    [[nodiscard]] QSpinBox* seedBox() const { return m_seed; }
    [[nodiscard]] QDoubleSpinBox* simTimeBox() const { return m_simTime; }

public Q_SLOTS:
    void accept() override;

private:
    QWizardPage* makeWorldPage();
    QWizardPage* makeRobotsPage();
    QWizardPage* makeTemplatePage();
    QWizardPage* makeEvolutionPage();
    void loadWorld();
    void updateNames();
    [[nodiscard]] QString worldProblem() const;
    void refreshPages();

    bool m_interactive = true;
    QString m_startFolder;
    std::optional<Scene> m_scene;
    QString m_loadedPath;
    QString m_loadError;
    QString m_written;
    QString m_problem;
    bool m_nameEdited = false;
    bool m_folderEdited = false;
    QLineEdit* m_world = nullptr;
    QLineEdit* m_name = nullptr;
    QLineEdit* m_folder = nullptr;
    QLabel* m_summary = nullptr;
    RobotChecklist* m_robots = nullptr;
    TemplateList* m_templates = nullptr;
    QSpinBox* m_population = nullptr;
    QSpinBox* m_generations = nullptr;
    QSpinBox* m_seed = nullptr;
    QDoubleSpinBox* m_simTime = nullptr;
    QLabel* m_outcome = nullptr;
};

} // namespace bebal
