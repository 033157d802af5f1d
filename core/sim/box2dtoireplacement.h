// Definitions, not declarations: included by exactly one source file per program
// (core/sim/world.cpp, and the configure-time probe core/sim/box2dtoiprobe.cpp), and only where
// CMake's probe found that they take effect (BEBAL_BOX2D_TOI_REPLACED).
//
// Box2D's continuous collision (b2World::SolveTOI) calls b2TimeOfImpact for every contact of an
// awake dynamic body with a static one (a robot or block with a wall edge) whose boxes overlap,
// in every step: a distance query and a separating-axis search each, about 10 % of a
// construction trial. SolveTOI uses the answer only when it is e_touching (a time of impact in
// the step); every other state means "no event". This definition answers e_separated at once
// when a conservative bound shows that the two shapes stay farther apart over the whole sweep
// than b2TimeOfImpact's touching distance (its target plus tolerance, plus a millimetre): then
// the library's own function could not have answered e_touching either (it does so only where
// its distance or separation at some time, both at least the true distance less float
// rounding, falls below that). Otherwise it calls the library's function, found with
// dlsym(RTLD_NEXT). So every step is bit for bit what Box2D alone computes; only its TOI
// statistics (b2_toiCalls and friends, never read) no longer count the shortcuts.
//
// Like the timer replacement this relies on ELF symbol interposition (the executable's
// definition wins over the library's, whose SolveTOI calls it through the PLT): not something
// C++ promises, hence the probe at configure time and World::box2dToiShortcutWorks() at run time.
#include <box2d/b2_time_of_impact.h>
#include <box2d/box2d.h>

#include <dlfcn.h>

#include <algorithm>
#include <cmath>

