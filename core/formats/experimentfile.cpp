#include "core/formats/experimentfile.h"

#include "core/formats/nearestname.h"
#include "core/formats/varfile.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QHash>
#include "core/formats/textfile.h"
#include <QSet>

#include <algorithm>
#include <cmath>

namespace bebal {

namespace {

constexpr int kMaxErrors = 50;
constexpr qsizetype kMaxHintLength = 64; // longer names are not typos; edit distance would be slow
constexpr qsizetype kKeyWidth = 20;      // appended keys are padded like the thesis's listing
constexpr QChar kByteOrderMark(0xFEFF);

const QString kGenes = QStringLiteral("GENES");
const QString kGeneRanges = QStringLiteral("GENE_RANGES");
const QString kBehavioursFile = QStringLiteral("BEHAVIOURS-FILE");
const QString kRulesFile = QStringLiteral("RULES-FILE");
const QString kPopulationSize = QStringLiteral("POPULATION_SIZE");
const QString kNumElite = QStringLiteral("NUM_ELITE");
const QString kTournamentSize = QStringLiteral("TOURNAMENT_SIZE");
const QString kPlayerConfig = QStringLiteral("PLAYER_CONFIG");
const QString kWorld = QStringLiteral("WORLD");
const QString kPlayerExecutable = QStringLiteral("PLAYER-EXECUTABLE");


bool isExpressionKey(const QString& key)
{
    return key == u"FITNESS" || key == u"ABORT";
}

QString canonicalKey(const QString& key)
{
    if (key == kRulesFile)
        return kBehavioursFile;
    return ExperimentFile::knownKeys().contains(key) ? key : QString();
}

// "POPULATION_SIZE", "population-size" and "Population_Size" all become "POPULATION_SIZE".
QString normalizedKey(const QString& key)
{
    QString s = key.toUpper();
    s.replace(u'-', u'_');
    return s;
}

QString keyHint(const QString& key)
{
    QStringList candidates = ExperimentFile::knownKeys();
    candidates.append(kRulesFile);
    const QString normal = normalizedKey(key);
    for (const QString& candidate : std::as_const(candidates)) {
        if (normalizedKey(candidate) == normal)
            return QStringLiteral(" (did you mean '%1'?)").arg(candidate);
    }
    return key.size() <= kMaxHintLength ? didYouMean(key, candidates) : QString();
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

QString plural(qsizetype n, const QString& one, const QString& many)
{
    return QString::number(n) + u' ' + (n == 1 ? one : many);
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

// Fields written as text, by key (paths are quoted when needed, expressions are the rest of the line).
const QHash<QString, QString ExperimentFile::*>& textFields()
{
    static const QHash<QString, QString ExperimentFile::*> fields{
        {kPlayerConfig, &ExperimentFile::playerConfig},   {kWorld, &ExperimentFile::world},
        {kBehavioursFile, &ExperimentFile::behavioursFile}, {QStringLiteral("VAR-FILE"), &ExperimentFile::varFile},
        {QStringLiteral("LOG_FOLDER"), &ExperimentFile::logFolder}, {QStringLiteral("LOG_MOVEMENT"), &ExperimentFile::logMovement},
        {kPlayerExecutable, &ExperimentFile::playerExecutable},
        {QStringLiteral("FITNESS"), &ExperimentFile::fitness},  {QStringLiteral("ABORT"), &ExperimentFile::abort},
    };
    return fields;
}

const QHash<QString, double ExperimentFile::*>& realFields()
{
    static const QHash<QString, double ExperimentFile::*> fields{
        {QStringLiteral("CROSSOVER_RATE"), &ExperimentFile::crossoverRate},
        {QStringLiteral("MUTATION_RATE"), &ExperimentFile::mutationRate},
        {QStringLiteral("TOURNAMENT_P"), &ExperimentFile::tournamentP},
        {QStringLiteral("CREEP"), &ExperimentFile::creep},
    };
    return fields;
}

const QHash<QString, int ExperimentFile::*>& intFields()
{
    static const QHash<QString, int ExperimentFile::*> fields{
        {kNumElite, &ExperimentFile::numElite},     {kPopulationSize, &ExperimentFile::populationSize},
        {kTournamentSize, &ExperimentFile::tournamentSize}, {QStringLiteral("GENERATIONS"), &ExperimentFile::generations},
        {QStringLiteral("TRIALS"), &ExperimentFile::trials}, {QStringLiteral("THREADS"), &ExperimentFile::threads},
    };
    return fields;
}

} // namespace

// One parse: fills an ExperimentFile line by line, collecting every error, then cross-checks.
class ExperimentFile::Parser {
public:
    Parser(ExperimentFile& file, const QString& fileName) : m_file(file), m_fileName(fileName) {}

    void run(QStringView text);
    [[nodiscard]] Diagnostics takeErrors();

private:
    struct Seen {
        int line = 0;
        int keyColumn = 0;
        int valueColumn = 0;
        QString written; // the key as spelled (an alias or the canonical name)
        QString value;
        bool ok = true; // the value parsed and passed its own checks
    };

    void report(int line, int column, const QString& message);
    void parseLine(Line& line, int lineNumber);
    bool apply(const QString& key, const QString& value, const Seen& at);
    std::optional<double> real(const QString& key, const QString& value, const Seen& at);
    std::optional<int> integer(const QString& key, const QString& value, const Seen& at);
    bool genes(const QString& value, const Seen& at);
    bool geneRanges(const QString& value, const Seen& at);
    void crossCheck();

    ExperimentFile& m_file;
    QString m_fileName;
    Diagnostics m_errors;
    bool m_stopped = false;
    QHash<QString, Seen> m_seen; // canonical key → where it was set
};

void ExperimentFile::Parser::report(int line, int column, const QString& message)
{
    if (m_stopped)
        return;
    if (m_errors.size() == kMaxErrors) {
        m_errors.append(makeError(m_fileName, line, 0, QStringLiteral("too many errors, stopping after %1").arg(kMaxErrors)));
        m_stopped = true;
        return;
    }
    m_errors.append(makeError(m_fileName, line, column, message));
}

void ExperimentFile::Parser::run(QStringView text)
{
    int lineNumber = 0;
    qsizetype pos = 0;
    while (pos < text.size() && !m_stopped) {
        ++lineNumber;
        Line line;
        line.line = lineNumber;
        const qsizetype newline = text.indexOf(u'\n', pos);
        qsizetype end = newline < 0 ? text.size() : newline;
        const qsizetype next = newline < 0 ? text.size() : newline + 1;
        if (newline >= 0) {
            if (end > pos && text[end - 1] == u'\r') {
                --end;
                line.newline = QStringLiteral("\r\n");
            } else {
                line.newline = QStringLiteral("\n");
            }
        }
        line.text = text.sliced(pos, end - pos).toString();
        pos = next;
        parseLine(line, lineNumber);
        m_file.m_lines.append(std::move(line));
    }
    if (!m_stopped)
        crossCheck();
    // Cross-checks come last but belong to earlier lines; "too many errors" stays at the end.
    std::stable_sort(m_errors.begin(), m_stopped ? m_errors.end() - 1 : m_errors.end(),
                     [](const Diagnostic& a, const Diagnostic& b) {
        return std::pair(a.line, a.column) < std::pair(b.line, b.column);
    });
    std::stable_sort(m_file.m_notices.begin(), m_file.m_notices.end(), [](const Diagnostic& a, const Diagnostic& b) {
        return std::pair(a.line, a.column) < std::pair(b.line, b.column);
    });
}

Diagnostics ExperimentFile::Parser::takeErrors()
{
    return std::move(m_errors);
}

void ExperimentFile::Parser::parseLine(Line& line, int lineNumber)
{
    const QStringView t(line.text);
    const qsizetype n = t.size();
    auto skipSpace = [&](qsizetype i) {
        while (i < n && t[i].isSpace())
            ++i;
        return i;
    };
    auto tokenEnd = [&](qsizetype i) {
        while (i < n && !t[i].isSpace() && t[i] != u'#')
            ++i;
        return i;
    };

    qsizetype i = skipSpace(0);
    if (i >= n || t[i] == u'#')
        return; // blank or comment line
    const qsizetype keyStart = i;
    i = tokenEnd(i);
    const QString written = t.sliced(keyStart, i - keyStart).toString();
    Seen at;
    at.line = lineNumber;
    at.keyColumn = static_cast<int>(keyStart) + 1;

    const QString key = canonicalKey(written);
    if (key.isEmpty()) {
        report(lineNumber, at.keyColumn, QStringLiteral("unknown key '%1'%2").arg(shownText(written), keyHint(written)));
        return;
    }
    if (const auto first = m_seen.constFind(key); first != m_seen.constEnd()) {
        report(lineNumber, at.keyColumn,
               written == first->written
                   ? QStringLiteral("duplicate key '%1' (already set on line %2)").arg(written).arg(first->line)
                   : QStringLiteral("duplicate key '%1' (same as %2, already set on line %3)")
                         .arg(written, first->written).arg(first->line));
        return;
    }
    at.written = written;
    line.key = key;

    QString value;
    if (isExpressionKey(key)) {
        // An expression is the rest of the line: it contains spaces.
        const qsizetype start = skipSpace(i);
        qsizetype end = t.indexOf(u'#', start);
        if (end < 0)
            end = n;
        while (end > start && t[end - 1].isSpace())
            --end;
        line.valueStart = start;
        line.valueEnd = end;
        at.valueColumn = static_cast<int>(start) + 1;
        value = t.sliced(start, end - start).toString();
    } else {
        i = skipSpace(i);
        if (i < n && t[i] == u'"') {
            const qsizetype close = t.indexOf(u'"', i + 1);
            if (close < 0) {
                report(lineNumber, static_cast<int>(i) + 1,
                       QStringLiteral("unterminated quoted value for %1 (add the closing '\"')").arg(key));
                at.ok = false;
                m_seen.insert(key, at);
                return;
            }
            line.valueStart = i;
            line.valueEnd = close + 1;
            at.valueColumn = static_cast<int>(i) + 2;
            value = t.sliced(i + 1, close - i - 1).toString();
            i = close + 1;
        } else if (i < n && t[i] != u'#') {
            const qsizetype end = tokenEnd(i);
            line.valueStart = i;
            line.valueEnd = end;
            at.valueColumn = static_cast<int>(i) + 1;
            value = t.sliced(i, end - i).toString();
            i = end;
        }
        if (!value.isEmpty()) {
            i = skipSpace(i);
            if (i < n && t[i] != u'#') {
                const QStringView extra = t.sliced(i, tokenEnd(i) - i);
                report(lineNumber, static_cast<int>(i) + 1,
                       QStringLiteral("unexpected '%1' after the value of %2 (quote values that contain spaces)")
                           .arg(shownText(extra), key));
            }
        }
    }
    at.value = value;
    if (value.isEmpty()) {
        report(lineNumber, at.keyColumn, QStringLiteral("missing value for %1").arg(key));
        at.ok = false;
    } else {
        at.ok = apply(key, value, at);
    }
    m_seen.insert(key, at);
}

std::optional<double> ExperimentFile::Parser::real(const QString& key, const QString& value, const Seen& at)
{
    const std::optional<double> v = VarFile::parseNumber(value);
    if (!v) {
        report(at.line, at.valueColumn, QStringLiteral("%1 must be a number, not '%2'").arg(key, shownText(value)));
        return std::nullopt;
    }
    if (!std::isfinite(*v)) {
        report(at.line, at.valueColumn, QStringLiteral("%1 must be a finite number, not '%2'").arg(key, shownText(value)));
        return std::nullopt;
    }
    return v;
}

std::optional<int> ExperimentFile::Parser::integer(const QString& key, const QString& value, const Seen& at)
{
    if (!isIntegerText(value, true)) {
        report(at.line, at.valueColumn, QStringLiteral("%1 must be an integer, not '%2'").arg(key, shownText(value)));
        return std::nullopt;
    }
    bool ok = false;
    const int v = value.toInt(&ok);
    if (!ok) {
        report(at.line, at.valueColumn, QStringLiteral("value '%1' is too large for %2").arg(shownText(value), key));
        return std::nullopt;
    }
    return v;
}

bool ExperimentFile::Parser::apply(const QString& key, const QString& value, const Seen& at)
{
    ExperimentFile& f = m_file;
    auto fail = [&](const QString& requirement) {
        report(at.line, at.valueColumn, QStringLiteral("%1 must be %2, not '%3'").arg(key, requirement, shownText(value)));
        return false;
    };
    // A number that must pass `valid` (else "KEY must be <requirement>"), stored by `store`.
    auto realField = [&](auto valid, const QString& requirement, auto store) {
        const auto v = real(key, value, at);
        if (!v)
            return false;
        if (!valid(*v))
            return fail(requirement);
        store(*v);
        return true;
    };
    auto intField = [&](int minimum, const QString& requirement, auto store) {
        const auto v = integer(key, value, at);
        if (!v)
            return false;
        if (*v < minimum)
            return fail(requirement);
        store(*v);
        return true;
    };
    auto rate = [&](double& field) {
        return realField([](double v) { return v >= 0 && v <= 1; }, QStringLiteral("between 0 and 1"),
                         [&](double v) { field = v; });
    };
    auto count = [&](int& field, int minimum, const QString& requirement) {
        return intField(minimum, requirement, [&](int v) { field = v; });
    };
    auto interval = [&](std::optional<int>& field) {
        // The simulator steps 1 ms to 1 s (as for a world's interval_sim); pacing has no upper bound.
        const bool simulated = &field == &f.simIntervalSim;
        return intField(1, QStringLiteral("greater than 0 (milliseconds)"), [&](int v) { field = v; }) &&
               (!simulated || *field <= 1000 || fail(QStringLiteral("at most 1000 (milliseconds per step)")));
    };
    const QString atLeastOne = QStringLiteral("at least 1");

    if (key == u"CROSSOVER_RATE")
        return rate(f.crossoverRate);
    if (key == u"MUTATION_RATE")
        return rate(f.mutationRate);
    if (key == u"TOURNAMENT_P")
        return rate(f.tournamentP);
    if (key == u"CREEP")
        return realField([](double v) { return v > 0 && v <= 1; }, QStringLiteral("greater than 0 and at most 1"),
                         [&](double v) { f.creep = v; });
    if (key == u"MAX_SIM_TIME")
        return realField([](double v) { return v > 0; }, QStringLiteral("greater than 0 (seconds)"),
                         [&](double v) { f.maxSimTime = v; });
    if (key == u"TARGET_FITNESS")
        return realField([](double) { return true; }, QString(), [&](double v) { f.targetFitness = v; });
    if (key == u"TRIAL_WALL_LIMIT")
        return realField([](double v) { return v >= 0; }, QStringLiteral("at least 0 (seconds of wall-clock time per trial; 0 = no limit)"),
                         [&](double v) { f.trialWallLimit = v; });
    if (key == kNumElite)
        return count(f.numElite, 0, QStringLiteral("at least 0"));
    if (key == kPopulationSize)
        return count(f.populationSize, 1, atLeastOne);
    if (key == kTournamentSize)
        return count(f.tournamentSize, 1, atLeastOne);
    if (key == u"GENERATIONS")
        return count(f.generations, 1, atLeastOne);
    if (key == u"TRIALS")
        return count(f.trials, 1, atLeastOne);
    if (key == u"THREADS")
        return count(f.threads, 0, QStringLiteral("at least 0 (0 = all cores)"));
    if (key == u"SIM_INTERVAL_REAL")
        return interval(f.simIntervalReal);
    if (key == u"SIM_INTERVAL_SIM")
        return interval(f.simIntervalSim);
    if (key == u"SEED") {
        if (!isIntegerText(value, false))
            return fail(QStringLiteral("a non-negative integer"));
        bool ok = false;
        const quint64 v = value.toULongLong(&ok);
        if (!ok) {
            report(at.line, at.valueColumn, QStringLiteral("value '%1' is too large for %2").arg(shownText(value), key));
            return false;
        }
        f.seed = v;
        return true;
    }
    if (key == u"LOG_MOVEMENT") {
        const QString mode = value.toLower();
        if (mode != u"best" && mode != u"all" && mode != u"none")
            return fail(QStringLiteral("best, all or none"));
        f.logMovement = mode;
        return true;
    }
    if (key == kGenes)
        return genes(value, at);
    if (key == kGeneRanges)
        return geneRanges(value, at);
    if (const auto field = textFields().value(key))
        f.*field = value;
    if (key == kPlayerExecutable)
        f.m_notices.append(Diagnostic{m_fileName, at.line, at.keyColumn,
                                      QStringLiteral("PLAYER-EXECUTABLE is ignored: Bebal Studio simulates internally"),
                                      Diagnostic::Severity::Note});
    return true;
}

bool ExperimentFile::Parser::genes(const QString& value, const Seen& at)
{
    bool ok = true;
    QStringList names;
    QSet<QString> seen;
    forEachColonPart(value, at.valueColumn, [&](const Part& part) {
        const QString name = part.text.toString();
        if (name.isEmpty()) {
            report(at.line, part.column, QStringLiteral("empty gene name in GENES (remove the extra ':')"));
            ok = false;
        } else if (!VarFile::isIdentifier(name)) {
            report(at.line, part.column, QStringLiteral("gene '%1' is not a valid variable name").arg(shownText(name)));
            ok = false;
        } else if (seen.contains(name)) {
            report(at.line, part.column, QStringLiteral("duplicate gene '%1' in GENES").arg(shownText(name)));
            ok = false;
        } else {
            seen.insert(name);
            names.append(name);
        }
        return !m_stopped;
    });
    m_file.genes = names;
    return ok;
}

bool ExperimentFile::Parser::geneRanges(const QString& value, const Seen& at)
{
    bool ok = true;
    QList<GeneRange> ranges;
    forEachColonPart(value, at.valueColumn, [&](const Part& part) {
        const QStringView s = part.text;
        if (s.isEmpty()) {
            report(at.line, part.column, QStringLiteral("empty gene range in GENE_RANGES (remove the extra ':')"));
            ok = false;
            return !m_stopped;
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
            report(at.line, part.column,
                   QStringLiteral("malformed gene range '%1' (expected MIN-MAX, e.g. 10.0-10000.0 or -20.0--5.0)")
                       .arg(shownRange));
            ok = false;
        } else if (!std::isfinite(min) || !std::isfinite(max)) {
            report(at.line, part.column, QStringLiteral("gene range '%1' must use finite numbers").arg(shownRange));
            ok = false;
        } else if (min > max) {
            report(at.line, part.column,
                   QStringLiteral("gene range '%1' has its min greater than its max").arg(shownRange));
            ok = false;
        } else {
            ranges.append(GeneRange{min, max});
        }
        return !m_stopped;
    });
    m_file.geneRanges = ranges;
    return ok;
}

void ExperimentFile::Parser::crossCheck()
{
    const ExperimentFile& f = m_file;
    const auto genesAt = m_seen.constFind(kGenes);
    const auto rangesAt = m_seen.constFind(kGeneRanges);
    const bool hasGenes = genesAt != m_seen.constEnd();
    const bool hasRanges = rangesAt != m_seen.constEnd();
    if (hasGenes && !hasRanges) {
        report(genesAt->line, genesAt->keyColumn,
               QStringLiteral("GENES is set but GENE_RANGES is missing (one MIN-MAX range per gene)"));
    } else if (hasRanges && !hasGenes) {
        report(rangesAt->line, rangesAt->keyColumn, QStringLiteral("GENE_RANGES is set but GENES is missing"));
    } else if (hasGenes && genesAt->ok && rangesAt->ok && f.genes.size() != f.geneRanges.size()) {
        report(rangesAt->line, rangesAt->valueColumn,
               QStringLiteral("GENE_RANGES has %1 but GENES has %2 (one MIN-MAX range per gene)")
                   .arg(plural(f.geneRanges.size(), QStringLiteral("range"), QStringLiteral("ranges")),
                        plural(f.genes.size(), QStringLiteral("gene"), QStringLiteral("genes"))));
    }

    const auto popAt = m_seen.constFind(kPopulationSize);
    if (popAt != m_seen.constEnd() && !popAt->ok)
        return;
    const QString pop = QString::number(f.populationSize);
    const auto eliteAt = m_seen.constFind(kNumElite);
    if (f.numElite >= f.populationSize) {
        if (eliteAt != m_seen.constEnd() && eliteAt->ok)
            report(eliteAt->line, eliteAt->valueColumn,
                   QStringLiteral("NUM_ELITE must be less than POPULATION_SIZE (%1), not '%2'").arg(pop, eliteAt->value));
        else if (eliteAt == m_seen.constEnd() && popAt != m_seen.constEnd())
            report(popAt->line, popAt->valueColumn,
                   QStringLiteral("POPULATION_SIZE must be greater than NUM_ELITE (%1 by default), not '%2'")
                       .arg(QString::number(f.numElite), popAt->value));
    }
    const auto tournamentAt = m_seen.constFind(kTournamentSize);
    if (f.tournamentSize > f.populationSize) {
        if (tournamentAt != m_seen.constEnd() && tournamentAt->ok)
            report(tournamentAt->line, tournamentAt->valueColumn,
                   QStringLiteral("TOURNAMENT_SIZE must be at most POPULATION_SIZE (%1), not '%2'")
                       .arg(pop, tournamentAt->value));
        else if (tournamentAt == m_seen.constEnd() && popAt != m_seen.constEnd())
            report(popAt->line, popAt->valueColumn,
                   QStringLiteral("POPULATION_SIZE must be at least TOURNAMENT_SIZE (%1 by default), not '%2'")
                       .arg(QString::number(f.tournamentSize), popAt->value));
    }

    const auto configAt = m_seen.constFind(kPlayerConfig);
    if (configAt != m_seen.constEnd() && m_seen.contains(kWorld))
        m_file.m_notices.append(makeWarning(m_fileName, configAt->line, configAt->keyColumn,
                                            QStringLiteral("PLAYER_CONFIG is ignored because WORLD is set")));
}

std::expected<ExperimentFile, Diagnostics> ExperimentFile::parse(const QString& text, const QString& fileName)
{
    ExperimentFile file;
    file.m_fileName = fileName;
    QStringView rest(text);
    if (rest.startsWith(kByteOrderMark)) {
        file.m_bom = true;
        rest = rest.mid(1);
    }
    Parser parser(file, fileName);
    parser.run(rest);
    Diagnostics errors = parser.takeErrors();
    if (!errors.isEmpty())
        return std::unexpected(std::move(errors));
    for (Line& line : file.m_lines) {
        if (!line.key.isEmpty())
            line.parsed = file.valueText(line.key);
    }
    return file;
}

std::expected<ExperimentFile, Diagnostics> ExperimentFile::load(const QString& path)
{
    if (QFileInfo(path).isDir())
        return std::unexpected(Diagnostics{makeError(path, 0, 0, QStringLiteral("cannot read file: it is a folder"))});
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return std::unexpected(Diagnostics{makeError(path, 0, 0, QStringLiteral("cannot read file: %1").arg(f.errorString()))});
    return parse(QString::fromUtf8(f.readAll()), path);
}

Diagnostics ExperimentFile::checkGenes(const VarFile& vars) const
{
    Diagnostics out;
    const Line* genesLine = lineFor(kGenes);
    // Where each gene was written; genes edited since loading fall back to the value's start.
    QHash<QString, int> columns;
    int valueColumn = 0;
    if (genesLine) {
        const bool quoted = genesLine->text.at(genesLine->valueStart) == u'"';
        const qsizetype start = genesLine->valueStart + (quoted ? 1 : 0);
        const qsizetype end = genesLine->valueEnd - (quoted ? 1 : 0);
        valueColumn = static_cast<int>(start) + 1;
        forEachColonPart(QStringView(genesLine->text).sliced(start, end - start), valueColumn, [&](const Part& part) {
            if (!columns.contains(part.text.toString()))
                columns.insert(part.text.toString(), part.column);
            return true;
        });
    }
    const QString varName = vars.fileName().isEmpty() ? QStringLiteral("the .var file")
                                                      : u'\'' + QFileInfo(vars.fileName()).fileName() + u'\'';
    const QStringList candidates = vars.names();
    for (const QString& gene : genes) {
        if (vars.contains(gene))
            continue;
        const QString hint = gene.size() <= kMaxHintLength ? didYouMean(gene, candidates) : QString();
        out.append(makeError(m_fileName, genesLine ? genesLine->line : 0, columns.value(gene, valueColumn),
                             QStringLiteral("gene '%1' is not a variable of %2%3").arg(shownText(gene), varName, hint)));
    }
    return out;
}

QString ExperimentFile::toText() const
{
    static const ExperimentFile defaults;
    QString newline = QStringLiteral("\n");
    for (const Line& line : m_lines) {
        if (!line.newline.isEmpty()) {
            newline = line.newline;
            break;
        }
    }

    QString out;
    if (m_bom)
        out += kByteOrderMark;
    QSet<QString> written;
    for (const Line& line : m_lines) {
        if (line.key.isEmpty()) {
            out += line.text + line.newline;
            continue;
        }
        written.insert(line.key);
        const QString value = valueText(line.key);
        if (value == line.parsed) {
            out += line.text + line.newline;
        } else if (!value.isEmpty()) {
            // Keep the key's spelling, the separator and any trailing comment.
            out += QStringView(line.text).first(line.valueStart);
            out += value;
            out += QStringView(line.text).sliced(line.valueEnd);
            out += line.newline;
        }
        // A value cleared since loading drops its line: an empty value would not parse.
    }
    for (const QString& key : knownKeys()) {
        if (written.contains(key))
            continue;
        const QString value = valueText(key);
        if (value.isEmpty() || value == defaults.valueText(key))
            continue;
        if (!out.isEmpty() && !out.endsWith(u'\n'))
            out += newline;
        out += key.leftJustified(kKeyWidth - 1) + u' ' + value + newline;
    }
    return out;
}

std::optional<QString> ExperimentFile::save(const QString& path) const
{
    if (auto saved = saveText(path, toText()); !saved)
        return saved.error();
    return std::nullopt;
}

QString ExperimentFile::directory() const
{
    return m_fileName.isEmpty() ? QStringLiteral(".") : QFileInfo(m_fileName).path();
}

QString ExperimentFile::resolve(const QString& relative) const
{
    if (relative.isEmpty())
        return {};
    if (QDir::isAbsolutePath(relative))
        return relative;
    return QDir::cleanPath(QDir(directory()).filePath(relative));
}

bool ExperimentFile::isSet(const QString& key) const
{
    return lineFor(key) != nullptr;
}

int ExperimentFile::lineOf(const QString& key) const
{
    const Line* line = lineFor(key);
    return line ? line->line : 0;
}

int ExperimentFile::valueColumnOf(const QString& key) const
{
    const Line* line = lineFor(key);
    return line ? static_cast<int>(line->valueStart) + 1 : 0;
}

const ExperimentFile::Line* ExperimentFile::lineFor(const QString& key) const
{
    const QString canonical = key == kRulesFile ? kBehavioursFile : key;
    if (canonical.isEmpty())
        return nullptr;
    for (const Line& line : m_lines) {
        if (line.key == canonical)
            return &line;
    }
    return nullptr;
}

QStringList ExperimentFile::knownKeys()
{
    static const QStringList keys{
        // thesis §4.11, in its listing's order
        QStringLiteral("CROSSOVER_RATE"), QStringLiteral("MUTATION_RATE"), QStringLiteral("NUM_ELITE"),
        QStringLiteral("POPULATION_SIZE"), QStringLiteral("PLAYER_CONFIG"), QStringLiteral("BEHAVIOURS-FILE"),
        QStringLiteral("VAR-FILE"), QStringLiteral("GENES"), QStringLiteral("GENE_RANGES"),
        QStringLiteral("TOURNAMENT_SIZE"), QStringLiteral("GENERATIONS"), QStringLiteral("LOG_FOLDER"),
        QStringLiteral("SIM_INTERVAL_REAL"), QStringLiteral("SIM_INTERVAL_SIM"), QStringLiteral("PLAYER-EXECUTABLE"),
        // extensions
        QStringLiteral("WORLD"), QStringLiteral("TOURNAMENT_P"), QStringLiteral("CREEP"), QStringLiteral("TRIALS"),
        QStringLiteral("SEED"), QStringLiteral("THREADS"), QStringLiteral("MAX_SIM_TIME"), QStringLiteral("FITNESS"),
        QStringLiteral("ABORT"), QStringLiteral("LOG_MOVEMENT"), QStringLiteral("TARGET_FITNESS"),
        QStringLiteral("TRIAL_WALL_LIMIT"),
    };
    return keys;
}

QString ExperimentFile::valueText(const QString& key) const
{
    auto number = [](double v) { return VarFile::formatNumber(v); };
    if (const auto field = textFields().value(key))
        return isExpressionKey(key) ? singleLine(this->*field) : quotedIfNeeded(this->*field);
    if (const auto field = realFields().value(key))
        return number(this->*field);
    if (const auto field = intFields().value(key))
        return QString::number(this->*field);
    if (key == kGenes)
        return genes.join(u':');
    if (key == kGeneRanges) {
        QStringList parts;
        for (const GeneRange& r : geneRanges)
            parts.append(number(r.min) + u'-' + number(r.max));
        return parts.join(u':');
    }
    if (key == u"SEED")
        return QString::number(seed);
    if (key == u"SIM_INTERVAL_REAL")
        return simIntervalReal ? QString::number(*simIntervalReal) : QString();
    if (key == u"SIM_INTERVAL_SIM")
        return simIntervalSim ? QString::number(*simIntervalSim) : QString();
    if (key == u"MAX_SIM_TIME")
        return maxSimTime ? number(*maxSimTime) : QString();
    if (key == u"TARGET_FITNESS")
        return targetFitness ? number(*targetFitness) : QString();
    if (key == u"TRIAL_WALL_LIMIT")
        return trialWallLimit ? number(*trialWallLimit) : QString();
    Q_ASSERT_X(false, "ExperimentFile::valueText", "unknown key");
    return {};
}

bool operator==(const ExperimentFile& a, const ExperimentFile& b)
{
    return a.crossoverRate == b.crossoverRate && a.mutationRate == b.mutationRate && a.numElite == b.numElite
        && a.populationSize == b.populationSize && a.tournamentSize == b.tournamentSize
        && a.tournamentP == b.tournamentP && a.creep == b.creep && a.generations == b.generations
        && a.trials == b.trials && a.seed == b.seed && a.threads == b.threads && a.targetFitness == b.targetFitness
        && a.genes == b.genes && a.geneRanges == b.geneRanges && a.playerConfig == b.playerConfig
        && a.world == b.world && a.behavioursFile == b.behavioursFile && a.varFile == b.varFile
        && a.logFolder == b.logFolder && a.playerExecutable == b.playerExecutable
        && a.simIntervalReal == b.simIntervalReal && a.simIntervalSim == b.simIntervalSim
        && a.maxSimTime == b.maxSimTime && a.logMovement == b.logMovement && a.fitness == b.fitness && a.abort == b.abort
        && a.trialWallLimit == b.trialWallLimit;
}

} // namespace bebal
