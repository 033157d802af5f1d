#include "core/formats/stagetokenizer.h"

#include "core/formats/textio.h"

#include <QFileInfo>

namespace bebal {

namespace {

constexpr int kMaxLexErrors = 20;

QString describeChar(QChar c)
{
    if (c.isPrint() && !c.isSpace())
        return u'\'' + QString(c) + u'\'';
    return QStringLiteral("U+%1").arg(QString::number(c.unicode(), 16).toUpper(), 4, QLatin1Char('0'));
}

bool isWordStart(QChar c) { return c.isLetter() || c == u'_'; }
bool isWordChar(QChar c) { return c.isLetterOrNumber() || c == u'_' || c == u'-' || c == u'.'; }
bool isNumberStart(QChar c) { return (c >= u'0' && c <= u'9') || c == u'+' || c == u'-' || c == u'.'; }
bool isNumberChar(QChar c) { return c.isLetterOrNumber() || c == u'_' || c == u'-' || c == u'+' || c == u'.'; }

} // namespace

bool WorldToken::isValue() const
{
    return kind == Kind::Word || kind == Kind::Number || kind == Kind::String;
}

std::optional<double> WorldToken::toNumber() const
{
    if (!isValue())
        return std::nullopt;
    const auto v = parseNumber(text);
    return v ? std::optional(*v) : std::nullopt;
}

QString WorldToken::describe() const
{
    switch (kind) {
    case Kind::Word:
        return QStringLiteral("word '%1'").arg(text);
    case Kind::Number:
        return QStringLiteral("number '%1'").arg(text);
    case Kind::String:
        return QStringLiteral("string \"%1\"").arg(text);
    default:
        return u'\'' + text + u'\'';
    }
}

namespace stage {

std::expected<QList<WorldToken>, Diagnostics> tokenize(const QString& text, const QString& fileName)
{
    QList<WorldToken> tokens;
    Diagnostics errors;
    const qsizetype n = text.size();
    qsizetype i = 0;
    int line = 1;
    int column = 1;
    if (n > 0 && text[0] == QChar(0xFEFF)) // a UTF-8 byte order mark
        i = 1;
    const auto token = [&](WorldToken::Kind kind, const QString& t, int col) {
        WorldToken tok;
        tok.kind = kind;
        tok.text = t;
        tok.quoted = kind == WorldToken::Kind::String;
        tok.line = line;
        tok.column = col;
        tok.file = fileName;
        tokens.append(std::move(tok));
    };
    const auto error = [&](int col, const QString& message) {
        if (errors.size() == kMaxLexErrors)
            errors.append(makeError(fileName, line, col, QStringLiteral("too many errors, stopping here")));
        else if (errors.size() < kMaxLexErrors)
            errors.append(makeError(fileName, line, col, message));
    };

    while (i < n && errors.size() <= kMaxLexErrors) {
        const QChar c = text[i];
        const int start = column;
        if (c == u'\n') {
            ++line;
            column = 1;
            ++i;
        } else if (c.isSpace()) {
            ++i;
            ++column;
        } else if (c == u'#') {
            while (i < n && text[i] != u'\n') {
                ++i;
                ++column;
            }
        } else if (c == u'(' || c == u')' || c == u'[' || c == u']') {
            const auto kind = c == u'(' ? WorldToken::Kind::OpenParen
                            : c == u')' ? WorldToken::Kind::CloseParen
                            : c == u'[' ? WorldToken::Kind::OpenBracket
                                        : WorldToken::Kind::CloseBracket;
            token(kind, QString(c), start);
            ++i;
            ++column;
        } else if (c == u'"') {
            qsizetype j = i + 1;
            while (j < n && text[j] != u'"' && text[j] != u'\n')
                ++j;
            if (j >= n || text[j] == u'\n') {
                error(start, QStringLiteral("unterminated string (add the closing '\"' on the same line)"));
                column += static_cast<int>(j - i);
                i = j;
            } else {
                token(WorldToken::Kind::String, text.mid(i + 1, j - i - 1), start);
                column += static_cast<int>(j + 1 - i);
                i = j + 1;
            }
        } else if (isWordStart(c)) {
            // A word; `name[3]` glued to it (no spaces) is part of it: Stage's indexed names,
            // also Stage 2.x compound ones like `polygon[0].point[1]`.
            QString word;
            qsizetype j = i;
            while (j < n) {
                if (isWordChar(text[j])) {
                    word += text[j++];
                    continue;
                }
                if (text[j] != u'[')
                    break;
                qsizetype k = j + 1;
                while (k < n && text[k] >= u'0' && text[k] <= u'9')
                    ++k;
                if (k == j + 1 || k >= n || text[k] != u']')
                    break;
                bool ok = false;
                const qlonglong index = text.mid(j + 1, k - j - 1).toLongLong(&ok);
                if (!ok)
                    break;
                word += u'[' + QString::number(index) + u']';
                j = k + 1;
            }
            token(WorldToken::Kind::Word, word, start);
            column += static_cast<int>(j - i);
            i = j;
        } else if (isNumberStart(c)) {
            qsizetype j = i;
            while (j < n && isNumberChar(text[j]))
                ++j;
            const QString number = text.mid(i, j - i);
            if (parseNumber(number))
                token(WorldToken::Kind::Number, number, start);
            else
                error(start, QStringLiteral("malformed number '%1'").arg(number));
            column += static_cast<int>(j - i);
            i = j;
        } else {
            error(start, QStringLiteral("unexpected character %1").arg(describeChar(c)));
            ++i;
            ++column;
        }
    }
    if (!errors.isEmpty())
        return std::unexpected(errors);
    return tokens;
}

std::expected<QString, QString> readFile(const QString& path)
{
    const QFileInfo info(path);
    if (!info.exists())
        return std::unexpected(QStringLiteral("no such file '%1'").arg(path));
    if (info.isDir())
        return std::unexpected(QStringLiteral("'%1' is a folder, not a file").arg(path));
    auto text = readTextFile(path);
    if (!text)
        return std::unexpected(text.error().kind == TextReadError::Kind::Encoding
                                   ? QStringLiteral("'%1': %2 at line %3, column %4 (save the file as UTF-8)")
                                         .arg(path, text.error().reason).arg(text.error().line).arg(text.error().column)
                                   : QStringLiteral("cannot read '%1' (%2)").arg(path, text.error().reason));
    return *text;
}

QString unexpected(const WorldToken& t, const QString& expected, const Hints& hints)
{
    switch (t.kind) {
    case WorldToken::Kind::CloseParen:
        return QStringLiteral("unexpected ')' (no matching '(')");
    case WorldToken::Kind::CloseBracket:
        return QStringLiteral("unexpected ']' (no matching '[')");
    case WorldToken::Kind::OpenParen:
        return QStringLiteral("unexpected '(' (%1)").arg(hints.block);
    case WorldToken::Kind::OpenBracket:
        return QStringLiteral("unexpected '[' (%1)").arg(hints.tuple);
    default:
        return QStringLiteral("unexpected %1 (%2)").arg(t.describe(), expected);
    }
}

Diagnostic errorAt(const WorldToken& t, const QString& message)
{
    return makeError(t.file, t.line, t.column, message);
}

Diagnostic warningAt(const WorldToken& t, const QString& message)
{
    return makeWarning(t.file, t.line, t.column, message);
}

} // namespace stage

} // namespace bebal
