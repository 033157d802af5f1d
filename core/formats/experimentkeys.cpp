#include "core/formats/experimentkeys.h"

#include "core/formats/experimentfile.h"
#include "core/formats/varfile.h"

#include <QSet>

#include <algorithm>
#include <cmath>
#include <optional>

namespace bebal {

namespace {

using Read = std::function<bool(ExperimentFile&, const ExperimentValue&)>;
using Write = std::function<QString(const ExperimentFile&)>;

QString number(double v)
{
    return VarFile::formatNumber(v);
}

bool isIntegerText(QStringView s, bool allowSign)
{
    qsizetype i = 0;
    if (allowSign && !s.isEmpty() && (s[0] == u'+' || s[0] == u'-'))
        ++i;
    if (i >= s.size())
        return false;
    for (; i < s.size(); ++i) {
        if (s[i] < u'0' || s[i] > u'9')
            return false;
    }
    return true;
}

// A value set in code may hold line breaks; the format has no way to write them.
QString singleLine(QString value)
{
    value.replace(u'\r', u' ');
    value.replace(u'\n', u' ');
    return value;
}

// A path or other single-token value as the file must spell it.
QString quotedIfNeeded(const QString& text)
{
    const QString value = singleLine(text);
    const bool needsQuotes = value.startsWith(u'"') || value.contains(u'#')
        || std::any_of(value.begin(), value.end(), [](QChar c) { return c.isSpace(); });
    return needsQuotes ? u'"' + value + u'"' : value;
}

struct Part {
    QStringView text;
    int column = 0; // 1-based
};

// Calls `visit(part)` for each piece of `value` between ':'s, with its column in the line,
// until `visit` returns false. No list is built: a 10 MB line may hold millions of pieces.
template <typename Visit>
void forEachColonPart(QStringView value, int column, Visit visit)
{
    qsizetype start = 0;
    while (true) {
        const qsizetype colon = value.indexOf(u':', start);
        const qsizetype end = colon < 0 ? value.size() : colon;
        if (!visit(Part{value.sliced(start, end - start), column + static_cast<int>(start)}) || colon < 0)
            return;
        start = colon + 1;
    }
}

std::optional<double> real(const ExperimentValue& v)
{
    const std::optional<double> x = VarFile::parseNumber(v.text);
    if (!x) {
        v.error(v.column, QStringLiteral("%1 must be a number, not '%2'").arg(v.key, shownText(v.text)));
        return std::nullopt;
    }
    if (!std::isfinite(*x)) {
        v.error(v.column, QStringLiteral("%1 must be a finite number, not '%2'").arg(v.key, shownText(v.text)));
        return std::nullopt;
    }
    return x;
}

std::optional<int> integer(const ExperimentValue& v)
{
    if (!isIntegerText(v.text, true)) {
        v.error(v.column, QStringLiteral("%1 must be an integer, not '%2'").arg(v.key, shownText(v.text)));
        return std::nullopt;
    }
    bool ok = false;
    const int n = v.text.toInt(&ok);
    if (!ok) {
        v.error(v.column, QStringLiteral("value '%1' is too large for %2").arg(shownText(v.text), v.key));
        return std::nullopt;
    }
    return n;
}

// The kinds of key. Each returns the whole declaration but the name.

ExperimentKey text(const QString& name, QString ExperimentFile::*field)
{
    return {name, {}, false,
            [field](ExperimentFile& f, const ExperimentValue& v) {
                f.*field = v.text;
                return true;
            },
            [field](const ExperimentFile& f) { return quotedIfNeeded(f.*field); }};
}

ExperimentKey expression(const QString& name, QString ExperimentFile::*field)
{
    return {name, {}, true,
            [field](ExperimentFile& f, const ExperimentValue& v) {
                f.*field = v.text;
                return true;
            },
            [field](const ExperimentFile& f) { return singleLine(f.*field); }};
}

/// A finite number that must pass `valid` (else "KEY must be <requirement>").
template <typename Valid>
ExperimentKey realKey(const QString& name, double ExperimentFile::*field, Valid valid, const QString& requirement)
{
    return {name, {}, false,
            [=](ExperimentFile& f, const ExperimentValue& v) {
                const auto x = real(v);
                if (!x)
                    return false;
                if (!valid(*x))
                    return v.fail(requirement);
                f.*field = *x;
                return true;
            },
            [field](const ExperimentFile& f) { return number(f.*field); }};
}

template <typename Valid>
ExperimentKey optionalReal(const QString& name, std::optional<double> ExperimentFile::*field, Valid valid, const QString& requirement)
{
    return {name, {}, false,
            [=](ExperimentFile& f, const ExperimentValue& v) {
                const auto x = real(v);
                if (!x)
                    return false;
                if (!valid(*x))
                    return v.fail(requirement);
                f.*field = *x;
                return true;
            },
            [field](const ExperimentFile& f) { return f.*field ? number(*(f.*field)) : QString(); }};
}

ExperimentKey rate(const QString& name, double ExperimentFile::*field)
{
    return realKey(name, field, [](double v) { return v >= 0 && v <= 1; }, QStringLiteral("between 0 and 1"));
}

ExperimentKey count(const QString& name, int ExperimentFile::*field, int minimum, const QString& requirement)
{
    return {name, {}, false,
            [=](ExperimentFile& f, const ExperimentValue& v) {
                const auto n = integer(v);
                if (!n)
                    return false;
                if (*n < minimum)
                    return v.fail(requirement);
                f.*field = *n;
                return true;
            },
            [field](const ExperimentFile& f) { return QString::number(f.*field); }};
}

/// Milliseconds ≥ 1, at most `max` if given.
ExperimentKey interval(const QString& name, std::optional<int> ExperimentFile::*field, std::optional<int> max)
{
    return {name, {}, false,
            [=](ExperimentFile& f, const ExperimentValue& v) {
                const auto n = integer(v);
                if (!n)
                    return false;
                if (*n < 1)
                    return v.fail(QStringLiteral("greater than 0 (milliseconds)"));
                f.*field = *n;
                return !max || *n <= *max || v.fail(QStringLiteral("at most %1 (milliseconds per step)").arg(*max));
            },
            [field](const ExperimentFile& f) { return f.*field ? QString::number(*(f.*field)) : QString(); }};
}

bool readSeed(ExperimentFile& f, const ExperimentValue& v)
{
    if (!isIntegerText(v.text, false))
        return v.fail(QStringLiteral("a non-negative integer"));
    bool ok = false;
    const quint64 n = v.text.toULongLong(&ok);
    if (!ok) {
        v.error(v.column, QStringLiteral("value '%1' is too large for %2").arg(shownText(v.text), v.key));
        return false;
    }
    f.seed = n;
    return true;
}

bool readLogMovement(ExperimentFile& f, const ExperimentValue& v)
{
    const QString mode = v.text.toLower();
    if (mode != u"best" && mode != u"all" && mode != u"none")
        return v.fail(QStringLiteral("best, all or none"));
    f.logMovement = mode;
    return true;
}

bool readGenes(ExperimentFile& f, const ExperimentValue& v)
{
    bool ok = true;
    QStringList names;
    QSet<QString> seen;
    forEachColonPart(v.text, v.column, [&](const Part& part) {
        const QString name = part.text.toString();
        if (name.isEmpty()) {
            v.error(part.column, QStringLiteral("empty gene name in GENES (remove the extra ':')"));
            ok = false;
        } else if (!VarFile::isIdentifier(name)) {
            v.error(part.column, QStringLiteral("gene '%1' is not a valid variable name").arg(shownText(name)));
            ok = false;
        } else if (seen.contains(name)) {
            v.error(part.column, QStringLiteral("duplicate gene '%1' in GENES").arg(shownText(name)));
            ok = false;
        } else {
            seen.insert(name);
            names.append(name);
        }
        return !v.stopped();
    });
    f.genes = names;
    return ok;
}

bool readGeneRanges(ExperimentFile& f, const ExperimentValue& v)
{
    bool ok = true;
    QList<GeneRange> ranges;
    forEachColonPart(v.text, v.column, [&](const Part& part) {
        const QStringView s = part.text;
        if (s.isEmpty()) {
            v.error(part.column, QStringLiteral("empty gene range in GENE_RANGES (remove the extra ':')"));
            ok = false;
            return !v.stopped();
        }
        // The separator is the first '-' that cannot belong to a number: not a leading sign,
        // not an exponent's sign ("1e-3-2"), not the sign of the max ("-20.0--5.0").
        bool split = false;
        double min = 0;
        double max = 0;
        for (qsizetype k = 1; k + 1 < s.size(); ++k) {
            const QChar before = s[k - 1];
            if (s[k] != u'-' || before == u'e' || before == u'E' || before == u'-' || before == u'+')
                continue;
            const std::optional<double> left = VarFile::parseNumber(s.first(k));
            const std::optional<double> right = VarFile::parseNumber(s.sliced(k + 1));
            if (left && right) {
                split = true;
                min = *left;
                max = *right;
            }
            break;
        }
        const QString shownRange = shownText(s);
        if (!split) {
            v.error(part.column, QStringLiteral("malformed gene range '%1' (expected MIN-MAX, e.g. 10.0-10000.0 or -20.0--5.0)").arg(shownRange));
            ok = false;
        } else if (!std::isfinite(min) || !std::isfinite(max)) {
            v.error(part.column, QStringLiteral("gene range '%1' must use finite numbers").arg(shownRange));
            ok = false;
        } else if (min > max) {
            v.error(part.column, QStringLiteral("gene range '%1' has its min greater than its max").arg(shownRange));
            ok = false;
        } else {
            ranges.append(GeneRange{min, max});
        }
        return !v.stopped();
    });
    f.geneRanges = ranges;
    return ok;
}

QString writeGeneRanges(const ExperimentFile& f)
{
    QStringList parts;
    for (const GeneRange& r : f.geneRanges)
        parts.append(number(r.min) + u'-' + number(r.max));
    return parts.join(u':');
}

QList<ExperimentKey> declareKeys()
{
    using F = ExperimentFile;
    const QString atLeastOne = QStringLiteral("at least 1");
    ExperimentKey behaviours = text(QStringLiteral("BEHAVIOURS-FILE"), &F::behavioursFile);
    behaviours.aliases = {QStringLiteral("RULES-FILE")};
    ExperimentKey playerExecutable = text(QStringLiteral("PLAYER-EXECUTABLE"), &F::playerExecutable);
    playerExecutable.read = [](ExperimentFile& f, const ExperimentValue& v) {
        f.playerExecutable = v.text;
        v.notice(Diagnostic{QString(), v.line, v.keyColumn, QStringLiteral("PLAYER-EXECUTABLE is ignored: Bebal Studio simulates internally"),
                            Diagnostic::Severity::Note});
        return true;
    };
    return {
        // thesis §4.11, in its listing's order
        rate(QStringLiteral("CROSSOVER_RATE"), &F::crossoverRate),
        rate(QStringLiteral("MUTATION_RATE"), &F::mutationRate),
        count(QStringLiteral("NUM_ELITE"), &F::numElite, 0, QStringLiteral("at least 0")),
        count(QStringLiteral("POPULATION_SIZE"), &F::populationSize, 1, atLeastOne),
        text(QStringLiteral("PLAYER_CONFIG"), &F::playerConfig),
        behaviours,
        text(QStringLiteral("VAR-FILE"), &F::varFile),
        {QStringLiteral("GENES"), {}, false, readGenes, [](const F& f) { return f.genes.join(u':'); }},
        {QStringLiteral("GENE_RANGES"), {}, false, readGeneRanges, writeGeneRanges},
        count(QStringLiteral("TOURNAMENT_SIZE"), &F::tournamentSize, 1, atLeastOne),
        count(QStringLiteral("GENERATIONS"), &F::generations, 1, atLeastOne),
        text(QStringLiteral("LOG_FOLDER"), &F::logFolder),
        interval(QStringLiteral("SIM_INTERVAL_REAL"), &F::simIntervalReal, std::nullopt), // GUI pacing: no upper bound
        // The simulator steps 1 ms to 1 s (as for a world's interval_sim).
        interval(QStringLiteral("SIM_INTERVAL_SIM"), &F::simIntervalSim, 1000),
        playerExecutable,
        // extensions
        text(QStringLiteral("WORLD"), &F::world),
        rate(QStringLiteral("TOURNAMENT_P"), &F::tournamentP),
        realKey(QStringLiteral("CREEP"), &F::creep, [](double v) { return v > 0 && v <= 1; }, QStringLiteral("greater than 0 and at most 1")),
        count(QStringLiteral("TRIALS"), &F::trials, 1, atLeastOne),
        {QStringLiteral("SEED"), {}, false, readSeed, [](const F& f) { return QString::number(f.seed); }},
        count(QStringLiteral("THREADS"), &F::threads, 0, QStringLiteral("at least 0 (0 = all cores)")),
        optionalReal(QStringLiteral("MAX_SIM_TIME"), &F::maxSimTime, [](double v) { return v > 0; }, QStringLiteral("greater than 0 (seconds)")),
        expression(QStringLiteral("FITNESS"), &F::fitness),
        expression(QStringLiteral("ABORT"), &F::abort),
        {QStringLiteral("LOG_MOVEMENT"), {}, false, readLogMovement, [](const F& f) { return quotedIfNeeded(f.logMovement); }},
        optionalReal(QStringLiteral("TARGET_FITNESS"), &F::targetFitness, [](double) { return true; }, QString()),
        optionalReal(QStringLiteral("TRIAL_WALL_LIMIT"), &F::trialWallLimit, [](double v) { return v >= 0; },
                     QStringLiteral("at least 0 (seconds of wall-clock time per trial; 0 = no limit)")),
        text(QStringLiteral("PLUGINS"), &F::plugins),
    };
}

} // namespace

bool ExperimentValue::fail(const QString& requirement) const
{
    error(column, QStringLiteral("%1 must be %2, not '%3'").arg(key, requirement, shownText(text)));
    return false;
}

const QList<ExperimentKey>& experimentKeys()
{
    static const QList<ExperimentKey> keys = declareKeys();
    return keys;
}

const ExperimentKey* experimentKey(QStringView written)
{
    for (const ExperimentKey& k : experimentKeys())
        if (k.name == written || k.aliases.contains(written))
            return &k;
    return nullptr;
}

} // namespace bebal
