#include "core/control/program.h"
#include "core/control/random.h"
#include "core/control/registry.h"
#include "core/control/validator.h"
#include "core/experiment/trial.h"
#include "core/formats/behaviourdocument.h"
#include "core/formats/varfile.h"
#include "core/sim/bodygrid.h"
#include "core/sim/clearancemap.h"
#include "core/sim/mapbuilder.h"
#include "core/sim/snapshot.h"
#include "core/sim/scenebuilder.h"
#include "core/sim/simrobot.h"
#include "core/sim/world.h"
#include "core/sim/world_internal.h"
#include "testobjects.h"

#include <QTest>


#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <numbers>
#include <thread>

using namespace bebal;

// Counts heap allocations through operator new while `g_counting` is set (the step-is-
// allocation-free test). Box2D allocates with malloc from its own pools, not counted here.
namespace {

using bebal::testing::block;
using bebal::testing::rectangle;
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
} // namespace

void* operator new(std::size_t size)
{
    if (g_counting.load(std::memory_order_relaxed))
        g_allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(size ? size : 1))
        return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = std::numbers::pi / 180.0;
const QString kData = QStringLiteral(BEBAL_TEST_DATA "/sim/");

/// The Pioneer 2DX sonar ring: x, y (m), heading (degrees), and the group each belongs to.
struct SonarPose {
    double x, y, a;
    SonarGroup group;
};
const SonarPose kSonars[16] = {
    {0.075, 0.130, 90, SonarGroup::W},       {0.115, 0.115, 50, SonarGroup::NW},     {0.150, 0.080, 30, SonarGroup::NW},
    {0.170, 0.025, 10, SonarGroup::Front},   {0.170, -0.025, -10, SonarGroup::Front}, {0.150, -0.080, -30, SonarGroup::NE},
    {0.115, -0.115, -50, SonarGroup::NE},    {0.075, -0.130, -90, SonarGroup::E},     {-0.155, -0.130, -90, SonarGroup::E},
    {-0.195, -0.115, -130, SonarGroup::SE},  {-0.200, -0.080, -150, SonarGroup::SE},  {-0.210, -0.025, -170, SonarGroup::Back},
    {-0.210, 0.025, 170, SonarGroup::Back},  {-0.200, 0.080, 150, SonarGroup::SW},    {-0.195, 0.115, 130, SonarGroup::SW},
    {-0.155, 0.130, 90, SonarGroup::W},
};

/// A Pioneer-2DX-like robot (0.44 × 0.38 m) with every device, as bebal-pioneer.inc and
/// bebal-devices.inc describe it: sonar ring, laser at (0.05, 0), camera at (0.2, 0), gripper at (0.22, 0).
RobotSpecScene pioneer(const QString& name, Vec2 position, double heading)
{
    RobotSpecScene r;
    r.name = name;
    r.position = position;
    r.heading = heading;
    r.shape = rectangle({0.22, 0.19});
    r.radius = std::hypot(0.22, 0.19);
    r.sonar.present = true;
    for (const SonarPose& s : kSonars) {
        r.sonar.beams.push_back(Beam{{s.x, s.y}, s.a * kDeg});
        r.sonar.groups.push_back(static_cast<int>(s.group));
    }
    r.sonar.maxRange = 5;
    r.laser.present = true;
    r.laser.origin = {0.05, 0};
    r.laser.samples = 181;
    r.laser.maxRange = 8;
    r.camera.present = true;
    r.camera.origin = {0.2, 0};
    r.gripper.present = true;
    r.gripper.origin = {0.22, 0};
    r.gripper.reach = 0.2;
    r.gripper.width = 0.3;
    return r;
}

/// Adds a static box (four wall segments and the loop) centred at `centre`.
void addWallBox(Scene& scene, Vec2 centre, Vec2 half)
{
    const Polygon p = rectangle(half, centre);
    for (size_t i = 0; i < 4; ++i)
        scene.walls.push_back(Segment{p.points[i], p.points[(i + 1) % 4]});
    scene.wallPolygons.push_back(p);
}

/// An empty square arena [-half, half]² closed by four walls.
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

/// Distance from `o` (inside) along unit `d` to the walls of the arena [-half, half]².
double boxDistance(Vec2 o, Vec2 d, double half)
{
    double t = kInf;
    if (d.x > 0)
        t = std::min(t, (half - o.x) / d.x);
    if (d.x < 0)
        t = std::min(t, (-half - o.x) / d.x);
    if (d.y > 0)
        t = std::min(t, (half - o.y) / d.y);
    if (d.y < 0)
        t = std::min(t, (-half - o.y) / d.y);
    return t;
}

Vec2 unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

/// Distance along the ray from outside to the axis-aligned square of half size `half` at `c` (slabs), or +inf.
double rayBox(Vec2 o, Vec2 d, Vec2 c, double half)
{
    double t0 = 0, t1 = kInf;
    for (int axis = 0; axis < 2; ++axis) {
        const double oo = axis ? o.y : o.x, dd = axis ? d.y : d.x, lo = (axis ? c.y : c.x) - half, hi = (axis ? c.y : c.x) + half;
        if (dd == 0) {
            if (oo < lo || oo > hi)
                return kInf;
            continue;
        }
        double a = (lo - oo) / dd, b = (hi - oo) / dd;
        if (a > b)
            std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
    }
    return t0 <= t1 ? t0 : kInf;
}

/// Distance from point p to segment ab.
double pointSegment(Vec2 p, Vec2 a, Vec2 b)
{
    const Vec2 e = b - a;
    const double s = std::clamp((p - a).dot(e) / e.lengthSquared(), 0.0, 1.0);
    return (p - (a + e * s)).length();
}

bool finite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

QString describe(Vec2 p) { return QStringLiteral("(%1, %2)").arg(p.x, 0, 'g', 17).arg(p.y, 0, 'g', 17); }

