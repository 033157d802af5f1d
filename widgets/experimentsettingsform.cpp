#include "widgets/experimentsettingsform.h"

#include "core/experiment/fitnessexpression.h"
#include "core/formats/varfile.h"

#include <QDoubleSpinBox>
#include <QFontDatabase>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpressionValidator>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>
#include <cmath>
#include <limits>

namespace bebal {

namespace {

constexpr int kMaxPopulation = 100000;
constexpr int kMaxGenerations = 1000000;
constexpr int kMaxTrials = 10000;
constexpr int kMaxThreads = 1024;
constexpr double kMaxSimSeconds = 1e6;

/// The widget's text of a row label: the key name in the tooltip, so the form and the file meet.
QLabel* keyLabel(const QString& text, const QString& key, QWidget* buddy)
{
    auto* label = new QLabel(text);
    label->setToolTip(key);
    label->setBuddy(buddy);
    return label;
}

} // namespace

ExperimentSettingsForm::ExperimentSettingsForm(QWidget* parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("experimentSettings"));
    m_genes = new QLabel(this);
    m_genes->setWordWrap(true);
    m_genes->setObjectName(QStringLiteral("genes"));

    m_crossover = rateBox(QStringLiteral("CROSSOVER_RATE"), tr("Probability that two selected parents are crossed over (0–1)"));
    m_mutation = rateBox(QStringLiteral("MUTATION_RATE"), tr("Probability that a gene is creep-mutated (0–1, per gene)"));
    m_population = countBox(QStringLiteral("POPULATION_SIZE"), 1, kMaxPopulation, tr("Individuals per generation"));
    m_elite = countBox(QStringLiteral("NUM_ELITE"), 0, kMaxPopulation - 1, tr("The fittest individuals copied unchanged into the next generation (less than the population)"));
    m_tournamentSize = countBox(QStringLiteral("TOURNAMENT_SIZE"), 1, kMaxPopulation, tr("Individuals drawn for each tournament selection (at most the population)"));
    m_tournamentP = rateBox(QStringLiteral("TOURNAMENT_P"), tr("Probability that the fitter individual wins a duel of the tournament (0–1)"));
    m_creep = rateBox(QStringLiteral("CREEP"), tr("Creep mutation step as a fraction of the gene's range (above 0, at most 1)"));
    m_creep->setMinimum(0.0001);
    m_generations = countBox(QStringLiteral("GENERATIONS"), 1, kMaxGenerations, tr("Generations to evaluate"));
    m_trials = countBox(QStringLiteral("TRIALS"), 1, kMaxTrials, tr("Trials per individual; the fitness is their average"));
    m_threads = countBox(QStringLiteral("THREADS"), 0, kMaxThreads, tr("Evaluation threads; results are identical for any number"));
    m_threads->setSpecialValueText(tr("all cores"));
    m_maxSimTime = new QDoubleSpinBox(this);
    m_maxSimTime->setObjectName(QStringLiteral("MAX_SIM_TIME"));
    m_maxSimTime->setRange(0, kMaxSimSeconds);
    m_maxSimTime->setDecimals(2);
    m_maxSimTime->setSuffix(tr(" s"));
    m_maxSimTime->setSpecialValueText(tr("the world's quit_time"));
    m_maxSimTime->setToolTip(tr("MAX_SIM_TIME: simulated seconds per trial"));
    m_seed = new QLineEdit(this);
    m_seed->setObjectName(QStringLiteral("SEED"));
    m_seed->setValidator(new QRegularExpressionValidator(QRegularExpression(QStringLiteral("[0-9]{0,20}")), m_seed));
    m_seed->setToolTip(tr("SEED: seeds the GA and every trial (a whole number)"));
    m_target = new QLineEdit(this);
    m_target->setObjectName(QStringLiteral("TARGET_FITNESS"));
    m_target->setPlaceholderText(tr("none"));
    m_target->setToolTip(tr("TARGET_FITNESS: stop as soon as a generation's best reaches it (empty = run all generations)"));
    m_fitness = new QLineEdit(this);
    m_fitness->setObjectName(QStringLiteral("FITNESS"));
    m_fitness->setToolTip(tr("FITNESS: an expression over the trial metrics and the variables, e.g. NR_OF_BLOCKS_DROPPED * 100"));
    m_abort = new QLineEdit(this);
    m_abort->setObjectName(QStringLiteral("ABORT"));
    m_abort->setPlaceholderText(tr("none"));
    m_abort->setToolTip(tr("ABORT: ends a trial early when it holds, e.g. GRIPPER_HOLDING"));
    for (QLineEdit* e : {m_fitness, m_abort})
        e->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));

    auto* form = new QFormLayout;
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    form->setContentsMargins(0, 0, 0, 0);
    form->setVerticalSpacing(3);
    auto row = [&](const QString& text, const QString& key, QWidget* field) {
        form->addRow(keyLabel(text, key, field), field);
        if (QLabel* error = m_errorLabels.value(key))
            form->addRow(QString(), error);
    };
    for (const QString& key : {QStringLiteral("SEED"), QStringLiteral("TARGET_FITNESS"), QStringLiteral("FITNESS"), QStringLiteral("ABORT")})
        m_errorLabels.insert(key, errorLabel(key));
    row(tr("Population"), QStringLiteral("POPULATION_SIZE"), m_population);
    row(tr("Generations"), QStringLiteral("GENERATIONS"), m_generations);
    row(tr("Elite"), QStringLiteral("NUM_ELITE"), m_elite);
    row(tr("Crossover rate"), QStringLiteral("CROSSOVER_RATE"), m_crossover);
    row(tr("Mutation rate"), QStringLiteral("MUTATION_RATE"), m_mutation);
    row(tr("Creep"), QStringLiteral("CREEP"), m_creep);
    row(tr("Tournament size"), QStringLiteral("TOURNAMENT_SIZE"), m_tournamentSize);
    row(tr("Tournament p"), QStringLiteral("TOURNAMENT_P"), m_tournamentP);
    row(tr("Trials"), QStringLiteral("TRIALS"), m_trials);
    row(tr("Max sim time"), QStringLiteral("MAX_SIM_TIME"), m_maxSimTime);
    row(tr("Seed"), QStringLiteral("SEED"), m_seed);
    row(tr("Threads"), QStringLiteral("THREADS"), m_threads);
    row(tr("Fitness"), QStringLiteral("FITNESS"), m_fitness);
    row(tr("Abort"), QStringLiteral("ABORT"), m_abort);
    row(tr("Target fitness"), QStringLiteral("TARGET_FITNESS"), m_target);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_genes);
    layout->addLayout(form);
    layout->addStretch(1);

    // Each field writes its own key only: values the spin boxes would round stay exact.
    auto real = [this](QDoubleSpinBox* box, double ExperimentFile::*field) {
        connect(box, &QDoubleSpinBox::valueChanged, this, [this, field](double v) {
            if (!m_showing && m_experiment) {
                (*m_experiment).*field = v;
                change();
            }
        });
    };
    auto integer = [this](QSpinBox* box, int ExperimentFile::*field) {
        connect(box, &QSpinBox::valueChanged, this, [this, field](int v) {
            if (!m_showing && m_experiment) {
                (*m_experiment).*field = v;
                change();
            }
        });
    };
    real(m_crossover, &ExperimentFile::crossoverRate);
    real(m_mutation, &ExperimentFile::mutationRate);
    real(m_tournamentP, &ExperimentFile::tournamentP);
    real(m_creep, &ExperimentFile::creep);
    integer(m_elite, &ExperimentFile::numElite);
    integer(m_tournamentSize, &ExperimentFile::tournamentSize);
    integer(m_generations, &ExperimentFile::generations);
    integer(m_trials, &ExperimentFile::trials);
    integer(m_threads, &ExperimentFile::threads);
    // Before the field handler: shrinking the population first clamps elite and tournament size.
    connect(m_population, &QSpinBox::valueChanged, this, &ExperimentSettingsForm::updateBounds);
    integer(m_population, &ExperimentFile::populationSize);
    connect(m_maxSimTime, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (!m_showing && m_experiment) {
            m_experiment->maxSimTime = v > 0 ? std::optional<double>(v) : std::nullopt;
            change();
        }
    });
    connect(m_seed, &QLineEdit::textEdited, this, &ExperimentSettingsForm::checkSeed);
    connect(m_target, &QLineEdit::textEdited, this, &ExperimentSettingsForm::checkTarget);
    connect(m_fitness, &QLineEdit::textEdited, this, [this] { checkExpression(QStringLiteral("FITNESS")); });
    connect(m_abort, &QLineEdit::textEdited, this, [this] { checkExpression(QStringLiteral("ABORT")); });
    setExperiment(std::nullopt, {});
}

