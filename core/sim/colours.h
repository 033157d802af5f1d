#pragma once

#include <QString>
#include <cstdint>
#include <optional>

namespace bebal {

/// 0xRRGGBB for an X11 colour name as Stage accepts it ("red", "DarkGreen", "gray50", "grey"),
/// case and spaces ignored; std::nullopt if unknown.
[[nodiscard]] std::optional<std::uint32_t> colourFromName(const QString& name);

/// True for Stage's `color "random"` (any case, spaces ignored): each model then gets a colour
/// of its own, randomColour() of its name.
[[nodiscard]] bool isRandomColourName(const QString& name);

/// The colour `color "random"` gives the model called `modelName` (0xRRGGBB): a clear colour
/// (hue from a 64-bit FNV-1a hash of the name's UTF-8 bytes; saturation 60–95 %, value 70–95 %,
/// so never grey and never near the floor's white). The same name gives the same colour on every
/// run and machine, different names almost always different ones. (Stage draws from its own
/// random generator, so its colours change from run to run.)
[[nodiscard]] std::uint32_t randomColour(const QString& modelName);

/// Known X11 names, for "did you mean" hints.
[[nodiscard]] QStringList colourNames();

} // namespace bebal
