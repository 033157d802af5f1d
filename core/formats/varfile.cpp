#include "core/formats/varfile.h"

#include <QFile>
#include <QFileInfo>
#include <QHash>
#include "core/formats/textio.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bebal {

namespace {

constexpr int kMaxErrors = 50;
constexpr QChar kByteOrderMark(0xFEFF);

struct Token {
    qsizetype start = 0;
    qsizetype end = 0;
};

// Whitespace-separated tokens before the first '#', at most `maxTokens` of them: a line never
// needs more than name, value and the first extra token, and a 10 MB line must stay cheap.
QList<Token> tokenize(QStringView line, int maxTokens)
{
    QList<Token> tokens;
    qsizetype i = 0;
    const qsizetype n = line.size();
    while (i < n && tokens.size() < maxTokens) {
        while (i < n && line[i].isSpace())
            ++i;
        if (i >= n || line[i] == u'#')
            break;
        const qsizetype start = i;
        while (i < n && !line[i].isSpace() && line[i] != u'#')
            ++i;
        tokens.append(Token{start, i});
    }
    return tokens;
}


// The value token of a well-formed variable line.
std::optional<Token> valueToken(QStringView text)
{
    const QList<Token> tokens = tokenize(text, 2);
    if (tokens.size() < 2)
        return std::nullopt;
    return tokens[1];
}

} // namespace

std::optional<double> VarFile::parseNumber(QStringView token)
{
    const auto v = bebal::parseNumber(token);
    if (v)
        return *v;
    // inf, nan and overflow are the grammar's too, as values the caller calls not finite.
    if (v.error().kind == NumberError::Kind::NotFinite)
        return v.error().value;
    return std::nullopt;
}

std::expected<VarFile, Diagnostics> VarFile::parse(const QString& text, const QString& fileName)
{
    VarFile file;
    file.m_fileName = fileName;
    QStringView rest(text);
    if (rest.startsWith(kByteOrderMark)) {
        file.m_bom = true;
        rest = rest.mid(1);
    }

    Diagnostics errors;
    bool stopped = false;
    auto report = [&](int line, int column, const QString& message) {
        if (stopped)
            return;
        if (errors.size() == kMaxErrors) {
            errors.append(makeError(fileName, line, 0,
                                    QStringLiteral("too many errors, stopping after %1").arg(kMaxErrors)));
            stopped = true;
            return;
        }
        errors.append(makeError(fileName, line, column, message));
    };

    QHash<QString, int> firstLine;
    int lineNumber = 0;
    qsizetype pos = 0;
    while (pos < rest.size() && !stopped) {
        ++lineNumber;
        Line line;
        line.line = lineNumber;
        const qsizetype newline = rest.indexOf(u'\n', pos);
        qsizetype end = newline < 0 ? rest.size() : newline;
        const qsizetype next = newline < 0 ? rest.size() : newline + 1;
        if (newline >= 0) {
            if (end > pos && rest[end - 1] == u'\r') {
                --end;
                line.newline = QStringLiteral("\r\n");
            } else {
                line.newline = QStringLiteral("\n");
            }
        }
        line.text = rest.mid(pos, end - pos).toString();
        pos = next;

        const QStringView t(line.text);
        const QList<Token> tokens = tokenize(t, 3);
        if (tokens.isEmpty()) {
            file.m_lines.append(std::move(line));
            continue;
        }

        const QStringView name = t.sliced(tokens[0].start, tokens[0].end - tokens[0].start);
        const int nameColumn = static_cast<int>(tokens[0].start) + 1;
        const bool validName = isIdentifier(name.toString());
        if (!validName) {
            report(lineNumber, nameColumn,
                   QStringLiteral("'%1' is not a valid variable name (use letters, digits and '_', "
                                  "not starting with a digit)").arg(shownText(name)));
        } else if (const auto first = firstLine.constFind(name.toString()); first != firstLine.constEnd()) {
            report(lineNumber, nameColumn,
                   QStringLiteral("duplicate variable '%1' (first defined on line %2)").arg(shownText(name)).arg(*first));
        } else {
            firstLine.insert(name.toString(), lineNumber);
        }

        if (tokens.size() < 2) {
            // A lone bad token is probably not meant as a variable: one message is enough.
            if (validName)
                report(lineNumber, nameColumn, QStringLiteral("missing value for variable '%1'").arg(shownText(name)));
            continue;
        }

        const QStringView valueText = t.sliced(tokens[1].start, tokens[1].end - tokens[1].start);
        const int valueColumn = static_cast<int>(tokens[1].start) + 1;
        const QString shownName = shownText(name);
        const std::optional<double> value = parseNumber(valueText);
        if (!value) {
            report(lineNumber, valueColumn,
                   QStringLiteral("value of '%1' must be a number, not '%2'").arg(shownName, shownText(valueText)));
        } else if (!std::isfinite(*value)) {
            report(lineNumber, valueColumn,
                   QStringLiteral("value of '%1' must be a finite number, not '%2'").arg(shownName, shownText(valueText)));
        }

        if (tokens.size() > 2) {
            const QStringView extra = t.sliced(tokens[2].start, tokens[2].end - tokens[2].start);
            report(lineNumber, static_cast<int>(tokens[2].start) + 1,
                   QStringLiteral("unexpected '%1' after the value of '%2' (start comments with '#')")
                       .arg(shownText(extra), shownName));
        }

        if (errors.isEmpty()) {
            line.name = name.toString();
            line.value = *value;
            line.column = nameColumn;
            file.m_lines.append(std::move(line));
        }
    }

    if (!errors.isEmpty())
        return std::unexpected(errors);
    return file;
}

