#include "core/sim/bodygrid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bebal {

void BodyGrid::setBounds(Vec2 min, Vec2 max)
{
    m_min = min;
    m_max = Vec2{std::max(max.x, min.x + kCell), std::max(max.y, min.y + kCell)};
    m_cols = std::clamp(static_cast<int>(std::ceil((m_max.x - m_min.x) / kCell)), 1, 4096);
    m_rows = std::clamp(static_cast<int>(std::ceil((m_max.y - m_min.y) / kCell)), 1, 4096);
    m_cellStart.assign(static_cast<size_t>(m_cols * m_rows + 1), 0);
}

void BodyGrid::begin(int count)
{
    // Bodies keep their outline from the last step unless set() again (resting bodies are not
    // re-placed); new ones start disabled.
    m_bodies.resize(static_cast<size_t>(count));
    m_stamp.resize(static_cast<size_t>(count), 0);
}

void BodyGrid::set(int index, const Vec2* vertices, int vertexCount, bool enabled)
{
    Body& b = m_bodies[static_cast<size_t>(index)];
    b.n = std::clamp(vertexCount, 0, kMaxVertices);
    double cx = 0, cy = 0, twiceArea = 0;
    for (int i = 0; i < b.n; ++i) {
        b.v[i] = vertices[i];
        cx += vertices[i].x;
        cy += vertices[i].y;
        twiceArea += vertices[i].cross(vertices[(i + 1) % b.n]);
    }
    // castOne's clipping needs outward normals, i.e. counter-clockwise vertices.
    if (twiceArea < 0)
        std::reverse(b.v, b.v + b.n);
    b.centre = b.n > 0 ? Vec2{cx / b.n, cy / b.n} : Vec2{0, 0};
    double r = 0;
    for (int i = 0; i < b.n; ++i)
        r = std::max(r, (b.v[i] - b.centre).lengthSquared());
    b.radius = std::sqrt(r);
    b.enabled = enabled && b.n >= 3;
}

void BodyGrid::end()
{
    if (m_bodies.size() < static_cast<size_t>(kExhaustiveBelow))
        return;
    // Counting sort of (cell, body) pairs into CSR arrays; capacities persist between steps.
    std::fill(m_cellStart.begin(), m_cellStart.end(), 0);
    m_outside.clear();
    auto cellRange = [&](const Body& b, int* c0, int* c1, int* r0, int* r1) {
        *c0 = static_cast<int>(std::floor((b.centre.x - b.radius - m_min.x) / kCell));
        *c1 = static_cast<int>(std::floor((b.centre.x + b.radius - m_min.x) / kCell));
        *r0 = static_cast<int>(std::floor((b.centre.y - b.radius - m_min.y) / kCell));
        *r1 = static_cast<int>(std::floor((b.centre.y + b.radius - m_min.y) / kCell));
        return *c0 >= 0 && *r0 >= 0 && *c1 < m_cols && *r1 < m_rows;
    };
    for (size_t i = 0; i < m_bodies.size(); ++i) {
        const Body& b = m_bodies[i];
        if (!b.enabled)
            continue;
        int c0, c1, r0, r1;
        if (!cellRange(b, &c0, &c1, &r0, &r1)) {
            m_outside.push_back(static_cast<int>(i));
            continue;
        }
        for (int r = r0; r <= r1; ++r)
            for (int c = c0; c <= c1; ++c)
                ++m_cellStart[static_cast<size_t>(r * m_cols + c + 1)];
    }
    for (size_t i = 1; i < m_cellStart.size(); ++i)
        m_cellStart[i] += m_cellStart[i - 1];
    m_cellItems.resize(static_cast<size_t>(m_cellStart.back()));
    // Second pass: place each body at its cell's running cursor.
    m_fill.assign(m_cellStart.begin(), m_cellStart.end() - 1);
    for (size_t i = 0; i < m_bodies.size(); ++i) {
        const Body& b = m_bodies[i];
        if (!b.enabled)
            continue;
        int c0, c1, r0, r1;
        if (!cellRange(b, &c0, &c1, &r0, &r1))
            continue;
        for (int r = r0; r <= r1; ++r)
            for (int c = c0; c <= c1; ++c)
                m_cellItems[static_cast<size_t>(m_fill[static_cast<size_t>(r * m_cols + c)]++)] = static_cast<int>(i);
    }
}

