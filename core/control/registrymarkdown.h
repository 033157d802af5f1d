#pragma once

#include <QString>

namespace bebal {

class Registry;

/// The registry as Markdown tables (sensors with their condition forms and the devices they
/// need, behaviours, constants with their numbers), for `bebal validate --list --markdown`.
/// docs/behaviours.md holds this text between `<!-- registry:begin -->` and
/// `<!-- registry:end -->`; a test fails when the two differ.
[[nodiscard]] QString registryMarkdown(const Registry& registry);

} // namespace bebal
