#pragma once

#include "core/sim/scene.h"

#include <QPointF>
#include <QRectF>
#include <QSizeF>
#include <vector>

namespace bebal {

/// How much the world view draws of each robot, given how many robots are on screen and how
/// large they look (the world view's level of detail). Pure decisions, no painting: the selected
/// robot and the one under the cursor always get everything, whatever the level says.
struct ViewDetail {
    /// Robots on screen up to which every one gets its label, overlapping or not.
    static constexpr int kAllLabelsUpTo = 12;
    /// Robots on screen up to which every one gets its rays.
    static constexpr int kAllRaysUpTo = 150;
    /// Smallest robot (diameter, pixels) that gets a label or rays of its own in a crowd.
    static constexpr double kMinDetailPixels = 6;
    /// Robots are drawn at least this large (pixels), so a swarm seen whole stays visible.
    static constexpr double kMinBodyPixels = 4;
    /// At most this share of the view is covered by labels when they are thinned out.
    static constexpr double kMaxLabelCover = 0.2;
    /// Trail points nearer than this (pixels) to the last one drawn are skipped.
    static constexpr double kTrailPixelStep = 1.5;
    /// The same in a crowd, where trails are also drawn without antialiasing.
    static constexpr double kCrowdTrailPixelStep = 3;
    /// Robots on screen above which trails are a crowd's: fewer fading bands, coarser and
    /// not antialiased (hundreds of thousands of points otherwise take a frame's time).
    static constexpr int kFewBandsAbove = 100;

    bool allLabels = true;  ///< every robot on screen gets a label (else: thinned, see placeLabels)
    bool crowdLabels = true;///< thinned labels are shown at all (robots large enough)
    bool allRays = true;    ///< every robot on screen gets its rays (else: selected and hovered only)
    bool dots = false;      ///< robots smaller than kMinBodyPixels: drawn as dots of that size
    int fadeBands = 6;      ///< steps in which a trail fades from old to new
    double trailStep = kTrailPixelStep; ///< pixels between the trail points drawn
    bool smoothTrails = true;           ///< trails antialiased

    /// The level for `robotsInView` robots on screen, whose bodies are `robotPixels` across.
    [[nodiscard]] static ViewDetail choose(int robotsInView, double robotPixels);
};

/// Picks the labels to show: boxes (screen pixels, one per robot on screen) are taken in
/// `order` (most important first: the selected robot, the hovered one, then the rest) and each
/// is kept if it overlaps none kept before and lies inside `view`. The first `always` entries
/// of `order` are kept whatever they overlap. At most `maxCover` of the view's area is covered,
/// and no more than `maxLabels` are kept. Returns the kept indices into `boxes`, in `order`.
[[nodiscard]] std::vector<int> placeLabels(const std::vector<QRectF>& boxes, const std::vector<int>& order, int always,
                                           QSizeF view, double maxCover, int maxLabels);

/// The view (pixels per metre, world point at the centre) that shows the whole world in a
/// `pixels` large widget: the world file's `window` if what it shows (its scale kept in
/// proportion to the widget's size) covers the arena `scene.size` (centred on the origin) and
/// every robot; otherwise the arena and the robots fitted with a 5 % margin.
struct FittedView {
    double scale = 40; ///< pixels per metre
    QPointF centre;    ///< metres
};
[[nodiscard]] FittedView fitView(const Scene& scene, QSizeF pixels);

} // namespace bebal
