// The Stage-faithful sensor models and task rule against ground truth computed here by hand:
// sonar cones (core/sim/sonarcone), Stage 2.1's blobfinder (core/sim/stageblobfinder), the
// wall-line delivery rule (core/sim/wallline), and the world keys that switch them on.
#include "core/formats/worldfile.h"
#include "core/sim/scenebuilder.h"
#include "core/sim/simrobot.h"
#include "core/sim/sonarcone.h"
#include "core/sim/stageblobfinder.h"
#include "core/sim/wallline.h"
#include "core/sim/world.h"
#include "testobjects.h"

#include <QTest>

#include <cmath>
#include <limits>
#include <numbers>

using namespace bebal;
using namespace Qt::StringLiterals;

namespace {

using bebal::testing::block;
using bebal::testing::rectangle;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = std::numbers::pi / 180.0;

Scene arena(double half)
{
    Scene s;
    s.size = {2 * half, 2 * half};
    const Polygon p = rectangle({half, half});
    for (size_t i = 0; i < 4; ++i)
        s.walls.push_back(Segment{p.points[i], p.points[(i + 1) % 4]});
    s.wallPolygons.push_back(p);
    return s;
}

/// A 0.44 × 0.38 m robot with the devices a test asks for (none by default).
RobotSpecScene robot(const QString& name, Vec2 position, double heading)
{
    RobotSpecScene r;
    r.name = name;
    r.position = position;
    r.heading = heading;
    r.shape = rectangle({0.22, 0.19});
    r.radius = std::hypot(0.22, 0.19);
    return r;
}

/// Where the unit ray from `o` enters the axis-aligned box [lo, hi], or +inf (slab test,
/// written here independently of the simulator's casts).
double enterBox(Vec2 o, Vec2 d, Vec2 lo, Vec2 hi)
{
    double t0 = 0, t1 = kInf;
    const double os[2] = {o.x, o.y}, ds[2] = {d.x, d.y}, los[2] = {lo.x, lo.y}, his[2] = {hi.x, hi.y};
    for (int k = 0; k < 2; ++k) {
        if (std::abs(ds[k]) < 1e-15) {
            if (os[k] < los[k] || os[k] > his[k])
                return kInf;
            continue;
        }
        double a = (los[k] - os[k]) / ds[k], b = (his[k] - os[k]) / ds[k];
        if (a > b)
            std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
    }
    return t0 <= t1 ? t0 : kInf;
}

std::expected<Scene, Diagnostics> buildText(const QString& text, Diagnostics* warnings = nullptr)
{
    auto world = WorldFile::parse(text, u"t.world"_qs);
    if (!world)
        return std::unexpected(world.error());
    return SceneBuilder::build(*world, warnings);
}

QStringList messages(const Diagnostics& diagnostics)
{
    QStringList out;
    for (const Diagnostic& d : diagnostics)
        out << d.toString();
    return out;
}

ObjectState state(Vec2 position, bool released, int heldBy = -1, bool started = false)
{
    ObjectState o;
    o.position = position;
    o.droppedInZone = released;
    o.heldBy = heldBy;
    o.startedInZone = started;
    return o;
}

} // namespace

class TestStageSensors : public QObject {
    Q_OBJECT

private Q_SLOTS:
    // ---- sonar cones ---------------------------------------------------------------------

    void coneOffsetsAreStageRaysAcrossTheFov()
    {
        // Stage 2.1 model_ranger.c: ray r of n at -fov/2 + fov/n * (r + 1/2).
        const std::vector<double> three = sonarConeOffsets(3, 15 * kDeg);
        QCOMPARE(three.size(), size_t(3));
        QVERIFY(std::abs(three[0] + 5 * kDeg) < 1e-12);
        QVERIFY(std::abs(three[1]) < 1e-12);
        QVERIFY(std::abs(three[2] - 5 * kDeg) < 1e-12);
        const std::vector<double> four = sonarConeOffsets(4, 20 * kDeg);
        QVERIFY(std::abs(four[0] + 7.5 * kDeg) < 1e-12 && std::abs(four[3] - 7.5 * kDeg) < 1e-12);
        QCOMPARE(sonarConeOffsets(1, 15 * kDeg), std::vector<double>{0.0});
        QCOMPARE(sonarConeOffsets(0, 15 * kDeg).size(), size_t(1)); // clamped to one ray
        QCOMPARE(sonarConeOffsets(3, std::nan("")), (std::vector<double>{0.0, 0.0, 0.0}));
    }

