#pragma once

#include "core/formats/diagnostic.h"

#include <QList>
#include <QString>
#include <QStringView>

namespace bebal {

/// One line of an `.exp` file as written (SPEC §4): `KEY value  # comment`, with positions.
/// The syntax only: what the keys mean is ExperimentKey's job (experimentkeys.h).
struct ExperimentLine {
    QString text;    ///< the line without its ending
    QString newline; ///< "\n", "\r\n", or empty for a last line without one
    int number = 0;  ///< 1-based
    QString key;     ///< the first token as written; empty for blank and comment lines
    int keyColumn = 0;        ///< 1-based
    qsizetype keyEnd = 0;     ///< index in `text` just after the key
    QString value;            ///< the value without quotes; empty if none was written
    qsizetype valueStart = 0; ///< the value as written (quotes included) is text[valueStart, valueEnd)
    qsizetype valueEnd = 0;
    int valueColumn = 0;      ///< 1-based column of the value's first character (inside quotes)
};

/// The `.exp` syntax: lines, keys and values with their positions.
namespace experimentsyntax {

/// `text` (without a byte order mark) cut into lines, each with its key read; line endings kept.
[[nodiscard]] QList<ExperimentLine> lines(QStringView text);

/// Reads the value after the key of `line` into it. A `restOfLine` value (an expression) is
/// everything up to a comment, spaces trimmed; any other is one token or a "quoted" string,
/// and anything after it is an error. `key` names the key in messages. Returns the syntax errors
/// (unterminated quote, junk after the value) at their columns; a missing value is no syntax
/// error here (value() is empty).
[[nodiscard]] Diagnostics readValue(ExperimentLine& line, bool restOfLine, const QString& key, const QString& fileName);

} // namespace experimentsyntax

} // namespace bebal
