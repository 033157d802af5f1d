// The device check (core/experiment/devicecheck): a condition, call or custom behaviour that needs
// a device some controlled robot lacks is an error at its position, through loadRun() and
// compileSetup() as `bebal run`, `evolve` and the studio load documents.

#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/control/custombehaviour.h"
#include "core/experiment/devicecheck.h"
#include "core/experiment/setup.h"
#include "core/formats/behaviourdocument.h"
#include "core/sim/scene.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace bebal;

namespace {

/// Three robots: sonar only, laser + camera + gripper, and nothing at all (the drive only).
const char* kWorld = R"(size [ 10 10 ]
interval_sim 100
position
(
  name "sonarbot"
  pose [ -2 0 0 0 ]
  size [ 0.4 0.4 0.2 ]
  ranger( sensor( range [ 0 5 ] fov 15 samples 1 ) )
)
position
(
  name "fullbot"
  pose [ 2 0 0 0 ]
  size [ 0.4 0.4 0.2 ]
  ranger( sensor( range [ 0 8 ] fov 180 samples 181 ) )
  blobfinder( range 8 fov 60 image [ 80 60 ] )
  gripper( size [ 0.2 0.3 0.1 ] )
)
position
(
  name "bare"
  pose [ 0 3 0 0 ]
  size [ 0.4 0.4 0.2 ]
)
)";

/// Line 14, column 9 is the laser condition (as in the issue's `avoid.xml:14:9`).
const char* kLaserOnSonar = R"(<?xml version="1.0" encoding="UTF-8"?>
<bbl>
  <Robots>
    <Robot name="sonarbot" host="localhost" port="6665"/>
  </Robots>
  <Behaviours>
    <Behaviour name="wander">
      <Conditions>
        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_FRONT"/>
          <Constraint value="SONAR_MIN_RANGE_GREATER_THAN"/>
          <Constraint value="1"/>
        </Condition>
        <Condition type="laser">
          <Constraint value="LASER_DIRECTION_FRONT"/>
          <Constraint value="LASER_MIN_RANGE_GREATER_THAN"/>
          <Constraint value="1"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move">
          <Argument value="0.5"/>
          <Argument value="0"/>
        </Call>
      </Calls>
    </Behaviour>
  </Behaviours>
</bbl>
)";

/// Every kind of use, one per line from line 7 on (ROBOTS is replaced by the robots, on one line).
const char* kEveryUse = R"(<?xml version="1.0" encoding="UTF-8"?>
<bbl>
  <Robots>
    ROBOTS
  </Robots>
  <Behaviours>
    <Behaviour name="approach_free_block" type="custom"><Argument value="COLOR_RED"/><Argument value="COLOR_YELLOW"/><Conditions>
      <Condition type="blob"/>
      <Condition type="gripper" negate="true"><Constraint value="GRIPPER_HOLDING_OBJECT"/></Condition>
    </Conditions></Behaviour>
    <Behaviour name="grab"><Conditions>
      <Condition type="motor"><Constraint value="MOTOR_STALLED"/></Condition>
      <Condition type="simulation"><Constraint value="SIM_TIME_GREATER_THAN"/><Constraint value="5"/></Condition>
    </Conditions><Calls>
      <Call behaviour="gripper"><Argument value="1"/></Call>
      <Call behaviour="approach_block"/>
      <Call behaviour="approach_free_block"/>
      <Call behaviour="turn"/>
    </Calls></Behaviour>
    <Behaviour name="turn"><Calls>
      <Call behaviour="move"><Argument value="0"/><Argument value="30"/></Call>
    </Calls></Behaviour>
  </Behaviours>
</bbl>
)";

QString robots(const QStringList& names)
{
    QString out;
    int port = 6665;
    for (const QString& n : names)
        out += QStringLiteral("<Robot name=\"%1\" host=\"localhost\" port=\"%2\"/>").arg(n).arg(port++);
    return out;
}

QString everyUse(const QStringList& names)
{
    QString xml = QString::fromUtf8(kEveryUse);
    return xml.replace(QStringLiteral("ROBOTS"), robots(names));
}

