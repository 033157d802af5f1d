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

bool hasErrors(const Diagnostics& diagnostics)
{
    return std::any_of(diagnostics.begin(), diagnostics.end(),
                       [](const Diagnostic& d) { return d.severity == Diagnostic::Severity::Error; });
}

} // namespace bebal
