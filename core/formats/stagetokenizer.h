#pragma once

#include "core/formats/diagnostic.h"

#include <QList>
#include <QString>
#include <expected>
#include <optional>

namespace bebal {

/// One lexical token of a Stage world file (also used for Player `.cfg` files, same family).
/// Lines and columns are 1-based; a column counts UTF-16 code units, a tab counts as one.
struct WorldToken {
    /// What the token is: a bare word, a number, a quoted string, or one of `( ) [ ]`.
    enum class Kind { Word, Number, String, OpenParen, CloseParen, OpenBracket, CloseBracket };

    Kind kind = Kind::Word; ///< what the token is
    QString text;        ///< word or number as written, string contents without quotes, or the bracket
    bool quoted = false; ///< true for Kind::String
    int line = 0;        ///< 1-based line of the token's first character
    int column = 0;      ///< 1-based column of the token's first character
    QString file;        ///< the file name used in diagnostics

    /// True for tokens that can be a property value: words, numbers and strings.
    [[nodiscard]] bool isValue() const;
    /// The text as a finite number (C locale), whatever the kind (Stage reads "1.5" like 1.5);
    /// std::nullopt if it is not one.
    [[nodiscard]] std::optional<double> toNumber() const;
    /// How the token reads in a message: `number '2'`, `string "a b"`, `word 'x'`, `')'`.
    [[nodiscard]] QString describe() const;
};

/// The lexical layer shared by Stage world files (`.world`, `.inc`) and Player configs (`.cfg`):
/// the tokenizer, the file reader and the messages for a token the grammar does not expect.
namespace stage {

/// Splits `text` into tokens (a leading byte order mark skipped). `fileName` goes into each
/// token and diagnostic. Every lexical error is reported, at most 20 (then "too many errors").
[[nodiscard]] std::expected<QList<WorldToken>, Diagnostics> tokenize(const QString& text, const QString& fileName);

/// The text of `path` (textio's decoding), or the reason it cannot be read: "no such file
/// 'PATH'", "'PATH' is a folder, not a file", "cannot read 'PATH' (REASON)", or an invalid byte
/// sequence with its line and column.
[[nodiscard]] std::expected<QString, QString> readFile(const QString& path);

/// What a format says when a bracket comes where it cannot start anything: `block` for '('
/// (e.g. "a block needs a model type before it, e.g. model ( … )"), `tuple` for '['.
struct Hints {
    QString block; ///< said of a '(' that no model type precedes
    QString tuple; ///< said of a '[' that no property name precedes
};
/// The message for token `t` where the grammar wants `expected` (e.g. "expected an option
/// name or ')'"): unmatched closing brackets and stray opening ones get their own message.
[[nodiscard]] QString unexpected(const WorldToken& t, const QString& expected, const Hints& hints);

/// An error at the token's file, line and column.
[[nodiscard]] Diagnostic errorAt(const WorldToken& t, const QString& message);
/// A warning at the token's file, line and column.
[[nodiscard]] Diagnostic warningAt(const WorldToken& t, const QString& message);

} // namespace stage

} // namespace bebal
