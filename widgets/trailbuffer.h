#pragma once

#include "core/sim/geometry.h"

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
        }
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
    /// Points stored, breaks not counted.
    [[nodiscard]] int pointCount() const
    {
        int n = 0;
        for (std::size_t i = 0; i < m_count; ++i)
            n += isBreak(at(i)) ? 0 : 1;
        return n;
    }

private:
    std::vector<Vec2> m_points;
    std::size_t m_start = 0;
    std::size_t m_count = 0;
};

} // namespace bebal
