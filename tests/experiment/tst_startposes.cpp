// Robots that start inside a wall, a map's dark pixels, a block or another robot: a warning at
// their pose, and a simulation that stays finite (issue 12, item 3).

#include "core/control/registry.h"
#include "core/experiment/setup.h"
#include "core/experiment/startposes.h"
#include "core/experiment/trial.h"
#include "core/formats/worldfile.h"
#include "core/sim/scenebuilder.h"
#include "core/sim/simrobot.h"
#include "core/sim/world.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace bebal;

namespace {

void write(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(bytes);
}

/// A 20 × 20 pixel PGM: a dark ring two pixels thick (columns and rows 4 to 15) around a room,
/// and a dark 2 × 2 block in the room's middle (columns and rows 9, 10).
QByteArray roomPgm()
{
    QByteArray pixels(20 * 20, char(255));
    for (int r = 0; r < 20; ++r)
        for (int c = 0; c < 20; ++c) {
            const bool inRing = r >= 4 && r <= 15 && c >= 4 && c <= 15 && (r <= 5 || r >= 14 || c <= 5 || c >= 14);
            const bool inBlock = r >= 9 && r <= 10 && c >= 9 && c <= 10;
            if (inRing || inBlock)
                pixels[r * 20 + c] = 0;
        }
    return QByteArray("P5\n20 20\n255\n") + pixels;
}

Diagnostics check(const QString& path)
{
    auto world = WorldFile::load(path);
    if (!world) {
        qWarning() << world.error().front().toString();
        return {makeError(path, 0, 0, u"does not load"_qs)};
    }
    auto scene = SceneBuilder::build(*world);
    if (!scene) {
        qWarning() << scene.error().front().toString();
        return {makeError(path, 0, 0, u"does not build"_qs)};
    }
    return checkStartPoses(*scene, &*world);
}

QString hint() { return u": Stage loads such a world, but the simulation pushes the bodies apart or the robot stays stuck; move the robot's pose to free space"_qs; }

} // namespace

