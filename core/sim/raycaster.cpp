#include "core/sim/raycaster.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace bebal {

namespace {

/// A ray passing within this distance (m) of a segment point touches it.
constexpr double kOnLine = 1e-9;
/// Hits this little behind the origin (m) are rounding: they count as distance 0.
constexpr double kBehind = 1e-9;
/// sin² of the angle below which a segment counts as parallel to the ray.
constexpr double kParallelSquared = 1e-20;
/// Direction components smaller than this are treated as exactly 0 by the walk: over any grid
/// a ray can cross, the drift stays far below the cells' fattening.
constexpr double kTinyComponent = 1e-15;
/// Grids larger than this get coarser cells (memory stays below ~4 MB of offsets).
constexpr long long kMaxCells = 1 << 20;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// The exact ray-versus-segment test shared by the grid walk and intersect().
/// Ray p + t·d (|d| = 1), segment a + s·e, s ∈ [0, 1]. Returns t ≥ 0 or -1 for a miss.
inline double hitSegment(double px, double py, double dx, double dy, double ax, double ay, double ex, double ey)
{
    const double wx = ax - px;
    const double wy = ay - py;
    // Signed distances of a and b from the ray's line (d is a unit vector).
    const double offA = dx * wy - dy * wx;
    const double den = dx * ey - dy * ex; // cross(d, e)
    const double offB = offA + den;
    if ((offA > kOnLine && offB > kOnLine) || (offA < -kOnLine && offB < -kOnLine))
        return -1;
    const double ta = wx * dx + wy * dy; // where a projects onto the ray
    const double te = ex * dx + ey * dy;
    double t;
    if (den * den > kParallelSquared * (ex * ex + ey * ey)) {
        // The crossing of the two lines, clamped onto the segment: a ray that grazes an endpoint
        // within kOnLine gets that endpoint, not a point on the segment's extension.
        const double s = std::clamp(-offA / den, 0.0, 1.0);
        t = ta + s * te;
    } else {
        // Parallel (or a point): the ray runs along the segment; it hits where it first touches.
        const double lo = std::min(ta, ta + te);
        const double hi = std::max(ta, ta + te);
        if (hi < -kBehind)
            return -1;
        t = std::max(lo, 0.0); // an origin on the segment touches it at once
    }
    if (t < -kBehind)
        return -1;
    return t > 0 ? t : 0;
}

} // namespace

RayCaster::RayCaster(std::vector<Segment> segments, double cellSize)
    : m_segments(std::move(segments))
    , m_cellSize(std::isfinite(cellSize) && cellSize > 0 ? cellSize : kDefaultCellSize)
{
    build();
}

double RayCaster::intersect(Vec2 origin, Vec2 dir, const Segment& segment)
{
    return hitSegment(origin.x, origin.y, dir.x, dir.y, segment.a.x, segment.a.y, segment.b.x - segment.a.x,
                      segment.b.y - segment.a.y);
}

