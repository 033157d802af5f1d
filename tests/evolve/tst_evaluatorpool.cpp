#include "core/evolve/evaluatorpool.h"

#include "syntheticevaluator.h"

#include <QTest>

#include <atomic>
#include <mutex>
#include <set>

using namespace bebal;

namespace {

/// Fitness = seed; sleeps longer for low seeds so completion order is reversed; can block
/// until released, to test pause and cancel without timing assumptions.
class GateEvaluator : public Evaluator {
public:
    mutable std::atomic<int> started{0};
    mutable std::mutex mutex;
    mutable std::condition_variable cv;
    bool open = true;

    Evaluation evaluate(std::span<const double>, std::uint64_t seed) const override
    {
        ++started;
        std::unique_lock lock(mutex);
        cv.wait(lock, [&] { return open; });
        lock.unlock();
        if (seed == 13)
            throw std::runtime_error("unlucky");
        if (seed == 14)
            throw 14;
        return Evaluation{static_cast<double>(seed), false, {}, 0, 0, {}, {}};
    }
    void setOpen(bool o)
    {
        {
            std::lock_guard lock(mutex);
            open = o;
        }
        cv.notify_all();
    }
};

std::vector<EvaluatorPool::Job> jobs(std::size_t n, const std::vector<double>& genes)
{
    std::vector<EvaluatorPool::Job> out;
    for (std::size_t i = 0; i < n; ++i)
        out.push_back({genes, i});
    return out;
}

} // namespace

class TestEvaluatorPool : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void threadCount()
    {
        auto e = std::make_shared<GateEvaluator>();
        QCOMPARE(EvaluatorPool(e, 3).threadCount(), 3);
        QVERIFY(EvaluatorPool(e, 0).threadCount() >= 1);
        QCOMPARE(EvaluatorPool(e, -2).threadCount() >= 1, true);
    }
    void resultsAreStoredByIndex()
    {
        auto e = std::make_shared<GateEvaluator>();
        EvaluatorPool pool(e, 4);
        const std::vector<double> genes{1.0};
        const auto j = jobs(40, genes);
        std::vector<Evaluation> results(j.size());
        std::mutex m;
        std::set<std::size_t> reported;
        std::vector<double> reportedFitness(j.size(), -1);
        QVERIFY(pool.run(j, results, [&](std::size_t i, const Evaluation& r) {
            std::lock_guard lock(m);
            reported.insert(i);
            reportedFitness[i] = r.fitness;
        }));
        QCOMPARE(reported.size(), j.size());
        for (std::size_t i = 0; i < j.size(); ++i)
            QCOMPARE(reportedFitness[i], results[i].fitness);
        for (std::size_t i = 0; i < j.size(); ++i) {
            if (i == 13 || i == 14)
                continue;
            QCOMPARE(results[i].fitness, static_cast<double>(i));
            QVERIFY(!results[i].failed);
            QVERIFY(results[i].wallMs >= 0);
        }
        // Exceptions become failed evaluations; the pool keeps working.
        QVERIFY(results[13].failed);
        QCOMPARE(results[13].failure, u"evaluation threw: unlucky"_qs);
        QVERIFY(results[14].failed);
        QCOMPARE(results[14].failure, u"evaluation threw an unknown exception"_qs);
        QVERIFY(pool.run(j, results));
        QVERIFY(pool.run({}, {}));
    }
    void callbackExceptionsAreKeptNotLost()
    {
        auto e = std::make_shared<GateEvaluator>();
        EvaluatorPool pool(e, 2);
        const std::vector<double> genes{1.0};
        const auto j = jobs(6, genes);
        std::vector<Evaluation> results(j.size());
        QVERIFY(pool.run(j, results, [](std::size_t i, const Evaluation&) {
            if (i == 2)
                throw std::runtime_error("chart is gone");
            if (i == 4)
                throw 4;
        }));
        // Every result is stored, and both throws are reported, by job.
        QCOMPARE(results[5].fitness, 5.0);
        QStringList errors = pool.takeCallbackErrors();
        errors.sort();
        QCOMPARE(errors, (QStringList{u"the progress callback of job 2 threw: chart is gone"_qs,
                                     u"the progress callback of job 4 threw: an unknown exception"_qs}));
        QCOMPARE(pool.takeCallbackErrors(), QStringList());
    }
    void shuffledCompletionGivesTheSameResults()
    {
        const test::QuadraticEvaluator q(2000);
        auto slow = std::make_shared<test::QuadraticEvaluator>(2000);
        const std::vector<double> genes{1, 2, 3};
        std::vector<EvaluatorPool::Job> j;
        for (std::uint64_t s = 0; s < 32; ++s)
            j.push_back({genes, s * 7919});
        std::vector<Evaluation> one(j.size());
        std::vector<Evaluation> four(j.size());
        std::vector<std::size_t> order;
        std::mutex m;
        QVERIFY(EvaluatorPool(slow, 1).run(j, one));
        QVERIFY(EvaluatorPool(slow, 4).run(j, four, [&](std::size_t i, const Evaluation&) {
            std::lock_guard lock(m);
            order.push_back(i);
        }));
        for (std::size_t i = 0; i < j.size(); ++i) {
            QCOMPARE(four[i].fitness, one[i].fitness);
            QCOMPARE(one[i].fitness, q.evaluate(genes, j[i].seed).fitness);
        }
        QCOMPARE(order.size(), j.size());
    }
    void pauseHoldsBackNewJobs()
    {
        auto e = std::make_shared<GateEvaluator>();
        EvaluatorPool pool(e, 2);
        pool.setPaused(true);
        QVERIFY(pool.isPaused());
        const std::vector<double> genes{1.0};
        const auto j = jobs(6, genes);
        std::vector<Evaluation> results(j.size());
        std::atomic<bool> done{false};
        std::thread runner([&] { done = pool.run(j, results); });
        // Nothing starts while paused (checked a few scheduler slices later).
        for (int i = 0; i < 20; ++i)
            std::this_thread::yield();
        QCOMPARE(e->started.load(), 0);
        pool.setPaused(false);
        runner.join();
        QVERIFY(done);
        QCOMPARE(e->started.load(), 6);
        QCOMPARE(results[5].fitness, 5.0);
    }
    void cancelAbandonsTheRest()
    {
        auto e = std::make_shared<GateEvaluator>();
        e->setOpen(false);
        EvaluatorPool pool(e, 2);
        const std::vector<double> genes{1.0};
        const auto j = jobs(10, genes);
        std::vector<Evaluation> results(j.size());
        bool complete = true;
        std::thread runner([&] { complete = pool.run(j, results); });
        while (e->started.load() < 2)
            std::this_thread::yield();
        pool.cancel();
        e->setOpen(true); // the two running evaluations finish; no more start
        runner.join();
        QVERIFY(!complete);
        QCOMPARE(e->started.load(), 2);
        QVERIFY(pool.isCancelled());
        QVERIFY(!pool.run(j, results)); // cancel is final
        QCOMPARE(e->started.load(), 2);
    }
    void cancelWakesAPausedPool()
    {
        auto e = std::make_shared<GateEvaluator>();
        EvaluatorPool pool(e, 2);
        pool.setPaused(true);
        const std::vector<double> genes{1.0};
        const auto j = jobs(4, genes);
        std::vector<Evaluation> results(j.size());
        bool complete = true;
        std::thread runner([&] { complete = pool.run(j, results); });
        pool.cancel();
        runner.join();
        QVERIFY(!complete);
        QCOMPARE(e->started.load(), 0);
    }
};

QTEST_GUILESS_MAIN(TestEvaluatorPool)
#include "tst_evaluatorpool.moc"
