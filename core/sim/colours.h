#pragma once

#include <QString>
#include <cstdint>
#include <optional>

namespace bebal {

/// 0xRRGGBB for an X11 colour name as Stage accepts it ("red", "DarkGreen", "gray50", "grey"),
/// case and spaces ignored; std::nullopt if unknown.
[[nodiscard]] std::optional<std::uint32_t> colourFromName(const QString& name);

/// Known X11 names, for "did you mean" hints.
[[nodiscard]] QStringList colourNames();

} // namespace bebal
