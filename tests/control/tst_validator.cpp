#include "core/control/custombehaviour.h"
#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/control/validator.h"
#include "core/formats/behaviourdocument.h"
#include "core/formats/varfile.h"

#include <QFile>
#include <QTest>

using namespace bebal;

namespace {

/// A document whose behaviours start on line 4, each element on its own line, indented
/// 4 spaces (Behaviour), 6 (Conditions/Calls), 8 (Condition/Call), 10 (Constraint/Argument).
QString wrap(const QString& behaviours, const QString& robots = QStringLiteral(R"(<Robot name="r1" host="localhost" port="6665"/>)"))
{
    return QStringLiteral("<bbl>\n  <Robots>%1</Robots>\n  <Behaviours>\n").arg(robots) + behaviours + QStringLiteral("  </Behaviours>\n</bbl>\n");
}

QStringList diagnose(const QString& xml, const QString& vars = QStringLiteral("VAR_MIN 1\nVAR_SPEED 0.5\n"),
                     const Validator::Options& options = {})
{
    auto doc = BehaviourDocument::parse(xml, u"t.xml"_qs);
    if (!doc) {
        QStringList out;
        for (const Diagnostic& d : doc.error())
            out << u"PARSE: "_qs + d.toString();
        return out;
    }
    auto v = VarFile::parse(vars, u"t.var"_qs);
    auto registry = Registry::createDefault();
    registry->registerCustomBehaviour(u"approach_block"_qs, u"test"_qs, {}, [] { return std::unique_ptr<CustomBehaviour>(); });
    QStringList out;
    for (const Diagnostic& d : Validator(registry, options).check(*doc, &*v))
        out << d.toString();
    return out;
}

const QString kSonar = QStringLiteral(
    "    <Behaviour name=\"near\">\n"
    "      <Conditions>\n"
    "        <Condition type=\"sonar\">\n"
    "          <Constraint value=\"%1\"/>\n"
    "          <Constraint value=\"%2\"/>\n"
    "          <Constraint value=\"%3\"/>\n"
    "        </Condition>\n"
    "      </Conditions>\n"
    "      <Calls>\n"
    "        <Call behaviour=\"%4\">\n"
    "          <Argument value=\"%5\"/>\n"
    "          <Argument value=\"%6\"/>\n"
    "        </Call>\n"
    "      </Calls>\n"
    "    </Behaviour>\n");

QString sonar(const char* a, const char* b, const char* c, const char* call = "move", const char* x = "VAR_SPEED", const char* y = "10")
{
    return kSonar.arg(QLatin1String(a), QLatin1String(b), QLatin1String(c), QLatin1String(call), QLatin1String(x), QLatin1String(y));
}

QString simple(const char* name, const QString& inner)
{
    return QStringLiteral("    <Behaviour name=\"%1\">\n").arg(QLatin1String(name)) + inner + QStringLiteral("    </Behaviour>\n");
}

} // namespace

