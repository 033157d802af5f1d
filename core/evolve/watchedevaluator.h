#pragma once

#include "core/evolve/evaluator.h"

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

namespace bebal {

/// An Evaluator that passes every call on to another and notes when each running evaluation
/// started, so that a watchdog on another thread can tell a trial that takes too long of wall
/// time (a custom behaviour that never returns: threads cannot be pre-empted, only noticed).
/// Thread-safe, as the evaluator it wraps.
class WatchedEvaluator : public Evaluator {
public:
    using Clock = std::chrono::steady_clock;
    explicit WatchedEvaluator(std::shared_ptr<const Evaluator> inner);

    [[nodiscard]] Evaluation evaluate(std::span<const double> genes, std::uint64_t seed) const override;
    [[nodiscard]] QString activity(std::uint64_t seed) const override;

    /// The longest-running evaluation, if it has run for more than `limitSeconds` of wall time.
    struct Overdue {
        std::uint64_t seed = 0;
        double seconds = 0; ///< wall time it has run so far
    };
    [[nodiscard]] std::optional<Overdue> overdue(double limitSeconds, Clock::time_point now = Clock::now()) const;

private:
    std::shared_ptr<const Evaluator> m_inner;
    mutable std::mutex m_mutex;
    mutable std::multimap<std::uint64_t, Clock::time_point> m_started; ///< seed → start, guarded by m_mutex
};

} // namespace bebal
