#include "core/sim/stageblobfinder.h"

#include "core/sim/simrobot.h"
#include "core/sim/world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace bebal {

namespace {

constexpr std::uint32_t kNone = 0xFF000000u; // as Stage marks a ray without a channel colour
constexpr double kPaddleRadius = 0.08;       // the paddles as the default camera model sees them

/// Distance along the unit ray to the circle, 0 if `o` is inside, `maxT` if it misses before.
double castCircle(Vec2 o, Vec2 d, Vec2 c, double r, double maxT)
{
    const double mx = o.x - c.x, my = o.y - c.y;
    const double cc = mx * mx + my * my - r * r;
    if (cc <= 0)
        return 0;
    const double b = mx * d.x + my * d.y;
    const double disc = b * b - cc;
    if (b > 0 || disc < 0)
        return maxT;
    const double t = -b - std::sqrt(disc);
    return t < maxT ? t : maxT;
}

/// Distance along the unit ray to where it enters the zone's rectangle, 0 if `o` is inside.
double castZone(Vec2 o, Vec2 d, const ZoneSpec& z, double c, double s, double maxT)
{
    const double dx = o.x - z.position.x, dy = o.y - z.position.y;
    const double ox = c * dx + s * dy, oy = -s * dx + c * dy;
    const double vx = c * d.x + s * d.y, vy = -s * d.x + c * d.y;
    const double hx = z.size.x / 2, hy = z.size.y / 2;
    double t0 = 0, t1 = maxT;
    auto slab = [&](double p, double v, double h) {
        if (std::abs(v) < 1e-15)
            return p >= -h && p <= h;
        double a = (-h - p) / v, b = (h - p) / v;
        if (a > b)
            std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
        return t0 <= t1;
    };
    if (!slab(ox, vx, hx) || !slab(oy, vy, hy))
        return maxT;
    return t0 < maxT ? t0 : maxT;
}

} // namespace

void stageBlobsFromColumns(std::span<const BlobColumn> columns, int height, double fov, std::vector<Blob>& out)
{
    const int width = static_cast<int>(columns.size());
    if (width == 0 || height <= 0 || !(fov > 0))
        return;
    // Column s beyond the image reads "nothing" (Stage reads one past its array there).
    auto colourAt = [&](int s) { return s < width && columns[static_cast<size_t>(s)].seen ? columns[static_cast<size_t>(s)].colour : kNone; };
    const double dth = fov / width;
    const double yRadsPerPixel = fov / height;
    constexpr double kRobotHeight = 0.6; // metres: Stage's assumed height of everything it sees
    for (int s = 0; s < width; ++s) {
        if (colourAt(s) == kNone)
            continue;
        const int left = s;
        const std::uint32_t colour = colourAt(s);
        // "there has to be a gap of >1 pixel to end a blob"
        while (colourAt(s) == colour || colourAt(s + 1) == colour)
            ++s;
        const int right = s - 1;
        const int xCentre = left + (right - left) / 2;
        double range = columns[static_cast<size_t>(xCentre)].seen && columns[static_cast<size_t>(xCentre)].colour == colour
                           ? columns[static_cast<size_t>(xCentre)].range
                           : 0.0;
        if (range == 0) // the middle is a bridged gap: the left column's range
            range = columns[static_cast<size_t>(left)].range;
        const double startY = std::atan2(kRobotHeight / 2, range);
        int top = height / 2 - static_cast<int>(startY / yRadsPerPixel);
        int bottom = height / 2 - static_cast<int>(-startY / yRadsPerPixel);
        const int yCentre = top + (bottom - top) / 2;
        top = std::max(top, 0);
        bottom = std::min(bottom, height - 1);
        Blob b;
        b.colour = colour;
        b.x = xCentre;
        b.y = yCentre;
        b.left = left;
        b.right = right;
        b.top = top;
        b.bottom = bottom;
        b.area = static_cast<double>(top - bottom) * (left - right);
        b.range = std::floor(range * 1000.0) / 1000.0; // Stage: (int)(range * 1000.0) mm
        b.bearing = (fov / 2 - xCentre * dth) * 180.0 / std::numbers::pi;
        out.push_back(b);
    }
}