namespace bebal::box2dtoi {

/// This thread's counts: answered by the bound, handed to Box2D's function.
inline thread_local long long shortcutCalls = 0;
inline thread_local long long libraryCalls = 0;
/// Off: every call goes to Box2D's function (tst_world compares whole trials both ways).
inline thread_local bool enabled = true;

using Function = void (*)(b2TOIOutput*, const b2TOIInput*);

/// The library's b2TimeOfImpact (the next definition after this one), or null.
inline Function library()
{
    static const Function f = reinterpret_cast<Function>(dlsym(RTLD_NEXT, "_Z14b2TimeOfImpactP11b2TOIOutputPK10b2TOIInput"));
    return f;
}

/// The moving body's vertices at both ends of its sweep, kept for the next call: SolveTOI asks
/// about every wall edge near a body with the same sweep, one after the other. Keyed by what
/// they are computed from (sweep, local vertices, tMax), so a hit is the same computation.
struct Ends {
    b2Sweep sweep{};
    b2Vec2 local[b2_maxPolygonVertices]{}; ///< the body's vertices in its frame (the key, with the sweep)
    int count = 0;
    float tMax = -1;
    double x[2][b2_maxPolygonVertices]{}, y[2][b2_maxPolygonVertices]{}; ///< world coordinates
    double bulge = 0; ///< how far a vertex may stray from the chord between its two ends (m)
};
inline thread_local Ends lastEnds;

inline bool sameSweep(const b2Sweep& a, const b2Sweep& b)
{
    return a.c0.x == b.c0.x && a.c0.y == b.c0.y && a.c.x == b.c.x && a.c.y == b.c.y && a.a0 == b.a0 && a.a == b.a
        && a.localCenter.x == b.localCenter.x && a.localCenter.y == b.localCenter.y;
}

/// True if the proxies, moving along their sweeps over [0, tMax], provably stay farther apart
/// than `apart` metres (between their cores, radii not included). Handles the case that matters:
/// one proxy fixed (a static body: its sweep does not move) with two vertices (an edge), the
/// other anything. Otherwise false (no knowledge).
inline bool staysApart(const b2TOIInput& in, double apart)
{
    const auto still = [](const b2Sweep& s) { return s.c0.x == s.c.x && s.c0.y == s.c.y && s.a0 == s.a; };
    const bool fixedA = in.proxyA.m_count == 2 && still(in.sweepA);
    const bool fixedB = !fixedA && in.proxyB.m_count == 2 && still(in.sweepB);
    if (!fixedA && !fixedB)
        return false;
    const b2DistanceProxy& edge = fixedA ? in.proxyA : in.proxyB;
    const b2Sweep& edgeSweep = fixedA ? in.sweepA : in.sweepB;
    const b2DistanceProxy& body = fixedA ? in.proxyB : in.proxyA;
    const b2Sweep& s = fixedA ? in.sweepB : in.sweepA;
    if (body.m_count < 1 || body.m_count > b2_maxPolygonVertices)
        return false;
    // The body's vertices at t = 0 and t = tMax. In between, the centre moves on a line and the
    // angle changes linearly, so each vertex's projection on a fixed axis is a linear function
    // plus a sinusoid of amplitude |w| (w: the vertex relative to the centre of mass); that stays
    // within |w|·Δ²/8 of its chord (Δ: the angle turned), hence within the end values widened by it.
    Ends& e = lastEnds;
    bool same = e.count == body.m_count && e.tMax == in.tMax && sameSweep(e.sweep, s);
    for (int i = 0; same && i < body.m_count; ++i)
        same = e.local[i].x == body.m_vertices[i].x && e.local[i].y == body.m_vertices[i].y;
    if (!same) {
        e.sweep = s;
        e.count = body.m_count;
        for (int i = 0; i < body.m_count; ++i)
            e.local[i] = body.m_vertices[i];
        e.tMax = in.tMax;
        const double tMax = in.tMax;
        double lever = 0;
        for (int end = 0; end < 2; ++end) {
            const double t = end == 0 ? 0.0 : tMax;
            const double cx = (1 - t) * s.c0.x + t * s.c.x, cy = (1 - t) * s.c0.y + t * s.c.y;
            const double a = (1 - t) * s.a0 + t * s.a;
            const double c = std::cos(a), sn = std::sin(a);
            for (int i = 0; i < body.m_count; ++i) {
                const double wx = static_cast<double>(body.m_vertices[i].x) - s.localCenter.x;
                const double wy = static_cast<double>(body.m_vertices[i].y) - s.localCenter.y;
                lever = std::max(lever, wx * wx + wy * wy);
                e.x[end][i] = cx + c * wx - sn * wy;
                e.y[end][i] = cy + sn * wx + c * wy;
            }
        }
        const double turned = std::abs(static_cast<double>(s.a) - s.a0) * tMax;
        e.bulge = std::sqrt(lever) * turned * turned / 8;
    }
    // The edge in world coordinates, as b2Sweep::GetTransform places it (the same at every time).
    b2Transform xf;
    edgeSweep.GetTransform(&xf, 0.0f);
    const b2Vec2 e1f = b2Mul(xf, edge.m_vertices[0]), e2f = b2Mul(xf, edge.m_vertices[1]);
    const double e1x = e1f.x, e1y = e1f.y;
    const double ex = static_cast<double>(e2f.x) - e1x, ey = static_cast<double>(e2f.y) - e1y;
    const double len = std::sqrt(ex * ex + ey * ey);
    if (!(len > 1e-6) || !std::isfinite(len))
        return false;
    const double ux = ex / len, uy = ey / len; // along the edge
    const double nx = -uy, ny = ux;           // its normal
    double loN = INFINITY, hiN = -INFINITY, loU = INFINITY, hiU = -INFINITY;
    for (int end = 0; end < 2; ++end) {
        for (int i = 0; i < e.count; ++i) {
            const double px = e.x[end][i] - e1x, py = e.y[end][i] - e1y;
            const double pn = nx * px + ny * py, pu = ux * px + uy * py;
            loN = std::min(loN, pn);
            hiN = std::max(hiN, pn);
            loU = std::min(loU, pu);
            hiU = std::max(hiU, pu);
        }
    }
    const double bulge = e.bulge;
    // The edge lies on pn = 0 with pu in [0, len]; the body's hull within the projections' ranges.
    const double gap = std::max({loN - bulge, -(hiN + bulge), loU - bulge - len, -(hiU + bulge)});
    return gap > apart; // false for NaN
}

/// Steps a small b2World through b2World::Step, where it counts: a box fired at a wall edge fast
/// enough to pass it within one step (only a time of impact stops it) and one gliding beside the
/// wall. True if the shortcut answered some of the library's calls, the library's own function
/// was found and answered the others, and the fast box stayed on its side of the wall.
inline bool selfTest()
{
    if (!library() || library() == &::b2TimeOfImpact)
        return false;
    const long long shortcuts = shortcutCalls, calls = libraryCalls;
    const bool wasEnabled = enabled;
    enabled = true;
    b2World world(b2Vec2(0, 0));
    b2BodyDef ground;
    b2Body* wall = world.CreateBody(&ground);
    b2EdgeShape edge;
    edge.SetTwoSided(b2Vec2(0, -5), b2Vec2(0, 5));
    wall->CreateFixture(&edge, 0.0f);
    b2PolygonShape box;
    box.SetAsBox(0.1f, 0.1f);
    b2BodyDef fast;
    fast.type = b2_dynamicBody;
    fast.position.Set(-0.6f, 0.0f);
    fast.linearVelocity.Set(15.0f, 0.0f); // 1.5 m in a step of 0.1 s: through the wall without TOI
    b2Body* fired = world.CreateBody(&fast);
    fired->CreateFixture(&box, 1.0f);
    b2BodyDef glide;
    glide.type = b2_dynamicBody;
    glide.position.Set(-0.2f, -3.0f);
    glide.linearVelocity.Set(0.0f, 1.0f); // 10 cm from the edge, beside it
    world.CreateBody(&glide)->CreateFixture(&box, 1.0f);
    for (int i = 0; i < 3; ++i)
        world.Step(0.1f, 4, 2);
    enabled = wasEnabled;
    return shortcutCalls > shortcuts && libraryCalls > calls && fired->GetPosition().x < 0.0f;
}

} // namespace bebal::box2dtoi

void b2TimeOfImpact(b2TOIOutput* output, const b2TOIInput* input)
{
    using namespace bebal::box2dtoi;
    if (enabled) {
        // b2TimeOfImpact's touching distance: its target plus its tolerance; a millimetre more
        // covers float rounding (Box2D evaluates positions in float, a micrometre at 10 m).
        const double totalRadius = static_cast<double>(input->proxyA.m_radius) + input->proxyB.m_radius;
        const double target = std::max(static_cast<double>(b2_linearSlop), totalRadius - 3.0 * b2_linearSlop);
        const double touching = target + 0.25 * b2_linearSlop + 1e-3 * b2_lengthUnitsPerMeter;
        if (staysApart(*input, touching)) {
            ++shortcutCalls;
            output->state = b2TOIOutput::e_separated;
            output->t = input->tMax;
            return;
        }
    }
    ++libraryCalls;
    if (const Function f = library()) {
        f(output, input);
    } else {
        // Cannot happen where the probe passed (it found the library's function the same way);
        // should it, no time of impact is as good as continuous collision switched off.
        output->state = b2TOIOutput::e_failed;
        output->t = input->tMax;
    }
}