QDoubleSpinBox* ExperimentSettingsForm::rateBox(const QString& name, const QString& tip)
{
    auto* box = new QDoubleSpinBox(this);
    box->setObjectName(name);
    box->setRange(0, 1);
    box->setDecimals(3);
    box->setSingleStep(0.05);
    box->setToolTip(QStringLiteral("%1: %2").arg(name, tip));
    return box;
}

QSpinBox* ExperimentSettingsForm::countBox(const QString& name, int min, int max, const QString& tip)
{
    auto* box = new QSpinBox(this);
    box->setObjectName(name);
    box->setRange(min, max);
    box->setToolTip(QStringLiteral("%1: %2").arg(name, tip));
    return box;
}

QLabel* ExperimentSettingsForm::errorLabel(const QString& key)
{
    auto* label = new QLabel(this);
    label->setObjectName(key + QStringLiteral("_error"));
    label->setWordWrap(true);
    label->setStyleSheet(QStringLiteral("color: #c0262d;"));
    label->setVisible(false);
    return label;
}

void ExperimentSettingsForm::setExperiment(const std::optional<ExperimentFile>& experiment, const QStringList& variableNames)
{
    m_experiment = experiment;
    m_variableNames = variableNames;
    showValues();
}

void ExperimentSettingsForm::setTrialFunctionNames(const QStringList& names)
{
    if (names == m_trialFunctionNames)
        return;
    m_trialFunctionNames = names;
    if (m_experiment) {
        checkExpression(QStringLiteral("FITNESS"));
        checkExpression(QStringLiteral("ABORT"));
    }
}