    void coneSeesWhatItsAxisMisses()
    {
        // A transducer at (0.17, 0) facing +x, fov 15 degrees; a wall piece at x = 2 from y = 0.1
        // to y = 1. The axis passes below it; the +5 degree ray meets it at x = 2.
        auto make = [](int rays) {
            Scene scene = arena(10);
            scene.walls.push_back(Segment{{2, 0.1}, {2, 1}});
            scene.sonarRays = rays;
            RobotSpecScene r = robot(u"r"_qs, {0, 0}, 0);
            r.sonar.present = true;
            r.sonar.maxRange = 5;
            r.sonar.beams.push_back(Beam{{0.17, 0}, 0, 15 * kDeg});
            r.sonar.groups.push_back(static_cast<int>(SonarGroup::Front));
            scene.robots << r;
            return scene;
        };
        World one(make(1), 1);
        QCOMPARE(one.robot(0).sonarMin(SonarGroup::All, kInf), 5.0); // nothing within 5 m on the axis
        World cone(make(3), 1);
        const double expected = (2 - 0.17) / std::cos(5 * kDeg);
        const double got = cone.robot(0).sonarMin(SonarGroup::All, kInf);
        QVERIFY2(std::abs(got - expected) < 1e-9, qPrintable(QString::number(got, 'g', 17)));
        // A threshold question gets the same answer as the exact reading.
        QCOMPARE(cone.robot(0).sonarMin(SonarGroup::All, 1.9), got);
        QCOMPARE(cone.robot(0).sonarRanges().front(), got);
        // Turned so the wall piece lies on the other side: the -5 degree ray finds it.
        Scene mirrored = make(3);
        mirrored.walls.back() = Segment{{2, -0.1}, {2, -1}};
        World m(mirrored, 1);
        QVERIFY(std::abs(m.robot(0).sonarMin(SonarGroup::All, kInf) - expected) < 1e-9);
        // Five rays over the fov: offsets ±6 and ±3 degrees; the nearest is the +6 degree one.
        World five(make(5), 1);
        QVERIFY(std::abs(five.robot(0).sonarMin(SonarGroup::All, kInf) - (2 - 0.17) / std::cos(6 * kDeg)) < 1e-9);
    }

    // ---- Stage's blob detection on a column image ------------------------------------------

