#pragma once

#include "core/formats/experimentfile.h"

#include <QMap>
#include <QStringList>
#include <QWidget>
#include <optional>

class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace bebal {

/// The GA settings of an experiment as a form (SPEC §4, §11): crossover and mutation rate,
/// elite, population, tournament size and p, creep, generations, trials, seed, threads, maximum
/// simulated time, FITNESS, ABORT and TARGET_FITNESS. Numbers are spin boxes whose ranges keep
/// them valid (elite < population, tournament size <= population); the seed, the target and
/// the expressions are checked as typed (expressions with FitnessExpression::compile over the
/// metrics and the variables) and an error is shown under the field and never stored.
/// Holds a copy of the experiment; every accepted edit changes that one key and emits edited().
/// Genes and file names are not edited here (the variable table edits GENES/GENE_RANGES).
class ExperimentSettingsForm : public QWidget {
    Q_OBJECT
public:
    explicit ExperimentSettingsForm(QWidget* parent = nullptr);

    /// Shows `experiment` (nullopt: an empty, disabled form) without emitting edited().
    /// `variableNames` are the `.var` names the expressions may use.
    void setExperiment(const std::optional<ExperimentFile>& experiment, const QStringList& variableNames);
    /// Re-checks the expressions against new variable names (the form text is kept).
    void setVariableNames(const QStringList& variableNames);
    /// Names the expressions may also use: the fitness functions and abort conditions that
    /// plugins registered (TrialFunctionValues::names()); re-checks the expressions.
    void setTrialFunctionNames(const QStringList& names);
    /// The genes shown in the caption (the variable table chooses them).
    void setGeneNames(const QStringList& genes);

    [[nodiscard]] bool hasExperiment() const { return m_experiment.has_value(); }
    /// The experiment with every accepted edit; only valid while hasExperiment().
    [[nodiscard]] const ExperimentFile& experiment() const { return *m_experiment; }
    /// Copies the settings this form edits (not genes, ranges or files) from experiment() to `target`.
    void applyTo(ExperimentFile& target) const;
    /// Copies the settings this form edits from `from` to `to`.
    static void copySettings(const ExperimentFile& from, ExperimentFile& to);

    /// The errors shown, as "KEY: message" (empty = the form is valid).
    [[nodiscard]] QStringList problems() const;
    /// The error shown under `key` ("FITNESS", "ABORT", "SEED", "TARGET_FITNESS"), empty if none.
    [[nodiscard]] QString problem(const QString& key) const { return m_problems.value(key); }

Q_SIGNALS:
    /// An accepted edit changed experiment().
    void edited();
    /// problems() changed.
    void validityChanged(bool valid);

private:
    QDoubleSpinBox* rateBox(const QString& name, const QString& tip);
    QSpinBox* countBox(const QString& name, int min, int max, const QString& tip);
    QLabel* errorLabel(const QString& key);
    void showValues();
    void updateBounds();
    void checkExpression(const QString& key);
    void checkSeed();
    void checkTarget();
    void setProblem(const QString& key, const QString& message);
    void change();

    std::optional<ExperimentFile> m_experiment;
    QStringList m_variableNames;
    QStringList m_trialFunctionNames; ///< plugins' fitness functions and abort conditions
    QMap<QString, QString> m_problems;
    QMap<QString, QLabel*> m_errorLabels;
    bool m_showing = false;

    QLabel* m_genes = nullptr;
    QDoubleSpinBox* m_crossover = nullptr;
    QDoubleSpinBox* m_mutation = nullptr;
    QSpinBox* m_elite = nullptr;
    QSpinBox* m_population = nullptr;
    QSpinBox* m_tournamentSize = nullptr;
    QDoubleSpinBox* m_tournamentP = nullptr;
    QDoubleSpinBox* m_creep = nullptr;
    QSpinBox* m_generations = nullptr;
    QSpinBox* m_trials = nullptr;
    QLineEdit* m_seed = nullptr;
    QSpinBox* m_threads = nullptr;
    QDoubleSpinBox* m_maxSimTime = nullptr;
    QLineEdit* m_target = nullptr;
    QLineEdit* m_fitness = nullptr;
    QLineEdit* m_abort = nullptr;
};

} // namespace bebal
