#pragma once

#include <vector>

/// The statistics `bebal summarize` reports across GA runs: a confidence interval for the change
/// from the first to the last generations, and the Mann–Whitney U test. Written from the
/// textbook definitions (incomplete beta by Lentz's continued fraction, the exact U distribution
/// by counting rank sums); tests/evolve/tst_statistics checks them against published tables.
namespace bebal::stats {

/// The regularised incomplete beta function I_x(a, b), for a, b > 0 and 0 ≤ x ≤ 1 (NaN otherwise).
[[nodiscard]] double incompleteBeta(double a, double b, double x);

/// P(T ≤ t) for Student's t distribution with `dof` > 0 degrees of freedom.
[[nodiscard]] double studentTCdf(double t, double dof);

/// The t with P(T ≤ t) = p, 0 < p < 1 (e.g. p = 0.975 for a two-sided 95 % interval).
[[nodiscard]] double studentTQuantile(double p, double dof);

/// The mean of paired differences `after[i] − before[i]` with its two-sided confidence interval
/// (Student's t, n − 1 degrees of freedom). With fewer than two pairs the interval is NaN.
struct MeanChange {
    int n = 0;
    double mean = 0;
    double low = 0;
    double high = 0;
};
[[nodiscard]] MeanChange pairedMeanChange(const std::vector<double>& before, const std::vector<double>& after, double level = 0.95);

/// The two-sided Mann–Whitney U test of samples a and b. `u` is a's statistic: the number of
/// pairs (x in a, y in b) with x > y, ties counting one half. `p` is exact (the distribution of
/// U under the null hypothesis, counted) when there are no ties and a and b have at most 60
/// values together; else the normal approximation with tie and continuity corrections.
/// NaN values are not allowed (p is NaN then); an empty sample gives p = 1.
struct MannWhitney {
    double u = 0;
    double p = 1;
    bool exact = false;
};
[[nodiscard]] MannWhitney mannWhitneyU(const std::vector<double>& a, const std::vector<double>& b);

/// The least-squares line y = intercept + slope · x (the thesis's figures draw it as "linear
/// trend"). With fewer than two distinct x the slope is 0 and the intercept the mean of y.
struct LinearFit {
    double intercept = 0;
    double slope = 0;
    [[nodiscard]] double at(double x) const { return intercept + slope * x; }
};
[[nodiscard]] LinearFit linearFit(const std::vector<double>& x, const std::vector<double>& y);
/// The linear trend of one value per generation (`perGeneration[0]` is generation 1): the
/// least-squares line over x = 1 … n, as `bebal summarize`'s band chart and the studio's
/// fitness and comparison charts draw it.
[[nodiscard]] LinearFit generationTrend(const std::vector<double>& perGeneration);

} // namespace bebal::stats
