#pragma once

#include "core/evolve/evolution.h"
#include "core/evolve/trialevaluator.h"
#include "core/formats/varfile.h"

#include <QObject>
#include <QString>
#include <expected>
#include <optional>
#include <memory>

class QWidget;

namespace bebal {

class DocumentController;
class EvolutionHost;
class ExperimentPanel;
class Registry;
class SimulationHost;
class VariableTableModel;
struct Project;

/// The experiment panel joined to the open project (SPEC §11), as EditorPanels joins the
/// editors: shows the project's experiment in the panel, writes the form's edits into the
/// document controller's experiment (saved with the project), starts, pauses, stops and
/// resumes runs on the EvolutionHost from the documents as they are in memory (after asking
/// to save them, when interactive), forwards the run's progress to the panel, and replays a
/// double-clicked individual in the live simulation with its logged trial's seed.
/// GUI thread; owns the EvolutionHost.
class ExperimentController : public QObject {
    Q_OBJECT
public:
    /// `variables` is the variable table's model: GENES and GENE_RANGES come from it. It must
    /// already be connected to the document controller (EditorPanels does that): this
    /// controller's handler of its changed() signal runs after that one and puts the form's
    /// settings back into the experiment it copied. `interactive` = ask before evolving unsaved documents.
    ExperimentController(std::shared_ptr<const Registry> registry, DocumentController* documents, VariableTableModel* variables,
                         SimulationHost* simulation, ExperimentPanel* panel, QWidget* dialogParent, bool interactive,
                         QObject* parent = nullptr);

    [[nodiscard]] EvolutionHost* host() const { return m_host; }

    /// The experiment the project's documents make now (what start() would run).
    [[nodiscard]] std::expected<LoadedExperiment, QString> currentExperiment() const;

public Q_SLOTS:
    /// Starts a new run from the current documents; false (and a message) if it cannot.
    bool start();
    /// Like start(), with GENERATIONS = `generations` for this run only (the document keeps its value).
    bool startGenerations(int generations);
    /// Continues the run in `runDirectory`; false (and a message) if it cannot.
    bool resume(const QString& runDirectory);
    void setPaused(bool paused);
    void stop();
    /// Loads individual `individual` of `generation` (genes `genes`) into the live simulation,
    /// with trial 0's seed, paused at time 0; false if there is no run to replay from.
    bool replay(int generation, int individual, const bebal::Genome& genes);

Q_SIGNALS:
    /// For the log console.
    void message(QtMsgType level, const QString& text);
    /// For the status bar.
    void statusMessage(const QString& text);

private:
    void projectOpened(const Project& project);
    void projectClosed();
    void formEdited();
    void variablesChanged();
    void runFinished(std::optional<Evolution::Outcome> outcome, const QString& error, int lastGeneration, const BestIndividual& best);
    [[nodiscard]] bool readyToRun();
    bool startRun(std::optional<int> generations);
    void fail(const QString& text);

    std::shared_ptr<const Registry> m_registry;
    DocumentController* m_documents;
    VariableTableModel* m_variables;
    SimulationHost* m_simulation;
    ExperimentPanel* m_panel;
    QWidget* m_dialogParent;
    bool m_interactive;
    EvolutionHost* m_host;
    VarFile m_runVariables; ///< the .var of the run being started (best.var template for the panel)
};

} // namespace bebal