/// Wraps behaviours in a document naming robots r1 … rN and compiles it against `zones`.
std::shared_ptr<const Program> compile(const QString& behaviours, const QString& vars, int robots = 1,
                                       const QStringList& zones = {}, QStringList robotNames = {})
{
    if (robotNames.isEmpty())
        for (int i = 0; i < robots; ++i)
            robotNames << QStringLiteral("r%1").arg(i + 1);
    QString robotXml;
    for (int i = 0; i < robotNames.size(); ++i)
        robotXml += QStringLiteral(R"(<Robot name="%1" host="localhost" port="%2"/>)").arg(robotNames[i]).arg(6665 + i);
    const QString xml = QStringLiteral(R"(<?xml version="1.0"?>
<bbl><Robots>%1</Robots><Behaviours>%2</Behaviours></bbl>)").arg(robotXml, behaviours);
    auto doc = BehaviourDocument::parse(xml, u"t.xml"_qs);
    if (!doc) {
        qWarning() << doc.error().front().toString();
        return nullptr;
    }
    auto v = VarFile::parse(vars, u"t.var"_qs);
    if (!v) {
        qWarning() << v.error().front().toString();
        return nullptr;
    }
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

std::shared_ptr<const TrialSetup> makeSetup(const Scene& scene, std::shared_ptr<const Program> program, double maxSimTime)
{
    auto setup = std::make_shared<TrialSetup>();
    setup->scene = std::make_shared<const Scene>(scene);
    setup->program = program;
    for (const RobotSpec& r : program->robots)
        setup->robotOfController.push_back(scene.robotIndex(r.name));
    for (const QString& z : program->zoneNames)
        setup->zoneMap.push_back(scene.zoneIndex(z));
    setup->interval = scene.intervalSim;
    setup->maxSimTime = maxSimTime;
    return setup;
}

/// FNV-1a over the bit patterns of every robot's x, y and heading.
struct TrailHash {
    std::uint64_t h = 0xcbf29ce484222325ull;
    void add(double v)
    {
        const auto bits = std::bit_cast<std::uint64_t>(v);
        for (int i = 0; i < 8; ++i) {
            h ^= (bits >> (8 * i)) & 0xFF;
            h *= 0x100000001b3ull;
        }
    }
    void add(const World& w)
    {
        for (int i = 0; i < w.robotCount(); ++i) {
            add(w.robot(i).position().x);
            add(w.robot(i).position().y);
            add(w.robot(i).heading());
        }
        for (int i = 0; i < w.objectCount(); ++i) {
            add(w.object(i).position.x);
            add(w.object(i).position.y);
        }
    }
};

QString sonarCond(const char* dir, const char* cmp, const char* value)
{
    return QStringLiteral(R"(<Condition type="sonar"><Constraint value="SONAR_DIRECTION_%1"/><Constraint value="SONAR_MIN_RANGE_%2"/><Constraint value="%3"/></Condition>)")
        .arg(QLatin1String(dir), QLatin1String(cmp), QLatin1String(value));
}
QString laserCond(const char* dir, const char* cmp, const char* value)
{
    return QStringLiteral(R"(<Condition type="laser"><Constraint value="LASER_DIRECTION_%1"/><Constraint value="LASER_%2"/><Constraint value="%3"/></Condition>)")
        .arg(QLatin1String(dir), QLatin1String(cmp), QLatin1String(value));
}
QString gripperCond(const char* state)
{
    return QStringLiteral(R"(<Condition type="gripper"><Constraint value="GRIPPER_%1"/></Condition>)").arg(QLatin1String(state));
}
QString timeCond(const char* value)
{
    return QStringLiteral(R"(<Condition type="simulation"><Constraint value="SIM_TIME_GREATER_THAN"/><Constraint value="%1"/></Condition>)")
        .arg(QLatin1String(value));
}
QString call(const char* behaviour, std::initializer_list<const char*> args)
{
    QString c = QStringLiteral(R"(<Call behaviour="%1">)").arg(QLatin1String(behaviour));
    for (const char* a : args)
        c += QStringLiteral(R"(<Argument value="%1"/>)").arg(QLatin1String(a));
    return c + QStringLiteral("</Call>");
}
QString behaviour(const char* name, const QString& conditions, const QString& calls)
{
    QString b = QStringLiteral(R"(<Behaviour name="%1">)").arg(QLatin1String(name));
    if (!conditions.isEmpty())
        b += QStringLiteral("<Conditions>") + conditions + QStringLiteral("</Conditions>");
    return b + QStringLiteral("<Calls>") + calls + QStringLiteral("</Calls></Behaviour>");
}

/// The soak and determinism controller: every variable reaches a move, a wait or a threshold.
const QStringList kSoakVariables{u"VAR_MIN"_qs,   u"VAR_BACK"_qs,  u"VAR_TURN"_qs,  u"VAR_SPEED"_qs, u"VAR_SIDE"_qs,
                                 u"VAR_LASER"_qs, u"VAR_WANDER"_qs, u"VAR_T"_qs,    u"VAR_WAIT_A"_qs, u"VAR_WAIT_B"_qs};
QString soakBehaviours()
{
    return behaviour("grab", gripperCond("BEAM_BROKEN") + gripperCond("IS_OPEN"), call("gripper", {"GRIPPER_CLOSE"}))
         + behaviour("drop", gripperCond("HOLDING_OBJECT") + timeCond("VAR_T"), call("gripper", {"GRIPPER_OPEN"}) + call("move", {"VAR_BACK", "VAR_TURN"}))
         + behaviour("pause", laserCond("FRONT", "ROBOT_MIN_RANGE_SMALLER_THAN", "VAR_MIN"), call("random_wait", {"VAR_WAIT_A", "VAR_WAIT_B"}))
         + QStringLiteral(R"(<Behaviour name="approach_block" type="custom"><Conditions>)") + gripperCond("NOT_HOLDING_OBJECT")
         + QStringLiteral(R"(<Condition type="blob"><Constraint value="COLOR_GREEN"/></Condition></Conditions></Behaviour>)")
         + behaviour("avoid", sonarCond("FRONT", "SMALLER_THAN", "VAR_MIN"), call("move", {"VAR_BACK", "VAR_TURN"}))
         + behaviour("left", sonarCond("NW", "SMALLER_THAN", "VAR_SIDE"), call("move", {"VAR_SPEED", "-40"}))
         + behaviour("right", sonarCond("NE", "SMALLER_THAN", "VAR_SIDE"), call("move", {"VAR_SPEED", "VAR_TURN"}))
         + behaviour("wander", laserCond("ALL", "MIN_RANGE_GREATER_THAN", "VAR_LASER"), call("move", {"VAR_SPEED", "VAR_WANDER"}))
         + behaviour("spin", timeCond("0"), call("move", {"VAR_WANDER", "VAR_SPEED"}));
}
QString soakVars()
{
    QString text;
    for (const QString& v : kSoakVariables)
        text += v + QStringLiteral(" 1\n");
    return text;
}

/// The soak arena: 8 × 8 m, two pillars, three blocks, a zone, two robots with every device.
Scene soakScene(double sonarNoise = 0)
{
    Scene s = arena(4);
    addWallBox(s, {1.5, 1.5}, {0.3, 0.3});
    addWallBox(s, {-1.5, 0.5}, {0.01, 1.0});
    s.objects << block(u"b1"_qs, {0, 2}) << block(u"b2"_qs, {2, -2}, 0xFF0000) << block(u"b3"_qs, {-2.5, -2.5});
    ZoneSpec z;
    z.name = u"site"_qs;
    z.position = {-3, 3};
    z.size = {1.5, 1.5};
    s.zones << z;
    s.robots << pioneer(u"r1"_qs, {-2, -1}, 0.3) << pioneer(u"r2"_qs, {2, 0.5}, 2.5);
    for (RobotSpecScene& r : s.robots) {
        r.sonar.noise = sonarNoise;
        r.laser.noise = sonarNoise;
    }
    return s;
}

/// Runs one soak trial; returns its trail hash. `inside` becomes false if anything left the
/// arena, `finiteAll` if any pose was not finite.
std::uint64_t runTrial(const std::shared_ptr<const TrialSetup>& setup, std::vector<double> vars, std::uint64_t seed, int steps,
                       double half, bool* inside = nullptr, bool* finiteAll = nullptr)
{
    Trial trial(setup, std::move(vars), seed);
    TrailHash hash;
    for (int i = 0; i < steps && trial.step(); ++i) {
        const World& w = trial.world();
        hash.add(w);
        for (int r = 0; r < w.robotCount(); ++r) {
            const Vec2 p = w.robot(r).position();
            if (finiteAll && (!finite(p) || !std::isfinite(w.robot(r).heading())))
                *finiteAll = false;
            if (inside && !(std::abs(p.x) < half && std::abs(p.y) < half))
                *inside = false;
        }
        for (int o = 0; o < w.objectCount(); ++o) {
            const Vec2 p = w.object(o).position;
            if (finiteAll && (!finite(p) || !std::isfinite(w.object(o).heading)))
                *finiteAll = false;
            if (inside && !(std::abs(p.x) < half && std::abs(p.y) < half))
                *inside = false;
        }
    }
    return hash.h;
}

} // namespace