double BodyGrid::castOne(int index, Vec2 o, Vec2 d, double maxRange) const
{
    const Body& b = m_bodies[static_cast<size_t>(index)];
    // Quick reject with the bounding circle.
    const double ox = b.centre.x - o.x, oy = b.centre.y - o.y;
    const double along = ox * d.x + oy * d.y;
    const double perp = ox * d.y - oy * d.x;
    if (std::abs(perp) > b.radius || along < -b.radius || along - b.radius > maxRange)
        return maxRange;
    // Cyrus–Beck clipping of the ray against the convex polygon.
    double tEnter = 0, tExit = maxRange;
    for (int i = 0; i < b.n; ++i) {
        const Vec2 a = b.v[i];
        const Vec2 c = b.v[(i + 1) % b.n];
        // Outward normal of a counter-clockwise edge.
        const double nx = c.y - a.y, ny = -(c.x - a.x);
        const double num = nx * (a.x - o.x) + ny * (a.y - o.y);
        const double den = nx * d.x + ny * d.y;
        if (den == 0) {
            if (num < 0)
                return maxRange; // parallel and outside
            continue;
        }
        const double t = num / den;
        if (den < 0)
            tEnter = std::max(tEnter, t);
        else
            tExit = std::min(tExit, t);
        if (tEnter > tExit)
            return maxRange;
    }
    return tEnter;
}

double BodyGrid::distance(int index, Vec2 p) const
{
    const Body& b = m_bodies[static_cast<size_t>(index)];
    if (b.n == 0)
        return std::numeric_limits<double>::infinity();
    bool inside = b.n >= 3;
    Vec2 offset[kMaxVertices];
    double squared[kMaxVertices];
    double nearest = std::numeric_limits<double>::infinity();
    for (int i = 0; i < b.n; ++i) {
        const Vec2 a = b.v[i];
        const Vec2 e = b.v[(i + 1) % b.n] - a;
        const double len2 = e.lengthSquared();
        const double s = len2 > 0 ? std::clamp((p - a).dot(e) / len2, 0.0, 1.0) : 0.0;
        offset[i] = p - (a + e * s);
        squared[i] = offset[i].lengthSquared();
        nearest = std::min(nearest, squared[i]);
        if (e.cross(p - a) < 0)
            inside = false; // right of a counter-clockwise edge: outside
    }
    if (inside)
        return 0.0;
    // The minimum of the edges' hypot() lengths, as before, but only the edges whose squared
    // length is within rounding of the least are measured (usually one): the others are longer
    // by far more than hypot's last-bit error.
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < b.n; ++i)
        if (squared[i] <= nearest * (1 + 1e-12))
            best = std::min(best, offset[i].length());
    return best;
}

double BodyGrid::clearance(Vec2 p, double needed, int ignore, int ignoreAlso) const
{
    double best = needed;
    auto test = [&](int i) {
        const Body& b = m_bodies[static_cast<size_t>(i)];
        if (i == ignore || i == ignoreAlso || !b.enabled)
            return;
        const double dx = b.centre.x - p.x, dy = b.centre.y - p.y;
        const double reach = best + b.radius;
        if (dx * dx + dy * dy < reach * reach)
            best = std::max(0.0, std::sqrt(dx * dx + dy * dy) - b.radius);
    };
    if (m_bodies.size() < static_cast<size_t>(kExhaustiveBelow)) {
        for (int i = 0; i < static_cast<int>(m_bodies.size()); ++i)
            test(i);
        return best;
    }
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(needed))
        return 0;
    for (int i : m_outside)
        test(i);
    // Every body a circle of radius `needed` around p can touch is listed in a cell it overlaps
    // (bodies are listed in every cell their circle's box overlaps).
    const int c0 = std::max(0, static_cast<int>(std::floor((p.x - needed - m_min.x) / kCell)));
    const int c1 = std::min(m_cols - 1, static_cast<int>(std::floor((p.x + needed - m_min.x) / kCell)));
    const int r0 = std::max(0, static_cast<int>(std::floor((p.y - needed - m_min.y) / kCell)));
    const int r1 = std::min(m_rows - 1, static_cast<int>(std::floor((p.y + needed - m_min.y) / kCell)));
    for (int r = r0; r <= r1; ++r)
        for (int c = c0; c <= c1; ++c) {
            const int cell = r * m_cols + c;
            for (int k = m_cellStart[static_cast<size_t>(cell)]; k < m_cellStart[static_cast<size_t>(cell + 1)]; ++k)
                test(m_cellItems[static_cast<size_t>(k)]);
        }
    return best;
}

