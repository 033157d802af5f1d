#include "core/formats/experimentfile.h"

#include "core/formats/experimentkeys.h"
#include "core/formats/experimentsyntax.h"
#include "core/formats/nearestname.h"
#include "core/formats/textio.h"
#include "core/formats/varfile.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QHash>
#include <QSet>

#include <algorithm>

namespace bebal {

namespace {

constexpr int kMaxErrors = 50;
constexpr qsizetype kMaxHintLength = 64; // longer names are not typos; edit distance would be slow
constexpr qsizetype kKeyWidth = 20;      // appended keys are padded like the thesis's listing
constexpr QChar kByteOrderMark(0xFEFF);

const QString kGenes = QStringLiteral("GENES");
const QString kGeneRanges = QStringLiteral("GENE_RANGES");
const QString kPopulationSize = QStringLiteral("POPULATION_SIZE");
const QString kNumElite = QStringLiteral("NUM_ELITE");
const QString kTournamentSize = QStringLiteral("TOURNAMENT_SIZE");
const QString kPlayerConfig = QStringLiteral("PLAYER_CONFIG");
const QString kWorld = QStringLiteral("WORLD");

// "POPULATION_SIZE", "population-size" and "Population_Size" all become "POPULATION_SIZE".
QString normalizedKey(const QString& key)
{
    QString s = key.toUpper();
    s.replace(u'-', u'_');
    return s;
}

QStringList allSpellings()
{
    QStringList spellings;
    for (const ExperimentKey& k : experimentKeys())
        spellings << k.name << k.aliases;
    return spellings;
}

QString keyHint(const QString& key)
{
    const QStringList candidates = allSpellings();
    const QString normal = normalizedKey(key);
    for (const QString& candidate : candidates) {
        if (normalizedKey(candidate) == normal)
            return QStringLiteral(" (did you mean '%1'?)").arg(candidate);
    }
    return key.size() <= kMaxHintLength ? didYouMean(key, candidates) : QString();
}

QString plural(qsizetype n, const QString& one, const QString& many)
{
    return QString::number(n) + u' ' + (n == 1 ? one : many);
}

} // namespace

// One parse: reads the lines' keys and values (experimentsyntax), each value into its field
// (experimentkeys), collecting every error; then the checks across keys.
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
    void report(const Diagnostic& error);
    void parseLine(ExperimentLine& syntax, Line& line);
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

void ExperimentFile::Parser::report(const Diagnostic& error)
{
    report(error.line, error.column, error.message);
}

void ExperimentFile::Parser::run(QStringView text)
{
    for (ExperimentLine& syntax : experimentsyntax::lines(text)) {
        if (m_stopped)
            break;
        Line line;
        line.line = syntax.number;
        line.text = syntax.text;
        line.newline = syntax.newline;
        if (!syntax.key.isEmpty())
            parseLine(syntax, line);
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

void ExperimentFile::Parser::parseLine(ExperimentLine& syntax, Line& line)
{
    const QString& written = syntax.key;
    const int lineNumber = syntax.number;
    Seen at;
    at.line = lineNumber;
    at.keyColumn = syntax.keyColumn;

    const ExperimentKey* key = experimentKey(written);
    if (!key) {
        report(lineNumber, at.keyColumn, QStringLiteral("unknown key '%1'%2").arg(shownText(written), keyHint(written)));
        return;
    }
    if (const auto first = m_seen.constFind(key->name); first != m_seen.constEnd()) {
        report(lineNumber, at.keyColumn,
               written == first->written
                   ? QStringLiteral("duplicate key '%1' (already set on line %2)").arg(written).arg(first->line)
                   : QStringLiteral("duplicate key '%1' (same as %2, already set on line %3)")
                         .arg(written, first->written).arg(first->line));
        return;
    }
    at.written = written;
    line.key = key->name;

    const Diagnostics syntaxErrors = experimentsyntax::readValue(syntax, key->restOfLine, key->name, m_fileName);
    for (const Diagnostic& e : syntaxErrors)
        report(e);
    line.valueStart = syntax.valueStart;
    line.valueEnd = syntax.valueEnd;
    at.valueColumn = syntax.valueColumn;
    at.value = syntax.value;
    if (syntax.value.isEmpty()) {
        // An unterminated quote was reported already; else the value is missing.
        if (syntaxErrors.isEmpty())
            report(lineNumber, at.keyColumn, QStringLiteral("missing value for %1").arg(key->name));
        at.ok = false;
    } else {
        ExperimentValue value;
        value.key = key->name;
        value.text = syntax.value;
        value.line = lineNumber;
        value.column = syntax.valueColumn;
        value.keyColumn = syntax.keyColumn;
        value.error = [this, lineNumber](int column, const QString& message) { report(lineNumber, column, message); };
        value.notice = [this](Diagnostic d) {
            d.file = m_fileName;
            m_file.m_notices.append(std::move(d));
        };
        value.stopped = [this] { return m_stopped; };
        at.ok = key->read(m_file, value);
    }
    m_seen.insert(key->name, at);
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
    const auto text = readTextFile(path);
    if (!text)
        return std::unexpected(Diagnostics{readError(path, text.error())});
    return parse(*text, path);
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
        qsizetype partStart = start;
        for (qsizetype k = start; k <= end; ++k) {
            if (k < end && genesLine->text[k] != u':')
                continue;
            const QString name = genesLine->text.sliced(partStart, k - partStart);
            if (!columns.contains(name))
                columns.insert(name, static_cast<int>(partStart) + 1);
            partStart = k + 1;
        }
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

QList<ExperimentFile::ListedFile> ExperimentFile::pluginFiles() const
{
    QList<ListedFile> files;
    const Line* written = lineFor(QStringLiteral("PLUGINS"));
    // Columns are those of the file only while the value is still the one read from it.
    const bool asRead = written && written->parsed == valueText(QStringLiteral("PLUGINS"));
    int column = 0;
    if (asRead) {
        column = static_cast<int>(written->valueStart) + 1;
        if (written->valueStart < written->text.size() && written->text[written->valueStart] == u'"')
            ++column;
    }
    qsizetype at = 0;
    for (const QString& part : plugins.split(u':')) {
        const QString name = part.trimmed();
        if (!name.isEmpty())
            files << ListedFile{resolve(name), written ? written->line : 0,
                                asRead ? column + static_cast<int>(at + part.indexOf(name)) : 0};
        at += part.size() + 1;
    }
    return files;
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
    const ExperimentKey* k = experimentKey(key);
    if (!k)
        return nullptr;
    for (const Line& line : m_lines) {
        if (line.key == k->name)
            return &line;
    }
    return nullptr;
}

QStringList ExperimentFile::knownKeys()
{
    QStringList keys;
    for (const ExperimentKey& k : experimentKeys())
        keys << k.name;
    return keys;
}

QString ExperimentFile::valueText(const QString& key) const
{
    const ExperimentKey* k = experimentKey(key);
    Q_ASSERT_X(k, "ExperimentFile::valueText", "unknown key");
    return k ? k->write(*this) : QString();
}

bool operator==(const ExperimentFile& a, const ExperimentFile& b)
{
    // Every setting as the file spells it: numbers are written so that they read back equal.
    for (const ExperimentKey& k : experimentKeys())
        if (k.write(a) != k.write(b))
            return false;
    return true;
}

} // namespace bebal