class TestWorld : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void box2dTimersAreFree()
    {
        // The build puts the b2Timer replacement in only where its configure probe saw it take
        // effect; at run time the library this test loaded must agree (e.g. not a -Bsymbolic build).
        QCOMPARE(World::box2dTimersAreFree(), World::box2dTimersReplaced());
        if (!World::box2dTimersReplaced())
            qWarning("Box2D's profiling timers are active in this build (the replacement does not take effect here)");
    }

    void toiShortcutChangesNothing()
    {
        // The time-of-impact shortcut (core/sim/box2dtoireplacement.h) is in only where its
        // configure probe saw it take effect, and the library loaded here must agree. It answers
        // "no impact" only where Box2D's own function could not find one, so a whole soak trial
        // (walls, blocks pushed, grasped and dropped, noise) is bit for bit the same without it.
        QCOMPARE(World::box2dToiShortcutWorks(), World::box2dToiShortcutReplaced());
        if (!World::box2dToiShortcutReplaced())
            QSKIP("the time-of-impact shortcut does not take effect with this Box2D");
        auto program = compile(soakBehaviours(), soakVars(), 2);
        QVERIFY(program);
        auto setup = makeSetup(soakScene(0.02), program, 0);
        const std::vector<double> vars{0.6, -0.3, 50, 0.8, 0.5, 1.5, 10, 2, 0.5, 2};
        Trial fast(setup, vars, 5), full(setup, vars, 5);
        long long shortcuts = 0, library = 0, libraryOnly = 0;
        int grasped = 0;
        for (int step = 0; step < 3000; ++step) {
            const auto before = World::toiCalls();
            fast.step();
            const auto between = World::toiCalls();
            World::setToiShortcut(false);
            full.step();
            World::setToiShortcut(true);
            const auto after = World::toiCalls();
            shortcuts += between.first - before.first;
            library += between.second - before.second;
            libraryOnly += after.second - between.second;
            QCOMPARE(after.first, between.first); // off means off
            for (int r = 0; r < 2; ++r) {
                QCOMPARE(fast.world().robot(r).position().x, full.world().robot(r).position().x);
                QCOMPARE(fast.world().robot(r).position().y, full.world().robot(r).position().y);
                QCOMPARE(fast.world().robot(r).heading(), full.world().robot(r).heading());
                QCOMPARE(fast.world().robot(r).collisions(), full.world().robot(r).collisions());
            }
            for (int o = 0; o < fast.world().objectCount(); ++o) {
                QCOMPARE(fast.world().object(o).position.x, full.world().object(o).position.x);
                QCOMPARE(fast.world().object(o).position.y, full.world().object(o).position.y);
            }
            grasped += fast.world().blocksHeld();
        }
        QVERIFY(grasped > 0);
        // Both paths were taken, and the run without the shortcut asked Box2D every time.
        QVERIFY2(shortcuts > 100 && library > 0, qPrintable(QStringLiteral("%1 shortcuts, %2 library calls").arg(shortcuts).arg(library)));
        QCOMPARE(libraryOnly, shortcuts + library);
    }

    // ---- sensor ground truth ------------------------------------------------------------

    void sonarGroundTruth_data()
    {
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("y");
        QTest::addColumn<double>("heading");
        QTest::newRow("centre, east") << 0.0 << 0.0 << 0.0;
        QTest::newRow("off-centre, 23 deg") << 0.3 << -0.2 << 23.0;
        QTest::newRow("near a corner, -135 deg") << -0.9 << 0.8 << -135.0;
        QTest::newRow("north-west, 181 deg") << -0.4 << 1.0 << 181.0;
    }
    void sonarGroundTruth()
    {
        QFETCH(double, x);
        QFETCH(double, y);
        QFETCH(double, heading);
        const double half = 1.5;
        Scene scene = arena(half);
        scene.robots << pioneer(u"r1"_qs, {x, y}, heading * kDeg);
        World world(scene, 1);
        SimRobot& r = world.robot(0);
        for (int phase = 0; phase < 2; ++phase) {
            if (phase == 1) {
                // After a few steps the pose comes from Box2D; the readings must follow it.
                r.setMotion(0.2, 30);
                for (int i = 0; i < 8; ++i)
                    world.step();
                QVERIFY(r.position() != (Vec2{x, y}));
            }
            std::vector<double> expected;
            for (const Beam& beam : scene.robots[0].sonar.beams) {
                const double d = boxDistance(r.toWorld(beam.origin), unit(r.heading() + beam.angle), half);
                expected.push_back(std::min(d, 5.0));
            }
            const std::vector<double> ranges = r.sonarRanges();
            QCOMPARE(ranges.size(), size_t(16));
            for (size_t i = 0; i < 16; ++i)
                QVERIFY2(std::abs(ranges[i] - expected[i]) < 1e-3,
                         qPrintable(QStringLiteral("phase %1 beam %2: %3 vs %4").arg(phase).arg(i).arg(ranges[i]).arg(expected[i])));
            for (int g = 0; g <= static_cast<int>(SonarGroup::All); ++g) {
                double best = kInf;
                for (size_t i = 0; i < 16; ++i)
                    if (g == static_cast<int>(SonarGroup::All) || static_cast<int>(kSonars[i].group) == g)
                        best = std::min(best, expected[i]);
                const double got = r.sonarMin(static_cast<SonarGroup>(g), kInf);
                QVERIFY2(std::abs(got - best) < 1e-3, qPrintable(QStringLiteral("phase %1 group %2: %3 vs %4").arg(phase).arg(g).arg(got).arg(best)));
            }
        }
    }

    void laserGroundTruth_data() { sonarGroundTruth_data(); }
    void laserGroundTruth()
    {
        QFETCH(double, x);
        QFETCH(double, y);
        QFETCH(double, heading);
        const double half = 2.5;
        Scene scene = arena(half);
        scene.robots << pioneer(u"r1"_qs, {x, y}, heading * kDeg);
        World world(scene, 1);
        SimRobot& r = world.robot(0);
        for (int phase = 0; phase < 2; ++phase) {
            if (phase == 1) {
                r.setMotion(-0.3, -45);
                for (int i = 0; i < 9; ++i)
                    world.step();
            }
            std::vector<double> expected;
            for (int i = 0; i < 181; ++i) {
                const double angle = -std::numbers::pi / 2 + std::numbers::pi * i / 180.0;
                expected.push_back(std::min(8.0, boxDistance(r.toWorld({0.05, 0}), unit(r.heading() + angle), half)));
            }
            const std::vector<double> ranges = r.laserRanges();
            QCOMPARE(ranges.size(), size_t(181));
            for (size_t i = 0; i < 181; ++i)
                QVERIFY2(std::abs(ranges[i] - expected[i]) < 1e-3,
                         qPrintable(QStringLiteral("phase %1 beam %2: %3 vs %4").arg(phase).arg(i).arg(ranges[i]).arg(expected[i])));
            // Sectors: right = the first 60°, front = the middle 60° (inclusive), left = the last 60°.
            auto minOver = [&](int from, int to) { return *std::min_element(expected.begin() + from, expected.begin() + to + 1); };
            QVERIFY(std::abs(r.laserMin(LaserSector::Right, kInf, false) - minOver(0, 59)) < 1e-3);
            QVERIFY(std::abs(r.laserMin(LaserSector::Front, kInf, false) - minOver(60, 120)) < 1e-3);
            QVERIFY(std::abs(r.laserMin(LaserSector::Left, kInf, false) - minOver(121, 180)) < 1e-3);
            QVERIFY(std::abs(r.laserMin(LaserSector::All, kInf, false) - minOver(0, 180)) < 1e-3);
        }
    }

    void rayFromInsideOwnBodySeesWall()
    {
        // A rear-facing beam starts at the robot's centre and crosses its own body.
        Scene scene = arena(2);
        RobotSpecScene spec = pioneer(u"r1"_qs, {0.5, 0.25}, 0);
        spec.sonar.beams = {Beam{{0, 0}, std::numbers::pi}, Beam{{0.1, 0.05}, std::numbers::pi / 2}};
        spec.sonar.groups = {static_cast<int>(SonarGroup::Back), static_cast<int>(SonarGroup::W)};
        scene.robots << spec;
        World world(scene, 1);
        const auto& ranges = world.robot(0).sonarRanges();
        QCOMPARE(ranges.size(), size_t(2));
        QVERIFY(std::abs(ranges[0] - 2.5) < 1e-9);
        QVERIFY(std::abs(ranges[1] - 1.7) < 1e-9);
        // The same from a point of another robot's body: that body is seen at once.
        QVERIFY(std::abs(world.cast({0.5, 0.25}, {-1, 0}, 8, -1).distance - 0) < 1e-12);
        QCOMPARE(world.cast({0.5, 0.25}, {-1, 0}, 8, -1).robot, 0);
        QVERIFY(std::abs(world.cast({0.5, 0.25}, {-1, 0}, 8, 0).distance - 2.5) < 1e-12);
    }

    void beamOriginInsideThinWall()
    {
        // The front sonars (x = 0.17 in the robot frame) start inside a 2 cm wall at x = 1.
        Scene scene = arena(3);
        addWallBox(scene, {1.0, 0}, {0.01, 1.0});
        scene.robots << pioneer(u"r1"_qs, {1.0 - 0.17, 0.0}, 0);
        World world(scene, 1);
        SimRobot& r = world.robot(0);
        for (int step = 0; step < 60; ++step) {
            const auto& sonar = r.sonarRanges();
            for (double d : sonar)
                QVERIFY2(std::isfinite(d) && d >= 0 && d <= 5, qPrintable(QString::number(d)));
            for (double d : r.laserRanges())
                QVERIFY2(std::isfinite(d) && d >= 0 && d <= 8, qPrintable(QString::number(d)));
            if (step == 0) {
                // Inside the wall: the wall is right there (its far side at most 1 cm away).
                QVERIFY(sonar[3] <= 0.01 / std::cos(10 * kDeg) + 1e-9);
                QVERIFY(sonar[4] <= 0.01 / std::cos(10 * kDeg) + 1e-9);
                QVERIFY(r.sonarMin(SonarGroup::Front, 0.05) < 0.05);
            }
            QVERIFY(finite(r.position()) && std::isfinite(r.heading()));
            r.setMotion(1.0, step % 2 ? 100 : -100);
            world.step();
        }
        // Box2D pushed it out of the wall; it stays on the side its centre started on.
        QVERIFY2(r.position().x < 1.0, qPrintable(describe(r.position())));
    }

    void laserRobotOnly()
    {
        // Bodies' outlines are Box2D's (floats): distances to them are exact to about 1e-7 m.
        Scene scene = arena(6);
        scene.robots << pioneer(u"a"_qs, {0, 0}, 0) << pioneer(u"b"_qs, {3, 0}, 0);
        scene.objects << block(u"side"_qs, {0.5, 1.5});
        World world(scene, 1);
        SimRobot& a = world.robot(0);
        // b's back face is at x = 3 - 0.22; the laser sits at x = 0.05.
        const double toB = 3 - 0.22 - 0.05;
        QVERIFY(std::abs(a.laserMin(LaserSector::Front, kInf, true) - toB) < 1e-6);
        QVERIFY(std::abs(a.laserMin(LaserSector::All, kInf, true) - toB) < 1e-6);
        QVERIFY(std::abs(a.laserMin(LaserSector::Front, kInf, false) - toB) < 1e-6);
        QVERIFY(a.laserMin(LaserSector::Front, 3.0, true) < 3.0);
        QVERIFY(a.laserMin(LaserSector::Front, 2.0, true) >= 2.0);
        // The block (left) and the walls are closer than b in other sectors, but they are not robots.
        // Left: the nearest beam hit on the block (it is nearer than the walls there).
        double toBlock = kInf;
        for (int i = 121; i <= 180; ++i)
            toBlock = std::min(toBlock, rayBox({0.05, 0}, unit(-std::numbers::pi / 2 + std::numbers::pi * i / 180), {0.5, 1.5}, 0.1));
        QVERIFY(toBlock < 1.5);
        const double left = a.laserMin(LaserSector::Left, kInf, false);
        QVERIFY2(std::abs(left - toBlock) < 1e-6, qPrintable(QStringLiteral("%1 vs %2").arg(left, 0, 'g', 12).arg(toBlock, 0, 'g', 12)));
        QCOMPARE(a.laserMin(LaserSector::Left, kInf, true), kInf);
        QCOMPARE(a.laserMin(LaserSector::Right, kInf, true), kInf);
        QVERIFY(a.laserMin(LaserSector::Left, 4.0, true) >= 4.0);
        QVERIFY(a.laserMin(LaserSector::Right, 4.0, true) >= 4.0);
        // b's laser looks away from a: no robot, only walls.
        QCOMPARE(world.robot(1).laserMin(LaserSector::All, kInf, true), kInf);
    }

    void laserFacingBackwardsSeesRobotBehind()
    {
        Scene scene = arena(6);
        RobotSpecScene a = pioneer(u"a"_qs, {0, 0}, 0);
        a.laser.origin = {-0.2, 0};
        a.laser.heading = std::numbers::pi;
        scene.robots << a << pioneer(u"b"_qs, {-3, 0.1}, 0);
        World world(scene, 1);
        // b's front face at x = -3 + 0.22, the laser at x = -0.2 looking along -x.
        const double d = world.robot(0).laserMin(LaserSector::All, kInf, true);
        QVERIFY2(std::abs(d - (3 - 0.22 - 0.2)) < 1e-6, qPrintable(QString::number(d, 'g', 12)));
        QVERIFY(world.robot(0).laserMin(LaserSector::All, 2.6, true) < 2.6);
        QVERIFY(world.robot(0).laserMin(LaserSector::All, 2.5, true) >= 2.5);
        // Its front sector is the middle of the scan: straight backwards.
        QVERIFY(std::abs(world.robot(0).laserMin(LaserSector::Front, kInf, true) - d) < 1e-12);
    }

    void laserRobotOccludedByBlock()
    {
        Scene scene = arena(6);
        scene.robots << pioneer(u"a"_qs, {0, 0}, 0) << pioneer(u"b"_qs, {3, 0}, 0);
        scene.objects << block(u"between"_qs, {1.5, 0}, 0x00FF00, 0.25);
        World world(scene, 1);
        QCOMPARE(world.robot(0).laserMin(LaserSector::All, kInf, true), kInf);
        QVERIFY(std::abs(world.robot(0).laserMin(LaserSector::Front, kInf, false) - (1.5 - 0.25 - 0.05)) < 1e-6);
    }

    void blobColumnRangeAndColour()
    {
        Scene scene = arena(6);
        scene.robots << pioneer(u"r1"_qs, {0, 0}, 0);
        const Vec2 camera{0.2, 0};
        const Vec2 centre = camera + unit(20 * kDeg) * 3.0;
        scene.objects << block(u"g"_qs, centre);
        World world(scene, 1);
        const auto blobs = world.robot(0).blobs();
        QCOMPARE(blobs.size(), size_t(1));
        const Blob& b = blobs[0];
        QCOMPARE(b.colour, 0x00FF00u);
        QVERIFY2(std::abs(b.x - (39.5 - 20.0 / 30.0 * 40.0)) < 1e-6, qPrintable(QString::number(b.x, 'g', 12)));
        QVERIFY(std::abs(b.y - 29.5) < 1e-6);
        QVERIFY(std::abs(b.bearing - 20.0) < 1e-6);
        // Range: to the nearest point of the block, its lower-left corner seen from the camera.
        const Polygon shape = rectangle({0.1, 0.1}, centre);
        double nearest = kInf;
        for (size_t i = 0; i < 4; ++i)
            nearest = std::min(nearest, pointSegment(camera, shape.points[i], shape.points[(i + 1) % 4]));
        QVERIFY2(std::abs(b.range - nearest) < 1e-6, qPrintable(QStringLiteral("%1 vs %2").arg(b.range).arg(nearest)));
        QVERIFY(b.area > 0);
    }

    void blobColumnSides()
    {
        // Right of the heading: column beyond the middle; straight ahead: the middle.
        Scene scene = arena(6);
        scene.robots << pioneer(u"r1"_qs, {0, 0}, 0);
        scene.objects << block(u"ahead"_qs, {3.2, 0}, 0xFF0000) << block(u"right"_qs, Vec2{0.2, 0} + unit(-15 * kDeg) * 2.0, 0x0000FF)
                      << block(u"behind"_qs, {-2, 0}, 0xFFFF00) << block(u"far"_qs, {0.2 + 8.5, 0.3}, 0x00FFFF);
        World world(scene, 1);
        const auto blobs = world.robot(0).blobs();
        QCOMPARE(blobs.size(), size_t(2));
        QCOMPARE(blobs[0].colour, 0x0000FFu); // nearest first
        QVERIFY(std::abs(blobs[0].x - (39.5 + 15.0 / 30.0 * 40.0)) < 1e-6);
        QCOMPARE(blobs[1].colour, 0xFF0000u);
        QVERIFY(std::abs(blobs[1].x - 39.5) < 1e-6);
        QVERIFY(std::abs(blobs[1].range - 2.9) < 1e-6);
    }

    void blobOccludedByWall()
    {
        Scene scene = arena(6);
        scene.robots << pioneer(u"r1"_qs, {0, 0}, 0);
        scene.objects << block(u"g"_qs, Vec2{0.2, 0} + unit(20 * kDeg) * 3.0);
        addWallBox(scene, {1.5, 0}, {0.01, 2.0});
        World world(scene, 1);
        QCOMPARE(world.robot(0).blobs().size(), size_t(0));
    }

    void blobOccludedByNearerBlock()
    {
        Scene scene = arena(6);
        scene.robots << pioneer(u"r1"_qs, {0, 0}, 0);
        scene.objects << block(u"far"_qs, {3.0, 0}, 0x00FF00) << block(u"near"_qs, {1.5, 0}, 0xFF0000, 0.2);
        World world(scene, 1);
        const auto blobs = world.robot(0).blobs();
        QCOMPARE(blobs.size(), size_t(1));
        QCOMPARE(blobs[0].colour, 0xFF0000u);
    }

    // ---- gripper -----------------------------------------------------------------------

    void gripperIgnoresObjectBesideThePaddles()
    {
        Scene scene = arena(3);
        scene.robots << pioneer(u"r1"_qs, {0, 0}, 0);
        scene.objects << block(u"beside"_qs, {0.35, 0.35});
        World world(scene, 1);
        SimRobot& r = world.robot(0);
        QVERIFY(r.gripper(GripperQuery::IsOpen));
        QVERIFY(!r.gripper(GripperQuery::BeamBroken));
        r.setGripper(false);
        QVERIFY(r.gripper(GripperQuery::IsClosed));
        QVERIFY(r.gripper(GripperQuery::NotHoldingObject));
        QCOMPARE(r.held(), -1);
        QCOMPARE(world.object(0).heldBy, -1);
        QCOMPARE(world.blocksHeld(), 0);
    }

    void gripperGraspsObjectInFrontAndReleasesInFront()
    {
        Scene scene = arena(3);
        scene.robots << pioneer(u"r1"_qs, {0, 0}, 0);
        scene.objects << block(u"beside"_qs, {0.35, -0.35}) << block(u"front"_qs, {0.35, 0.02});
        World world(scene, 1);
        SimRobot& r = world.robot(0);
        QVERIFY(r.gripper(GripperQuery::BeamBroken));
        r.setGripper(false);
        QCOMPARE(r.held(), 1);
        QVERIFY(r.gripper(GripperQuery::HoldingObject));
        QCOMPARE(world.object(1).heldBy, 0);
        QCOMPARE(world.object(0).heldBy, -1);
        QCOMPARE(world.blocksHeld(), 1);
        // Carried: it stays at its place in the gripper while the robot drives and turns.
        r.setMotion(0.4, 20);
        for (int i = 0; i < 20; ++i)
            world.step();
        const Vec2 expected = r.toWorld({0.35, 0.02});
        QVERIFY2((world.object(1).position - expected).length() < 1e-6, qPrintable(describe(world.object(1).position)));
        QVERIFY(r.position().x > 0.3);
        // The robot's own sensors do not see the block it holds; its camera neither.
        QVERIFY(r.sonarMin(SonarGroup::Front, kInf) > 1.0);
        for (const Blob& b : r.blobs())
            QVERIFY(b.range > 0.5);
        // Released in front, at rest where it was held.
        r.setMotion(0, 0);
        for (int i = 0; i < 10; ++i)
            world.step();
        const Vec2 held = world.object(1).position;
        r.setGripper(true);
        QCOMPARE(r.held(), -1);
        QCOMPARE(world.object(1).heldBy, -1);
        QCOMPARE(world.blocksHeld(), 0);
        for (int i = 0; i < 5; ++i)
            world.step();
        const Vec2 local = (world.object(1).position - r.position()).rotated(-r.heading());
        QVERIFY2(local.x > 0.22 && local.x < 0.45 && std::abs(local.y) < 0.15, qPrintable(describe(local)));
        QVERIFY2((world.object(1).position - held).length() < 0.02, qPrintable(describe(world.object(1).position)));
        // Backing away leaves it there.
        r.setMotion(-0.5, 0);
        for (int i = 0; i < 10; ++i)
            world.step();
        QVERIFY((world.object(1).position - held).length() < 0.02);
    }

    void droppingInsideAZoneCounts()
    {
        Scene scene = arena(4);
        ZoneSpec zone;
        zone.name = u"site"_qs;
        zone.position = {2, 0};
        zone.size = {1, 1}; // x 1.5 … 2.5
        scene.zones << zone;
        scene.robots << pioneer(u"r1"_qs, {0.65, 0}, 0);
        scene.objects << block(u"b"_qs, {1.0, 0}); // outside the zone
        World world(scene, 1);
        SimRobot& r = world.robot(0);
        QCOMPARE(world.blocksDropped(), 0);
        QCOMPARE(world.object(0).startedInZone, false);
        r.setGripper(false);
        QCOMPARE(r.held(), 0);
        // Carry it into the zone and put it down there: delivered.
        r.setMotion(0.3, 0);
        for (int i = 0; i < 200 && world.object(0).position.x < 2.0; ++i)
            world.step();
        r.setMotion(0, 0);
        QVERIFY2(world.inZone(0, world.object(0).position), qPrintable(describe(world.object(0).position)));
        QCOMPARE(world.blocksDropped(), 0); // held: not yet
        r.setGripper(true);
        QCOMPARE(world.blocksDropped(), 1);
        QCOMPARE(world.delivered(0), true);
        QCOMPARE(world.object(0).droppedInZone, true);
        r.setGripper(false); // picked up again: no longer delivered
        QCOMPARE(r.held(), 0);
        QCOMPARE(world.blocksDropped(), 0);
        QCOMPARE(world.blocksHeld(), 1);
        r.setMotion(-0.5, 0);
        for (int i = 0; i < 20; ++i)
            world.step();
        QVERIFY2(!world.inZone(0, world.object(0).position), qPrintable(describe(world.object(0).position)));
        r.setGripper(true); // outside the zone: does not count
        QCOMPARE(world.blocksDropped(), 0);
        QCOMPARE(world.object(0).droppedInZone, false);
        QCOMPARE(world.blocksHeld(), 0);
    }

    void aDeliveredBlockPushedOutOfTheZoneNoLongerCounts()
    {
        Scene scene = arena(4);
        ZoneSpec zone;
        zone.name = u"site"_qs;
        zone.position = {2, 0};
        zone.size = {1, 1}; // x 1.5 … 2.5
        scene.zones << zone;
        scene.robots << pioneer(u"r1"_qs, {0.95, 0}, 0);
        scene.objects << block(u"b"_qs, {1.3, 0});
        World world(scene, 1);
        SimRobot& r = world.robot(0);
        r.setGripper(false);
        QCOMPARE(r.held(), 0);
        r.setMotion(0.3, 0);
        for (int i = 0; i < 200 && world.object(0).position.x < 1.7; ++i)
            world.step();
        r.setGripper(true); // released just inside the zone
        QCOMPARE(world.blocksDropped(), 1);
        // Drive on: the robot pushes the block out through the zone's far side.
        r.setMotion(0.4, 0);
        for (int i = 0; i < 300 && world.inZone(0, world.object(0).position); ++i)
            world.step();
        QVERIFY2(!world.inZone(0, world.object(0).position), qPrintable(describe(world.object(0).position)));
        QCOMPARE(world.object(0).heldBy, -1);
        QCOMPARE(world.delivered(0), false);
        QCOMPARE(world.blocksDropped(), 0);
        Snapshot frame;
        frame.capture(world, false, -1);
        QCOMPARE(frame.objects.front().delivered, false);
    }

    void aBlockThatStartsInAZoneNeverCounts()
    {
        // The construction site's seed block: it lies in the site from the start, and even
        // carried out and put back it is not one of the blocks to deliver.
        Scene scene = arena(4);
        ZoneSpec zone;
        zone.name = u"site"_qs;
        zone.position = {2, 0};
        zone.size = {1, 1};
        scene.zones << zone;
        scene.robots << pioneer(u"r1"_qs, {1.65, 0}, 0);
        scene.objects << block(u"seed"_qs, {2.0, 0});
        World world(scene, 1);
        SimRobot& r = world.robot(0);
        QCOMPARE(world.object(0).startedInZone, true);
        QCOMPARE(world.blocksDropped(), 0);
        r.setGripper(false);
        QCOMPARE(r.held(), 0);
        r.setGripper(true); // released inside the zone
        QCOMPARE(world.object(0).droppedInZone, false);
        QCOMPARE(world.blocksDropped(), 0);
        QCOMPARE(world.delivered(0), false);
    }

    void heldBlockDoesNotPassThroughWalls()
    {
        Scene scene = arena(4);
        addWallBox(scene, {2.0, 0}, {0.01, 3.0});
        scene.robots << pioneer(u"r1"_qs, {0, 0}, 0);
        scene.objects << block(u"b"_qs, {0.35, 0});
        World world(scene, 1);
        SimRobot& r = world.robot(0);
        r.setGripper(false);
        QCOMPARE(r.held(), 0);
        for (int i = 0; i < 300; ++i) {
            r.setMotion(1000, i % 40 < 20 ? 5 : -5);
            world.step();
            QVERIFY2(world.object(0).position.x < 2.0 - 0.1, qPrintable(QStringLiteral("step %1: %2").arg(i).arg(describe(world.object(0).position))));
        }
        r.setGripper(true);
        for (int i = 0; i < 50; ++i)
            world.step();
        QVERIFY2(world.object(0).position.x < 2.0, qPrintable(describe(world.object(0).position)));
        QVERIFY(r.collisions() >= 1);
    }

    void carriedBlockIsSeenByOthersNotByItsHolder()
    {
        Scene scene = arena(4);
        scene.robots << pioneer(u"a"_qs, {0, 0}, 0) << pioneer(u"b"_qs, {2, 0}, std::numbers::pi);
        scene.objects << block(u"carried"_qs, {0.4, 0});
        World world(scene, 1);
        SimRobot& a = world.robot(0);
        SimRobot& b = world.robot(1);
        a.setGripper(false);
        QCOMPARE(a.held(), 0);
        // a's front sonars look through the block it carries (x ∈ [0.3, 0.5]), past b, to the wall.
        QVERIFY2(std::abs(a.sonarMin(SonarGroup::Front, kInf) - (4 - 0.17) / std::cos(10 * kDeg)) < 1e-5,
                 qPrintable(QString::number(a.sonarMin(SonarGroup::Front, kInf))));
        // b's laser (at x = 2 - 0.05, looking back) sees the carried block's far face at x = 0.5 first.
        QVERIFY2(std::abs(b.laserMin(LaserSector::Front, kInf, false) - (2 - 0.05 - 0.5)) < 1e-5,
                 qPrintable(QString::number(b.laserMin(LaserSector::Front, kInf, false))));
        // The block is no bright return: the robot-only question finds a's front face (x = 0.22)
        // beside the block, a few degrees off the axis; b's camera sees the green block.
        const double bright = b.laserMin(LaserSector::Front, kInf, true);
        QVERIFY2(bright > 2 - 0.05 - 0.22 - 1e-6 && bright < 1.8, qPrintable(QString::number(bright)));
        QVERIFY(!b.blobs().empty());
        QCOMPARE(b.blobs()[0].colour, 0x00FF00u);
        // The carried block is solid for b: driving at it, b pushes a back through it and never
        // passes into it (b's front face stays at the block's far face, 0.22 + 0.1 from the centres,
        // give or take the few centimetres a velocity-driven push sinks into Box2D's soft contacts).
        b.setMotion(1, 0);
        for (int i = 0; i < 60; ++i) {
            world.step();
            const double gap = b.position().x - world.object(0).position.x;
            QVERIFY2(gap > 0.32 - 0.05, qPrintable(QStringLiteral("step %1: %2").arg(i).arg(gap)));
        }
        QVERIFY(a.position().x < -0.5);
        QCOMPARE(world.object(0).heldBy, 0);
        QVERIFY(b.collisions() >= 1);
    }

    void puttingDownIsNotACollision()
    {
        // Grasped while touching the robot's front: put down touching it again, which is not a collision.
        Scene scene = arena(4);
        scene.robots << pioneer(u"r1"_qs, {0, 0}, 0);
        scene.objects << block(u"b"_qs, {0.325, 0});
        World world(scene, 1);
        SimRobot& r = world.robot(0);
        r.setGripper(false);
        QCOMPARE(r.held(), 0);
        for (int i = 0; i < 5; ++i)
            world.step();
        r.setGripper(true);
        for (int i = 0; i < 5; ++i)
            world.step();
        QCOMPARE(r.collisions(), 0);
        QCOMPARE(world.object(0).heldBy, -1);
        // Backing off and pushing it later is a contact like any other.
        r.setMotion(-0.5, 0);
        for (int i = 0; i < 10; ++i)
            world.step();
        QCOMPARE(r.collisions(), 0);
        r.setMotion(0.5, 0);
        for (int i = 0; i < 20; ++i)
            world.step();
        QCOMPARE(r.collisions(), 1);
    }

    // ---- lazy sensing ------------------------------------------------------------------

    void lazySonarLimit()
    {
        const double half = 3;
        Scene scene = arena(half);
        scene.robots << pioneer(u"r1"_qs, {0.5, -1.2}, 0);
        World world(scene, 1);
        SimRobot& r = world.robot(0);
        auto exactMin = [&](SonarGroup group) {
            double best = kInf;
            for (size_t i = 0; i < 16; ++i)
                if (group == SonarGroup::All || kSonars[i].group == group)
                    best = std::min(best, std::min(5.0, boxDistance(r.toWorld({kSonars[i].x, kSonars[i].y}), unit(r.heading() + kSonars[i].a * kDeg), half)));
            return best;
        };
        // The nearest wall is the south one, seen by the E transducers at y = -1.33: 1.67 m.
        QVERIFY(std::abs(exactMin(SonarGroup::All) - 1.67) < 1e-9);
        // Nothing within 0.5 m: the answer is ≥ the limit; asked again with +infinity, the exact minimum
        // (not the first transducer's reading, which is the W one at 4.07 m).
        const double coarse = r.sonarMin(SonarGroup::All, 0.5);
        QVERIFY2(coarse >= 0.5, qPrintable(QString::number(coarse)));
        const double exact = r.sonarMin(SonarGroup::All, kInf);
        QVERIFY2(std::abs(exact - 1.67) < 1e-9, qPrintable(QString::number(exact, 'g', 17)));
        for (int g = 0; g < static_cast<int>(SonarGroup::All); ++g) {
            const auto group = static_cast<SonarGroup>(g);
            QVERIFY2(std::abs(r.sonarMin(group, kInf) - exactMin(group)) < 1e-9, qPrintable(QStringLiteral("group %1").arg(g)));
        }
        // A NaN limit is no threshold (never a NaN answer); a negative one is answered with ≥ it.
        QCOMPARE(r.sonarMin(SonarGroup::All, std::numeric_limits<double>::quiet_NaN()), exact);
        QVERIFY(r.sonarMin(SonarGroup::Front, -1.0) >= -1.0);
        QVERIFY(std::abs(r.laserMin(LaserSector::All, std::numeric_limits<double>::quiet_NaN(), false) - r.laserMin(LaserSector::All, kInf, false)) < 1e-12);
        // With a limit just above: below it, and one transducer's exact reading; just below: ≥ it.
        QCOMPARE(r.sonarMin(SonarGroup::All, 1.7), exact);
        QVERIFY(r.sonarMin(SonarGroup::All, 1.6) >= 1.6);
        // The same through RobotIO after a fresh step, asking the small question first.
        r.setMotion(0, 0);
        world.step();
        RobotIO& io = r;
        QVERIFY(io.sonarMin(SonarGroup::W, 1.0) >= 1.0);
        QVERIFY(io.sonarMin(SonarGroup::E, 1.0) >= 1.0);
        const double e = io.sonarMin(SonarGroup::E, 2.0);
        QVERIFY(e < 2.0);
        QVERIFY(std::abs(e - exactMin(SonarGroup::E)) < 1e-9);
        QVERIFY(std::abs(io.sonarMin(SonarGroup::W, kInf) - exactMin(SonarGroup::W)) < 1e-9);
        QVERIFY(std::abs(io.sonarMin(SonarGroup::All, kInf) - exactMin(SonarGroup::All)) < 1e-9);
        // sonarRanges() after partial questions: every beam exact.
        const auto& ranges = r.sonarRanges();
        for (size_t i = 0; i < 16; ++i)
            QVERIFY(std::abs(ranges[i] - std::min(5.0, boxDistance(r.toWorld({kSonars[i].x, kSonars[i].y}), unit(r.heading() + kSonars[i].a * kDeg), half))) < 1e-9);
    }

    void lazyLaserLimit()
    {
        Scene scene = arena(3);
        scene.robots << pioneer(u"r1"_qs, {0, 0}, 0);
        World world(scene, 1);
        RobotIO& io = world.robot(0);
        QVERIFY(io.laserMin(LaserSector::Front, 1.0, false) >= 1.0);
        QVERIFY(std::abs(io.laserMin(LaserSector::Front, kInf, false) - 2.95) < 1e-9);
        QVERIFY(std::abs(io.laserMin(LaserSector::Left, kInf, false) - 3.0) < 1e-9);
        QVERIFY(std::abs(io.laserMin(LaserSector::All, kInf, false) - 2.95) < 1e-9);
        QVERIFY(io.laserMin(LaserSector::All, 2.0, false) >= 2.0);
    }

    // ---- physics -----------------------------------------------------------------------

    void noTunnelling_data()
    {
        QTest::addColumn<bool>("bitmap");
        QTest::addColumn<double>("maxSpeed");
        QTest::newRow("2 cm box, 1 m/s") << false << 1.0;
        QTest::newRow("2 cm box, 10 m/s") << false << 10.0;
        QTest::newRow("1 px bitmap, 1 m/s") << true << 1.0;
        QTest::newRow("1 px bitmap, 10 m/s") << true << 10.0;
    }
    void noTunnelling()
    {
        QFETCH(bool, bitmap);
        QFETCH(double, maxSpeed);
        const double half = 5;
        Scene scene = arena(half);
        double wallX = 0; // robots start left of it
        if (bitmap) {
            // A 200 px image over 10 m: column 100 is x ∈ [0, 0.05].
            auto map = MapBuilder::build(kData + u"onepixelwall.png"_qs, {10, 10}, {0, 0}, false);
            QVERIFY2(map.has_value(), map ? "" : qPrintable(map.error()));
            for (const Segment& s : map->edges)
                scene.walls.push_back(s);
            for (const Polygon& p : map->obstacles)
                scene.wallPolygons.push_back(p);
            wallX = 0.0;
        } else {
            addWallBox(scene, {0, 0}, {0.01, half});
            wallX = -0.01;
        }
        const double headings[] = {0, 20, -40, 60, 85};
        const double turns[] = {0, 1000, -1000, 0, 1e9};
        for (int i = 0; i < 5; ++i) {
            RobotSpecScene r = pioneer(QStringLiteral("r%1").arg(i), {-2.0 - 0.4 * (i % 2), -4.0 + 2.0 * i}, headings[i] * kDeg);
            r.maxSpeed = maxSpeed;
            r.acceleration = 100;
            scene.robots << r;
        }
        World world(scene, 7);
        for (int step = 0; step < 10000; ++step) {
            for (int i = 0; i < 5; ++i) {
                const double turn = i == 3 ? ((step / 50) % 2 ? 1000 : -1000) : turns[i];
                world.robot(i).setMotion(step % 500 < 450 ? 1000 : -1000, turn);
            }
            world.step();
            for (int i = 0; i < 5; ++i) {
                const SimRobot& r = world.robot(i);
                QVERIFY2(r.position().x < wallX && std::abs(r.position().y) < half && r.position().x > -half,
                         qPrintable(QStringLiteral("step %1 robot %2 at %3").arg(step).arg(i).arg(describe(r.position()))));
            }
        }
        QCOMPARE(world.robot(0).commandedSpeed(), -maxSpeed);
        QCOMPARE(world.robot(1).commandedTurn(), scene.robots[1].maxTurn);
        for (int i = 0; i < 5; ++i)
            QVERIFY(world.robot(i).collisions() > 0);
    }

    void commandsAreClamped()
    {
        Scene scene = arena(5);
        scene.robots << pioneer(u"r1"_qs, {0, 0}, 0);
        World world(scene, 1);
        SimRobot& r = world.robot(0);
        r.setMotion(1000, 1e9);
        QCOMPARE(r.commandedSpeed(), 1.0);
        QCOMPARE(r.commandedTurn(), 100 * kDeg);
        r.setMotion(-kInf, -1e300);
        QCOMPARE(r.commandedSpeed(), -1.0);
        QCOMPARE(r.commandedTurn(), -100 * kDeg);
        r.setMotion(std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN());
        QCOMPARE(r.commandedSpeed(), 0.0);
        QCOMPARE(r.commandedTurn(), 0.0);
        // Acceleration limits: 2 m/s² reaches 1 m/s after 0.5 s.
        r.setMotion(1, 0);
        world.step();
        QVERIFY(std::abs(r.speed() - 0.2) < 1e-12);
        for (int i = 0; i < 10; ++i)
            world.step();
        QVERIFY(std::abs(r.speed() - 1.0) < 1e-12);
        QVERIFY(std::abs(r.position().y) < 1e-6); // no sideways slip
    }

    void drivesAlongHeadingWithOffCentreBody()
    {
        // A body whose centre of mass is behind the robot's origin (Stage's `origin [-0.04 0 0 0]`):
        // the drive turns about the origin (the wheel axle), which does not slide sideways.
        Scene scene = arena(5);
        RobotSpecScene spec = pioneer(u"r1"_qs, {0, 0}, 0);
        spec.shape = rectangle({0.22, 0.19}, {-0.04, 0});
        scene.robots << spec;
        World world(scene, 1);
        SimRobot& r = world.robot(0);
        r.setMotion(0, 90);
        for (int i = 0; i < 25; ++i)
            world.step();
        QVERIFY2(r.position().length() < 1e-3, qPrintable(describe(r.position())));
        QVERIFY(std::abs(r.heading()) > 1.0);
        // Turning while driving: every step moves the origin along the heading it had, never sideways.
        r.setMotion(0.5, 45);
        for (int i = 0; i < 400; ++i) {
            const Vec2 before = r.position();
            const double heading = r.heading();
            world.step();
            const Vec2 moved = r.position() - before;
            QVERIFY2(std::abs(unit(heading).cross(moved)) < 1e-5, qPrintable(QStringLiteral("step %1: %2 sideways").arg(i).arg(unit(heading).cross(moved))));
            if (i > 5)
                QVERIFY(std::abs(unit(heading).dot(moved) - 0.05) < 1e-5);
        }
    }

    void outlinesAreValidForBox2D()
    {
        // A 20-sided robot, a clockwise object, a degenerate one: what Box2D simulates and what
        // the sensors see are the same convex outline of at most 8 vertices.
        Scene scene = arena(5);
        RobotSpecScene round = pioneer(u"round"_qs, {0, 0}, 0);
        round.shape.points.clear();
        for (int k = 0; k < 20; ++k)
            round.shape.points.push_back(unit(2 * std::numbers::pi * k / 20) * 0.25);
        scene.robots << round << pioneer(u"viewer"_qs, {-2, 0.05}, 0);
        ObjectSpec clockwise = block(u"cw"_qs, {2, 2});
        std::reverse(clockwise.shape.points.begin(), clockwise.shape.points.end());
        ObjectSpec point = block(u"point"_qs, {-2, 2});
        point.shape.points = {Vec2{0, 0}, Vec2{0, 0}, Vec2{0, 0}};
        scene.objects << clockwise << point;
        World world(scene, 1);
        const Polygon& outline = world.robotOutline(0);
        QVERIFY(outline.points.size() >= 3 && outline.points.size() <= 8);
        QVERIFY(signedArea(outline) > 0.8 * std::numbers::pi * 0.25 * 0.25);
        QVERIFY(signedArea(world.objectOutline(0)) > 0);
        QVERIFY(std::abs(signedArea(world.objectOutline(0)) - 0.04) < 1e-6);
        // The degenerate object is a 2 cm box (Box2D's own fallback would be 2 × 2 m).
        QVERIFY(std::abs(signedArea(world.objectOutline(1)) - 0.02 * 0.02) < 1e-9);
        for (b2Body* b = WorldInternals::physics(world).GetBodyList(); b; b = b->GetNext())
            for (b2Fixture* f = b->GetFixtureList(); f; f = f->GetNext()) {
                if (f->GetType() != b2Shape::e_polygon)
                    continue;
                const auto* poly = static_cast<const b2PolygonShape*>(f->GetShape());
                for (int i = 0; i < poly->m_count; ++i)
                    QVERIFY(poly->m_vertices[i].Length() < 0.3f);
            }
        // The viewer's laser, straight ahead, meets the round robot where Box2D's ray cast does.
        b2RayCastOutput out;
        b2RayCastInput in;
        const Vec2 from = world.robot(1).toWorld({0.05, 0});
        in.p1.Set(static_cast<float>(from.x), static_cast<float>(from.y));
        in.p2.Set(static_cast<float>(from.x + 8), static_cast<float>(from.y));
        in.maxFraction = 1;
        QVERIFY(WorldInternals::body(world.robot(0))->GetFixtureList()->RayCast(&out, in, 0));
        const double box2d = out.fraction * 8.0;
        const double laser = world.robot(1).laserRanges()[90];
        QVERIFY2(std::abs(laser - box2d) < 1e-5, qPrintable(QStringLiteral("%1 vs %2").arg(laser).arg(box2d)));
    }

    void bodyGridMatchesBruteForce()
    {
        // 40 convex bodies: the grid path (≥ 24 bodies); every cast equals the nearest castOne.
        Random random(42);
        BodyGrid grid;
        grid.setBounds({-10, -10}, {10, 10});
        const int count = 40;
        grid.begin(count);
        for (int i = 0; i < count; ++i) {
            const int n = 3 + static_cast<int>(random.below(6));
            const double radius = random.uniform(0.05, 1.2);
            // A few poke out of the grid's area.
            const Vec2 c{random.uniform(-11, 11), random.uniform(-11, 11)};
            const double phase = random.uniform(0, 6.3);
            Vec2 v[BodyGrid::kMaxVertices];
            for (int k = 0; k < n; ++k)
                v[k] = c + unit(phase + 2 * std::numbers::pi * k / n) * radius;
            grid.set(i, v, n, i % 7 != 3);
        }
        grid.end();
        int hits = 0;
        for (int q = 0; q < 20000; ++q) {
            const Vec2 o{random.uniform(-13, 13), random.uniform(-13, 13)};
            const Vec2 d = unit(random.uniform(0, 2 * std::numbers::pi));
            const double range = q % 3 == 0 ? 30 : random.uniform(0.1, 8);
            const int ignore = q % 5 == 0 ? static_cast<int>(random.below(count)) : -1;
            double expected = range;
            for (int i = 0; i < count; ++i)
                if (i != ignore && grid.enabled(i))
                    expected = std::min(expected, grid.castOne(i, o, d, range));
            int body = -2;
            const double got = grid.cast(o, d, range, ignore, &body);
            QVERIFY2(got == expected, qPrintable(QStringLiteral("query %1: %2 vs %3").arg(q).arg(got, 0, 'g', 17).arg(expected, 0, 'g', 17)));
            if (got < range) {
                ++hits;
                QVERIFY(body >= 0 && body != ignore && grid.enabled(body));
                QCOMPARE(grid.castOne(body, o, d, range), got);
            } else {
                QCOMPARE(body, -1);
            }
        }
        QVERIFY(hits > 2000);
    }

    void clearanceMapIsALowerBound()
    {
        // Random walls, random points: the bound never exceeds the true distance, and is within
        // two cells' diagonal of it; near walls it is mostly tight (so a map that always said 0 would fail too).
        Random random(7);
        std::vector<Segment> walls;
        for (int i = 0; i < 40; ++i) {
            const Vec2 a{random.uniform(-10, 10), random.uniform(-10, 10)};
            walls.push_back(Segment{a, a + Vec2{random.uniform(-3, 3), random.uniform(-3, 3)}});
        }
        walls.push_back(Segment{{5, 5}, {5, 5}}); // a point
        walls.push_back(Segment{{kInf, 0}, {1, 1}}); // never hit, ignored
        const ClearanceMap map(walls);
        int tight = 0, near = 0;
        double ratio = 0;
        for (int i = 0; i < 20000; ++i) {
            const Vec2 p{random.uniform(-16, 16), random.uniform(-16, 16)};
            double truth = (p - Vec2{5, 5}).length(); // the point segment (pointSegment would divide by zero)
            for (size_t k = 0; k + 2 < walls.size(); ++k)
                truth = std::min(truth, pointSegment(p, walls[k].a, walls[k].b));
            const double bound = map.lowerBound(p);
            QVERIFY2(bound <= truth, qPrintable(QStringLiteral("%1: bound %2 > distance %3").arg(describe(p)).arg(bound).arg(truth)));
            // Chessboard rings: at worst 1/sqrt(2) of the distance (diagonally), less two cells.
            // (Outside the grid, 3 m beyond the walls' box, the box distance is used instead.)
            QVERIFY2(bound >= 3.0 || bound >= truth / std::sqrt(2.0) - 2 * map.cellSize() - 1e-9,
                     qPrintable(QStringLiteral("%1: bound %2, distance %3").arg(describe(p)).arg(bound).arg(truth)));
            if (truth < 2.5) {
                ++near;
                tight += bound > truth - 0.25;
                ratio += truth > 0 ? bound / truth : 1;
            }
        }
        // Measured: 9554 points within 2.5 m, 61 % of them within 0.25 m, mean bound/distance 0.69.
        QVERIFY(near > 5000);
        QVERIFY2(tight > near / 2, qPrintable(QStringLiteral("%1 of %2 within 0.25 m").arg(tight).arg(near)));
        QVERIFY2(ratio / near > 0.6, qPrintable(QStringLiteral("mean bound/distance %1").arg(ratio / near)));
        QCOMPARE(map.lowerBound({std::nan(""), 0}), 0.0);
        QCOMPARE(ClearanceMap({}).lowerBound({0, 0}), kInf);
        // Far outside the grid: the distance to the walls' bounding box.
        const ClearanceMap one({Segment{{0, 0}, {1, 0}}});
        QVERIFY(std::abs(one.lowerBound({0.5, 100}) - 100) < 1e-9);
        QVERIFY(one.lowerBound({0.5, 0.0}) == 0.0);
    }

    void bodyGridClearanceIsALowerBound_data()
    {
        QTest::addColumn<int>("count");
        QTest::newRow("exhaustive") << 10;
        QTest::newRow("grid") << 60;
    }
    void bodyGridClearanceIsALowerBound()
    {
        QFETCH(int, count);
        Random random(11);
        BodyGrid grid;
        grid.setBounds({-10, -10}, {10, 10});
        grid.begin(count);
        for (int i = 0; i < count; ++i) {
            const Polygon p = rectangle({random.uniform(0.05, 0.4), random.uniform(0.05, 0.4)}, {random.uniform(-11, 11), random.uniform(-11, 11)});
            grid.set(i, p.points.data(), 4, i % 7 != 3);
        }
        grid.end();
        for (int q = 0; q < 5000; ++q) {
            const Vec2 p{random.uniform(-12, 12), random.uniform(-12, 12)};
            const double needed = random.uniform(0.1, 3);
            double truth = kInf;
            for (int i = 1; i < count; ++i)
                if (grid.enabled(i))
                    truth = std::min(truth, grid.distance(i, p));
            const double c = grid.clearance(p, needed, 0);
            QVERIFY(c <= needed);
            QVERIFY2(c <= truth, qPrintable(QStringLiteral("%1: clearance %2 > distance %3").arg(describe(p)).arg(c).arg(truth)));
            if (truth > needed + 0.6) // beyond every bounding circle's slack
                QCOMPARE(c, needed);
        }
    }

    void freeFlightMatchesBox2D()
    {
        // Free flight moves a robot exactly as Box2D does (bit for bit, for a body centred on its
        // origin), and hands it back to Box2D near walls: the same trails, the same collisions.
        Scene scene = arena(6);
        addWallBox(scene, {1, 1}, {0.2, 0.2});
        scene.robots << pioneer(u"r1"_qs, {-1, -1}, 0.4) << pioneer(u"r2"_qs, {1.5, -1.5}, 2.0);
        World flying(scene, 3), stepped(scene, 3);
        stepped.setFreeFlight(false);
        QVERIFY(flying.freeFlight());
        // All or nothing: a robot flying beside one that Box2D steps changes the order of Box2D's
        // contacts (perRobotFreeFlight below), which this bit-for-bit comparison would see.
        QVERIFY(flying.perRobotFreeFlight());
        flying.setPerRobotFreeFlight(false);
        for (int step = 0; step < 4000; ++step) {
            for (World* w : {&flying, &stepped})
                for (int i = 0; i < 2; ++i) {
                    // Circles and straight runs; back off after touching something.
                    const int phase = (step / (60 + 13 * i)) % 5;
                    const bool stuck = w->robot(i).motorStalled();
                    w->robot(i).setMotion(stuck || phase == 4 ? -0.4 : 0.6, phase == 1 ? 40 : phase == 2 ? -50 : phase == 3 ? 0 : 20);
                }
            flying.step();
            stepped.step();
            for (int i = 0; i < 2; ++i) {
                QCOMPARE(flying.robot(i).position().x, stepped.robot(i).position().x);
                QCOMPARE(flying.robot(i).position().y, stepped.robot(i).position().y);
                QCOMPARE(flying.robot(i).heading(), stepped.robot(i).heading());
            }
        }
        for (int i = 0; i < 2; ++i) {
            QVERIFY(stepped.robot(i).collisions() > 0);
            QCOMPARE(flying.robot(i).collisions(), stepped.robot(i).collisions());
        }
        QCOMPARE(stepped.box2dSteps(), 4000);
        // These robots spend most of the run pushed against the walls; some steps still fly free.
        QVERIFY2(flying.box2dSteps() < 3900, qPrintable(QString::number(flying.box2dSteps())));
        QVERIFY(flying.box2dSteps() > 100); // it did meet the walls
        // The Box2D bodies are brought up to date when asked for.
        b2World& physics = WorldInternals::physics(flying);
        for (b2Body* b = physics.GetBodyList(); b; b = b->GetNext())
            if (b == WorldInternals::body(flying.robot(0)))
                QCOMPARE(static_cast<double>(b->GetPosition().x), flying.robot(0).position().x);
    }

    void freeFlightKeepsTrialsFaithful()
    {
        // The soak trial (pushed blocks, noise) with and without free flight: bit for bit the same
        // until the first grasp. Later the runs may drift apart (by millimetres after 2000
        // steps), through Box2D's continuous collision (see the test below); both stay
        // physical, as soakRandomVariables and noTunnelling check.
        auto program = compile(soakBehaviours(), soakVars(), 2);
        QVERIFY(program);
        auto setup = makeSetup(soakScene(0.02), program, 0);
        const std::vector<double> vars{0.6, -0.3, 50, 0.8, 0.5, 1.5, 10, 2, 0.5, 2};
        Trial flying(setup, vars, 5), stepped(setup, vars, 5);
        stepped.world().setFreeFlight(false);
        flying.world().setPerRobotFreeFlight(false); // all or nothing, as above
        int compared = 0;
        for (; compared < 3000 && flying.world().blocksHeld() == 0 && stepped.world().blocksHeld() == 0; ++compared) {
            flying.step();
            stepped.step();
            for (int r = 0; r < 2; ++r) {
                QCOMPARE(flying.world().robot(r).position().x, stepped.world().robot(r).position().x);
                QCOMPARE(flying.world().robot(r).position().y, stepped.world().robot(r).position().y);
                QCOMPARE(flying.world().robot(r).heading(), stepped.world().robot(r).heading());
                QCOMPARE(flying.world().robot(r).collisions(), stepped.world().robot(r).collisions());
            }
        }
        QVERIFY2(compared > 20 && compared < 3000, qPrintable(QString::number(compared)));
        QCOMPARE(flying.world().blocksHeld(), stepped.world().blocksHeld()); // the same grasp, at the same step
    }

    void freeFlightDivergesOnlyThroughContinuousCollision()
    {
        // Why whole-world free flight drifts from Box2D-every-step (freeFlightKeepsTrialsFaithful):
        // Box2D's broad phase keeps a fattened box per body, moved as the body moves. A body that
        // flew free gets its box back in one move when it rejoins Box2D, not step by step, so
        // the two runs can hold different sets of (not touching) contacts; Box2D's continuous
        // collision tests every contact of a body with a wall, touching or not, and an extra one
        // there changes its sub-steps. Without continuous collision the set does not matter:
        // the whole soak trial, grasps, drops and noise included, is then bit for bit the same.
        auto program = compile(soakBehaviours(), soakVars(), 2);
        QVERIFY(program);
        auto setup = makeSetup(soakScene(0.02), program, 0);
        const std::vector<double> vars{0.6, -0.3, 50, 0.8, 0.5, 1.5, 10, 2, 0.5, 2};
        Trial flying(setup, vars, 5), stepped(setup, vars, 5);
        stepped.world().setFreeFlight(false);
        flying.world().setPerRobotFreeFlight(false);
        flying.world().setContinuousCollision(false);
        stepped.world().setContinuousCollision(false);
        int grasped = 0;
        for (int step = 0; step < 3000; ++step) {
            flying.step();
            stepped.step();
            for (int r = 0; r < 2; ++r) {
                QCOMPARE(flying.world().robot(r).position().x, stepped.world().robot(r).position().x);
                QCOMPARE(flying.world().robot(r).position().y, stepped.world().robot(r).position().y);
                QCOMPARE(flying.world().robot(r).heading(), stepped.world().robot(r).heading());
                QCOMPARE(flying.world().robot(r).collisions(), stepped.world().robot(r).collisions());
            }
            QCOMPARE(flying.world().blocksHeld(), stepped.world().blocksHeld());
            grasped += flying.world().blocksHeld();
        }
        QVERIFY(grasped > 0); // robot-steps spent carrying a block
        QVERIFY2(flying.world().box2dSteps() < 3000, qPrintable(QString::number(flying.world().box2dSteps()))); // it did fly free
    }

    void perRobotFreeFlight()
    {
        // r1 circles in the open while r2 keeps running into a wall: r1 flies free beside the
        // Box2D steps of r2, bit for bit on its own trail; r2 meets the wall as often as it does
        // with every robot in Box2D, and nothing passes through anything.
        Scene scene = arena(6);
        addWallBox(scene, {4, 0}, {0.2, 3});
        scene.robots << pioneer(u"r1"_qs, {-2, -1}, 0.4) << pioneer(u"r2"_qs, {2.5, 0}, 0.0);
        World flying(scene, 3), stepped(scene, 3);
        stepped.setFreeFlight(false);
        QVERIFY(flying.freeFlight() && flying.perRobotFreeFlight());
        for (int step = 0; step < 3000; ++step) {
            for (World* w : {&flying, &stepped}) {
                w->robot(0).setMotion(0.5, 30);
                const int phase = step % 60;
                w->robot(1).setMotion(phase < 40 ? 0.6 : -0.6, 0);
            }
            flying.step();
            stepped.step();
            QCOMPARE(flying.robot(0).position().x, stepped.robot(0).position().x);
            QCOMPARE(flying.robot(0).position().y, stepped.robot(0).position().y);
            QCOMPARE(flying.robot(0).heading(), stepped.robot(0).heading());
            for (World* w : {&flying, &stepped}) {
                const Vec2 p = w->robot(1).position();
                QVERIFY2(p.x < 3.8 && std::abs(p.y) < 6, qPrintable(QStringLiteral("step %1: r2 at %2").arg(step).arg(describe(p))));
            }
        }
        QCOMPARE(stepped.box2dSteps(), 3000);
        QCOMPARE(stepped.freeRobotSteps(), 0);
        // r2 is at the wall in part of the run: Box2D steps then, with r1 parked beside it.
        QVERIFY2(flying.box2dSteps() > 500, qPrintable(QString::number(flying.box2dSteps())));
        QVERIFY2(flying.freeRobotSteps() >= 3000 + (3000 - flying.box2dSteps()), qPrintable(QString::number(flying.freeRobotSteps())));
        QVERIFY(stepped.robot(1).collisions() > 10);
        QCOMPARE(flying.robot(1).collisions(), stepped.robot(1).collisions());
        QCOMPARE(flying.robot(0).collisions(), 0);
        // r2's trail: the same physics, perhaps not the same last bits.
        QVERIFY2((flying.robot(1).position() - stepped.robot(1).position()).length() < 0.05,
                 qPrintable(describe(flying.robot(1).position()) + u" vs "_qs + describe(stepped.robot(1).position())));
        // The parked body is brought up to date when asked for.
        WorldInternals::physics(flying);
        QCOMPARE(static_cast<double>(WorldInternals::body(flying.robot(0))->GetPosition().x), flying.robot(0).position().x);
    }

    void allSensorsComputesEveryBeam()
    {
        Scene scene = arena(3);
        scene.robots << pioneer(u"r1"_qs, {0, 0}, 0);
        scene.allSensors = true;
        World world(scene, 1);
        QVERIFY(world.allSensors());
        const std::uint64_t before = world.robot(0).beamReadings();
        world.step();
        // Every sonar beam and every laser beam, once per step, without anyone asking.
        const auto expected = static_cast<std::uint64_t>(world.robot(0).spec().sonar.beams.size() + 181);
        QCOMPARE(world.robot(0).beamReadings() - before, expected);
        world.step();
        QCOMPARE(world.robot(0).beamReadings() - before, 2 * expected);
        // And the readings are the full-range ones.
        QVERIFY(std::abs(world.robot(0).laserRanges()[90] - (3 - 0.05)) < 1e-6);
    }

    void bodyGridAcceptsClockwiseOutlines()
    {
        BodyGrid grid;
        grid.setBounds({-5, -5}, {5, 5});
        grid.begin(1);
        const Vec2 cw[4] = {{1, -0.5}, {1, 0.5}, {2, 0.5}, {2, -0.5}}; // clockwise
        grid.set(0, cw, 4, true);
        grid.end();
        int body = -2;
        QCOMPARE(grid.cast({0, 0}, {1, 0}, 8, -1, &body), 1.0);
        QCOMPARE(body, 0);
        QCOMPARE(grid.cast({3, 0}, {-1, 0}, 8, -1, &body), 1.0);
    }

    // ---- trials ------------------------------------------------------------------------

    void soakRandomVariables()
    {
        auto program = compile(soakBehaviours(), soakVars(), 2);
        QVERIFY(program);
        QCOMPARE(program->variableNames.size(), kSoakVariables.size());
        const Scene scene = soakScene(0.02);
        auto setup = makeSetup(scene, program, 0);
        const double pool[] = {1e9, -1e9, 0.0, 1e-12, -1e-12, 5e-324, 1e300, -1e300, 0.5, -0.5, 1.0, 30.0, -45.0, 100.0, 0.05};
        Random random(2024);
        bool inside = true, finiteAll = true;
        for (int t = 0; t < 200; ++t) {
            std::vector<double> vars;
            for (qsizetype v = 0; v < program->variableNames.size(); ++v)
                vars.push_back(random.below(3) == 0 ? random.uniform(-10, 10) : pool[random.below(std::size(pool))]);
            runTrial(setup, vars, static_cast<std::uint64_t>(t), 300, 4.0, &inside, &finiteAll);
            QVERIFY2(inside, qPrintable(QStringLiteral("trial %1 left the arena").arg(t)));
            QVERIFY2(finiteAll, qPrintable(QStringLiteral("trial %1 produced a non-finite pose").arg(t)));
        }
    }

    void deterministicTrails()
    {
        auto program = compile(soakBehaviours(), soakVars(), 2);
        QVERIFY(program);
        auto setup = makeSetup(soakScene(0.05), program, 0);
        const std::vector<double> vars{0.6, -0.3, 50, 0.8, 0.5, 1.5, 10, 5, 0.5, 2};
        const std::uint64_t first = runTrial(setup, vars, 99, 2000, 4.0);
        const std::uint64_t second = runTrial(setup, vars, 99, 2000, 4.0);
        QCOMPARE(second, first);
        std::uint64_t onThread[2] = {0, 0};
        std::thread a([&] { onThread[0] = runTrial(setup, vars, 99, 2000, 4.0); });
        std::thread b([&] { onThread[1] = runTrial(setup, vars, 99, 2000, 4.0); });
        a.join();
        b.join();
        QCOMPARE(onThread[0], first);
        QCOMPARE(onThread[1], first);
        // A different seed changes the noise, hence the trail.
        QVERIFY(runTrial(setup, vars, 100, 2000, 4.0) != first);
    }

    void stepsDoNotAllocate()
    {
        // After a warm-up, trial steps (controller, sensors, grasps, drops, physics) allocate nothing.
        auto program = compile(soakBehaviours(), soakVars(), 2);
        QVERIFY(program);
        auto setup = makeSetup(soakScene(0.02), program, 0);
        Trial trial(setup, {0.6, -0.3, 50, 0.8, 0.5, 1.5, 10, 2, 0.5, 2}, 5);
        for (int i = 0; i < 300; ++i)
            trial.step();
        int grasps = 0;
        g_allocations = 0;
        g_counting = true;
        for (int i = 0; i < 3000; ++i) {
            const int before = trial.world().blocksHeld();
            trial.step();
            grasps += trial.world().blocksHeld() > before;
        }
        g_counting = false;
        QCOMPARE(g_allocations.load(), 0L);
        QVERIFY2(grasps > 0, "the run should grasp blocks");
    }

    void trialMetricsAndMotion()
    {
        // The robot really drives: moved distance and collisions are counted.
        auto program = compile(behaviour("go", timeCond("-1"), call("move", {"1000", "0"})), QString(), 1);
        QVERIFY(program);
        Scene scene = arena(3);
        scene.robots << pioneer(u"r1"_qs, {0, 0}, 0);
        auto setup = makeSetup(scene, program, 10);
        Trial trial(setup, {}, 1);
        const TrialMetrics m = trial.run();
        QVERIFY(std::abs(m.actualRuntime - 10.0) < 1e-9);
        // 0.5 s accelerating, then pinned against the wall at x = 3 - 0.22.
        QVERIFY2(std::abs(trial.world().robot(0).position().x - (3 - 0.22)) < 0.03, qPrintable(describe(trial.world().robot(0).position())));
        QVERIFY(std::abs(m.distance - (3 - 0.22)) < 0.05);
        QCOMPARE(m.collisions, 1);
        QVERIFY(trial.world().robot(0).motorStalled());
    }
};

QTEST_GUILESS_MAIN(TestWorld)
#include "tst_world.moc"
