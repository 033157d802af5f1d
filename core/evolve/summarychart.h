#pragma once

#include "core/evolve/summary.h"

#include <QString>
#include <optional>
#include <vector>

namespace bebal {

/// Draws the mean ± sd band chart of min/avg/max fitness per generation: one panel per
/// setting, stacked, on one fitness scale; per series a shaded band (mean − sd … mean + sd) and
/// the mean as a line (min light grey, avg black, max dark grey, as the thesis's figures 6.2–6.4).
/// The same drawing as SVG (hand-written) and PNG (OpenCV, so the headless build needs no Qt Gui).
/// Each returns an error message if the file cannot be written.
[[nodiscard]] std::optional<QString> writeBandChartSvg(const std::vector<SettingSummary>& summaries, const QString& path);
[[nodiscard]] std::optional<QString> writeBandChartPng(const std::vector<SettingSummary>& summaries, const QString& path);

} // namespace bebal
