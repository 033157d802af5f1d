// bench_sim_throughput: simulator throughput of Bebal (Box2D world + lazy sensors + a compiled
// behaviours XML run through a Trial) side by side with Enki (e-pucks with 8 IR sensors and a
// Braitenberg controller), in the same 24 × 24 m walled arena with 100 ms steps.
//
//   bench_sim_throughput [--robots 1,10,100,1000] [--scale F] [--only bebal|enki] [--mode lazy|all|both]
//
// --scale multiplies the step counts (max(200, 2e6 / N) at 1); --only runs one simulator (for a
// profiler); --mode picks Bebal's sensor mode: lazy (what users get: only the beams a condition
// reads, each only as far as asked) and/or all (--all-sensors: every beam of every robot to full
// range every step, with noise, as Enki computes its IR sensors). Prints robot-steps per second
// and the ratios against Enki measured in the same run; the goals are lazy/enki ≥ 2 and
// all/enki ≥ 1 at every N.

#include "core/control/program.h"
#include "core/control/random.h"
#include "core/control/registry.h"
#include "core/control/validator.h"
#include "core/experiment/trial.h"
#include "core/formats/behaviourdocument.h"
#include "core/sim/simrobot.h"
#include "core/sim/world.h"
#include "tools/bench/sim-throughput/enkirun.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <optional>
#include <string>

// Beam counter. The build links this program with -Wl,--wrap=<the symbols below>, which are
// bebal::RayCaster::cast(Vec2, Vec2, double) const, castBeyond(Vec2, Vec2, double, double)
// const, castList(const std::vector<Item>&, Vec2, Vec2, double) and castNearestFirst(…): a sensor calls one of them once per beam
// (walls first, then the body grid), so counting its calls counts the beams Bebal casts. The
// real function is declared weak: if the linker does not wrap (another toolchain, a changed
// signature), nothing calls the wrapper, the count stays 0 and the report says so.
namespace {
std::uint64_t g_beams = 0;
}
extern "C" {
double __real__ZNK5bebal9RayCaster4castENS_4Vec2ES1_d(const void* self, bebal::Vec2 origin, bebal::Vec2 dir, double maxRange)
    __attribute__((weak));
double __wrap__ZNK5bebal9RayCaster4castENS_4Vec2ES1_d(const void* self, bebal::Vec2 origin, bebal::Vec2 dir, double maxRange);
double __wrap__ZNK5bebal9RayCaster4castENS_4Vec2ES1_d(const void* self, bebal::Vec2 origin, bebal::Vec2 dir, double maxRange)
{
    ++g_beams;
    return __real__ZNK5bebal9RayCaster4castENS_4Vec2ES1_d(self, origin, dir, maxRange);
}
// The sensors' casts, which skip the cells their wall clearance has ruled out (World::castWalls).
double __real__ZNK5bebal9RayCaster10castBeyondENS_4Vec2ES1_dd(const void* self, bebal::Vec2 origin, bebal::Vec2 dir, double maxRange,
                                                              double clear) __attribute__((weak));
double __wrap__ZNK5bebal9RayCaster10castBeyondENS_4Vec2ES1_dd(const void* self, bebal::Vec2 origin, bebal::Vec2 dir, double maxRange,
                                                              double clear);
double __wrap__ZNK5bebal9RayCaster10castBeyondENS_4Vec2ES1_dd(const void* self, bebal::Vec2 origin, bebal::Vec2 dir, double maxRange,
                                                              double clear)
{
    ++g_beams;
    return __real__ZNK5bebal9RayCaster10castBeyondENS_4Vec2ES1_dd(self, origin, dir, maxRange, clear);
}
// The sensors' casts against a robot's local list of the walls in reach (SimRobot::castWalls).
double __real__ZN5bebal9RayCaster8castListERKSt6vectorINS0_4ItemESaIS2_EENS_4Vec2ES7_d(const void* items, bebal::Vec2 origin,
                                                                                       bebal::Vec2 dir, double maxRange)
    __attribute__((weak));
double __wrap__ZN5bebal9RayCaster8castListERKSt6vectorINS0_4ItemESaIS2_EENS_4Vec2ES7_d(const void* items, bebal::Vec2 origin,
                                                                                       bebal::Vec2 dir, double maxRange);
double __wrap__ZN5bebal9RayCaster8castListERKSt6vectorINS0_4ItemESaIS2_EENS_4Vec2ES7_d(const void* items, bebal::Vec2 origin,
                                                                                       bebal::Vec2 dir, double maxRange)
{
    ++g_beams;
    return __real__ZN5bebal9RayCaster8castListERKSt6vectorINS0_4ItemESaIS2_EENS_4Vec2ES7_d(items, origin, dir, maxRange);
}
// The same list kept nearest first, with each wall's distance bound (SimRobot's sonar and laser).
double __real__ZN5bebal9RayCaster16castNearestFirstERKSt6vectorINS0_4ItemESaIS2_EERKS1_IdSaIdEEdNS_4Vec2ESB_d(const void* items, const void* bounds, double originOffset, bebal::Vec2 origin, bebal::Vec2 dir,
    double maxRange) __attribute__((weak));
double __wrap__ZN5bebal9RayCaster16castNearestFirstERKSt6vectorINS0_4ItemESaIS2_EERKS1_IdSaIdEEdNS_4Vec2ESB_d(const void* items, const void* bounds, double originOffset, bebal::Vec2 origin, bebal::Vec2 dir,
    double maxRange);
double __wrap__ZN5bebal9RayCaster16castNearestFirstERKSt6vectorINS0_4ItemESaIS2_EERKS1_IdSaIdEEdNS_4Vec2ESB_d(const void* items, const void* bounds, double originOffset, bebal::Vec2 origin, bebal::Vec2 dir,
    double maxRange)
{
    ++g_beams;
    return __real__ZN5bebal9RayCaster16castNearestFirstERKSt6vectorINS0_4ItemESaIS2_EERKS1_IdSaIdEEdNS_4Vec2ESB_d(items, bounds, originOffset, origin, dir, maxRange);
}
}

