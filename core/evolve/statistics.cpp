#include "core/evolve/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace bebal::stats {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// The exact U distribution is counted up to this many values in both samples together.
constexpr size_t kExactLimit = 60;

/// The continued fraction of the incomplete beta function (modified Lentz's method).
double betaContinuedFraction(double a, double b, double x)
{
    constexpr double tiny = 1e-300, eps = 1e-15;
    const double qab = a + b, qap = a + 1, qam = a - 1;
    double c = 1, d = 1 - qab * x / qap;
    if (std::abs(d) < tiny)
        d = tiny;
    d = 1 / d;
    double h = d;
    for (int m = 1; m <= 1000; ++m) {
        const double m2 = 2.0 * m;
        double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
        d = 1 + aa * d;
        d = std::abs(d) < tiny ? tiny : d;
        c = 1 + aa / c;
        c = std::abs(c) < tiny ? tiny : c;
        d = 1 / d;
        h *= d * c;
        aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
        d = 1 + aa * d;
        d = std::abs(d) < tiny ? tiny : d;
        c = 1 + aa / c;
        c = std::abs(c) < tiny ? tiny : c;
        d = 1 / d;
        const double step = d * c;
        h *= step;
        if (std::abs(step - 1) < eps)
            break;
    }
    return h;
}

/// Average ranks (1-based) of a's and b's values in the pooled sample, and Σ (t³ − t) over the
/// groups of t tied values.
struct Ranks {
    double sumA = 0;
    double tieTerm = 0;
};

Ranks rank(const std::vector<double>& a, const std::vector<double>& b)
{
    std::vector<std::pair<double, bool>> pooled; // value, from a
    pooled.reserve(a.size() + b.size());
    for (double v : a)
        pooled.emplace_back(v, true);
    for (double v : b)
        pooled.emplace_back(v, false);
    std::sort(pooled.begin(), pooled.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    Ranks r;
    for (size_t i = 0; i < pooled.size();) {
        size_t j = i;
        while (j < pooled.size() && pooled[j].first == pooled[i].first)
            ++j;
        const double average = (static_cast<double>(i + 1) + static_cast<double>(j)) / 2; // ranks i+1 … j
        const double t = static_cast<double>(j - i);
        r.tieTerm += t * t * t - t;
        for (size_t k = i; k < j; ++k)
            if (pooled[k].second)
                r.sumA += average;
        i = j;
    }
    return r;
}

/// P(U_a ≤ u) and P(U_a ≥ u) without ties: the n1-subsets of ranks {1 … N} counted by rank sum.
std::pair<double, double> exactTails(size_t n1, size_t n2, double u)
{
    const size_t n = n1 + n2;
    const size_t maxSum = n1 * n; // an upper bound of any n1 ranks' sum
    std::vector<std::vector<long double>> count(n1 + 1, std::vector<long double>(maxSum + 1, 0.0L));
    count[0][0] = 1;
    for (size_t i = 1; i <= n; ++i)
        for (size_t k = std::min(i, n1); k >= 1; --k)
            for (size_t s = maxSum; s >= i; --s)
                count[k][s] += count[k - 1][s - i];
    const double offset = static_cast<double>(n1 * (n1 + 1) / 2); // U = rank sum − offset
    long double total = 0, atMost = 0, atLeast = 0;
    for (size_t s = 0; s <= maxSum; ++s) {
        const long double c = count[n1][s];
        if (c == 0)
            continue;
        const double us = static_cast<double>(s) - offset;
        total += c;
        if (us <= u + 1e-9)
            atMost += c;
        if (us >= u - 1e-9)
            atLeast += c;
    }
    return {static_cast<double>(atMost / total), static_cast<double>(atLeast / total)};
}

} // namespace

double incompleteBeta(double a, double b, double x)
{
    if (!(a > 0) || !(b > 0) || !(x >= 0) || !(x <= 1))
        return kNaN;
    if (x == 0 || x == 1)
        return x;
    const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x));
    if (x < (a + 1) / (a + b + 2))
        return front * betaContinuedFraction(a, b, x) / a;
    return 1 - front * betaContinuedFraction(b, a, 1 - x) / b;
}

double studentTCdf(double t, double dof)
{
    if (!(dof > 0) || std::isnan(t))
        return kNaN;
    if (std::isinf(t))
        return t > 0 ? 1 : 0;
    const double tail = 0.5 * incompleteBeta(dof / 2, 0.5, dof / (dof + t * t)); // P(T ≤ −|t|)
    return t > 0 ? 1 - tail : tail;
}