    void blobsAreRunsOfColumnsWithOneColumnGapsBridged()
    {
        std::vector<BlobColumn> cols(80);
        auto paint = [&](int from, int to, std::uint32_t colour, double range) {
            for (int s = from; s <= to; ++s)
                cols[static_cast<size_t>(s)] = BlobColumn{true, colour, range};
        };
        paint(10, 14, 0x00FF00, 2.0);   // green 10-14,
        paint(16, 17, 0x00FF00, 2.5);   // a one-column gap, more green: one blob 10-17
        paint(30, 31, 0x00FF00, 3.0);   // two-column gap after 31 ends this one
        paint(34, 34, 0x00FF00, 3.5);   // a single column
        paint(60, 63, 0xFFFF00, 1.23456789);
        std::vector<Blob> blobs;
        const double fov = 60 * kDeg;
        stageBlobsFromColumns(cols, 60, fov, blobs);
        QCOMPARE(blobs.size(), size_t(4));
        const double yRadsPerPixel = fov / 60;
        auto rows = [&](double range, int* top, int* bottom) {
            const double a = std::atan2(0.3, range);
            *top = 30 - static_cast<int>(a / yRadsPerPixel);
            *bottom = 30 + static_cast<int>(a / yRadsPerPixel);
        };
        int top = 0, bottom = 0;
        // 10-17: middle column 13 (10 + 7/2), range 2.0.
        QCOMPARE(blobs[0].left, 10);
        QCOMPARE(blobs[0].right, 17);
        QCOMPARE(blobs[0].x, 13.0);
        QCOMPARE(blobs[0].range, 2.0);
        rows(2.0, &top, &bottom);
        QCOMPARE(blobs[0].top, top);
        QCOMPARE(blobs[0].bottom, bottom);
        QCOMPARE(blobs[0].y, double(top + (bottom - top) / 2));
        QCOMPARE(blobs[0].area, double((top - bottom) * (10 - 17)));
        QVERIFY(std::abs(blobs[0].bearing - (30 - 13 * 0.75)) < 1e-9); // the middle column's ray
        QCOMPARE(blobs[1].left, 30);
        QCOMPARE(blobs[1].right, 31);
        QCOMPARE(blobs[2].left, 34);
        QCOMPARE(blobs[2].right, 34);
        QCOMPARE(blobs[2].area, 0.0); // Stage's formula: a one-column blob has no area
        QCOMPARE(blobs[3].colour, 0xFFFF00u);
        QCOMPARE(blobs[3].range, 1.234); // whole millimetres, truncated
        // A middle column that is a bridged gap: the left column's range.
        std::vector<BlobColumn> gap(80);
        gap[20] = BlobColumn{true, 0x00FF00, 4.0};
        gap[22] = BlobColumn{true, 0x00FF00, 5.0};
        blobs.clear();
        stageBlobsFromColumns(gap, 60, fov, blobs);
        QCOMPARE(blobs.size(), size_t(1));
        QCOMPARE(blobs[0].x, 21.0);
        QCOMPARE(blobs[0].range, 4.0);
        // Near: the rows clip to the image.
        std::vector<BlobColumn> near(80);
        near[79] = BlobColumn{true, 0xFF0000, 0.05};
        blobs.clear();
        stageBlobsFromColumns(near, 60, fov, blobs);
        QCOMPARE(blobs.size(), size_t(1));
        QCOMPARE(blobs[0].top, 0);
        QCOMPARE(blobs[0].bottom, 59);
        QCOMPARE(blobs[0].right, 79);
    }

    // ---- the blobfinder's image in a world ---------------------------------------------------

    void blobfinderColumnsAreExactRayHits()
    {
        Scene scene = arena(10);
        scene.stageBlobfinder = true;
        RobotSpecScene r = robot(u"r"_qs, {0, 0}, 0);
        r.camera.present = true;
        r.camera.origin = {0.2, 0};
        r.camera.colours = {0x00FF00, 0xFFFF00};
        scene.robots << r;
        scene.objects << block(u"near"_qs, {3, 0.5}) << block(u"far"_qs, {6, -1.2}) << block(u"behind"_qs, {-3, 0});
        World world(scene, 1);
        const std::span<const Blob> blobs = world.robot(0).blobs();
        // Ground truth: column s's ray at 30 - 0.75 s degrees from the camera at (0.2, 0).
        const Vec2 o{0.2, 0};
        auto expectBlob = [&](Vec2 centre) {
            int left = -1, right = -1;
            double mid = 0;
            for (int s = 0; s < 80; ++s) {
                const double a = (30 - 0.75 * s) * kDeg;
                if (enterBox(o, Vec2{std::cos(a), std::sin(a)}, centre - Vec2{0.1, 0.1}, centre + Vec2{0.1, 0.1}) < kInf) {
                    if (left < 0)
                        left = s;
                    right = s;
                }
            }
            QVERIFY(left >= 0);
            const int x = left + (right - left) / 2;
            const double a = (30 - 0.75 * x) * kDeg;
            mid = enterBox(o, Vec2{std::cos(a), std::sin(a)}, centre - Vec2{0.1, 0.1}, centre + Vec2{0.1, 0.1});
            for (const Blob& b : blobs)
                if (b.left == left) {
                    QCOMPARE(b.right, right);
                    QCOMPARE(b.x, double(x));
                    QCOMPARE(b.range, std::floor(mid * 1000) / 1000);
                    return;
                }
            QFAIL(qPrintable(QStringLiteral("no blob starting at column %1").arg(left)));
        };
        QCOMPARE(blobs.size(), size_t(2)); // the block behind the camera is not seen
        expectBlob({3, 0.5});
        expectBlob({6, -1.2});
        QVERIFY(blobs[0].range < blobs[1].range); // nearest first
        QVERIFY(blobs[0].bearing > 0 && blobs[1].bearing < 0);
    }