namespace {

using namespace bebal;
using bench::Pose;
using bench::RunResult;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kHalfLength = 0.22;   ///< Pioneer-like body 0.44 × 0.38 m
constexpr double kHalfWidth = 0.19;
constexpr double kSonarMaxRange = 2.0; ///< m: the e-puck IR idea at Pioneer scale
constexpr double kThreshold = 0.5;     ///< m, the controller's avoid distance
constexpr double kAllSensorsNoise = 0.01; ///< m, sonar noise (sigma) in all-sensors mode, as Enki has IR noise
constexpr std::uint64_t kSeed = 2009;

/// The 8 front transducers: the Pioneer 2DX front ring (x, y in m, angle in degrees).
struct Transducer {
    double x, y, angle;
};
constexpr Transducer kFrontRing[8] = {{0.075, 0.130, 90},   {0.115, 0.115, 50},   {0.150, 0.080, 30},   {0.170, 0.025, 10},
                                      {0.170, -0.025, -10}, {0.150, -0.080, -30}, {0.115, -0.115, -50}, {0.075, -0.130, -90}};

/// The controller: avoid what the front-left / front-right / front pairs see within 0.5 m, else
/// cruise. Candidates are tried in this order; a sensor is read only by the conditions evaluated.
const char* const kBehaviours = R"(<?xml version="1.0" encoding="UTF-8"?>
<bbl>
  <Robots>
    <Robot name="robot0" host="localhost" port="6665"/>
  </Robots>
  <Behaviours>
    <Behaviour name="avoid_left">
      <Conditions>
        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_NW"/>
          <Constraint value="SONAR_MIN_RANGE_SMALLER_THAN"/>
          <Constraint value="0.5"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move"><Argument value="0.1"/><Argument value="-40"/></Call>
      </Calls>
    </Behaviour>
    <Behaviour name="avoid_right">
      <Conditions>
        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_NE"/>
          <Constraint value="SONAR_MIN_RANGE_SMALLER_THAN"/>
          <Constraint value="0.5"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move"><Argument value="0.1"/><Argument value="40"/></Call>
      </Calls>
    </Behaviour>
    <Behaviour name="avoid_front">
      <Conditions>
        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_FRONT"/>
          <Constraint value="SONAR_MIN_RANGE_SMALLER_THAN"/>
          <Constraint value="0.5"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move"><Argument value="0.0"/><Argument value="60"/></Call>
      </Calls>
    </Behaviour>
    <Behaviour name="wander">
      <Conditions>
        <Condition type="sonar">
          <Constraint value="SONAR_DIRECTION_FRONT"/>
          <Constraint value="SONAR_MIN_RANGE_GREATER_THAN"/>
          <Constraint value="0.5"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move"><Argument value="0.5"/><Argument value="0"/></Call>
      </Calls>
    </Behaviour>
  </Behaviours>
</bbl>
)";