double BodyGrid::cast(Vec2 o, Vec2 d, double maxRange, int ignore, int* body, const std::vector<char>* filter, int ignoreAlso) const
{
    // Non-finite rays see nothing (the grid walk would index with them).
    if (!std::isfinite(o.x) || !std::isfinite(o.y) || !std::isfinite(d.x) || !std::isfinite(d.y) || !(maxRange > 0)) {
        if (body)
            *body = -1;
        return maxRange > 0 ? maxRange : 0;
    }
    double best = maxRange;
    int bestBody = -1;
    auto test = [&](int i) {
        if (i == ignore || i == ignoreAlso || !m_bodies[static_cast<size_t>(i)].enabled)
            return;
        if (filter && !(*filter)[static_cast<size_t>(i)])
            return;
        const double t = castOne(i, o, d, best);
        if (t < best) {
            best = t;
            bestBody = i;
        }
    };
    if (m_bodies.size() < static_cast<size_t>(kExhaustiveBelow)) {
        for (int i = 0; i < static_cast<int>(m_bodies.size()); ++i)
            test(i);
        if (body)
            *body = bestBody;
        return best;
    }
    if (++m_query == 0) {
        // The stamps wrapped around: forget them all, or bodies stamped 0 would be skipped.
        std::fill(m_stamp.begin(), m_stamp.end(), 0u);
        m_query = 1;
    }
    for (int i : m_outside)
        test(i);
    // Amanatides–Woo walk over the cells the ray crosses, nearest first.
    double x = (o.x - m_min.x) / kCell, y = (o.y - m_min.y) / kCell;
    int cx = static_cast<int>(std::floor(x)), cy = static_cast<int>(std::floor(y));
    const int stepX = d.x > 0 ? 1 : -1, stepY = d.y > 0 ? 1 : -1;
    const double inf = std::numeric_limits<double>::infinity();
    const double dtX = d.x != 0 ? std::abs(kCell / d.x) : inf;
    const double dtY = d.y != 0 ? std::abs(kCell / d.y) : inf;
    double tX = d.x != 0 ? ((d.x > 0 ? (cx + 1 - x) : (x - cx)) * kCell) / std::abs(d.x) : inf;
    double tY = d.y != 0 ? ((d.y > 0 ? (cy + 1 - y) : (y - cy)) * kCell) / std::abs(d.y) : inf;
    double tCell = 0;
    // A body overlapping several cells can be hit in a later cell than the one it is listed
    // in first; testing each body once per query (stamps) and stopping only when the next
    // cell starts beyond the best hit keeps the result exact.
    while (tCell <= best) {
        if (cx >= 0 && cy >= 0 && cx < m_cols && cy < m_rows) {
            const int cell = cy * m_cols + cx;
            for (int k = m_cellStart[static_cast<size_t>(cell)]; k < m_cellStart[static_cast<size_t>(cell + 1)]; ++k) {
                const int i = m_cellItems[static_cast<size_t>(k)];
                if (m_stamp[static_cast<size_t>(i)] == m_query)
                    continue;
                m_stamp[static_cast<size_t>(i)] = m_query;
                test(i);
            }
        } else if ((cx < 0 && stepX < 0) || (cy < 0 && stepY < 0) || (cx >= m_cols && stepX > 0) || (cy >= m_rows && stepY > 0)) {
            break; // left the grid for good
        }
        if (tX < tY) {
            tCell = tX;
            tX += dtX;
            cx += stepX;
        } else {
            tCell = tY;
            tY += dtY;
            cy += stepY;
        }
        if (tCell > maxRange)
            break;
    }
    if (body)
        *body = bestBody;
    return best;
}

} // namespace bebal
