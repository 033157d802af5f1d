#pragma once

#include "core/experiment/fitnessexpression.h"

#include <QString>
#include <QStringList>
#include <expected>
#include <span>
#include <vector>

namespace bebal {

/// Which metric contributed what to a FITNESS value (the studio's population table shows it
/// per individual). Two ways, chosen by the expression's shape (docs/studio.md):
/// - **Sum**: an expression that is a sum of two or more terms at its top level
///   (`NR_OF_BLOCKS_DROPPED * 100 + DISTANCE_TRAVELLED - COLLISIONS * 5`) is split at its
///   top-level `+` and `-`; each part is one term (with its sign), evaluated over the same
///   values. The parts add up to the fitness.
/// - **Partial**: any other expression (`DISTANCE_TRAVELLED / (1 + COLLISIONS)`, a product, a
///   ternary …): one part per metric the expression reads, worth its linearised contribution
///   m · ∂f/∂m at the individual's values (central difference, step 10⁻⁴ · |m|; 0 when m = 0):
///   how many fitness points a 1 % larger metric adds, × 100. For a product every factor gets
///   the whole fitness, a divisor minus it; a metric behind a threshold gets 0. Parts then need
///   not add up to the fitness.
/// Thread use as FitnessExpression: one instance per thread (clone()).
class FitnessBreakdown {
public:
    enum class Kind { Sum, Partial };
    struct Part {
        QString label; ///< the term as written, sign first ("+ DISTANCE_TRAVELLED", "− COLLISIONS * 5"), or the metric's name
        QString text;  ///< what is evaluated: the term without its sign, or the metric's name
        int sign = 1;  ///< Sum: +1 or −1
        int variable = -1; ///< Partial: index into the expression's variableNames()
    };

    /// The breakdown of `fitness` (compiled over its own variableNames()). An expression
    /// whose terms do not compile on their own (cannot happen for a valid sum) gives Partial.
    [[nodiscard]] static FitnessBreakdown of(const FitnessExpression& fitness);
    /// The top-level terms of `expression` with their signs: "a + b*2 - (c - d)" → {"+a", "+b*2",
    /// "-(c - d)"} as (sign, text) pairs; one term if it is no sum (or has a top-level
    /// comparison, `&&`, `||` or `?:`).
    [[nodiscard]] static std::vector<std::pair<int, QString>> topLevelTerms(const QString& expression);

    FitnessBreakdown(FitnessBreakdown&&) noexcept = default;
    FitnessBreakdown& operator=(FitnessBreakdown&&) noexcept = default;
    [[nodiscard]] FitnessBreakdown clone() const;

    [[nodiscard]] Kind kind() const { return m_kind; }
    [[nodiscard]] const std::vector<Part>& parts() const { return m_parts; }
    /// One value per part, for `values` bound to the expression's variableNames() (metrics,
    /// then variables, as FitnessExpression::evaluate takes them).
    [[nodiscard]] std::vector<double> evaluate(std::span<const double> values);

private:
    FitnessBreakdown() = default;
    Kind m_kind = Kind::Partial;
    std::vector<Part> m_parts;
    std::vector<FitnessExpression> m_expressions; ///< Sum: one per part; Partial: the whole expression
};

} // namespace bebal