/// The sonar group of a transducer angle, as the scene builder assigns it.
int sonarGroupOf(double angleDeg)
{
    const double a = std::remainder(angleDeg, 360.0);
    if (std::abs(a) <= 20)
        return static_cast<int>(SonarGroup::Front);
    if (std::abs(a) >= 160)
        return static_cast<int>(SonarGroup::Back);
    if (a > 0)
        return static_cast<int>(a <= 70 ? SonarGroup::NW : a <= 110 ? SonarGroup::W : SonarGroup::SW);
    return static_cast<int>(a >= -70 ? SonarGroup::NE : a >= -110 ? SonarGroup::E : SonarGroup::SE);
}

/// N poses on a jittered grid over the arena (1 m margin), random headings; never overlapping
/// (the jitter keeps bounding circles apart). Both simulators start from the same poses.
std::vector<Pose> jitteredGrid(int n, std::uint64_t seed)
{
    Random random(seed);
    const double radius = std::hypot(kHalfLength, kHalfWidth);
    const double usable = bench::kArenaSide - 2.0;
    const int cols = std::max(1, static_cast<int>(std::ceil(std::sqrt(double(n)))));
    const int rows = (n + cols - 1) / cols;
    const double pitch = usable / cols;
    const double jitter = std::max(0.0, (pitch - 2 * radius) / 2) * 0.9;
    std::vector<Pose> poses;
    for (int i = 0; i < n; ++i) {
        const int row = i / cols, col = i % cols;
        Pose p;
        p.x = -usable / 2 + (col + 0.5) * pitch + random.uniform(-jitter, jitter);
        p.y = -rows * pitch / 2 + (row + 0.5) * pitch + random.uniform(-jitter, jitter);
        p.heading = random.uniform(-std::numbers::pi, std::numbers::pi);
        poses.push_back(p);
    }
    return poses;
}

/// The arena and the robots as a Scene, built directly (no world file).
std::shared_ptr<const Scene> makeScene(const std::vector<Pose>& poses, bool allSensors)
{
    auto scene = std::make_shared<Scene>();
    scene->allSensors = allSensors;
    scene->fileName = QStringLiteral("bench_sim_throughput");
    scene->size = Vec2{bench::kArenaSide, bench::kArenaSide};
    scene->intervalSim = bench::kStep;
    scene->intervalReal = bench::kStep;
    const double h = bench::kArenaSide / 2;
    const Polygon border{{Vec2{-h, -h}, Vec2{h, -h}, Vec2{h, h}, Vec2{-h, h}}};
    for (size_t i = 0; i < border.points.size(); ++i)
        scene->walls.push_back(Segment{border.points[i], border.points[(i + 1) % border.points.size()]});
    scene->wallPolygons.push_back(border);
    for (size_t i = 0; i < poses.size(); ++i) {
        RobotSpecScene r;
        r.name = QStringLiteral("robot%1").arg(i);
        r.position = Vec2{poses[i].x, poses[i].y};
        r.heading = poses[i].heading;
        r.shape = Polygon{{Vec2{-kHalfLength, -kHalfWidth}, Vec2{kHalfLength, -kHalfWidth}, Vec2{kHalfLength, kHalfWidth},
                           Vec2{-kHalfLength, kHalfWidth}}};
        r.radius = std::hypot(kHalfLength, kHalfWidth);
        r.maxSpeed = 1.0;
        r.maxTurn = 100 * kDeg;
        r.acceleration = 2.0;
        r.turnAcceleration = 460 * kDeg;
        r.sonar.present = true;
        r.sonar.minRange = 0;
        r.sonar.maxRange = kSonarMaxRange;
        r.sonar.noise = allSensors ? kAllSensorsNoise : 0;
        for (const Transducer& t : kFrontRing) {
            r.sonar.beams.push_back(Beam{Vec2{t.x, t.y}, t.angle * kDeg});
            r.sonar.groups.push_back(sonarGroupOf(t.angle));
        }
        scene->robots << r;
    }
    return scene;
}

