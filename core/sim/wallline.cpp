#include "core/sim/wallline.h"

#include "core/sim/world.h"

#include <cmath>

namespace bebal {

namespace {

/// `p` in the zone's frame (x along its width, y along its depth).
Vec2 local(const ZoneSpec& z, Vec2 p)
{
    const double c = std::cos(z.heading), s = std::sin(z.heading);
    const double dx = p.x - z.position.x, dy = p.y - z.position.y;
    return Vec2{c * dx + s * dy, -s * dx + c * dy};
}

bool inside(const ZoneSpec& z, Vec2 p)
{
    const Vec2 l = local(z, p);
    return std::abs(l.x) <= z.size.x / 2 && std::abs(l.y) <= z.size.y / 2;
}

} // namespace

bool hasWallLine(const Scene& scene)
{
    for (const ZoneSpec& z : scene.zones)
        if (z.wallLine > 0)
            return true;
    return false;
}

void deliveredObjects(const Scene& scene, std::span<const ObjectState> objects, std::vector<char>& out)
{
    const size_t n = objects.size();
    out.assign(n, 0);
    // The rule without a wall line, for one zone.
    auto released = [&](size_t i, const ZoneSpec& z) {
        const ObjectState& o = objects[i];
        return o.heldBy < 0 && o.droppedInZone && !o.startedInZone && inside(z, o.position);
    };
    for (const ZoneSpec& z : scene.zones) {
        if (!(z.wallLine > 0)) {
            for (size_t i = 0; i < n; ++i)
                if (released(i, z))
                    out[i] = 1;
            continue;
        }
        int seed = -1;
        for (size_t i = 0; i < n && seed < 0; ++i)
            if (i < static_cast<size_t>(scene.objects.size()) && inside(z, scene.objects[static_cast<qsizetype>(i)].position))
                seed = static_cast<int>(i);
        if (seed < 0)
            continue;
        // The line runs along the zone's longer side through the seed's centre.
        const bool alongX = z.size.x >= z.size.y;
        const Vec2 seedLocal = local(z, objects[static_cast<size_t>(seed)].position);
        auto offLine = [&](Vec2 l) { return std::abs(alongX ? l.y - seedLocal.y : l.x - seedLocal.x); };
        if (!(z.wallLink > 0)) { // the line alone
            for (size_t i = 0; i < n; ++i)
                if (static_cast<int>(i) != seed && released(i, z) && offLine(local(z, objects[i].position)) <= z.wallLine)
                    out[i] = 1;
            continue;
        }
        std::vector<char> member(n, 0);
        member[static_cast<size_t>(seed)] = 1;
        const double link2 = z.wallLink * z.wallLink;
        // Grow the chain from the seed until no block joins (n is small: blocks of one world).
        for (bool grew = true; grew;) {
            grew = false;
            for (size_t i = 0; i < n; ++i) {
                if (member[i] || !released(i, z) || offLine(local(z, objects[i].position)) > z.wallLine)
                    continue;
                for (size_t j = 0; j < n; ++j) {
                    if (!member[j])
                        continue;
                    const double dx = objects[i].position.x - objects[j].position.x, dy = objects[i].position.y - objects[j].position.y;
                    if (dx * dx + dy * dy <= link2) {
                        member[i] = 1;
                        out[i] = 1;
                        grew = true;
                        break;
                    }
                }
            }
        }
    }
}

} // namespace bebal
