#pragma once

#include <QList>
#include <QString>

namespace bebal {

/// One problem found in a user-supplied file or field: where it is and what to do about it.
/// Lines and columns are 1-based; 0 means "unknown" (e.g. a file that cannot be opened).
struct Diagnostic {
    /// How bad it is.
    enum class Severity { Error, Warning, Note };

    QString file;    ///< path as the user gave it (shown verbatim)
    int line = 0;    ///< 1-based, 0 = whole file
    int column = 0;  ///< 1-based, 0 = whole line
    QString message; ///< lower-case start, no trailing period; may end with "(did you mean 'X'?)"
    Severity severity = Severity::Error; ///< how bad it is

    /// `file:line:column: message`, with `warning: ` before the message for warnings.
    [[nodiscard]] QString toString() const;

    friend bool operator==(const Diagnostic&, const Diagnostic&) = default;
};

using Diagnostics = QList<Diagnostic>;

/// Makes an error diagnostic (the common case).
[[nodiscard]] Diagnostic makeError(const QString& file, int line, int column, const QString& message);
/// Makes a warning diagnostic.
[[nodiscard]] Diagnostic makeWarning(const QString& file, int line, int column, const QString& message);

/// User text as a message quotes it: at most `maxChars` characters (then "..."), unprintable
/// characters shown as '?', so that binary garbage cannot flood or garble a terminal.
[[nodiscard]] QString shownText(QStringView text, qsizetype maxChars = 40);

/// True if any entry is an error (warnings do not count).
[[nodiscard]] bool hasErrors(const Diagnostics& diagnostics);

} // namespace bebal
