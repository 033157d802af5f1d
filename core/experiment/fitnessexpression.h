#pragma once

#include "core/formats/diagnostic.h"

#include <QString>
#include <QStringList>
#include <expected>
#include <memory>
#include <span>

namespace bebal {

/// A compiled FITNESS or ABORT expression of an `.exp` file (SPEC §4), in muparser syntax:
/// `+ - * / ^`, comparisons `< <= > >= == !=`, `&&`, `||`, `a ? b : c`, functions such as
/// `min`, `max`, `sqrt`, `abs`, and the constants `_pi`, `_e`. It reads named variables: the
/// trial metrics (metricNames()) and the `.var` variables, in the order given to compile().
///
/// Thread use: one instance is used by one thread at a time (evaluate() writes the instance's
/// own value buffer). Give every worker its own instance with clone(); instances share nothing.
class FitnessExpression {
public:
    /// The metric names a trial provides, in this order: MAXIMAL_RUNTIME, ACTUAL_RUNTIME,
    /// SIM_TIME, NR_OF_ROBOTS, NR_OF_BLOCKS_DROPPED, BLOCKS_HELD, DISTANCE_TRAVELLED,
    /// COLLISIONS, GRIPPER_HOLDING.
    [[nodiscard]] static QStringList metricNames();

    /// Compiles `expression` over `variableNames` (metrics and `.var` names, each listed once).
    /// `file`, `line` and `column` locate the expression's first character in the `.exp`
    /// (1-based); errors point at the offending character inside the line:
    /// syntax errors, unknown variables and functions (with a "did you mean" hint), a second
    /// expression after a top-level ',', and `=` (assignment) where `==` was meant.
    [[nodiscard]] static std::expected<FitnessExpression, Diagnostic> compile(const QString& expression,
                                                                              const QStringList& variableNames,
                                                                              const QString& file = {}, int line = 0,
                                                                              int column = 1);

    /// Moves the expression (its compiled parser).
    FitnessExpression(FitnessExpression&& other) noexcept;
    /// Moves the expression (its compiled parser).
    FitnessExpression& operator=(FitnessExpression&& other) noexcept;
    FitnessExpression(const FitnessExpression&) = delete;
    FitnessExpression& operator=(const FitnessExpression&) = delete;
    ~FitnessExpression();

    /// An independent instance of the same expression with its own value buffer (for another thread).
    [[nodiscard]] FitnessExpression clone() const;

    /// Evaluates with `values[i]` bound to `variableNames()[i]`; `values.size()` must equal
    /// variableNames().size(). Returns what muparser computes: may be inf or NaN (e.g. x / 0),
    /// which the caller treats as a failed trial.
    [[nodiscard]] double evaluate(std::span<const double> values);
    /// For ABORT: true when the expression's value is non-zero (NaN counts as false).
    [[nodiscard]] bool holds(std::span<const double> values);

    /// The expression text as compiled.
    [[nodiscard]] const QString& expression() const;
    /// The names bound to evaluate()'s values, in order.
    [[nodiscard]] const QStringList& variableNames() const;
    /// The names the expression actually reads, in variableNames() order.
    [[nodiscard]] QStringList usedVariables() const;

private:
    struct Impl;
    explicit FitnessExpression(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> m_impl;
};

} // namespace bebal
