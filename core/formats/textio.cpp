#include "core/formats/textio.h"

#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QStringDecoder>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>

namespace bebal {

namespace {

bool isAsciiDigit(QChar c)
{
    return c >= u'0' && c <= u'9';
}

int hexDigit(QChar c)
{
    const char16_t u = c.unicode();
    if (u >= u'0' && u <= u'9')
        return u - u'0';
    if (u >= u'a' && u <= u'f')
        return u - u'a' + 10;
    if (u >= u'A' && u <= u'F')
        return u - u'A' + 10;
    return -1;
}

QString describe(QChar c)
{
    if (c.isPrint() && !c.isSpace())
        return QStringLiteral("unexpected '%1'").arg(c);
    return QStringLiteral("unexpected U+%1").arg(QString::number(c.unicode(), 16).toUpper().rightJustified(4, u'0'));
}

std::unexpected<NumberError> malformed(qsizetype offset, const QString& reason)
{
    return std::unexpected(NumberError{NumberError::Kind::Malformed, offset, reason, 0});
}

std::unexpected<NumberError> notFinite(qsizetype offset, const QString& reason, double value)
{
    return std::unexpected(NumberError{NumberError::Kind::NotFinite, offset, reason, value});
}

} // namespace

std::expected<QString, TextReadError> decodeText(const QByteArray& bytes)
{
    const QStringConverter::Encoding encoding = QStringConverter::encodingForData(bytes).value_or(QStringConverter::Utf8);
    // Keep the byte order mark: the parsers note it and write it back.
    QStringDecoder decoder(encoding, QStringConverter::Flag::ConvertInitialBom);
    QString text = decoder.decode(bytes);
    if (decoder.hasError()) {
        const qsizetype at = std::max<qsizetype>(0, text.indexOf(QChar::ReplacementCharacter));
        int line = 1;
        qsizetype lineStart = 0;
        for (qsizetype i = 0; i < at; ++i) {
            if (text[i] == u'\n') {
                ++line;
                lineStart = i + 1;
            }
        }
        return std::unexpected(TextReadError{TextReadError::Kind::Encoding,
                                             QStringLiteral("invalid %1 byte sequence").arg(QString::fromLatin1(QStringConverter::nameForEncoding(encoding))),
                                             line, static_cast<int>(at - lineStart) + 1});
    }
    return text;
}

std::expected<QString, TextReadError> readTextFile(const QString& path)
{
    const QFileInfo info(path);
    if (info.isDir())
        return std::unexpected(TextReadError{TextReadError::Kind::Folder, QStringLiteral("it is a folder"), 0, 0});
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return std::unexpected(TextReadError{info.exists() ? TextReadError::Kind::Unreadable : TextReadError::Kind::Missing,
                                             file.errorString(), 0, 0});
    const QByteArray bytes = file.readAll();
    if (file.error() != QFileDevice::NoError)
        return std::unexpected(TextReadError{TextReadError::Kind::Unreadable, file.errorString(), 0, 0});
    return decodeText(bytes);
}

Diagnostic readError(const QString& path, const TextReadError& error)
{
    if (error.kind == TextReadError::Kind::Encoding)
        return makeError(path, error.line, error.column, error.reason + QStringLiteral(" (save the file as UTF-8)"));
    return makeError(path, 0, 0, QStringLiteral("cannot read file: %1").arg(error.reason));
}

QList<TextLine> splitLines(QStringView text)
{
    QList<TextLine> lines;
    qsizetype pos = 0;
    while (pos < text.size()) {
        const qsizetype newline = text.indexOf(u'\n', pos);
        TextLine line;
        line.start = pos;
        if (newline < 0) {
            line.text = text.sliced(pos);
            pos = text.size();
        } else {
            const bool crlf = newline > pos && text[newline - 1] == u'\r';
            const qsizetype end = crlf ? newline - 1 : newline;
            line.text = text.sliced(pos, end - pos);
            line.newline = text.sliced(end, newline + 1 - end);
            pos = newline + 1;
        }
        lines.append(line);
    }
    return lines;
}

std::expected<void, QString> commitSaveFile(QSaveFile& file, const QString& path, bool written)
{
    // write() only fills Qt's buffer; flush() is where a full disk shows. commit() flushes too,
    // but (Qt 6.4) ignores a failed flush and renames the cut-off file into place, so flush first.
    if (!written || !file.flush()) {
        // A write cut short by a full disk or a size limit leaves Qt's message at "Unknown
        // error"; errno still says why.
        const int error = errno;
        QString reason = file.errorString();
        if (error != 0 && (reason.isEmpty() || reason == u"Unknown error"))
            reason = QString::fromLocal8Bit(std::strerror(error));
        file.cancelWriting();
        return std::unexpected(QStringLiteral("cannot write '%1': %2").arg(path, reason));
    }
    if (!file.commit())
        return std::unexpected(QStringLiteral("cannot write '%1': %2").arg(path, file.errorString()));
    return {};
}

std::expected<void, QString> saveBytes(const QString& path, const QByteArray& bytes)
{
    QSaveFile f(path);
    errno = 0;
    if (!f.open(QIODevice::WriteOnly))
        return std::unexpected(QStringLiteral("cannot write '%1': %2").arg(path, f.errorString()));
    return commitSaveFile(f, path, f.write(bytes) == bytes.size());
}

std::expected<void, QString> saveText(const QString& path, const QString& text)
{
    return saveBytes(path, text.toUtf8());
}

std::expected<double, NumberError> parseNumber(QStringView token)
{
    const qsizetype n = token.size();
    if (n == 0)
        return malformed(0, QStringLiteral("no digits"));
    qsizetype i = 0;
    const bool negative = token[0] == u'-';
    if (token[0] == u'+' || token[0] == u'-')
        ++i;
    const double sign = negative ? -1.0 : 1.0;
    const QStringView body = token.sliced(i);
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    if (body.compare(u"inf", Qt::CaseInsensitive) == 0 || body.compare(u"infinity", Qt::CaseInsensitive) == 0)
        return notFinite(0, QStringLiteral("infinity is not a finite number"), sign * kInfinity);
    if (body.compare(u"nan", Qt::CaseInsensitive) == 0)
        return notFinite(0, QStringLiteral("nan is not a number"), std::numeric_limits<double>::quiet_NaN());

    if (body.size() >= 2 && body[0] == u'0' && (body[1] == u'x' || body[1] == u'X')) {
        i += 2;
        if (i == n)
            return malformed(i, QStringLiteral("no digits after '0x'"));
        double v = 0;
        for (; i < n; ++i) {
            const int d = hexDigit(token[i]);
            if (d < 0)
                return malformed(i, describe(token[i]));
            v = v * 16 + d;
        }
        if (!std::isfinite(v))
            return notFinite(0, QStringLiteral("too large (at most ±1.797e308)"), sign * kInfinity);
        return sign * v;
    }

    int digits = 0;
    while (i < n && isAsciiDigit(token[i])) {
        ++i;
        ++digits;
    }
    if (i < n && token[i] == u'.') {
        ++i;
        while (i < n && isAsciiDigit(token[i])) {
            ++i;
            ++digits;
        }
    }
    if (digits == 0)
        return malformed(i, i < n ? describe(token[i]) : QStringLiteral("no digits"));
    if (i < n && (token[i] == u'e' || token[i] == u'E')) {
        ++i;
        if (i < n && (token[i] == u'+' || token[i] == u'-'))
            ++i;
        if (i >= n || !isAsciiDigit(token[i]))
            return malformed(i, QStringLiteral("no digits in the exponent"));
        while (i < n && isAsciiDigit(token[i]))
            ++i;
    }
    if (i < n)
        return malformed(i, describe(token[i]));
    // A well-formed token that Qt rejects has overflowed (±inf) or underflowed (0 or a
    // denormal, which is what the user meant).
    const double v = token.toDouble();
    if (!std::isfinite(v))
        return notFinite(0, QStringLiteral("too large (at most ±1.797e308)"), v);
    return v;
}

} // namespace bebal
