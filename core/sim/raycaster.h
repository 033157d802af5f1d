#pragma once

#include "core/sim/geometry.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace bebal {

/// Closest-hit ray casting against static line segments (walls, map polygon edges), a faster
/// stand-in for b2World::RayCast on the part of the world that never moves.
///
/// A uniform grid covers the segments' bounding box; each cell lists the segments that cross it
/// (exact segment-versus-box test, slightly fattened so rounding never drops one), stored in one
/// flat array. A ray walks the cells in order (Amanatides–Woo) and stops at the first cell that
/// starts beyond the best hit. Results equal a brute-force test of every segment.
///
/// Segments are two-sided and have no thickness; a ray passing within 1e-9 m of a segment touches
/// it. A ray whose origin lies on a segment hits it at distance 0; a ray running along a segment
/// hits it where it first touches it. Immutable after
/// construction: every const member is safe to call from any number of threads at once.
class RayCaster {
public:
    /// Builds the grid over all segments. `cellSize` is the grid pitch in metres (> 0, else the
    /// default; it grows when the grid would exceed about a million cells). An empty list is
    /// allowed: every cast then returns maxRange. Segments with a non-finite coordinate keep
    /// their index but are never hit.
    explicit RayCaster(std::vector<Segment> segments, double cellSize = kDefaultCellSize);

    /// Distance in metres along the ray from `origin` in unit direction `dir` to the nearest
    /// segment, or `maxRange` if none is within [0, maxRange] (maxRange may be infinite). Never
    /// negative, never NaN: a non-finite origin or direction, or a zero direction, hits nothing;
    /// maxRange ≤ 0 (or NaN) gives 0. Never allocates. A segment in several cells may be tested
    /// more than once per cast; that is cheaper than remembering which were.
    [[nodiscard]] double cast(Vec2 origin, Vec2 dir, double maxRange) const;
    /// Same, also storing the index (into segments()) of the segment hit in `*segment`, or -1 if
    /// none; of several segments hit at the same distance, the lowest index. `segment` may be null.
    [[nodiscard]] double cast(Vec2 origin, Vec2 dir, double maxRange, int* segment) const;
    /// Same as cast(origin, dir, maxRange), given that no segment lies within `clear` metres of
    /// `origin` (a lower bound such as ClearanceMap's): the walk starts where the ray is `clear`
    /// from its origin, skipping the cells before. The result is the same as cast()'s if the
    /// bound holds; `clear` ≤ 0 is no knowledge.
    [[nodiscard]] double castBeyond(Vec2 origin, Vec2 dir, double maxRange, double clear) const;

    /// The segments, in the order given to the constructor.
    [[nodiscard]] const std::vector<Segment>& segments() const { return m_segments; }
    /// The extent of the (finite) segments; all-zero when there are none.
    [[nodiscard]] Bounds bounds() const { return m_bounds; }
    /// Lower-left corner of grid cell (0, 0), just outside bounds().
    [[nodiscard]] Vec2 gridOrigin() const { return m_gridMin; }
    /// Grid pitch actually used, in metres.
    [[nodiscard]] double cellSize() const { return m_cellSize; }
    /// Grid cells along x (0 when there are no segments).
    [[nodiscard]] int columns() const { return m_columns; }
    /// Grid cells along y (0 when there are no segments).
    [[nodiscard]] int rows() const { return m_rows; }

    /// A segment as a cast tests it (its start point and extent), with its index in segments().
    struct Item {
        double ax; ///< start point, x
        double ay; ///< start point, y
        double ex; ///< extent (b - a), x
        double ey; ///< extent (b - a), y
        std::int32_t index; ///< the segment's index in segments()
    };
    /// Replaces `out` with the (finite) segments that pass within `radius` metres of `centre`, in
    /// index order: a local wall list for casts that start near `centre` (SimRobot's sensors).
    /// Returns false (and leaves `out` empty) if there would be more than `maxItems`.
    bool collectNear(Vec2 centre, double radius, std::vector<Item>& out, std::size_t maxItems) const;
    /// cast(origin, dir, maxRange) against the segments of a list that collectNear(centre, radius)
    /// filled, for a ray that cannot leave the circle: |origin - centre| + maxRange ≤ radius.
    /// Every segment such a ray can reach is in the list, so the answer is cast()'s, bit for bit
    /// (the same test per segment, the nearest hit; tst_raycaster localListsEqualTheGridWalk).
    [[nodiscard]] static double castList(const std::vector<Item>& items, Vec2 origin, Vec2 dir, double maxRange);
    /// Orders a list nearest first: `bounds[i]` becomes the distance from `centre` to the
    /// segment items[i] (no allocation once `bounds` has room for the list).
    static void sortNearestFirst(Vec2 centre, std::vector<Item>& items, std::vector<double>& bounds);
    /// castList() over a list that sortNearestFirst(centre, …) ordered, for a ray whose origin
    /// lies within `originOffset` metres of that centre: it stops at the first segment too far
    /// from the origin to be hit before the nearest hit so far. The same answer, bit for bit
    /// (the nearest hit does not depend on the order; tst_raycaster compares them).
    [[nodiscard]] static double castNearestFirst(const std::vector<Item>& items, const std::vector<double>& bounds, double originOffset,
                                                 Vec2 origin, Vec2 dir, double maxRange);

    /// Default grid pitch (m).
    static constexpr double kDefaultCellSize = 0.5;

    /// Distance along the ray to one segment, or a negative value if the ray misses it; the
    /// exact test cast() applies to each candidate (exposed for brute-force comparisons).
    [[nodiscard]] static double intersect(Vec2 origin, Vec2 dir, const Segment& segment);

private:
    void build();
    [[nodiscard]] double walk(Vec2 origin, Vec2 dir, double maxRange, int* segment, double clear = 0) const;

    std::vector<Segment> m_segments;
    /// Below this many usable segments a cast tests them all, in index order, instead of
    /// walking the grid (a walled arena: its four walls cost less than the cells in between).
    static constexpr size_t kDirectBelow = 16;
    std::vector<Item> m_direct;     ///< every usable segment, if fewer than kDirectBelow
    Bounds m_bounds;
    Vec2 m_gridMin;                 ///< lower-left corner of cell (0, 0)
    double m_cellSize = kDefaultCellSize;
    double m_inverseCell = 1 / kDefaultCellSize;
    int m_columns = 0;
    int m_rows = 0;
    std::vector<std::int32_t> m_cellStart; ///< CSR offsets: cell c's items are [start[c], start[c+1])
    std::vector<Item> m_items;
};

} // namespace bebal