void ExperimentSettingsForm::setVariableNames(const QStringList& variableNames)
{
    if (variableNames == m_variableNames)
        return;
    m_variableNames = variableNames;
    if (m_experiment) {
        checkExpression(QStringLiteral("FITNESS"));
        checkExpression(QStringLiteral("ABORT"));
    }
}

void ExperimentSettingsForm::setGeneNames(const QStringList& genes)
{
    if (!m_experiment)
        m_genes->setText(tr("Open an experiment (.exp) to evolve its genes."));
    else if (genes.isEmpty())
        m_genes->setText(tr("<b>No genes yet</b>: tick the variables to evolve in the Variables table."));
    else
        m_genes->setText(tr("<b>Genes</b> (set in the Variables table): %1").arg(genes.join(QStringLiteral(", ")).toHtmlEscaped()));
}

void ExperimentSettingsForm::showValues()
{
    m_showing = true;
    const ExperimentFile shown = m_experiment.value_or(ExperimentFile());
    // The population first, so that the elite and tournament bounds admit the file's values.
    m_population->setValue(shown.populationSize);
    updateBounds();
    m_crossover->setValue(shown.crossoverRate);
    m_mutation->setValue(shown.mutationRate);
    m_elite->setValue(shown.numElite);
    m_tournamentSize->setValue(shown.tournamentSize);
    m_tournamentP->setValue(shown.tournamentP);
    m_creep->setValue(shown.creep);
    m_generations->setValue(shown.generations);
    m_trials->setValue(shown.trials);
    m_threads->setValue(shown.threads);
    m_maxSimTime->setValue(shown.maxSimTime.value_or(0));
    m_seed->setText(QString::number(shown.seed));
    m_target->setText(shown.targetFitness ? VarFile::formatNumber(*shown.targetFitness) : QString());
    m_fitness->setText(shown.fitness);
    m_abort->setText(shown.abort);
    m_showing = false;
    for (QWidget* w : findChildren<QWidget*>())
        if (w != m_genes)
            w->setEnabled(m_experiment.has_value());
    setGeneNames(shown.genes);
    const bool wasValid = m_problems.isEmpty();
    m_problems.clear();
    for (QLabel* label : std::as_const(m_errorLabels))
        label->setVisible(false);
    if (m_experiment) {
        // Only the expressions can be wrong in a file that parsed (unknown names).
        m_showing = true;
        checkExpression(QStringLiteral("FITNESS"));
        checkExpression(QStringLiteral("ABORT"));
        m_showing = false;
    }
    if (wasValid != m_problems.isEmpty())
        Q_EMIT validityChanged(m_problems.isEmpty());
}