void RayCaster::build()
{
    const auto usable = [](const Segment& s) {
        return std::isfinite(s.a.x) && std::isfinite(s.a.y) && std::isfinite(s.b.x) && std::isfinite(s.b.y);
    };
    if (std::none_of(m_segments.begin(), m_segments.end(), usable)) {
        m_cellStart.assign(1, 0);
        return;
    }
    Vec2 lo{kInfinity, kInfinity};
    Vec2 hi{-kInfinity, -kInfinity};
    double longest = 0;
    for (const Segment& s : m_segments) {
        if (!usable(s))
            continue;
        lo = {std::min({lo.x, s.a.x, s.b.x}), std::min({lo.y, s.a.y, s.b.y})};
        hi = {std::max({hi.x, s.a.x, s.b.x}), std::max({hi.y, s.a.y, s.b.y})};
        longest = std::max(longest, (s.b - s.a).length());
    }
    m_bounds = {lo, hi};

    // Cells list every segment passing within `fatten` of them: far more than the rounding of the
    // walk or the kOnLine tolerance, so a hit is always found in the cell the ray is in.
    const double scale = std::max({1.0, std::abs(lo.x), std::abs(lo.y), std::abs(hi.x), std::abs(hi.y), longest});
    const double fatten = 1e-6 * std::max(1.0, scale * 1e-3);
    const double margin = 4 * fatten;
    m_gridMin = lo - Vec2{margin, margin};
    const Vec2 extent = hi - lo + Vec2{2 * margin, 2 * margin};
    for (;;) {
        const double cols = std::max(1.0, std::ceil(extent.x / m_cellSize));
        const double rows = std::max(1.0, std::ceil(extent.y / m_cellSize));
        if (cols * rows <= double(kMaxCells)) {
            m_columns = int(cols);
            m_rows = int(rows);
            break;
        }
        m_cellSize *= std::sqrt(cols * rows / double(kMaxCells)) * 1.01;
    }
    m_inverseCell = 1 / m_cellSize;

    const auto cellOf = [this](double v, double origin, int count) {
        const double c = std::floor((v - origin) * m_inverseCell);
        return int(std::clamp(c, 0.0, double(count - 1)));
    };
    // Visits each cell whose fattened box the segment really crosses (separating-axis test on the
    // segment's normal; the bounding box does the two axis tests).
    const auto forEachCell = [&](const Segment& s, auto&& visit) {
        const int c0 = cellOf(std::min(s.a.x, s.b.x) - fatten, m_gridMin.x, m_columns);
        const int c1 = cellOf(std::max(s.a.x, s.b.x) + fatten, m_gridMin.x, m_columns);
        const int r0 = cellOf(std::min(s.a.y, s.b.y) - fatten, m_gridMin.y, m_rows);
        const int r1 = cellOf(std::max(s.a.y, s.b.y) + fatten, m_gridMin.y, m_rows);
        const Vec2 normal = (s.b - s.a).perpendicular();
        const double half = m_cellSize / 2 + fatten;
        const double reach = (std::abs(normal.x) + std::abs(normal.y)) * half;
        for (int r = r0; r <= r1; ++r) {
            for (int c = c0; c <= c1; ++c) {
                const Vec2 centre = m_gridMin + Vec2{(c + 0.5) * m_cellSize, (r + 0.5) * m_cellSize};
                if (std::abs(normal.dot(centre - s.a)) <= reach)
                    visit(r * m_columns + c);
            }
        }
    };

    const std::size_t cellCount = std::size_t(m_columns) * std::size_t(m_rows);
    std::vector<std::int32_t> counts(cellCount, 0);
    for (const Segment& s : m_segments) {
        if (usable(s))
            forEachCell(s, [&](int cell) { ++counts[std::size_t(cell)]; });
    }
    m_cellStart.assign(cellCount + 1, 0);
    for (std::size_t i = 0; i < cellCount; ++i)
        m_cellStart[i + 1] = m_cellStart[i] + counts[i];
    m_items.resize(std::size_t(m_cellStart[cellCount]));
    std::vector<std::int32_t> fill(m_cellStart.begin(), m_cellStart.end() - 1);
    for (std::size_t i = 0; i < m_segments.size(); ++i) {
        const Segment& s = m_segments[i];
        if (!usable(s))
            continue;
        const Item item{s.a.x, s.a.y, s.b.x - s.a.x, s.b.y - s.a.y, std::int32_t(i)};
        forEachCell(s, [&](int cell) { m_items[std::size_t(fill[std::size_t(cell)]++)] = item; });
        m_direct.push_back(item);
    }
    if (m_direct.size() >= kDirectBelow)
        m_direct = {};
}

double RayCaster::cast(Vec2 origin, Vec2 dir, double maxRange) const
{
    return walk(origin, dir, maxRange, nullptr);
}

double RayCaster::cast(Vec2 origin, Vec2 dir, double maxRange, int* segment) const
{
    return walk(origin, dir, maxRange, segment);
}

double RayCaster::castBeyond(Vec2 origin, Vec2 dir, double maxRange, double clear) const
{
    return walk(origin, dir, maxRange, nullptr, clear);
}

