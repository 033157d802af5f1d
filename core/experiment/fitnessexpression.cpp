#include "core/experiment/fitnessexpression.h"

#include "core/formats/nearestname.h"

#include <QRegularExpression>
#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace bebal {

struct FitnessExpression::Impl {
    QString expression;
    QStringList names;
    std::vector<double> values; ///< muparser holds pointers into this buffer: never resized after compile
    mu::Parser parser;
    QStringList used;
};

namespace {

bool isNameStart(QChar c) { return c == u'_' || (c.unicode() < 128 && c.isLetter()); }
bool isNameChar(QChar c) { return isNameStart(c) || (c.unicode() < 128 && c.isDigit()); }

/// muparser reports byte offsets into the UTF-8 text; diagnostics count QString characters.
qsizetype charIndex(const QByteArray& utf8, int bytePos)
{
    const qsizetype pos = std::clamp<qsizetype>(bytePos, 0, utf8.size());
    return QString::fromUtf8(utf8.constData(), pos).size();
}

/// The identifier starting at `index`, or an empty string.
QString nameAt(const QString& text, qsizetype index)
{
    if (index >= text.size() || !isNameStart(text[index]))
        return {};
    qsizetype end = index + 1;
    while (end < text.size() && isNameChar(text[end]))
        ++end;
    return text.mid(index, end - index);
}

QChar nextNonSpace(const QString& text, qsizetype from)
{
    while (from < text.size() && text[from].isSpace())
        ++from;
    return from < text.size() ? text[from] : QChar();
}

/// Where the call `name(` that ends before `before` starts; -1 if not found.
qsizetype callStartBefore(const QString& text, const QString& name, qsizetype before)
{
    for (qsizetype at = text.lastIndexOf(name, std::max<qsizetype>(0, before - 1)); at >= 0;
         at = at == 0 ? -1 : text.lastIndexOf(name, at - 1)) {
        const bool boundary = at == 0 || !isNameChar(text[at - 1]);
        if (boundary && nextNonSpace(text, at + name.size()) == u'(')
            return at;
    }
    return -1;
}

/// The '(' no ')' closes, or -1.
qsizetype unmatchedOpenParen(const QString& text)
{
    std::vector<qsizetype> open;
    for (qsizetype i = 0; i < text.size(); ++i) {
        if (text[i] == u'(')
            open.push_back(i);
        else if (text[i] == u')' && !open.empty())
            open.pop_back();
    }
    return open.empty() ? -1 : open.front();
}

qsizetype topLevelComma(const QString& text)
{
    int depth = 0;
    for (qsizetype i = 0; i < text.size(); ++i) {
        if (text[i] == u'(')
            ++depth;
        else if (text[i] == u')')
            --depth;
        else if (text[i] == u',' && depth <= 0)
            return i;
    }
    return -1;
}

/// A lone '=' (muparser's assignment), which a user comparing values did not mean; -1 if none.
qsizetype assignmentAt(const QString& text)
{
    for (qsizetype i = 0; i < text.size(); ++i) {
        const QChar c = text[i];
        const QChar next = i + 1 < text.size() ? text[i + 1] : QChar();
        if ((c == u'=' || c == u'<' || c == u'>' || c == u'!') && next == u'=') {
            ++i;
            continue;
        }
        if (c == u'=')
            return i;
    }
    return -1;
}

QString cleanedMessage(const mu::ParserError& e)
{
    static const QRegularExpression position(QStringLiteral("\\s*(found\\s+)?at\\s+(expression\\s+)?position\\s+-?\\d+"));
    QString m = QString::fromStdString(e.GetMsg());
    m.remove(position);
    while (m.endsWith(u'.') || m.endsWith(u'!') || m.endsWith(u' '))
        m.chop(1);
    if (!m.isEmpty())
        m[0] = m[0].toLower();
    return m;
}

struct Located {
    qsizetype index; ///< character index inside the expression
    QString message;
};

Located describe(const mu::ParserError& e, const QString& text, const QByteArray& utf8, const QStringList& names,
                 const mu::Parser& parser)
{
    const QString token = QString::fromUtf8(e.GetToken()).trimmed();
    const qsizetype at = e.GetPos() >= 0 ? charIndex(utf8, e.GetPos()) : 0;
    switch (e.GetCode()) {
    case mu::ecUNASSIGNABLE_TOKEN: {
        const QString name = nameAt(text, at);
        if (name.isEmpty()) {
            QString c = text.mid(at, at + 1 < text.size() && text[at].isHighSurrogate() ? 2 : 1);
            QString hint;
            if (c == u"!"_qs)
                hint = QStringLiteral(" (write 'x == 0' to negate)");
            return {at, QStringLiteral("unexpected character '%1'").arg(c) + hint};
        }
        if (nextNonSpace(text, at + name.size()) == u'(') {
            QStringList functions;
            for (const auto& entry : parser.GetFunDef())
                functions << QString::fromStdString(entry.first);
            return {at, QStringLiteral("unknown function '%1'").arg(name) + didYouMean(name, functions)};
        }
        QString hint;
        if (name.compare(u"and"_qs, Qt::CaseInsensitive) == 0)
            hint = QStringLiteral(" (write '&&')");
        else if (name.compare(u"or"_qs, Qt::CaseInsensitive) == 0)
            hint = QStringLiteral(" (write '||')");
        else
            hint = didYouMean(name, names + QStringList{u"_pi"_qs, u"_e"_qs});
        return {at, QStringLiteral("unknown variable '%1'").arg(name) + hint};
    }
    case mu::ecUNEXPECTED_EOF: {
        qsizetype end = text.size();
        while (end > 0 && text[end - 1].isSpace())
            --end;
        return {end, QStringLiteral("unexpected end of expression")};
    }
    case mu::ecUNEXPECTED_OPERATOR:
        return {at, QStringLiteral("unexpected operator '%1'").arg(token)};
    case mu::ecUNEXPECTED_PARENS:
        return {at, QStringLiteral("unexpected '%1'").arg(token)};
    case mu::ecMISSING_PARENS: {
        const qsizetype open = unmatchedOpenParen(text);
        if (open >= 0)
            return {open, QStringLiteral("missing ')' for this '('")};
        return {text.size(), QStringLiteral("missing parenthesis")};
    }
    case mu::ecUNEXPECTED_VAL:
        return {at, QStringLiteral("unexpected number '%1' (an operator is missing before it)").arg(token)};
    case mu::ecUNEXPECTED_VAR:
        return {at, QStringLiteral("unexpected variable '%1' (an operator is missing before it)").arg(token)};
    case mu::ecUNEXPECTED_FUN:
        return {at, QStringLiteral("unexpected function '%1' (an operator is missing before it)").arg(token)};
    case mu::ecUNEXPECTED_ARG_SEP:
        return {at, QStringLiteral("unexpected ','")};
    case mu::ecTOO_MANY_PARAMS:
    case mu::ecTOO_FEW_PARAMS: {
        const qsizetype start = callStartBefore(text, token, at);
        return {start >= 0 ? start : at, QStringLiteral("too %1 arguments for function '%2'")
                                             .arg(e.GetCode() == mu::ecTOO_MANY_PARAMS ? u"many"_qs : u"few"_qs, token)};
    }
    case mu::ecMISSING_ELSE_CLAUSE:
        return {std::max<qsizetype>(0, text.indexOf(u'?')), QStringLiteral("'?' without ':' (write 'condition ? a : b')")};
    case mu::ecMISPLACED_COLON:
        return {at, QStringLiteral("':' without a '?' before it")};
    case mu::ecUNEXPECTED_CONDITIONAL:
        return {at, QStringLiteral("unexpected '?'")};
    case mu::ecUNEXPECTED_STR:
    case mu::ecSTR_RESULT:
    case mu::ecUNTERMINATED_STRING:
    case mu::ecSTRING_EXPECTED:
    case mu::ecVAL_EXPECTED:
        return {std::max<qsizetype>(0, text.indexOf(u'"')), QStringLiteral("strings are not allowed in expressions")};
    default:
        return {at, cleanedMessage(e)};
    }
}

} // namespace

