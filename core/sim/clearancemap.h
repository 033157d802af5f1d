#pragma once

#include "core/sim/geometry.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace bebal {

/// Lower bounds on the distance from a point to the nearest static segment (the walls), so
/// that a beam or a moving body that cannot reach any wall is not tested against them.
///
/// A uniform grid covers the segments (with a margin); each cell stores its Chebyshev ring
/// distance, in cells, to the nearest cell a segment crosses (exact two-pass chessboard
/// distance transform). Every segment then lies outside the square block of cells around the
/// query's cell that holds no crossed cell, so the distance from the point to that block's
/// border is a lower bound on its distance to every segment. Points outside the grid use the
/// distance to the segments' bounding box. Immutable after construction: safe from any thread.
class ClearanceMap {
public:
    /// Builds the map. `cellSize` in metres (> 0; it grows when the grid would exceed about four
    /// million cells). Segments with a non-finite coordinate are ignored (the ray caster never
    /// hits them either). An empty list gives +infinity everywhere.
    explicit ClearanceMap(const std::vector<Segment>& segments, double cellSize = kDefaultCellSize);

    /// A lower bound (metres, ≥ 0, possibly +infinity) on the distance from `p` to every segment;
    /// 0 for a non-finite point. Never allocates; a few dozen instructions.
    [[nodiscard]] double lowerBound(Vec2 p) const;

    /// Grid pitch actually used, in metres.
    [[nodiscard]] double cellSize() const { return m_cell; }

    static constexpr double kDefaultCellSize = 0.1;

    /// The map of `segments` at the default cell size, shared: a world built again on the same
    /// walls (every trial of an evolution) reuses the map instead of rebuilding it (about 2 ms
    /// for a 24 m arena). Keeps the few most recently asked wall sets; thread-safe.
    [[nodiscard]] static std::shared_ptr<const ClearanceMap> shared(const std::vector<Segment>& segments);

private:
    bool m_empty = true;
    Bounds m_bounds;        ///< of the finite segments
    Vec2 m_origin{0, 0};    ///< lower-left corner of cell (0, 0)
    double m_cell = kDefaultCellSize;
    double m_inverse = 1 / kDefaultCellSize;
    int m_cols = 0;
    int m_rows = 0;
    std::vector<std::uint16_t> m_rings; ///< per cell: Chebyshev distance to the nearest crossed cell
};

} // namespace bebal
