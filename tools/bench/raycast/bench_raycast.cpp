// bench_raycast: the same 1,000,000 closest-hit rays of 8 m in a 24 × 24 m walled arena with ~50
// interior walls, cast (a) through Box2D 2.4.1's b2World::RayCast against static chain and edge
// shapes and (b) through bebal::RayCaster. Prints ns/ray for both, their ratio, and how far the
// hits disagree (Box2D works in float, so differences of ~1e-5 m are expected).
//
//   bench_raycast [rays] [cellSize]

#include "core/control/random.h"
#include "core/sim/raycaster.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <vector>

using namespace bebal;

namespace {

constexpr double kHalf = 12;   // arena half-width (m)
constexpr double kRange = 8;   // ray length (m)
constexpr int kInteriorWalls = 50;

struct ClosestHit : b2RayCastCallback {
    float fraction = 1;
    bool hit = false;
    float ReportFixture(b2Fixture*, const b2Vec2&, const b2Vec2&, float f) override
    {
        fraction = f;
        hit = true;
        return f; // clip the ray: only nearer fixtures are reported from now on
    }
};

double secondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

int main(int argc, char** argv)
{
    const long rayCount = argc > 1 ? std::atol(argv[1]) : 1'000'000;
    const double cellSize = argc > 2 ? std::atof(argv[2]) : RayCaster::kDefaultCellSize;
    if (rayCount <= 0 || !(cellSize > 0)) {
        std::fprintf(stderr, "usage: bench_raycast [rays > 0] [cellSize > 0]\n");
        return 2;
    }

    // The scene: the arena wall as one loop, interior walls 0.5–3 m long, fixed seed.
    Random random(42);
    std::vector<Segment> segments{{{-kHalf, -kHalf}, {-kHalf, kHalf}},
                                  {{-kHalf, kHalf}, {kHalf, kHalf}},
                                  {{kHalf, kHalf}, {kHalf, -kHalf}},
                                  {{kHalf, -kHalf}, {-kHalf, -kHalf}}};
    for (int i = 0; i < kInteriorWalls; ++i) {
        const Vec2 a{random.uniform(-kHalf + 1, kHalf - 1), random.uniform(-kHalf + 1, kHalf - 1)};
        const Vec2 dir = Vec2{1, 0}.rotated(random.uniform(0, std::numbers::pi));
        segments.push_back({a, a + dir * random.uniform(0.5, 3)});
    }

    b2World world(b2Vec2(0, 0));
    b2BodyDef bodyDef; // static by default
    b2Body* walls = world.CreateBody(&bodyDef);
    {
        // Clockwise, so the one-sided chain faces into the arena.
        const b2Vec2 loop[4] = {{float(-kHalf), float(-kHalf)}, {float(-kHalf), float(kHalf)},
                                {float(kHalf), float(kHalf)}, {float(kHalf), float(-kHalf)}};
        b2ChainShape chain;
        chain.CreateLoop(loop, 4);
        walls->CreateFixture(&chain, 0);
    }
    for (std::size_t i = 4; i < segments.size(); ++i) {
        b2EdgeShape edge;
        edge.SetTwoSided(b2Vec2(float(segments[i].a.x), float(segments[i].a.y)),
                         b2Vec2(float(segments[i].b.x), float(segments[i].b.y)));
        walls->CreateFixture(&edge, 0);
    }
    world.Step(0.1f, 8, 3); // let the broad-phase settle, as in a running simulation

    // Float-exact inputs, so both engines see the same rays.
    struct Ray {
        Vec2 origin;
        Vec2 dir;
    };
    std::vector<Ray> rays(static_cast<std::size_t>(rayCount));
    for (Ray& r : rays) {
        r.origin = {double(float(random.uniform(-kHalf + 0.2, kHalf - 0.2))),
                    double(float(random.uniform(-kHalf + 0.2, kHalf - 0.2)))};
        const double angle = random.uniform(-std::numbers::pi, std::numbers::pi);
        r.dir = {std::cos(angle), std::sin(angle)};
    }

    const RayCaster caster(segments, cellSize);
    std::vector<double> box2dHits(rays.size());
    std::vector<double> gridHits(rays.size());

    const auto runBox2d = [&] {
        for (std::size_t i = 0; i < rays.size(); ++i) {
            const Ray& r = rays[i];
            ClosestHit callback;
            const b2Vec2 p1(float(r.origin.x), float(r.origin.y));
            const b2Vec2 p2(float(r.origin.x + r.dir.x * kRange), float(r.origin.y + r.dir.y * kRange));
            world.RayCast(&callback, p1, p2);
            box2dHits[i] = callback.hit ? double(callback.fraction) * kRange : kRange;
        }
    };
    const auto runGrid = [&] {
        for (std::size_t i = 0; i < rays.size(); ++i)
            gridHits[i] = caster.cast(rays[i].origin, rays[i].dir, kRange);
    };

    // Best of three rounds; the first also warms the caches.
    double box2dSeconds = 1e30;
    double gridSeconds = 1e30;
    for (int round = 0; round < 3; ++round) {
        auto start = std::chrono::steady_clock::now();
        runBox2d();
        box2dSeconds = std::min(box2dSeconds, secondsSince(start));
        start = std::chrono::steady_clock::now();
        runGrid();
        gridSeconds = std::min(gridSeconds, secondsSince(start));
    }

    // Box2D casts in float: a ray passing within ~1e-6 m of a wall's end may hit it there while
    // the double-precision caster (rightly) misses it, or the other way round. Those are told
    // apart from real disagreements.
    const auto grazesAnEnd = [&](const Ray& r) {
        for (const Segment& s : segments) {
            for (const Vec2 end : {s.a, s.b}) {
                const Vec2 w = end - r.origin;
                const double along = w.dot(r.dir);
                if (along >= 0 && along <= kRange && std::abs(r.dir.cross(w)) < 1e-5)
                    return true;
            }
        }
        return false;
    };
    double maxDifference = 0;
    double maxOtherDifference = 0;
    long grazing = 0;
    long disagreeing = 0;
    long hits = 0;
    double checksum = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
        const double d = std::abs(box2dHits[i] - gridHits[i]);
        maxDifference = std::max(maxDifference, d);
        if (d > 1e-3) {
            if (grazesAnEnd(rays[i]))
                ++grazing;
            else
                ++disagreeing;
        } else {
            maxOtherDifference = std::max(maxOtherDifference, d);
        }
        hits += gridHits[i] < kRange;
        checksum += gridHits[i];
    }

    const double box2dNs = box2dSeconds * 1e9 / double(rays.size());
    const double gridNs = gridSeconds * 1e9 / double(rays.size());
    std::printf("scene: %zu segments (arena %gx%g m + %d interior walls), %ld rays of %g m, %.1f%% hit\n",
                segments.size(), 2 * kHalf, 2 * kHalf, kInteriorWalls, rayCount, kRange,
                100.0 * double(hits) / double(rays.size()));
    std::printf("grid: %d x %d cells of %g m, mean distance %.6f m\n", caster.columns(), caster.rows(),
                caster.cellSize(), checksum / double(rays.size()));
    std::printf("Box2D b2World::RayCast   %8.1f ns/ray\n", box2dNs);
    std::printf("bebal::RayCaster         %8.1f ns/ray\n", gridNs);
    std::printf("ratio Box2D / RayCaster  %8.2f x\n", box2dNs / gridNs);
    std::printf("hits agree: max difference %.3g m over all rays; %.3g m over all but %ld rays that graze a wall's end "
                "within 1e-5 m (float rounding in Box2D); %ld other rays differ by more than 1 mm\n",
                maxDifference, maxOtherDifference, grazing, disagreeing);
    return disagreeing == 0 ? 0 : 1;
}
