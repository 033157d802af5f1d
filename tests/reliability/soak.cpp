// soak: many consecutive trials with seeded random genes in ONE process, every step checked
// (issue 12, item 5; docs/reliability.md "Soak").
//
//   soak [--trials N] [--seed S] [--max-sim-time S] [--quiet] EXP…
//
// For each experiment: N trials, each with genes drawn uniformly from GENE_RANGES and its own
// trial seed, run as the GA runs them (TrialEvaluator::evaluate: ABORT after every step, then
// FITNESS). After every step it checks
//   - no NaN or infinity in the time, metrics, robots' poses, speeds, commands and Box2D
//     velocities, blocks' poses, sonar and laser readings, camera blobs;
//   - robots and blocks inside the arena (the walls' bounding box, 5 cm tolerance) and outside
//     the walls: their centre at least their inscribed radius minus 5 cm from every wall, and on
//     the same side of the walls as where they started (the parity of wall crossings of a ray);
//   - every sonar and laser reading within [min range, max range]; blobs within the camera's range
//     and image, in front of the robot (a blob's centre may lie a little outside the field of
//     view when the block is partly in the image: the worst is printed);
//   - each robot's wheel speed |speed| and commands within its motor limits (max speed, max turn).
// It prints the resident set size at the start (after loading), after the first 1 % of the
// trials (at least 100), at the end and its maximum; trials and steps per second; and the heap allocations per
// step (mallocmeter: every step but each trial's first, the checks themselves not counted), with
// Box2D's block-allocator chunks counted apart.
// Exit 0 when nothing was violated, 1 otherwise (the first violations of each kind are printed).

#include "mallocmeter.h"

#include "core/control/registry.h"
#include "core/evolve/trialevaluator.h"
#include "core/experiment/trial.h"
#include "core/sim/simrobot.h"
#include "core/sim/world.h"
#include "core/sim/world_internal.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QRandomGenerator>


#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>
#include <string>
#include <unistd.h>

using namespace bebal;
namespace meter = bebal::reliability::mallocmeter;

namespace {

constexpr double kTolerance = 0.05; ///< metres: Box2D's slop and float positions are far below this

struct Options {
    int trials = 10000;
    quint64 seed = 1;
    double maxSimTime = 60;
    bool quiet = false;
    QStringList experiments;
};

double residentMiB()
{
    QFile f(QStringLiteral("/proc/self/statm"));
    if (!f.open(QIODevice::ReadOnly))
        return 0;
    const QList<QByteArray> fields = f.readAll().split(' ');
    return fields.size() > 1 ? fields[1].toDouble() * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0) : 0;
}

double distanceToSegment(Vec2 p, const Segment& s)
{
    const Vec2 d = s.b - s.a;
    const double len2 = d.lengthSquared();
    const double t = len2 > 0 ? std::clamp((p - s.a).dot(d) / len2, 0.0, 1.0) : 0.0;
    return (p - (s.a + d * t)).length();
}

/// Radius of the largest circle about the origin inside `shape` (0 if the origin is outside it).
double inscribedRadius(const Polygon& shape)
{
    const auto& pts = shape.points;
    if (pts.size() < 3)
        return 0;
    double r = std::numeric_limits<double>::infinity();
    bool inside = false;
    for (std::size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) {
        r = std::min(r, distanceToSegment({0, 0}, {pts[j], pts[i]}));
        if ((pts[i].y > 0) != (pts[j].y > 0) && 0 < pts[j].x + (0 - pts[j].y) * (pts[i].x - pts[j].x) / (pts[i].y - pts[j].y))
            inside = !inside;
    }
    return inside ? r : 0;
}

