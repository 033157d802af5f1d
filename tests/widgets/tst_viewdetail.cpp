// The world view's level of detail and fitting (widgets/viewdetail.h): pure decisions, and
// what the painter and the view make of them for a crowd (no timing).
#include "widgets/viewdetail.h"
#include "widgets/worldpainter.h"
#include "widgets/worldview.h"

#include <QImage>
#include <QMouseEvent>
#include <QPainter>
#include <QTest>
#include <algorithm>
#include <memory>

using namespace bebal;

namespace {

/// A scene of `n` small round robots on a grid `spacing` metres apart around the origin, in a
/// `size` arena, with a `window` block of the given scale (0 = none).
std::shared_ptr<Scene> crowd(int n, double spacing, Vec2 size, double windowScale = 0, Vec2 windowCentre = {})
{
    auto scene = std::make_shared<Scene>();
    scene->fileName = QStringLiteral("/tmp/crowd.world");
    scene->size = size;
    scene->view.size = Vec2{1000, 500};
    scene->view.scale = windowScale;
    scene->view.centre = windowCentre;
    const int side = std::max(1, static_cast<int>(std::ceil(std::sqrt(double(n)))));
    for (int i = 0; i < n; ++i) {
        RobotSpecScene r;
        r.name = QStringLiteral("r%1").arg(i);
        r.position = Vec2{(i % side - (side - 1) / 2.0) * spacing, (i / side - (side - 1) / 2.0) * spacing};
        r.radius = 0.07;
        r.colour = 0x3366CC;
        scene->robots << r;
    }
    return scene;
}

Snapshot snapshotOf(const std::shared_ptr<Scene>& scene, quint64 loadId = 1)
{
    Snapshot s;
    s.scene = scene;
    s.loadId = loadId;
    s.epoch = loadId;
    s.sequence = loadId;
    for (const RobotSpecScene& r : scene->robots) {
        RobotFrame f;
        f.position = r.position;
        f.controlled = true;
        f.behaviour = QStringLiteral("wander");
        s.robots.push_back(f);
    }
    return s;
}

} // namespace

