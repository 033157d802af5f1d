#include "core/control/custombehaviour.h"
#include "core/control/registry.h"

#include <QTest>

using namespace bebal;

class TestRegistry : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void hasTheSixSensors()
    {
        auto r = Registry::createDefault();
        for (const char* name : {"sonar", "laser", "blob", "blobfinder", "gripper", "motor", "simulation"})
            QVERIFY2(r->sensor(QLatin1String(name)), name);
        QCOMPARE(r->sensor(u"blobfinder"_qs), r->sensor(u"blob"_qs));
        QCOMPARE(r->sensor(u"camera"_qs), nullptr);
    }
    void constantsHaveStableValues()
    {
        auto r = Registry::createDefault();
        QCOMPARE(r->constant(u"SONAR_DIRECTION_NW"_qs)->value, 7.0);
        QCOMPARE(r->constant(u"SONAR_DIRECTION_NW"_qs)->group, u"SONAR_DIRECTION"_qs);
        QCOMPARE(r->constant(u"COLOR_GREEN"_qs)->value, 65280.0); // the thesis's green
        QCOMPARE(r->constant(u"COLOR_RED"_qs)->value, double(0xFF0000));
        QCOMPARE(r->constantsOfGroup(u"LASER_DIRECTION"_qs),
                 (QStringList{u"LASER_DIRECTION_FRONT"_qs, u"LASER_DIRECTION_LEFT"_qs, u"LASER_DIRECTION_RIGHT"_qs, u"LASER_DIRECTION_ALL"_qs}));
        QVERIFY(!r->registerConstant({u"COLOR_RED"_qs, 1, u"COLOR"_qs, {}})); // a different value is refused
        QVERIFY(r->registerConstant({u"COLOR_RED"_qs, double(0xFF0000), u"COLOR"_qs, {}}));
    }
    void builtinsHaveArgumentsWithUnits()
    {
        auto r = Registry::createDefault();
        const BehaviourInfo* move = r->behaviour(u"move"_qs);
        QVERIFY(move);
        QCOMPARE(move->args.size(), 2);
        QCOMPARE(move->args[0].unit, u"m/s"_qs);
        QCOMPARE(move->args[1].unit, u"deg/s"_qs);
        QCOMPARE(r->behaviour(u"random_wait"_qs)->args.size(), 2);
        QCOMPARE(r->behaviour(u"stop"_qs)->args.size(), 0);
        QVERIFY(!r->behaviour(u"move"_qs)->custom);
    }
    void customBehavioursRegister()
    {
        struct Nothing : CustomBehaviour {
            Status run(CustomContext&, std::span<const double>) override { return Status::Done; }
        };
        auto r = Registry::createDefault();
        r->registerCustomBehaviour(u"dance"_qs, u"spin around"_qs, {}, [] { return std::make_unique<Nothing>(); });
        QVERIFY(r->behaviour(u"dance"_qs)->custom);
        QVERIFY(r->behaviourNames().contains(u"dance"_qs));
    }
    void describeListsEverything()
    {
        auto r = Registry::createDefault();
        const QString text = r->describe();
        QVERIFY(text.contains(u"sonar — ring of 16 sonars"_qs));
        QVERIFY(text.contains(u"[direction: SONAR_DIRECTION_*, comparison: SONAR_MIN_RANGE_SMALLER_THAN | SONAR_MIN_RANGE_GREATER_THAN, range [m]]"_qs));
        QVERIFY(text.contains(u"SONAR_DIRECTION_FRONT = 0 — minimum over the two front transducers (±10°)"_qs));
        QVERIFY(text.contains(u"move(speed [m/s], turn [deg/s])"_qs));
        QVERIFY(text.contains(u"COLOR_GREEN = 0x00FF00"_qs));
        for (const ConstantInfo& c : r->constants())
            QVERIFY2(text.contains(c.name), qPrintable(c.name));
    }
};

QTEST_GUILESS_MAIN(TestRegistry)
#include "tst_registry.moc"
