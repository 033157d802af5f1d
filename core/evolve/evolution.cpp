#include "core/evolve/evolution.h"

#include "core/evolve/checkpoint.h"
#include "core/evolve/evaluatorpool.h"
#include "core/evolve/geneticoperators.h"
#include "core/evolve/runlog.h"
#include "core/evolve/watchedevaluator.h"
#include "core/formats/nearestname.h"

#include <QFileInfo>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cmath>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>

namespace bebal {

struct Evolution::State {
    ExperimentFile settings;
    VarFile vars;
    std::shared_ptr<const Evaluator> evaluator;
    std::optional<RunLog> log; ///< always set once create()/resume() succeeded
    QString experimentPath;
    QMap<QString, QString> fingerprint;

    int lastGeneration = 0;      ///< 1-based, 0 = none yet
    int savedGeneration = 0;     ///< the generation checkpoint.json holds, 0 = none
    Population population;       ///< of lastGeneration (the initial population while it is 0)
    std::vector<double> fitness; ///< of lastGeneration, as selection sees it: -inf for a failed individual
    std::vector<GenerationStats> history;
    BestIndividual best;
    std::optional<BehaviourDocument> document; ///< setController(): best.xml's template
    ControllerStructure structure;

    IndividualCallback onIndividual;
    GenerationCallback onGeneration;
    LogCallback onLog;
    std::optional<QString> ioError; ///< the first failed run.log write
    std::optional<QString> watchdog; ///< why the watchdog stopped the run

    // Reached from other threads: requestStop(), setPaused().
    mutable std::mutex control;
    EvaluatorPool* pool = nullptr; ///< the pool of the running run(), or nullptr
    bool stopRequested = false;
    bool paused = false;

