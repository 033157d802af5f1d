// The statistics bebal summarize reports, against closed forms, published tables and hand counts.
#include "core/evolve/statistics.h"

#include <QTest>
#include <cmath>
#include <numbers>

using namespace bebal::stats;

namespace {

bool near(double a, double b, double tolerance) { return std::abs(a - b) <= tolerance; }

} // namespace

class TestStatistics : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void incompleteBetaMatchesTheBinomialSum()
    {
        // For integer a, b: I_x(a, b) = sum over j = a … a+b−1 of C(a+b−1, j) x^j (1−x)^(a+b−1−j).
        // a = 2, b = 3, x = 0.4: 6·0.16·0.36 + 4·0.064·0.6 + 0.0256 = 0.5248.
        QVERIFY(near(incompleteBeta(2, 3, 0.4), 0.5248, 1e-13));
        // Both branches of the continued fraction (x below and above (a+1)/(a+b+2)).
        for (double x : {0.05, 0.3, 0.5, 0.7, 0.95}) {
            const double byHand = 6 * x * x * (1 - x) * (1 - x) + 4 * x * x * x * (1 - x) + x * x * x * x;
            QVERIFY2(near(incompleteBeta(2, 3, x), byHand, 1e-13), qPrintable(QString::number(x)));
        }
        // I_x(a, 1) = x^a; symmetry I_x(a, b) = 1 − I_(1−x)(b, a).
        QVERIFY(near(incompleteBeta(3.5, 1, 0.6), std::pow(0.6, 3.5), 1e-13));
        QVERIFY(near(incompleteBeta(7.5, 0.5, 0.83), 1 - incompleteBeta(0.5, 7.5, 0.17), 1e-13));
        QCOMPARE(incompleteBeta(2, 3, 0), 0.0);
        QCOMPARE(incompleteBeta(2, 3, 1), 1.0);
        QVERIFY(std::isnan(incompleteBeta(0, 3, 0.5)));
        QVERIFY(std::isnan(incompleteBeta(2, 3, 1.5)));
    }

    void studentTMatchesClosedFormsAndTables()
    {
        // One degree of freedom is Cauchy, two have a closed form.
        for (double t : {-30.0, -2.5, -0.3, 0.0, 0.7, 4.0, 100.0}) {
            QVERIFY(near(studentTCdf(t, 1), 0.5 + std::atan(t) / std::numbers::pi, 1e-13));
            QVERIFY(near(studentTCdf(t, 2), 0.5 + t / (2 * std::sqrt(2 + t * t)), 1e-13));
        }
        // Two-sided critical values from the published t table (8 significant digits).
        QVERIFY(near(studentTQuantile(0.975, 1), 12.706205, 1e-5));
        QVERIFY(near(studentTQuantile(0.975, 2), 4.3026527, 1e-6));
        QVERIFY(near(studentTQuantile(0.975, 9), 2.2621572, 1e-6));
        QVERIFY(near(studentTQuantile(0.975, 19), 2.0930241, 1e-6));
        QVERIFY(near(studentTQuantile(0.975, 30), 2.0422725, 1e-6));
        QVERIFY(near(studentTQuantile(0.995, 10), 3.1692727, 1e-6));
        QVERIFY(near(studentTQuantile(0.975, 1e7), 1.9599640, 1e-5)); // the normal's 1.959964
        QVERIFY(near(studentTQuantile(0.025, 9), -2.2621572, 1e-6));
        QCOMPARE(studentTQuantile(0.5, 4), 0.0);
        QVERIFY(std::isnan(studentTQuantile(1.0, 4)));
        QVERIFY(std::isnan(studentTCdf(1.0, 0)));
    }

    void pairedChangeByHand()
    {
        // Differences 1, 2, 0, 3: mean 1.5, sd √(5/3), se √(5/3)/2, t(0.975, 3) = 3.1824463.
        const MeanChange c = pairedMeanChange({1, 2, 3, 4}, {2, 4, 3, 7});
        QCOMPARE(c.n, 4);
        QCOMPARE(c.mean, 1.5);
        const double half = 3.1824463 * std::sqrt(5.0 / 3.0) / 2;
        QVERIFY(near(c.low, 1.5 - half, 1e-6));
        QVERIFY(near(c.high, 1.5 + half, 1e-6));
        // No spread: the interval is the mean itself.
        const MeanChange flat = pairedMeanChange({1, 2, 3}, {3, 4, 5});
        QCOMPARE(flat.mean, 2.0);
        QCOMPARE(flat.low, 2.0);
        QCOMPARE(flat.high, 2.0);
        // One pair: no interval.
        const MeanChange one = pairedMeanChange({1}, {4});
        QCOMPARE(one.mean, 3.0);
        QVERIFY(std::isnan(one.low) && std::isnan(one.high));
    }

    void mannWhitneyExactByCounting()
    {
        // 3 vs 3, completely separated: U = 0, P(U ≤ 0) = 1/C(6,3) = 1/20, two-sided 0.1.
        MannWhitney m = mannWhitneyU({1, 2, 3}, {4, 5, 6});
        QCOMPARE(m.u, 0.0);
        QVERIFY(m.exact);
        QVERIFY(near(m.p, 0.1, 1e-15));
        // U counts for 3 vs 3 are 1 1 2 3 3 3 3 2 1 1 (U = 0 … 9): U = 1 gives 2 · 2/20.
        m = mannWhitneyU({1, 2, 4}, {3, 5, 6});
        QCOMPARE(m.u, 1.0);
        QVERIFY(near(m.p, 0.2, 1e-15));
        // U at its mean: p = 1.
        m = mannWhitneyU({1, 4}, {2, 3});
        QCOMPARE(m.u, 2.0);
        QCOMPARE(m.p, 1.0);
        // 10 vs 10 separated: 2 / C(20,10) = 2 / 184756.
        std::vector<double> low, high;
        for (int i = 1; i <= 10; ++i) {
            low.push_back(i);
            high.push_back(i + 10);
        }
        m = mannWhitneyU(high, low);
        QCOMPARE(m.u, 100.0);
        QVERIFY(near(m.p, 2.0 / 184756, 1e-18));
        // U(a, b) + U(b, a) = n1 · n2, and the p-value is the same either way round.
        const std::vector<double> a{0.3, 1.7, 2.2, 5.1, 6.0}, b{0.9, 2.5, 3.3, 3.4, 4.8, 7.7, 8.1};
        const MannWhitney ab = mannWhitneyU(a, b), ba = mannWhitneyU(b, a);
        QCOMPARE(ab.u + ba.u, 35.0);
        QVERIFY(near(ab.p, ba.p, 1e-15));
        QVERIFY(ab.p > 0.05 && ab.p < 1);
    }

    void mannWhitneyWithTiesUsesTheCorrectedNormal()
    {
        // Pooled 1 2 2 2 3 3 3 4 5: a's average ranks 1 + 3 + 3 + 6 = 13, U = 13 − 10 = 3;
        // ties (3 and 3 values) give Σ(t³ − t) = 48, variance 20/12 · (10 − 48/72) = 15.5556;
        // z = (|3 − 10| − 0.5) / √15.5556, p = erfc(z / √2) = 0.0993422.
        const MannWhitney m = mannWhitneyU({1, 2, 2, 3}, {2, 3, 3, 4, 5});
        QCOMPARE(m.u, 3.0);
        QVERIFY(!m.exact);
        QVERIFY(near(m.p, 0.09934224785346527, 1e-12));
        // All tied: no evidence either way.
        QCOMPARE(mannWhitneyU({2, 2}, {2, 2, 2}).p, 1.0);
        // Empty or NaN.
        QCOMPARE(mannWhitneyU({}, {1, 2}).p, 1.0);
        QVERIFY(std::isnan(mannWhitneyU({1, std::nan("")}, {1, 2}).p));
    }

    void linearTrendByHand()
    {
        // (1, 2), (2, 3), (3, 7): mean x 2, mean y 4, Sxx 2, Sxy (−1)(−2) + 0 + 1·3 = 5:
        // slope 2.5, intercept 4 − 2.5 · 2 = −1.
        const LinearFit f = linearFit({1, 2, 3}, {2, 3, 7});
        QCOMPARE(f.slope, 2.5);
        QCOMPARE(f.intercept, -1.0);
        QCOMPARE(f.at(4), 9.0);
        // Exactly linear data is reproduced; one x gives a flat line at the mean.
        const LinearFit g = linearFit({0, 10, 20, 30}, {5, 3, 1, -1});
        QCOMPARE(g.slope, -0.2);
        QCOMPARE(g.intercept, 5.0);
        const LinearFit h = linearFit({3, 3}, {1, 2});
        QCOMPARE(h.slope, 0.0);
        QCOMPARE(h.intercept, 1.5);
    }

    void largeSamplesUseTheNormalApproximation()
    {
        // 40 vs 40 without ties, beyond the exact limit: the normal approximation, which for
        // U (counted below; mean 800, variance 40·40·81/12 = 10800) gives erfc((|U − 800| − 0.5)/√10800/√2).
        std::vector<double> a, b;
        for (int i = 0; i < 40; ++i) {
            a.push_back(2 * i + 21); // 21, 23, … 99
            b.push_back(2 * i);      // 0, 2, … 78
        }
        const MannWhitney m = mannWhitneyU(a, b);
        QVERIFY(!m.exact);
        // Pairs a > b: a_i = 2i + 21 beats b_j = 2j when j ≤ i + 10.
        double pairs = 0;
        for (int i = 0; i < 40; ++i)
            pairs += std::min(40, i + 11);
        QCOMPARE(m.u, pairs);
        const double z = (std::abs(pairs - 800) - 0.5) / std::sqrt(10800.0);
        QVERIFY(near(m.p, std::erfc(z / std::sqrt(2.0)), 1e-15));
        QVERIFY(m.p > 1e-4 && m.p < 1e-3); // z ≈ 3.5
    }
};

QTEST_APPLESS_MAIN(TestStatistics)
#include "tst_statistics.moc"