void ExperimentSettingsForm::updateBounds()
{
    const int population = m_population->value();
    m_elite->setMaximum(population - 1);
    m_tournamentSize->setMaximum(population);
}

void ExperimentSettingsForm::checkExpression(const QString& key)
{
    if (!m_experiment)
        return;
    const bool fitness = key == QStringLiteral("FITNESS");
    const QString text = (fitness ? m_fitness : m_abort)->text().trimmed();
    QString problem;
    if (text.isEmpty()) {
        if (fitness)
            problem = tr("FITNESS is empty: write the fitness as an expression, e.g. NR_OF_BLOCKS_DROPPED * 100");
    } else {
        QStringList names = FitnessExpression::metricNames();
        for (const QString& v : m_variableNames)
            if (!names.contains(v))
                names << v;
        names << m_trialFunctionNames;
        auto compiled = FitnessExpression::compile(text, names, QString(), 1, 1);
        if (!compiled)
            problem = compiled.error().column > 0 ? tr("column %1: %2").arg(compiled.error().column).arg(compiled.error().message)
                                                  : compiled.error().message;
    }
    setProblem(key, problem);
    if (!problem.isEmpty() && !(fitness && text.isEmpty()))
        return; // a wrong expression is never stored
    QString& field = fitness ? m_experiment->fitness : m_experiment->abort;
    if (field != text && !m_showing) {
        field = text;
        change();
    }
}

void ExperimentSettingsForm::checkSeed()
{
    const QString text = m_seed->text().trimmed();
    bool ok = false;
    const quint64 seed = text.toULongLong(&ok);
    if (!ok) {
        setProblem(QStringLiteral("SEED"), text.isEmpty() ? tr("SEED is empty: give a whole number, e.g. 1")
                                                          : tr("SEED must be a whole number from 0 to %1").arg(std::numeric_limits<quint64>::max()));
        return;
    }
    setProblem(QStringLiteral("SEED"), QString());
    if (m_experiment && m_experiment->seed != seed) {
        m_experiment->seed = seed;
        change();
    }
}

void ExperimentSettingsForm::checkTarget()
{
    const QString text = m_target->text().trimmed();
    std::optional<double> target;
    if (!text.isEmpty()) {
        const auto v = VarFile::parseNumber(text);
        if (!v || !std::isfinite(*v)) {
            setProblem(QStringLiteral("TARGET_FITNESS"), tr("TARGET_FITNESS must be a number such as 95.5, or empty for none"));
            return;
        }
        target = *v;
    }
    setProblem(QStringLiteral("TARGET_FITNESS"), QString());
    if (m_experiment && m_experiment->targetFitness != target) {
        m_experiment->targetFitness = target;
        change();
    }
}

void ExperimentSettingsForm::setProblem(const QString& key, const QString& message)
{
    const bool wasValid = m_problems.isEmpty();
    if (message.isEmpty())
        m_problems.remove(key);
    else
        m_problems.insert(key, message);
    if (QLabel* label = m_errorLabels.value(key)) {
        label->setText(message);
        label->setVisible(!message.isEmpty());
    }
    if (wasValid != m_problems.isEmpty())
        Q_EMIT validityChanged(m_problems.isEmpty());
}

QStringList ExperimentSettingsForm::problems() const
{
    QStringList out;
    for (auto it = m_problems.cbegin(); it != m_problems.cend(); ++it)
        out << QStringLiteral("%1: %2").arg(it.key(), it.value());
    return out;
}

void ExperimentSettingsForm::applyTo(ExperimentFile& target) const
{
    if (m_experiment)
        copySettings(*m_experiment, target);
}

void ExperimentSettingsForm::copySettings(const ExperimentFile& from, ExperimentFile& to)
{
    to.crossoverRate = from.crossoverRate;
    to.mutationRate = from.mutationRate;
    to.numElite = from.numElite;
    to.populationSize = from.populationSize;
    to.tournamentSize = from.tournamentSize;
    to.tournamentP = from.tournamentP;
    to.creep = from.creep;
    to.generations = from.generations;
    to.trials = from.trials;
    to.seed = from.seed;
    to.threads = from.threads;
    to.maxSimTime = from.maxSimTime;
    to.targetFitness = from.targetFitness;
    to.fitness = from.fitness;
    to.abort = from.abort;
}

void ExperimentSettingsForm::change()
{
    Q_EMIT edited();
}

} // namespace bebal
