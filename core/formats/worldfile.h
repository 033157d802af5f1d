#pragma once

#include "core/formats/diagnostic.h"
#include "core/formats/stagetokenizer.h"

#include <QList>
#include <QString>
#include <QStringList>
#include <expected>
#include <functional>
#include <optional>

namespace bebal {

/// `name value` or `name [ v v v ]`. Indexed names are kept as one name, normalised to
/// `point[3]` (Stage 2.x compound names like `polygon[0].point[1]` likewise).
struct WorldProperty {
    QString name;             ///< as normalised: `size`, `point[3]`, `polygon[0].point[1]`
    QList<WorldToken> values; ///< one value, or the tuple's values (a tuple may be empty)
    bool isTuple = false;     ///< written as `[ … ]`
    QString file;             ///< where the name was written (a define's file for inherited ones)
    int line = 0;             ///< of the name, 1-based
    int column = 0;           ///< of the name, 1-based
};

/// A resolved model block: its own properties merged over those inherited from its define
/// chain, and inherited children followed by its own.
struct WorldEntity {
    QString type;            ///< the type as written: `pioneer2dx`; the root is `world`
    QStringList typeChain;   ///< most-derived first, ends with a Stage base type: {"pioneer2dx", "pioneer_base", "position"}
    QString name;            ///< the `name` property's value, empty if unnamed
    QList<WorldProperty> properties; ///< inherited first (in define order), own ones override in place or append
    QList<WorldEntity> children; ///< the blocks written inside this one (inherited ones first)
    QString file;            ///< where the block's type word was written (for inherited children: in the define)
    int line = 0;            ///< 0 for the root
    int column = 0;          ///< of the type word, 1-based; 0 for the root

    /// The property called `name` (e.g. "size", "point[3]"), or nullptr. The pointer lives as long as the entity.
    [[nodiscard]] const WorldProperty* property(const QString& name) const;
    /// True if the block has (or inherits) a property called `name`.
    [[nodiscard]] bool has(const QString& name) const { return property(name) != nullptr; }
    /// True if `base` is anywhere in the type chain (define names included). To know which Stage
    /// model kind an entity is, use baseType(): `define block model (…)` makes isA("block") true.
    [[nodiscard]] bool isA(const QString& base) const;
    /// The Stage base type at the end of the chain (`position`, `model`, `block` …).
    [[nodiscard]] QString baseType() const;

    /// Value `index` (0-based) of property `name` as a number; std::nullopt if the property is
    /// absent, shorter than index + 1, or that value is not a number.
    [[nodiscard]] std::optional<double> number(const QString& name, int index = 0) const;
    /// The single value of `name` as text (numbers as written); std::nullopt if absent or a tuple.
    [[nodiscard]] std::optional<QString> string(const QString& name) const;
    /// Every value of `name` as numbers; empty if absent or if any value is not a number.
    [[nodiscard]] QList<double> numbers(const QString& name) const;

    /// Value `index` of `name` as a number: `fallback` if the property is absent or has fewer
    /// values (Stage's ReadTupleFloat semantics); a diagnostic at the value if it is not a number.
    [[nodiscard]] std::expected<double, Diagnostic> numberAt(const QString& name, int index, double fallback) const;
    /// Like numberAt, but the value must also be a whole number within int range.
    [[nodiscard]] std::expected<int, Diagnostic> integerAt(const QString& name, int index, int fallback) const;
    /// The single value of `name` as text: `fallback` if absent; a diagnostic if it is a tuple.
    [[nodiscard]] std::expected<QString, Diagnostic> stringAt(const QString& name, const QString& fallback) const;
    /// Every value of `name` as numbers (empty if absent); a diagnostic at the first non-number.
    [[nodiscard]] std::expected<QList<double>, Diagnostic> numberList(const QString& name) const;
};

/// A Stage world file (SPEC §5) with its includes, parsed and with every `define` resolved into
/// a tree of entities under a root `world` entity that holds the top-level properties
/// (size, resolution, interval_sim, quit_time …). Syntax and positions only: which properties
/// mean something is the simulator's business, so unknown properties are kept silently.
///
/// Semantics (Stage's worldfile.cc, with the differences noted):
/// - `#` starts a comment to the end of the line (not inside a string). Strings end on the same line.
/// - A property's value starts on the same line as its name; a tuple may span lines, not nest.
/// - `define NEW BASE ( … )` must come before its first use, at the top level of a file; BASE is a
///   Stage base type or an earlier define. A define may reuse a base type's name (map.inc's
///   `define floorplan model`). Redefining a define is a warning; the later one wins from there on.
/// - A block whose type is unknown is a warning and is skipped with its children.
/// - `include "f"` is allowed at the top level only, relative to the including file. A file that
///   is already loaded is not loaded again (Stage re-reads it; loading once avoids duplicate
///   defines); a file that includes itself, directly or not, is an error naming the chain.
/// - Each file must balance its own parentheses. Nesting (also through defines) is capped at
///   kMaxDepth, the expanded world at kMaxEntities blocks.
/// - The first syntax error stops the load; lexical errors of one file are all reported (≤ 20).
class WorldFile {
public:
    static constexpr int kMaxDepth = 64;          ///< nested blocks, and define chain length
    static constexpr int kMaxEntities = 100000;   ///< blocks in the expanded world

    /// Gives the text of an included file, given its path (relative to the including file's
    /// folder, cleaned), or a reason such as "no such file 'a/b.inc'" for the error message.
    using IncludeResolver = std::function<std::expected<QString, QString>(const QString& path)>;

    /// Splits `text` into tokens. `fileName` goes into each token and diagnostic.
    [[nodiscard]] static std::expected<QList<WorldToken>, Diagnostics> tokenize(const QString& text, const QString& fileName);

    /// Parses `text` named `fileName`; includes go through `resolver`, or are read from disk
    /// relative to `fileName` if it is empty. Errors come with every warning found before them.
    [[nodiscard]] static std::expected<WorldFile, Diagnostics> parse(const QString& text, const QString& fileName,
                                                                     const IncludeResolver& resolver = {});
    /// Reads `path` (UTF-8) and parses it with its includes from disk.
    [[nodiscard]] static std::expected<WorldFile, Diagnostics> load(const QString& path);

    /// Stage's built-in model types, accepted without a define.
    [[nodiscard]] static const QStringList& baseTypes();

    /// The `world` entity: top-level properties, and the top-level blocks as children in file order.
    [[nodiscard]] const WorldEntity& root() const { return m_root; }
    /// Warnings (unknown model types, duplicate properties, redefinitions), in file order.
    [[nodiscard]] const Diagnostics& warnings() const { return m_warnings; }
    /// Files pulled in by `include`, in load order, as paths relative to the including file's
    /// folder joined to it (what diagnostics show); the main file is not listed.
    [[nodiscard]] const QStringList& includedFiles() const { return m_includedFiles; }
    /// The main file's name, as given to parse() or load().
    [[nodiscard]] const QString& fileName() const { return m_fileName; }
    /// The names of every define, in definition order (a redefined name appears once).
    [[nodiscard]] const QStringList& prototypeNames() const { return m_prototypeNames; }
    /// The resolved prototype of a define (its last definition), or nullptr.
    [[nodiscard]] const WorldEntity* prototype(const QString& name) const;

private:
    WorldEntity m_root;
    Diagnostics m_warnings;
    QStringList m_includedFiles;
    QString m_fileName;
    QStringList m_prototypeNames;
    QList<WorldEntity> m_prototypes; ///< parallel to m_prototypeNames
};

} // namespace bebal
