#include "core/control/random.h"
#include "core/sim/raycaster.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <thread>

using namespace bebal;

namespace {

/// The reference: every segment tested, nearest kept, ties to the lowest index.
double bruteForce(const std::vector<Segment>& segments, Vec2 origin, Vec2 dir, double maxRange, int* index)
{
    double best = maxRange;
    *index = -1;
    if (!(maxRange > 0))
        return 0;
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const double t = RayCaster::intersect(origin, dir, segments[i]);
        if (t >= 0 && (t < best || (t == best && *index < 0))) {
            best = t;
            *index = int(i);
        }
    }
    return best;
}

std::vector<Segment> arena(double half)
{
    return {{{-half, -half}, {half, -half}},
            {{half, -half}, {half, half}},
            {{half, half}, {-half, half}},
            {{-half, half}, {-half, -half}}};
}

Vec2 unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

/// 1000 random segments (lengths 0–3 m, some of zero length) inside a 24 × 24 m arena.
std::vector<Segment> randomScene(std::uint64_t seed)
{
    Random random(seed);
    std::vector<Segment> segments = arena(12);
    for (int i = 0; i < 1000; ++i) {
        const Vec2 a{random.uniform(-11.5, 11.5), random.uniform(-11.5, 11.5)};
        const double length = i % 50 == 0 ? 0.0 : random.uniform(0, 3);
        segments.push_back({a, a + unit(random.uniform(0, 2 * std::numbers::pi)) * length});
    }
    return segments;
}

struct Comparison {
    double maxError = 0;
    int indexMismatches = 0;
    int hits = 0;
};

Comparison compare(const RayCaster& caster, Vec2 origin, Vec2 dir, double maxRange, Comparison c = {})
{
    int fast = -2;
    int slow = -2;
    const double d1 = caster.cast(origin, dir, maxRange, &fast);
    const double d2 = bruteForce(caster.segments(), origin, dir, maxRange, &slow);
    c.maxError = std::max(c.maxError, std::abs(d1 - d2));
    c.indexMismatches += fast != slow;
    c.hits += slow >= 0;
    return c;
}

} // namespace