    void blobfinderSeesAZoneInEveryColumnThatEntersIt()
    {
        // A turned 6 x 2 m zone (as wide as the construction site), seen from all around at many
        // headings: exactly the columns whose rays enter it within range see it, at the entry
        // distance (the blobfinder narrows a zone's columns to its corners' bearings).
        Scene scene = arena(12);
        scene.stageBlobfinder = true;
        RobotSpecScene r = robot(u"r"_qs, {-11, -11}, 0);
        r.camera.present = true;
        r.camera.colours = {0xFFFF00};
        scene.robots << r;
        ZoneSpec zone;
        zone.name = u"site"_qs;
        zone.position = {1, 0.5};
        zone.size = {6, 2};
        zone.heading = 25 * kDeg;
        scene.zones << zone;
        World world(scene, 1);
        StageBlobfinder finder(world.robot(0).spec().camera);
        std::vector<Blob> out;
        const double c = std::cos(zone.heading), sn = std::sin(zone.heading);
        int seen = 0, unseen = 0;
        for (double x = -9; x <= 9; x += 1.3)
            for (double y = -9; y <= 9; y += 1.7)
                for (int h = 0; h < 360; h += 23) {
                    const Vec2 o{x, y};
                    const double heading = h * kDeg;
                    out.clear();
                    finder.compute(world, 0, o, heading, out);
                    // The ray in the zone's own frame, where it is the box [-3, 3] x [-1, 1].
                    const Vec2 p{c * (x - zone.position.x) + sn * (y - zone.position.y), -sn * (x - zone.position.x) + c * (y - zone.position.y)};
                    for (int s = 0; s < 80; ++s) {
                        const double a = heading + (30 - 0.75 * s) * kDeg;
                        const Vec2 d{c * std::cos(a) + sn * std::sin(a), -sn * std::cos(a) + c * std::sin(a)};
                        const double enter = enterBox(p, d, {-3, -1}, {3, 1});
                        const BlobColumn& col = finder.columns()[static_cast<size_t>(s)];
                        const QString where = QStringLiteral("(%1, %2) heading %3 column %4").arg(x).arg(y).arg(h).arg(s);
                        if (enter <= 8 - 1e-9) {
                            QVERIFY2(col.seen, qPrintable(where));
                            QVERIFY2(std::abs(col.range - enter) < 1e-9, qPrintable(where));
                            ++seen;
                        } else if (enter > 8 + 1e-9) {
                            QVERIFY2(!col.seen, qPrintable(where));
                            ++unseen;
                        }
                    }
                }
        QVERIFY(seen > 10000);
        QVERIFY(unseen > 10000);
    }

