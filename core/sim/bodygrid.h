#pragma once

#include "core/sim/geometry.h"

#include <cstdint>
#include <vector>

namespace bebal {

/// Ray casting against the moving bodies (robots, blocks) of one world. Each body is a convex
/// polygon in world coordinates, refreshed once per step with update(); a uniform grid of
/// 1 m cells keeps casts cheap for many bodies, and small worlds are tested exhaustively.
/// Not thread-safe: one per world, used on the world's thread. No allocation after the first update().
class BodyGrid {
public:
    /// Bodies are identified by index; `vertexCount` ≤ kMaxVertices.
    static constexpr int kMaxVertices = 8;
    /// Below this many bodies every query tests every body (no grid).
    static constexpr int kExhaustiveBelow = 24;

    /// Sets the area covered by the grid (bodies outside it are still found, exhaustively).
    void setBounds(Vec2 min, Vec2 max);
    /// Starts a new step with `count` bodies; bodies not set() again keep their last outline
    /// (new ones are disabled until set()).
    void begin(int count);
    /// Sets body `index`'s outline (world frame, convex, either winding; at most kMaxVertices are
    /// used) and whether rays see it. Outlines with fewer than three vertices are never seen.
    void set(int index, const Vec2* vertices, int vertexCount, bool enabled);
    /// Finishes the step: rebuilds the grid.
    void end();

    /// Nearest body hit by the unit-direction ray within maxRange, ignoring bodies `ignore` and
    /// `ignoreAlso` (-1 = none; e.g. a robot and the block it carries). Returns the distance
    /// (maxRange if none; 0 if the origin is inside a body) and the body in *body (-1 if none).
    /// `filter`, if given, limits the test to bodies for which filter[index] is true.
    [[nodiscard]] double cast(Vec2 origin, Vec2 dir, double maxRange, int ignore, int* body, const std::vector<char>* filter = nullptr,
                              int ignoreAlso = -1) const;

    /// Centre and bounding radius of a body (for quick angular tests by sensors).
    [[nodiscard]] Vec2 centre(int index) const { return m_bodies[static_cast<size_t>(index)].centre; }
    /// Body `index`'s bounding radius around its position, m.
    [[nodiscard]] double radius(int index) const { return m_bodies[static_cast<size_t>(index)].radius; }
    /// True if body `index` takes part in casts and distance queries.
    [[nodiscard]] bool enabled(int index) const { return m_bodies[static_cast<size_t>(index)].enabled; }
    /// The number of bodies.
    [[nodiscard]] int count() const { return static_cast<int>(m_bodies.size()); }
    /// Distance from `origin` along `dir` to body `index`, or maxRange if the ray misses it.
    [[nodiscard]] double castOne(int index, Vec2 origin, Vec2 dir, double maxRange) const;
    /// Distance from `point` to the nearest point of body `index`'s outline, 0 if inside (m).
    [[nodiscard]] double distance(int index, Vec2 point) const;
    /// A lower bound (m) on the distance from `point` to every enabled body except `ignore` and
    /// `ignoreAlso` (their bounding circles), or `needed` if none is nearer than that: bodies
    /// beyond `needed` need not be looked at, which keeps the grid query small.
    [[nodiscard]] double clearance(Vec2 point, double needed, int ignore, int ignoreAlso = -1) const;

private:
    struct Body {
        Vec2 v[kMaxVertices];
        int n = 0;
        Vec2 centre;
        double radius = 0;
        bool enabled = false;
    };
    static constexpr double kCell = 1.0;

    std::vector<Body> m_bodies;
    Vec2 m_min{0, 0};
    Vec2 m_max{1, 1};
    int m_cols = 1;
    int m_rows = 1;
    std::vector<int> m_cellStart; ///< CSR offsets, m_cols*m_rows + 1
    std::vector<int> m_cellItems;
    std::vector<int> m_outside;   ///< bodies not fully inside the grid: always tested
    std::vector<int> m_fill;      ///< per-cell cursor while filling
    mutable std::vector<std::uint32_t> m_stamp; ///< per body: last query that tested it
    mutable std::uint32_t m_query = 0;
};

} // namespace bebal
