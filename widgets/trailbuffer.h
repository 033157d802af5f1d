#pragma once

#include "core/sim/geometry.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace bebal {

/// The points a robot passed, oldest first, in a ring buffer of fixed capacity: appending to a
/// full buffer drops the oldest point. A break (a robot moved by hand) is stored as a marker.
class TrailBuffer {
public:
    /// Points (and breaks) kept.
    static constexpr std::size_t kCapacity = 1500;

    /// Appends a point (metres).
    void push(Vec2 p)
    {
        if (m_points.empty())
            m_points.resize(kCapacity);
        if (m_count < m_points.size()) {
            m_points[(m_start + m_count) % m_points.size()] = p;
            ++m_count;
        } else {
            m_points[m_start] = p;
            m_start = (m_start + 1) % m_points.size();
            // The dropped points may have been the extremes: shrink the box once per lap.
            if (m_start == 0)
                recomputeBounds();
        }
        include(p);
    }
    /// Ends the current line: the next point starts a new one (nothing if the buffer is empty).
    void pushBreak()
    {
        if (m_count > 0)
            push(Vec2{std::numeric_limits<double>::quiet_NaN(), 0});
    }
    /// Entries stored, breaks included.
    [[nodiscard]] std::size_t size() const { return m_count; }
    /// Entry `i`, 0 = oldest; test it with isBreak().
    [[nodiscard]] Vec2 at(std::size_t i) const { return m_points[(m_start + i) % m_points.size()]; }
    [[nodiscard]] static bool isBreak(Vec2 p) { return std::isnan(p.x); }
    /// Calls `f(i, point)` for every entry, oldest first (i = 0 … size() - 1), without the
    /// per-entry index arithmetic of at().
    template <class F>
    void forEach(F&& f) const
    {
        const std::size_t first = std::min(m_count, m_points.size() - std::min(m_start, m_points.size()));
        for (std::size_t i = 0; i < first; ++i)
            f(i, m_points[m_start + i]);
        for (std::size_t i = first; i < m_count; ++i)
            f(i, m_points[i - first]);
    }
    /// A box (metres: min x, min y, max x, max y) holding every stored point, perhaps larger;
    /// empty (min > max) when there are none. For skipping trails far off screen.
    [[nodiscard]] Vec2 boundsMin() const { return m_min; }
    [[nodiscard]] Vec2 boundsMax() const { return m_max; }
    /// Points stored, breaks not counted.
    [[nodiscard]] int pointCount() const
    {
        int n = 0;
        for (std::size_t i = 0; i < m_count; ++i)
            n += isBreak(at(i)) ? 0 : 1;
        return n;
    }

private:
    void include(Vec2 p)
    {
        if (isBreak(p))
            return;
        m_min = Vec2{std::min(m_min.x, p.x), std::min(m_min.y, p.y)};
        m_max = Vec2{std::max(m_max.x, p.x), std::max(m_max.y, p.y)};
    }
    void recomputeBounds()
    {
        m_min = Vec2{kHuge, kHuge};
        m_max = Vec2{-kHuge, -kHuge};
        for (std::size_t i = 0; i < m_count; ++i)
            include(at(i));
    }

    static constexpr double kHuge = std::numeric_limits<double>::max();
    std::vector<Vec2> m_points;
    Vec2 m_min{kHuge, kHuge};
    Vec2 m_max{-kHuge, -kHuge};
    std::size_t m_start = 0;
    std::size_t m_count = 0;
};

} // namespace bebal