    void message(const QString& text)
    {
        if (log) {
            if (auto error = log->log(text); error && !ioError)
                ioError = error;
        }
        if (onLog)
            onLog(text);
    }
    /// Every file the run read, with the SHA-256 it had when the run loaded it; a file is
    /// dropped from the map once its change has been reported.
    QMap<QString, QByteArray> watched;
    void watchFiles(const ExperimentFile& s, const QStringList& inputFiles)
    {
        QStringList files = inputFiles;
        if (!s.fileName().isEmpty())
            files.prepend(s.fileName());
        for (const QString& path : files)
            if (auto hash = Checkpoint::contentHash(path))
                watched.insert(path, *hash);
    }
    /// Says once per file, in run.log, that a file the run read has changed since.
    void noticeChangedFiles()
    {
        for (auto it = watched.begin(); it != watched.end();) {
            const auto now = Checkpoint::contentHash(it.key());
            if (now && *now == it.value()) {
                ++it;
                continue;
            }
            message(QStringLiteral("'%1' %2 since the run loaded it; the run goes on with the version it loaded "
                                   "(a resume or replay checks it against the run's fingerprint)")
                        .arg(it.key(), now ? u"changed on disk"_qs : u"can no longer be read"_qs));
            it = watched.erase(it);
        }
    }
    [[nodiscard]] bool stopping() const
    {
        std::lock_guard lock(control);
        return stopRequested;
    }
    [[nodiscard]] std::optional<Outcome> finishedAfter(int generation, const GenerationStats& stats) const
    {
        const bool anySucceeded = stats.failures < settings.populationSize;
        if (settings.targetFitness && anySucceeded && stats.maxFitness >= *settings.targetFitness)
            return Outcome::TargetReached;
        if (generation >= settings.generations)
            return Outcome::Finished;
        return std::nullopt;
    }
    [[nodiscard]] Checkpoint checkpoint() const
    {
        Checkpoint c;
        c.experiment = experimentPath;
        c.settings = fingerprint;
        c.geneNames = settings.genomeNames();
        c.generation = lastGeneration;
        c.population = population;
        // A failed individual is flagged, with fitness 0 in the file: JSON has no -inf.
        c.fitness = fitness;
        c.failed.assign(fitness.size(), false);
        for (std::size_t i = 0; i < fitness.size(); ++i)
            if (std::isinf(fitness[i]) && fitness[i] < 0) {
                c.failed[i] = true;
                c.fitness[i] = 0;
            }
        c.history = history;
        c.best = best;
        return c;
    }
    [[nodiscard]] Population breedGeneration(int generation) const
    {
        Random rng(breedingSeed(settings.seed, generation));
        return breed(population, fitness, settings, rng);
    }
    /// The generation's combined evaluations; nullopt if stopped, or if the watchdog gave up on
    /// a trial (then `watchdog` holds the message).
    std::optional<std::vector<Evaluation>> evaluate(const std::shared_ptr<EvaluatorPool>& pool,
                                                    const std::shared_ptr<const WatchedEvaluator>& watch, int generation,
                                                    const Population& current);
    std::optional<QString> record(int generation, const Population& current, std::vector<Evaluation> evaluations);
    void announce(Outcome outcome);
    std::expected<Outcome, QString> runGenerations();
};

namespace {

std::optional<QString> validate(const ExperimentFile& s, const VarFile& vars)
{
    if (s.genes.isEmpty())
        return QStringLiteral("GENES is empty: list the variables to evolve");
    if (s.geneRanges.size() != s.genes.size())
        return QStringLiteral("GENE_RANGES has %1 ranges for %2 genes: give one range per gene")
            .arg(s.geneRanges.size())
            .arg(s.genes.size());
    for (qsizetype i = 0; i < s.genes.size(); ++i) {
        if (!vars.contains(s.genes[i]))
            return QStringLiteral("gene '%1' is not a variable of the .var file").arg(s.genes[i]) +
                   didYouMean(s.genes[i], vars.names());
        if (s.genes.indexOf(s.genes[i]) != i)
            return QStringLiteral("gene '%1' is listed twice in GENES").arg(s.genes[i]);
        if (!(s.geneRanges[i].min <= s.geneRanges[i].max))
            return QStringLiteral("the range of gene '%1' has min > max").arg(s.genes[i]);
    }
    if (s.populationSize < 1)
        return QStringLiteral("POPULATION_SIZE must be at least 1");
    if (s.generations < 1)
        return QStringLiteral("GENERATIONS must be at least 1");
    if (s.trials < 1)
        return QStringLiteral("TRIALS must be at least 1");
    return std::nullopt;
}

QString absoluteExperimentPath(const ExperimentFile& s)
{
    return s.fileName().isEmpty() ? QString() : QFileInfo(s.fileName()).absoluteFilePath();
}

QString num(double v) { return VarFile::formatNumber(v); }

} // namespace

std::expected<Evolution, QString> Evolution::create(ExperimentFile settings, VarFile vars,
                                                    std::shared_ptr<const Evaluator> evaluator, QStringList inputFiles)
{
    Q_ASSERT(evaluator);
    if (auto error = validate(settings, vars))
        return std::unexpected(*error);
    auto s = std::make_unique<State>();
    auto fingerprint = Checkpoint::fingerprint(settings, vars, inputFiles);
    if (!fingerprint)
        return std::unexpected(fingerprint.error());
    s->fingerprint = std::move(*fingerprint);
    s->watchFiles(settings, inputFiles);
    s->experimentPath = absoluteExperimentPath(settings);
    Genome initial;
    for (const QString& gene : settings.genes)
        initial.push_back(*vars.value(gene));
    const QString folder = settings.resolve(settings.logFolder.isEmpty() ? u"log"_qs : settings.logFolder);
    auto log = RunLog::create(folder, settings.genomeNames());
    if (!log)
        return std::unexpected(log.error());
    s->log = std::move(*log);
    Random rng(breedingSeed(settings.seed, 1));
    s->population = initialPopulation(initial, settings.populationSize,
                                      {settings.geneRanges.constData(), static_cast<std::size_t>(settings.geneRanges.size())},
                                      settings.creep, rng);
    if (const GenomeLayout layout = genomeLayout(settings); layout.hasStructure()) {
        // Its own stream: the numeric genes are those of the same run without structure genes.
        Random structureRng(Random::mix(breedingSeed(settings.seed, 1), 0x57A6C7));
        appendInitialStructure(s->population, layout, structureRng);
    }
    s->settings = std::move(settings);
    s->vars = std::move(vars);
    s->evaluator = std::move(evaluator);
    const QString of = s->experimentPath.isEmpty() ? QString() : QStringLiteral(" of '%1'").arg(s->experimentPath);
    s->message(QStringLiteral("new run%1: population %2, %3 generations, %4 trials, seed %5")
                   .arg(of)
                   .arg(s->settings.populationSize)
                   .arg(s->settings.generations)
                   .arg(s->settings.trials)
                   .arg(s->settings.seed));
    if (s->ioError)
        return std::unexpected(*s->ioError);
    return Evolution(std::move(s));
}

std::expected<Evolution, QString> Evolution::resume(const QString& runDirectory, ExperimentFile settings, VarFile vars,
                                                    std::shared_ptr<const Evaluator> evaluator, QStringList inputFiles)
{
    Q_ASSERT(evaluator);
    if (auto error = validate(settings, vars))
        return std::unexpected(*error);
    auto checkpoint = Checkpoint::load(runDirectory);
    if (!checkpoint)
        return std::unexpected(checkpoint.error());
    const auto fingerprint = Checkpoint::fingerprint(settings, vars, inputFiles);
    if (!fingerprint)
        return std::unexpected(QStringLiteral("cannot resume '%1': %2").arg(runDirectory, fingerprint.error()));
    const QMap<QString, QString>& now = *fingerprint;
    if (const QStringList changed = Checkpoint::differences(checkpoint->settings, now); !changed.isEmpty())
        return std::unexpected(QStringLiteral("cannot resume '%1': the experiment changed since the run started (%2); "
                                              "restore the old values or start a new run")
                                   .arg(runDirectory, changed.join(u", "_qs)));
    if (static_cast<int>(checkpoint->population.size()) != settings.populationSize)
        return std::unexpected(QStringLiteral("cannot resume '%1': the checkpoint holds %2 individuals, POPULATION_SIZE is %3")
                                   .arg(runDirectory)
                                   .arg(checkpoint->population.size())
                                   .arg(settings.populationSize));
    auto log = RunLog::reopen(runDirectory, settings.genomeNames(), checkpoint->history);
    if (!log)
        return std::unexpected(log.error());

    auto s = std::make_unique<State>();
    s->fingerprint = now;
    s->watchFiles(settings, inputFiles);
    s->experimentPath = checkpoint->experiment;
    s->log = std::move(*log);
    s->lastGeneration = checkpoint->generation;
    s->savedGeneration = checkpoint->generation;
    s->population = std::move(checkpoint->population);
    s->fitness = std::move(checkpoint->fitness);
    for (std::size_t i = 0; i < checkpoint->failed.size() && i < s->fitness.size(); ++i)
        if (checkpoint->failed[i])
            s->fitness[i] = -std::numeric_limits<double>::infinity();
    s->history = std::move(checkpoint->history);
    s->best = std::move(checkpoint->best);
    s->settings = std::move(settings);
    s->vars = std::move(vars);
    s->evaluator = std::move(evaluator);
    s->message(QStringLiteral("resumed from the checkpoint of generation %1").arg(s->lastGeneration));
    if (s->ioError)
        return std::unexpected(*s->ioError);
    return Evolution(std::move(s));
}

Evolution::Evolution(std::unique_ptr<State> state) : m_state(std::move(state)) {}
Evolution::Evolution(Evolution&& other) noexcept = default;
Evolution& Evolution::operator=(Evolution&& other) noexcept = default;
Evolution::~Evolution() = default;

void Evolution::setOnIndividual(IndividualCallback callback) { m_state->onIndividual = std::move(callback); }
void Evolution::setOnGeneration(GenerationCallback callback) { m_state->onGeneration = std::move(callback); }
void Evolution::setOnLog(LogCallback callback) { m_state->onLog = std::move(callback); }
void Evolution::setController(BehaviourDocument document, ControllerStructure structure)
{
    m_state->document = std::move(document);
    m_state->structure = std::move(structure);
}

std::expected<Evolution::Outcome, QString> Evolution::run()
{
    auto result = m_state->runGenerations();
    std::lock_guard lock(m_state->control);
    m_state->stopRequested = false;
    return result;
}

void Evolution::requestStop()
{
    std::lock_guard lock(m_state->control);
    m_state->stopRequested = true;
    if (m_state->pool)
        m_state->pool->cancel();
}

void Evolution::setPaused(bool paused)
{
    std::lock_guard lock(m_state->control);
    m_state->paused = paused;
    if (m_state->pool)
        m_state->pool->setPaused(paused);
}

bool Evolution::isPaused() const
{
    std::lock_guard lock(m_state->control);
    return m_state->paused;
}

const QString& Evolution::runDirectory() const { return m_state->log->directory(); }
int Evolution::lastGeneration() const { return m_state->lastGeneration; }
const std::vector<GenerationStats>& Evolution::history() const { return m_state->history; }
const BestIndividual& Evolution::best() const { return m_state->best; }
const Population& Evolution::population() const { return m_state->population; }
const ExperimentFile& Evolution::settings() const { return m_state->settings; }

int Evolution::threadCount() const
{
    if (m_state->settings.threads > 0)
        return m_state->settings.threads;
    return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

std::expected<Evolution::Outcome, QString> Evolution::State::runGenerations()
{
    // Shared: if the watchdog abandons a trial that never returns, the pool outlives this call.
    const auto watch = std::make_shared<const WatchedEvaluator>(evaluator);
    const auto workers = std::make_shared<EvaluatorPool>(watch, settings.threads);
    {
        std::lock_guard lock(control);
        pool = workers.get();
        if (stopRequested)
            workers->cancel();
        workers->setPaused(paused);
    }
    // Declared after the pool, so destroyed before it: nobody reaches a dead pool.
    struct Detach {
        State& s;
        ~Detach()
        {
            std::lock_guard lock(s.control);
            s.pool = nullptr;
        }
    } detach{*this};

    watchdog.reset();
    int generation = 1;
    Population current;
    if (lastGeneration < 1) {
        current = population;
    } else {
        if (const auto outcome = finishedAfter(lastGeneration, history.back())) {
            announce(*outcome);
            return *outcome;
        }
        generation = lastGeneration + 1;
        current = breedGeneration(generation);
    }
    const int threads = workers->threadCount();
    message(QStringLiteral("evaluating generation %1 on %2 %3")
                .arg(generation)
                .arg(threads)
                .arg(threads == 1 ? u"thread"_qs : u"threads"_qs));

    for (;;) {
        auto evaluations = evaluate(workers, watch, generation, current);
        if (watchdog)
            return std::unexpected(*watchdog);
        if (!evaluations) {
            message(lastGeneration < 1
                        ? QStringLiteral("stopped during generation %1; no generation was completed").arg(generation)
                        : QStringLiteral("stopped during generation %1; the checkpoint holds generation %2")
                              .arg(generation)
                              .arg(lastGeneration));
            return Outcome::Stopped;
        }
        if (auto error = record(generation, current, std::move(*evaluations))) {
            // Every file is written whole (QSaveFile, or an append cut back on failure), so
            // what is on disk is the last generation that was saved, ready to be resumed.
            const QString held = savedGeneration < 1 ? u"no generation"_qs
                                                     : QStringLiteral("generation %1").arg(savedGeneration);
            const QString stopped = QStringLiteral("%1; the run is stopped: its checkpoint and logs hold %2, each file whole "
                                                   "(free some disk space, then resume the run)")
                                        .arg(*error, held);
            message(stopped);
            return std::unexpected(stopped);
        }
        if (const auto outcome = finishedAfter(generation, history.back())) {
            announce(*outcome);
            return *outcome;
        }
        if (stopping()) {
            message(QStringLiteral("stopped after generation %1").arg(generation));
            return Outcome::Stopped;
        }
        ++generation;
        current = breedGeneration(generation);
    }
}

namespace {

/// One generation's evaluations, shared between run()'s thread and the thread that waits in
/// EvaluatorPool::run(). If the watchdog gives up on a trial that never returns, run() goes on
/// without it and this stays alive, with the pool, until that trial returns (if ever).
struct Batch {
    Population genomes;                    ///< the jobs point into these
    std::vector<EvaluatorPool::Job> jobs;
    std::vector<Evaluation> results;
    std::size_t trials = 1;
    int generation = 1;
    std::unique_ptr<std::atomic<std::size_t>[]> remaining; ///< per individual: trials not yet done
    Evolution::IndividualCallback onIndividual;
    EvaluatorPool::JobDone done;
    std::mutex gate;        ///< held while onIndividual runs; `abandoned` is set under it
    bool abandoned = false; ///< run() has returned: report nothing more
    std::mutex mutex;
    std::condition_variable finished;
    bool over = false;      ///< guarded by mutex
    bool complete = false;  ///< guarded by mutex

    [[nodiscard]] std::span<const Evaluation> trialsOf(std::size_t i) const
    {
        return std::span<const Evaluation>(results).subspan(i * trials, trials);
    }
};

} // namespace

std::optional<std::vector<Evaluation>> Evolution::State::evaluate(const std::shared_ptr<EvaluatorPool>& workers,
                                                                  const std::shared_ptr<const WatchedEvaluator>& watch,
                                                                  int generation, const Population& current)
{
    const std::size_t n = current.size();
    auto batch = std::make_shared<Batch>();
    batch->genomes = current;
    batch->trials = static_cast<std::size_t>(settings.trials);
    batch->generation = generation;
    const std::size_t trials = batch->trials;
    batch->jobs.reserve(n * trials);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t t = 0; t < trials; ++t)
            batch->jobs.push_back({batch->genomes[i], trialSeed(settings.seed, generation, static_cast<int>(i), static_cast<int>(t))});
    }
    batch->results.resize(batch->jobs.size());
    if (onIndividual) {
        batch->onIndividual = onIndividual;
        batch->remaining = std::make_unique<std::atomic<std::size_t>[]>(n);
        for (std::size_t i = 0; i < n; ++i)
            batch->remaining[i].store(trials, std::memory_order_relaxed);
        // Owned by the batch and reaching only the batch: safe even after run() gave up on it.
        batch->done = [b = batch.get()](std::size_t job, const Evaluation&) {
            const std::size_t i = job / b->trials;
            // The worker finishing an individual's last trial reports it; acq_rel makes the
            // other trials' results (written by other workers) visible here.
            if (b->remaining[i].fetch_sub(1, std::memory_order_acq_rel) != 1)
                return;
            const std::lock_guard gate(b->gate);
            if (!b->abandoned)
                b->onIndividual(b->generation, static_cast<int>(i), combineTrials(b->trialsOf(i)));
        };
    }
    // The pool is waited for on a thread of its own so that this one can watch the clock.
    std::thread runner([workers, batch] {
        const bool complete = workers->run(batch->jobs, batch->results, batch->done);
        const std::lock_guard lock(batch->mutex);
        batch->over = true;
        batch->complete = complete;
        batch->finished.notify_all();
    });
    const double limit = settings.trialWallLimitSeconds();
    const auto poll = std::chrono::duration<double>(std::clamp(limit / 8, 0.01, 1.0));
    std::optional<WatchedEvaluator::Overdue> late;
    {
        std::unique_lock lock(batch->mutex);
        while (!batch->over) {
            if (limit <= 0) {
                batch->finished.wait(lock, [&] { return batch->over; });
                break;
            }
            batch->finished.wait_for(lock, poll);
            if (batch->over)
                break;
            if ((late = watch->overdue(limit)))
                break;
        }
    }
    if (late) {
        {
            const std::lock_guard gate(batch->gate);
            batch->abandoned = true;
        }
        workers->cancel();
        // The thread in the trial cannot be stopped: the runner keeps the pool and the batch
        // alive until it returns.
        runner.detach();
        int individual = -1, trial = -1;
        for (std::size_t j = 0; j < batch->jobs.size(); ++j)
            if (batch->jobs[j].seed == late->seed) {
                individual = static_cast<int>(j / trials);
                trial = static_cast<int>(j % trials);
                break;
            }
        const QString where = watch->activity(late->seed);
        watchdog = QStringLiteral("generation %1, individual %2, trial %3 has run for %4 s of wall-clock time, more than "
                                  "TRIAL_WALL_LIMIT (%5 s)%6; the run is stopped and its checkpoint and logs hold %7. "
                                  "A trial's thread cannot be stopped, so it is abandoned: fix the behaviour (or raise "
                                  "TRIAL_WALL_LIMIT in the .exp if such trials are expected), then resume the run")
                       .arg(generation)
                       .arg(individual)
                       .arg(trial)
                       .arg(QString::number(late->seconds, 'f', 1), num(limit), where.isEmpty() ? QString() : u": "_qs + where,
                            lastGeneration < 1 ? u"no generation (none was completed)"_qs
                                               : QStringLiteral("generation %1, the last completed one").arg(lastGeneration));
        message(*watchdog);
        return std::nullopt;
    }
    runner.join();
    for (const QString& error : workers->takeCallbackErrors())
        message(QStringLiteral("generation %1: %2").arg(generation).arg(error));
    if (!batch->complete)
        return std::nullopt;
    std::vector<Evaluation> combined;
    combined.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
        combined.push_back(combineTrials(batch->trialsOf(i)));
    return combined;
}

