#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/control/robotio.h"
#include "core/control/validator.h"
#include "core/experiment/trial.h"
#include "core/formats/behaviourdocument.h"
#include "core/formats/varfile.h"
#include "core/formats/worldfile.h"
#include "core/sim/colours.h"
#include "core/sim/scenebuilder.h"
#include "core/sim/simrobot.h"
#include "core/sim/world.h"

#include <QDir>
#include <QFile>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace bebal;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const QString kData = QStringLiteral(BEBAL_TEST_DATA "/sim/");
const QString kResources = QStringLiteral(BEBAL_SOURCE_DIR "/resources/worlds/");

/// Builds a scene from world text (includes resolved from disk relative to `fileName`).
std::expected<Scene, Diagnostics> buildText(const QString& text, Diagnostics* warnings = nullptr,
                                            const QString& fileName = u"t.world"_qs)
{
    auto world = WorldFile::parse(text, fileName);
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

/// One line per diagnostic (QCOMPARE then shows every message when they differ).
QString joined(const Diagnostics& diagnostics) { return messages(diagnostics).join(u'\n'); }

/// Only the warnings (notes left out), joined.
QString joinedWarnings(const Diagnostics& diagnostics)
{
    Diagnostics only;
    for (const Diagnostic& d : diagnostics)
        if (d.severity == Diagnostic::Severity::Warning)
            only << d;
    return joined(only);
}

/// Only the notes, as messages.
QStringList notes(const Diagnostics& diagnostics)
{
    Diagnostics only;
    for (const Diagnostic& d : diagnostics)
        if (d.severity == Diagnostic::Severity::Note)
            only << d;
    return messages(only);
}

/// The vertices of a polygon as "x y" strings rounded to 1e-9, sorted (start-independent).
QStringList corners(const Polygon& p)
{
    QStringList out;
    for (const Vec2& v : p.points)
        out << QStringLiteral("%1 %2").arg(std::round(v.x * 1e9) / 1e9 + 0.0).arg(std::round(v.y * 1e9) / 1e9 + 0.0);
    out.sort();
    return out;
}

double signedArea2(const Polygon& p)
{
    double twice = 0;
    for (size_t i = 0; i < p.points.size(); ++i)
        twice += p.points[i].cross(p.points[(i + 1) % p.points.size()]);
    return twice;
}

std::shared_ptr<const Program> compile(const QString& xml, const QString& vars, const QStringList& zones)
{
    auto doc = BehaviourDocument::parse(xml, u"t.xml"_qs);
    if (!doc) {
        qWarning() << doc.error().front().toString();
        return nullptr;
    }
    auto v = VarFile::parse(vars, u"t.var"_qs);
    if (!v)
        return nullptr;
    Validator::Options options;
    options.zones = zones;
    options.zonesKnown = true;
    auto program = Validator(Registry::createDefault(), options).compile(*doc, &*v);
    if (!program) {
        for (const Diagnostic& d : program.error())
            qWarning() << d.toString();
        return nullptr;
    }
    return *program;
}

} // namespace

