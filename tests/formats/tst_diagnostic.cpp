#include "core/formats/diagnostic.h"
#include "core/formats/nearestname.h"

#include <QTest>

using namespace bebal;

class TestDiagnostic : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void formatsPosition()
    {
        QCOMPARE(makeError(u"a.xml"_qs, 12, 7, u"unknown symbol 'X'"_qs).toString(), u"a.xml:12:7: unknown symbol 'X'"_qs);
        QCOMPARE(makeError(u"a.var"_qs, 3, 0, u"bad"_qs).toString(), u"a.var:3: bad"_qs);
        QCOMPARE(makeError(u"a.var"_qs, 0, 0, u"cannot open"_qs).toString(), u"a.var: cannot open"_qs);
        QCOMPARE(makeWarning(u"w.world"_qs, 4, 1, u"unknown property"_qs).toString(), u"w.world:4:1: warning: unknown property"_qs);
    }
    void hasErrorsIgnoresWarnings()
    {
        QVERIFY(!hasErrors({makeWarning(u"f"_qs, 1, 1, u"w"_qs)}));
        QVERIFY(hasErrors({makeWarning(u"f"_qs, 1, 1, u"w"_qs), makeError(u"f"_qs, 1, 1, u"e"_qs)}));
    }
    void editDistance_data()
    {
        QTest::addColumn<QString>("a");
        QTest::addColumn<QString>("b");
        QTest::addColumn<int>("distance");
        QTest::newRow("same") << u"abc"_qs << u"abc"_qs << 0;
        QTest::newRow("case") << u"Sonar"_qs << u"sonar"_qs << 0;
        QTest::newRow("swap") << u"VAR_MNI"_qs << u"VAR_MIN"_qs << 2;
        QTest::newRow("insert") << u"sonr"_qs << u"sonar"_qs << 1;
        QTest::newRow("empty") << QString() << u"abc"_qs << 3;
    }
    void editDistance()
    {
        QFETCH(QString, a);
        QFETCH(QString, b);
        QFETCH(int, distance);
        QCOMPARE(bebal::editDistance(a, b), distance);
    }
    void suggestsOnlyPlausibleNames()
    {
        const QStringList names{u"VAR_AVOID_SONAR_MIN"_qs, u"VAR_WANDER_SPEED"_qs};
        QCOMPARE(nearestName(u"VAR_AVOID_SONAR_MNI"_qs, names), u"VAR_AVOID_SONAR_MIN"_qs);
        QCOMPARE(nearestName(u"COMPLETELY_DIFFERENT"_qs, names), QString());
        QCOMPARE(nearestName(u"var_wander_speed"_qs, names), u"VAR_WANDER_SPEED"_qs);
        QCOMPARE(nearestName(u"VAR_WANDER_SPEED"_qs, names), QString());
        QCOMPARE(didYouMean(u"VAR_WANDER_SPED"_qs, names), u" (did you mean 'VAR_WANDER_SPEED'?)"_qs);
    }
};

QTEST_GUILESS_MAIN(TestDiagnostic)
#include "tst_diagnostic.moc"