    void blobfinderRaysStopAtTheFirstThing()
    {
        // A grey wall piece hides the lower part of a green block; a blue robot (not a channel)
        // hides another one entirely; a yellow zone is seen from where the ray enters it, and a
        // green block lying inside it is hidden by it, as Stage's first-hit rays see a floor model.
        Scene scene = arena(10);
        scene.stageBlobfinder = true;
        RobotSpecScene r = robot(u"r"_qs, {0, 0}, 0);
        r.camera.present = true;
        r.camera.origin = {0.2, 0};
        r.camera.colours = {0x00FF00, 0xFFFF00};
        scene.robots << r;
        scene.walls.push_back(Segment{{2, -0.2}, {2, 0.0}});
        scene.objects << block(u"half-hidden"_qs, {4, 0});
        RobotSpecScene other = robot(u"blue"_qs, {2, 1.2}, 0);
        other.colour = 0x0000FF;
        scene.robots << other;
        scene.objects << block(u"behind-robot"_qs, {4, 2.4});
        ZoneSpec zone;
        zone.name = u"site"_qs;
        zone.position = {5, -2.5};
        zone.size = {2, 2};
        scene.zones << zone;
        scene.objects << block(u"in-zone"_qs, {5, -2.5});
        World world(scene, 1);
        const std::span<const Blob> blobs = world.robot(0).blobs();
        const Vec2 o{0.2, 0};
        int green = 0, yellow = 0;
        for (const Blob& b : blobs) {
            if (b.colour == 0x00FF00) {
                ++green;
                // Only the columns above the wall piece's top end (y = 0 at x = 2) see it.
                for (int s = b.left; s <= b.right; ++s)
                    QVERIFY2(30 - 0.75 * s >= 0, qPrintable(QString::number(s)));
                QVERIFY(b.bearing > -1);
            } else if (b.colour == 0xFFFF00) {
                ++yellow;
                // The zone's nearest corner (4, -1.5) is what its middle column meets first or later.
                const double a = (30 - 0.75 * b.x) * kDeg;
                const double expected = enterBox(o, Vec2{std::cos(a), std::sin(a)}, {4, -3.5}, {6, -1.5});
                QCOMPARE(b.range, std::floor(expected * 1000) / 1000);
            }
        }
        QCOMPARE(green, 1);
        QCOMPARE(yellow, 1);
        // Every column of the half-hidden block below the wall piece's end is the wall's.
        const std::vector<BlobColumn> columns = [&] {
            StageBlobfinder finder(world.robot(0).spec().camera);
            std::vector<Blob> out;
            finder.compute(world, 0, world.robot(0).toWorld({0.2, 0}), 0, out);
            return finder.columns();
        }();
        QCOMPARE(columns.size(), size_t(80));
        for (int s = 40; s < 45; ++s) // just right of the axis: the wall piece
            QVERIFY(!columns[static_cast<size_t>(s)].seen);
    }

    void defaultCameraModelIsUnchanged()
    {
        Scene scene = arena(10);
        RobotSpecScene r = robot(u"r"_qs, {0, 0}, 0);
        r.camera.present = true;
        r.camera.origin = {0.2, 0};
        scene.robots << r;
        scene.objects << block(u"near"_qs, {3, 0.5}) << block(u"near2"_qs, {3, 0.75});
        World world(scene, 1);
        // One blob per object (the two touching blocks stay two), left and right around x.
        const std::span<const Blob> blobs = world.robot(0).blobs();
        QCOMPARE(blobs.size(), size_t(2));
        for (const Blob& b : blobs)
            QVERIFY(b.left <= b.x && b.x <= b.right + 1);
    }

    // ---- the wall-line rule ---------------------------------------------------------------------