QStringList FitnessExpression::metricNames()
{
    return {u"MAXIMAL_RUNTIME"_qs, u"ACTUAL_RUNTIME"_qs,      u"SIM_TIME"_qs,           u"NR_OF_ROBOTS"_qs,
            u"NR_OF_BLOCKS_DROPPED"_qs, u"BLOCKS_HELD"_qs,    u"DISTANCE_TRAVELLED"_qs, u"COLLISIONS"_qs,
            u"GRIPPER_HOLDING"_qs};
}

std::expected<FitnessExpression, Diagnostic> FitnessExpression::compile(const QString& expression,
                                                                       const QStringList& variableNames,
                                                                       const QString& file, int line, int column)
{
    const auto error = [&](qsizetype index, const QString& message) {
        return std::unexpected(makeError(file, line, column + static_cast<int>(index), message));
    };
    if (expression.trimmed().isEmpty())
        return error(0, QStringLiteral("empty expression"));

    auto impl = std::make_unique<Impl>();
    impl->expression = expression;
    impl->names = variableNames;
    impl->values.assign(static_cast<std::size_t>(variableNames.size()), 0.0);
    for (qsizetype i = 0; i < variableNames.size(); ++i) {
        const QString& name = variableNames[i];
        if (variableNames.indexOf(name) != i)
            return error(0, QStringLiteral("name '%1' is defined twice (a .var variable may not reuse a metric name)").arg(name));
        try {
            impl->parser.DefineVar(name.toStdString(), &impl->values[static_cast<std::size_t>(i)]);
        } catch (const mu::ParserError& e) {
            return error(0, QStringLiteral("variable '%1' cannot be used in expressions: %2").arg(name, cleanedMessage(e)));
        }
    }

    const QByteArray utf8 = expression.toUtf8();
    try {
        impl->parser.SetExpr(utf8.toStdString());
        (void)impl->parser.Eval(); // parses; muparser reports syntax errors only here
    } catch (const mu::ParserError& e) {
        const Located where = describe(e, expression, utf8, variableNames, impl->parser);
        return error(where.index, where.message);
    }
    if (impl->parser.GetNumResults() > 1)
        return error(topLevelComma(expression), QStringLiteral("unexpected ',' outside a function call (an expression has one value)"));
    if (const qsizetype at = assignmentAt(expression); at >= 0)
        return error(at, QStringLiteral("'=' assigns a value; write '==' to compare"));

    try {
        const auto& used = impl->parser.GetUsedVar();
        for (const QString& name : variableNames) {
            if (used.contains(name.toStdString()))
                impl->used << name;
        }
        // GetUsedVar() dropped the bytecode; rebuild it now rather than on the first evaluate().
        (void)impl->parser.Eval();
    } catch (const mu::ParserError& e) {
        return error(0, cleanedMessage(e));
    }
    return FitnessExpression(std::move(impl));
}

