#pragma once

#include "core/sim/scene.h"

#include <span>
#include <vector>

namespace bebal {

struct ObjectState;

/// True if some zone of `scene` has a wall line (ZoneSpec::wallLine > 0).
[[nodiscard]] bool hasWallLine(const Scene& scene);

/// Which objects count as delivered (NR_OF_BLOCKS_DROPPED) when zones may have wall lines
/// (`bebal_wall_line [ d link ]`, docs/experiments.md "Trial metrics"). Per zone:
///  - without a wall line, as World::delivered() says: released by a robot inside a zone, not
///    held, its centre still in this zone, and it did not start in a zone;
///  - with one: a block counts when it meets the rule above for this zone and its centre lies
///    within d metres of the wall line: the line through the centre of the zone's seed (the
///    first object whose starting position lies in the zone) along the zone's longer side. With
///    a `link` as well, the wall is the seed and the blocks chained to it: a block on the line
///    counts only if its centre lies within `link` metres of the seed's or of a counted block's.
///    Without a seed nothing counts in that zone. The seed itself never counts.
/// `out` gets one entry per object (1 = delivered).
void deliveredObjects(const Scene& scene, std::span<const ObjectState> objects, std::vector<char>& out);

} // namespace bebal
