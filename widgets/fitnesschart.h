#pragma once

#include "core/evolve/generationstats.h"

#include <QChartView>
#include <QList>
#include <QPointF>
#include <QSize>
#include <QString>
#include <optional>
#include <span>

class QLineSeries;
class QValueAxis;

namespace bebal {

/// The fitness chart of the experiment panel (SPEC §11): minimum, average and maximum fitness
/// per generation as three lines, appended live as generations complete. The x axis is the
/// generation number as results.csv writes it (from 1); the y axis is fitness, from 0 to a
/// little above the highest maximum so far. Exports the chart as PNG or SVG. GUI thread only.
class FitnessChart : public QChartView {
    Q_OBJECT
public:
    enum class Line { Min, Avg, Max };
    /// Size of an exported image when the chart is not on screen (or smaller than this), pixels.
    static constexpr QSize kExportSize{800, 500};

    explicit FitnessChart(QWidget* parent = nullptr);

    /// Generations shown.
    [[nodiscard]] int pointCount() const;
    /// The points of one line, (generation, fitness), in order.
    [[nodiscard]] QList<QPointF> points(Line line) const;
    /// The x range the axis shows at least: generations 1 … `generations` (at least 1 … 2).
    void setGenerationCount(int generations);

    /// Writes the chart as a PNG image through QSaveFile; an error message on failure.
    /// `size` in pixels; empty = the widget's size if it is shown and at least kExportSize/2, else kExportSize.
    [[nodiscard]] std::optional<QString> exportPng(const QString& path, QSize size = {});
    /// Writes the chart as an SVG drawing through QSaveFile; an error message on failure.
    [[nodiscard]] std::optional<QString> exportSvg(const QString& path, QSize size = {});
    /// exportPng or exportSvg by the suffix of `path` (".svg" = SVG, anything else PNG).
    [[nodiscard]] std::optional<QString> exportTo(const QString& path);

public Q_SLOTS:
    /// Appends one generation (its min, avg and max fitness).
    void appendGeneration(const bebal::GenerationStats& stats);
    /// Replaces everything by `history` (a resumed run).
    void setHistory(std::span<const bebal::GenerationStats> history);
    /// Forgets every point.
    void clear();

private:
    void rescale();
    [[nodiscard]] QSize exportSize(QSize requested) const;
    /// Paints the chart at `size` into `painter` (laid out at that size for the moment).
    void paintChart(QPainter& painter, QSize size);

    QLineSeries* m_min = nullptr;
    QLineSeries* m_avg = nullptr;
    QLineSeries* m_max = nullptr;
    QValueAxis* m_x = nullptr;
    QValueAxis* m_y = nullptr;
    int m_generations = 1;
    double m_highest = 0;
    int m_lastGeneration = 0;
};

} // namespace bebal
