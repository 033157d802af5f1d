#include "app/studio/evolutionhost.h"

#include "core/control/threadhandoff.h"
#include "core/evolve/checkpoint.h"
#include "core/evolve/geneticoperators.h"
#include "core/evolve/movementrecorder.h"

#include <QDir>
#include <QThread>
#include <algorithm>
#include <cerrno>

#include <sys/resource.h>
#include <unistd.h>

namespace bebal {

namespace {

/// Makes the calling thread (and the threads it creates, which inherit the value on Linux)
/// nicer than the GUI thread, so that the GUI wins a shared core.
void beNice()
{
    errno = 0;
    const int current = getpriority(PRIO_PROCESS, static_cast<id_t>(gettid()));
    if (errno == 0)
        (void)setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), std::max(current, EvolutionHost::kNiceness));
}

QString joined(const Diagnostics& diagnostics)
{
    QStringList lines;
    for (const Diagnostic& d : diagnostics)
        if (d.severity == Diagnostic::Severity::Error)
            lines << d.toString();
    return lines.join(u'\n');
}

/// The generation after `last` (1-based) will be evaluated (Evolution's own stopping rule).
bool continuesAfter(const ExperimentFile& s, int last, double maxFitness)
{
    if (s.targetFitness && maxFitness >= *s.targetFitness)
        return false;
    return last < s.generations;
}

} // namespace

EvolutionHost::EvolutionHost(QObject* parent) : QObject(parent)
{
    m_flushTimer.setSingleShot(true);
    m_flushTimer.setInterval(kFlushMs);
    connect(&m_flushTimer, &QTimer::timeout, this, &EvolutionHost::flush);
}

EvolutionHost::~EvolutionHost()
{
    if (m_thread) {
        m_evolution->requestStop();
        m_thread->wait();
        tsanAcquire(&m_result);
        delete m_thread;
    }
}

std::optional<QString> EvolutionHost::start(LoadedExperiment experiment)
{
    if (isBusy())
        return tr("an evolution is already running: stop it first");
    auto evaluator = TrialEvaluator::create(experiment);
    if (!evaluator)
        return joined(evaluator.error());
    auto loaded = std::make_unique<LoadedExperiment>(std::move(experiment));
    auto evolution = Evolution::create(loaded->settings, loaded->run.variables, *evaluator, loaded->run.inputFiles);
    if (!evolution)
        return evolution.error();
    evolution->setController(loaded->run.document, loaded->structure);
    launch(std::move(*evolution), std::move(loaded), std::move(*evaluator), {});
    return std::nullopt;
}

std::optional<QString> EvolutionHost::resume(const QString& runDirectory, LoadedExperiment experiment)
{
    if (isBusy())
        return tr("an evolution is already running: stop it first");
    auto checkpoint = Checkpoint::load(runDirectory);
    if (!checkpoint)
        return tr("cannot resume '%1': %2").arg(runDirectory, checkpoint.error());
    auto evaluator = TrialEvaluator::create(experiment);
    if (!evaluator)
        return joined(evaluator.error());
    auto loaded = std::make_unique<LoadedExperiment>(std::move(experiment));
    auto evolution = Evolution::resume(runDirectory, loaded->settings, loaded->run.variables, *evaluator, loaded->run.inputFiles);
    if (!evolution)
        return evolution.error();
    evolution->setController(loaded->run.document, loaded->structure);
    launch(std::move(*evolution), std::move(loaded), std::move(*evaluator), checkpoint->fitness);
    return std::nullopt;
}

