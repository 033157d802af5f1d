#include "core/experiment/fitnessbreakdown.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bebal {

namespace {

bool isNameChar(QChar c) { return c == u'_' || (c.unicode() < 128 && c.isLetterOrNumber()); }

/// True if the '+' or '-' at `i` is a binary operator: something it can follow comes before it
/// (a name, a number, ')'), and it is not the sign of a number's exponent (1e-3).
bool isBinary(const QString& text, qsizetype i)
{
    qsizetype j = i - 1;
    while (j >= 0 && text[j].isSpace())
        --j;
    if (j < 0)
        return false;
    const QChar before = text[j];
    if (before != u')' && !isNameChar(before) && before != u'.')
        return false;
    if ((before == u'e' || before == u'E') && j == i - 1) {
        // An exponent if what precedes the 'e' is a number that starts a token: "1.5e-3".
        qsizetype k = j - 1;
        while (k >= 0 && (text[k].isDigit() || text[k] == u'.'))
            --k;
        if (k < j - 1 && (k < 0 || !isNameChar(text[k])))
            return false;
    }
    return true;
}

} // namespace

std::vector<std::pair<int, QString>> FitnessBreakdown::topLevelTerms(const QString& expression)
{
    std::vector<std::pair<int, QString>> terms;
    int depth = 0;
    int sign = 1;
    qsizetype start = 0;
    for (qsizetype i = 0; i < expression.size(); ++i) {
        const QChar c = expression[i];
        if (c == u'(')
            ++depth;
        else if (c == u')')
            --depth;
        else if (depth == 0 && (c == u'?' || c == u':' || c == u'<' || c == u'>' || c == u'=' || c == u'!' || c == u'&' ||
                                c == u'|' || c == u','))
            return {{1, expression.trimmed()}}; // binds looser than + and -: not a sum
        else if (depth == 0 && (c == u'+' || c == u'-') && isBinary(expression, i)) {
            terms.emplace_back(sign, expression.mid(start, i - start).trimmed());
            sign = c == u'+' ? 1 : -1;
            start = i + 1;
        }
    }
    terms.emplace_back(sign, expression.mid(start).trimmed());
    if (std::any_of(terms.begin(), terms.end(), [](const auto& t) { return t.second.isEmpty(); }))
        return {{1, expression.trimmed()}};
    return terms;
}

FitnessBreakdown FitnessBreakdown::of(const FitnessExpression& fitness)
{
    FitnessBreakdown b;
    const auto terms = topLevelTerms(fitness.expression());
    if (terms.size() >= 2) {
        b.m_kind = Kind::Sum;
        for (const auto& [sign, text] : terms) {
            auto compiled = FitnessExpression::compile(text, fitness.variableNames());
            if (!compiled) {
                b.m_parts.clear();
                b.m_expressions.clear();
                break;
            }
            b.m_expressions.push_back(std::move(*compiled));
            const QString shown = text.simplified();
            b.m_parts.push_back({(sign > 0 ? QStringLiteral("+ ") : QStringLiteral("− ")) + shown, shown, sign, -1});
        }
        if (!b.m_parts.empty())
            return b;
    }
    b.m_kind = Kind::Partial;
    b.m_expressions.push_back(fitness.clone());
    const QStringList metrics = FitnessExpression::metricNames();
    const QStringList used = fitness.usedVariables();
    const QStringList& names = fitness.variableNames();
    for (qsizetype i = 0; i < names.size(); ++i)
        if (metrics.contains(names[i]) && used.contains(names[i]))
            b.m_parts.push_back({names[i], names[i], 1, static_cast<int>(i)});
    return b;
}

FitnessBreakdown FitnessBreakdown::clone() const
{
    FitnessBreakdown b;
    b.m_kind = m_kind;
    b.m_parts = m_parts;
    for (const FitnessExpression& e : m_expressions)
        b.m_expressions.push_back(e.clone());
    return b;
}

std::vector<double> FitnessBreakdown::evaluate(std::span<const double> values)
{
    std::vector<double> out;
    out.reserve(m_parts.size());
    if (m_kind == Kind::Sum) {
        for (size_t i = 0; i < m_parts.size(); ++i)
            out.push_back(m_parts[i].sign * m_expressions[i].evaluate(values));
        return out;
    }
    FitnessExpression& whole = m_expressions.front();
    std::vector<double> at(values.begin(), values.end());
    for (const Part& p : m_parts) {
        const auto v = static_cast<size_t>(p.variable);
        const double m = at[v];
        if (m == 0 || !std::isfinite(m)) {
            out.push_back(m == 0 ? 0.0 : std::numeric_limits<double>::quiet_NaN());
            continue;
        }
        const double h = 1e-4 * std::abs(m);
        at[v] = m + h;
        const double up = whole.evaluate(at);
        at[v] = m - h;
        const double down = whole.evaluate(at);
        at[v] = m;
        out.push_back(m * (up - down) / (2 * h));
    }
    return out;
}

} // namespace bebal