bool RayCaster::collectNear(Vec2 centre, double radius, std::vector<Item>& out, std::size_t maxItems) const
{
    out.clear();
    if (!std::isfinite(centre.x) || !std::isfinite(centre.y) || !(radius >= 0))
        return false;
    // Distance from the centre to segment a + s·e, s ∈ [0, 1], with a little slack for rounding:
    // a segment left out lies clearly farther than `radius`.
    const double limit = radius + 1e-6;
    const auto near = [&](const Item& it) {
        const double wx = centre.x - it.ax, wy = centre.y - it.ay;
        const double len2 = it.ex * it.ex + it.ey * it.ey;
        const double s = len2 > 0 ? std::clamp((wx * it.ex + wy * it.ey) / len2, 0.0, 1.0) : 0.0;
        const double qx = wx - s * it.ex, qy = wy - s * it.ey;
        return qx * qx + qy * qy <= limit * limit;
    };
    if (!m_direct.empty()) {
        for (const Item& it : m_direct)
            if (near(it))
                out.push_back(it);
    } else if (!m_items.empty()) {
        // The cells around the circle list every segment that passes through it (fattened cells).
        const auto cellOf = [this](double v, double origin, int count) {
            const double c = std::floor((v - origin) * m_inverseCell);
            return int(std::clamp(c, 0.0, double(count - 1)));
        };
        const int c0 = cellOf(centre.x - limit, m_gridMin.x, m_columns), c1 = cellOf(centre.x + limit, m_gridMin.x, m_columns);
        const int r0 = cellOf(centre.y - limit, m_gridMin.y, m_rows), r1 = cellOf(centre.y + limit, m_gridMin.y, m_rows);
        if (double(c1 - c0 + 1) * double(r1 - r0 + 1) > 4096.0) {
            // A huge circle: every segment once, in index order.
            for (const Segment& seg : m_segments) {
                const Item it{seg.a.x, seg.a.y, seg.b.x - seg.a.x, seg.b.y - seg.a.y, std::int32_t(&seg - m_segments.data())};
                if (std::isfinite(it.ax) && std::isfinite(it.ay) && std::isfinite(it.ex) && std::isfinite(it.ey) && near(it)) {
                    if (out.size() >= maxItems) {
                        out.clear();
                        return false;
                    }
                    out.push_back(it);
                }
            }
            return true;
        }
        for (int r = r0; r <= r1; ++r) {
            for (int c = c0; c <= c1; ++c) {
                const int cell = r * m_columns + c;
                for (std::int32_t k = m_cellStart[std::size_t(cell)], end = m_cellStart[std::size_t(cell) + 1]; k < end; ++k) {
                    const Item& it = m_items[std::size_t(k)];
                    if (!near(it))
                        continue;
                    // A short list is kept free of repeats as it grows (so it never needs more
                    // than maxItems + 1 places: no allocation once reserved); a long one at the end.
                    if (maxItems <= 64) {
                        if (std::any_of(out.begin(), out.end(), [&](const Item& o) { return o.index == it.index; }))
                            continue;
                        if (out.size() >= maxItems) {
                            out.clear();
                            return false;
                        }
                    }
                    out.push_back(it);
                }
            }
        }
        std::sort(out.begin(), out.end(), [](const Item& a, const Item& b) { return a.index < b.index; });
        out.erase(std::unique(out.begin(), out.end(), [](const Item& a, const Item& b) { return a.index == b.index; }), out.end());
    }
    if (out.size() > maxItems) {
        out.clear();
        return false;
    }
    return true;
}

double RayCaster::castList(const std::vector<Item>& items, Vec2 p, Vec2 d, double maxRange)
{
    // walk()'s guards and its direct scan, over the list.
    if (!(maxRange > 0))
        return 0;
    if (items.empty() || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(d.x) || !std::isfinite(d.y))
        return maxRange;
    if (d.lengthSquared() < 0.5)
        return maxRange;
    const double dx = std::abs(d.x) < kTinyComponent ? 0.0 : d.x;
    const double dy = std::abs(d.y) < kTinyComponent ? 0.0 : d.y;
    double best = maxRange;
    for (const Item& it : items) {
        const double t = hitSegment(p.x, p.y, dx, dy, it.ax, it.ay, it.ex, it.ey);
        if (t >= 0 && t < best)
            best = t;
    }
    return best;
}

