// The names Stage gives unnamed models (docs/worlds.md, "Names"), the Stage generation a world
// is read as, and robots defined from `position` through any chain of defines.
#include "core/formats/worldfile.h"
#include "core/sim/scenebuilder.h"

#include <QTest>

using namespace bebal;

namespace {

std::expected<Scene, Diagnostics> build(const QString& text, Diagnostics* warnings = nullptr)
{
    auto world = WorldFile::parse(text, u"t.world"_qs);
    if (!world)
        return std::unexpected(world.error());
    return SceneBuilder::build(*world, warnings);
}

QStringList robotNames(const Scene& scene)
{
    QStringList names;
    for (const RobotSpecScene& r : scene.robots)
        names << r.name;
    return names;
}

QStringList objectNames(const Scene& scene)
{
    QStringList names;
    for (const ObjectSpec& o : scene.objects)
        names << o.name;
    return names;
}

} // namespace

class TestStageNames : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void stage4CountsEveryPositionNamedOrNot()
    {
        // pioneer2dx and roomba both derive from position: one counter, named ones counted too.
        auto scene = build(uR"(define pioneer_base position ( size [ 0.44 0.38 0.22 ] )
define pioneer2dx pioneer_base ( )
define roomba position ( size [ 0.33 0.33 0.1 ] )
define swarmbot position ( )
pioneer2dx( pose [ 0 0 0 0 ] )
pioneer2dx( name "r1" pose [ 1 0 0 0 ] )
roomba( pose [ 2 0 0 0 ] )
swarmbot( pose [ 3 0 0 0 ] )
position( pose [ 4 0 0 0 ] )
)"_qs);
        QVERIFY(scene);
        QCOMPARE(scene->stageVersion, 4);
        QCOMPARE(robotNames(*scene), (QStringList{u"position:0"_qs, u"r1"_qs, u"position:2"_qs, u"position:3"_qs, u"position:4"_qs}));
        QCOMPARE(scene->robots[1].stageName, u"position:1"_qs);
        // Stage 3/4 register both names: a .cfg's model "position:1" finds r1.
        QCOMPARE(scene->robotIndex(u"position:1"_qs), 1);
        QCOMPARE(scene->robotIndex(u"r1"_qs), 1);
        QCOMPARE(scene->robotIndex(u"position:5"_qs), -1);
    }

    void stage4DevicesAreNamedUnderTheirRobot()
    {
        // Stage's own comment: "pioneer2dx's sonars will be ranger:0 and the laser will be ranger:1".
        auto scene = build(uR"(define sonar_ring ranger ( sensor( pose [ 0.1 0 0 0 ] range [ 0 5 ] samples 1 ) sensor( pose [ -0.1 0 0 180 ] samples 1 ) )
define sicklaser ranger ( sensor( range [ 0 8 ] fov 180 samples 180 ) )
define pioneer2dx position ( sonar_ring() )
pioneer2dx( name "r0" sicklaser( ) blobfinder( ) gripper( ) )
pioneer2dx( sicklaser( ) )
)"_qs);
        QVERIFY(scene);
        const RobotSpecScene& r0 = scene->robots[0];
        QCOMPARE(r0.sonar.model, u"r0.ranger:0"_qs);
        QCOMPARE(r0.laser.model, u"r0.ranger:1"_qs);
        QCOMPARE(r0.camera.model, u"r0.blobfinder:0"_qs);
        QCOMPARE(r0.gripper.model, u"r0.gripper:0"_qs);
        QCOMPARE(scene->robots[1].name, u"position:1"_qs);
        QCOMPARE(scene->robots[1].laser.model, u"position:1.ranger:1"_qs);
    }

    void stage4GroundModelTakesModelZero()
    {
        // Stage 4's hidden ground model is model:0, so a world's first own model is model:1;
        // floorplans and zones are models too.
        auto scene = build(uR"(define floorplan model ( )
define block model ( size [ 0.2 0.2 0.2 ] gripper_return 1 )
floorplan( name "walls" size [ 10 10 1 ] )
block( pose [ 1 1 0 0 ] )
block( pose [ 2 2 0 0 ] )
position( pose [ 0 0 0 0 ] ranger( sensor( samples 1 ) ) )
)"_qs);
        QVERIFY(scene);
        QCOMPARE(objectNames(*scene), (QStringList{u"model:2"_qs, u"model:3"_qs}));
    }

    void stage2NamesCountFromZero()
    {
        // 3-value poses: a Stage 2 world. No ground model; blobfinders ride on a ptz on a laser.
        auto scene = build(uR"(define pioneer2dx position ( size [ 0.44 0.33 ] ranger( scount 2 spose[0] [ 0 0 0 ] spose[1] [ 0 0 180 ] ) )
define puck model ( size [ 0.08 0.08 ] gripper_return 1 )
puck( pose [ 1 1 0 ] )
pioneer2dx( pose [ 0 0 0 ] laser( ptz( blobfinder( ) ) ) )
pioneer2dx( name "robot2" pose [ 2 0 0 ] )
pioneer2dx( pose [ 4 0 0 ] )
)"_qs);
        QVERIFY(scene);
        QCOMPARE(scene->stageVersion, 2);
        QCOMPARE(objectNames(*scene), QStringList{u"model:0"_qs});
        QCOMPARE(robotNames(*scene), (QStringList{u"position:0"_qs, u"robot2"_qs, u"position:2"_qs}));
        const RobotSpecScene& r = scene->robots[0];
        QCOMPARE(r.sonar.model, u"position:0.ranger:0"_qs);
        QCOMPARE(r.laser.model, u"position:0.laser:0"_qs);
        QVERIFY(r.camera.present);
        QCOMPARE(r.camera.model, u"position:0.laser:0.ptz:0.blobfinder:0"_qs);
        QCOMPARE(r.laser.samples, 180); // Stage 2's default
    }

    void stage2And3RangerWithoutTransducersHas16()
    {
        auto stage2 = build(u"position( pose [ 0 0 0 ] ranger( ) )\n"_qs);
        QVERIFY(stage2);
        QCOMPARE(stage2->robots[0].sonar.beams.size(), size_t(16));
        QCOMPARE(stage2->robots[0].sonar.beams[4].angle, std::numbers::pi / 2);
        Diagnostics warnings;
        auto stage4 = build(u"position( pose [ 0 0 0 0 ] ranger( ) )\n"_qs, &warnings);
        QVERIFY(stage4);
        QVERIFY(!stage4->robots[0].sonar.present);
        QCOMPARE(warnings.size(), 1);
        QCOMPARE(warnings[0].toString(), u"t.world:1:28: warning: ranger without sensor blocks or scount: no transducers"_qs);
    }

    void stage3IsReadFromItsDevices()
    {
        auto scene = build(u"define sicklaser laser ( range_max 8 )\nposition( pose [ 0 0 0 0 ] sicklaser( ) )\n"_qs);
        QVERIFY(scene);
        QCOMPARE(scene->stageVersion, 3);
        QCOMPARE(scene->robots[0].laser.model, u"position:0.laser:0"_qs);
    }

    void duplicateNamesSayHowToFix()
    {
        auto scene = build(u"position( name \"a\" pose [ 0 0 0 0 ] )\nposition( name \"a\" pose [ 1 0 0 0 ] )\n"_qs);
        QVERIFY(!scene);
        QCOMPARE(scene.error().front().toString(),
                 u"t.world:2: two robots are called 'a': robot names must be unique (give each its own name \"…\")"_qs);
    }

    void worldSizeFollowsWhatItHoldsWhenNotGiven()
    {
        // Stage 3/4 worlds have no size: the arena is what they hold, centred on the origin.
        auto scene = build(u"model( size [ 140 60 1 ] pose [ 0 0 0 0 ] )\nposition( pose [ 10 5 0 0 ] )\n"_qs);
        QVERIFY(scene);
        QCOMPARE(scene->size, (Vec2{140, 60}));
        auto sized = build(u"size [ 16 16 ]\nposition( pose [ 0 0 0 ] )\n"_qs);
        QVERIFY(sized);
        QCOMPARE(sized->size, (Vec2{16, 16}));
    }
};

QTEST_GUILESS_MAIN(TestStageNames)
#include "tst_stagenames.moc"
