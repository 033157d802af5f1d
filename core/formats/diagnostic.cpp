#include "core/formats/diagnostic.h"

#include <algorithm>

namespace bebal {

QString Diagnostic::toString() const
{
    QString where = file;
    if (line > 0) {
        where += u':' + QString::number(line);
        if (column > 0)
            where += u':' + QString::number(column);
    }
    QString prefix;
    if (severity == Severity::Warning)
        prefix = QStringLiteral("warning: ");
    else if (severity == Severity::Note)
        prefix = QStringLiteral("note: ");
    return where + QStringLiteral(": ") + prefix + message;
}

Diagnostic makeError(const QString& file, int line, int column, const QString& message)
{
    return Diagnostic{file, line, column, message, Diagnostic::Severity::Error};
}

Diagnostic makeWarning(const QString& file, int line, int column, const QString& message)
{
    return Diagnostic{file, line, column, message, Diagnostic::Severity::Warning};
}

QString shownText(QStringView s, qsizetype maxChars)
{
    QString out;
    const qsizetype n = std::min(s.size(), maxChars);
    for (qsizetype i = 0; i < n; ++i) {
        const QChar c = s[i];
        if (c.isHighSurrogate() && i + 1 < n && s[i + 1].isLowSurrogate()) {
            const char32_t code = QChar::surrogateToUcs4(c, s[i + 1]);
            if (QChar::isPrint(code)) {
                out += c;
                out += s[i + 1];
            } else {
                out += u'?';
            }
            ++i;
        } else {
            out += (c.isPrint() && !c.isSurrogate()) ? c : QChar(u'?');
        }
    }
    if (s.size() > n)
        out += QStringLiteral("...");
    return out;
}

bool hasErrors(const Diagnostics& diagnostics)
{
    return std::any_of(diagnostics.begin(), diagnostics.end(),
                       [](const Diagnostic& d) { return d.severity == Diagnostic::Severity::Error; });
}

} // namespace bebal
