#include "core/sim/clearancemap.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>

namespace bebal {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Cells around the segments' bounding box: beyond it the bounding-box distance is used.
constexpr int kMarginCells = 30;
constexpr std::uint16_t kFar = 65535;

/// True if segment ab overlaps the box [lo, hi] (separating axes: the box's two and the segment's normal).
bool segmentTouchesBox(Vec2 a, Vec2 b, Vec2 lo, Vec2 hi)
{
    if (std::max(a.x, b.x) < lo.x || std::min(a.x, b.x) > hi.x || std::max(a.y, b.y) < lo.y || std::min(a.y, b.y) > hi.y)
        return false;
    const Vec2 e = b - a;
    const Vec2 corners[4] = {lo, Vec2{hi.x, lo.y}, hi, Vec2{lo.x, hi.y}};
    bool below = false, above = false;
    for (const Vec2& c : corners) {
        const double side = e.cross(c - a);
        below = below || side <= 0;
        above = above || side >= 0;
    }
    return below && above;
}

/// Wall sets whose maps shared() keeps (most recently asked first).
constexpr size_t kSharedMaps = 4;

/// Same segments, bit for bit (so -0.0 and 0.0 differ, which only costs a rebuild).
bool sameSegments(const std::vector<Segment>& a, const std::vector<Segment>& b)
{
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(Segment)) == 0);
}

} // namespace

std::shared_ptr<const ClearanceMap> ClearanceMap::shared(const std::vector<Segment>& segments)
{
    struct Entry {
        std::vector<Segment> segments;
        std::shared_ptr<const ClearanceMap> map;
    };
    static std::mutex mutex;
    static std::vector<Entry> cache;
    {
        std::lock_guard lock(mutex);
        for (size_t i = 0; i < cache.size(); ++i)
            if (sameSegments(cache[i].segments, segments)) {
                std::rotate(cache.begin(), cache.begin() + static_cast<std::ptrdiff_t>(i), cache.begin() + static_cast<std::ptrdiff_t>(i) + 1);
                return cache.front().map;
            }
    }
    // Built outside the lock: two threads may build the same map once each, which is harmless.
    auto map = std::make_shared<const ClearanceMap>(segments);
    std::lock_guard lock(mutex);
    cache.insert(cache.begin(), Entry{segments, map});
    if (cache.size() > kSharedMaps)
        cache.pop_back();
    return map;
}