class TestRayCaster : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void noSegmentsAlwaysMaxRange()
    {
        const RayCaster caster({});
        int index = 7;
        QCOMPARE(caster.cast({0, 0}, {1, 0}, 8, &index), 8.0);
        QCOMPARE(index, -1);
        QCOMPARE(caster.cast({100, -3}, unit(1.0), 0.25), 0.25);
        QCOMPARE(caster.bounds(), Bounds{});
        QCOMPARE(caster.columns(), 0);
    }

    void randomScenesMatchBruteForce()
    {
        Comparison c;
        for (std::uint64_t scene = 1; scene <= 4; ++scene) {
            const RayCaster caster(randomScene(scene), scene == 4 ? 0.2 : 0.5);
            Random random(100 + scene);
            for (int i = 0; i < 25'000; ++i) {
                // Some origins outside the arena and the grid, ranges from short to beyond it.
                const Vec2 origin{random.uniform(-14, 14), random.uniform(-14, 14)};
                const Vec2 dir = unit(random.uniform(-std::numbers::pi, std::numbers::pi));
                c = compare(caster, origin, dir, random.uniform(0.05, 40), c);
            }
        }
        QVERIFY2(c.maxError < 1e-9, qPrintable(QString::number(c.maxError)));
        QCOMPARE(c.indexMismatches, 0);
        QVERIFY(c.hits > 60'000); // most rays end on a wall, not at maxRange
    }

    void fewSegmentsScanEqualsTheGridWalk()
    {
        // Below 16 segments a cast scans them all; the same walls with 16 far-away specks added
        // are walked through the grid. Same distances, same segment, bit for bit (corners,
        // grazing rays, rays along the walls and origins outside included), and the brute force
        // agrees.
        std::vector<Segment> walls = arena(12);
        walls.push_back({{-3, 2}, {4, 2.5}});
        walls.push_back({{1, -5}, {1, 5}}); // crosses the one above
        std::vector<Segment> padded = walls;
        for (int i = 0; i < 16; ++i)
            padded.push_back({{40.0 + i, 40}, {40.0 + i, 40.01}});
        const RayCaster direct(walls), walked(padded);
        Random random(99);
        int hits = 0;
        for (int k = 0; k < 50'000; ++k) {
            const bool outside = k % 10 == 0;
            const bool onGrid = k % 7 == 0;
            Vec2 o{random.uniform(-13, 13), random.uniform(-13, 13)};
            if (outside)
                o = Vec2{random.uniform(-30, 30), random.uniform(-30, 30)};
            if (onGrid)
                o = Vec2{std::round(o.x * 2) / 2, std::round(o.y * 2) / 2};
            const double angle = k % 5 == 0 ? (k % 4) * std::numbers::pi / 2 : random.uniform(0, 2 * std::numbers::pi);
            const Vec2 d = unit(angle);
            const double range = k % 3 == 0 ? std::numeric_limits<double>::infinity() : random.uniform(0, 20);
            int a = -2, b = -2;
            const double ta = direct.cast(o, d, range, &a), tb = walked.cast(o, d, range, &b);
            QCOMPARE(ta, tb);
            QCOMPARE(a, b);
            int brute = -2;
            const double tb2 = bruteForce(walls, o, d, range, &brute); // with d's tiny components kept
            QVERIFY2(std::abs(ta - tb2) < 1e-9 || ta == tb2, qPrintable(QStringLiteral("%1 vs %2").arg(ta).arg(tb2)));
            hits += a >= 0 ? 1 : 0;
        }
        QVERIFY(hits > 30'000);
    }

    void localListsEqualTheGridWalk()
    {
        // A list of the segments near a centre (SimRobot's walls in reach) answers every ray that
        // stays within its circle exactly as the grid walk does: the construction arena's 16
        // walls (walked, not scanned), the random scenes (lists built from the grid's cells) and a
        // walled arena below 16 segments (scanned).
        std::vector<std::vector<Segment>> scenes{randomScene(7), {}, arena(12)};
        for (const double y : {12.05, -12.05}) {
            const std::vector<Segment> box = {{{-12.1, y - 0.05}, {12.1, y - 0.05}}, {{12.1, y - 0.05}, {12.1, y + 0.05}},
                                              {{12.1, y + 0.05}, {-12.1, y + 0.05}}, {{-12.1, y + 0.05}, {-12.1, y - 0.05}}};
            scenes[1].insert(scenes[1].end(), box.begin(), box.end());
        }
        for (const double x : {12.05, -12.05}) {
            const std::vector<Segment> box = {{{x - 0.05, -12.1}, {x + 0.05, -12.1}}, {{x + 0.05, -12.1}, {x + 0.05, 12.1}},
                                              {{x + 0.05, 12.1}, {x - 0.05, 12.1}}, {{x - 0.05, 12.1}, {x - 0.05, -12.1}}};
            scenes[1].insert(scenes[1].end(), box.begin(), box.end());
        }
        QCOMPARE(scenes[1].size(), std::size_t(16));
        Random random(2024);
        int hits = 0, lists = 0, partial = 0;
        for (std::size_t k = 0; k < scenes.size(); ++k) {
            const RayCaster caster(scenes[k]);
            std::vector<RayCaster::Item> list;
            std::vector<double> bounds;
            for (int c = 0; c < 400; ++c) {
                const Vec2 centre{random.uniform(-12.5, 12.5), random.uniform(-12.5, 12.5)};
                const double radius = c % 4 == 0 ? random.uniform(0, 0.5) : random.uniform(0.5, 9);
                if (!caster.collectNear(centre, radius, list, 100000))
                    QFAIL("collectNear refused a list within its limit");
                ++lists;
                partial += list.size() < scenes[k].size() ? 1 : 0;
                QVERIFY(std::is_sorted(list.begin(), list.end(), [](const RayCaster::Item& a, const RayCaster::Item& b) { return a.index < b.index; }));
                std::vector<RayCaster::Item> nearest = list;
                RayCaster::sortNearestFirst(centre, nearest, bounds);
                QVERIFY(std::is_sorted(bounds.begin(), bounds.end()));
                QCOMPARE(nearest.size(), list.size());
                for (int r = 0; r < 60; ++r) {
                    // Origins within the circle, rays that cannot leave it; some grazing the walls,
                    // some along the axes, some exactly to the edge of the circle.
                    const double off = random.uniform(0, radius) * (r % 5 == 0 ? 1.0 : 0.5);
                    const Vec2 o = centre + unit(random.uniform(0, 2 * std::numbers::pi)) * off;
                    const double angle = r % 6 == 0 ? (r % 4) * std::numbers::pi / 2 : random.uniform(0, 2 * std::numbers::pi);
                    const Vec2 d = unit(angle);
                    const double room = std::max(0.0, radius - (o - centre).length());
                    const double range = r % 7 == 0 ? room : random.uniform(0, room);
                    const double walked = caster.cast(o, d, range), listed = RayCaster::castList(list, o, d, range);
                    if (walked != listed)
                        QFAIL(qPrintable(QStringLiteral("scene %1: %2 vs %3 from (%4, %5)").arg(k).arg(walked, 0, 'g', 17).arg(listed, 0, 'g', 17).arg(o.x).arg(o.y)));
                    // Nearest first, stopping early: the same answer.
                    const double early = RayCaster::castNearestFirst(nearest, bounds, (o - centre).length(), o, d, range);
                    if (walked != early)
                        QFAIL(qPrintable(QStringLiteral("scene %1: nearest first %2 vs %3 from (%4, %5)").arg(k).arg(early, 0, 'g', 17).arg(walked, 0, 'g', 17).arg(o.x).arg(o.y)));
                    hits += walked < range ? 1 : 0;
                }
            }
        }
        QVERIFY(hits > 10'000);
        QVERIFY(partial > 500); // most lists hold only some of the walls
        // A list longer than allowed is refused (empty).
        const RayCaster dense(randomScene(8));
        std::vector<RayCaster::Item> list;
        QVERIFY(!dense.collectNear({0, 0}, 6, list, 48));
        QVERIFY(list.empty());
        QVERIFY(dense.collectNear({0, 0}, 6, list, 100000));
        QVERIFY(list.size() > 48);
        QVERIFY(!dense.collectNear({std::nan(""), 0}, 1, list, 100));
    }

    void castBeyondSkipsOnlyWhatIsEmpty()
    {
        // castBeyond with a lower bound on the walls' distance (here the exact distance to the
        // nearest segment, minus 1 um) gives cast()'s answer, on a grid of many segments.
        const std::vector<Segment> segments = randomScene(7);
        const RayCaster caster(segments);
        Random random(3);
        for (int k = 0; k < 20'000; ++k) {
            const Vec2 o{random.uniform(-12, 12), random.uniform(-12, 12)};
            double nearest = std::numeric_limits<double>::infinity();
            for (const Segment& s : segments) {
                const Vec2 e = s.b - s.a;
                const double len2 = e.lengthSquared();
                const double u = len2 > 0 ? std::clamp((o - s.a).dot(e) / len2, 0.0, 1.0) : 0.0;
                nearest = std::min(nearest, (o - (s.a + e * u)).length());
            }
            const Vec2 d = unit(random.uniform(0, 2 * std::numbers::pi));
            const double range = random.uniform(0, 10);
            QCOMPARE(caster.castBeyond(o, d, range, nearest - 1e-6), caster.cast(o, d, range));
        }
    }

    void knownDistancesInTheArena()
    {
        const RayCaster caster(arena(12));
        int index = -1;
        QCOMPARE(caster.cast({0, 0}, {1, 0}, 100, &index), 12.0);
        QCOMPARE(index, 1);
        QCOMPARE(caster.cast({0, 0}, {0, -1}, 100, &index), 12.0);
        QCOMPARE(index, 0);
        QCOMPARE(caster.cast({2, 3}, {-1, 0}, 100, &index), 14.0);
        QCOMPARE(index, 3);
        QCOMPARE(caster.bounds(), (Bounds{{-12, -12}, {12, 12}}));
        QVERIFY(std::abs(caster.cast({0, 0}, unit(std::numbers::pi / 4), 100) - 12 * std::sqrt(2.0)) < 1e-12);
    }

    void originsOutsideTheGrid()
    {
        const RayCaster caster(arena(12));
        int index = -1;
        QCOMPARE(caster.cast({100, 0}, {-1, 0}, 200, &index), 88.0); // enters through the right wall
        QCOMPARE(index, 1);
        QCOMPARE(caster.cast({100, 0}, {-1, 0}, 50, &index), 50.0);  // stops short of the grid
        QCOMPARE(index, -1);
        QCOMPARE(caster.cast({100, 0}, {1, 0}, 500, &index), 500.0); // points away
        QCOMPARE(caster.cast({0, 50}, {1, 0}, 500, &index), 500.0);  // passes beside the grid
        QCOMPARE(caster.cast({-30, -30}, unit(std::numbers::pi / 4), 500, &index), 18 * std::sqrt(2.0));
        QVERIFY(index == 0 || index == 3); // the corner is shared
    }

    void raysAlongGridLines()
    {
        // Segments lying on grid lines and rays running exactly along them.
        std::vector<Segment> segments = arena(12);
        const RayCaster probe(segments);
        const Vec2 o = probe.gridOrigin();
        const double cell = probe.cellSize();
        const double x = o.x + 20 * cell;
        const double y = o.y + 30 * cell;
        segments.push_back({{x, y}, {x, y + 2}});     // vertical, on a grid line
        segments.push_back({{x - 3, y}, {x - 1, y}}); // horizontal, on a grid line
        const RayCaster caster(segments);
        QCOMPARE(caster.gridOrigin(), o);
        int index = -1;
        QCOMPARE(caster.cast({x, y - 4}, {0, 1}, 50, &index), 4.0); // runs up the line into it
        QCOMPARE(index, 4);
        QCOMPARE(caster.cast({x, y + 5}, {0, -1}, 50, &index), 3.0); // and down onto its top end
        QCOMPARE(index, 4);
        QCOMPARE(caster.cast({x - 8, y}, {1, 0}, 50, &index), 5.0);
        QCOMPARE(index, 5);
        Comparison c;
        for (int k = 0; k < 48; ++k) {
            const double line = o.x + k * cell;
            for (const Vec2 dir : {Vec2{0, 1}, Vec2{0, -1}, Vec2{1, 0}, Vec2{-1, 0}}) {
                c = compare(caster, {line, y - 1}, dir, 30, c);
                c = compare(caster, {x - 2, o.y + k * cell}, dir, 30, c);
            }
        }
        QCOMPARE(c.maxError, 0.0);
        QCOMPARE(c.indexMismatches, 0);
    }

    void raysThroughSharedEndpoints()
    {
        // A fan of segments meeting at (3, 1) and a zig-zag with shared vertices.
        std::vector<Segment> segments;
        const Vec2 hub{3, 1};
        for (int k = 0; k < 8; ++k)
            segments.push_back({hub, hub + unit(k * std::numbers::pi / 4 + 0.1) * 2});
        const Vec2 zig[] = {{-4, 5}, {-3, 6}, {-2, 5}, {-1, 6}, {0, 5}};
        for (int k = 0; k + 1 < 5; ++k)
            segments.push_back({zig[k], zig[k + 1]});
        const RayCaster caster(segments);
        int index = -1;
        for (const Vec2 origin : {Vec2{0, 0}, Vec2{-5, -2}, Vec2{7, 7}, Vec2{3, -4}}) {
            const Vec2 to = hub - origin;
            QVERIFY(std::abs(caster.cast(origin, to.normalized(), 20, &index) - to.length()) < 1e-12);
            QVERIFY(index >= 0);
        }
        for (int k = 1; k < 4; ++k) {
            const Vec2 origin{zig[k].x, 0};
            QCOMPARE(caster.cast(origin, {0, 1}, 20, &index), zig[k].y);
            QCOMPARE(index, 8 + k - 1); // both neighbours touch; the lower index is reported
        }
        // Exactly at the free end of a single segment.
        const Vec2 tip = segments[0].b;
        QVERIFY(std::abs(caster.cast({tip.x + 4, tip.y}, {-1, 0}, 20, &index) - 4) < 1e-12);
        QCOMPARE(index, 0);
    }

    void parallelAndOverlappingSegments()
    {
        const std::vector<Segment> segments{
            {{2, 0}, {5, 0}},       // along the x axis
            {{3, 0}, {8, 0}},       // overlapping it
            {{9, 0}, {7.5, 0}},     // overlapping, reversed
            {{0, 1e-3}, {20, 1e-3}} // parallel, 1 mm beside the axis
        };
        const RayCaster caster(segments);
        int index = -1;
        QCOMPARE(caster.cast({0, 0}, {1, 0}, 30, &index), 2.0);
        QCOMPARE(index, 0);
        QCOMPARE(caster.cast({4, 0}, {1, 0}, 30, &index), 0.0); // starts inside the wall
        QCOMPARE(index, 0);
        QCOMPARE(caster.cast({8.5, 0}, {1, 0}, 30, &index), 0.0);
        QCOMPARE(index, 2);
        QCOMPARE(caster.cast({12, 0}, {-1, 0}, 30, &index), 3.0);
        QCOMPARE(index, 2);
        QCOMPARE(caster.cast({10, 0}, {1, 0}, 30, &index), 30.0);
        QCOMPARE(index, -1);
        QCOMPARE(caster.cast({-5, 1e-3}, {1, 0}, 30, &index), 5.0); // along the parallel one
        QCOMPARE(index, 3);
        QCOMPARE(caster.cast({10, 5}, {0, -1}, 30, &index), 5 - 1e-3);
        QCOMPARE(index, 3);
        for (double angle = -1; angle <= 1; angle += 0.125) {
            const double d = caster.cast({0, 0}, unit(angle * 1e-12), 30);
            QVERIFY(std::isfinite(d) && d >= 0 && d <= 30);
        }
    }

    void zeroLengthSegments()
    {
        const RayCaster caster(std::vector<Segment>{{{3, 0}, {3, 0}}, {{1, 1}, {1, 1}}});
        int index = -1;
        QCOMPARE(caster.cast({0, 0}, {1, 0}, 10, &index), 3.0);
        QCOMPARE(index, 0);
        QCOMPARE(caster.cast({0, 0}, unit(0.001), 10, &index), 10.0);
        QCOMPARE(index, -1);
        QVERIFY(std::abs(caster.cast({0, 0}, unit(std::numbers::pi / 4), 10, &index) - std::sqrt(2.0)) < 1e-12);
        QCOMPARE(index, 1);
        QCOMPARE(caster.cast({3, 0}, {0, 1}, 10, &index), 0.0); // starting on the point
        QCOMPARE(index, 0);
    }

    void maxRangeCutsOff()
    {
        const RayCaster caster(std::vector<Segment>{{{5, -1}, {5, 1}}});
        int index = -1;
        QCOMPARE(caster.cast({0, 0}, {1, 0}, 4.9, &index), 4.9);
        QCOMPARE(index, -1);
        QCOMPARE(caster.cast({0, 0}, {1, 0}, 5, &index), 5.0); // at exactly maxRange: a hit
        QCOMPARE(index, 0);
        QCOMPARE(caster.cast({0, 0}, {1, 0}, 5.1, &index), 5.0);
        QCOMPARE(caster.cast({0, 0}, {1, 0}, std::numeric_limits<double>::infinity(), &index), 5.0);
        QCOMPARE(caster.cast({0, 0}, {-1, 0}, std::numeric_limits<double>::infinity(), &index),
                 std::numeric_limits<double>::infinity());
        QCOMPARE(index, -1);
    }

    void originsOnSegmentsAndBadInputs()
    {
        const RayCaster caster(arena(2));
        int index = -1;
        QCOMPARE(caster.cast({2, 0}, {1, 0}, 5, &index), 0.0); // on the wall, pointing out
        QCOMPARE(index, 1);
        QCOMPARE(caster.cast({2, 0}, {-1, 0}, 5, &index), 0.0); // on the wall, pointing in
        QCOMPARE(caster.cast({2, 2}, unit(3 * std::numbers::pi / 4), 5, &index), 0.0); // on a corner
        QCOMPARE(index, 1);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        QCOMPARE(caster.cast({nan, 0}, {1, 0}, 5, &index), 5.0);
        QCOMPARE(index, -1);
        QCOMPARE(caster.cast({0, 0}, {nan, 0}, 5), 5.0);
        QCOMPARE(caster.cast({0, 0}, {1, 0}, 0), 0.0);
        QCOMPARE(caster.cast({0, 0}, {1, 0}, -3), 0.0);
        QCOMPARE(caster.cast({0, 0}, {1, 0}, nan), 0.0);
        // Segments with non-finite coordinates keep their index but are never hit.
        const double inf = std::numeric_limits<double>::infinity();
        const RayCaster partly(std::vector<Segment>{{{nan, 0}, {1, 1}}, {{5, -1}, {5, 1}}, {{inf, 2}, {0, 2}}});
        QCOMPARE(partly.segments().size(), std::size_t(3));
        QCOMPARE(partly.bounds(), (Bounds{{5, -1}, {5, 1}}));
        QCOMPARE(partly.cast({0, 0}, {1, 0}, 10, &index), 5.0);
        QCOMPARE(index, 1);
        QCOMPARE(partly.cast({0, 0}, {0, 1}, 10, &index), 10.0);
        QCOMPARE(index, -1);
        QCOMPARE(RayCaster(std::vector<Segment>{{{nan, nan}, {nan, nan}}}).cast({0, 0}, {1, 0}, 3), 3.0);
        // A non-positive cell size falls back to the default.
        QCOMPARE(RayCaster(arena(2), -1).cellSize(), RayCaster::kDefaultCellSize);
    }

    void hugeWorldsGetCoarserCells()
    {
        std::vector<Segment> segments = arena(5000);
        Random random(9);
        for (int i = 0; i < 200; ++i) {
            const Vec2 a{random.uniform(-4900, 4900), random.uniform(-4900, 4900)};
            segments.push_back({a, a + unit(random.uniform(0, 7)) * random.uniform(0, 800)});
        }
        const RayCaster caster(segments, 0.5);
        QVERIFY(caster.cellSize() > 9);
        QVERIFY(double(caster.columns()) * caster.rows() <= double(1 << 20));
        Comparison c;
        for (int i = 0; i < 5000; ++i)
            c = compare(caster, {random.uniform(-6000, 6000), random.uniform(-6000, 6000)}, unit(random.uniform(0, 7)),
                        random.uniform(1, 20000), c);
        QVERIFY2(c.maxError < 1e-9, qPrintable(QString::number(c.maxError)));
        QCOMPARE(c.indexMismatches, 0);
    }

    void concurrentCastsAgree()
    {
        const RayCaster caster(randomScene(5));
        const auto run = [&caster](std::vector<double>* out) {
            Random random(77);
            for (int i = 0; i < 20'000; ++i) {
                const Vec2 origin{random.uniform(-12, 12), random.uniform(-12, 12)};
                out->push_back(caster.cast(origin, unit(random.uniform(0, 7)), 8));
            }
        };
        std::vector<double> a;
        std::vector<double> b;
        std::vector<double> serial;
        std::thread t1(run, &a);
        std::thread t2(run, &b);
        t1.join();
        t2.join();
        run(&serial);
        QCOMPARE(a, serial);
        QCOMPARE(b, serial);
    }
};

QTEST_GUILESS_MAIN(TestRayCaster)
#include "tst_raycaster.moc"
