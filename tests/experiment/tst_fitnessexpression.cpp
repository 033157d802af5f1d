#include "core/experiment/fitnessexpression.h"

#include <QTest>

#include <cmath>
#include <thread>
#include <vector>

using namespace bebal;

namespace {

/// The metrics followed by two .var variables, as an experiment binds them.
QStringList names()
{
    return FitnessExpression::metricNames() + QStringList{u"VAR_SPEED"_qs, u"VAR_AVOID_SONAR_MIN"_qs};
}

/// Values in names() order.
std::vector<double> values(double maximalRuntime, double actualRuntime, double dropped)
{
    std::vector<double> v(static_cast<std::size_t>(names().size()), 0.0);
    v[0] = maximalRuntime;
    v[1] = actualRuntime;
    v[2] = actualRuntime;
    v[3] = 4;
    v[4] = dropped;
    v[9] = 0.4;
    v[10] = 0.75;
    return v;
}

/// The message a compile failure gives, as printed (`file:line:column: message`).
QString failure(const QString& expression, int column = 9)
{
    auto e = FitnessExpression::compile(expression, names(), u"c.exp"_qs, 7, column);
    return e ? u"compiled"_qs : e.error().toString();
}

} // namespace

class TestFitnessExpression : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void metricNamesInOrder()
    {
        QCOMPARE(FitnessExpression::metricNames(),
                 (QStringList{u"MAXIMAL_RUNTIME"_qs, u"ACTUAL_RUNTIME"_qs, u"SIM_TIME"_qs, u"NR_OF_ROBOTS"_qs,
                              u"NR_OF_BLOCKS_DROPPED"_qs, u"BLOCKS_HELD"_qs, u"DISTANCE_TRAVELLED"_qs,
                              u"COLLISIONS"_qs, u"GRIPPER_HOLDING"_qs}));
    }
    void thesisConstructionFitness()
    {
        auto f = FitnessExpression::compile(u"MAXIMAL_RUNTIME / ACTUAL_RUNTIME * 100 * NR_OF_BLOCKS_DROPPED"_qs, names());
        QVERIFY(f);
        // 900 s allowed, all blocks in after 600 s: 900 / 600 * 100 * 10.
        QCOMPARE(f->evaluate(values(900, 600, 10)), 1500.0);
        QCOMPARE(f->evaluate(values(900, 900, 3)), 300.0);
        QCOMPARE(f->evaluate(values(900, 450, 0)), 0.0);
        QCOMPARE(f->usedVariables(), (QStringList{u"MAXIMAL_RUNTIME"_qs, u"ACTUAL_RUNTIME"_qs, u"NR_OF_BLOCKS_DROPPED"_qs}));
    }
    void readsVarVariables()
    {
        auto f = FitnessExpression::compile(u"VAR_SPEED * 10 + max(VAR_AVOID_SONAR_MIN, 1) ^ 2"_qs, names());
        QVERIFY(f);
        QCOMPARE(f->evaluate(values(1, 1, 0)), 5.0);
    }
    void abortExpression()
    {
        auto a = FitnessExpression::compile(u"NR_OF_BLOCKS_DROPPED >= 10"_qs, names());
        QVERIFY(a);
        QVERIFY(!a->holds(values(900, 100, 9)));
        QVERIFY(a->holds(values(900, 100, 10)));
        QVERIFY(a->holds(values(900, 100, 11)));
        auto b = FitnessExpression::compile(u"NR_OF_BLOCKS_DROPPED >= 10 || (SIM_TIME > 600 && NR_OF_ROBOTS == 4)"_qs, names());
        QVERIFY(b);
        QVERIFY(b->holds(values(900, 601, 2)));
        QVERIFY(!b->holds(values(900, 599, 2)));
    }
    void divisionByZeroIsNotAnError()
    {
        auto f = FitnessExpression::compile(u"MAXIMAL_RUNTIME / ACTUAL_RUNTIME"_qs, names());
        QVERIFY(f);
        QVERIFY(std::isinf(f->evaluate(values(900, 0, 0))));
        auto g = FitnessExpression::compile(u"ACTUAL_RUNTIME / ACTUAL_RUNTIME"_qs, names());
        QVERIFY(std::isnan(g->evaluate(values(900, 0, 0))));
        QVERIFY(!g->holds(values(900, 0, 0))); // NaN never aborts
    }
    void syntaxErrorsPointIntoTheLine()
    {
        // The expression starts at column 9 of line 7 (after "FITNESS ").
        QCOMPARE(failure(u"SIM_TIME +* 2"_qs), u"c.exp:7:19: unexpected operator '*'"_qs);
        QCOMPARE(failure(u"SIM_TIME + "_qs), u"c.exp:7:19: unexpected end of expression"_qs);
        QCOMPARE(failure(u"(SIM_TIME + 2"_qs), u"c.exp:7:9: missing ')' for this '('"_qs);
        QCOMPARE(failure(u"SIM_TIME * ((2 + 1)"_qs), u"c.exp:7:20: missing ')' for this '('"_qs);
        QCOMPARE(failure(u"SIM_TIME + 2)"_qs), u"c.exp:7:21: unexpected ')'"_qs);
        QCOMPARE(failure(u"SIM_TIME 2"_qs), u"c.exp:7:18: unexpected number '2' (an operator is missing before it)"_qs);
        QCOMPARE(failure(u"SIM_TIME COLLISIONS"_qs),
                 u"c.exp:7:18: unexpected variable 'COLLISIONS' (an operator is missing before it)"_qs);
        QCOMPARE(failure(u"SIM_TIME $ 2"_qs), u"c.exp:7:18: unexpected character '$'"_qs);
        QCOMPARE(failure(u"!SIM_TIME"_qs), u"c.exp:7:9: unexpected character '!' (write 'x == 0' to negate)"_qs);
        QCOMPARE(failure(u"sin(SIM_TIME, 2)"_qs), u"c.exp:7:9: too many arguments for function 'sin'"_qs);
        QCOMPARE(failure(u"SIM_TIME > 3 ? 1"_qs), u"c.exp:7:22: '?' without ':' (write 'condition ? a : b')"_qs);
        QCOMPARE(failure(u"SIM_TIME, COLLISIONS"_qs),
                 u"c.exp:7:17: unexpected ',' outside a function call (an expression has one value)"_qs);
        QCOMPARE(failure(u"COLLISIONS = 0"_qs), u"c.exp:7:20: '=' assigns a value; write '==' to compare"_qs);
        QCOMPARE(failure(u"   "_qs), u"c.exp:7:9: empty expression"_qs);
        QCOMPARE(failure(u"\"text\""_qs), u"c.exp:7:9: strings are not allowed in expressions"_qs);
    }
    void unknownNamesGetHints()
    {
        QCOMPARE(failure(u"MAXIMAL_RUNTIME / ACTUAL_RUNTME"_qs),
                 u"c.exp:7:27: unknown variable 'ACTUAL_RUNTME' (did you mean 'ACTUAL_RUNTIME'?)"_qs);
        QCOMPARE(failure(u"10 * VAR_SPEDD"_qs), u"c.exp:7:14: unknown variable 'VAR_SPEDD' (did you mean 'VAR_SPEED'?)"_qs);
        QCOMPARE(failure(u"sim_time"_qs), u"c.exp:7:9: unknown variable 'sim_time' (did you mean 'SIM_TIME'?)"_qs);
        QCOMPARE(failure(u"SIM_TIME + FOO"_qs), u"c.exp:7:20: unknown variable 'FOO'"_qs);
        QCOMPARE(failure(u"SIM_TIME > 1 and COLLISIONS < 3"_qs), u"c.exp:7:22: unknown variable 'and' (write '&&')"_qs);
        QCOMPARE(failure(u"sqr(SIM_TIME)"_qs), u"c.exp:7:9: unknown function 'sqr' (did you mean 'sqrt'?)"_qs);
        // Columns count characters, not UTF-8 bytes.
        QCOMPARE(failure(u"\u00e9 + x"_qs, 1), u"c.exp:7:1: unexpected character '\u00e9'"_qs);
        QCOMPARE(failure(u"SIM_TIME + (\u00e9)"_qs, 1), u"c.exp:7:13: unexpected character '\u00e9'"_qs);
        QCOMPARE(failure(u"(\u00e9)"_qs, 1), u"c.exp:7:2: unexpected character '\u00e9'"_qs);
    }
    void duplicateNamesAreRefused()
    {
        auto e = FitnessExpression::compile(u"SIM_TIME"_qs, FitnessExpression::metricNames() + QStringList{u"SIM_TIME"_qs},
                                            u"c.exp"_qs, 3, 9);
        QVERIFY(!e);
        QCOMPARE(e.error().toString(),
                 u"c.exp:3:9: name 'SIM_TIME' is defined twice (a .var variable may not reuse a metric name)"_qs);
    }
    void clonesAreIndependent()
    {
        auto f = FitnessExpression::compile(u"NR_OF_BLOCKS_DROPPED * 2 + VAR_SPEED"_qs, names());
        QVERIFY(f);
        FitnessExpression g = f->clone();
        QCOMPARE(g.expression(), f->expression());
        QCOMPARE(g.variableNames(), names());
        std::vector<double> results(8);
        std::vector<std::thread> threads;
        std::vector<FitnessExpression> copies;
        for (int i = 0; i < 8; ++i)
            copies.push_back(f->clone());
        for (int i = 0; i < 8; ++i) {
            threads.emplace_back([&, i] {
                double last = 0;
                for (int k = 0; k < 2000; ++k)
                    last = copies[static_cast<std::size_t>(i)].evaluate(values(1, 1, i));
                results[static_cast<std::size_t>(i)] = last;
            });
        }
        for (auto& t : threads)
            t.join();
        for (int i = 0; i < 8; ++i)
            QCOMPARE(results[static_cast<std::size_t>(i)], i * 2 + 0.4);
        // A moved-from-and-into instance keeps evaluating: its buffer moved with it.
        FitnessExpression moved = std::move(g);
        QCOMPARE(moved.evaluate(values(1, 1, 5)), 10.4);
    }
};

QTEST_GUILESS_MAIN(TestFitnessExpression)
#include "tst_fitnessexpression.moc"
