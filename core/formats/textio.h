#pragma once

#include "core/formats/diagnostic.h"

#include <QByteArray>
#include <QList>
#include <QString>
#include <QStringView>
#include <expected>

class QSaveFile;

namespace bebal {

/// Text in and out for every format: decoding a file, splitting it into lines, saving it
/// atomically, and the one number grammar of `.var` values, XML values and world tokens.

/// Why a text could not be read. `line`/`column` (1-based) point at an undecodable byte
/// sequence; both are 0 for the whole file.
struct TextReadError {
    enum class Kind { Missing, Folder, Unreadable, Encoding };
    Kind kind = Kind::Unreadable;
    QString reason; ///< e.g. "No such file or directory", "it is a folder", "invalid UTF-8 byte sequence"
    int line = 0;
    int column = 0;
};

/// `bytes` decoded: UTF-8 (with or without a byte order mark), or UTF-16/UTF-32 when a byte
/// order mark says so. A byte order mark is kept as U+FEFF at the start (parsers skip it and
/// write it back). Invalid byte sequences are an error at their line and column, never
/// silently replaced.
[[nodiscard]] std::expected<QString, TextReadError> decodeText(const QByteArray& bytes);
/// The text of the file at `path`, as decodeText() reads it.
[[nodiscard]] std::expected<QString, TextReadError> readTextFile(const QString& path);
/// The diagnostic for a file readTextFile() could not read: "PATH: cannot read file: REASON",
/// or "PATH:L:C: invalid UTF-8 byte sequence (save the file as UTF-8)".
[[nodiscard]] Diagnostic readError(const QString& path, const TextReadError& error);

/// One line of a text: without its ending, which is kept apart so a file can be written back
/// byte for byte.
struct TextLine {
    QStringView text;    ///< a view into the text given to splitLines()
    QStringView newline; ///< "\n", "\r\n", or empty for a last line without one
    qsizetype start = 0; ///< offset of the line in the text
};
/// `text` cut at '\n' ("\r\n" counts as one ending); a final line ending starts no new line.
[[nodiscard]] QList<TextLine> splitLines(QStringView text);

/// Writes `bytes` to `path` through QSaveFile: the file appears whole or not at all, and an
/// existing file survives any failure (disk full, a size limit, no permission): the data is
/// flushed and checked before QSaveFile::commit(), which in Qt 6.4 would otherwise rename a
/// file cut off by a failed flush into place. The error is "cannot write 'PATH': REASON".
[[nodiscard]] std::expected<void, QString> saveBytes(const QString& path, const QByteArray& bytes);
/// saveBytes() of `text` as UTF-8.
[[nodiscard]] std::expected<void, QString> saveText(const QString& path, const QString& text);
/// Finishes a QSaveFile written piece by piece (a stream): flushes and checks it (a full disk
/// shows here, with errno's reason when Qt has none), then commits it; on any failure, or
/// when `written` says an earlier write failed, cancels it so the old file stays.
[[nodiscard]] std::expected<void, QString> commitSaveFile(QSaveFile& file, const QString& path, bool written = true);

/// Why a token is not a number of the grammar below.
struct NumberError {
    enum class Kind {
        Malformed, ///< not the grammar: empty, a stray character, a missing digit
        NotFinite, ///< inf, infinity, nan (any case, any sign), or too large for a double
    };
    Kind kind = Kind::Malformed;
    qsizetype offset = 0; ///< 0-based offset in the token of the first character at fault
    QString reason;       ///< e.g. "unexpected 'G'", "no digits after the exponent", "too large"
    /// For NotFinite: ±infinity or NaN, what the token spells (callers that say "must be a
    /// finite number" use it; nothing else may).
    double value = 0;
};

/// The number grammar of every Bebal format (docs/behaviours.md, "Numbers"):
///     number   = [sign] (hex | decimal)
///     sign     = "+" | "-"
///     hex      = ("0x" | "0X") hexdigit {hexdigit}
///     decimal  = (digits ["." [digits]] | "." digits) [exponent]
///     exponent = ("e" | "E") [sign] digits
/// ASCII digits only, no spaces, no thousands separators, no decimal comma. The result must
/// be finite: inf, infinity and nan are rejected, as is a value beyond ±1.797e308; a value
/// too small for a double reads as 0 (or a denormal). Callers trim surrounding white space
/// where their format allows it (XML attribute values).
[[nodiscard]] std::expected<double, NumberError> parseNumber(QStringView token);

} // namespace bebal
