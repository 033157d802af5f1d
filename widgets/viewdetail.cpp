#include "widgets/viewdetail.h"

#include <algorithm>
#include <cmath>

namespace bebal {

ViewDetail ViewDetail::choose(int robotsInView, double robotPixels)
{
    ViewDetail d;
    d.allLabels = robotsInView <= kAllLabelsUpTo;
    d.crowdLabels = robotPixels >= kMinDetailPixels;
    d.allRays = robotsInView <= kAllRaysUpTo;
    d.dots = robotPixels < kMinBodyPixels;
    const bool crowdedTrails = robotsInView > kFewBandsAbove;
    d.fadeBands = crowdedTrails ? 2 : 6;
    d.trailStep = crowdedTrails ? kCrowdTrailPixelStep : kTrailPixelStep;
    d.smoothTrails = !crowdedTrails;
    return d;
}

std::vector<int> placeLabels(const std::vector<QRectF>& boxes, const std::vector<int>& order, int always, QSizeF view,
                             double maxCover, int maxLabels)
{
    std::vector<int> kept;
    const QRectF area(QPointF(0, 0), view);
    const double budget = std::max(0.0, maxCover) * view.width() * view.height();
    double covered = 0;
    for (size_t k = 0; k < order.size(); ++k) {
        const int i = order[k];
        if (i < 0 || static_cast<size_t>(i) >= boxes.size())
            continue;
        const QRectF& box = boxes[static_cast<size_t>(i)];
        const double a = box.width() * box.height();
        if (static_cast<int>(k) < always) {
            kept.push_back(i);
            covered += a;
            continue;
        }
        if (static_cast<int>(kept.size()) >= maxLabels || covered + a > budget || !area.contains(box))
            continue;
        const bool overlaps = std::any_of(kept.begin(), kept.end(), [&](int j) { return boxes[static_cast<size_t>(j)].intersects(box); });
        if (overlaps)
            continue;
        kept.push_back(i);
        covered += a;
    }
    return kept;
}

FittedView fitView(const Scene& scene, QSizeF pixels)
{
    FittedView out;
    const double w = std::max(1.0, pixels.width()), h = std::max(1.0, pixels.height());
    // What must be seen: the arena (centred on the origin) and every robot.
    QRectF bounds(-scene.size.x / 2, -scene.size.y / 2, scene.size.x, scene.size.y);
    for (const RobotSpecScene& r : scene.robots)
        bounds |= QRectF(r.position.x - r.radius, r.position.y - r.radius, 2 * r.radius, 2 * r.radius);
    if (!(bounds.width() > 0) || !(bounds.height() > 0) || !std::isfinite(bounds.width()) || !std::isfinite(bounds.height()))
        bounds = QRectF(-12, -12, 24, 24);
    const ViewSpec& v = scene.view;
    if (v.scale > 0 && v.size.x > 0 && v.size.y > 0) {
        // What the world file's window shows, in however many pixels the view has.
        const double scale = v.scale * std::min(w / v.size.x, h / v.size.y);
        const QRectF shown(v.centre.x - w / scale / 2, v.centre.y - h / scale / 2, w / scale, h / scale);
        // A centimetre of slack for windows sized exactly to the arena.
        if (shown.adjusted(-0.01, -0.01, 0.01, 0.01).contains(bounds)) {
            out.scale = scale;
            out.centre = QPointF(v.centre.x, v.centre.y);
            return out;
        }
    }
    out.scale = 0.95 * std::min(w / std::max(bounds.width(), 0.01), h / std::max(bounds.height(), 0.01));
    out.centre = bounds.center();
    return out;
}

} // namespace bebal
