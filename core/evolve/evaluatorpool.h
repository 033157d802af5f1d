#pragma once

#include "core/evolve/evaluator.h"

#include <QStringList>

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <span>
#include <thread>
#include <vector>

namespace bebal {

/// A fixed set of worker threads that run batches of evaluations (SPEC §8: "evaluate all, in
/// parallel on worker threads"). Each job's result goes to its own slot, so the order in which
/// jobs finish never shows in the results.
///
/// Load balancing: trials differ in cost (an early ABORT ends one in seconds, another runs its
/// full time), and a batch ends when its slowest worker does. Jobs are therefore started
/// largest first (longest-processing-time order), each job's cost predicted by the measured
/// wall time of the nearest genome (per-gene range-normalised distance) among the last
/// kCostHistory evaluated; idle workers take the next job in that order. Only the order of
/// starts changes, never a result.
///
/// Threads: run(), cancel() and setPaused() may be called from any thread; run() from one
/// thread at a time. Not copyable or movable (the workers point at it).
class EvaluatorPool {
public:
    /// One evaluation: the genome and the trial seed. The genome's storage must outlive run().
    struct Job {
        std::span<const double> genes;
        std::uint64_t seed = 0;
    };
    /// Called once per finished job with its index and result, on the worker thread that ran it,
    /// before run() returns; concurrent calls happen. Should not throw: an exception is caught,
    /// the job's result stays stored, and the message is kept for takeCallbackErrors().
    using JobDone = std::function<void(std::size_t job, const Evaluation& result)>;

    /// Starts `threads` workers (0 = std::thread::hardware_concurrency(), at least 1).
    /// `evaluator` is shared by all workers and must be thread-safe.
    EvaluatorPool(std::shared_ptr<const Evaluator> evaluator, int threads);
    EvaluatorPool(const EvaluatorPool&) = delete;
    EvaluatorPool& operator=(const EvaluatorPool&) = delete;
    /// Cancels, waits for running evaluations to return and joins the workers.
    ~EvaluatorPool();

    /// The number of worker threads.
    [[nodiscard]] int threadCount() const { return static_cast<int>(m_workers.size()); }

    /// Evaluates every job, `results[i]` receiving job i's evaluation (with wallMs measured
    /// here). Exceptions thrown by the evaluator become failed evaluations
    /// ("evaluation threw: …"). Blocks until all jobs are done (true) or the pool was
    /// cancelled (false: running evaluations were let finish, unstarted ones were skipped and
    /// their slots are unspecified). `results.size()` must equal `jobs.size()`.
    bool run(std::span<const Job> jobs, std::span<Evaluation> results, const JobDone& onDone = {});

    /// Stops taking jobs: the current run() returns false once running evaluations return,
    /// and every later run() returns false at once. Cannot be undone.
    void cancel();
    [[nodiscard]] bool isCancelled() const;
    /// While paused, workers take no new job (running evaluations go on); run() keeps waiting.
    void setPaused(bool paused);
    [[nodiscard]] bool isPaused() const;
    /// The messages of exceptions that JobDone callbacks threw since the last call, in the order
    /// they were caught ("the progress callback of job 3 threw: …"); clears them.
    [[nodiscard]] QStringList takeCallbackErrors();

    /// Genomes whose measured cost predicts the next batches' (most recent first out).
    static constexpr std::size_t kCostHistory = 512;

private:
    void work();
    /// Fills m_order: job indices, largest predicted cost first (ties: lower index first).
    void planOrder(std::span<const Job> jobs);
    void recordCost(const Job& job, double wallMs);
    Evaluation evaluateSafely(const Job& job) const;

    std::shared_ptr<const Evaluator> m_evaluator;
    std::vector<std::thread> m_workers;

    mutable std::mutex m_mutex;
    std::condition_variable m_wake;     ///< workers: a job, pause change, cancel or quit
    std::condition_variable m_finished; ///< run(): a job finished
    // The current batch, all guarded by m_mutex.
    std::span<const Job> m_jobs;
    std::span<Evaluation> m_results;
    const JobDone* m_onDone = nullptr;
    std::size_t m_next = 0;
    std::size_t m_done = 0;
    std::size_t m_running = 0;
    bool m_active = false;
    bool m_paused = false;
    bool m_cancelled = false;
    bool m_quit = false;
    QStringList m_callbackErrors; ///< guarded by m_mutex
    std::vector<std::size_t> m_order; ///< the current batch's start order, guarded by m_mutex
    struct Cost {
        std::vector<double> genes;
        double wallMs = 0;
    };
    std::vector<Cost> m_costs;        ///< ring of measured costs, guarded by m_mutex
    std::size_t m_costNext = 0;
};

} // namespace bebal
