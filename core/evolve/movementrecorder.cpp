#include "core/evolve/movementrecorder.h"

#include "core/evolve/trialevaluator.h"
#include "core/experiment/trialmovementlog.h"

#include <QDir>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>
#include <vector>

namespace bebal {

namespace {

QString generationPart(int generation) { return QStringLiteral("%1").arg(generation, 4, 10, QLatin1Char('0')); }

} // namespace

MovementRecorder::MovementRecorder(std::shared_ptr<const TrialEvaluator> evaluator, const ExperimentFile& settings,
                                   QString runDirectory)
    : m_evaluator(std::move(evaluator)), m_seed(settings.seed), m_folder(folder(runDirectory)), m_mode(mode(settings.logMovement))
{
    m_wanted = m_evaluator && TrialMovementLog::wanted(m_evaluator->setup());
}

MovementRecorder::Mode MovementRecorder::mode(const QString& logMovement)
{
    const QString v = logMovement.trimmed().toLower();
    if (v == u"all")
        return Mode::All;
    if (v == u"none")
        return Mode::None;
    return Mode::Best;
}

bool MovementRecorder::active() const { return m_wanted && m_mode != Mode::None; }

QString MovementRecorder::folder(const QString& runDirectory) { return QDir(runDirectory).filePath(QStringLiteral("movement")); }

QString MovementRecorder::bestFileName(int generation, const QString& robot)
{
    return generationPart(generation) + u'_' + robot + QStringLiteral(".csv");
}

QString MovementRecorder::individualFileName(int generation, int individual, int trial, const QString& robot)
{
    QString name = generationPart(generation) + u'_' + QStringLiteral("%1").arg(individual, 3, 10, QLatin1Char('0')) + u'_';
    if (trial > 0)
        name += u't' + QString::number(trial) + u'_';
    return name + robot + QStringLiteral(".csv");
}

std::optional<QString> MovementRecorder::record(const GenerationStats& stats, const Population& population, int threads) const
{
    if (!active())
        return std::nullopt;
    const int generation = stats.generation;
    // One job: trial 0 of an individual, written by its own TrialMovementLog.
    auto runOne = [&](int individual, const Genome& genes, TrialMovementLog::FileName name) -> std::optional<QString> {
        TrialMovementLog log(m_folder, std::move(name));
        try {
            (void)m_evaluator->evaluate(genes, trialSeed(m_seed, generation, individual, 0), nullptr,
                                        [&log](const Trial& trial) { log.record(trial); });
        } catch (const std::exception& e) {
            (void)log.commit();
            return QStringLiteral("the movement log of generation %1, individual %2 stopped: %3")
                .arg(generation)
                .arg(individual)
                .arg(QString::fromUtf8(e.what()));
        }
        return log.commit();
    };
    if (m_mode == Mode::Best) {
        return runOne(stats.bestIndividual, stats.best,
                      [generation](const QString& robot) { return bestFileName(generation, robot); });
    }
    // Mode::All: the individuals on `threads` threads, each taking the next one not yet done.
    const int n = static_cast<int>(population.size());
    std::atomic<int> next{0};
    std::mutex errorMutex;
    std::optional<QString> firstError;
    auto work = [&] {
        for (int i = next.fetch_add(1); i < n; i = next.fetch_add(1)) {
            auto error = runOne(i, population[static_cast<size_t>(i)], [generation, i](const QString& robot) {
                return individualFileName(generation, i, 0, robot);
            });
            if (error) {
                std::lock_guard lock(errorMutex);
                if (!firstError)
                    firstError = error;
            }
        }
    };
    std::vector<std::jthread> workers;
    const int count = std::clamp(threads, 1, std::max(1, n));
    for (int t = 1; t < count; ++t)
        workers.emplace_back(work);
    work();
    workers.clear(); // joins
    return firstError;
}

} // namespace bebal
