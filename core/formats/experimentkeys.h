#pragma once

#include "core/formats/diagnostic.h"

#include <QList>
#include <QString>
#include <QStringList>
#include <functional>

namespace bebal {

class ExperimentFile;

/// A key's value as written, and where to report what is wrong with it.
struct ExperimentValue {
    QString key;        ///< canonical
    QString text;       ///< the value, without quotes
    int line = 0;       ///< 1-based
    int column = 0;     ///< 1-based column of the value's first character
    int keyColumn = 0;  ///< 1-based column of the key
    /// Reports an error at (line, column).
    std::function<void(int column, const QString& message)> error;
    /// Adds a note or warning to the file's notices.
    std::function<void(const Diagnostic&)> notice;
    /// True once too many errors were reported: long lists stop early.
    std::function<bool()> stopped;

    /// Reports "KEY must be <requirement>, not '<value>'" at the value; returns false.
    bool fail(const QString& requirement) const;
};

/// One key of the `.exp` format: the one place a key is declared. Its name (and aliases),
/// whether its value is the rest of the line (an expression), how its value is read into an
/// ExperimentFile (with its own checks; cross-checks between keys are ExperimentFile's), and
/// how the current value is written back (empty = not set). knownKeys(), parsing, toText()
/// and operator== all come from this table.
struct ExperimentKey {
    QString name;              ///< canonical spelling, e.g. "BEHAVIOURS-FILE"
    QStringList aliases;       ///< other spellings read as this key, e.g. "RULES-FILE"
    bool restOfLine = false;   ///< the value is everything up to a comment (FITNESS, ABORT)
    /// Reads `value` into `file`; false if it is wrong (errors reported through `value`).
    std::function<bool(ExperimentFile& file, const ExperimentValue& value)> read;
    /// The current value as the file spells it; empty if not set.
    std::function<QString(const ExperimentFile& file)> write;
};

/// Every key, in the thesis's order (§4.11) then the extensions.
[[nodiscard]] const QList<ExperimentKey>& experimentKeys();
/// The key spelled `written` (canonical or alias), or nullptr.
[[nodiscard]] const ExperimentKey* experimentKey(QStringView written);

} // namespace bebal