void RayCaster::sortNearestFirst(Vec2 centre, std::vector<Item>& items, std::vector<double>& bounds)
{
    bounds.resize(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
        const Item& it = items[i];
        const double wx = centre.x - it.ax, wy = centre.y - it.ay;
        const double len2 = it.ex * it.ex + it.ey * it.ey;
        const double s = len2 > 0 ? std::clamp((wx * it.ex + wy * it.ey) / len2, 0.0, 1.0) : 0.0;
        const double qx = wx - s * it.ex, qy = wy - s * it.ey;
        bounds[i] = std::sqrt(qx * qx + qy * qy);
    }
    // Insertion sort of both arrays (short lists; stable, so equal distances keep index order).
    for (std::size_t i = 1; i < items.size(); ++i) {
        const Item it = items[i];
        const double b = bounds[i];
        std::size_t j = i;
        for (; j > 0 && bounds[j - 1] > b; --j) {
            items[j] = items[j - 1];
            bounds[j] = bounds[j - 1];
        }
        items[j] = it;
        bounds[j] = b;
    }
}

double RayCaster::castNearestFirst(const std::vector<Item>& items, const std::vector<double>& bounds, double originOffset,
                                   Vec2 p, Vec2 d, double maxRange)
{
    // castList()'s guards and test per segment.
    if (!(maxRange > 0))
        return 0;
    if (items.empty() || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(d.x) || !std::isfinite(d.y))
        return maxRange;
    if (d.lengthSquared() < 0.5)
        return maxRange;
    const double dx = std::abs(d.x) < kTinyComponent ? 0.0 : d.x;
    const double dy = std::abs(d.y) < kTinyComponent ? 0.0 : d.y;
    // A hit on segment i lies at least bounds[i] - originOffset from the origin; the margin
    // covers the rounding of the bounds and the tests' on-line tolerance.
    const double skip = originOffset + 1e-6;
    double best = maxRange;
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (bounds[i] - skip > best)
            break; // nearest first: every further segment is farther still
        const Item& it = items[i];
        const double t = hitSegment(p.x, p.y, dx, dy, it.ax, it.ay, it.ex, it.ey);
        if (t >= 0 && t < best)
            best = t;
    }
    return best;
}

