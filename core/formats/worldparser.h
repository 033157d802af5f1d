#pragma once

#include "core/formats/worldfile.h"

#include <QList>
#include <expected>
#include <optional>

namespace bebal::stage {

/// The syntax of one Stage world file, before includes and defines are resolved (that is
/// worldloader's job): its top-level statements as a tree. Internal to core/formats.

/// A block as written: `type ( properties children )`, or a define's body.
struct RawEntity {
    WorldToken type; ///< the block's type word; for a define, the new name
    WorldToken base; ///< a define's base type word
    QList<WorldProperty> properties;
    QList<RawEntity> children;
};

/// One top-level statement of a file.
struct Statement {
    enum class Kind { Include, Define, Entity, Property };
    Kind kind = Kind::Property;
    WorldToken keyword;   ///< `include` / `define`, or the first token
    WorldToken argument;  ///< the include's file name
    RawEntity entity;     ///< Define / Entity
    WorldProperty property;
};

/// The words that start an include and a define.
[[nodiscard]] QString keywordInclude();
[[nodiscard]] QString keywordDefine();

/// A property (Player config: an option) at tokens[pos], its name word: `name value` or
/// `name [ v … ]`, the value starting on the name's line, tuples not nesting. On success `pos`
/// is past it and `out` holds it; otherwise the error. `noun` names it in messages
/// ("property '%1' has no value" in worlds, "option" in Player configs). Shared by both formats.
[[nodiscard]] std::optional<Diagnostic> parseProperty(const QList<WorldToken>& tokens, qsizetype& pos, WorldProperty& out, const QString& noun);

/// Recursive descent over one file's tokens (stage::tokenize); stops at the first error.
[[nodiscard]] std::expected<QList<Statement>, Diagnostic> parseStatements(const QList<WorldToken>& tokens);

} // namespace bebal::stage
