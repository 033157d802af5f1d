#pragma once

#include <QSize>
#include <QString>
#include <optional>

class QChartView;

namespace bebal {

enum class ChartFormat { Png, Svg };
/// The format a file name asks for: ".svg" = SVG, anything else PNG.
[[nodiscard]] ChartFormat chartFormatOf(const QString& path);

/// Writes what a chart view shows as a PNG image or an SVG drawing through QSaveFile, laid out at `size` pixels for the moment
/// (the picture does not depend on whether or how large the widget is on screen). `title` and
/// `description` go into the SVG. An error message on failure. Shared by the fitness chart and
/// the run comparison. GUI thread only.
[[nodiscard]] std::optional<QString> exportChartImage(QChartView& view, const QString& path, ChartFormat format, QSize size,
                                                             const QString& description);

} // namespace bebal
