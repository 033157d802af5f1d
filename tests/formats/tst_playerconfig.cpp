#include "core/formats/playerconfig.h"

#include <QTest>

using namespace bebal;

namespace {

const QString kFile = u"cfg/t.cfg"_qs;

QString dataPath(const QString& relative)
{
    return QStringLiteral(BEBAL_TEST_DATA "/worlds/") + relative;
}

QStringList messages(const Diagnostics& diagnostics)
{
    QStringList out;
    for (const Diagnostic& d : diagnostics)
        out.append(d.toString());
    return out;
}

QStringList firstMessages(const QString& text)
{
    const auto config = PlayerConfig::parse(text, kFile);
    return config ? QStringList{u"parsed"_qs} : messages(config.error());
}

} // namespace

class TestPlayerConfig : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void mapsPortsToModels()
    {
        const auto config = PlayerConfig::parse(uR"(# two robots
driver
(
  name "stage"
  provides [ "simulation:0" ]
  plugin "stageplugin"
  worldfile "../worlds/arena.world"   # relative to the cfg
)
driver ( name "stage" provides [ "6665:position2d:0" "6665:sonar:0" "6665:laser:0" ] model "robot1" )
driver ( name "stage" provides [ "6666:position2d:0" "6666:sonar:0" ] model "robot2" alwayson 1 )
driver ( name "vfh" provides [ "6665:position2d:1" ] requires [ "6665:position2d:0" "6665:laser:0" ] )
)"_qs, kFile);
        QVERIFY2(config, config ? "" : qPrintable(messages(config.error()).join(u'\n')));
        QVERIFY(config->warnings().isEmpty());
        QCOMPARE(config->worldFile(), u"worlds/arena.world"_qs);
        QCOMPARE(config->worldFileAsWritten(), u"../worlds/arena.world"_qs);
        QCOMPARE(config->fileName(), kFile);
        QCOMPARE(config->modelForPort(6665), u"robot1"_qs);
        QCOMPARE(config->modelForPort(6666), u"robot2"_qs);
        QCOMPARE(config->modelForPort(7000), QString());
        QCOMPARE(config->ports(), (QList<int>{6665, 6666}));

        const auto& drivers = config->drivers();
        QCOMPARE(drivers.size(), 4);
        QCOMPARE(drivers[0].name, u"stage"_qs);
        QCOMPARE(drivers[0].plugin, u"stageplugin"_qs);
        QCOMPARE(drivers[0].line, 2);
        QCOMPARE(drivers[0].column, 1);
        QCOMPARE(drivers[0].provides.first().interface, u"simulation"_qs);
        QCOMPARE(drivers[0].provides.first().port, PlayerConfig::kDefaultPort);
        QCOMPARE(drivers[1].model, u"robot1"_qs);
        QCOMPARE(drivers[1].provides.size(), 3);
        QCOMPARE(drivers[1].provides[1].toString(), u"6665:sonar:0"_qs);
        QCOMPARE(drivers[1].provides[1].line, 9);
        QCOMPARE(drivers[1].provides[1].column, 54);
        QCOMPARE(drivers[2].properties.last().name, u"alwayson"_qs);
        QCOMPARE(drivers[3].model, QString());
        QCOMPARE(drivers[3].requirements.size(), 2);
        QCOMPARE(drivers[3].requirements[1].interface, u"laser"_qs);
    }
    void parsesAddresses_data()
    {
        QTest::addColumn<QString>("address");
        QTest::addColumn<QString>("key");
        QTest::addColumn<QString>("host");
        QTest::addColumn<int>("port");
        QTest::addColumn<QString>("interface");
        QTest::addColumn<int>("index");
        QTest::newRow("short") << u"position2d:0"_qs << QString() << QString() << 6665 << u"position2d"_qs << 0;
        QTest::newRow("port") << u"6666:sonar:2"_qs << QString() << QString() << 6666 << u"sonar"_qs << 2;
        QTest::newRow("host") << u"localhost:6667:laser:1"_qs << QString() << u"localhost"_qs << 6667 << u"laser"_qs << 1;
        QTest::newRow("key") << u"odometry:::position2d:0"_qs << u"odometry"_qs << QString() << 6665 << u"position2d"_qs << 0;
        QTest::newRow("empty port") << u":blobfinder:3"_qs << QString() << QString() << 6665 << u"blobfinder"_qs << 3;
    }
    void parsesAddresses()
    {
        QFETCH(QString, address);
        const auto parsed = PlayerConfig::parseAddress(address);
        QVERIFY2(parsed, parsed ? "" : qPrintable(parsed.error()));
        QTEST(parsed->key, "key");
        QTEST(parsed->host, "host");
        QTEST(parsed->port, "port");
        QTEST(parsed->interface, "interface");
        QTEST(parsed->index, "index");
        QCOMPARE(parsed->text, address);
    }
    void rejectsMalformedAddresses_data()
    {
        QTest::addColumn<QString>("address");
        QTest::addColumn<QString>("message");
        const QString malformed = u"malformed interface address '%1' (expected [key:][host:][port:]interface:index, e.g. \"6665:position2d:0\")"_qs;
        QTest::newRow("no index") << u"position2d"_qs << malformed.arg(u"position2d"_qs);
        QTest::newRow("too many parts") << u"a:b:1:c:0:0"_qs << malformed.arg(u"a:b:1:c:0:0"_qs);
        QTest::newRow("no interface") << u"6665::0"_qs << malformed.arg(u"6665::0"_qs);
        QTest::newRow("digit interface") << u"6665:2d:0"_qs << malformed.arg(u"6665:2d:0"_qs);
        QTest::newRow("bad index") << u"6665:sonar:x"_qs
                                   << u"bad index 'x' in interface address '6665:sonar:x' (expected a whole number from 0)"_qs;
        QTest::newRow("negative index") << u"sonar:-1"_qs
                                        << u"bad index '-1' in interface address 'sonar:-1' (expected a whole number from 0)"_qs;
        QTest::newRow("port too big") << u"99999:sonar:0"_qs
                                      << u"bad port '99999' in interface address '99999:sonar:0' (expected a number from 1 to 65535)"_qs;
        QTest::newRow("port zero") << u"0:sonar:0"_qs
                                   << u"bad port '0' in interface address '0:sonar:0' (expected a number from 1 to 65535)"_qs;
        QTest::newRow("port word") << u"robot:sonar:0"_qs
                                   << u"bad port 'robot' in interface address 'robot:sonar:0' (expected a number from 1 to 65535)"_qs;
    }
    void rejectsMalformedAddresses()
    {
        QFETCH(QString, address);
        QFETCH(QString, message);
        const auto parsed = PlayerConfig::parseAddress(address);
        QVERIFY(!parsed);
        QCOMPARE(parsed.error(), message);
    }
    void reportsErrors_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QStringList>("expected");
        QTest::newRow("no worldfile, simulation driver")
            << u"\n  driver ( name \"stage\" provides [ \"simulation:0\" ] )"_qs
            << QStringList{u"cfg/t.cfg:2:3: no worldfile given (add worldfile \"name.world\" to the stage driver)"_qs};
        QTest::newRow("no worldfile at all") << u"driver ( name \"stage\" provides [ \"position2d:0\" ] model \"r\" )"_qs
                                             << QStringList{u"cfg/t.cfg: no worldfile given (add worldfile \"name.world\" to the stage driver)"_qs};
        QTest::newRow("empty file") << QString()
                                    << QStringList{u"cfg/t.cfg: no worldfile given (add worldfile \"name.world\" to the stage driver)"_qs};
        QTest::newRow("driver without name") << u"driver ( worldfile \"a.world\" )\ndriver ( model \"r\" )"_qs
                                             << QStringList{u"cfg/t.cfg:1:1: driver without a name (add e.g. name \"stage\")"_qs,
                                                            u"cfg/t.cfg:2:1: driver without a name (add e.g. name \"stage\")"_qs};
        QTest::newRow("bad address") << u"driver ( name \"stage\" worldfile \"a.world\" provides [ \"6665:position2d\" ] )"_qs
                                     << QStringList{u"cfg/t.cfg:1:54: malformed interface address '6665:position2d' (expected "
                                                    "[key:][host:][port:]interface:index, e.g. \"6665:position2d:0\")"_qs};
        QTest::newRow("duplicate interface")
            << u"driver ( name \"stage\" worldfile \"a.world\" )\ndriver ( name \"stage\" model \"a\" provides [ \"6665:sonar:0\" ] )\n"
               "driver ( name \"stage\" model \"b\" provides [ \"sonar:0\" ] )"_qs
            << QStringList{u"cfg/t.cfg:3:44: interface 'sonar:0' is already provided at line 2"_qs};
        QTest::newRow("second worldfile")
            << u"driver ( name \"stage\" worldfile \"a.world\" )\ndriver ( name \"stage\" worldfile \"b.world\" )"_qs
            << QStringList{u"cfg/t.cfg:2:23: second worldfile (the first is at line 1; one config drives one world)"_qs};
        QTest::newRow("tuple name") << u"driver ( name [ \"stage\" ] worldfile \"a.world\" )"_qs
                                    << QStringList{u"cfg/t.cfg:1:1: driver without a name (add e.g. name \"stage\")"_qs,
                                                   u"cfg/t.cfg:1:10: option 'name' needs a single value, not a tuple"_qs};
        QTest::newRow("nested block") << u"driver ( name \"stage\" sub ( x 1 ) )"_qs
                                      << QStringList{u"cfg/t.cfg:1:23: unexpected block 'sub' inside 'driver' (Player config sections cannot nest)"_qs};
        QTest::newRow("include") << u"include \"other.cfg\""_qs
                                 << QStringList{u"cfg/t.cfg:1:1: 'include' is not supported in Player config files"_qs};
        QTest::newRow("unclosed") << u"driver\n(\n  name \"stage\""_qs
                                  << QStringList{u"cfg/t.cfg:2:1: unclosed '(' of 'driver' (add a closing ')')"_qs};
        QTest::newRow("no value") << u"driver ( name \"stage\" plugin )"_qs
                                  << QStringList{u"cfg/t.cfg:1:23: option 'plugin' has no value"_qs};
        QTest::newRow("unclosed tuple") << u"driver ( name \"stage\" provides [ \"a:0\" )"_qs
                                        << QStringList{u"cfg/t.cfg:1:32: unclosed '[' of 'provides' (add a closing ']')"_qs};
        QTest::newRow("stray paren") << u"driver ( name \"stage\" ) )"_qs
                                     << QStringList{u"cfg/t.cfg:1:25: unexpected ')' (no matching '(')"_qs};
        QTest::newRow("number at top") << u"42"_qs
                                       << QStringList{u"cfg/t.cfg:1:1: unexpected number '42' (expected a section such as driver ( … ))"_qs};
        QTest::newRow("unquoted address") << u"driver ( provides [ position2d:0 ] )"_qs
                                          << QStringList{u"cfg/t.cfg:1:31: unexpected character ':'"_qs};
    }
    void reportsErrors()
    {
        QFETCH(QString, text);
        QFETCH(QStringList, expected);
        QCOMPARE(firstMessages(text), expected);
    }
    void warnsAboutWhatItIgnores()
    {
        const auto config = PlayerConfig::parse(uR"(drivr ( name "stage" )
threads 2
driver ( name "stage" worldfile "a.world" name "stage2" )
driver ( name "stage" provides [ "6665:position2d:0" ] model "r1" )
driver ( name "stage" provides [ "6665:position2d:1" ] model "r2" )
)"_qs, kFile);
        QVERIFY2(config, config ? "" : qPrintable(messages(config.error()).join(u'\n')));
        QCOMPARE(messages(config->warnings()),
                 (QStringList{u"cfg/t.cfg:1:1: warning: unknown section 'drivr' (did you mean 'driver'?), ignored"_qs,
                              u"cfg/t.cfg:2:1: warning: top-level option 'threads' is ignored (options belong inside a driver ( … ) section)"_qs,
                              u"cfg/t.cfg:3:43: warning: duplicate option 'name' (overrides the one at line 3)"_qs,
                              u"cfg/t.cfg:5:34: warning: port 6665 has a position2d for models 'r1' (line 4) and 'r2'; a <Robot port=\"6665\"> drives the one it is named after, else the lowest position2d index"_qs}));
        QCOMPARE(config->drivers().size(), 3);
        QCOMPARE(config->drivers().first().name, u"stage2"_qs);
        QCOMPARE(config->modelForPort(6665), u"r1"_qs);
        QCOMPARE(config->ports(), QList<int>{6665});
    }
    void keepsAbsoluteWorldFiles()
    {
        const auto config = PlayerConfig::parse(u"driver ( name \"stage\" worldfile \"/srv/worlds/../w.world\" )"_qs, kFile);
        QVERIFY(config);
        QCOMPARE(config->worldFile(), u"/srv/w.world"_qs);
    }
    void loadsTheStage4ConfigAndItsWorld()
    {
        const auto config = PlayerConfig::load(dataPath(u"stage4/simple.cfg"_qs));
        QVERIFY2(config, config ? "" : qPrintable(messages(config.error()).join(u'\n')));
        QCOMPARE(config->worldFile(), dataPath(u"stage4/simple.world"_qs));
        QCOMPARE(config->ports(), (QList<int>{6665, 6666}));
        QCOMPARE(config->modelForPort(6666), u"robot2"_qs);
        const auto world = WorldFile::load(config->worldFile());
        QVERIFY(world);
        QStringList names;
        for (const WorldEntity& e : world->root().children) {
            if (e.isA(u"position"_qs))
                names.append(e.name);
        }
        for (int port : config->ports())
            QVERIFY(names.contains(config->modelForPort(port)));
    }
    void loadReportsAMissingWorldFile()
    {
        const QString path = dataPath(u"broken/missing_world.cfg"_qs);
        const auto config = PlayerConfig::load(path);
        QVERIFY(!config);
        QCOMPARE(messages(config.error()), QStringList{path + u":1:82: world file 'nowhere.world' not found (looked for '"_qs
                                                       + dataPath(u"broken/nowhere.world')"_qs)});
        const auto absent = PlayerConfig::load(dataPath(u"broken/none.cfg"_qs));
        QVERIFY(!absent);
        QCOMPARE(messages(absent.error()), QStringList{dataPath(u"broken/none.cfg: cannot open player config: no such file '"_qs)
                                                       + dataPath(u"broken/none.cfg'"_qs)});
    }
};

QTEST_GUILESS_MAIN(TestPlayerConfig)
#include "tst_playerconfig.moc"