std::optional<QString> Evolution::State::record(int generation, const Population& current,
                                                std::vector<Evaluation> evaluations)
{
    const std::size_t n = current.size();
    // Selection sees a failed individual as less fit than any other, whatever the sign of the
    // others' fitness: -inf, never a made-up number such as 0.
    std::vector<double> fit(n);
    GenerationStats stats;
    stats.generation = generation;
    double sum = 0;
    double wallMs = 0;
    std::optional<double> lowest, highest;
    for (std::size_t i = 0; i < n; ++i) {
        const Evaluation& e = evaluations[i];
        wallMs += e.wallMs;
        if (e.failed) {
            fit[i] = -std::numeric_limits<double>::infinity();
            ++stats.failures;
            message(QStringLiteral("generation %1, individual %2 failed: %3; it ranks below every individual that did not fail")
                        .arg(generation)
                        .arg(i)
                        .arg(e.failure));
            continue;
        }
        fit[i] = e.fitness;
        sum += e.fitness;
        lowest = std::min(lowest.value_or(e.fitness), e.fitness);
        highest = std::max(highest.value_or(e.fitness), e.fitness);
    }
    const std::size_t succeeded = n - static_cast<std::size_t>(stats.failures);
    const std::size_t bestIndex = rankByFitness(fit).front();
    // The statistics are over the individuals that did not fail (all 0 if every one failed).
    stats.minFitness = lowest.value_or(0);
    stats.maxFitness = highest.value_or(0);
    stats.avgFitness = succeeded > 0 ? sum / static_cast<double>(succeeded) : 0;
    stats.timeSeconds = wallMs / 1000.0;
    stats.bestIndividual = static_cast<int>(bestIndex);
    stats.best = current[bestIndex];

    if (auto error = log->writeGeneration(stats, current, evaluations))
        return error;
    if (succeeded > 0 && (best.generation < 1 || stats.maxFitness > best.fitness)) {
        best = {generation, stats.bestIndividual, stats.maxFitness, stats.best};
        if (auto error = log->writeBest(vars, best))
            return error;
        if (document && !structure.empty()) {
            const std::span<const double> genes(best.genes);
            if (auto error = log->writeBestController(structure.apply(*document, genes.subspan(std::min(genes.size(), static_cast<std::size_t>(settings.genes.size()))))))
                return error;
        }
        message(QStringLiteral("new best fitness %1 (generation %2, individual %3); best.var updated")
                    .arg(num(best.fitness))
                    .arg(generation)
                    .arg(best.individual));
    }
    lastGeneration = generation;
    population = current;
    fitness = std::move(fit);
    history.push_back(stats);
    if (auto error = checkpoint().save(log->directory()))
        return error;
    savedGeneration = generation;
    noticeChangedFiles();
    message(QStringLiteral("generation %1: min %2, avg %3, max %4, %5 s")
                .arg(generation)
                .arg(num(stats.minFitness), num(stats.avgFitness), num(stats.maxFitness),
                     QString::number(stats.timeSeconds, 'f', 3)));
    if (ioError)
        return ioError;
    if (onGeneration)
        onGeneration(stats);
    return std::nullopt;
}

void Evolution::State::announce(Outcome outcome)
{
    if (outcome == Outcome::TargetReached) {
        message(QStringLiteral("target fitness %1 reached in generation %2 (fitness %3)")
                    .arg(num(*settings.targetFitness))
                    .arg(lastGeneration)
                    .arg(num(history.back().maxFitness)));
    } else {
        message(QStringLiteral("finished after %1 generations; best fitness %2 (generation %3, individual %4)")
                    .arg(lastGeneration)
                    .arg(num(best.fitness))
                    .arg(best.generation)
                    .arg(best.individual));
    }
}

} // namespace bebal
