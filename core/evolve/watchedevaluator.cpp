#include "core/evolve/watchedevaluator.h"

#include <utility>

namespace bebal {

WatchedEvaluator::WatchedEvaluator(std::shared_ptr<const Evaluator> inner) : m_inner(std::move(inner))
{
    Q_ASSERT(m_inner);
}

Evaluation WatchedEvaluator::evaluate(std::span<const double> genes, std::uint64_t seed) const
{
    std::multimap<std::uint64_t, Clock::time_point>::iterator at;
    {
        const std::lock_guard lock(m_mutex);
        at = m_started.emplace(seed, Clock::now());
    }
    // Removed however evaluate() ends (an exception goes on to the pool, which reports it).
    struct Done {
        const WatchedEvaluator& w;
        std::multimap<std::uint64_t, Clock::time_point>::iterator at;
        ~Done()
        {
            const std::lock_guard lock(w.m_mutex);
            w.m_started.erase(at);
        }
    } done{*this, at};
    return m_inner->evaluate(genes, seed);
}

QString WatchedEvaluator::activity(std::uint64_t seed) const { return m_inner->activity(seed); }

std::optional<WatchedEvaluator::Overdue> WatchedEvaluator::overdue(double limitSeconds, Clock::time_point now) const
{
    const std::lock_guard lock(m_mutex);
    std::optional<Overdue> worst;
    for (const auto& [seed, start] : m_started) {
        const double seconds = std::chrono::duration<double>(now - start).count();
        if (seconds > limitSeconds && (!worst || seconds > worst->seconds))
            worst = Overdue{seed, seconds};
    }
    return worst;
}

} // namespace bebal