/// The behaviours XML compiled with the default registry; prints the diagnostics on failure.
std::shared_ptr<const Program> compileController()
{
    auto doc = BehaviourDocument::parse(QString::fromUtf8(kBehaviours), QStringLiteral("bench-avoid.xml"));
    if (!doc) {
        for (const Diagnostic& d : doc.error())
            std::fprintf(stderr, "%s\n", qPrintable(d.toString()));
        return nullptr;
    }
    auto program = Validator(Registry::createDefault()).compile(*doc, nullptr);
    if (!program) {
        for (const Diagnostic& d : program.error())
            std::fprintf(stderr, "%s\n", qPrintable(d.toString()));
        return nullptr;
    }
    return *program;
}

/// One timed Bebal run: a Trial (every controller cycles, then the world steps) for `steps` steps.
RunResult runBebal(const std::shared_ptr<const Program>& program, const std::vector<Pose>& poses, int steps, bool allSensors)
{
    auto setup = std::make_shared<TrialSetup>();
    setup->scene = makeScene(poses, allSensors);
    setup->program = program;
    for (int i = 0; i < static_cast<int>(poses.size()); ++i)
        setup->robotOfController.push_back(i);
    setup->interval = bench::kStep;
    setup->maxSimTime = 0; // the loop below decides when to stop
    Trial trial(setup, {}, kSeed);

    const std::uint64_t beamsBefore = g_beams;
    const auto start = std::chrono::steady_clock::now();
    for (int s = 0; s < steps; ++s)
        trial.step();
    const auto stop = std::chrono::steady_clock::now();

    RunResult result;
    result.seconds = std::chrono::duration<double>(stop - start).count();
    result.robotSteps = static_cast<std::int64_t>(poses.size()) * steps;
    result.beams = g_beams - beamsBefore;
    for (int i = 0; i < trial.world().robotCount(); ++i)
        result.readings += trial.world().robot(i).beamReadings();
    result.box2dSteps = trial.world().box2dSteps();
    result.freeRobotSteps = trial.world().freeRobotSteps();
    const TrialMetrics m = trial.metrics();
    result.distancePerRobot = poses.empty() ? 0 : m.distance / static_cast<double>(poses.size());
    const double h = bench::kArenaSide / 2;
    for (int i = 0; i < trial.world().robotCount(); ++i) {
        const Vec2 p = trial.world().robot(i).position();
        result.allInside = result.allInside && std::abs(p.x) <= h && std::abs(p.y) <= h;
    }
    return result;
}

struct Options {
    std::vector<int> robots{1, 10, 100, 1000};
    double scale = 1.0;
    bool bebal = true;
    bool enki = true;
    bool lazy = true;
    bool all = true;
};

void usage(FILE* out)
{
    std::fprintf(out, "usage: bench_sim_throughput [--robots 1,10,100,1000] [--scale F] [--only bebal|enki] [--mode lazy|all|both]\n"
                      "  --robots  robot counts to run, comma-separated (each 1 to 2000)\n"
                      "  --scale   multiplies the steps per count, max(200, 2e6 / N) at 1 (> 0)\n"
                      "  --only    run one simulator only (e.g. under a profiler)\n"
                      "  --mode    Bebal's sensors: lazy, all (every beam, full range, noise) or both (default)\n");
}

