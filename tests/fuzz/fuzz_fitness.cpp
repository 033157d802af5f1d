// libFuzzer target "fitness": FITNESS / ABORT expressions (core/experiment/fitnessexpression).
#include "tests/fuzz/fuzzsupport.h"
#include "tests/fuzz/fuzztargets.h"

#include "core/experiment/fitnessexpression.h"

#include <cmath>
#include <cstring>
#include <vector>

namespace bebal::fuzz {

namespace {

bool sameValue(double a, double b)
{
    return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0;
}

} // namespace

void feedFitness(QByteArrayView input)
{
    static const QStringList names = FitnessExpression::metricNames() + QStringList{QStringLiteral("VAR_A"), QStringLiteral("VAR_B")};
    // Where FITNESS's value starts in "FITNESS = …" on line 7 of an .exp.
    constexpr int kLine = 7;
    constexpr int kColumn = 11;
    const QString text = QString::fromUtf8(input);
    auto expression = FitnessExpression::compile(text, names, QStringLiteral("fuzz.exp"), kLine, kColumn);
    if (!expression) {
        const Diagnostic& d = expression.error();
        require(d.file == QStringLiteral("fuzz.exp") && d.line == kLine, "a compile error names the expression's line");
        require(d.column >= kColumn && d.column <= kColumn + text.size(), "a compile error points inside the expression");
        require(!d.message.isEmpty(), "a compile error has a message");
        return;
    }
    require(expression->variableNames() == names, "the compiled names are the ones given");
    for (const QString& used : expression->usedVariables())
        require(names.contains(used), "a used variable is one of the names");
    // Typical metrics, then values that make divisions and logarithms misbehave.
    const std::vector<double> typical{180, 97.5, 97.5, 4, 3, 1, 17.25, 2, 1, 0.5, -1.5};
    const std::vector<double> extreme{0, 0, 0, 0, 0, 0, -0.0, 1e308, -1e308, 5e-324, -1};
    FitnessExpression copy = expression->clone();
    for (const auto* values : {&typical, &extreme}) {
        const double a = expression->evaluate(*values);
        const double b = copy.evaluate(*values);
        require(sameValue(a, b), "a clone evaluates to the same value");
        (void)expression->holds(*values);
    }
}

} // namespace bebal::fuzz

BEBAL_FUZZ_TARGET(bebal::fuzz::feedFitness)
