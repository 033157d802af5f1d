#pragma once

#include <QStringList>
#include <span>
#include <vector>

namespace bebal {

class Registry;
class Trial;
struct TrialFunctionInfo;

/// The plugins' fitness functions and abort conditions as FITNESS and ABORT expressions see
/// them: extra names after the metrics and the variables, each computed only if the expression
/// uses it (an ABORT reads its functions after every step, so unused ones cost nothing).
class TrialFunctionValues {
public:
    TrialFunctionValues() = default;
    /// `used`: the names an expression reads (FitnessExpression::usedVariables()).
    TrialFunctionValues(const Registry& registry, const QStringList& used);

    /// Every function's name, registry order: append them to the names an expression compiles with.
    [[nodiscard]] static QStringList names(const Registry& registry);
    /// True if the expression reads no plugin function.
    [[nodiscard]] bool empty() const { return m_used.empty(); }
    /// Writes the used functions' values for `trial` into `out` (one slot per names() entry,
    /// unused ones left alone). Exceptions from a plugin propagate.
    void write(Trial& trial, std::span<double> out) const;

private:
    struct Used {
        const TrialFunctionInfo* function;
        std::size_t slot;
    };
    std::vector<Used> m_used;
};

} // namespace bebal