    void wallLineCountsBlocksOnTheLineThroughTheSeed()
    {
        Scene scene;
        ZoneSpec z;
        z.name = u"site"_qs;
        z.position = {-4, 11};
        z.size = {6, 2};
        z.wallLine = 0.15;
        scene.zones << z;
        scene.objects << block(u"seed"_qs, {-4, 11.6});
        for (int i = 0; i < 6; ++i)
            scene.objects << block(QStringLiteral("b%1").arg(i), {0, -8});
        std::vector<ObjectState> objects = {
            state({-4, 11.6}, false, -1, true), // the seed
            state({-6.5, 11.7}, true),          // on the line (0.1 off), far from the seed: counts
            state({-6.5, 11.4}, true),          // in front of it (0.2 off the line): a pile, no
            state({-3.0, 11.59}, true, 1),      // on the line but still held: no
            state({-2.0, 11.6}, false),         // on the line, pushed there, never released in the site: no
            state({-0.9, 11.6}, true),          // on the line, but outside the site: no
            state({-5.0, 11.74}, true),         // 0.14 off: counts
        };
        std::vector<char> out;
        deliveredObjects(scene, objects, out);
        QCOMPARE(out, (std::vector<char>{0, 1, 0, 0, 0, 0, 1}));
        // With a link: only blocks chained to the seed through counted ones.
        scene.zones[0].wallLink = 0.35;
        objects[1].position = {-4.25, 11.62};  // touches the seed
        objects[6].position = {-4.55, 11.55};  // 0.55 from the seed, 0.31 from block 1: chained
        objects.push_back(state({-5.6, 11.6}, true)); // 0.85 from the nearest counted one: no
        deliveredObjects(scene, objects, out);
        QCOMPARE(out, (std::vector<char>{0, 1, 0, 0, 0, 0, 1, 0}));
        // Nothing without a seed.
        scene.objects[0].position = {0, 0};
        deliveredObjects(scene, objects, out);
        QCOMPARE(out, (std::vector<char>(objects.size(), 0)));
        // A zone without a wall line keeps the plain rule.
        scene.zones[0].wallLine = 0;
        deliveredObjects(scene, objects, out);
        QCOMPARE(out, (std::vector<char>{0, 1, 1, 0, 0, 0, 1, 1}));
    }

    void worldCountsDropsByTheWallLine()
    {
        // A robot facing the north wall releases a block in the site: on the line it counts, a
        // block released 0.3 m short of it does not (NR_OF_BLOCKS_DROPPED is blocksDropped()).
        for (const double y : {11.6, 11.3}) {
            Scene scene = arena(12);
            ZoneSpec z;
            z.name = u"site"_qs;
            z.position = {-4, 11};
            z.size = {6, 2};
            z.wallLine = 0.15;
            scene.zones << z;
            scene.objects << block(u"seed"_qs, {-4, 11.6});
            RobotSpecScene r = robot(u"r"_qs, {-6, y - 0.35}, std::numbers::pi / 2);
            r.gripper.present = true;
            r.gripper.origin = {0.22, 0};
            r.gripper.reach = 0.2;
            r.gripper.width = 0.3;
            scene.robots << r;
            scene.objects << block(u"carried"_qs, {-6, 0}); // starts outside the site
            World world(scene, 1);
            QVERIFY(world.moveObject(1, {-6, y}, 0)); // between the paddles
            SimRobot& robot = world.robot(0);
            robot.setGripper(false);
            QCOMPARE(robot.held(), 1);
            QCOMPARE(world.blocksDropped(), 0);
            robot.setGripper(true);
            for (int i = 0; i < 3; ++i)
                world.step();
            QCOMPARE(world.object(1).heldBy, -1);
            QCOMPARE(world.blocksDropped(), y > 11.5 ? 1 : 0);
            QCOMPARE(world.delivered(1), y > 11.5);
            QVERIFY(!world.delivered(0)); // the seed never counts
        }
    }

    // ---- world keys ------------------------------------------------------------------------------

