#pragma once

#include "core/evolve/evaluator.h"
#include "core/evolve/generationstats.h"
#include "core/formats/experimentfile.h"
#include "core/formats/varfile.h"

#include <QElapsedTimer>
#include <QString>
#include <QStringList>
#include <QWidget>
#include <optional>
#include <vector>

class QCheckBox;
class QHBoxLayout;
class QLabel;
class QProgressBar;
class QPushButton;

namespace bebal {

class ExperimentSettingsForm;
class FitnessChart;
class PopulationModel;
class PopulationTable;

/// What the experiment panel is told when a run starts (or resumes).
struct EvolutionRunInfo {
    QString runDirectory;                  ///< absolute LOG_FOLDER/run_NNNN
    QStringList geneNames;                 ///< the genome's columns: GENES, then structure genes (ExperimentFile::genomeNames())
    int generations = 1;                   ///< GENERATIONS of the run
    int populationSize = 1;                ///< POPULATION_SIZE of the run
    std::vector<GenerationStats> history;  ///< generations already completed (a resumed run), else empty
    VarFile variables;                     ///< the run's `.var`: the template of an exported best .var
    QString fitnessExpression;             ///< FITNESS, for the population table's breakdown ("" = none)
    QStringList fitnessParts;              ///< its FitnessBreakdown's part labels
    bool fitnessPartsAreSum = false;       ///< FitnessBreakdown::Kind::Sum
};

/// The experiment panel (SPEC §11): the GA settings form, Start / Pause / Stop / Resume
/// buttons, a progress bar with ETA and generation / individual counters, the fitness chart,
/// the population table and exports (best .var, results CSV, chart PNG/SVG).
///
/// A view: it asks for runs through signals (startRequested() …) and is told what happens
/// through its slots (runStarted(), individualDone() …), so it runs nothing itself and never
/// waits. GUI thread only.
class ExperimentPanel : public QWidget {
    Q_OBJECT
public:
    enum class RunState { Idle, Running, Paused, Stopping };
    /// The fitness chart is never lower than this (pixels): at 1280 × 800 the Experiment dock
    /// gets the height for it and the form beside it scrolls.
    static constexpr int kMinChartHeight = 300;

    explicit ExperimentPanel(QWidget* parent = nullptr);

    [[nodiscard]] ExperimentSettingsForm* settingsForm() const { return m_form; }
    [[nodiscard]] FitnessChart* chart() const { return m_chart; }
    [[nodiscard]] PopulationModel* populationModel() const { return m_population; }
    [[nodiscard]] PopulationTable* populationTable() const { return m_table; }
    [[nodiscard]] RunState runState() const { return m_state; }
    /// The run folder of the current or last run, empty if none.
    [[nodiscard]] const QString& runDirectory() const { return m_info.runDirectory; }
    /// The best individual of the current or last run (generation 0 if none).
    [[nodiscard]] const BestIndividual& best() const { return m_best; }
    /// The panel's height with the chart at kMinChartHeight: what its dock needs so that
    /// nothing scrolls but the form.
    [[nodiscard]] int comfortableHeight() const;
    /// The counters and ETA line (for tests and screenshots).
    [[nodiscard]] QString progressText() const;
    /// Progress of the run, 0 … 1.
    [[nodiscard]] double progress() const;
    /// The last status line (outcome, export result, error).
    [[nodiscard]] QString statusText() const;

    /// Writes the run's `.var` with the best genes to `path` (VarFile::save); an error message on failure.
    [[nodiscard]] std::optional<QString> exportBestVar(const QString& path) const;
    /// Copies the run's results.csv to `path` (through QSaveFile); an error message on failure.
    [[nodiscard]] std::optional<QString> exportResultsCsv(const QString& path) const;

public Q_SLOTS:
    /// Shows an experiment's settings (nullopt: no experiment, nothing can be started).
    void setExperiment(const std::optional<bebal::ExperimentFile>& experiment, const QStringList& variableNames);
    /// Start / Pause / Stop enablement and captions.
    void setRunState(bebal::ExperimentPanel::RunState state);
    /// A run started: resets the chart and table (or shows the resumed history).
    void runStarted(const bebal::EvolutionRunInfo& info);
    /// Generation `generation` (1-based) is about to be evaluated; `genomes` are its individuals' genes.
    void generationStarted(int generation, const bebal::Population& genomes);
    /// An individual's trials are all done.
    void individualDone(int generation, int individual, const bebal::Evaluation& evaluation);
    /// A generation was evaluated, logged and checkpointed.
    void generationDone(const bebal::GenerationStats& stats);
    /// The run ended; `summary` says how (shown in the status line), `failed` marks an error.
    void runFinished(const QString& summary, bool failed);
    /// Shows `text` in the status line.
    void showStatus(const QString& text, bool error = false);

Q_SIGNALS:
    /// The form changed the experiment (settingsForm()->experiment()).
    void experimentEdited();
    void startRequested();
    /// Pause (true) or continue (false) the running evolution.
    void pauseRequested(bool paused);
    void stopRequested();
    /// Continue the run in `runDirectory` from its checkpoint.
    void resumeRequested(const QString& runDirectory);
    /// Replay an individual in the world view.
    void replayRequested(int generation, int individual, const bebal::Genome& genes);
    /// For the log console.
    void message(QtMsgType level, const QString& text);
    /// Open the run comparison, starting with `runDirectory` (the current or last run; may be empty).
    void compareRequested(const QString& runDirectory);
    /// Open the trajectory heat map of `runDirectory` (may be empty).
    void heatMapRequested(const QString& runDirectory);
    /// Load the run's best controller (`bestXml`: RUN/best.xml, written when structure genes
    /// evolve) into the behaviour editor.
    void openBestControllerRequested(const QString& bestXml);

private:
    void updateButtons();
    void updateProgress();
    void chooseResumeFolder();
    void exportBestDialog();
    void exportCsvDialog();
    void exportChartDialog();
    void report(const std::optional<QString>& error, const QString& done);
    /// The Trends check box, Compare Runs… and Heat Map… (issue 14), at the start of `row`.
    void addAnalysisControls(QHBoxLayout* row);

    ExperimentSettingsForm* m_form;
    FitnessChart* m_chart;
    PopulationModel* m_population;
    PopulationTable* m_table;
    QPushButton* m_start;
    QPushButton* m_pause;
    QPushButton* m_stop;
    QPushButton* m_resume;
    QPushButton* m_exportBest;
    QPushButton* m_openBest;
    QPushButton* m_exportCsv;
    QPushButton* m_exportChart;
    QCheckBox* m_trends = nullptr;
    QProgressBar* m_progress;
    QLabel* m_counters;
    QLabel* m_status;

    RunState m_state = RunState::Idle;
    EvolutionRunInfo m_info;
    BestIndividual m_best;
    int m_firstGeneration = 1;   ///< the first generation this session evaluates (1-based)
    int m_generation = 1;        ///< being evaluated (GENERATIONS + 1 once all are done)
    int m_done = 0;              ///< individuals of m_generation finished
    QElapsedTimer m_clock;       ///< since runStarted()
};

} // namespace bebal

Q_DECLARE_METATYPE(bebal::EvolutionRunInfo)