double RayCaster::walk(Vec2 p, Vec2 d, double maxRange, int* segment, double clear) const
{
    if (segment)
        *segment = -1;
    if (!(maxRange > 0))
        return 0;
    if (m_items.empty() || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(d.x) || !std::isfinite(d.y))
        return maxRange;
    assert(std::abs(d.lengthSquared() - 1) < 1e-6 && "RayCaster::cast needs a unit direction");
    if (d.lengthSquared() < 0.5)
        return maxRange; // no direction (release builds): nothing is hit

    const double dx = std::abs(d.x) < kTinyComponent ? 0.0 : d.x;
    const double dy = std::abs(d.y) < kTinyComponent ? 0.0 : d.y;
    const double inverseX = dx != 0 ? 1 / dx : 0.0;
    const double inverseY = dy != 0 ? 1 / dy : 0.0;
    if (!m_direct.empty()) {
        // The walk's answer without the walk: it visits every cell a hit can lie in and keeps
        // the nearest hit, ties to the lowest index; so does a scan of all segments in index order.
        double best = maxRange;
        int bestIndex = -1;
        for (const Item& it : m_direct) {
            const double t = hitSegment(p.x, p.y, dx, dy, it.ax, it.ay, it.ex, it.ey);
            if (t >= 0 && (t < best || (t == best && bestIndex < 0))) {
                best = t;
                bestIndex = it.index;
            }
        }
        if (segment)
            *segment = bestIndex;
        return best;
    }
    const Vec2 lo = m_gridMin;
    const Vec2 hi = m_gridMin + Vec2{m_columns * m_cellSize, m_rows * m_cellSize};

    // An origin outside the grid starts where the ray enters it (slab clipping).
    double tEnter = 0;
    if (!(p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y)) {
        double tLeave = maxRange;
        const auto clip = [&](double o, double v, double inverse, double from, double to) {
            if (v == 0)
                return o >= from && o <= to;
            const double t0 = (from - o) * inverse;
            const double t1 = (to - o) * inverse;
            tEnter = std::max(tEnter, std::min(t0, t1));
            tLeave = std::min(tLeave, std::max(t0, t1));
            return tEnter <= tLeave;
        };
        if (!clip(p.x, dx, inverseX, lo.x, hi.x) || !clip(p.y, dy, inverseY, lo.y, hi.y))
            return maxRange;
    }
    if (clear > tEnter) {
        // Every hit lies at least `clear` along the ray, in a cell the ray crosses from there on.
        if (!(clear < maxRange))
            return maxRange;
        const double qx = p.x + dx * clear, qy = p.y + dy * clear;
        if (!(qx >= lo.x && qx <= hi.x && qy >= lo.y && qy <= hi.y))
            return maxRange; // the ray has left the grid, which holds every segment, for good
        tEnter = clear;
    }
    const auto cellOf = [this](double v, double origin, int count) {
        const double c = std::floor((v - origin) * m_inverseCell);
        return int(std::clamp(c, 0.0, double(count - 1)));
    };
    int ix = cellOf(p.x + dx * tEnter, lo.x, m_columns);
    int iy = cellOf(p.y + dy * tEnter, lo.y, m_rows);

    // Amanatides–Woo: tMax is the ray distance at which the next x (y) cell border is crossed,
    // measured from the true origin so that it agrees with the hit distances.
    const int stepX = dx > 0 ? 1 : -1;
    const int stepY = dy > 0 ? 1 : -1;
    const double tDeltaX = dx != 0 ? m_cellSize * std::abs(inverseX) : kInfinity;
    const double tDeltaY = dy != 0 ? m_cellSize * std::abs(inverseY) : kInfinity;
    double tMaxX = dx != 0 ? (lo.x + (ix + (dx > 0 ? 1 : 0)) * m_cellSize - p.x) * inverseX : kInfinity;
    double tMaxY = dy != 0 ? (lo.y + (iy + (dy > 0 ? 1 : 0)) * m_cellSize - p.y) * inverseY : kInfinity;

    double best = maxRange;
    int bestIndex = -1;
    const std::int32_t* start = m_cellStart.data();
    const Item* items = m_items.data();
    const int rowStep = stepY * m_columns;
    int cell = iy * m_columns + ix;
    for (;;) {
        for (std::int32_t k = start[cell], end = start[cell + 1]; k < end; ++k) {
            const Item& it = items[k];
            const double t = hitSegment(p.x, p.y, dx, dy, it.ax, it.ay, it.ex, it.ey);
            // Ties go to the lowest index, as a brute-force scan in index order would give.
            if (t >= 0 && (t < best || (t == best && (bestIndex < 0 || it.index < bestIndex)))) {
                best = t;
                bestIndex = it.index;
            }
        }
        // A hit on the border between this cell and the next is listed in both, so once the
        // next cell starts at or beyond the best hit nothing nearer can follow. The step is
        // written without branches: which axis comes next is a coin toss for the predictor.
        const bool alongX = tMaxX < tMaxY;
        if ((alongX ? tMaxX : tMaxY) >= best)
            break;
        ix += alongX ? stepX : 0;
        iy += alongX ? 0 : stepY;
        cell += alongX ? stepX : rowStep;
        tMaxX += alongX ? tDeltaX : 0.0;
        tMaxY += alongX ? 0.0 : tDeltaY;
        if (unsigned(ix) >= unsigned(m_columns) || unsigned(iy) >= unsigned(m_rows))
            break;
    }
    if (segment)
        *segment = bestIndex;
    return best;
}

} // namespace bebal