class TestValidator : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void thesisAvoidExampleIsValid()
    {
        auto doc = BehaviourDocument::load(QStringLiteral(BEBAL_SOURCE_DIR "/examples/avoid/avoid.xml"));
        QVERIFY(doc);
        auto vars = VarFile::load(QStringLiteral(BEBAL_SOURCE_DIR "/examples/avoid/avoid.var"));
        QVERIFY(vars);
        Diagnostics warnings;
        auto program = Validator(Registry::createDefault()).compile(*doc, &*vars, &warnings);
        QVERIFY(program);
        QVERIFY(warnings.isEmpty());
        QCOMPARE((*program)->candidates, (std::vector<int>{0, 1, 2}));
        QCOMPARE((*program)->robots.front().port, 6665);
        const CompiledCondition& c = (*program)->behaviours[0].conditions[0];
        QCOMPARE(c.sensor->name, u"sonar"_qs);
        QCOMPARE(c.args[0].literal, 7.0); // SONAR_DIRECTION_NW
        QCOMPARE(c.args[2].variable, 0);  // VAR_AVOID_SONAR_MIN
    }

    void errors_data()
    {
        QTest::addColumn<QString>("xml");
        QTest::addColumn<QStringList>("expected");
        QTest::newRow("unknown variable") << wrap(sonar("SONAR_DIRECTION_NW", "SONAR_MIN_RANGE_SMALLER_THAN", "VAR_MNI"))
            << QStringList{u"t.xml:9:11: unknown symbol 'VAR_MNI' (did you mean 'VAR_MIN'?)"_qs};
        QTest::newRow("unknown symbol, no hint") << wrap(sonar("SONAR_DIRECTION_NW", "SONAR_MIN_RANGE_SMALLER_THAN", "FOO_BAR_BAZ_QUUX"))
            << QStringList{u"t.xml:9:11: unknown symbol 'FOO_BAR_BAZ_QUUX'"_qs};
        QTest::newRow("misspelt constant") << wrap(sonar("SONAR_DIRECTION_NWW", "SONAR_MIN_RANGE_SMALLER_THAN", "1"))
            << QStringList{u"t.xml:7:11: unknown symbol 'SONAR_DIRECTION_NWW' (did you mean 'SONAR_DIRECTION_NW'?)"_qs};
        QTest::newRow("constant of the wrong group") << wrap(sonar("LASER_DIRECTION_FRONT", "SONAR_MIN_RANGE_SMALLER_THAN", "1"))
            << QStringList{u"t.xml:7:11: 'LASER_DIRECTION_FRONT' is not a SONAR_DIRECTION_* constant (the direction argument) (did you mean 'SONAR_DIRECTION_FRONT'?)"_qs};
        QTest::newRow("number that is no direction") << wrap(sonar("12", "SONAR_MIN_RANGE_SMALLER_THAN", "1"))
            << QStringList{u"t.xml:7:11: the direction argument 12 does not stand for a constant: use one of SONAR_DIRECTION_FRONT (0), "
                           "SONAR_DIRECTION_NE (1), SONAR_DIRECTION_E (2), SONAR_DIRECTION_SE (3), SONAR_DIRECTION_BACK (4), "
                           "SONAR_DIRECTION_SW (5), SONAR_DIRECTION_W (6), SONAR_DIRECTION_NW (7), SONAR_DIRECTION_ALL (8)"_qs};
        QTest::newRow("fraction that is no comparison") << wrap(sonar("7", "0.5", "1"))
            << QStringList{u"t.xml:8:11: the comparison argument 0.5 does not stand for a constant: use one of "
                           "SONAR_MIN_RANGE_SMALLER_THAN (0), SONAR_MIN_RANGE_GREATER_THAN (1)"_qs};
        QTest::newRow("variable where a constant belongs") << wrap(sonar("VAR_MIN", "SONAR_MIN_RANGE_SMALLER_THAN", "1"))
            << QStringList{u"t.xml:7:11: the direction argument must be a constant or its number, not the variable 'VAR_MIN': use one of "
                           "SONAR_DIRECTION_FRONT (0), SONAR_DIRECTION_NE (1), SONAR_DIRECTION_E (2), SONAR_DIRECTION_SE (3), "
                           "SONAR_DIRECTION_BACK (4), SONAR_DIRECTION_SW (5), SONAR_DIRECTION_W (6), SONAR_DIRECTION_NW (7), SONAR_DIRECTION_ALL (8)"_qs};
        QTest::newRow("gripper command that is no command") << wrap(simple("g", u"      <Conditions>\n        <Condition type=\"motor\">\n          <Constraint value=\"0\"/>\n        </Condition>\n      </Conditions>\n      <Calls>\n        <Call behaviour=\"gripper\">\n          <Argument value=\"2\"/>\n        </Call>\n      </Calls>\n"_qs))
            << QStringList{u"t.xml:12:11: the command argument 2 does not stand for a constant: use one of GRIPPER_OPEN (1), GRIPPER_CLOSE (0)"_qs};
        QTest::newRow("laser comparison out of range") << wrap(simple("l", u"      <Conditions>\n        <Condition type=\"laser\">\n          <Constraint value=\"3\"/>\n          <Constraint value=\"4\"/>\n          <Constraint value=\"1\"/>\n        </Condition>\n      </Conditions>\n"_qs))
            << QStringList{u"t.xml:8:11: the comparison argument 4 does not stand for a constant: use one of LASER_MIN_RANGE_SMALLER_THAN (0), "
                           "LASER_MIN_RANGE_GREATER_THAN (1), LASER_ROBOT_MIN_RANGE_SMALLER_THAN (2), LASER_ROBOT_MIN_RANGE_GREATER_THAN (3)"_qs};
        QTest::newRow("constant where a number belongs") << wrap(sonar("SONAR_DIRECTION_NW", "SONAR_MIN_RANGE_SMALLER_THAN", "COLOR_RED"))
            << QStringList{u"t.xml:9:11: the range argument must be a number or a variable, not the constant 'COLOR_RED'"_qs};
        QTest::newRow("unknown sensor") << wrap(simple("s", u"      <Conditions>\n        <Condition type=\"sonr\"/>\n      </Conditions>\n"_qs))
            << QStringList{u"t.xml:6:9: unknown sensor 'sonr' (did you mean 'sonar'?)"_qs};
        QTest::newRow("wrong constraint count") << wrap(simple("s", u"      <Conditions>\n        <Condition type=\"sonar\">\n          <Constraint value=\"SONAR_DIRECTION_NW\"/>\n        </Condition>\n      </Conditions>\n"_qs))
            << QStringList{u"t.xml:6:9: sensor 'sonar' takes 3 constraints [direction, comparison, range], got 1"_qs};
        QTest::newRow("blob takes 0, 1 or 3") << wrap(simple("s", u"      <Conditions>\n        <Condition type=\"blob\">\n          <Constraint value=\"COLOR_RED\"/>\n          <Constraint value=\"BLOB_MIN_RANGE_SMALLER_THAN\"/>\n        </Condition>\n      </Conditions>\n"_qs))
            << QStringList{u"t.xml:6:9: sensor 'blob' takes 0, 1 or 3 constraints [] or [colour] or [colour, comparison, range] or [colour, relation, other colour], got 2"_qs};
        QTest::newRow("unknown behaviour") << wrap(sonar("SONAR_DIRECTION_NW", "SONAR_MIN_RANGE_SMALLER_THAN", "1", "mvoe"))
            << QStringList{u"t.xml:13:9: unknown behaviour 'mvoe' (did you mean 'move'?)"_qs};
        QTest::newRow("wrong argument count") << wrap(simple("s", u"      <Conditions>\n        <Condition type=\"motor\">\n          <Constraint value=\"MOTOR_STALLED\"/>\n        </Condition>\n      </Conditions>\n      <Calls>\n        <Call behaviour=\"move\">\n          <Argument value=\"1\"/>\n        </Call>\n      </Calls>\n"_qs))
            << QStringList{u"t.xml:11:9: 'move' takes 2 arguments (speed, turn), got 1"_qs};
        QTest::newRow("duplicate behaviour") << wrap(simple("a", u"      <Calls/>\n"_qs) + simple("a", u"      <Calls/>\n"_qs))
            << QStringList{u"t.xml:7:5: duplicate behaviour 'a' (first defined on line 4)"_qs,
                           u"t.xml:4:5: warning: no behaviour has conditions: the robot will never act"_qs,
                           u"t.xml:4:5: warning: behaviour 'a' has no conditions and is never called"_qs,
                           u"t.xml:7:5: warning: behaviour 'a' has no conditions and is never called"_qs};
        QTest::newRow("built-in name taken") << wrap(simple("move", u"      <Conditions>\n        <Condition type=\"motor\">\n          <Constraint value=\"MOTOR_STALLED\"/>\n        </Condition>\n      </Conditions>\n"_qs))
            << QStringList{u"t.xml:4:5: behaviour name 'move' is taken by a built-in behaviour; choose another name"_qs};
        QTest::newRow("call cycle") << wrap(sonar("SONAR_DIRECTION_NW", "SONAR_MIN_RANGE_SMALLER_THAN", "1", "a").replace(u"          <Argument value=\"VAR_SPEED\"/>\n          <Argument value=\"10\"/>\n"_qs, QString())
                                            + simple("a", u"      <Calls>\n        <Call behaviour=\"b\"/>\n      </Calls>\n"_qs)
                                            + simple("b", u"      <Calls>\n        <Call behaviour=\"a\"/>\n      </Calls>\n"_qs))
            << QStringList{u"t.xml:24:9: call cycle: a → b → a"_qs};
        QTest::newRow("procedure with arguments") << wrap(sonar("SONAR_DIRECTION_NW", "SONAR_MIN_RANGE_SMALLER_THAN", "1", "p")
                                                          + simple("p", u"      <Calls>\n        <Call behaviour=\"stop\"/>\n      </Calls>\n"_qs))
            << QStringList{u"t.xml:13:9: behaviour 'p' takes no arguments, got 2"_qs};
        QTest::newRow("unknown custom behaviour") << wrap(u"    <Behaviour name=\"approach_blok\" type=\"custom\"/>\n"_qs)
            << QStringList{u"t.xml:4:5: no custom behaviour 'approach_blok' is registered (did you mean 'approach_block'?)"_qs,
                           u"t.xml:4:5: warning: no behaviour has conditions: the robot will never act"_qs,
                           u"t.xml:4:5: warning: behaviour 'approach_blok' has no conditions and is never called"_qs};
        QTest::newRow("unknown type") << wrap(u"    <Behaviour name=\"x\" type=\"costum\"/>\n"_qs)
            << QStringList{u"t.xml:4:5: unknown behaviour type 'costum': the only type is 'custom' (did you mean 'custom'?)"_qs,
                           u"t.xml:4:5: warning: no behaviour has conditions: the robot will never act"_qs,
                           u"t.xml:4:5: warning: behaviour 'x' has no conditions and is never called"_qs};
        QTest::newRow("bad port") << wrap(sonar("SONAR_DIRECTION_NW", "SONAR_MIN_RANGE_SMALLER_THAN", "1"), u"\n    <Robot name=\"r1\" host=\"h\" port=\"66x5\"/>\n  "_qs)
            << QStringList{u"t.xml:3:5: robot 'r1': port '66x5' is not a TCP port (1–65535)"_qs};
        QTest::newRow("bad timeout and max_cycles") << wrap(sonar("SONAR_DIRECTION_NW", "SONAR_MIN_RANGE_SMALLER_THAN", "1"), u"\n    <Robot name=\"r1\" host=\"h\" port=\"1\" timeout=\"-3\" max_cycles=\"1.5\" log_movement=\"ja\"/>\n  "_qs)
            << QStringList{u"t.xml:3:5: robot 'r1': log_movement must be true or false, not 'ja'"_qs,
                           u"t.xml:3:5: robot 'r1': timeout must be a positive number of seconds, not '-3'"_qs,
                           u"t.xml:3:5: robot 'r1': max_cycles must be a whole number ≥ 1, not '1.5'"_qs};
        QTest::newRow("duplicate robot") << wrap(sonar("SONAR_DIRECTION_NW", "SONAR_MIN_RANGE_SMALLER_THAN", "1"), u"\n    <Robot name=\"r1\" host=\"h\" port=\"1\"/>\n    <Robot name=\"r1\" host=\"h\" port=\"2\"/>\n  "_qs)
            << QStringList{u"t.xml:4:5: duplicate robot 'r1' (first declared on line 3)"_qs};
        QTest::newRow("bad zone constant") << wrap(simple("z", u"      <Conditions>\n        <Condition type=\"simulation\">\n          <Constraint value=\"SIM_ROBOT_IN_ZONE\"/>\n          <Constraint value=\"zone1\"/>\n        </Condition>\n      </Conditions>\n"_qs))
            << QStringList{u"t.xml:8:11: the zone argument must be a ZONE_<NAME> constant, not 'zone1'"_qs};
        QTest::newRow("empty value") << wrap(sonar("SONAR_DIRECTION_NW", "SONAR_MIN_RANGE_SMALLER_THAN", ""))
            << QStringList{u"t.xml:9:11: empty value for the range argument"_qs};
    }
    void errors()
    {
        QFETCH(QString, xml);
        QFETCH(QStringList, expected);
        QCOMPARE(diagnose(xml), expected);
    }

    void numbersStandForConstants_data()
    {
        QTest::addColumn<QString>("xml");
        QTest::addColumn<std::vector<double>>("literals");
        // The thesis's own example with numbers: SONAR_DIRECTION_NW = 7, SMALLER_THAN = 0.
        QTest::newRow("sonar") << wrap(sonar("7", "0", "VAR_MIN")) << std::vector<double>{7, 0, 0};
        QTest::newRow("written as 7.0 and 1e0") << wrap(sonar("7.0", "1e0", "2")) << std::vector<double>{7, 1, 2};
        QTest::newRow("laser robots") << wrap(simple("l", u"      <Conditions>\n        <Condition type=\"laser\">\n          <Constraint value=\"3\"/>\n          <Constraint value=\"2\"/>\n          <Constraint value=\"1.5\"/>\n        </Condition>\n      </Conditions>\n"_qs))
            << std::vector<double>{3, 2, 1.5};
        QTest::newRow("blob not near") << wrap(simple("b", u"      <Conditions>\n        <Condition type=\"blob\">\n          <Constraint value=\"0x00FF00\"/>\n          <Constraint value=\"2\"/>\n          <Constraint value=\"COLOR_RED\"/>\n        </Condition>\n      </Conditions>\n"_qs))
            << std::vector<double>{65280, 2, double(0xFF0000)};
        QTest::newRow("blob range") << wrap(simple("b", u"      <Conditions>\n        <Condition type=\"blob\">\n          <Constraint value=\"0x00FF00\"/>\n          <Constraint value=\"1\"/>\n          <Constraint value=\"2\"/>\n        </Condition>\n      </Conditions>\n"_qs))
            << std::vector<double>{65280, 1, 2};
        QTest::newRow("gripper state") << wrap(simple("g", u"      <Conditions>\n        <Condition type=\"gripper\">\n          <Constraint value=\"4\"/>\n        </Condition>\n      </Conditions>\n"_qs))
            << std::vector<double>{4};
        QTest::newRow("simulation time") << wrap(simple("t", u"      <Conditions>\n        <Condition type=\"simulation\">\n          <Constraint value=\"0\"/>\n          <Constraint value=\"30\"/>\n        </Condition>\n      </Conditions>\n"_qs))
            << std::vector<double>{0, 30};
        QTest::newRow("blob, no constraints") << wrap(simple("b", u"      <Conditions>\n        <Condition type=\"blob\"/>\n      </Conditions>\n"_qs))
            << std::vector<double>{};
    }
    void numbersStandForConstants()
    {
        QFETCH(QString, xml);
        QFETCH(std::vector<double>, literals);
        auto doc = BehaviourDocument::parse(xml, u"t.xml"_qs);
        QVERIFY(doc);
        auto vars = VarFile::parse(u"VAR_MIN 1\nVAR_SPEED 0.5\n"_qs, u"t.var"_qs);
        Diagnostics warnings;
        auto program = Validator(Registry::createDefault()).compile(*doc, &*vars, &warnings);
        QVERIFY(program);
        QCOMPARE(warnings, Diagnostics{});
        std::vector<double> got;
        for (const Operand& op : (*program)->behaviours[0].conditions[0].args)
            got.push_back(op.variable >= 0 ? op.variable : op.literal);
        QCOMPARE(got, literals);
    }
    void gripperCommandAsANumber()
    {
        const QString xml = wrap(simple("g", u"      <Conditions>\n        <Condition type=\"motor\">\n          <Constraint value=\"0\"/>\n        </Condition>\n      </Conditions>\n      <Calls>\n        <Call behaviour=\"gripper\">\n          <Argument value=\"1\"/>\n        </Call>\n      </Calls>\n"_qs));
        QCOMPARE(diagnose(xml), QStringList());
        auto doc = BehaviourDocument::parse(xml, u"t.xml"_qs);
        auto program = Validator(Registry::createDefault()).compile(*doc, nullptr);
        QVERIFY(program);
        QCOMPARE((*program)->behaviours[0].calls[0].args[0].literal, 1.0); // GRIPPER_OPEN
    }
    void zonesAreCheckedAgainstTheWorld()
    {
        const QString xml = wrap(simple("z", u"      <Conditions>\n        <Condition type=\"simulation\">\n          <Constraint value=\"SIM_ROBOT_IN_ZONE\"/>\n          <Constraint value=\"ZONE_BUILD_SIT\"/>\n        </Condition>\n      </Conditions>\n"_qs));
        QCOMPARE(diagnose(xml), QStringList());
        Validator::Options options;
        options.zonesKnown = true;
        options.zones = {u"BUILD_SITE"_qs};
        QCOMPARE(diagnose(xml, {}, options), QStringList{u"t.xml:8:11: unknown zone 'ZONE_BUILD_SIT' (did you mean 'ZONE_BUILD_SITE'?)"_qs});
    }
    void hexColoursAndNumbers()
    {
        double v = 0;
        QVERIFY(Validator::parseNumber(u"0x00FF00"_qs, &v));
        QCOMPARE(v, 65280.0);
        QVERIFY(Validator::parseNumber(u"-1.5e2"_qs, &v));
        QCOMPARE(v, -150.0);
        QVERIFY(!Validator::parseNumber(u"nan"_qs, &v));
        QVERIFY(!Validator::parseNumber(u"inf"_qs, &v));
        QVERIFY(!Validator::parseNumber(u"1,5"_qs, &v));
        QVERIFY(!Validator::parseNumber(u"0xZZ"_qs, &v));
    }
    void withoutVarsTheHintSaysSo()
    {
        auto doc = BehaviourDocument::parse(wrap(sonar("SONAR_DIRECTION_NW", "SONAR_MIN_RANGE_SMALLER_THAN", "VAR_QQQQQQQQQQ", "move", "1", "2")), u"t.xml"_qs);
        QVERIFY(doc);
        const Diagnostics d = Validator(Registry::createDefault()).check(*doc, nullptr);
        QCOMPARE(d.size(), 1);
        QCOMPARE(d.front().toString(), u"t.xml:9:11: unknown symbol 'VAR_QQQQQQQQQQ' (no .var file was given)"_qs);
    }
};

QTEST_GUILESS_MAIN(TestValidator)
#include "tst_validator.moc"