std::optional<Options> parse(int argc, char** argv)
{
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const bool hasValue = i + 1 < argc;
        if (arg == "--help" || arg == "-h") {
            usage(stdout);
            std::exit(0);
        } else if (arg == "--robots" && hasValue) {
            o.robots.clear();
            std::string list = argv[++i];
            size_t pos = 0;
            while (pos <= list.size()) {
                const size_t comma = std::min(list.find(',', pos), list.size());
                const std::string item = list.substr(pos, comma - pos);
                char* end = nullptr;
                const long n = std::strtol(item.c_str(), &end, 10);
                if (item.empty() || *end != '\0' || n < 1 || n > 2000) {
                    std::fprintf(stderr, "bench_sim_throughput: bad robot count '%s' in --robots (use 1 to 2000, e.g. --robots 1,10,100)\n", item.c_str());
                    return std::nullopt;
                }
                o.robots.push_back(static_cast<int>(n));
                pos = comma + 1;
            }
        } else if (arg == "--scale" && hasValue) {
            char* end = nullptr;
            o.scale = std::strtod(argv[++i], &end);
            if (*end != '\0' || !(o.scale > 0) || !std::isfinite(o.scale)) {
                std::fprintf(stderr, "bench_sim_throughput: bad --scale '%s' (use a number > 0, e.g. --scale 0.1)\n", argv[i]);
                return std::nullopt;
            }
        } else if (arg == "--only" && hasValue) {
            const std::string which = argv[++i];
            if (which != "bebal" && which != "enki") {
                std::fprintf(stderr, "bench_sim_throughput: unknown simulator '%s' for --only (use 'bebal' or 'enki')\n", which.c_str());
                return std::nullopt;
            }
            o.bebal = which == "bebal";
            o.enki = which == "enki";
        } else if (arg == "--mode" && hasValue) {
            const std::string which = argv[++i];
            if (which != "lazy" && which != "all" && which != "both") {
                std::fprintf(stderr, "bench_sim_throughput: unknown sensor mode '%s' for --mode (use 'lazy', 'all' or 'both')\n", which.c_str());
                return std::nullopt;
            }
            o.lazy = which != "all";
            o.all = which != "lazy";
        } else {
            std::fprintf(stderr, "bench_sim_throughput: unknown or incomplete option '%s'\n", arg.c_str());
            usage(stderr);
            return std::nullopt;
        }
    }
    return o;
}

double rate(const RunResult& r) { return r.seconds > 0 ? static_cast<double>(r.robotSteps) / r.seconds : 0; }

} // namespace