FitnessExpression::FitnessExpression(std::unique_ptr<Impl> impl) : m_impl(std::move(impl)) {}
FitnessExpression::FitnessExpression(FitnessExpression&& other) noexcept = default;
FitnessExpression& FitnessExpression::operator=(FitnessExpression&& other) noexcept = default;
FitnessExpression::~FitnessExpression() = default;

FitnessExpression FitnessExpression::clone() const
{
    auto copy = compile(m_impl->expression, m_impl->names);
    Q_ASSERT(copy); // the same text over the same names compiled before
    return std::move(*copy);
}

double FitnessExpression::evaluate(std::span<const double> values)
{
    Q_ASSERT(values.size() == m_impl->values.size());
    std::copy_n(values.begin(), std::min(values.size(), m_impl->values.size()), m_impl->values.begin());
    try {
        return m_impl->parser.Eval();
    } catch (const mu::ParserError&) {
        return std::numeric_limits<double>::quiet_NaN();
    }
}

bool FitnessExpression::holds(std::span<const double> values)
{
    const double v = evaluate(values);
    return !std::isnan(v) && v != 0.0;
}

const QString& FitnessExpression::expression() const { return m_impl->expression; }
const QStringList& FitnessExpression::variableNames() const { return m_impl->names; }
QStringList FitnessExpression::usedVariables() const { return m_impl->used; }

} // namespace bebal