    void worldKeysAreReadAndCheckedWithPositions()
    {
        Diagnostics warnings;
        auto on = buildText(u"bebal_sonar_rays 3\nbebal_blobfinder \"stage\"\n"
                            "define zone model ( obstacle_return 0 )\n"
                            "zone ( name \"site\" size [ 6 2 0.01 ] bebal_wall_line [ 0.15 0.35 ] )\n"_qs,
                            &warnings);
        QVERIFY2(on, on ? "" : qPrintable(messages(on.error()).join(u'\n')));
        QCOMPARE(on->sonarRays, 3);
        QVERIFY(on->stageBlobfinder);
        QCOMPARE(on->zones.size(), 1);
        QCOMPARE(on->zones[0].wallLine, 0.15);
        QCOMPARE(on->zones[0].wallLink, 0.35);
        QVERIFY2(warnings.isEmpty(), qPrintable(messages(warnings).join(u'\n')));
        auto off = buildText(u"model( size [ 1 1 ] )\n"_qs);
        QVERIFY(off);
        QCOMPARE(off->sonarRays, 1);
        QVERIFY(!off->stageBlobfinder);

        auto rays = buildText(u"\n  bebal_sonar_rays 0\n"_qs);
        QVERIFY(!rays);
        QVERIFY2(messages(rays.error()).join(u'\n').startsWith(u"t.world:2:3: bebal_sonar_rays must be a whole number of rays"_qs),
                 qPrintable(messages(rays.error()).join(u'\n')));
        QVERIFY(!buildText(u"bebal_sonar_rays 2.5\n"_qs));
        auto model = buildText(u"bebal_blobfinder \"cmucam\"\n"_qs);
        QVERIFY(!model);
        QVERIFY2(messages(model.error()).join(u'\n').startsWith(u"t.world:1:18: bebal_blobfinder must be \"bebal\""_qs),
                 qPrintable(messages(model.error()).join(u'\n')));
        auto line = buildText(u"define zone model ( )\nzone ( bebal_wall_line [ 0 ] )\n"_qs);
        QVERIFY(!line);
        QVERIFY2(messages(line.error()).join(u'\n').startsWith(u"t.world:2:8: bebal_wall_line needs [ d ] or [ d link ]"_qs),
                 qPrintable(messages(line.error()).join(u'\n')));
        QVERIFY(!buildText(u"define zone model ( )\nzone ( bebal_wall_line [ 0.1 -1 ] )\n"_qs));
        QVERIFY(!buildText(u"define zone model ( )\nzone ( bebal_wall_line [ 0.1 0.2 0.3 ] )\n"_qs));
    }

    void stageConstructionWorldsHoldStagesValues()
    {
        for (const int n : {1, 2, 4}) {
            Diagnostics warnings;
            auto scene = SceneBuilder::load(QStringLiteral(BEBAL_SOURCE_DIR "/examples/construction/construction-stage-%1.world").arg(n), &warnings);
            QVERIFY2(scene, scene ? "" : qPrintable(messages(scene.error()).join(u'\n')));
            QVERIFY2(warnings.isEmpty(), qPrintable(messages(warnings).join(u'\n')));
            QCOMPARE(scene->robots.size(), n);
            QCOMPARE(scene->sonarRays, 3);
            QVERIFY(scene->stageBlobfinder);
            QCOMPARE(scene->zones.size(), 1);
            QCOMPARE(scene->zones[0].wallLine, 0.15);
            const RobotSpecScene& r = scene->robots[0];
            QCOMPARE(r.maxSpeed, 0.5);
            QVERIFY(std::abs(r.maxTurn - 90 * kDeg) < 1e-12);
            QCOMPARE(r.acceleration, 0.5);
            QCOMPARE(r.sonar.beams.size(), size_t(16));
            for (const Beam& b : r.sonar.beams)
                QVERIFY(std::abs(b.fov - 15 * kDeg) < 1e-12);
            QCOMPARE(r.sonar.beams[11].origin.x, -0.25); // Stage 2.1's rear ring, not Stage 4's
            QCOMPARE(r.sonar.maxRange, 5.0);
            QCOMPARE(r.sonar.noise, 0.1);
            QCOMPARE(r.laser.samples, 361);
            QCOMPARE(r.laser.noise, 0.1);
            QCOMPARE(r.camera.width, 80);
            QCOMPARE(r.camera.height, 60);
            QCOMPARE(r.camera.range, 8.0);
            QVERIFY(std::abs(r.camera.fov - 60 * kDeg) < 1e-12);
        }
    }
};

QTEST_GUILESS_MAIN(TestStageSensors)
#include "tst_stagesensors.moc"