std::expected<VarFile, Diagnostics> VarFile::load(const QString& path)
{
    const auto text = readTextFile(path);
    if (!text)
        return std::unexpected(Diagnostics{readError(path, text.error())});
    return parse(*text, path);
}

QString VarFile::toText() const
{
    QString out;
    if (m_bom)
        out += kByteOrderMark;
    for (const Line& line : m_lines) {
        if (line.edited) {
            // Keep indentation, separator and trailing comment; replace only the number.
            if (const auto token = valueToken(line.text)) {
                out += QStringView(line.text).first(token->start);
                out += formatNumber(line.value);
                out += QStringView(line.text).sliced(token->end);
            } else {
                out += line.name + u' ' + formatNumber(line.value);
            }
        } else {
            out += line.text;
        }
        out += line.newline;
    }
    return out;
}

std::optional<QString> VarFile::save(const QString& path) const
{
    if (auto saved = saveText(path, toText()); !saved)
        return saved.error();
    return std::nullopt;
}

QStringList VarFile::names() const
{
    QStringList result;
    for (const Line& line : m_lines) {
        if (!line.name.isEmpty())
            result.append(line.name);
    }
    return result;
}

bool VarFile::contains(const QString& name) const
{
    return find(name) != nullptr;
}

std::optional<double> VarFile::value(const QString& name) const
{
    if (const Line* line = find(name))
        return line->value;
    return std::nullopt;
}

const VarFile::Line* VarFile::find(const QString& name) const
{
    if (name.isEmpty())
        return nullptr;
    for (const Line& line : m_lines) {
        if (line.name == name)
            return &line;
    }
    return nullptr;
}

void VarFile::setValue(const QString& name, double value)
{
    Q_ASSERT(isIdentifier(name));
    Q_ASSERT(std::isfinite(value));
    for (Line& line : m_lines) {
        if (line.name != name)
            continue;
        line.value = value;
        // Set back to what the text says: the line is exact again and needs no rewrite.
        const auto token = valueToken(line.text);
        const std::optional<double> written =
            token ? parseNumber(QStringView(line.text).sliced(token->start, token->end - token->start)) : std::nullopt;
        line.edited = line.line == 0 || !(written && *written == value);
        return;
    }

    QString newline = QStringLiteral("\n");
    for (const Line& line : m_lines) {
        if (!line.newline.isEmpty()) {
            newline = line.newline;
            break;
        }
    }
    if (!m_lines.isEmpty() && m_lines.last().newline.isEmpty())
        m_lines.last().newline = newline;
    Line line;
    line.name = name;
    line.value = value;
    line.text = name + u' ' + formatNumber(value);
    line.column = 1;
    line.edited = true;
    line.newline = newline;
    m_lines.append(std::move(line));
}

bool VarFile::remove(const QString& name)
{
    for (qsizetype i = 0; i < m_lines.size(); ++i) {
        if (m_lines[i].name != name || name.isEmpty())
            continue;
        // Removing the last line must not add a trailing newline the file did not have.
        if (i == m_lines.size() - 1 && i > 0 && m_lines[i].newline.isEmpty())
            m_lines[i - 1].newline.clear();
        m_lines.removeAt(i);
        return true;
    }
    return false;
}

bool VarFile::isIdentifier(const QString& s)
{
    if (s.isEmpty())
        return false;
    for (qsizetype i = 0; i < s.size(); ++i) {
        const char16_t c = s[i].unicode();
        const bool letter = (c >= u'A' && c <= u'Z') || (c >= u'a' && c <= u'z') || c == u'_';
        const bool digit = c >= u'0' && c <= u'9';
        if (!letter && !(digit && i > 0))
            return false;
    }
    return true;
}

QString VarFile::formatNumber(double v)
{
    if (v == 0)
        return std::signbit(v) ? QStringLiteral("-0") : QStringLiteral("0");
    // Whole numbers as integers: "100000", not "1e+05".
    if (std::isfinite(v) && v == std::trunc(v) && std::abs(v) < 1e15)
        return QString::number(static_cast<qint64>(v));
    for (int precision = 1; precision < 17; ++precision) {
        const QString s = QString::number(v, 'g', precision);
        if (s.toDouble() == v)
            return s;
    }
    return QString::number(v, 'g', 17);
}

bool operator==(const VarFile& a, const VarFile& b)
{
    auto variables = [](const VarFile& f) {
        QList<std::pair<QString, double>> result;
        for (const VarFile::Line& line : f.m_lines) {
            if (!line.name.isEmpty())
                result.append({line.name, line.value});
        }
        return result;
    };
    return variables(a) == variables(b);
}

} // namespace bebal
