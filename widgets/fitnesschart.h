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
/// little above the highest maximum so far. With trends on (the default), each line has its
/// linear trend (least squares over the generations so far, stats::generationTrend(), as the
/// thesis's figures and `bebal summarize` draw it) as a thin dashed line of its colour.
/// Exports the chart as PNG or SVG, the numbers as CSV. GUI thread only.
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
    /// The trend line's two end points (generation 1 and the last), empty with fewer than
    /// two generations or trends off.
    [[nodiscard]] QList<QPointF> trendPoints(Line line) const;
    [[nodiscard]] bool trendsVisible() const { return m_trendsVisible; }
    /// The x range the axis shows at least: generations 1 … `generations` (at least 1 … 2).
    void setGenerationCount(int generations);

    /// Writes the chart as a PNG image through QSaveFile; an error message on failure.
    /// `size` in pixels; empty = the widget's size if it is shown and at least kExportSize/2, else kExportSize.
    [[nodiscard]] std::optional<QString> exportPng(const QString& path, QSize size = {});
    /// Writes the chart as an SVG drawing through QSaveFile; an error message on failure.
    [[nodiscard]] std::optional<QString> exportSvg(const QString& path, QSize size = {});
    /// exportPng or exportSvg by the suffix of `path` (".svg" = SVG, ".csv" = exportCsv, anything else PNG).
    [[nodiscard]] std::optional<QString> exportTo(const QString& path);
    /// Writes `generation,min_fitness,avg_fitness,max_fitness,min_trend,avg_trend,max_trend`
    /// (the trend lines' values at each generation) through QSaveFile; an error message on failure.
    [[nodiscard]] std::optional<QString> exportCsv(const QString& path) const;

public Q_SLOTS:
    /// Appends one generation (its min, avg and max fitness).
    void appendGeneration(const bebal::GenerationStats& stats);
    /// Replaces everything by `history` (a resumed run).
    void setHistory(std::span<const bebal::GenerationStats> history);
    /// Forgets every point.
    void clear();
    /// Shows or hides the three trend lines.
    void setTrendsVisible(bool visible);

private:
    void rescale();
    void updateTrends();
    [[nodiscard]] QSize exportSize(QSize requested) const;
    [[nodiscard]] QLineSeries* series(Line line) const;

    QLineSeries* m_min = nullptr;
    QLineSeries* m_avg = nullptr;
    QLineSeries* m_max = nullptr;
    QLineSeries* m_trend[3] = {nullptr, nullptr, nullptr}; ///< min, avg, max
    bool m_trendsVisible = true;
    QValueAxis* m_x = nullptr;
    QValueAxis* m_y = nullptr;
    int m_generations = 1;
    double m_highest = 0;
    int m_lastGeneration = 0;
};

} // namespace bebal