void EvolutionHost::launch(Evolution evolution, std::unique_ptr<LoadedExperiment> experiment, std::shared_ptr<TrialEvaluator> evaluator,
                           const std::vector<double>& lastFitness)
{
    m_experiment = std::move(experiment);
    m_evaluator = std::move(evaluator);
    m_evolution = std::make_unique<Evolution>(std::move(evolution));
    m_stopRequested = false;
    m_runDirectory = m_evolution->runDirectory();
    const ExperimentFile& settings = m_evolution->settings();
    {
        std::lock_guard lock(m_fitnessMutex);
        m_fitness.assign(static_cast<size_t>(settings.populationSize), 0.0);
    }

    m_evolution->setOnIndividual([this](int generation, int individual, const Evaluation& evaluation) {
        {
            std::lock_guard lock(m_fitnessMutex);
            if (individual >= 0 && static_cast<size_t>(individual) < m_fitness.size())
                m_fitness[static_cast<size_t>(individual)] = evaluation.failed ? 0.0 : evaluation.fitness;
        }
        post(IndividualEvent{generation, individual, evaluation});
    });
    auto movement = std::make_shared<const MovementRecorder>(m_evaluator, settings, m_runDirectory);
    if (movement->active())
        post(LogEvent{tr("movement logs (LOG_MOVEMENT %1) go to %2")
                          .arg(movement->mode() == MovementRecorder::Mode::All ? QStringLiteral("all") : QStringLiteral("best"),
                               QDir::toNativeSeparators(MovementRecorder::folder(m_runDirectory)))});
    m_evolution->setOnGeneration([this, movement](const GenerationStats& stats) {
        post(stats);
        if (auto error = movement->record(stats, m_evolution->population(), m_evolution->threadCount()))
            post(LogEvent{tr("movement log of generation %1 failed: %2").arg(stats.generation).arg(*error)});
        // The engine breeds the next generation the documented way (breed() seeded with
        // breedingSeed(SEED, g + 1)) from this one; doing the same here shows its genes while
        // its individuals are still being evaluated. This runs on run()'s thread, between
        // generations, where the engine's state may be read.
        const ExperimentFile& s = m_evolution->settings();
        std::vector<double> fitness;
        {
            std::lock_guard lock(m_fitnessMutex);
            fitness = m_fitness;
            std::fill(m_fitness.begin(), m_fitness.end(), 0.0);
        }
        if (m_stopRequested.load() || !continuesAfter(s, stats.generation, stats.maxFitness))
            return;
        Random rng(breedingSeed(s.seed, stats.generation + 1));
        post(GenerationStartEvent{stats.generation + 1, breed(m_evolution->population(), fitness, s, rng)});
    });
    m_evolution->setOnLog([this](const QString& text) { post(LogEvent{text}); });

    // What the GUI hears first: the run, and the genes of the first generation to evaluate.
    Q_EMIT runStarted(m_runDirectory, settings, m_evolution->history());
    const int last = m_evolution->lastGeneration();
    if (last < 1) {
        Q_EMIT generationStarted(1, m_evolution->population());
    } else if (continuesAfter(settings, last, m_evolution->history().back().maxFitness)) {
        Random rng(breedingSeed(settings.seed, last + 1));
        Q_EMIT generationStarted(last + 1, breed(m_evolution->population(), lastFitness, settings, rng));
    }

    m_thread = QThread::create([this] {
        beNice();
        m_result = m_evolution->run();
        // QThread::wait() synchronises through a QMutex that ThreadSanitizer cannot see.
        tsanRelease(&m_result);
    });
    m_thread->setObjectName(QStringLiteral("evolution"));
    connect(m_thread, &QThread::finished, this, &EvolutionHost::threadDone);
    setState(State::Running);
    m_thread->start();
}

void EvolutionHost::setPaused(bool paused)
{
    if (!m_thread || m_state == State::Stopping)
        return;
    m_evolution->setPaused(paused);
    setState(paused ? State::Paused : State::Running);
}

void EvolutionHost::stop()
{
    if (!m_thread || m_state == State::Stopping)
        return;
    m_stopRequested = true;
    m_evolution->requestStop();
    setState(State::Stopping);
}

std::optional<LiveRun> EvolutionHost::replayRun(int generation, int individual, const Genome& genes, int trial) const
{
    if (!m_experiment || !m_evaluator)
        return std::nullopt;
    const ExperimentFile& s = m_experiment->settings;
    LiveRun run;
    run.setup = m_evaluator->setupFor(genes); // with structure genes: the individual's own controller
    run.variables = m_evaluator->variablesFor(genes);
    run.seed = trialSeed(s.seed, generation, individual, trial);
    run.intervalReal = s.simIntervalReal ? *s.simIntervalReal / 1000.0 : 0.0;
    // Movement logs of a replay go where `bebal replay` writes them, under the same names.
    run.movementFolder = MovementRecorder::folder(m_runDirectory);
    run.movementFileName = [generation, individual, trial](const QString& robot) {
        return MovementRecorder::individualFileName(generation, individual, trial, robot);
    };
    return run;
}

void EvolutionHost::post(Event event)
{
    std::lock_guard lock(m_queueMutex);
    m_queue.push_back(std::move(event));
    if (m_flushPosted)
        return;
    m_flushPosted = true;
    // Coalesce: the GUI thread starts the flush timer once per batch.
    postTo(this, [this] {
        if (!m_flushTimer.isActive())
            m_flushTimer.start();
    });
}

void EvolutionHost::flush()
{
    std::vector<Event> events;
    {
        std::lock_guard lock(m_queueMutex);
        events.swap(m_queue);
        m_flushPosted = false;
    }
    for (const Event& e : events) {
        if (const auto* i = std::get_if<IndividualEvent>(&e))
            Q_EMIT individualDone(i->generation, i->individual, i->evaluation);
        else if (const auto* g = std::get_if<GenerationStartEvent>(&e))
            Q_EMIT generationStarted(g->generation, g->genomes);
        else if (const auto* stats = std::get_if<GenerationStats>(&e))
            Q_EMIT generationDone(*stats);
        else if (const auto* l = std::get_if<LogEvent>(&e))
            Q_EMIT log(l->text);
    }
}

void EvolutionHost::threadDone()
{
    // run() has returned: everything it posted is queued, and joining is immediate.
    m_thread->wait();
    tsanAcquire(&m_result);
    delete m_thread;
    m_thread = nullptr;
    m_flushTimer.stop();
    flush();
    std::optional<Evolution::Outcome> outcome;
    QString error;
    if (m_result)
        outcome = *m_result;
    else
        error = m_result.error();
    setState(State::Idle);
    Q_EMIT finished(outcome, error, m_evolution->lastGeneration(), m_evolution->best());
}

void EvolutionHost::setState(State state)
{
    if (state == m_state)
        return;
    m_state = state;
    Q_EMIT stateChanged(state);
}

} // namespace bebal
