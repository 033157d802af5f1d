#include "core/evolve/evaluator.h"
#include "core/experiment/fitnessbreakdown.h"

#include <QTest>

#include <cmath>
#include <vector>

using namespace bebal;

namespace {

// Metric indices in FitnessExpression::metricNames() order.
constexpr size_t kDropped = 4, kDistance = 6, kCollisions = 7;

QStringList names() { return FitnessExpression::metricNames() + QStringList{u"VAR_W"_qs}; }

std::vector<double> values(double dropped, double distance, double collisions, double w)
{
    std::vector<double> v(static_cast<size_t>(names().size()), 0.0);
    v[kDropped] = dropped;
    v[kDistance] = distance;
    v[kCollisions] = collisions;
    v.back() = w;
    return v;
}

FitnessBreakdown breakdownOf(const QString& expression)
{
    auto f = FitnessExpression::compile(expression, names());
    if (!f)
        qFatal("%s", qPrintable(f.error().toString()));
    return FitnessBreakdown::of(*f);
}

} // namespace

class TestFitnessBreakdown : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void topLevelTerms_data()
    {
        QTest::addColumn<QString>("expression");
        QTest::addColumn<QStringList>("terms"); // sign first
        QTest::newRow("sum") << u"a + b*2 - (c - d)"_qs << QStringList{u"+a"_qs, u"+b*2"_qs, u"-(c - d)"_qs};
        QTest::newRow("leading minus") << u"-a + b"_qs << QStringList{u"+-a"_qs, u"+b"_qs};
        QTest::newRow("exponent") << u"1.5e-3 * a + 2E+1"_qs << QStringList{u"+1.5e-3 * a"_qs, u"+2E+1"_qs};
        QTest::newRow("name ending in e") << u"VAR_RATE-3"_qs << QStringList{u"+VAR_RATE"_qs, u"-3"_qs};
        QTest::newRow("unary after operator") << u"a * -b - -c"_qs << QStringList{u"+a * -b"_qs, u"--c"_qs};
        QTest::newRow("ternary") << u"a > 1 ? a + b : c"_qs << QStringList{u"+a > 1 ? a + b : c"_qs};
        QTest::newRow("quotient") << u"(a + b) / (1 + c)"_qs << QStringList{u"+(a + b) / (1 + c)"_qs};
        QTest::newRow("function") << u"max(a - b, 0) + c"_qs << QStringList{u"+max(a - b, 0)"_qs, u"+c"_qs};
    }
    void topLevelTerms()
    {
        QFETCH(QString, expression);
        QFETCH(QStringList, terms);
        QStringList got;
        for (const auto& [sign, text] : FitnessBreakdown::topLevelTerms(expression))
            got << (sign > 0 ? u"+"_qs : u"-"_qs) + text;
        QCOMPARE(got, terms);
    }

    /// A sum: each term evaluated with the individual's values, signs applied; they add up.
    void sumTerms()
    {
        FitnessBreakdown b = breakdownOf(u"NR_OF_BLOCKS_DROPPED * 100 + DISTANCE_TRAVELLED * VAR_W - COLLISIONS * 5"_qs);
        QCOMPARE(b.kind(), FitnessBreakdown::Kind::Sum);
        QCOMPARE(b.parts().size(), size_t(3));
        QCOMPARE(b.parts()[0].label, u"+ NR_OF_BLOCKS_DROPPED * 100"_qs);
        QCOMPARE(b.parts()[2].label, u"− COLLISIONS * 5"_qs);
        const std::vector<double> got = b.evaluate(values(3, 12.5, 4, 2));
        QCOMPARE(got, (std::vector<double>{300, 25, -20}));
        FitnessBreakdown c = b.clone();
        QCOMPARE(c.evaluate(values(1, 0, 1, 2)), (std::vector<double>{100, 0, -5}));
    }

    /// Not a sum: per metric read, its linearised contribution m · ∂f/∂m.
    void partialContributions()
    {
        FitnessBreakdown b = breakdownOf(u"DISTANCE_TRAVELLED / (1 + COLLISIONS)"_qs);
        QCOMPARE(b.kind(), FitnessBreakdown::Kind::Partial);
        QCOMPARE(b.parts().size(), size_t(2));
        QCOMPARE(b.parts()[0].label, u"DISTANCE_TRAVELLED"_qs);
        QCOMPARE(b.parts()[1].label, u"COLLISIONS"_qs);
        // f = 12 / 4 = 3; D · ∂f/∂D = 12 / 4 = 3; C · ∂f/∂C = 3 · (−12 / 16) = −2.25.
        std::vector<double> got = b.evaluate(values(0, 12, 3, 1));
        QVERIFY2(std::abs(got[0] - 3) < 1e-6 && std::abs(got[1] + 2.25) < 1e-6, qPrintable(u"%1 %2"_qs.arg(got[0]).arg(got[1])));
        // A metric that is 0 contributes 0.
        got = b.evaluate(values(0, 12, 0, 1));
        QCOMPARE(got[1], 0.0);
    }

    /// The construction example's product: every factor gets the fitness, the divisor minus it.
    void constructionProduct()
    {
        FitnessBreakdown b = breakdownOf(u"MAXIMAL_RUNTIME / ACTUAL_RUNTIME * 100 * NR_OF_BLOCKS_DROPPED"_qs);
        QCOMPARE(b.kind(), FitnessBreakdown::Kind::Partial);
        QStringList labels;
        for (const auto& p : b.parts())
            labels << p.label;
        QCOMPARE(labels, (QStringList{u"MAXIMAL_RUNTIME"_qs, u"ACTUAL_RUNTIME"_qs, u"NR_OF_BLOCKS_DROPPED"_qs}));
        std::vector<double> v = values(3, 0, 0, 1);
        v[0] = 900; // MAXIMAL_RUNTIME
        v[1] = 600; // ACTUAL_RUNTIME
        const double f = 900.0 / 600 * 100 * 3; // 450
        const std::vector<double> got = b.evaluate(v);
        // The central difference is exact for the linear factors, within (h/m)² = 10⁻⁸ of it for the divisor.
        QVERIFY(std::abs(got[0] - f) < 1e-9 * f);
        QVERIFY(std::abs(got[1] + f) < 1e-7 * f);
        QVERIFY(std::abs(got[2] - f) < 1e-9 * f);
    }

    /// An individual's terms and metrics are the means over its trials (so the terms still add
    /// up to its fitness, the trials' mean); a trial without them leaves them unknown.
    void combinedOverTrials()
    {
        std::vector<Evaluation> trials(2);
        trials[0].fitness = 10;
        trials[0].terms = {12, -2};
        trials[0].metrics = {1, 2};
        trials[1].fitness = 20;
        trials[1].terms = {25, -5};
        trials[1].metrics = {3, 4};
        const Evaluation c = combineTrials(trials);
        QCOMPARE(c.fitness, 15.0);
        QCOMPARE(c.terms, (std::vector<double>{18.5, -3.5}));
        QCOMPARE(c.terms[0] + c.terms[1], c.fitness);
        QCOMPARE(c.metrics, (std::vector<double>{2, 3}));
        trials[1].terms.clear();
        QVERIFY(combineTrials(trials).terms.empty());
    }
};

QTEST_GUILESS_MAIN(TestFitnessBreakdown)
#include "tst_fitnessbreakdown.moc"
