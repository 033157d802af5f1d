#include "core/evolve/evolution.h"

#include "core/evolve/checkpoint.h"
#include "core/evolve/evaluatorpool.h"
#include "core/evolve/geneticoperators.h"
#include "core/evolve/runlog.h"
#include "core/formats/nearestname.h"

#include <QFileInfo>

#include <atomic>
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
    Population population;       ///< of lastGeneration (the initial population while it is 0)
    std::vector<double> fitness; ///< of lastGeneration
    std::vector<GenerationStats> history;
    BestIndividual best;

    IndividualCallback onIndividual;
    GenerationCallback onGeneration;
    LogCallback onLog;
    std::optional<QString> ioError; ///< the first failed run.log write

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
    [[nodiscard]] bool stopping() const
    {
        std::lock_guard lock(control);
        return stopRequested;
    }
    [[nodiscard]] std::optional<Outcome> finishedAfter(int generation, double maxFitness) const
    {
        if (settings.targetFitness && maxFitness >= *settings.targetFitness)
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
        c.geneNames = settings.genes;
        c.generation = lastGeneration;
        c.population = population;
        c.fitness = fitness;
        c.history = history;
        c.best = best;
        return c;
    }
    [[nodiscard]] Population breedGeneration(int generation) const
    {
        Random rng(breedingSeed(settings.seed, generation));
        return breed(population, fitness, settings, rng);
    }
    std::optional<std::vector<Evaluation>> evaluate(EvaluatorPool& pool, int generation, const Population& current);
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
                                                    std::shared_ptr<const Evaluator> evaluator)
{
    Q_ASSERT(evaluator);
    if (auto error = validate(settings, vars))
        return std::unexpected(*error);
    auto s = std::make_unique<State>();
    s->fingerprint = Checkpoint::fingerprint(settings, vars);
    s->experimentPath = absoluteExperimentPath(settings);
    Genome initial;
    for (const QString& gene : settings.genes)
        initial.push_back(*vars.value(gene));
    const QString folder = settings.resolve(settings.logFolder.isEmpty() ? u"log"_qs : settings.logFolder);
    auto log = RunLog::create(folder, settings.genes);
    if (!log)
        return std::unexpected(log.error());
    s->log = std::move(*log);
    Random rng(breedingSeed(settings.seed, 1));
    s->population = initialPopulation(initial, settings.populationSize,
                                      {settings.geneRanges.constData(), static_cast<std::size_t>(settings.geneRanges.size())},
                                      settings.creep, rng);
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
                                                    std::shared_ptr<const Evaluator> evaluator)
{
    Q_ASSERT(evaluator);
    if (auto error = validate(settings, vars))
        return std::unexpected(*error);
    auto checkpoint = Checkpoint::load(runDirectory);
    if (!checkpoint)
        return std::unexpected(checkpoint.error());
    const QMap<QString, QString> now = Checkpoint::fingerprint(settings, vars);
    if (const QStringList changed = Checkpoint::differences(checkpoint->settings, now); !changed.isEmpty())
        return std::unexpected(QStringLiteral("cannot resume '%1': the experiment changed since the run started (%2); "
                                              "restore the old values or start a new run")
                                   .arg(runDirectory, changed.join(u", "_qs)));
    if (static_cast<int>(checkpoint->population.size()) != settings.populationSize)
        return std::unexpected(QStringLiteral("cannot resume '%1': the checkpoint holds %2 individuals, POPULATION_SIZE is %3")
                                   .arg(runDirectory)
                                   .arg(checkpoint->population.size())
                                   .arg(settings.populationSize));
    auto log = RunLog::reopen(runDirectory, settings.genes, checkpoint->history);
    if (!log)
        return std::unexpected(log.error());

    auto s = std::make_unique<State>();
    s->fingerprint = now;
    s->experimentPath = checkpoint->experiment;
    s->log = std::move(*log);
    s->lastGeneration = checkpoint->generation;
    s->population = std::move(checkpoint->population);
    s->fitness = std::move(checkpoint->fitness);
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
    EvaluatorPool workers(evaluator, settings.threads);
    {
        std::lock_guard lock(control);
        pool = &workers;
        if (stopRequested)
            workers.cancel();
        workers.setPaused(paused);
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

    int generation = 1;
    Population current;
    if (lastGeneration < 1) {
        current = population;
    } else {
        if (const auto outcome = finishedAfter(lastGeneration, history.back().maxFitness)) {
            announce(*outcome);
            return *outcome;
        }
        generation = lastGeneration + 1;
        current = breedGeneration(generation);
    }
    const int threads = workers.threadCount();
    message(QStringLiteral("evaluating generation %1 on %2 %3")
                .arg(generation)
                .arg(threads)
                .arg(threads == 1 ? u"thread"_qs : u"threads"_qs));

    for (;;) {
        auto evaluations = evaluate(workers, generation, current);
        if (!evaluations) {
            message(lastGeneration < 1
                        ? QStringLiteral("stopped during generation %1; no generation was completed").arg(generation)
                        : QStringLiteral("stopped during generation %1; the checkpoint holds generation %2")
                              .arg(generation)
                              .arg(lastGeneration));
            return Outcome::Stopped;
        }
        if (auto error = record(generation, current, std::move(*evaluations)))
            return std::unexpected(*error);
        if (const auto outcome = finishedAfter(generation, history.back().maxFitness)) {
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

std::optional<std::vector<Evaluation>> Evolution::State::evaluate(EvaluatorPool& workers, int generation,
                                                                  const Population& current)
{
    const std::size_t n = current.size();
    const auto trials = static_cast<std::size_t>(settings.trials);
    std::vector<EvaluatorPool::Job> jobs;
    jobs.reserve(n * trials);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t t = 0; t < trials; ++t)
            jobs.push_back({current[i], trialSeed(settings.seed, generation, static_cast<int>(i), static_cast<int>(t))});
    }
    std::vector<Evaluation> results(jobs.size());
    const auto trialsOf = [&](std::size_t i) { return std::span<const Evaluation>(results).subspan(i * trials, trials); };

    EvaluatorPool::JobDone done;
    std::unique_ptr<std::atomic<std::size_t>[]> remaining;
    if (onIndividual) {
        remaining = std::make_unique<std::atomic<std::size_t>[]>(n);
        for (std::size_t i = 0; i < n; ++i)
            remaining[i].store(trials, std::memory_order_relaxed);
        done = [&](std::size_t job, const Evaluation&) {
            const std::size_t i = job / trials;
            // The worker finishing an individual's last trial reports it; acq_rel makes the
            // other trials' results (written by other workers) visible here.
            if (remaining[i].fetch_sub(1, std::memory_order_acq_rel) == 1)
                onIndividual(generation, static_cast<int>(i), combineTrials(trialsOf(i)));
        };
    }
    const bool complete = workers.run(jobs, results, done);
    for (const QString& error : workers.takeCallbackErrors())
        message(QStringLiteral("generation %1: %2").arg(generation).arg(error));
    if (!complete)
        return std::nullopt;
    std::vector<Evaluation> combined;
    combined.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
        combined.push_back(combineTrials(trialsOf(i)));
    return combined;
}

std::optional<QString> Evolution::State::record(int generation, const Population& current,
                                                std::vector<Evaluation> evaluations)
{
    const std::size_t n = current.size();
    std::vector<double> fit(n);
    GenerationStats stats;
    stats.generation = generation;
    double sum = 0;
    double wallMs = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Evaluation& e = evaluations[i];
        fit[i] = e.failed ? 0.0 : e.fitness;
        sum += fit[i];
        wallMs += e.wallMs;
        if (e.failed) {
            ++stats.failures;
            message(QStringLiteral("generation %1, individual %2 failed: %3; its fitness is 0")
                        .arg(generation)
                        .arg(i)
                        .arg(e.failure));
        }
    }
    const std::size_t bestIndex = rankByFitness(fit).front();
    stats.minFitness = *std::min_element(fit.begin(), fit.end());
    stats.maxFitness = fit[bestIndex];
    stats.avgFitness = sum / static_cast<double>(n);
    stats.timeSeconds = wallMs / 1000.0;
    stats.bestIndividual = static_cast<int>(bestIndex);
    stats.best = current[bestIndex];

    if (auto error = log->writeGeneration(stats, current, evaluations))
        return error;
    if (best.generation < 1 || stats.maxFitness > best.fitness) {
        best = {generation, stats.bestIndividual, stats.maxFitness, stats.best};
        if (auto error = log->writeBest(vars, best))
            return error;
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