/// Everything the checks need of a world's static geometry.
struct Walls {
    std::vector<Segment> segments;
    Vec2 min{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    Vec2 max{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};

    explicit Walls(const Scene& scene)
    {
        for (const Segment& s : scene.walls) {
            if (!std::isfinite(s.a.x) || !std::isfinite(s.a.y) || !std::isfinite(s.b.x) || !std::isfinite(s.b.y))
                continue;
            segments.push_back(s);
            for (Vec2 p : {s.a, s.b}) {
                min = {std::min(min.x, p.x), std::min(min.y, p.y)};
                max = {std::max(max.x, p.x), std::max(max.y, p.y)};
            }
        }
    }
    [[nodiscard]] bool inArena(Vec2 p) const
    {
        return segments.empty() || (p.x >= min.x - kTolerance && p.x <= max.x + kTolerance && p.y >= min.y - kTolerance &&
                                    p.y <= max.y + kTolerance);
    }
    [[nodiscard]] double nearest(Vec2 p) const
    {
        double d = std::numeric_limits<double>::infinity();
        for (const Segment& s : segments)
            d = std::min(d, distanceToSegment(p, s));
        return d;
    }
    /// Parity of the walls a ray from `p` towards +x crosses: changes when `p` passes through a wall.
    [[nodiscard]] bool side(Vec2 p) const
    {
        bool odd = false;
        for (const Segment& s : segments)
            if ((s.a.y > p.y) != (s.b.y > p.y) && p.x < s.a.x + (p.y - s.a.y) * (s.b.x - s.a.x) / (s.b.y - s.a.y))
                odd = !odd;
        return odd;
    }
};

bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

/// Counts violations by kind, keeping the first few messages of each.
struct Violations {
    std::map<std::string, long> count;
    std::map<std::string, QStringList> examples;
    void add(const char* kind, const QString& message)
    {
        if (++count[kind] <= 3)
            examples[kind] << message;
    }
    [[nodiscard]] long total() const
    {
        long n = 0;
        for (const auto& [k, c] : count)
            n += c;
        return n;
    }
};

/// Checks one step of a trial.
class StepChecker {
public:
    StepChecker(const Scene& scene, Violations& v) : m_walls(scene), m_v(v) {}

    void beginTrial(const World& world, int trial)
    {
        m_trial = trial;
        m_robotSide.clear();
        m_objectSide.clear();
        m_robotRadius.clear();
        m_objectRadius.clear();
        for (int i = 0; i < world.robotCount(); ++i) {
            m_robotSide.push_back(m_walls.side(world.robot(i).position()));
            m_robotRadius.push_back(inscribedRadius(world.robotOutline(i)));
        }
        for (int i = 0; i < world.objectCount(); ++i) {
            m_objectSide.push_back(m_walls.side(world.object(i).position));
            m_objectRadius.push_back(world.scene().objects[i].movable ? inscribedRadius(world.objectOutline(i)) : 0);
        }
    }

    void check(World& world, const TrialMetrics& m)
    {
        const QString at = QStringLiteral("trial %1, t = %2 s").arg(m_trial).arg(world.time(), 0, 'f', 1);
        if (!std::isfinite(world.time()) || !std::isfinite(m.distance) || !std::isfinite(m.actualRuntime))
            m_v.add("non-finite time or metric", at);
        for (int i = 0; i < world.robotCount(); ++i)
            checkRobot(world, i, at);
        for (int i = 0; i < world.objectCount(); ++i)
            checkObject(world, i, at);
    }