class TestViewDetail : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void fewRobotsGetEverything()
    {
        const ViewDetail d = ViewDetail::choose(4, 17);
        QVERIFY(d.allLabels);
        QVERIFY(d.crowdLabels);
        QVERIFY(d.allRays);
        QVERIFY(!d.dots);
        QCOMPARE(d.fadeBands, 6);
        // Up to kAllLabelsUpTo on screen, every label, however small the robots.
        QVERIFY(ViewDetail::choose(ViewDetail::kAllLabelsUpTo, 2).allLabels);
        QVERIFY(!ViewDetail::choose(ViewDetail::kAllLabelsUpTo + 1, 50).allLabels);
    }

    void aCrowdIsThinnedOut()
    {
        // 1000 robots of 0.1 m seen whole (about 1 pixel each): dots, no crowd labels, no rays.
        const ViewDetail whole = ViewDetail::choose(1000, 1.3);
        QVERIFY(!whole.allLabels);
        QVERIFY(!whole.crowdLabels);
        QVERIFY(!whole.allRays);
        QVERIFY(whole.dots);
        QCOMPARE(whole.fadeBands, 2);
        QCOMPARE(whole.trailStep, ViewDetail::kCrowdTrailPixelStep);
        QVERIFY(!whole.smoothTrails);
        // Zoomed in on 60 of them, 8 pixels each: thinned labels, every ray, real shapes.
        const ViewDetail near = ViewDetail::choose(60, 8);
        QVERIFY(!near.allLabels);
        QVERIFY(near.crowdLabels);
        QVERIFY(near.allRays);
        QVERIFY(!near.dots);
        QCOMPARE(near.fadeBands, 6);
        QCOMPARE(near.trailStep, ViewDetail::kTrailPixelStep);
        QVERIFY(near.smoothTrails);
        // The thresholds themselves.
        QVERIFY(ViewDetail::choose(ViewDetail::kAllRaysUpTo, 8).allRays);
        QVERIFY(!ViewDetail::choose(ViewDetail::kAllRaysUpTo + 1, 8).allRays);
        QVERIFY(ViewDetail::choose(500, ViewDetail::kMinDetailPixels).crowdLabels);
        QVERIFY(!ViewDetail::choose(500, ViewDetail::kMinDetailPixels - 0.01).crowdLabels);
        QVERIFY(!ViewDetail::choose(500, ViewDetail::kMinBodyPixels).dots);
        QVERIFY(ViewDetail::choose(500, ViewDetail::kMinBodyPixels - 0.01).dots);
        QCOMPARE(ViewDetail::choose(ViewDetail::kFewBandsAbove, 8).fadeBands, 6);
        QCOMPARE(ViewDetail::choose(ViewDetail::kFewBandsAbove + 1, 8).fadeBands, 2);
    }

    void trailBoundsHoldEveryPointAndShrinkOncePerLap()
    {
        TrailBuffer t;
        QVERIFY(t.boundsMin().x > t.boundsMax().x); // empty
        t.push(Vec2{1, 2});
        t.pushBreak();
        t.push(Vec2{-3, 5});
        QCOMPARE(t.boundsMin(), (Vec2{-3, 2}));
        QCOMPARE(t.boundsMax(), (Vec2{1, 5}));
        // Fill it with points near the origin: once the far points are dropped and the ring
        // has gone round, the box is the new points' only.
        for (std::size_t i = 0; i < 2 * TrailBuffer::kCapacity; ++i)
            t.push(Vec2{0.5 * double(i % 10), 0});
        QCOMPARE(t.boundsMin(), (Vec2{0, 0}));
        QCOMPARE(t.boundsMax(), (Vec2{4.5, 0}));
    }

    void labelsNeverOverlapExceptTheFeaturedOnes()
    {
        const std::vector<QRectF> boxes = {
            QRectF(10, 10, 50, 20),   // 0
            QRectF(30, 15, 50, 20),   // 1 overlaps 0
            QRectF(100, 10, 50, 20),  // 2 free
            QRectF(120, 20, 50, 20),  // 3 overlaps 2
            QRectF(190, 5, 50, 20),   // 4 outside the view on the right
            QRectF(12, 12, 40, 10),   // 5 overlaps 0
        };
        // Robot 5 selected and 3 hovered: kept first, whatever they overlap.
        const std::vector<int> order = {5, 3, 0, 1, 2, 4};
        QCOMPARE(placeLabels(boxes, order, 2, QSizeF(200, 100), 1.0, 100), (std::vector<int>{5, 3}));
        // Nothing featured: the first of each overlapping pair wins, in order.
        QCOMPARE(placeLabels(boxes, {0, 1, 2, 3, 4, 5}, 0, QSizeF(200, 100), 1.0, 100), (std::vector<int>{0, 2}));
        QCOMPARE(placeLabels(boxes, {1, 0, 3, 2, 5}, 0, QSizeF(200, 100), 1.0, 100), (std::vector<int>{1, 3}));
        // A cap on the count, and on the area covered (each box covers 1000 of 20000 px²).
        QCOMPARE(placeLabels(boxes, {0, 1, 2, 3, 4, 5}, 0, QSizeF(200, 100), 1.0, 1), (std::vector<int>{0}));
        QCOMPARE(placeLabels(boxes, {0, 2}, 0, QSizeF(200, 100), 0.06, 100), (std::vector<int>{0}));
        // Indices out of range are skipped, never read.
        QCOMPARE(placeLabels(boxes, {-1, 9, 2}, 0, QSizeF(200, 100), 1.0, 100), (std::vector<int>{2}));
    }

    void aWindowThatShowsTheWholeWorldIsKept()
    {
        // 16 x 16 m arena; window 1000 x 500 px at 40 px/m shows 25 x 12.5 m: not all of it.
        auto scene = crowd(1, 1, Vec2{16, 16}, 40);
        FittedView v = fitView(*scene, QSizeF(1000, 500));
        QCOMPARE(v.scale, 0.95 * 500 / 16);
        QCOMPARE(v.centre, QPointF(0, 0));
        // At 30 px/m it shows 33.3 x 16.7 m: the file's view, scaled to the widget.
        scene->view.scale = 30;
        v = fitView(*scene, QSizeF(1000, 500));
        QCOMPARE(v.scale, 30.0);
        v = fitView(*scene, QSizeF(2000, 1000));
        QCOMPARE(v.scale, 60.0);
        // A window exactly the arena's size is kept too (the swarm example: 1400 x 600 at 10).
        auto swarm = crowd(1, 1, Vec2{140, 60}, 10);
        swarm->view.size = Vec2{1400, 600};
        QCOMPARE(fitView(*swarm, QSizeF(1400, 600)).scale, 10.0);
    }

    void aWindowOnACornerIsReplacedByTheWholeWorld()
    {
        // Stage's hospital: 140 x 60 m, window 1020 x 724 at 12.611 px/m on (-24.6, -17.3).
        auto scene = crowd(1, 1, Vec2{140, 61}, 12.611, Vec2{-24.574, -17.333});
        scene->view.size = Vec2{1020, 724};
        const FittedView v = fitView(*scene, QSizeF(1280, 800));
        QCOMPARE(v.scale, 0.95 * 1280 / 140);
        QCOMPARE(v.centre, QPointF(0, 0));
        // No window: the arena and every robot, even one outside the arena.
        auto outside = crowd(1, 1, Vec2{10, 10});
        outside->robots[0].position = Vec2{20, 0};
        const FittedView o = fitView(*outside, QSizeF(1000, 1000));
        QCOMPARE(o.centre.x(), (20.07 - 5) / 2);
        QCOMPARE(o.scale, 0.95 * 1000 / 25.07);
    }

    void aCrowdSeenWholeShowsTheSelectedAndHoveredLabelsOnly()
    {
        // 1000 robots 0.3 m apart, seen whole in 1280 x 800 pixels: robots of about 2 pixels.
        auto scene = crowd(1000, 0.3, Vec2{140, 60}, 0);
        WorldPainter painter;
        QImage image(1280, 800, QImage::Format_ARGB32_Premultiplied);
        WorldPainter::View view;
        view.size = image.size();
        view.scale = fitView(*scene, QSizeF(image.size())).scale;
        view.selected = 17;
        view.hovered = 400;
        {
            QPainter p(&image);
            painter.paint(p, snapshotOf(scene), {}, view, std::nullopt);
        }
        QCOMPARE(painter.robotsInView(), 1000);
        QVERIFY(!painter.detail().allLabels);
        QVERIFY(!painter.detail().crowdLabels);
        QVERIFY(painter.detail().dots);
        QCOMPARE(painter.labelled(), (std::vector<int>{17, 400}));
        // The dots are visible: the robots' blue shows in the image.
        int blue = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x)
                blue += image.pixel(x, y) == qRgb(0x33, 0x66, 0xCC) ? 1 : 0;
        QVERIFY2(blue >= 1000, qPrintable(QString::number(blue)));
    }

    void aCrowdZoomedInGetsLabelsThatDoNotOverlap()
    {
        auto scene = crowd(1000, 0.3, Vec2{140, 60}, 0);
        WorldPainter painter;
        QImage image(1280, 800, QImage::Format_ARGB32_Premultiplied);
        WorldPainter::View view;
        view.size = image.size();
        view.scale = 120; // 17 pixels per robot, about 10 x 7 robots across
        view.selected = 500;
        QPainter p(&image);
        painter.paint(p, snapshotOf(scene), {}, view, std::nullopt);
        p.end();
        QVERIFY(painter.robotsInView() > ViewDetail::kAllLabelsUpTo);
        QVERIFY(painter.robotsInView() < 1000);
        QVERIFY(painter.detail().crowdLabels);
        const std::vector<int>& shown = painter.labelled();
        QCOMPARE(shown.front(), 500);
        QVERIFY(shown.size() > 3);
        QVERIFY(static_cast<int>(shown.size()) < painter.robotsInView());
        // Robots 0.3 m = 36 px apart, labels about 50 px wide: neighbours share, so no label
        // lies over another (their screen boxes, as the painter placed them, are disjoint).
        QFont f;
        f.setPointSizeF(f.pointSizeF() * 0.9);
        const QFontMetricsF fm(f);
        const double w = fm.horizontalAdvance(QStringLiteral("wander")) + 10, h = fm.height() + 4;
        auto boxOf = [&](int r) {
            const Vec2 pos = scene->robots[r].position;
            const QPointF at(640 + pos.x * 120, 400 - pos.y * 120);
            return QRectF(at.x() - w / 2, at.y() - 0.07 * 120 - h - 6, w, h);
        };
        // (Robots near the border are left out: the painter moves their labels inside the view.)
        const QRectF inner(QPointF(0, 0), QSizeF(image.size()));
        int checked = 0;
        for (size_t i = 0; i < shown.size(); ++i)
            for (size_t j = i + 1; j < shown.size(); ++j)
                if (inner.contains(boxOf(shown[i])) && inner.contains(boxOf(shown[j])) && ++checked > 0)
                    QVERIFY2(!boxOf(shown[i]).intersects(boxOf(shown[j])), qPrintable(QStringLiteral("%1 and %2").arg(shown[i]).arg(shown[j])));
        QVERIFY(checked > 3);
    }

    void theViewFitsANewWorldAndKeepsTheUsersZoomOnAReload()
    {
        auto scene = crowd(1000, 0.3, Vec2{140, 60}, 12.611, Vec2{-24.574, -17.333});
        WorldView view;
        view.resize(1400, 700);
        view.setSnapshot(snapshotOf(scene, 1));
        QCOMPARE(view.scale(), 0.95 * 1400 / 140);
        QCOMPARE(view.centre(), QPointF(0, 0));
        view.zoomIn();
        const double zoomed = view.scale();
        QVERIFY(zoomed > 0.95 * 1400 / 140);
        // The same world file loaded again (e.g. after saving a moved robot): zoom kept.
        view.setSnapshot(snapshotOf(scene, 2));
        QCOMPARE(view.scale(), zoomed);
        // Another world: fitted.
        auto other = crowd(4, 2, Vec2{16, 16});
        other->fileName = QStringLiteral("/tmp/other.world");
        view.setSnapshot(snapshotOf(other, 3));
        QCOMPARE(view.scale(), 0.95 * 700 / 16);
        // Home shows the whole world again.
        view.zoomIn();
        view.fitToWorld();
        QCOMPARE(view.scale(), 0.95 * 700 / 16);
    }

    void hoveringARobotShowsItsLabelInACrowd()
    {
        auto scene = crowd(1000, 0.3, Vec2{140, 60}, 0);
        WorldView view;
        view.resize(1280, 800);
        view.setSnapshot(snapshotOf(scene, 1));
        QImage image(1280, 800, QImage::Format_ARGB32_Premultiplied);
        {
            QPainter p(&image);
            view.paintFrame(p, image.size());
        }
        QVERIFY(view.painter().labelled().empty());
        // Move the cursor onto robot 123 (drawn as a dot a few pixels wide).
        const QPointF at = view.toScreen(scene->robots[123].position);
        QMouseEvent move(QEvent::MouseMove, at, view.mapToGlobal(at), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
        QApplication::sendEvent(&view, &move);
        QCOMPARE(view.hoveredRobot(), 123);
        {
            QPainter p(&image);
            view.paintFrame(p, image.size());
        }
        QCOMPARE(view.painter().labelled(), (std::vector<int>{123}));
        // Leaving the view forgets it.
        QEvent leave(QEvent::Leave);
        QApplication::sendEvent(&view, &leave);
        QCOMPARE(view.hoveredRobot(), -1);
    }
};

QTEST_MAIN(TestViewDetail)
#include "tst_viewdetail.moc"
