#pragma once

#include "core/formats/diagnostic.h"

#include <QList>
#include <QString>
#include <QStringView>
#include <expected>
#include <optional>

namespace bebal {

/// A `.var` file (SPEC §3): `NAME value` lines, `#` comments, blank lines.
/// Keeps every line, so saving reproduces comments, blank lines and order; only the values
/// of changed variables are rewritten.
class VarFile {
public:
    /// One line of the file. A variable line has a name; other lines are kept verbatim.
    struct Line {
        QString name;     ///< empty for comment / blank lines
        double value = 0; ///< finite
        QString text;     ///< the original line text (without the newline)
        int line = 0;     ///< 1-based line number in the file it came from (0 = added later)
        int column = 0;   ///< 1-based column where the name starts
        bool edited = false; ///< value changed since load: the line is rewritten on save
        QString newline;     ///< the terminator as read: "\n", "\r\n", or empty for a last line without one
    };

    /// Parses `text`; `fileName` is used in diagnostics only. Returns every error found
    /// (duplicate names, non-identifier names, missing/non-numeric/non-finite values, extra tokens).
    [[nodiscard]] static std::expected<VarFile, Diagnostics> parse(const QString& text, const QString& fileName);
    /// Reads and parses a file (unreadable file → one diagnostic at line 0).
    [[nodiscard]] static std::expected<VarFile, Diagnostics> load(const QString& path);

    /// The file text: original lines for untouched entries, `NAME value` for edited/new ones.
    [[nodiscard]] QString toText() const;
    /// Atomic save (QSaveFile). Returns an error message on failure, the old file survives.
    [[nodiscard]] std::optional<QString> save(const QString& path) const;

    /// Variable names in file order.
    [[nodiscard]] QStringList names() const;
    /// True if the file sets a variable called `name`.
    [[nodiscard]] bool contains(const QString& name) const;
    /// Value of a variable; std::nullopt if absent.
    [[nodiscard]] std::optional<double> value(const QString& name) const;
    /// The line record of a variable (for positions), or nullptr.
    [[nodiscard]] const Line* find(const QString& name) const;
    /// Sets a variable (appends a new line if absent). `value` must be finite.
    void setValue(const QString& name, double value);
    /// Removes a variable's line; returns false if absent.
    bool remove(const QString& name);

    /// Every line of the file (variables, comments, blank lines), in order.
    [[nodiscard]] const QList<Line>& lines() const { return m_lines; }
    /// The name the file was parsed under (diagnostics name it).
    [[nodiscard]] const QString& fileName() const { return m_fileName; }

    /// True if `s` is a valid variable name: [A-Za-z_][A-Za-z0-9_]*.
    [[nodiscard]] static bool isIdentifier(const QString& s);
    /// Shortest text that reads back to exactly `v` (C locale, round-trip precision).
    [[nodiscard]] static QString formatNumber(double v);
    /// Reads one number token as `.var` and `.exp` files write it: C-locale decimal
    /// (`-1.5`, `.5`, `2e-3`) or a `0x` hex integer (`0xFF8800`, for colours). `inf`/`nan`
    /// and overflowing decimals come back non-finite (the caller reports them);
    /// anything else, including surrounding whitespace, gives std::nullopt.
    [[nodiscard]] static std::optional<double> parseNumber(QStringView token);

    /// Same variables with the same values in the same order (comments and layout not compared).
    friend bool operator==(const VarFile& a, const VarFile& b);

private:
    QList<Line> m_lines;
    QString m_fileName;
    bool m_bom = false; ///< the text started with U+FEFF; kept on output
};

} // namespace bebal
