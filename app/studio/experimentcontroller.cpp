#include "app/studio/experimentcontroller.h"

#include "app/studio/documentcontroller.h"
#include "core/experiment/experimentloader.h"
#include "core/experiment/trialfunctionvalues.h"
#include "app/studio/evolutionhost.h"
#include "app/studio/simulationhost.h"
#include "core/control/threadhandoff.h"
#include "core/experiment/fitnessbreakdown.h"
#include "core/formats/behaviourdocument.h"
#include "widgets/experimentpanel.h"
#include "widgets/experimentsettingsform.h"
#include "widgets/variabletablemodel.h"

#include <QDir>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>
#include <algorithm>

namespace bebal {

namespace {

ExperimentPanel::RunState panelState(EvolutionHost::State s)
{
    switch (s) {
    case EvolutionHost::State::Idle:
        return ExperimentPanel::RunState::Idle;
    case EvolutionHost::State::Running:
        return ExperimentPanel::RunState::Running;
    case EvolutionHost::State::Paused:
        return ExperimentPanel::RunState::Paused;
    case EvolutionHost::State::Stopping:
        return ExperimentPanel::RunState::Stopping;
    }
    return ExperimentPanel::RunState::Idle;
}

/// The population table's fitness breakdown: FITNESS's parts (FitnessBreakdown), as the
/// evaluator splits it (the same expression over the same names).
void describeFitness(const QString& fitness, const QStringList& variables, EvolutionRunInfo& info)
{
    QStringList names = FitnessExpression::metricNames();
    for (const QString& v : variables)
        if (!names.contains(v))
            names << v;
    auto compiled = FitnessExpression::compile(fitness, names);
    if (fitness.isEmpty() || !compiled)
        return;
    const FitnessBreakdown breakdown = FitnessBreakdown::of(*compiled);
    info.fitnessExpression = fitness.simplified();
    for (const FitnessBreakdown::Part& p : breakdown.parts())
        info.fitnessParts << p.label;
    info.fitnessPartsAreSum = breakdown.kind() == FitnessBreakdown::Kind::Sum;
}

QString number(double v)
{
    return QString::number(v, 'g', 6);
}

} // namespace

ExperimentController::ExperimentController(std::shared_ptr<const Registry> registry, DocumentController* documents,
                                           VariableTableModel* variables, SimulationHost* simulation, ExperimentPanel* panel,
                                           QWidget* dialogParent, bool interactive, QObject* parent)
    : QObject(parent), m_registry(std::move(registry)), m_documents(documents), m_variables(variables), m_simulation(simulation),
      m_panel(panel), m_dialogParent(dialogParent), m_interactive(interactive), m_host(new EvolutionHost(this))
{
    // FITNESS and ABORT may name what plugins registered, as in bebal evolve.
    m_panel->settingsForm()->setTrialFunctionNames(TrialFunctionValues::names(*m_registry));
    connect(m_documents, &DocumentController::projectOpened, this, &ExperimentController::projectOpened);
    connect(m_documents, &DocumentController::projectClosed, this, &ExperimentController::projectClosed);
    connect(m_variables, &VariableTableModel::changed, this, &ExperimentController::variablesChanged);
    connect(m_panel, &ExperimentPanel::experimentEdited, this, &ExperimentController::formEdited);
    connect(m_panel, &ExperimentPanel::startRequested, this, &ExperimentController::start);
    connect(m_panel, &ExperimentPanel::resumeRequested, this, &ExperimentController::resume);
    connect(m_panel, &ExperimentPanel::pauseRequested, this, &ExperimentController::setPaused);
    connect(m_panel, &ExperimentPanel::stopRequested, this, &ExperimentController::stop);
    connect(m_panel, &ExperimentPanel::replayRequested, this, &ExperimentController::replay);
    connect(m_panel, &ExperimentPanel::message, this, &ExperimentController::message);

    connect(m_host, &EvolutionHost::stateChanged, m_panel, [this](EvolutionHost::State s) { m_panel->setRunState(panelState(s)); });
    connect(m_host, &EvolutionHost::runStarted, m_panel,
            [this](const QString& runDirectory, const ExperimentFile& settings, const std::vector<GenerationStats>& history) {
                EvolutionRunInfo info;
                info.runDirectory = runDirectory;
                info.geneNames = settings.genomeNames(); // GENES, then the structure genes (rank:…, on:…)
                info.generations = settings.generations;
                info.populationSize = settings.populationSize;
                info.history = history;
                info.variables = m_runVariables;
                describeFitness(settings.fitness, m_runVariables.names(), info);
                m_panel->runStarted(info);
            });
    connect(m_host, &EvolutionHost::generationStarted, m_panel, &ExperimentPanel::generationStarted);
    connect(m_host, &EvolutionHost::individualDone, m_panel, &ExperimentPanel::individualDone);
    connect(m_host, &EvolutionHost::generationDone, m_panel, &ExperimentPanel::generationDone);
    connect(m_host, &EvolutionHost::log, this, [this](const QString& text) {
        Q_EMIT message(text.contains(QStringLiteral(" failed")) ? QtWarningMsg : QtInfoMsg, tr("evolution: %1").arg(text));
    });
    connect(m_host, &EvolutionHost::finished, this, &ExperimentController::runFinished);
}

void ExperimentController::projectOpened(const Project& project)
{
    Q_UNUSED(project);
    const ExperimentFile* e = m_documents->experiment();
    m_panel->setExperiment(e ? std::optional<ExperimentFile>(*e) : std::nullopt,
                           m_documents->variables() ? m_documents->variables()->names() : QStringList());
}

void ExperimentController::projectClosed()
{
    m_panel->setExperiment(std::nullopt, {});
}

void ExperimentController::formEdited()
{
    if (ExperimentFile* e = m_documents->experiment()) {
        m_panel->settingsForm()->applyTo(*e);
        m_documents->documentsChanged();
    }
}

void ExperimentController::variablesChanged()
{
    // EditorPanels has just copied the variable table's experiment (GENES, GENE_RANGES) into
    // the documents, over the settings this form edits: put them back.
    ExperimentFile* e = m_documents->experiment();
    if (!e || !m_panel->settingsForm()->hasExperiment())
        return;
    m_panel->settingsForm()->applyTo(*e);
    m_documents->documentsChanged();
    m_panel->settingsForm()->setGeneNames(e->genes);
    m_panel->settingsForm()->setVariableNames(m_variables->varFile().names());
}

std::expected<LoadedExperiment, QString> ExperimentController::currentExperiment() const
{
    if (!m_documents->hasProject() || !m_documents->experiment())
        return std::unexpected(tr("open an experiment (.exp) to evolve"));
    ExperimentFile settings = *m_documents->experiment();
    m_panel->settingsForm()->applyTo(settings);
    auto loaded = experimentFromDocuments(m_documents->project(), *m_documents->behaviours(), *m_documents->variables(), settings,
                                          m_registry);
    if (!loaded) {
        QStringList lines;
        for (const Diagnostic& d : loaded.error())
            lines << d.toString();
        return std::unexpected(lines.join(u'\n'));
    }
    return std::move(*loaded);
}

bool ExperimentController::readyToRun()
{
    if (m_host->isBusy()) {
        fail(tr("an evolution is already running: stop it first"));
        return false;
    }
    if (const QStringList problems = m_panel->settingsForm()->problems(); !problems.isEmpty()) {
        fail(tr("fix the experiment settings first: %1").arg(problems.join(QStringLiteral("; "))));
        return false;
    }
    if (!m_interactive || !m_documents->isDirty())
        return true;
    QMessageBox box(QMessageBox::Question, tr("Evolve Unsaved Changes?"),
                    tr("The project has unsaved changes (%1).").arg(m_documents->unsavedParts().join(QStringLiteral(", "))),
                    QMessageBox::NoButton, m_dialogParent);
    box.setInformativeText(tr("The run will use the documents as they are in the editors. Its log and checkpoint name the "
                              "experiment file on disk, so save first to be able to resume the run later."));
    QPushButton* save = box.addButton(tr("Save and Evolve"), QMessageBox::AcceptRole);
    QPushButton* unsaved = box.addButton(tr("Evolve Without Saving"), QMessageBox::DestructiveRole);
    box.addButton(QMessageBox::Cancel);
    box.setDefaultButton(save);
    box.exec();
    if (box.clickedButton() == save)
        return m_documents->save();
    return box.clickedButton() == unsaved;
}

bool ExperimentController::start()
{
    return startRun(std::nullopt);
}

bool ExperimentController::startGenerations(int generations)
{
    return startRun(generations);
}

bool ExperimentController::startRun(std::optional<int> generations)
{
    if (!readyToRun())
        return false;
    auto loaded = currentExperiment();
    if (!loaded) {
        fail(tr("cannot evolve:\n%1").arg(loaded.error()));
        return false;
    }
    if (generations)
        loaded->settings.generations = std::max(1, *generations);
    m_runVariables = loaded->run.variables;
    if (auto error = m_host->start(std::move(*loaded))) {
        fail(tr("cannot evolve: %1").arg(*error));
        return false;
    }
    Q_EMIT message(QtInfoMsg, tr("evolving into %1").arg(QDir::toNativeSeparators(m_host->runDirectory())));
    return true;
}

bool ExperimentController::resume(const QString& runDirectory)
{
    if (!readyToRun())
        return false;
    auto loaded = currentExperiment();
    if (!loaded) {
        fail(tr("cannot resume:\n%1").arg(loaded.error()));
        return false;
    }
    m_runVariables = loaded->run.variables;
    if (auto error = m_host->resume(QFileInfo(runDirectory).absoluteFilePath(), std::move(*loaded))) {
        fail(*error);
        return false;
    }
    Q_EMIT message(QtInfoMsg, tr("resuming %1").arg(QDir::toNativeSeparators(m_host->runDirectory())));
    return true;
}

void ExperimentController::setPaused(bool paused)
{
    m_host->setPaused(paused);
    Q_EMIT statusMessage(paused ? tr("Evolution paused (running trials finish first)") : tr("Evolution continues"));
}

void ExperimentController::stop()
{
    m_host->stop();
    Q_EMIT statusMessage(tr("Stopping the evolution after the running trials…"));
}

bool ExperimentController::replay(int generation, int individual, const Genome& genes)
{
    auto run = m_host->replayRun(generation, individual, genes);
    if (!run) {
        fail(tr("nothing to replay: run an evolution first"));
        return false;
    }
    LiveSession* session = m_simulation->session();
    postTo(session, [session, r = *run] {
        session->load(r);
        session->play();
    });
    const QString text = tr("replaying generation %1, individual %2 (trial seed %3) in the world view")
                             .arg(generation)
                             .arg(individual)
                             .arg(run->seed);
    m_panel->showStatus(text);
    Q_EMIT message(QtInfoMsg, text);
    Q_EMIT statusMessage(text);
    return true;
}

void ExperimentController::runFinished(std::optional<Evolution::Outcome> outcome, const QString& error, int lastGeneration,
                                       const BestIndividual& best)
{
    QString summary;
    const QString bestText = best.generation >= 1 ? tr("best fitness %1 (generation %2, individual %3)")
                                                        .arg(number(best.fitness))
                                                        .arg(best.generation)
                                                        .arg(best.individual)
                                                  : QString();
    if (!outcome) {
        summary = tr("the evolution failed: %1; the last checkpoint is intact").arg(error);
    } else {
        switch (*outcome) {
        case Evolution::Outcome::Finished:
            summary = tr("finished after %n generation(s): %1", nullptr, lastGeneration).arg(bestText);
            break;
        case Evolution::Outcome::TargetReached:
            summary = tr("target fitness reached in generation %1: %2").arg(lastGeneration).arg(bestText);
            break;
        case Evolution::Outcome::Stopped:
            summary = lastGeneration < 1 ? tr("stopped before the first generation was completed (no checkpoint yet)")
                                         : tr("stopped; the checkpoint holds generation %1 (Resume… continues it): %2")
                                               .arg(lastGeneration)
                                               .arg(bestText);
            break;
        }
    }
    m_panel->runFinished(summary, !outcome.has_value());
    Q_EMIT message(outcome ? QtInfoMsg : QtCriticalMsg, summary);
    Q_EMIT statusMessage(summary);
}

void ExperimentController::fail(const QString& text)
{
    m_panel->showStatus(text.section(u'\n', 0, 1), true);
    Q_EMIT message(QtCriticalMsg, text);
    Q_EMIT statusMessage(text.section(u'\n', 0, 0));
}

} // namespace bebal