double studentTQuantile(double p, double dof)
{
    if (!(p > 0) || !(p < 1) || !(dof > 0))
        return kNaN;
    if (p == 0.5)
        return 0;
    // Bracket, then bisect: the cdf is monotone, and 200 halvings reach double precision.
    double lo = -1, hi = 1;
    while (studentTCdf(lo, dof) > p)
        lo *= 2;
    while (studentTCdf(hi, dof) < p)
        hi *= 2;
    for (int i = 0; i < 200 && hi - lo > 1e-15 * std::max(1.0, std::abs(lo)); ++i) {
        const double mid = (lo + hi) / 2;
        (studentTCdf(mid, dof) < p ? lo : hi) = mid;
    }
    return (lo + hi) / 2;
}

MeanChange pairedMeanChange(const std::vector<double>& before, const std::vector<double>& after, double level)
{
    MeanChange c;
    const size_t n = std::min(before.size(), after.size());
    c.n = static_cast<int>(n);
    if (n == 0) {
        c.mean = c.low = c.high = kNaN;
        return c;
    }
    double sum = 0;
    for (size_t i = 0; i < n; ++i)
        sum += after[i] - before[i];
    c.mean = sum / static_cast<double>(n);
    if (n < 2 || !(level > 0) || !(level < 1)) {
        c.low = c.high = kNaN;
        return c;
    }
    double squares = 0;
    for (size_t i = 0; i < n; ++i) {
        const double d = after[i] - before[i] - c.mean;
        squares += d * d;
    }
    const double se = std::sqrt(squares / static_cast<double>(n - 1) / static_cast<double>(n));
    const double t = studentTQuantile(1 - (1 - level) / 2, static_cast<double>(n - 1));
    c.low = c.mean - t * se;
    c.high = c.mean + t * se;
    return c;
}

MannWhitney mannWhitneyU(const std::vector<double>& a, const std::vector<double>& b)
{
    MannWhitney m;
    if (a.empty() || b.empty())
        return m;
    for (const auto* sample : {&a, &b})
        for (double v : *sample)
            if (std::isnan(v)) {
                m.u = m.p = kNaN;
                return m;
            }
    const double n1 = static_cast<double>(a.size()), n2 = static_cast<double>(b.size()), n = n1 + n2;
    const Ranks r = rank(a, b);
    m.u = r.sumA - n1 * (n1 + 1) / 2;
    if (r.tieTerm == 0 && a.size() + b.size() <= kExactLimit) {
        const auto [atMost, atLeast] = exactTails(a.size(), b.size(), m.u);
        m.p = std::min(1.0, 2 * std::min(atMost, atLeast));
        m.exact = true;
        return m;
    }
    const double variance = n1 * n2 / 12 * ((n + 1) - r.tieTerm / (n * (n - 1)));
    const double distance = std::abs(m.u - n1 * n2 / 2) - 0.5;
    if (!(variance > 0) || distance <= 0)
        return m; // every value tied, or U at its mean: p = 1
    m.p = std::min(1.0, std::erfc(distance / std::sqrt(variance) / std::sqrt(2.0)));
    return m;
}

LinearFit linearFit(const std::vector<double>& x, const std::vector<double>& y)
{
    const size_t n = std::min(x.size(), y.size());
    LinearFit f;
    if (n == 0)
        return f;
    double mx = 0, my = 0;
    for (size_t i = 0; i < n; ++i) {
        mx += x[i];
        my += y[i];
    }
    mx /= static_cast<double>(n);
    my /= static_cast<double>(n);
    double sxx = 0, sxy = 0;
    for (size_t i = 0; i < n; ++i) {
        sxx += (x[i] - mx) * (x[i] - mx);
        sxy += (x[i] - mx) * (y[i] - my);
    }
    f.slope = sxx > 0 ? sxy / sxx : 0;
    f.intercept = my - f.slope * mx;
    return f;
}

LinearFit generationTrend(const std::vector<double>& perGeneration)
{
    std::vector<double> generations(perGeneration.size());
    for (size_t g = 0; g < generations.size(); ++g)
        generations[g] = static_cast<double>(g) + 1;
    return linearFit(generations, perGeneration);
}

} // namespace bebal::stats