ClearanceMap::ClearanceMap(const std::vector<Segment>& segments, double cellSize)
{
    std::vector<Segment> finite;
    for (const Segment& s : segments)
        if (std::isfinite(s.a.x) && std::isfinite(s.a.y) && std::isfinite(s.b.x) && std::isfinite(s.b.y))
            finite.push_back(s);
    if (finite.empty())
        return;
    m_empty = false;
    m_bounds = Bounds{Vec2{kInf, kInf}, Vec2{-kInf, -kInf}};
    for (const Segment& s : finite) {
        m_bounds.min = Vec2{std::min({m_bounds.min.x, s.a.x, s.b.x}), std::min({m_bounds.min.y, s.a.y, s.b.y})};
        m_bounds.max = Vec2{std::max({m_bounds.max.x, s.a.x, s.b.x}), std::max({m_bounds.max.y, s.a.y, s.b.y})};
    }
    m_cell = cellSize > 0 && std::isfinite(cellSize) ? cellSize : kDefaultCellSize;
    const Vec2 extent = m_bounds.size();
    for (;;) {
        const double cols = std::ceil(extent.x / m_cell) + 2 * kMarginCells + 1;
        const double rows = std::ceil(extent.y / m_cell) + 2 * kMarginCells + 1;
        if (cols * rows <= 4.0e6)
            break;
        m_cell *= 2;
    }
    m_inverse = 1 / m_cell;
    m_cols = static_cast<int>(std::ceil(extent.x / m_cell)) + 2 * kMarginCells + 1;
    m_rows = static_cast<int>(std::ceil(extent.y / m_cell)) + 2 * kMarginCells + 1;
    m_origin = Vec2{m_bounds.min.x - kMarginCells * m_cell, m_bounds.min.y - kMarginCells * m_cell};
    m_rings.assign(static_cast<size_t>(m_cols) * static_cast<size_t>(m_rows), kFar);
    // Crossed cells (ring 0): every cell whose box, fattened a little against rounding, the
    // segment touches.
    const double fat = 1e-6 + 1e-9 * std::max({std::abs(m_origin.x), std::abs(m_origin.y), extent.x, extent.y});
    for (const Segment& s : finite) {
        const int c0 = std::clamp(static_cast<int>(std::floor((std::min(s.a.x, s.b.x) - fat - m_origin.x) * m_inverse)), 0, m_cols - 1);
        const int c1 = std::clamp(static_cast<int>(std::floor((std::max(s.a.x, s.b.x) + fat - m_origin.x) * m_inverse)), 0, m_cols - 1);
        const int r0 = std::clamp(static_cast<int>(std::floor((std::min(s.a.y, s.b.y) - fat - m_origin.y) * m_inverse)), 0, m_rows - 1);
        const int r1 = std::clamp(static_cast<int>(std::floor((std::max(s.a.y, s.b.y) + fat - m_origin.y) * m_inverse)), 0, m_rows - 1);
        for (int r = r0; r <= r1; ++r)
            for (int c = c0; c <= c1; ++c) {
                const Vec2 lo{m_origin.x + c * m_cell - fat, m_origin.y + r * m_cell - fat};
                const Vec2 hi{m_origin.x + (c + 1) * m_cell + fat, m_origin.y + (r + 1) * m_cell + fat};
                if (segmentTouchesBox(s.a, s.b, lo, hi))
                    m_rings[static_cast<size_t>(r) * static_cast<size_t>(m_cols) + static_cast<size_t>(c)] = 0;
            }
    }
    // Chessboard distance transform: a forward and a backward pass over the 8-neighbourhood.
    auto at = [&](int c, int r) -> std::uint16_t& { return m_rings[static_cast<size_t>(r) * static_cast<size_t>(m_cols) + static_cast<size_t>(c)]; };
    auto relax = [&](std::uint16_t& v, int c, int r) {
        if (c >= 0 && r >= 0 && c < m_cols && r < m_rows && at(c, r) < kFar)
            v = std::min<std::uint16_t>(v, static_cast<std::uint16_t>(at(c, r) + 1));
    };
    for (int r = 0; r < m_rows; ++r)
        for (int c = 0; c < m_cols; ++c) {
            std::uint16_t& v = at(c, r);
            relax(v, c - 1, r);
            relax(v, c - 1, r - 1);
            relax(v, c, r - 1);
            relax(v, c + 1, r - 1);
        }
    for (int r = m_rows - 1; r >= 0; --r)
        for (int c = m_cols - 1; c >= 0; --c) {
            std::uint16_t& v = at(c, r);
            relax(v, c + 1, r);
            relax(v, c + 1, r + 1);
            relax(v, c, r + 1);
            relax(v, c - 1, r + 1);
        }
}

double ClearanceMap::lowerBound(Vec2 p) const
{
    if (m_empty)
        return kInf;
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
        return 0;
    const double gx = (p.x - m_origin.x) * m_inverse, gy = (p.y - m_origin.y) * m_inverse;
    const int c = static_cast<int>(std::floor(gx)), r = static_cast<int>(std::floor(gy));
    if (c < 0 || r < 0 || c >= m_cols || r >= m_rows) {
        // Outside the grid: every segment lies within its bounding box.
        const double dx = std::max({m_bounds.min.x - p.x, 0.0, p.x - m_bounds.max.x});
        const double dy = std::max({m_bounds.min.y - p.y, 0.0, p.y - m_bounds.max.y});
        return std::hypot(dx, dy);
    }
    const int k = m_rings[static_cast<size_t>(r) * static_cast<size_t>(m_cols) + static_cast<size_t>(c)];
    if (k == 0)
        return 0;
    if (k == kFar)
        return kInf; // unreachable with segments present; kept for safety
    // Cells within Chebyshev distance k - 1 of (c, r) are crossed by no segment: every segment
    // lies outside that block, at least as far as the block's nearest border.
    const double x0 = m_origin.x + (c - (k - 1)) * m_cell, x1 = m_origin.x + (c + k) * m_cell;
    const double y0 = m_origin.y + (r - (k - 1)) * m_cell, y1 = m_origin.y + (r + k) * m_cell;
    const double d = std::min({p.x - x0, x1 - p.x, p.y - y0, y1 - p.y});
    // The segments were fattened into cells by far more than this rounding allowance.
    return std::max(0.0, d - 1e-9 * (1 + std::abs(p.x) + std::abs(p.y)));
}

} // namespace bebal
