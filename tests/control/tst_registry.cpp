#include "core/control/custombehaviour.h"
#include "core/control/registry.h"
#include "core/control/registrymarkdown.h"

#include <QFile>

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
    void sensorsAndBehavioursNameTheDevicesTheyNeed()
    {
        auto r = Registry::createDefault();
        QCOMPARE(r->sensor(u"sonar"_qs)->devices, Devices(Device::Sonar));
        QCOMPARE(r->sensor(u"laser"_qs)->devices, Devices(Device::Laser));
        QCOMPARE(r->sensor(u"blobfinder"_qs)->devices, Devices(Device::Camera));
        QCOMPARE(r->sensor(u"gripper"_qs)->devices, Devices(Device::Gripper));
        QCOMPARE(r->sensor(u"motor"_qs)->devices, Devices());
        QCOMPARE(r->sensor(u"simulation"_qs)->devices, Devices());
        QCOMPARE(r->behaviour(u"gripper"_qs)->devices, Devices(Device::Gripper));
        QCOMPARE(r->behaviour(u"move"_qs)->devices, Devices());
        QCOMPARE(r->behaviour(u"approach_block"_qs)->devices, Devices(Device::Camera));
        QCOMPARE(r->behaviour(u"approach_free_block"_qs)->devices, Devices(Device::Camera));
        QCOMPARE(deviceNames(Device::Gripper | Device::Sonar), (QStringList{u"sonar"_qs, u"gripper"_qs}));

        struct Nothing : CustomBehaviour {
            Status run(CustomContext&, std::span<const double>) override { return Status::Done; }
        };
        r->registerCustomBehaviour(u"fetch"_qs, u"carry a block home"_qs, {}, [] { return std::make_unique<Nothing>(); },
                                   Device::Camera | Device::Gripper);
        QCOMPARE(r->behaviour(u"fetch"_qs)->devices, Device::Camera | Device::Gripper);
        QVERIFY(r->describe().contains(u"  fetch() [custom] — carry a block home (needs: camera, gripper)\n"_qs));
    }
    void numbersFindTheirConstant()
    {
        auto r = Registry::createDefault();
        QCOMPARE(r->constantOfGroup(u"SONAR_DIRECTION"_qs, 7)->name, u"SONAR_DIRECTION_NW"_qs);
        QCOMPARE(r->constantOfGroup(u"GRIPPER_COMMAND"_qs, 1)->name, u"GRIPPER_OPEN"_qs);
        QCOMPARE(r->constantOfGroup(u"GRIPPER_COMMAND"_qs, 0)->name, u"GRIPPER_CLOSE"_qs);
        QCOMPARE(r->constantOfGroup(u"BLOB_NEAR"_qs, 2)->name, u"BLOB_NOT_NEAR_COLOR"_qs);
        QCOMPARE(r->constantOfGroup(u"SONAR_DIRECTION"_qs, 9), nullptr);
        QCOMPARE(r->constantOfGroup(u"SONAR_DIRECTION"_qs, 6.5), nullptr);
        QCOMPARE(r->constantOfGroup(u"NO_SUCH_GROUP"_qs, 0), nullptr);
        QCOMPARE(r->describeGroup(u"GRIPPER_COMMAND"_qs), u"GRIPPER_OPEN (1), GRIPPER_CLOSE (0)"_qs);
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
        QVERIFY(text.contains(u"\n  laser — SICK-like laser scanner, 180°, 181 samples, 0–8 m; robots are bright returns (needs: laser)\n"_qs));
        QVERIFY(text.contains(u"\n  motor — the differential drive\n"_qs));
        QVERIFY(text.contains(u"gripper(command: GRIPPER_OPEN | GRIPPER_CLOSE) — open or close the gripper (needs: gripper)\n"_qs));
        // The blob entry: 0/1/3 constraints, and the unit of its ranges.
        QVERIFY(text.contains(u"\n  blob (alias blobfinder) — colour camera (Stage blobfinder), 60° field of view, 80×60 px, sees 0–8 m, "
                              "occluded by walls and objects; blob ranges are metres from the camera to the blob's nearest visible point (needs: camera)\n"
                              "      [] — sees a blob of any colour (thesis BlobSensor::eval with 0 arguments)\n"
                              "      [colour: colour] — sees a blob of the colour\n"
                              "      [colour: colour, comparison: BLOB_MIN_RANGE_SMALLER_THAN | BLOB_MIN_RANGE_GREATER_THAN, range [m]] — "
                              "the nearest blob of the colour compared with a threshold\n"_qs));
        QVERIFY(text.contains(u"      [query: SIM_ROBOT_IN_ZONE, zone: ZONE_<NAME>] — the robot is inside a zone\n"_qs));
        QVERIFY(text.contains(u"Constants (an argument that takes a constant also takes its number, e.g. 7 for SONAR_DIRECTION_NW):\n"_qs));
        for (const ConstantInfo& c : r->constants())
            QVERIFY2(text.contains(c.name), qPrintable(c.name));
    }
    void docsTablesAreWhatTheRegistryPrints()
    {
        // docs/behaviours.md pastes `bebal validate --list --markdown` between the markers.
        QFile f(QStringLiteral(BEBAL_SOURCE_DIR "/docs/behaviours.md"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(f.readAll());
        const QString begin = u"<!-- registry:begin -->\n"_qs;
        const qsizetype from = text.indexOf(begin);
        const qsizetype to = text.indexOf(u"<!-- registry:end -->"_qs);
        QVERIFY(from >= 0 && to > from);
        const QString pasted = text.mid(from + begin.size(), to - from - begin.size());
        const QString printed = registryMarkdown(*Registry::createDefault());
        QVERIFY2(pasted == printed, "docs/behaviours.md is out of date: paste `bebal validate --list --markdown` between its registry markers");
    }
    void markdownEscapesAndListsEachForm()
    {
        auto r = Registry::createDefault();
        SensorInfo s;
        s.name = u"pipe"_qs;
        s.description = u"a | b"_qs;
        s.forms = {{{}, u"x | y"_qs}};
        r->registerSensor(s);
        const QString text = registryMarkdown(*r);
        QVERIFY(text.contains(u"| `pipe` | — | none | 0 | x \\| y |\n"_qs));
        QVERIFY(text.contains(u"| `blob` (alias `blobfinder`) | camera | none | 0 | sees a blob of any colour (thesis BlobSensor::eval with 0 arguments) |\n"_qs));
        QVERIFY(text.contains(u"| `SONAR_DIRECTION_NW` | 7 | `SONAR_DIRECTION` | minimum over front-left (30°, 50°) |\n"_qs));
        QVERIFY(text.contains(u"| `approach_block` | custom | camera | none |"_qs));
    }
};

QTEST_GUILESS_MAIN(TestRegistry)
#include "tst_registry.moc"
