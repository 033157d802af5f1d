#pragma once

#include <QString>
#include <QStringList>

namespace bebal {

/// Edit distance (Levenshtein, case-insensitive) between two names.
[[nodiscard]] int editDistance(const QString& a, const QString& b);

/// The candidate closest to `name`, if it is close enough to be a plausible typo
/// (distance ≤ max(2, len/3)); an empty string otherwise.
[[nodiscard]] QString nearestName(const QString& name, const QStringList& candidates);

/// " (did you mean 'X'?)" for the nearest candidate, or an empty string.
[[nodiscard]] QString didYouMean(const QString& name, const QStringList& candidates);

} // namespace bebal
