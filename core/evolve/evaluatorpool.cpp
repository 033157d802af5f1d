#include "core/evolve/evaluatorpool.h"

#include <utility>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>

namespace bebal {

EvaluatorPool::EvaluatorPool(std::shared_ptr<const Evaluator> evaluator, int threads)
    : m_evaluator(std::move(evaluator))
{
    Q_ASSERT(m_evaluator);
    int count = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
    count = std::max(count, 1);
    m_workers.reserve(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i)
        m_workers.emplace_back([this] { work(); });
}

EvaluatorPool::~EvaluatorPool()
{
    {
        std::lock_guard lock(m_mutex);
        m_quit = true;
        m_cancelled = true;
    }
    m_wake.notify_all();
    for (std::thread& t : m_workers)
        t.join();
}

bool EvaluatorPool::run(std::span<const Job> jobs, std::span<Evaluation> results, const JobDone& onDone)
{
    Q_ASSERT(jobs.size() == results.size());
    std::unique_lock lock(m_mutex);
    Q_ASSERT(!m_active);
    if (m_cancelled)
        return false;
    if (jobs.empty())
        return true;
    planOrder(jobs);
    m_jobs = jobs;
    m_results = results;
    m_onDone = onDone ? &onDone : nullptr;
    m_next = 0;
    m_done = 0;
    m_running = 0;
    m_active = true;
    m_wake.notify_all();
    m_finished.wait(lock, [&] { return m_done == m_jobs.size() || (m_cancelled && m_running == 0); });
    const bool complete = m_done == m_jobs.size();
    m_active = false;
    m_jobs = {};
    m_results = {};
    m_onDone = nullptr;
    return complete;
}

void EvaluatorPool::cancel()
{
    {
        std::lock_guard lock(m_mutex);
        m_cancelled = true;
    }
    m_wake.notify_all();
    m_finished.notify_all();
}

bool EvaluatorPool::isCancelled() const
{
    std::lock_guard lock(m_mutex);
    return m_cancelled;
}

void EvaluatorPool::setPaused(bool paused)
{
    {
        std::lock_guard lock(m_mutex);
        m_paused = paused;
    }
    m_wake.notify_all();
}

bool EvaluatorPool::isPaused() const
{
    std::lock_guard lock(m_mutex);
    return m_paused;
}

void EvaluatorPool::work()
{
    std::unique_lock lock(m_mutex);
    for (;;) {
        m_wake.wait(lock, [&] {
            return m_quit || (m_active && !m_cancelled && !m_paused && m_next < m_jobs.size());
        });
        if (m_quit)
            return;
        const std::size_t index = m_order[m_next++];
        ++m_running;
        const Job job = m_jobs[index];
        Evaluation* slot = &m_results[index];
        const JobDone* onDone = m_onDone;
        lock.unlock();

        *slot = evaluateSafely(job);
        if (onDone) {
            // A progress callback must not take a worker down; its result is already stored.
            QString thrown;
            try {
                (*onDone)(index, *slot);
            } catch (const std::exception& e) {
                thrown = QString::fromLocal8Bit(e.what());
            } catch (...) {
                thrown = QStringLiteral("an unknown exception");
            }
            if (!thrown.isNull()) {
                const std::lock_guard guard(m_mutex);
                m_callbackErrors << QStringLiteral("the progress callback of job %1 threw: %2").arg(index).arg(thrown);
            }
        }

        lock.lock();
        recordCost(job, slot->wallMs);
        --m_running;
        ++m_done;
        if (m_done == m_jobs.size() || (m_cancelled && m_running == 0))
            m_finished.notify_all();
    }
}

Evaluation EvaluatorPool::evaluateSafely(const Job& job) const
{
    const auto start = std::chrono::steady_clock::now();
    Evaluation e;
    try {
        e = m_evaluator->evaluate(job.genes, job.seed);
    } catch (const std::exception& ex) {
        e = Evaluation{};
        e.failed = true;
        e.failure = QStringLiteral("evaluation threw: %1").arg(QString::fromLocal8Bit(ex.what()));
    } catch (...) {
        e = Evaluation{};
        e.failed = true;
        e.failure = QStringLiteral("evaluation threw an unknown exception");
    }
    e.wallMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return e;
}

void EvaluatorPool::planOrder(std::span<const Job> jobs)
{
    m_order.resize(jobs.size());
    for (std::size_t i = 0; i < jobs.size(); ++i)
        m_order[i] = i;
    if (m_costs.empty() || m_workers.size() < 2)
        return;
    // Per-gene spans of the remembered genomes, so that no gene's units dominate the distance.
    const std::size_t genes = m_costs.front().genes.size();
    std::vector<double> lo(genes, std::numeric_limits<double>::infinity()), hi(genes, -std::numeric_limits<double>::infinity());
    for (const Cost& c : m_costs)
        for (std::size_t g = 0; g < genes && g < c.genes.size(); ++g) {
            lo[g] = std::min(lo[g], c.genes[g]);
            hi[g] = std::max(hi[g], c.genes[g]);
        }
    std::vector<double> predicted(jobs.size(), 0.0);
    for (std::size_t j = 0; j < jobs.size(); ++j) {
        double best = std::numeric_limits<double>::infinity();
        for (const Cost& c : m_costs) {
            if (c.genes.size() != jobs[j].genes.size())
                continue;
            double d = 0;
            for (std::size_t g = 0; g < genes && g < c.genes.size(); ++g) {
                const double span = hi[g] - lo[g];
                const double x = span > 0 ? (jobs[j].genes[g] - c.genes[g]) / span : 0.0;
                d += std::isfinite(x) ? x * x : 1.0;
            }
            if (d < best) {
                best = d;
                predicted[j] = c.wallMs;
            }
        }
    }
    std::stable_sort(m_order.begin(), m_order.end(), [&](std::size_t a, std::size_t b) { return predicted[a] > predicted[b]; });
}

void EvaluatorPool::recordCost(const Job& job, double wallMs)
{
    Cost c{std::vector<double>(job.genes.begin(), job.genes.end()), wallMs};
    if (m_costs.size() < kCostHistory) {
        m_costs.push_back(std::move(c));
    } else {
        m_costs[m_costNext] = std::move(c);
        m_costNext = (m_costNext + 1) % kCostHistory;
    }
}

QStringList EvaluatorPool::takeCallbackErrors()
{
    const std::lock_guard guard(m_mutex);
    return std::exchange(m_callbackErrors, {});
}

} // namespace bebal
