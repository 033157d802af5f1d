#pragma once

#include "core/evolve/summary.h"

#include <QChartView>
#include <QSize>
#include <QString>
#include <QStringList>
#include <expected>
#include <optional>
#include <vector>

class QValueAxis;

namespace bebal {

/// Compares GA runs (issue 14): their results.csv (RunFitness, as `bebal summarize` reads
/// them), either overlaid — one line per run for min, avg or max fitness — or as the mean ±
/// sd band over the runs per generation (SettingSummary::of, the numbers of `bebal summarize`'s
/// band chart) for min, avg and max, each band with its mean line. Trend lines (linear,
/// stats::generationTrend) on each line or mean, switchable. Exports PNG, SVG and CSV.
/// GUI thread only.
class ComparisonChart : public QChartView {
    Q_OBJECT
public:
    enum class Mode { Overlay, Bands };
    enum class Line { Min = 0, Avg = 1, Max = 2 };
    static constexpr QSize kExportSize{900, 560};

    explicit ComparisonChart(QWidget* parent = nullptr);

    /// The run folders under `folder`: itself if it has a results.csv, else every folder below
    /// it (three levels deep: a LOG_FOLDER's run_NNNN, a sweep's runs) that has one, in name
    /// order. An error with a hint if there is none.
    [[nodiscard]] static std::expected<QStringList, QString> runFoldersIn(const QString& folder);
    /// Reads the runs of `folder` (runFoldersIn) and adds those not shown yet; the first error
    /// (a damaged results.csv names its line), or nothing.
    [[nodiscard]] std::optional<QString> addFolder(const QString& folder);
    void removeRun(int index);
    void clearRuns();
    [[nodiscard]] const std::vector<RunFitness>& runs() const { return m_runs; }

    void setMode(Mode mode);
    [[nodiscard]] Mode mode() const { return m_mode; }
    /// The line overlaid (Overlay mode).
    void setLine(Line line);
    [[nodiscard]] Line line() const { return m_line; }
    void setTrendsVisible(bool visible);
    [[nodiscard]] bool trendsVisible() const { return m_trends; }

    /// Mean ± sd over the runs per generation (Bands); the error of SettingSummary::of (runs
    /// of different lengths) or "no runs".
    [[nodiscard]] std::expected<SettingSummary, QString> summary() const;
    /// What the chart cannot show ("" if it shows everything), e.g. why there are no bands.
    [[nodiscard]] const QString& problem() const { return m_problem; }

    /// PNG, SVG or CSV by the suffix of `path`. CSV, Overlay: `generation,<run folder>…` of the
    /// line shown; Bands: bandCsv(). An error message on failure.
    [[nodiscard]] std::optional<QString> exportTo(const QString& path, QSize size = {});
    /// The band table: `generation,min_mean,min_sd,avg_mean,avg_sd,max_mean,max_sd,
    /// min_trend,avg_trend,max_trend` (trends of the means).
    [[nodiscard]] static QString bandCsv(const SettingSummary& summary);

Q_SIGNALS:
    void runsChanged();

private:
    void rebuild();
    void rebuildOverlay(double& lo, double& hi, int& last);
    void rebuildBands(const SettingSummary& s, double& lo, double& hi, int& last);

    std::vector<RunFitness> m_runs;
    Mode m_mode = Mode::Bands;
    Line m_line = Line::Avg;
    bool m_trends = true;
    QString m_problem;
    QValueAxis* m_x = nullptr;
    QValueAxis* m_y = nullptr;
};

} // namespace bebal
