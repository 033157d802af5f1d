#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace bebal {

/// A 2D point or vector in world coordinates (metres, x right, y up). Plain value type.
struct Vec2 {
    double x = 0; ///< metres (or any unit)
    double y = 0; ///< metres (or any unit)

    constexpr Vec2& operator+=(Vec2 o)
    {
        x += o.x;
        y += o.y;
        return *this;
    }
    constexpr Vec2& operator-=(Vec2 o)
    {
        x -= o.x;
        y -= o.y;
        return *this;
    }
    constexpr Vec2& operator*=(double s)
    {
        x *= s;
        y *= s;
        return *this;
    }
    constexpr Vec2& operator/=(double s)
    {
        x /= s;
        y /= s;
        return *this;
    }
    friend constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
    friend constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
    friend constexpr Vec2 operator-(Vec2 a) { return {-a.x, -a.y}; }
    friend constexpr Vec2 operator*(Vec2 a, double s) { return {a.x * s, a.y * s}; }
    friend constexpr Vec2 operator*(double s, Vec2 a) { return {a.x * s, a.y * s}; }
    friend constexpr Vec2 operator/(Vec2 a, double s) { return {a.x / s, a.y / s}; }
    friend constexpr bool operator==(Vec2 a, Vec2 b) = default;

    /// Dot product.
    [[nodiscard]] constexpr double dot(Vec2 o) const { return x * o.x + y * o.y; }
    /// z of the 3D cross product: > 0 when `o` lies counter-clockwise of this vector.
    [[nodiscard]] constexpr double cross(Vec2 o) const { return x * o.y - y * o.x; }
    /// Squared Euclidean length.
    [[nodiscard]] constexpr double lengthSquared() const { return x * x + y * y; }
    /// Euclidean length.
    [[nodiscard]] double length() const { return std::hypot(x, y); }
    /// Unit vector in the same direction; the zero vector stays zero (never NaN).
    [[nodiscard]] Vec2 normalized() const
    {
        const double len = length();
        return len > 0 ? Vec2{x / len, y / len} : Vec2{};
    }
    /// This vector rotated counter-clockwise by `angle` radians.
    [[nodiscard]] Vec2 rotated(double angle) const
    {
        const double c = std::cos(angle);
        const double s = std::sin(angle);
        return {c * x - s * y, s * x + c * y};
    }
    /// The vector rotated by +90° (counter-clockwise).
    [[nodiscard]] constexpr Vec2 perpendicular() const { return {-y, x}; }
};

/// Dot product of two vectors.
[[nodiscard]] constexpr double dot(Vec2 a, Vec2 b) { return a.dot(b); }
/// z of the cross product a × b.
[[nodiscard]] constexpr double cross(Vec2 a, Vec2 b) { return a.cross(b); }

/// A straight line segment from `a` to `b` (metres). May have zero length (a point).
struct Segment {
    Vec2 a; ///< one end
    Vec2 b; ///< the other end
    friend constexpr bool operator==(const Segment&, const Segment&) = default;
};

/// A closed polygon (the last point connects back to the first), given by its vertices in
/// metres. Counter-clockwise unless stated otherwise where it is used (MapGeometry's holes
/// run clockwise); may be concave.
struct Polygon {
    std::vector<Vec2> points; ///< the vertices, in order
    friend bool operator==(const Polygon&, const Polygon&) = default;
};

/// Signed area of a closed polygon in m² (shoelace): > 0 counter-clockwise, < 0 clockwise.
[[nodiscard]] inline double signedArea(const Polygon& polygon)
{
    const auto& p = polygon.points;
    double twice = 0;
    for (std::size_t i = 0, n = p.size(); i < n; ++i)
        twice += p[i].cross(p[(i + 1) % n]);
    return twice / 2;
}

/// An axis-aligned rectangle [min.x, max.x] × [min.y, max.y] in metres.
struct Bounds {
    Vec2 min; ///< the lower-left corner
    Vec2 max; ///< the upper-right corner
    friend constexpr bool operator==(const Bounds&, const Bounds&) = default;

    /// Width and height (zero or negative when empty).
    [[nodiscard]] constexpr Vec2 size() const { return max - min; }
    /// True if p lies inside or on the border.
    [[nodiscard]] constexpr bool contains(Vec2 p) const
    {
        return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y;
    }
};

/// Convex hull (Andrew's monotone chain), counter-clockwise, duplicate and collinear points dropped.
[[nodiscard]] inline std::vector<Vec2> convexHull(std::vector<Vec2> pts)
{
    std::sort(pts.begin(), pts.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    if (pts.size() < 3)
        return pts;
    std::vector<Vec2> hull(2 * pts.size());
    std::size_t k = 0;
    auto turn = [](Vec2 o, Vec2 a, Vec2 b) { return (a - o).cross(b - o); };
    for (const Vec2& p : pts) {
        while (k >= 2 && turn(hull[k - 2], hull[k - 1], p) <= 0)
            --k;
        hull[k++] = p;
    }
    for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && turn(hull[k - 2], hull[k - 1], pts[i - 1]) <= 0)
            --k;
        hull[k++] = pts[i - 1];
    }
    hull.resize(k - 1);
    return hull;
}

} // namespace bebal