StageBlobfinder::StageBlobfinder(const CameraSpec& camera) : m_camera(camera)
{
    m_camera.width = std::clamp(m_camera.width, 1, 100000);
    m_camera.height = std::clamp(m_camera.height, 1, 100000);
    if (!(m_camera.fov > 0) || !std::isfinite(m_camera.fov))
        m_camera.fov = std::numbers::pi / 3;
    m_camera.fov = std::min(m_camera.fov, 2 * std::numbers::pi);
    const double dth = m_camera.fov / m_camera.width;
    for (int s = 0; s < m_camera.width; ++s) {
        const double a = m_camera.fov / 2 - s * dth; // Stage: pth = oth + zoom/2 - s * dth
        m_dirs.push_back(Vec2{std::cos(a), std::sin(a)});
    }
    m_best.resize(m_dirs.size());
    m_hit.resize(m_dirs.size());
    m_columns.resize(m_dirs.size());
}

void StageBlobfinder::compute(const World& world, int self, Vec2 origin, double heading, std::vector<Blob>& blobs, StageWallCast walls)
{
    const CameraSpec& cam = m_camera;
    const int width = cam.width;
    const double fov = cam.fov, half = fov / 2, dth = fov / width;
    const double range = cam.range;
    const double ch = std::cos(heading), sh = std::sin(heading);
    std::fill(m_best.begin(), m_best.end(), range);
    std::fill(m_hit.begin(), m_hit.end(), kNone);
    auto dirOf = [&](int s) {
        const Vec2 l = m_dirs[static_cast<size_t>(s)];
        return Vec2{ch * l.x - sh * l.y, sh * l.x + ch * l.y};
    };
    // The columns whose rays may meet a circle (centre, radius): its angular extent seen from
    // the camera, one column wider on each side (each ray is then cast exactly). False if none.
    auto columnsOf = [&](Vec2 c, double r, int* c0, int* c1) {
        const double dx = c.x - origin.x, dy = c.y - origin.y;
        const double dist = std::sqrt(dx * dx + dy * dy);
        if (dist - r > range)
            return false;
        if (dist <= r || fov >= std::numbers::pi) {
            *c0 = 0;
            *c1 = width - 1;
            return true;
        }
        const double bearing = std::remainder(std::atan2(dy, dx) - heading, 2 * std::numbers::pi);
        const double ang = std::asin(std::min(1.0, r / dist));
        if (std::abs(bearing) - ang > half + dth)
            return false;
        *c0 = std::max(0, static_cast<int>(std::floor((half - (bearing + ang)) / dth)) - 1);
        *c1 = std::min(width - 1, static_cast<int>(std::ceil((half - (bearing - ang)) / dth)) + 1);
        return *c0 <= *c1;
    };
    const BodyGrid& bodies = world.bodies();
    const int robots = world.robotCount();
    const int ownHeld = self >= 0 && self < robots && world.robot(self).held() >= 0 ? robots + world.robot(self).held() : -1;
    int c0 = 0, c1 = 0;
    for (int i = 0, n = bodies.count(); i < n; ++i) {
        if (i == self || i == ownHeld || !bodies.enabled(i))
            continue;
        std::uint32_t colour = 0;
        if (i < robots) {
            colour = world.robot(i).spec().colour;
        } else {
            const int o = i - robots;
            if (o >= world.scene().objects.size() || !world.scene().objects[o].blob)
                continue; // blob_return 0: the ray passes through it
            colour = world.scene().objects[o].colour;
        }
        if (!columnsOf(bodies.centre(i), bodies.radius(i), &c0, &c1))
            continue;
        for (int s = c0; s <= c1; ++s) {
            const double t = bodies.castOne(i, origin, dirOf(s), m_best[static_cast<size_t>(s)]);
            if (t < m_best[static_cast<size_t>(s)]) {
                m_best[static_cast<size_t>(s)] = t;
                m_hit[static_cast<size_t>(s)] = colour;
            }
        }
    }
    for (int r = 0; r < robots; ++r) {
        const SimRobot& other = world.robot(r);
        if (r == self || !other.spec().gripper.present)
            continue;
        const Vec2 paddles = other.gripperPoint();
        if (!columnsOf(paddles, kPaddleRadius, &c0, &c1))
            continue;
        for (int s = c0; s <= c1; ++s) {
            const double t = castCircle(origin, dirOf(s), paddles, kPaddleRadius, m_best[static_cast<size_t>(s)]);
            if (t < m_best[static_cast<size_t>(s)]) {
                m_best[static_cast<size_t>(s)] = t;
                m_hit[static_cast<size_t>(s)] = other.spec().gripper.colour;
            }
        }
    }
    for (int z = 0; z < world.scene().zones.size(); ++z) {
        const ZoneSpec& zone = world.scene().zones[z];
        const double r = std::hypot(zone.size.x, zone.size.y) / 2;
        if (!columnsOf(zone.position, r, &c0, &c1))
            continue;
        const double zc = world.zoneCos(z), zs = world.zoneSin(z);
        const double hx = zone.size.x / 2, hy = zone.size.y / 2;
        const double dx = origin.x - zone.position.x, dy = origin.y - zone.position.y;
        if (fov < std::numbers::pi && (std::abs(zc * dx + zs * dy) > hx || std::abs(-zs * dx + zc * dy) > hy)) {
            // From outside, the rays that meet the rectangle lie between those to its corners
            // (less than half a turn apart): only those columns, one wider on each side as
            // columnsOf() gives them, are cast (a far wider zone than its bounding circle says).
            const double toCentre = std::atan2(-dy, -dx);
            double lo = std::numeric_limits<double>::infinity(), hi = -lo;
            for (const double kx : {-hx, hx})
                for (const double ky : {-hy, hy}) {
                    const double px = zone.position.x + zc * kx - zs * ky - origin.x, py = zone.position.y + zs * kx + zc * ky - origin.y;
                    const double rel = std::remainder(std::atan2(py, px) - toCentre, 2 * std::numbers::pi);
                    lo = std::min(lo, rel);
                    hi = std::max(hi, rel);
                }
            const double bearing = std::remainder(toCentre - heading, 2 * std::numbers::pi);
            c0 = std::max(c0, static_cast<int>(std::floor((half - (bearing + hi)) / dth)) - 1);
            c1 = std::min(c1, static_cast<int>(std::ceil((half - (bearing + lo)) / dth)) + 1);
        }
        for (int s = c0; s <= c1; ++s) {
            const double t = castZone(origin, dirOf(s), zone, zc, zs, m_best[static_cast<size_t>(s)]);
            if (t < m_best[static_cast<size_t>(s)]) {
                m_best[static_cast<size_t>(s)] = t;
                m_hit[static_cast<size_t>(s)] = zone.colour;
            }
        }
    }
    // Walls hide what lies behind them; a column that meets nothing else needs no wall cast.
    double wallClear = -1;
    for (int s = 0; s < width; ++s) {
        BlobColumn& col = m_columns[static_cast<size_t>(s)];
        col = BlobColumn{};
        std::uint32_t colour = m_hit[static_cast<size_t>(s)];
        const double t = m_best[static_cast<size_t>(s)];
        if (colour == kNone)
            continue;
        if (wallClear < 0)
            wallClear = std::max(0.0, world.wallClearance(origin) - 1e-6);
        if (t > wallClear) {
            const double wall = walls.cast ? walls.cast(walls.context, origin, dirOf(s), t, wallClear) : world.castWalls(origin, dirOf(s), t, wallClear);
            if (wall < t)
                continue;
        }
        if (!cam.colours.empty() && std::find(cam.colours.begin(), cam.colours.end(), colour) == cam.colours.end())
            continue; // not one of the channels
        col.seen = true;
        col.colour = colour;
        col.range = t;
    }
    const size_t first = blobs.size();
    stageBlobsFromColumns(m_columns, cam.height, fov, blobs);
    // Nearest first, equal ranges in image order: an insertion sort (a handful of blobs; unlike
    // std::stable_sort it needs no buffer, so a step allocates nothing).
    for (size_t i = first + 1; i < blobs.size(); ++i) {
        const Blob b = blobs[i];
        size_t j = i;
        for (; j > first && blobs[j - 1].range > b.range; --j)
            blobs[j] = blobs[j - 1];
        blobs[j] = b;
    }
}

} // namespace bebal