    double worstPenetration = 0; ///< metres, over all bodies and steps
    double worstSpeedRatio = 0;  ///< |Box2D linear velocity| / max speed
    double worstTurnRatio = 0;   ///< |Box2D angular velocity| / max turn
    double worstBearingBeyondFov = 0; ///< degrees a blob's centre lay outside the camera's field of view

private:
    void checkPlace(const char* what, int index, Vec2 p, double radius, bool startSide, const QString& at)
    {
        if (!m_walls.inArena(p)) {
            m_v.add("outside the arena", QStringLiteral("%1: %2 %3 at (%4, %5)").arg(at, QLatin1StringView(what)).arg(index).arg(p.x).arg(p.y));
            return;
        }
        if (m_walls.side(p) != startSide)
            m_v.add("crossed a wall", QStringLiteral("%1: %2 %3 at (%4, %5)").arg(at, QLatin1StringView(what)).arg(index).arg(p.x).arg(p.y));
        if (radius > 0) {
            const double depth = radius - m_walls.nearest(p);
            worstPenetration = std::max(worstPenetration, depth);
            if (depth > kTolerance)
                m_v.add("inside a wall", QStringLiteral("%1: %2 %3 at (%4, %5), %6 m deep").arg(at, QLatin1StringView(what)).arg(index).arg(p.x).arg(p.y).arg(depth));
        }
    }

    void checkRobot(World& world, int i, const QString& at)
    {
        SimRobot& r = world.robot(i);
        const RobotSpecScene& spec = r.spec();
        const b2Vec2 v = WorldInternals::body(r)->GetLinearVelocity();
        const double w = WorldInternals::body(r)->GetAngularVelocity();
        if (!finite(r.position()) || !std::isfinite(r.heading()) || !std::isfinite(r.speed()) || !std::isfinite(r.commandedSpeed()) ||
            !std::isfinite(r.commandedTurn()) || !std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(w)) {
            m_v.add("non-finite robot state", QStringLiteral("%1: robot %2").arg(at).arg(i));
            return;
        }
        checkPlace("robot", i, r.position(), m_robotRadius[static_cast<std::size_t>(i)], m_robotSide[static_cast<std::size_t>(i)], at);
        constexpr double eps = 1e-9;
        if (std::abs(r.speed()) > spec.maxSpeed + eps || std::abs(r.commandedSpeed()) > spec.maxSpeed + eps ||
            std::abs(r.commandedTurn()) > spec.maxTurn + eps)
            m_v.add("speed beyond the motor limits", QStringLiteral("%1: robot %2 speed %3 (command %4, turn %5); limits %6 m/s, %7 rad/s")
                                                           .arg(at).arg(i).arg(r.speed()).arg(r.commandedSpeed()).arg(r.commandedTurn())
                                                           .arg(spec.maxSpeed).arg(spec.maxTurn));
        if (spec.maxSpeed > 0)
            worstSpeedRatio = std::max(worstSpeedRatio, std::hypot(v.x, v.y) / spec.maxSpeed);
        if (spec.maxTurn > 0)
            worstTurnRatio = std::max(worstTurnRatio, std::abs(w) / spec.maxTurn);
        for (double d : r.sonarRanges())
            if (!(d >= spec.sonar.minRange - eps && d <= spec.sonar.maxRange + eps))
                m_v.add("sonar reading out of range", QStringLiteral("%1: robot %2 reads %3 m (range %4-%5)").arg(at).arg(i).arg(d)
                                                          .arg(spec.sonar.minRange).arg(spec.sonar.maxRange));
        for (double d : r.laserRanges())
            if (!(d >= spec.laser.minRange - eps && d <= spec.laser.maxRange + eps))
                m_v.add("laser reading out of range", QStringLiteral("%1: robot %2 reads %3 m (range %4-%5)").arg(at).arg(i).arg(d)
                                                          .arg(spec.laser.minRange).arg(spec.laser.maxRange));
        if (spec.camera.present) {
            // A block at the image's edge is seen in part: its x is clamped to the edge while its
            // bearing (of its centre) may lie a little outside the field of view; it is in front.
            const double halfFovDeg = spec.camera.fov * 90.0 / std::numbers::pi;
            for (const Blob& b : r.blobs()) {
                worstBearingBeyondFov = std::max(worstBearingBeyondFov, std::abs(b.bearing) - halfFovDeg);
                if (!(b.range >= 0 && b.range <= spec.camera.range + eps) || !(b.x >= -0.5 && b.x <= spec.camera.width - 0.5) ||
                    !(b.y >= -0.5 && b.y <= spec.camera.height - 0.5) || !(b.area >= 0) || !(std::abs(b.bearing) < 90))
                    m_v.add("blob out of range", QStringLiteral("%1: robot %2 sees a blob at range %3, x %4, y %5, area %6, bearing %7")
                                                     .arg(at).arg(i).arg(b.range).arg(b.x).arg(b.y).arg(b.area).arg(b.bearing));
            }
        }
    }