class TestStartPoses : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void robotsInsideAMapsDarkPixelsAreWarnedInARoomNot()
    {
        QTemporaryDir tmp;
        write(tmp.path() + u"/room.pgm"_qs, roomPgm());
        // 0.5 m per pixel: the block spans [-0.5, 0.5]², the ring's left side x in [-3, -2].
        const QString world = tmp.path() + u"/room.world"_qs;
        write(world, "size [12 12]\n"
                     "model ( name \"plan\" bitmap \"room.pgm\" size [10 10 1] pose [0 0 0 0] )\n"
                     "position ( name \"onblock\" pose [0 0 0 0] size [0.4 0.4 0.2] )\n"
                     "position ( name \"inroom\" pose [-1.25 1.25 0 0] size [0.4 0.4 0.2] )\n"
                     "position ( name \"inring\" pose [-2.5 0 0 0] size [0.4 0.4 0.2] )\n"
                     "position ( name \"outside\" pose [4 4 0 0] size [0.4 0.4 0.2] )\n"
                     "position ( name \"astride\" pose [-1.9 -1 0 0] size [0.4 0.4 0.2] )\n");
        const Diagnostics d = check(world);
        const QString map = u"the map 'plan' (a dark part of "_qs + tmp.path() + u"/room.pgm)"_qs;
        QCOMPARE(d.size(), 3);
        QCOMPARE(d[0].toString(), QStringLiteral("%1:3:27: warning: robot 'onblock' starts inside %2 (its body at (0.00, 0.00) overlaps it)%3")
                                      .arg(world, map, hint()));
        QCOMPARE(d[1].toString(), QStringLiteral("%1:5:26: warning: robot 'inring' starts inside %2 (its body at (-2.50, 0.00) overlaps it)%3")
                                      .arg(world, map, hint()));
        // Astride the ring's inner edge (x = -2): its outline crosses the map's edges.
        QCOMPARE(d[2].toString(), QStringLiteral("%1:7:27: warning: robot 'astride' starts inside %2 (its body at (-1.90, -1.00) overlaps it)%3")
                                      .arg(world, map, hint()));
    }

    void robotsOverlappingWallsBlocksAndEachOther()
    {
        QTemporaryDir tmp;
        const QString world = tmp.path() + u"/clutter.world"_qs;
        write(world, "size [10 10]\n"
                     "define pillar model ( size [1 1 0.5] )\n"
                     "pillar ( name \"p\" pose [2 2 0 45] )\n"
                     "model ( name \"crate\" pose [-2 2 0 0] size [0.3 0.3 0.2] gripper_return 1 )\n"
                     "define bot position ( size [0.4 0.4 0.2] pose [3 -3 0 0] )\n"
                     "bot ( name \"a\" pose [2 2.6 0 0] )\n"
                     "bot ( name \"b\" pose [-1.7 2 0 0] )\n"
                     "bot ( name \"c\" )\n"
                     "bot ( name \"d\" pose [3.3 -3 0 0] )\n"
                     "bot ( name \"e\" pose [0 0 0 0] )\n");
        const Diagnostics d = check(world);
        QCOMPARE(d.size(), 3);
        // The pillar is turned 45°: its corner reaches y = 2.71, into a's body.
        QCOMPARE(d[0].toString(), QStringLiteral("%1:6:16: warning: robot 'a' starts inside the wall 'p' (its body at (2.00, 2.60) overlaps it)%2")
                                      .arg(world, hint()));
        QCOMPARE(d[1].toString(), QStringLiteral("%1:7:16: warning: robot 'b' starts inside the block 'crate' at (-2.00, 2.00) (its body at "
                                                 "(-1.70, 2.00) overlaps it)%2")
                                      .arg(world, hint()));
        // c has no pose of its own: it stands at the define's, where d overlaps it.
        QCOMPARE(d[2].toString(), QStringLiteral("%1:9:16: warning: robot 'd' starts inside the robot 'c' (its body at (3.30, -3.00) overlaps it)%2")
                                      .arg(world, hint()));
    }

    void theShippedExamplesStartFree()
    {
        for (const char* w : {"examples/avoid/avoid.world", "examples/gripper/gripper.world", "examples/construction/construction-1.world",
                              "examples/construction/construction-2.world", "examples/construction/construction-4.world",
                              "tests/data/thesis/avoid_example.world"}) {
            const Diagnostics d = check(QStringLiteral(BEBAL_SOURCE_DIR "/") + QLatin1String(w));
            QVERIFY2(d.isEmpty(), qPrintable(QLatin1String(w) + (d.isEmpty() ? QString() : u": "_qs + d.front().toString())));
        }
    }

    void loadRunWarnsAndTheTrialStaysFinite()
    {
        QTemporaryDir tmp;
        const QString world = tmp.path() + u"/stuck.world"_qs;
        write(world, "size [8 8]\n"
                     "model ( name \"wall\" pose [0 0 0 0] size [2 2 0.5] )\n"
                     "model ( name \"box\" pose [2 0 0 0] size [0.4 0.4 0.3] gripper_return 1 )\n"
                     "position ( name \"r1\" pose [0.3 0.2 0 30] size [0.44 0.38 0.2] )\n"
                     "position ( name \"r2\" pose [2.1 0 0 0] size [0.44 0.38 0.2] )\n");
        const QString xml = tmp.path() + u"/stuck.xml"_qs;
        write(xml, R"(<?xml version="1.0"?>
<bbl><Robots><Robot name="r1" host="localhost" port="6665"/><Robot name="r2" host="localhost" port="6666"/></Robots>
<Behaviours><Behaviour name="push"><Conditions><Condition type="simulation"><Constraint value="SIM_TIME_GREATER_THAN"/><Constraint value="-1"/></Condition></Conditions>
<Calls><Call behaviour="move"><Argument value="1"/><Argument value="45"/></Call></Calls></Behaviour></Behaviours></bbl>
)");
        auto run = loadRun(RunFiles{world, {}, xml, {}}, Registry::createDefault());
        QVERIFY(run);
        QStringList warnings;
        for (const Diagnostic& d : run->warnings)
            warnings << d.toString();
        QVERIFY2(warnings.contains(QStringLiteral("%1:4:22: warning: robot 'r1' starts inside the wall 'wall' (its body at (0.30, 0.20) overlaps it)%2")
                                       .arg(world, hint())),
                 qPrintable(warnings.join(u'\n')));
        QVERIFY2(warnings.contains(QStringLiteral("%1:5:22: warning: robot 'r2' starts inside the block 'box' at (2.00, 0.00) (its body at "
                                                  "(2.10, 0.00) overlaps it)%2")
                                       .arg(world, hint())),
                 qPrintable(warnings.join(u'\n')));
        run->setup->maxSimTime = 60;
        Trial trial(run->setup, run->setup->program->variableValues, 3);
        int steps = 0;
        while (trial.step()) {
            ++steps;
            for (int i = 0; i < 2; ++i) {
                const SimRobot& r = trial.world().robot(i);
                QVERIFY2(std::isfinite(r.position().x) && std::isfinite(r.position().y) && std::isfinite(r.heading()),
                         qPrintable(QStringLiteral("robot %1 at step %2").arg(i).arg(steps)));
            }
            for (int o = 0; o < trial.world().objectCount(); ++o)
                QVERIFY(std::isfinite(trial.world().object(o).position.x) && std::isfinite(trial.world().object(o).position.y));
        }
        QCOMPARE(steps, 599);
        const TrialMetrics m = trial.metrics();
        QVERIFY(std::isfinite(m.distance));
    }
};

QTEST_GUILESS_MAIN(TestStartPoses)
#include "tst_startposes.moc"