int main(int argc, char** argv)
{
    const auto options = parse(argc, argv);
    if (!options)
        return 2;
    const auto program = compileController();
    if (!program)
        return 1;

    std::printf("simulator throughput: 24 x 24 m walled arena, 100 ms steps, robots on a jittered grid\n"
                "  lazy = Bebal as users get it; all = --all-sensors (every beam of every robot, full 2 m range, 1 cm noise, every step)\n");
    std::printf("%6s %8s %14s %14s %9s %14s %9s %9s %9s %9s %9s %8s %7s\n", "N", "steps", "enki r-st/s", "lazy r-st/s", "lazy/enki",
                "all r-st/s", "all/enki", "lazy b/rs", "lazy r/rs", "all b/rs", "all r/rs", "box2d %", "free %");
    struct Row {
        int n;
        double lazy;
        double all;
    };
    std::vector<Row> rows;
    bool sane = true;
    auto perStep = [](std::uint64_t count, const RunResult& r) {
        return r.robotSteps > 0 ? static_cast<double>(count) / static_cast<double>(r.robotSteps) : 0.0;
    };
    for (int n : options->robots) {
        const int steps = std::max(1, static_cast<int>(std::lround(options->scale * std::max(200.0, 2e6 / n))));
        const std::vector<Pose> poses = jitteredGrid(n, Random::mix(kSeed, static_cast<std::uint64_t>(n)));
        RunResult lazy, all, e;
        const bool runLazy = options->bebal && options->lazy, runAll = options->bebal && options->all;
        if (runLazy)
            lazy = runBebal(program, poses, steps, false);
        if (runAll)
            all = runBebal(program, poses, steps, true);
        if (options->enki)
            e = bench::runEnki(poses, steps, kSeed);
        const double re = rate(e);
        const double lazyRatio = runLazy && re > 0 ? rate(lazy) / re : 0;
        const double allRatio = runAll && re > 0 ? rate(all) / re : 0;
        const RunResult& box = runLazy ? lazy : all;
        std::printf("%6d %8d %14.0f %14.0f %9.2f %14.0f %9.2f %9.2f %9.2f %9.2f %9.2f %8.1f %7.1f\n", n, steps, re, rate(lazy), lazyRatio, rate(all),
                    allRatio, perStep(lazy.readings, lazy), perStep(lazy.beams, lazy), perStep(all.readings, all), perStep(all.beams, all),
                    steps > 0 ? 100.0 * static_cast<double>(box.box2dSteps) / steps : 0.0,
                    box.robotSteps > 0 ? 100.0 * static_cast<double>(box.freeRobotSteps) / static_cast<double>(box.robotSteps) : 0.0);
        std::fflush(stdout);
        rows.push_back(Row{n, lazyRatio, allRatio});
        // Sanity: every robot stays in the arena and moves (at least 1 cm per simulated second).
        const double minDistance = 0.01 * steps * bench::kStep;
        auto check = [&](const char* who, const RunResult& r) {
            if (!r.allInside || r.distancePerRobot < minDistance) {
                std::printf("  sanity: %s robots %s\n", who, r.allInside ? "barely moved" : "left the arena");
                sane = false;
            }
        };
        if (runLazy)
            check("bebal (lazy)", lazy);
        if (runAll)
            check("bebal (all sensors)", all);
        if (options->enki)
            check("enki", e);
    }
    std::printf("  b/rs = beam readings computed per robot-step (of 8 transducers); r/rs = rays actually cast per robot-step\n"
                "  (counted by wrapping RayCaster::cast; a beam that ends nearer than the nearest wall or body is answered\n"
                "  without a ray); box2d %% = steps in which Box2D ran (in the others everything flew free); free %% = robot-steps\n"
                "  flown free (whole steps, and robots clear of everything flying beside the ones Box2D stepped).\n");
    std::printf("\nwhat each side computes per step:\n"
                "  bebal: Trial::step = 4-behaviour priority controller per robot (avoid_left NW<0.5, avoid_right NE<0.5,\n"
                "         avoid_front FRONT<0.5, wander FRONT>0.5), then the physics of N 0.44x0.38 m boxes + 4 wall edges\n"
                "         (Box2D, with the robots clear of everything flying free), then the body grid rebuild. Lazy sensors:\n"
                "         only the transducer groups that an evaluated condition reads, each only as far as its threshold,\n"
                "         of 8 transducers (Pioneer front ring +-90..+-10 deg, 0-2 m, no noise). All sensors: all 8 to 2 m\n"
                "         with 1 cm Gaussian noise, every robot, every step. r-st/s = robots x steps / wall second.\n");
    if (options->bebal)
        std::printf("         Box2D's profiling timers: %s\n", bebal::World::box2dTimersAreFree()
                        ? "free (replaced in core/sim/world.cpp)" : "ACTIVE (Box2D's own gettimeofday timers)");
    std::printf("  enki:  Braitenberg controller reads all 8 IR sensors and sets the wheel speeds, then World::step(0.1):\n"
                "         every IR sensor (3 rays, 12 cm) is computed every step against the walls and the robots in range,\n"
                "         found (like collisions) by testing every pair of objects, so its cost grows with N squared;\n"
                "         Gaussian noise on IR and wheels; e-pucks (7.4 cm) in the same 24 m arena\n"
                "         (Enki::World(2400, 2400): Enki measures in cm), so they meet each other far less than the Pioneers.\n");

    if (options->bebal && options->enki) {
        auto goal = [&](const char* name, double Row::*ratio, double target) {
            QStringList met, missed;
            for (const Row& r : rows)
                (r.*ratio >= target ? met : missed) << QString::number(r.n);
            std::printf("goal: %s >= %g at every N: %s", name, target, missed.isEmpty() ? "met" : "not met");
            if (!met.isEmpty())
                std::printf("; met at N = %s", qPrintable(met.join(QStringLiteral(", "))));
            if (!missed.isEmpty())
                std::printf("; missed at N = %s", qPrintable(missed.join(QStringLiteral(", "))));
            std::printf("\n");
        };
        std::printf("\n");
        if (options->lazy)
            goal("lazy/enki", &Row::lazy, 2.0);
        if (options->all)
            goal("all/enki", &Row::all, 1.0);
    }
    std::printf("sanity: %s\n", sane ? "every robot stayed inside the arena and moved" : "FAILED (see above)");
    return sane ? 0 : 1;
}
