#pragma once

// Scene objects the simulator tests build by hand (tst_world, tst_stagesensors).
#include "core/sim/geometry.h"
#include "core/sim/scene.h"

#include <QString>

#include <cmath>
#include <cstdint>

namespace bebal::testing {

/// An axis-aligned rectangle of half-extents `half` around `centre`.
inline Polygon rectangle(Vec2 half, Vec2 centre = {})
{
    return Polygon{{centre + Vec2{-half.x, -half.y}, centre + Vec2{half.x, -half.y}, centre + Vec2{half.x, half.y},
                    centre + Vec2{-half.x, half.y}}};
}

/// A movable square block of half-width `half` m at `position`.
inline ObjectSpec block(const QString& name, Vec2 position, std::uint32_t colour = 0x00FF00, double half = 0.1)
{
    ObjectSpec o;
    o.name = name;
    o.position = position;
    o.shape = rectangle({half, half});
    o.radius = std::hypot(half, half);
    o.colour = colour;
    o.movable = true;
    return o;
}

} // namespace bebal::testing