class TestSceneBuilder : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void stage2And4PosesAndSizes_data()
    {
        QTest::addColumn<QString>("text");
        QTest::newRow("stage 2: pose [x y a], size [x y]") << u"model( pose [ 1 2 90 ] size [ 2 1 ] )"_qs;
        QTest::newRow("stage 4: pose [x y z a], size [x y z]") << u"model( pose [ 1 2 0 90 ] size [ 2 1 0.5 ] )"_qs;
    }
    void stage2And4PosesAndSizes()
    {
        QFETCH(QString, text);
        Diagnostics warnings;
        auto scene = buildText(text, &warnings);
        QVERIFY2(scene.has_value(), scene ? "" : qPrintable(messages(scene.error()).join(u'\n')));
        QCOMPARE(joined(warnings), QString());
        // A 2 × 1 box turned by 90° about (1, 2): x ∈ [0.5, 1.5], y ∈ [1, 3].
        QCOMPARE(scene->wallPolygons.size(), size_t(1));
        QCOMPARE(corners(scene->wallPolygons[0]), (QStringList{u"0.5 1"_qs, u"0.5 3"_qs, u"1.5 1"_qs, u"1.5 3"_qs}));
        QCOMPARE(scene->walls.size(), size_t(4));
        QVERIFY(signedArea2(scene->wallPolygons[0]) > 0);
    }

    void stage2RobotPoseAndRing()
    {
        // Stage 2 pioneer (tests/data/worlds/stage2): pose [x y a], scount/spose/sview sonar, polygons body.
        Diagnostics warnings;
        auto scene = SceneBuilder::load(kData + u"stage2/simple.world"_qs, &warnings);
        QVERIFY2(scene.has_value(), scene ? "" : qPrintable(messages(scene.error()).join(u'\n')));
        QCOMPARE(scene->robots.size(), 2);
        const RobotSpecScene& r = scene->robots[0];
        QCOMPARE(r.name, u"robot1"_qs);
        QCOMPARE(r.position, (Vec2{-6.5, -6.5}));
        QVERIFY(std::abs(r.heading - 45 * kDeg) < 1e-12);
        QCOMPARE(r.sonar.beams.size(), size_t(16));
        QCOMPARE(r.sonar.maxRange, 5.0);
        QVERIFY(std::abs(r.sonar.beams[3].angle - 10 * kDeg) < 1e-12);
        QCOMPARE(r.sonar.beams[3].origin, (Vec2{0.170, 0.025}));
        QVERIFY(r.laser.present);
        QCOMPARE(r.laser.samples, 361);
        QCOMPARE(r.laser.maxRange, 8.0);
        QVERIFY(!scene->robots[1].laser.present);
        QVERIFY(std::abs(scene->robots[1].heading - -135 * kDeg) < 1e-12);
        // The Stage 2 polygon (an octagon, 0.46 × 0.30) scaled to size [0.44 0.38], moved by origin [-0.04 0 0].
        QCOMPARE(r.shape.points.size(), size_t(8));
        double minX = 1e9, maxX = -1e9, minY = 1e9, maxY = -1e9;
        for (const Vec2& p : r.shape.points) {
            minX = std::min(minX, p.x);
            maxX = std::max(maxX, p.x);
            minY = std::min(minY, p.y);
            maxY = std::max(maxY, p.y);
        }
        QVERIFY(std::abs(minX - (-0.26)) < 1e-9 && std::abs(maxX - 0.18) < 1e-9);
        QVERIFY(std::abs(minY - (-0.19)) < 1e-9 && std::abs(maxY - 0.19) < 1e-9);
        // The block model with gripper_return 1.
        QCOMPARE(scene->objects.size(), 1);
        QCOMPARE(scene->objects[0].name, u"block1"_qs);
        QCOMPARE(scene->objects[0].colour, 0x00FF00u);
        // What the simulator does not model is reported once per property, at its first use.
        QCOMPARE(joinedWarnings(warnings),
                 QString(kData + u"stage2/map.inc:11:3: warning: property 'fiducial_return' of map is not simulated: ignored\n"_qs
                         + kData + u"stage2/pioneer.inc:38:3: warning: property 'mass' of pioneer2dx is not simulated: ignored (on 2 models)\n"_qs
                         + kData + u"stage2/simple.world:33:3: warning: property 'watchdog_timeout' of pioneer2dx is not simulated: ignored"_qs));
        // Stage's GUI settings are accepted with a note, never silently dropped.
        QCOMPARE(notes(warnings).size(), 8);
        QCOMPARE(notes(warnings).at(1), QString(kData + u"stage2/simple.world:8:1: note: 'gui_interval' is accepted and not needed here: "
                                                        "a Stage GUI setting; the studio's view has its own"_qs));
        // Unnamed models would get Stage 2's names; these are named, and keep Stage's as aliases.
        QCOMPARE(scene->stageVersion, 2);
        QCOMPARE(scene->robots[0].stageName, u"position:0"_qs);
        QCOMPARE(scene->robotIndex(u"position:1"_qs), 1);
    }

    void stage43WorldLoads()
    {
        Diagnostics warnings;
        auto scene = SceneBuilder::load(kData + u"stage4/simple.world"_qs, &warnings);
        QVERIFY2(scene.has_value(), scene ? "" : qPrintable(messages(scene.error()).join(u'\n')));
        QCOMPARE(joinedWarnings(warnings),
                 QString(kData + u"stage4/map.inc:16:3: warning: property 'fiducial_return' of floorplan is not simulated: ignored (on 3 models)\n"_qs
                         + kData + u"stage4/simple.world:55:3: warning: property 'localization' of pioneer2dx is not simulated: ignored (on 2 models)\n"_qs
                         + kData + u"stage4/simple.world:56:3: warning: property 'localization_origin' of pioneer2dx is not simulated: ignored (on 2 models)\n"_qs
                         + kData + u"stage4/pioneer.inc:67:3: warning: property 'mass' of pioneer2dx is not simulated: ignored (on 2 models)"_qs));
        QVERIFY(notes(warnings).contains(kData + u"stage4/simple.world:12:1: note: 'speedup' is accepted and not needed here: headless runs go as "
                                                 "fast as they can; the studio's speed control sets the pace"_qs));
        QVERIFY(notes(warnings).contains(kData + u"stage4/simple.world:13:1: note: 'threads' is accepted and not needed here: trials run on "
                                                 "worker threads: set THREADS in the .exp or --threads"_qs));
        QCOMPARE(scene->stageVersion, 4);
        QCOMPARE(scene->intervalSim, 0.1);
        QCOMPARE(scene->intervalReal, 0.02);
        QCOMPARE(scene->quitTime, 3600.0);
        QCOMPARE(scene->view.size, (Vec2{635, 666}));
        QCOMPARE(scene->view.scale, 37.481);
        QCOMPARE(scene->robots.size(), 2);
        for (const RobotSpecScene& r : scene->robots) {
            QVERIFY(r.sonar.present);
            QCOMPARE(r.sonar.beams.size(), size_t(16));
            QCOMPARE(r.sonar.maxRange, 5.0);
            QVERIFY(r.laser.present);
            QCOMPARE(r.laser.samples, 180);
            QCOMPARE(r.laser.fov, std::numbers::pi);
            QCOMPARE(r.laser.maxRange, 8.0);
            // velocity_bounds [-0.5 0.5 … -90 90], acceleration_bounds likewise.
            QCOMPARE(r.maxSpeed, 0.5);
            QVERIFY(std::abs(r.maxTurn - 90 * kDeg) < 1e-12);
            QCOMPARE(r.acceleration, 0.5);
        }
        const RobotSpecScene& r1 = scene->robots[0];
        QCOMPARE(r1.name, u"robot1"_qs);
        QCOMPARE(r1.position, (Vec2{-7, -7}));
        QVERIFY(std::abs(r1.heading - 45 * kDeg) < 1e-12);
        QCOMPARE(r1.colour, 0xFF0000u);
        QCOMPARE(scene->robots[1].colour, 0x0000FFu);
        // The ring sits at pose [0 0 -0.03 0]: transducer 3 at (0.170, 0.025), 10°.
        QCOMPARE(r1.sonar.beams[3].origin, (Vec2{0.170, 0.025}));
        QVERIFY(std::abs(r1.sonar.beams[12].angle - 170 * kDeg) < 1e-12);
        // The octagon body, 0.44 × 0.38, shifted by origin [-0.04 0 0 0].
        QCOMPARE(r1.shape.points.size(), size_t(8));
        double minX = 1e9, maxX = -1e9;
        for (const Vec2& p : r1.shape.points) {
            minX = std::min(minX, p.x);
            maxX = std::max(maxX, p.x);
        }
        QVERIFY(std::abs(minX - (-0.26)) < 1e-9 && std::abs(maxX - 0.18) < 1e-9);
        // Blocks: two movable 0.5 m boxes (the world's own `define block model`).
        QCOMPARE(scene->objects.size(), 2);
        QCOMPARE(scene->objects[0].colour, 0xFF0000u);
        QCOMPARE(scene->objects[1].colour, 0x00FF00u);
        QCOMPARE(corners(scene->objects[1].shape), (QStringList{u"-0.25 -0.25"_qs, u"-0.25 0.25"_qs, u"0.25 -0.25"_qs, u"0.25 0.25"_qs}));
        QVERIFY(std::abs(scene->objects[0].heading - std::numbers::pi) < 1e-12);
        // Zone.
        QCOMPARE(scene->zones.size(), 1);
        QCOMPARE(scene->zones[0].name, u"build_site"_qs);
        QCOMPARE(scene->zones[0].colour, 0xFFFF00u);
        QCOMPARE(scene->zones[0].size, (Vec2{2, 2}));
        QCOMPARE(scene->zones[0].position, (Vec2{5, 5}));
        QCOMPARE(scene->zoneIndex(u"BUILD_SITE"_qs), 0);
        // The floorplan: bitmap walls plus the boundary (map.inc's boundary 1), 16 × 16 m.
        QVERIFY(scene->walls.size() > 4);
        double extent = 0;
        for (const Segment& s : scene->walls)
            extent = std::max({extent, std::abs(s.a.x), std::abs(s.a.y), std::abs(s.b.x), std::abs(s.b.y)});
        QVERIFY(std::abs(extent - 8) < 1e-9);
    }

    void sonarGroups()
    {
        auto scene = SceneBuilder::load(kData + u"stage4/simple.world"_qs);
        QVERIFY(scene.has_value());
        const auto& s = scene->robots[0].sonar;
        using G = SonarGroup;
        const G expected[16] = {G::W, G::NW, G::NW, G::Front, G::Front, G::NE, G::NE, G::E,
                                G::E, G::SE, G::SE, G::Back,  G::Back,  G::SW, G::SW, G::W};
        QCOMPARE(s.groups.size(), size_t(16));
        for (int i = 0; i < 16; ++i)
            QVERIFY2(s.groups[static_cast<size_t>(i)] == static_cast<int>(expected[i]), qPrintable(QStringLiteral("beam %1").arg(i)));
    }

    void sonarGroupBoundaries_data()
    {
        QTest::addColumn<double>("angle");
        QTest::addColumn<int>("group");
        QTest::newRow("0") << 0.0 << int(SonarGroup::Front);
        QTest::newRow("20") << 20.0 << int(SonarGroup::Front);
        QTest::newRow("-20") << -20.0 << int(SonarGroup::Front);
        QTest::newRow("21") << 21.0 << int(SonarGroup::NW);
        QTest::newRow("70") << 70.0 << int(SonarGroup::NW);
        QTest::newRow("-70") << -70.0 << int(SonarGroup::NE);
        QTest::newRow("90") << 90.0 << int(SonarGroup::W);
        QTest::newRow("-90") << -90.0 << int(SonarGroup::E);
        QTest::newRow("130") << 130.0 << int(SonarGroup::SW);
        QTest::newRow("-150") << -150.0 << int(SonarGroup::SE);
        QTest::newRow("170") << 170.0 << int(SonarGroup::Back);
        QTest::newRow("-170") << -170.0 << int(SonarGroup::Back);
        QTest::newRow("180") << 180.0 << int(SonarGroup::Back);
        QTest::newRow("370 = 10") << 370.0 << int(SonarGroup::Front);
        QTest::newRow("-270 = 90") << -270.0 << int(SonarGroup::W);
    }
    void sonarGroupBoundaries()
    {
        QFETCH(double, angle);
        QFETCH(int, group);
        const QString text = QStringLiteral(R"(
define s sensor ( range [ 0 4 ] samples 1 )
position( name "r" ranger( s( pose [ 0.1 0 0 %1 ] ) ) )
)").arg(angle);
        auto scene = buildText(text);
        QVERIFY(scene.has_value());
        QCOMPARE(scene->robots[0].sonar.groups.size(), size_t(1));
        QCOMPARE(scene->robots[0].sonar.groups[0], group);
        QCOMPARE(scene->robots[0].sonar.maxRange, 4.0);
    }

    void unknownColourWarns()
    {
        Diagnostics warnings;
        auto scene = buildText(u"model( name \"b\" size [ 1 1 ] gripper_return 1 color \"gren\" )\nmodel( size [ 1 1 ] color \"DarkGreen\" pose [ 3 0 0 0 ] )\n"_qs, &warnings);
        QVERIFY(scene.has_value());
        QCOMPARE(joined(warnings), QString(u"t.world:1:53: warning: unknown colour 'gren' (did you mean 'green'?): using grey"_qs));
        QCOMPARE(scene->objects[0].colour, 0xBEBEBEu);
        // Names are case- and space-insensitive, greyN is N percent.
        QCOMPARE(colourFromName(u"Dark Green"_qs), std::optional<std::uint32_t>(0x006400));
        QCOMPARE(colourFromName(u"gray30"_qs), std::optional<std::uint32_t>(0x4D4D4D));
        QCOMPARE(colourFromName(u"grey100"_qs), std::optional<std::uint32_t>(0xFFFFFF));
        QCOMPARE(colourFromName(u"grey101"_qs), std::nullopt);
        QCOMPARE(colourFromName(u"nosuchcolour"_qs), std::nullopt);
        QCOMPARE(colourFromName(u"red3"_qs), std::optional<std::uint32_t>(0xCD0000));
        QCOMPARE(colourFromName(u"green4"_qs), std::optional<std::uint32_t>(0x008B00));
        QCOMPARE(colourFromName(u"orange3"_qs), std::optional<std::uint32_t>(0xCD8500));
        QCOMPARE(colourFromName(u"red5"_qs), std::nullopt);
        QCOMPARE(colourFromName(u"grey"_qs), std::optional<std::uint32_t>(0xBEBEBE));
        QCOMPARE(colourFromName(u"greyish"_qs), std::nullopt);
        // color_rgba [r g b a] in 0–1.
        auto rgba = buildText(u"model( size [ 1 1 ] gripper_return 1 color_rgba [ 1 0.5 0 1 ] )"_qs);
        QVERIFY(rgba.has_value());
        QCOMPARE(rgba->objects[0].colour, 0xFF8000u);
    }

    void randomColourIsPerModelAndDeterministic()
    {
        // Stage's color "random": each model its own colour, seeded by its name (any case).
        Diagnostics warnings;
        auto scene = buildText(u"define bot position ( size [ 0.1 0.1 0.1 ] color \"random\" )\n"
                               "bot ( name \"r0\" pose [ 0 0 0 0 ] )\nbot ( name \"r1\" pose [ 1 0 0 0 ] )\n"
                               "bot ( pose [ 2 0 0 0 ] )\nbot ( name \"r0b\" pose [ 3 0 0 0 ] color \"Random\" )\n"
                               "zone ( name \"z\" pose [ 5 5 0 0 ] color \"RANDOM\" )\n"
                               "model ( name \"box\" size [ 0.2 0.2 ] gripper_return 1 pose [ 0 5 0 0 ] color \"random\" )\n"_qs,
                               &warnings);
        QVERIFY(scene.has_value());
        QCOMPARE(joinedWarnings(warnings), QString());
        QCOMPARE(scene->robots.size(), 4);
        // Values of the documented hash (FNV-1a 64 of the UTF-8 name, splitmix64 finaliser, HSV).
        QCOMPARE(scene->robots[0].colour, 0x65BC2Bu);
        QCOMPARE(scene->robots[1].colour, 0xDE4AC1u);
        QCOMPARE(scene->robots[2].name, QString(u"position:2"_qs));
        QCOMPARE(scene->robots[2].colour, randomColour(u"position:2"_qs));
        QCOMPARE(scene->robots[3].colour, randomColour(u"r0b"_qs));
        QCOMPARE(scene->zones[0].colour, randomColour(u"z"_qs));
        QCOMPARE(scene->objects[0].colour, randomColour(u"box"_qs));
        QCOMPARE(randomColour(u"robot1"_qs), 0x49D7B7u);
        QCOMPARE(randomColour(u"position:0"_qs), 0x81C90Au);
        // Built again: the same colours.
        auto again = buildText(u"define bot position ( color \"random\" )\nbot ( name \"r0\" )\n"_qs);
        QVERIFY(again.has_value());
        QCOMPARE(again->robots[0].colour, 0x65BC2Bu);
        QVERIFY(isRandomColourName(u" Ran dom"_qs));
        QVERIFY(!isRandomColourName(u"randomly"_qs));
        QCOMPARE(colourFromName(u"random"_qs), std::nullopt);
        // A swarm of 1000 gets 1000 different colours, none grey (saturation >= 60 %) or dark.
        QSet<std::uint32_t> seen;
        for (int i = 0; i < 1000; ++i) {
            const std::uint32_t c = randomColour(QStringLiteral("r%1").arg(i));
            const int r = int(c >> 16), g = int((c >> 8) & 0xFF), b = int(c & 0xFF);
            const int hi = std::max({r, g, b}), lo = std::min({r, g, b});
            QVERIFY2(hi >= 179 && hi <= 242, qPrintable(QString::number(c, 16)));
            QVERIFY2(hi - lo >= hi * 59 / 100, qPrintable(QString::number(c, 16)));
            seen.insert(c);
        }
        QCOMPARE(seen.size(), 1000);
    }

    void randomColourInACameraIsRefused()
    {
        Diagnostics warnings;
        auto scene = buildText(u"position ( name \"r\" blobfinder ( colors [ \"red\" \"random\" ] ) )\n"_qs, &warnings);
        QVERIFY(scene.has_value());
        QCOMPARE(joinedWarnings(warnings), QString(u"t.world:1:49: warning: a camera channel needs a named colour: \"random\" gives each "
                                                   "model its own colour, so it would match none: ignored"_qs));
        QCOMPARE(scene->robots[0].camera.colours, std::vector<std::uint32_t>{0xFF0000});
    }

    void blockPolygonsScaledToSize()
    {
        // A triangle written in arbitrary units fills the model's 1 × 0.5 box, centred on its pose.
        auto scene = buildText(uR"(
model
(
  name "wedge"
  pose [ 2 0 0 0 ]
  size [ 1 0.5 0.2 ]
  block( points 3 point[0] [ 0 0 ] point[1] [ 10 0 ] point[2] [ 0 4 ] z [ 0 1 ] )
)
model
(
  name "movable"
  size [ 0.4 0.2 ]
  gripper_return 1
  block( points 4 point[0] [ 1 1 ] point[1] [ 1 3 ] point[2] [ 5 3 ] point[3] [ 5 1 ] )
)
)"_qs);
        QVERIFY2(scene.has_value(), scene ? "" : qPrintable(messages(scene.error()).join(u'\n')));
        QCOMPARE(scene->wallPolygons.size(), size_t(1));
        QCOMPARE(corners(scene->wallPolygons[0]), (QStringList{u"1.5 -0.25"_qs, u"1.5 0.25"_qs, u"2.5 -0.25"_qs}));
        QVERIFY(signedArea2(scene->wallPolygons[0]) > 0);
        QCOMPARE(scene->objects.size(), 1);
        // Written clockwise: stored counter-clockwise.
        QCOMPARE(corners(scene->objects[0].shape), (QStringList{u"-0.2 -0.1"_qs, u"-0.2 0.1"_qs, u"0.2 -0.1"_qs, u"0.2 0.1"_qs}));
        QVERIFY(signedArea2(scene->objects[0].shape) > 0);
        QVERIFY(std::abs(scene->objects[0].radius - std::hypot(0.2, 0.1)) < 1e-12);
    }

    void blockMissingPointIsAnError()
    {
        auto scene = buildText(u"model( size [ 1 1 ]\n  block( points 3 point[0] [ 0 0 ] point[1] [ 1 0 ] ) )"_qs);
        QVERIFY(!scene.has_value());
        QCOMPARE(messages(scene.error()), QStringList{u"t.world:2:3: block declares 3 points but point[2] is missing"_qs});
    }

    void redefinedBlockStillShapesModels()
    {
        // Stage's simple.world says `define block model (…)`; bodies defined after it keep their shapes.
        auto scene = buildText(uR"(
define block model ( size [ 0.5 0.5 0.5 ] gripper_return 1 )
define wedge model ( size [ 1 1 ] block( points 3 point[0] [ 0 0 ] point[1] [ 1 0 ] point[2] [ 0 1 ] ) )
wedge( pose [ 3 3 0 0 ] )
block( pose [ 0 0 0 0 ] )
)"_qs);
        QVERIFY2(scene.has_value(), scene ? "" : qPrintable(messages(scene.error()).join(u'\n')));
        QCOMPARE(scene->objects.size(), 1); // only the top-level block, not the wedge's outline
        QCOMPARE(scene->wallPolygons.size(), size_t(1));
        QCOMPARE(scene->wallPolygons[0].points.size(), size_t(3));
    }

    void zonesRegistered()
    {
        Diagnostics warnings;
        auto scene = buildText(QStringLiteral(R"(include "%1bebal/map.inc"
zone( name "build_site" color "yellow" size [ 3 1 0.01 ] pose [ 5 -5 0 90 ] )
zone( name "Home" pose [ -4 4 0 0 ] )
)").arg(kResources), &warnings);
        QVERIFY2(scene.has_value(), scene ? "" : qPrintable(messages(scene.error()).join(u'\n')));
        QCOMPARE(joined(warnings), QString());
        QCOMPARE(scene->zones.size(), 2);
        QCOMPARE(scene->zones[0].name, u"build_site"_qs);
        QCOMPARE(scene->zones[0].size, (Vec2{3, 1}));
        QVERIFY(std::abs(scene->zones[0].heading - std::numbers::pi / 2) < 1e-12);
        QCOMPARE(scene->zones[1].size, (Vec2{2, 2})); // the define's size
        QCOMPARE(scene->zoneIndex(u"BUILD_SITE"_qs), 0);
        QCOMPARE(scene->zoneIndex(u"HOME"_qs), 1);
        QCOMPARE(scene->zoneIndex(u"NOWHERE"_qs), -1);
        // Zones are not walls.
        QVERIFY(scene->walls.empty());
        World world(*scene, 1);
        QVERIFY(!world.inZone(0, {5.6, -5})); // turned by 90°: 1 m wide along x, 3 m along y
        QVERIFY(world.inZone(0, {5.4, -6.4}));
        QVERIFY(world.inZone(1, {-3.1, 4.9}));
    }

    void brokenBitmapPathIsAnError()
    {
        auto scene = buildText(u"size [ 10 10 ]\nfloorplan\n(\n  size [ 10 10 0.5 ]\n  bitmap \"nowhere/cave.png\"\n)\n"_qs, nullptr,
                               kData + u"t.world"_qs);
        QVERIFY(!scene.has_value());
        QCOMPARE(scene.error().size(), 1);
        const Diagnostic& d = scene.error()[0];
        QCOMPARE(d.file, kData + u"t.world"_qs);
        QCOMPARE(d.line, 5);
        QCOMPARE(d.column, 3);
        QCOMPARE(d.message, QStringLiteral("map bitmap '%1' not found").arg(QDir::cleanPath(kData + u"nowhere/cave.png"_qs)));
    }

    void bitmapRelativeToTheFileThatNamesIt()
    {
        // A define in an include in another folder names its bitmap relative to that include.
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QVERIFY(QDir(dir.path()).mkpath(u"inc/maps"_qs));
        QVERIFY(QFile::copy(kData + u"onepixelwall.png"_qs, dir.filePath(u"inc/maps/wall.png"_qs)));
        QFile inc(dir.filePath(u"inc/walls.inc"_qs));
        QVERIFY(inc.open(QIODevice::WriteOnly));
        inc.write("define wallmap floorplan ( bitmap \"maps/wall.png\" size [ 10 10 1 ] )\n");
        inc.close();
        QFile world(dir.filePath(u"w.world"_qs));
        QVERIFY(world.open(QIODevice::WriteOnly));
        world.write("include \"inc/walls.inc\"\nwallmap( pose [ 1 0 0 0 ] )\nwallmap( pose [ 0 0 0 90 ] )\n");
        world.close();
        Diagnostics warnings;
        auto scene = SceneBuilder::load(dir.filePath(u"w.world"_qs), &warnings);
        QVERIFY2(scene.has_value(), scene ? "" : qPrintable(messages(scene.error()).join(u'\n')));
        // Two maps of one 1-px column each: x ∈ [1, 1.05] and, turned by 90°, y ∈ [0, 0.05].
        double minX = 1e9, maxX = -1e9, minY = 1e9, maxY = -1e9;
        QCOMPARE(scene->wallPolygons.size(), size_t(2));
        for (const Vec2& p : scene->wallPolygons[0].points) {
            minX = std::min(minX, p.x);
            maxX = std::max(maxX, p.x);
        }
        QVERIFY(std::abs(minX - 1.0) < 1e-9 && std::abs(maxX - 1.05) < 1e-9);
        for (const Vec2& p : scene->wallPolygons[1].points) {
            minY = std::min(minY, p.y);
            maxY = std::max(maxY, p.y);
        }
        QVERIFY2(std::abs(minY - 0.0) < 1e-9 && std::abs(maxY - 0.05) < 1e-9, qPrintable(QStringLiteral("%1 %2").arg(minY).arg(maxY)));
    }

    void resourceIncludesBuildTheSpecRobot()
    {
        Diagnostics warnings;
        auto scene = buildText(QStringLiteral(R"(include "%1bebal/pioneer.inc"
include "%1bebal/devices.inc"
bebal_pioneer( name "r" pose [ 1 2 0 30 ] bebal_sick( pose [ 0.05 0 0 0 ] ) bebal_camera( pose [ 0.2 0 0 0 ] colors [ "green" "red" ] ) bebal_gripper( pose [ 0.22 0 0 0 ] ) )
bebal_block( pose [ 3 3 0 0 ] )
)").arg(kResources), &warnings);
        QVERIFY2(scene.has_value(), scene ? "" : qPrintable(messages(scene.error()).join(u'\n')));
        QCOMPARE(joined(warnings), QString());
        const RobotSpecScene& r = scene->robots[0];
        QCOMPARE(r.sonar.beams.size(), size_t(16));
        QCOMPARE(r.laser.samples, 181);
        QCOMPARE(r.laser.origin, (Vec2{0.05, 0}));
        QVERIFY(r.camera.present);
        QCOMPARE(r.camera.width, 80);
        QCOMPARE(r.camera.height, 60);
        QVERIFY(std::abs(r.camera.fov - 60 * kDeg) < 1e-12);
        QCOMPARE(r.camera.colours, (std::vector<std::uint32_t>{0x00FF00, 0xFF0000}));
        QVERIFY(r.gripper.present);
        QCOMPARE(r.gripper.origin, (Vec2{0.22, 0}));
        QCOMPARE(r.gripper.reach, 0.20);
        QCOMPARE(r.gripper.width, 0.30);
        QCOMPARE(r.maxSpeed, 1.0);
        QVERIFY(std::abs(r.maxTurn - 100 * kDeg) < 1e-12);
        QCOMPARE(corners(r.shape), (QStringList{u"-0.22 -0.19"_qs, u"-0.22 0.19"_qs, u"0.22 -0.19"_qs, u"0.22 0.19"_qs}));
        QCOMPARE(scene->objects.size(), 1);
        QCOMPARE(scene->objects[0].colour, 0x00FF00u);
    }

    void unknownModelsAndPropertiesWarn()
    {
        Diagnostics warnings;
        auto scene = buildText(u"model( size [ 1 1 ] wobble 3 )\nfiducial( pose [ 0 0 0 0 ] )\n"_qs, &warnings);
        QVERIFY(scene.has_value());
        QCOMPARE(messages(warnings), (QStringList{u"t.world:2:1: warning: fiducial models are not simulated here: ignored"_qs,
                                                 u"t.world:1:21: warning: property 'wobble' of model is not simulated: ignored"_qs}));
    }

    void badNumbersAreErrors()
    {
        auto scene = buildText(u"interval_sim 0\nmodel( size [ 1 x ] )\n"_qs);
        QVERIFY(!scene.has_value());
        const QStringList m = messages(scene.error());
        QCOMPARE(m.size(), 2);
        QCOMPARE(m[0], u"t.world:1:1: interval_sim must be between 1 and 1000 ms per step, got 0"_qs);
        QVERIFY2(m[1].startsWith(u"t.world:2:17: "_qs), qPrintable(m[1]));
    }

    void allSensorsKey()
    {
        Diagnostics warnings;
        auto off = buildText(u"model( size [ 1 1 ] )\n"_qs, &warnings);
        QVERIFY(off.has_value());
        QVERIFY(!off->allSensors);
        auto on = buildText(u"bebal_all_sensors 1\nmodel( size [ 1 1 ] )\n"_qs, &warnings);
        QVERIFY(on.has_value());
        QVERIFY(on->allSensors);
        QVERIFY(warnings.isEmpty());
        auto bad = buildText(u"\n  bebal_all_sensors 2\n"_qs);
        QVERIFY(!bad.has_value());
        QCOMPARE(messages(bad.error()),
                 (QStringList{u"t.world:2:3: bebal_all_sensors must be 0 (sensors computed when read) or 1 (every sensor every step), got 2"_qs}));
    }

    void stage43WorldDrives()
    {
        // A sonar/laser avoid-and-wander controller drives robot1 of the Stage-4.3-style world.
        auto scene = SceneBuilder::load(kData + u"stage4/simple.world"_qs);
        QVERIFY(scene.has_value());
        const QString xml = uR"(<?xml version="1.0"?>
<bbl><Robots><Robot name="robot1" host="localhost" port="6665"/></Robots><Behaviours>
<Behaviour name="turn_away"><Conditions><Condition type="laser"><Constraint value="LASER_DIRECTION_FRONT"/><Constraint value="LASER_MIN_RANGE_SMALLER_THAN"/><Constraint value="0.8"/></Condition></Conditions>
  <Calls><Call behaviour="move"><Argument value="0"/><Argument value="60"/></Call></Calls></Behaviour>
<Behaviour name="avoid_left"><Conditions><Condition type="sonar"><Constraint value="SONAR_DIRECTION_NW"/><Constraint value="SONAR_MIN_RANGE_SMALLER_THAN"/><Constraint value="0.6"/></Condition></Conditions>
  <Calls><Call behaviour="move"><Argument value="0.2"/><Argument value="-40"/></Call></Calls></Behaviour>
<Behaviour name="avoid_right"><Conditions><Condition type="sonar"><Constraint value="SONAR_DIRECTION_NE"/><Constraint value="SONAR_MIN_RANGE_SMALLER_THAN"/><Constraint value="0.6"/></Condition></Conditions>
  <Calls><Call behaviour="move"><Argument value="0.2"/><Argument value="40"/></Call></Calls></Behaviour>
<Behaviour name="wander"><Conditions><Condition type="laser"><Constraint value="LASER_DIRECTION_ALL"/><Constraint value="LASER_MIN_RANGE_GREATER_THAN"/><Constraint value="0"/></Condition></Conditions>
  <Calls><Call behaviour="move"><Argument value="0.5"/><Argument value="0"/></Call></Calls></Behaviour>
</Behaviours></bbl>)"_qs;
        auto program = compile(xml, QString(), {u"BUILD_SITE"_qs});
        QVERIFY(program);
        auto setup = std::make_shared<TrialSetup>();
        setup->scene = std::make_shared<const Scene>(*scene);
        setup->program = program;
        setup->robotOfController = {scene->robotIndex(u"robot1"_qs)};
        setup->interval = scene->intervalSim;
        setup->maxSimTime = 60;
        Trial trial(setup, {}, 1);
        const TrialMetrics m = trial.run();
        QVERIFY(std::abs(m.actualRuntime - 60) < 1e-9);
        QVERIFY2(m.distance > 5, qPrintable(QString::number(m.distance)));
        QVERIFY2(m.collisions <= 3, qPrintable(QString::number(m.collisions)));
        const auto& counts = trial.controller(0).activeCounts();
        QVERIFY(counts[static_cast<size_t>(program->behaviourIndex(u"wander"_qs))] > 100);
        QVERIFY(counts[static_cast<size_t>(program->behaviourIndex(u"turn_away"_qs))] > 0);
        // Still inside the 16 × 16 m map.
        const Vec2 p = trial.world().robot(0).position();
        QVERIFY(std::abs(p.x) < 8 && std::abs(p.y) < 8);
    }
};

QTEST_GUILESS_MAIN(TestSceneBuilder)
#include "tst_scenebuilder.moc"