    void checkObject(const World& world, int i, const QString& at)
    {
        const ObjectState& o = world.object(i);
        if (!finite(o.position) || !std::isfinite(o.heading)) {
            m_v.add("non-finite block state", QStringLiteral("%1: object %2").arg(at).arg(i));
            return;
        }
        checkPlace("block", i, o.position, m_objectRadius[static_cast<std::size_t>(i)], m_objectSide[static_cast<std::size_t>(i)], at);
    }

    Walls m_walls;
    Violations& m_v;
    int m_trial = 0;
    std::vector<bool> m_robotSide, m_objectSide;
    std::vector<double> m_robotRadius, m_objectRadius;
};

std::optional<Options> parse(const QStringList& args)
{
    Options o;
    for (qsizetype i = 1; i < args.size(); ++i) {
        const QString& a = args[i];
        if (a == u"--quiet"_qs) {
            o.quiet = true;
        } else if (a.startsWith(u"--"_qs)) {
            if (i + 1 >= args.size())
                return std::nullopt;
            bool ok = false;
            const QString v = args[++i];
            if (a == u"--trials"_qs) o.trials = v.toInt(&ok);
            else if (a == u"--seed"_qs) o.seed = v.toULongLong(&ok);
            else if (a == u"--max-sim-time"_qs) o.maxSimTime = v.toDouble(&ok);
            if (!ok)
                return std::nullopt;
        } else {
            o.experiments << a;
        }
    }
    if (o.experiments.isEmpty() || o.trials < 1 || !(o.maxSimTime >= 0))
        return std::nullopt;
    return o;
}

/// Runs the soak of one experiment; false if anything was violated.
bool soak(const QString& expPath, const Options& o)
{
    auto loaded = loadExperiment(expPath, Registry::createDefault());
    if (!loaded) {
        for (const Diagnostic& d : loaded.error())
            std::fprintf(stderr, "%s\n", qPrintable(d.toString()));
        return false;
    }
    if (o.maxSimTime > 0 && (loaded->run.setup->maxSimTime <= 0 || loaded->run.setup->maxSimTime > o.maxSimTime))
        loaded->run.setup->maxSimTime = o.maxSimTime;
    auto evaluator = TrialEvaluator::create(*loaded);
    if (!evaluator) {
        for (const Diagnostic& d : evaluator.error())
            std::fprintf(stderr, "%s\n", qPrintable(d.toString()));
        return false;
    }
    const ExperimentFile& s = loaded->settings;
    QRandomGenerator rng(o.seed);
    Violations violations;
    StepChecker checker(*loaded->run.setup->scene, violations);
    const double rssStart = residentMiB();
    double rssWarm = rssStart, rssMax = rssStart;
    long long steps = 0, countedSteps = 0, mallocs = 0, box2dChunks = 0;
    long long failed = 0, totalDropped = 0;
    double fitnessSum = 0;
    bool printedTrace = false;
    QElapsedTimer clock;
    clock.start();
    std::vector<double> genes(static_cast<std::size_t>(s.geneRanges.size()));
    const int warmAt = std::min(o.trials, std::max(100, o.trials / 100 / 100 * 100)); // RSS sampled every 100 trials
    for (int t = 0; t < o.trials; ++t) {
        for (qsizetype g = 0; g < s.geneRanges.size(); ++g)
            genes[static_cast<std::size_t>(g)] = s.geneRanges[g].min + rng.generateDouble() * (s.geneRanges[g].max - s.geneRanges[g].min);
        const std::uint64_t seed = rng.generate64();
        bool first = true;
        TrialMetrics metrics;
        const Evaluation e = evaluator->get()->evaluate(genes, seed, &metrics, [&](const Trial& trial) {
            const long counted = meter::stop();
            if (!first) {
                mallocs += counted;
                box2dChunks += meter::box2dChunks();
                ++countedSteps;
                if (counted > 0 && !printedTrace) {
                    printedTrace = true;
                    std::fprintf(stderr, "trial %d, t = %.1f s: %ld allocation(s) in one step; the first:\n", t, trial.world().time(), counted);
                    meter::printBacktraces(stderr);
                }
            }
            auto& world = const_cast<Trial&>(trial).world(); // reading sensors fills their caches
            if (first)
                checker.beginTrial(world, t);
            first = false;
            ++steps;
            checker.check(world, trial.metrics());
            meter::start();
        });
        meter::stop();
        failed += e.failed;
        fitnessSum += e.failed ? 0 : e.fitness;
        totalDropped += metrics.blocksDropped;
        if (t % 100 == 99 || t + 1 == o.trials) {
            const double rss = residentMiB();
            rssMax = std::max(rssMax, rss);
            if (t + 1 == warmAt)
                rssWarm = rss;
            if (!o.quiet && (t + 1) % 1000 == 0)
                std::printf("  %s: %d trials, RSS %.1f MiB\n", qPrintable(QFileInfo(expPath).fileName()), t + 1, rss);
            std::fflush(stdout);
        }
    }
    const double seconds = clock.nsecsElapsed() / 1e9;
    const double rssEnd = residentMiB();
    std::printf("%s: %d trials, %lld steps (%.0f per trial), %.1f s: %.1f trials/s, %.0f steps/s (checks included)\n",
                qPrintable(QFileInfo(expPath).fileName()), o.trials, steps, double(steps) / o.trials, seconds, o.trials / seconds,
                steps / seconds);
    std::printf("  fitness mean %.3f, %lld failed trial(s), %.2f blocks delivered per trial\n", fitnessSum / o.trials, failed,
                double(totalDropped) / o.trials);
    std::printf("  RSS: start %.1f MiB, after %d trials %.1f MiB, end %.1f MiB, max %.1f MiB\n", rssStart, warmAt, rssWarm, rssEnd, rssMax);
    if (meter::available())
        std::printf("  heap allocations: %lld in %lld counted steps (%.6f per step), and %lld of Box2D's 16 KB block-allocator chunks "
                    "(%.2f per trial)\n",
                    mallocs, countedSteps, countedSteps ? double(mallocs) / countedSteps : 0.0, box2dChunks,
                    double(box2dChunks) / o.trials);
    else
        std::printf("  heap allocations: not counted (sanitizer build)\n");
    std::printf("  worst: %.4f m into a wall, Box2D speed %.3f x max speed, turn %.3f x max turn, a blob %.1f deg outside the field of view\n",
                checker.worstPenetration, checker.worstSpeedRatio, checker.worstTurnRatio, checker.worstBearingBeyondFov);
    std::printf("  violations: %ld\n", violations.total());
    for (const auto& [kind, n] : violations.count) {
        std::printf("    %s: %ld\n", kind.c_str(), n);
        for (const QString& ex : violations.examples[kind])
            std::printf("      %s\n", qPrintable(ex));
    }
    std::fflush(stdout);
    return violations.total() == 0;
}

} // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    const auto o = parse(app.arguments());
    if (!o) {
        std::fprintf(stderr, "usage: soak [--trials N] [--seed S] [--max-sim-time S (0 = the experiment's)] [--quiet] EXP…\n");
        return 2;
    }
    bool ok = true;
    for (const QString& exp : o->experiments)
        ok = soak(exp, *o) && ok;
    return ok ? 0 : 1;
}