QStringList strings(const Diagnostics& diagnostics)
{
    QStringList out;
    for (const Diagnostic& d : diagnostics)
        out << d.toString();
    return out;
}

} // namespace

class TestDeviceCheck : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;

    QString write(const QString& name, const QString& text)
    {
        const QString path = m_dir.filePath(name);
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
            qFatal("cannot write %s", qPrintable(path));
        f.write(text.toUtf8());
        return path;
    }

    std::expected<LoadedRun, Diagnostics> load(const QString& xml)
    {
        RunFiles files;
        files.world = write(QStringLiteral("devices.world"), QString::fromUtf8(kWorld));
        files.behaviours = write(QStringLiteral("avoid.xml"), xml);
        return loadRun(files, Registry::createDefault());
    }

private Q_SLOTS:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void theWorldHasTheDevicesItDescribes()
    {
        auto run = load(everyUse({u"fullbot"_qs}));
        QVERIFY2(run, run ? "" : qPrintable(strings(run.error()).join(u'\n')));
        const Scene& scene = *run->binding.scene;
        QCOMPARE(devicesOf(scene.robots[scene.robotIndex(u"sonarbot"_qs)]), Devices(Device::Sonar));
        QCOMPARE(devicesOf(scene.robots[scene.robotIndex(u"fullbot"_qs)]), Device::Laser | Device::Camera | Device::Gripper);
        QCOMPARE(devicesOf(scene.robots[scene.robotIndex(u"bare"_qs)]), Devices());
    }

    void aLaserConditionOnASonarRobotIsAnError()
    {
        auto run = load(QString::fromUtf8(kLaserOnSonar));
        QVERIFY(!run);
        QCOMPARE(strings(run.error()),
                 QStringList{m_dir.filePath(u"avoid.xml"_qs) + u":14:9: sonarbot has no laser: add one to its model, or remove this condition"_qs});
    }

    void everyUseOfAMissingDeviceIsReportedInDocumentOrder()
    {
        auto run = load(everyUse({u"sonarbot"_qs}));
        QVERIFY(!run);
        const QString file = m_dir.filePath(u"avoid.xml"_qs);
        QCOMPARE(strings(run.error()), (QStringList{
            file + u":7:5: sonarbot has no camera (blobfinder): add one to its model, or remove this behaviour"_qs,
            file + u":8:7: sonarbot has no camera (blobfinder): add one to its model, or remove this condition"_qs,
            file + u":9:7: sonarbot has no gripper: add one to its model, or remove this condition"_qs,
            file + u":15:7: sonarbot has no gripper: add one to its model, or remove this call"_qs,
            file + u":16:7: sonarbot has no camera (blobfinder): add one to its model, or remove this call"_qs,
        }));
    }

    void aRobotWithTheDevicesLoads()
    {
        auto run = load(everyUse({u"fullbot"_qs}));
        QVERIFY2(run, run ? "" : qPrintable(strings(run.error()).join(u'\n')));
        QCOMPARE(run->setup->robotOfController.size(), size_t(1));
    }

    void eachErrorNamesEveryRobotThatLacksTheDevice()
    {
        auto run = load(everyUse({u"fullbot"_qs, u"bare"_qs, u"sonarbot"_qs}));
        QVERIFY(!run);
        const QString file = m_dir.filePath(u"avoid.xml"_qs);
        QCOMPARE(strings(run.error()), (QStringList{
            file + u":7:5: bare and sonarbot have no camera (blobfinder): add one to their models, or remove this behaviour"_qs,
            file + u":8:7: bare and sonarbot have no camera (blobfinder): add one to their models, or remove this condition"_qs,
            file + u":9:7: bare and sonarbot have no gripper: add one to their models, or remove this condition"_qs,
            file + u":15:7: bare and sonarbot have no gripper: add one to their models, or remove this call"_qs,
            file + u":16:7: bare and sonarbot have no camera (blobfinder): add one to their models, or remove this call"_qs,
        }));
    }

    void uncontrolledRobotsDoNotCount()
    {
        // sonarbot and bare lack a laser, but the document controls fullbot only.
        QString xml = QString::fromUtf8(kLaserOnSonar).replace(u"name=\"sonarbot\""_qs, u"name=\"fullbot\""_qs);
        xml.replace(u"<Condition type=\"sonar\">"_qs, u"<Condition type=\"laser\">"_qs)
            .replace(u"SONAR_DIRECTION_FRONT"_qs, u"LASER_DIRECTION_FRONT"_qs)
            .replace(u"SONAR_MIN_RANGE_GREATER_THAN"_qs, u"LASER_MIN_RANGE_GREATER_THAN"_qs);
        auto run = load(xml);
        QVERIFY2(run, run ? "" : qPrintable(strings(run.error()).join(u'\n')));
        QCOMPARE(run->warnings.size(), 2); // sonarbot and bare stay uncontrolled
    }

    void compileSetupChecksInMemoryDocuments()
    {
        // The studio compiles its edited document against the loaded world.
        auto run = load(everyUse({u"fullbot"_qs}));
        QVERIFY(run);
        auto doc = BehaviourDocument::parse(QString::fromUtf8(kLaserOnSonar), u"edited.xml"_qs);
        QVERIFY(doc);
        auto setup = compileSetup(*doc, nullptr, run->binding, Registry::createDefault());
        QVERIFY(!setup);
        QCOMPARE(strings(setup.error()), QStringList{u"edited.xml:14:9: sonarbot has no laser: add one to its model, or remove this condition"_qs});
    }

    void longListsOfRobotsAreCounted()
    {
        auto doc = BehaviourDocument::parse(QString::fromUtf8(kLaserOnSonar), u"swarm.xml"_qs);
        QVERIFY(doc);
        const std::vector<ControlledRobot> swarm{{u"position:0"_qs, Device::Sonar}, {u"position:1"_qs, Device::Sonar},
                                                 {u"position:2"_qs, Device::Laser}, {u"position:3"_qs, {}},
                                                 {u"position:4"_qs, Device::Sonar}, {u"position:5"_qs, Device::Sonar}};
        auto registry = Registry::createDefault();
        QCOMPARE(strings(checkDevices(*doc, *registry, swarm)), (QStringList{
            u"swarm.xml:9:9: position:2 and position:3 have no sonar: add one to their models, or remove this condition"_qs,
            u"swarm.xml:14:9: position:0, position:1, position:3 and 2 other robots have no laser: add one to their models, or remove this condition"_qs,
        }));
        QCOMPARE(checkDevices(*doc, *registry, std::span<const ControlledRobot>()), Diagnostics{});
    }

    void pluginsDeclareTheDevicesOfTheirBehaviours()
    {
        struct Lift : CustomBehaviour {
            Status run(CustomContext&, std::span<const double>) override { return Status::Done; }
        };
        auto registry = Registry::createDefault();
        registry->registerCustomBehaviour(u"lift"_qs, u"lifts a block"_qs, {}, [] { return std::make_unique<Lift>(); },
                                          Device::Gripper | Device::Laser);
        SensorInfo thermo;
        thermo.name = u"thermo"_qs;
        thermo.forms = {{{}, u"it is warm"_qs}};
        thermo.devices = Device::Camera;
        thermo.evaluate = [](RobotIO&, std::span<const double>) { return true; };
        registry->registerSensor(thermo);
        auto doc = BehaviourDocument::parse(uR"(<bbl><Robots><Robot name="r" host="h" port="1"/></Robots><Behaviours>
<Behaviour name="b"><Conditions><Condition type="thermo"/></Conditions><Calls><Call behaviour="lift"/></Calls></Behaviour>
</Behaviours></bbl>)"_qs, u"p.xml"_qs);
        QVERIFY(doc);
        QCOMPARE(strings(checkDevices(*doc, *registry, std::vector<ControlledRobot>{{u"r"_qs, Device::Sonar}})), (QStringList{
            u"p.xml:2:33: r has no camera (blobfinder): add one to its model, or remove this condition"_qs,
            u"p.xml:2:79: r has no laser: add one to its model, or remove this call"_qs,
            u"p.xml:2:79: r has no gripper: add one to its model, or remove this call"_qs,
        }));
    }
};

QTEST_GUILESS_MAIN(TestDeviceCheck)
#include "tst_devicecheck.moc"
