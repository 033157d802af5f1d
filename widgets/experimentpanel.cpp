#include "widgets/experimentpanel.h"

#include "core/formats/textio.h"

#include "widgets/experimentsettingsform.h"
#include "widgets/fitnesschart.h"
#include "widgets/populationmodel.h"
#include "widgets/populationtable.h"

#include <QCheckBox>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QVBoxLayout>
#include <algorithm>

namespace bebal {

namespace {

QString duration(double seconds)
{
    if (seconds < 60)
        return ExperimentPanel::tr("%1 s").arg(static_cast<int>(seconds + 0.5));
    const int s = static_cast<int>(seconds + 0.5);
    if (s < 3600)
        return ExperimentPanel::tr("%1 min %2 s").arg(s / 60).arg(s % 60);
    return ExperimentPanel::tr("%1 h %2 min").arg(s / 3600).arg((s / 60) % 60);
}

QPushButton* button(const QString& text, const QString& name, const QString& tip, QWidget* parent)
{
    auto* b = new QPushButton(text, parent);
    b->setObjectName(name);
    b->setToolTip(tip);
    return b;
}

} // namespace

ExperimentPanel::ExperimentPanel(QWidget* parent)
    : QWidget(parent), m_form(new ExperimentSettingsForm(this)), m_chart(new FitnessChart(this)),
      m_population(new PopulationModel(this)), m_table(new PopulationTable(m_population, this)),
      m_start(button(tr("Start"), QStringLiteral("start"), tr("Evolve the experiment's genes: a new run in LOG_FOLDER/run_NNNN"), this)),
      m_pause(button(tr("Pause"), QStringLiteral("pause"), tr("Pause the evolution after the running trials (again to continue)"), this)),
      m_stop(button(tr("Stop"), QStringLiteral("stop"), tr("Stop after the running trials; the checkpoint keeps the last completed generation"), this)),
      m_resume(button(tr("Resume…"), QStringLiteral("resume"), tr("Continue a stopped or killed run from its folder's checkpoint"), this)),
      m_exportBest(button(tr("Export Best .var…"), QStringLiteral("exportBest"), tr("Save the variables with the best individual's genes"), this)),
      m_openBest(button(tr("Open Best Controller"), QStringLiteral("openBest"),
                        tr("Load the best individual's controller (best.xml, with its evolved structure) into the behaviour editor, unsaved"), this)),
      m_exportCsv(button(tr("Export Results CSV…"), QStringLiteral("exportCsv"), tr("Save a copy of the run's results.csv"), this)),
      m_exportChart(button(tr("Export Chart…"), QStringLiteral("exportChart"), tr("Save the fitness chart as a PNG image, an SVG drawing or a CSV table"), this)),
      m_progress(new QProgressBar(this)), m_counters(new QLabel(this)), m_status(new QLabel(this))
{
    setObjectName(QStringLiteral("experimentPanel"));
    m_pause->setCheckable(true);
    m_progress->setRange(0, 1000);
    m_progress->setTextVisible(false);
    m_progress->setMaximumHeight(fontMetrics().height());
    m_counters->setObjectName(QStringLiteral("counters"));
    m_counters->setMinimumWidth(fontMetrics().horizontalAdvance(QStringLiteral("generation 000/000 · individual 000/000 · ETA 00 min 00 s")));
    m_status->setObjectName(QStringLiteral("status"));
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto* formArea = new QScrollArea(this);
    formArea->setWidget(m_form);
    formArea->setWidgetResizable(true);
    formArea->setFrameShape(QFrame::NoFrame);
    formArea->setMinimumWidth(m_form->sizeHint().width() + 16);
    // The chart keeps its height; the form scrolls in its own pane instead.
    m_chart->setMinimumHeight(kMinChartHeight);
    formArea->setMinimumHeight(0);
    m_table->setMinimumHeight(0);
    auto* split = new QSplitter(Qt::Horizontal, this);
    split->addWidget(formArea);
    split->addWidget(m_chart);
    split->addWidget(m_table);
    split->setStretchFactor(0, 0);
    split->setStretchFactor(1, 3);
    split->setStretchFactor(2, 2);
    split->setChildrenCollapsible(false);
    split->setSizes({formArea->minimumWidth(), 560, 420});

    auto* controls = new QHBoxLayout;
    for (QPushButton* b : {m_start, m_pause, m_stop, m_resume})
        controls->addWidget(b);
    controls->addWidget(m_progress, 1);
    controls->addWidget(m_counters);
    auto* exports = new QHBoxLayout;
    exports->addWidget(m_status, 1);
    addAnalysisControls(exports);
    for (QPushButton* b : {m_openBest, m_exportBest, m_exportCsv, m_exportChart})
        exports->addWidget(b);
    // Everything scrolls inside the panel, so that a dock tabbed with the log can be as low as the log.
    auto* content = new QWidget;
    auto* layout = new QVBoxLayout(content);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->setSpacing(4);
    layout->addLayout(controls);
    layout->addWidget(split, 1);
    layout->addLayout(exports);
    auto* scroll = new QScrollArea(this);
    scroll->setObjectName(QStringLiteral("experimentScroll"));
    scroll->setWidget(content);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->addWidget(scroll);

    connect(m_form, &ExperimentSettingsForm::edited, this, &ExperimentPanel::experimentEdited);
    connect(m_form, &ExperimentSettingsForm::validityChanged, this, &ExperimentPanel::updateButtons);
    connect(m_start, &QPushButton::clicked, this, &ExperimentPanel::startRequested);
    connect(m_pause, &QPushButton::clicked, this, [this](bool checked) { Q_EMIT pauseRequested(checked); });
    connect(m_stop, &QPushButton::clicked, this, &ExperimentPanel::stopRequested);
    connect(m_resume, &QPushButton::clicked, this, &ExperimentPanel::chooseResumeFolder);
    connect(m_exportBest, &QPushButton::clicked, this, &ExperimentPanel::exportBestDialog);
    connect(m_openBest, &QPushButton::clicked, this,
            [this] { Q_EMIT openBestControllerRequested(QDir(m_info.runDirectory).filePath(QStringLiteral("best.xml"))); });
    connect(m_exportCsv, &QPushButton::clicked, this, &ExperimentPanel::exportCsvDialog);
    connect(m_exportChart, &QPushButton::clicked, this, &ExperimentPanel::exportChartDialog);
    connect(m_table, &PopulationTable::replayRequested, this, &ExperimentPanel::replayRequested);
    updateButtons();
    updateProgress();
}

int ExperimentPanel::comfortableHeight() const
{
    // The content's minimum: the buttons' rows, the margins and the splitter row, which is as
    // low as the chart allows (the form and the table scroll).
    const auto* scroll = findChild<QScrollArea*>(QStringLiteral("experimentScroll"));
    if (!scroll || !scroll->widget() || !scroll->widget()->layout())
        return kMinChartHeight;
    return scroll->widget()->layout()->minimumSize().height();
}

void ExperimentPanel::addAnalysisControls(QHBoxLayout* row)
{
    m_trends = new QCheckBox(tr("Trends"), this);
    m_trends->setObjectName(QStringLiteral("trends"));
    m_trends->setToolTip(tr("Linear trend lines (least squares over the generations) on min, avg and max"));
    m_trends->setChecked(m_chart->trendsVisible());
    connect(m_trends, &QCheckBox::toggled, m_chart, &FitnessChart::setTrendsVisible);
    auto* compare = button(tr("Compare Runs…"), QStringLiteral("compareRuns"),
                           tr("Overlay several runs' fitness, or show mean ± sd bands over seeds"), this);
    connect(compare, &QPushButton::clicked, this, [this] { Q_EMIT compareRequested(m_info.runDirectory); });
    auto* heat = button(tr("Heat Map…"), QStringLiteral("heatMap"), tr("Where the robots of a run or a generation spent their time"), this);
    connect(heat, &QPushButton::clicked, this, [this] { Q_EMIT heatMapRequested(m_info.runDirectory); });
    row->insertWidget(0, heat);
    row->insertWidget(0, compare);
    row->insertWidget(0, m_trends);
}

void ExperimentPanel::setExperiment(const std::optional<ExperimentFile>& experiment, const QStringList& variableNames)
{
    m_form->setExperiment(experiment, variableNames);
    if (experiment)
        m_chart->setGenerationCount(experiment->generations);
    updateButtons();
}

void ExperimentPanel::setRunState(RunState state)
{
    m_state = state;
    updateButtons();
    updateProgress();
}

void ExperimentPanel::runStarted(const EvolutionRunInfo& info)
{
    m_info = info;
    m_best = {};
    for (const GenerationStats& g : info.history)
        if (m_best.generation < 1 || g.maxFitness > m_best.fitness)
            m_best = {g.generation, g.bestIndividual, g.maxFitness, g.best};
    m_firstGeneration = info.history.empty() ? 1 : info.history.back().generation + 1;
    m_generation = m_firstGeneration;
    m_done = 0;
    m_clock.start();
    m_chart->setGenerationCount(info.generations);
    m_chart->setHistory(info.history);
    m_population->setGeneNames(info.geneNames);
    m_population->setFitnessBreakdown(info.fitnessExpression, info.fitnessParts, info.fitnessPartsAreSum);
    showStatus(info.history.empty() ? tr("Evolving into %1").arg(QDir::toNativeSeparators(info.runDirectory))
                                    : tr("Resumed %1 after generation %2").arg(QDir::toNativeSeparators(info.runDirectory)).arg(m_firstGeneration - 1));
    updateButtons();
    updateProgress();
}

void ExperimentPanel::generationStarted(int generation, const Population& genomes)
{
    m_population->startGeneration(generation, genomes);
}

void ExperimentPanel::individualDone(int generation, int individual, const Evaluation& evaluation)
{
    m_population->addResult(generation, individual, evaluation);
    if (generation == m_generation)
        m_done = std::min(m_done + 1, m_info.populationSize);
    updateProgress();
}

void ExperimentPanel::generationDone(const GenerationStats& stats)
{
    m_chart->appendGeneration(stats);
    if (m_best.generation < 1 || stats.maxFitness > m_best.fitness)
        m_best = {stats.generation, stats.bestIndividual, stats.maxFitness, stats.best};
    m_generation = stats.generation + 1;
    m_done = 0;
    updateButtons();
    updateProgress();
}

void ExperimentPanel::runFinished(const QString& summary, bool failed)
{
    showStatus(summary, failed);
    updateButtons();
    updateProgress();
}

void ExperimentPanel::showStatus(const QString& text, bool error)
{
    m_status->setText(text);
    m_status->setStyleSheet(error ? QStringLiteral("color: #c0262d;") : QString());
}

QString ExperimentPanel::statusText() const
{
    return m_status->text();
}

double ExperimentPanel::progress() const
{
    const int left = m_info.generations - m_firstGeneration + 1;
    if (m_info.runDirectory.isEmpty() || left <= 0)
        return m_info.runDirectory.isEmpty() ? 0.0 : 1.0;
    const double done = (m_generation - m_firstGeneration) + m_done / double(std::max(1, m_info.populationSize));
    return std::clamp(done / left, 0.0, 1.0);
}

QString ExperimentPanel::progressText() const
{
    return m_counters->text();
}

void ExperimentPanel::updateProgress()
{
    if (m_info.runDirectory.isEmpty()) {
        m_progress->setValue(0);
        m_counters->setText(tr("no run yet"));
        return;
    }
    const double fraction = progress();
    m_progress->setValue(static_cast<int>(fraction * 1000 + 0.5));
    const int shownGeneration = std::min(m_generation, m_info.generations);
    QString text = tr("generation %1/%2 · individual %3/%4")
                       .arg(shownGeneration)
                       .arg(m_info.generations)
                       .arg(m_generation > m_info.generations ? m_info.populationSize : m_done)
                       .arg(m_info.populationSize);
    if (m_state == RunState::Running && fraction > 0 && fraction < 1) {
        const double elapsed = m_clock.nsecsElapsed() / 1e9;
        text += tr(" · ETA %1").arg(duration(elapsed * (1 - fraction) / fraction));
    } else if (m_state == RunState::Paused) {
        text += tr(" · paused");
    } else if (m_state == RunState::Stopping) {
        text += tr(" · stopping");
    }
    m_counters->setText(text);
}

void ExperimentPanel::updateButtons()
{
    const bool idle = m_state == RunState::Idle;
    const bool startable = idle && m_form->hasExperiment() && m_form->problems().isEmpty();
    m_start->setEnabled(startable);
    m_start->setToolTip(startable || !idle ? tr("Evolve the experiment's genes: a new run in LOG_FOLDER/run_NNNN")
                        : !m_form->hasExperiment() ? tr("Open an experiment (.exp) to evolve")
                                                   : tr("Fix the settings first: %1").arg(m_form->problems().join(QStringLiteral("; "))));
    m_resume->setEnabled(startable);
    m_pause->setEnabled(m_state == RunState::Running || m_state == RunState::Paused);
    m_pause->setChecked(m_state == RunState::Paused);
    m_pause->setText(m_state == RunState::Paused ? tr("Continue") : tr("Pause"));
    m_stop->setEnabled(m_state == RunState::Running || m_state == RunState::Paused);
    m_form->setEnabled(idle);
    m_exportBest->setEnabled(m_best.generation >= 1);
    // Only runs that evolve structure write best.xml (a parameter run's best is its best.var).
    m_openBest->setEnabled(m_best.generation >= 1 && !m_info.runDirectory.isEmpty()
                           && QFileInfo::exists(QDir(m_info.runDirectory).filePath(QStringLiteral("best.xml"))));
    m_exportCsv->setEnabled(!m_info.runDirectory.isEmpty());
    m_exportChart->setEnabled(m_chart->pointCount() > 0);
}

std::optional<QString> ExperimentPanel::exportBestVar(const QString& path) const
{
    if (m_best.generation < 1)
        return tr("no generation has been evaluated yet: start a run first");
    VarFile vars = m_info.variables;
    // Structure genes ("rank:…", "on:…") are no variables: the run's best.xml holds them.
    for (qsizetype i = 0; i < m_info.geneNames.size() && static_cast<size_t>(i) < m_best.genes.size(); ++i)
        if (vars.contains(m_info.geneNames[i]))
            vars.setValue(m_info.geneNames[i], m_best.genes[static_cast<size_t>(i)]);
    return vars.save(path);
}

std::optional<QString> ExperimentPanel::exportResultsCsv(const QString& path) const
{
    if (m_info.runDirectory.isEmpty())
        return tr("there is no run yet: start one first");
    const QString from = QDir(m_info.runDirectory).filePath(QStringLiteral("results.csv"));
    QFile in(from);
    if (!in.open(QIODevice::ReadOnly))
        return tr("cannot read '%1': %2").arg(from, in.errorString());
    const QByteArray bytes = in.readAll();
    if (auto saved = saveBytes(path, bytes); !saved)
        return saved.error();
    return std::nullopt;
}

void ExperimentPanel::report(const std::optional<QString>& error, const QString& done)
{
    if (error) {
        showStatus(*error, true);
        Q_EMIT message(QtCriticalMsg, *error);
    } else {
        showStatus(done);
        Q_EMIT message(QtInfoMsg, done);
    }
}

void ExperimentPanel::chooseResumeFolder()
{
    QString start = m_info.runDirectory;
    if (start.isEmpty() && m_form->hasExperiment()) {
        const ExperimentFile& e = m_form->experiment();
        start = e.resolve(e.logFolder.isEmpty() ? QStringLiteral("log") : e.logFolder);
    }
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Resume Run"), start);
    if (!dir.isEmpty())
        Q_EMIT resumeRequested(dir);
}

void ExperimentPanel::exportBestDialog()
{
    const QString start = QDir(m_info.runDirectory).filePath(QStringLiteral("best.var"));
    const QString path = QFileDialog::getSaveFileName(this, tr("Export Best Individual"), start, tr("Variables (*.var)"));
    if (!path.isEmpty())
        report(exportBestVar(path), tr("exported the best individual (fitness %1) to %2").arg(m_best.fitness).arg(path));
}

void ExperimentPanel::exportCsvDialog()
{
    const QString start = QDir(m_info.runDirectory).filePath(QStringLiteral("results.csv"));
    const QString path = QFileDialog::getSaveFileName(this, tr("Export Results"), start, tr("CSV files (*.csv)"));
    if (!path.isEmpty())
        report(exportResultsCsv(path), tr("exported the results to %1").arg(path));
}

void ExperimentPanel::exportChartDialog()
{
    QString filter = tr("PNG images (*.png)");
    const QString start = QDir(m_info.runDirectory).filePath(QStringLiteral("fitness.png"));
    QString path = QFileDialog::getSaveFileName(this, tr("Export Chart"), start,
                                                tr("PNG images (*.png);;SVG drawings (*.svg);;CSV tables (*.csv)"), &filter);
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += filter.contains(QStringLiteral("svg")) ? QStringLiteral(".svg")
                : filter.contains(QStringLiteral("csv")) ? QStringLiteral(".csv") : QStringLiteral(".png");
    report(m_chart->exportTo(path), tr("exported the chart to %1").arg(path));
}

} // namespace bebal
