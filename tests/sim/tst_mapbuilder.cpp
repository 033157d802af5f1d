#include "core/control/random.h"
#include "core/sim/mapbuilder.h"
#include "core/sim/raycaster.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace bebal;

namespace {

const QString kData = QStringLiteral(BEBAL_TEST_DATA "/maps/");

/// A white (free) 8-bit grey image with the given pixels (row, column) black.
cv::Mat whiteWith(int rows, int cols, std::initializer_list<std::pair<int, int>> dark = {})
{
    cv::Mat image(rows, cols, CV_8U, cv::Scalar(255));
    for (const auto& [r, c] : dark)
        image.at<uchar>(r, c) = 0;
    return image;
}

QString write(const QTemporaryDir& dir, const QString& name, const cv::Mat& image)
{
    const QString path = dir.filePath(name);
    if (!cv::imwrite(QFile::encodeName(path).toStdString(), image))
        qFatal("cannot write %s", qPrintable(path));
    return path;
}

/// The vertices sorted, so loops can be compared whatever vertex they start at.
std::vector<std::pair<double, double>> sortedPoints(const Polygon& polygon)
{
    std::vector<std::pair<double, double>> out;
    for (const Vec2 p : polygon.points)
        out.emplace_back(p.x, p.y);
    std::sort(out.begin(), out.end());
    return out;
}

using Points = std::vector<std::pair<double, double>>;

/// Even-odd test against every loop: inside an obstacle, outside its holes.
bool insideObstacle(const MapGeometry& map, Vec2 q)
{
    bool inside = false;
    for (const Segment& e : map.edges) {
        if ((e.a.y > q.y) != (e.b.y > q.y)) {
            const double x = e.a.x + (q.y - e.a.y) / (e.b.y - e.a.y) * (e.b.x - e.a.x);
            if (x > q.x)
                inside = !inside;
        }
    }
    return inside;
}

Vec2 unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

} // namespace

class TestMapBuilder : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void singlePixelIsOneSquareMetre()
    {
        QTemporaryDir dir;
        const QString path = write(dir, u"pixel.png"_qs, whiteWith(10, 10, {{2, 7}}));
        for (const double tolerance : {0.0, 0.5, 2.0}) {
            const auto map = MapBuilder::build(path, {10, 10}, {0, 0}, false, tolerance);
            QVERIFY(map);
            QCOMPARE(map->obstacles.size(), std::size_t(1));
            // Row 2, column 7 of a 10 m image centred at the origin: x ∈ [2, 3], y ∈ [2, 3].
            QCOMPARE(sortedPoints(map->obstacles[0]), (Points{{2, 2}, {2, 3}, {3, 2}, {3, 3}}));
            QCOMPARE(signedArea(map->obstacles[0]), 1.0);
            QCOMPARE(map->edges.size(), std::size_t(4));
        }
        // The committed copy gives the same square.
        const auto committed = MapBuilder::build(kData + u"pixel.png"_qs, {10, 10}, {0, 0}, false);
        QVERIFY(committed);
        QCOMPARE(committed->obstacles.size(), std::size_t(1));
        QCOMPARE(sortedPoints(committed->obstacles[0]), (Points{{2, 2}, {2, 3}, {3, 2}, {3, 3}}));
    }

    void centreAndScaleMoveTheMap()
    {
        QTemporaryDir dir;
        // 20 × 10 px scaled to 4 × 5 m: pixels are 0.2 m wide and 0.5 m tall.
        const QString path = write(dir, u"offset.png"_qs, whiteWith(10, 20, {{0, 0}, {9, 19}}));
        const auto map = MapBuilder::build(path, {4, 5}, {100, -50}, false);
        QVERIFY(map);
        QCOMPARE(map->obstacles.size(), std::size_t(2));
        std::vector<Points> loops;
        for (const Polygon& p : map->obstacles) {
            QVERIFY(signedArea(p) > 0);
            loops.push_back(sortedPoints(p));
        }
        std::sort(loops.begin(), loops.end());
        // Top-left pixel: x ∈ [98, 98.2], y ∈ [-48, -47.5]; bottom-right: x ∈ [101.8, 102], y ∈ [-52.5, -52].
        const Points topLeft{{98, -48}, {98, -47.5}, {98.2, -48}, {98.2, -47.5}};
        const Points bottomRight{{101.8, -52.5}, {101.8, -52}, {102, -52.5}, {102, -52}};
        QCOMPARE(loops.size(), std::size_t(2));
        for (int k = 0; k < 4; ++k) {
            QVERIFY(std::abs(loops[0][k].first - topLeft[k].first) < 1e-12);
            QVERIFY(std::abs(loops[0][k].second - topLeft[k].second) < 1e-12);
            QVERIFY(std::abs(loops[1][k].first - bottomRight[k].first) < 1e-12);
            QVERIFY(std::abs(loops[1][k].second - bottomRight[k].second) < 1e-12);
        }
    }

    void roomHasOuterAndInnerLoops()
    {
        QTemporaryDir dir;
        cv::Mat image = whiteWith(20, 20);
        image(cv::Rect(2, 2, 16, 16)).setTo(0);
        image(cv::Rect(4, 4, 12, 12)).setTo(255);
        const QString generated = write(dir, u"room.png"_qs, image);
        for (const QString& path : {generated, kData + u"room.png"_qs}) {
            const auto map = MapBuilder::build(path, {20, 20}, {0, 0}, false);
            QVERIFY(map);
            QCOMPARE(map->obstacles.size(), std::size_t(2));
            const Polygon& outer = signedArea(map->obstacles[0]) > 0 ? map->obstacles[0] : map->obstacles[1];
            const Polygon& inner = signedArea(map->obstacles[0]) > 0 ? map->obstacles[1] : map->obstacles[0];
            QCOMPARE(signedArea(outer), 256.0);  // counter-clockwise, 16 × 16 m
            QCOMPARE(signedArea(inner), -144.0); // the room: clockwise, 12 × 12 m
            QCOMPARE(sortedPoints(outer), (Points{{-8, -8}, {-8, 8}, {8, -8}, {8, 8}}));
            QCOMPARE(sortedPoints(inner), (Points{{-6, -6}, {-6, 6}, {6, -6}, {6, 6}}));
            QCOMPARE(map->edges.size(), std::size_t(8));

            const RayCaster caster(map->edges);
            for (int k = 0; k < 4; ++k)
                QCOMPARE(caster.cast({0, 0}, unit(k * std::numbers::pi / 2), 20), 6.0);
            QCOMPARE(caster.cast({1, 2}, unit(std::numbers::pi / 4), 20), 4 * std::sqrt(2.0));
            QCOMPARE(caster.cast({9.5, 0}, {-1, 0}, 20), 1.5); // from outside onto the outer wall
            QCOMPARE(caster.cast({7, 0}, {1, 0}, 20), 1.0);    // from inside the wall material
            QCOMPARE(caster.cast({7, 0}, {-1, 0}, 20), 1.0);
        }
    }

    void diagonalBandHitsWhereExpected()
    {
        // diagonal.png: 100 × 100 px, dark where |row - column| ≤ 1; mapped to 10 × 10 m, the band's
        // stair-stepped sides lie within half a pixel (0.05 m) of the lines x + y = ±0.15.
        const auto map = MapBuilder::build(kData + u"diagonal.png"_qs, {10, 10}, {0, 0}, false);
        QVERIFY(map);
        QCOMPARE(map->obstacles.size(), std::size_t(1));
        QVERIFY(std::abs(signedArea(map->obstacles[0]) - 0.01 * (100 + 2 * 99)) < 1e-9);
        const RayCaster caster(map->edges);
        const double side = 0.15;
        const double kHalfPixel = 0.05 + 1e-12;
        int rays = 0;
        for (double t = -3; t <= 3; t += 0.37) {
            // Across the band from both sides, perpendicular and at an angle.
            const Vec2 above{t + 1, -t + 1};
            const Vec2 below{t - 1, -t - 1};
            const double expected = (2 - side) / std::sqrt(2.0);
            QVERIFY(std::abs(caster.cast(above, Vec2{-1, -1}.normalized(), 5) - expected) <= kHalfPixel);
            QVERIFY(std::abs(caster.cast(below, Vec2{1, 1}.normalized(), 5) - expected) <= kHalfPixel);
            // Horizontally from x = 4: the band's upper side is where x = 0.15 - y. At t = -3 the ray
            // runs along a pixel edge and touches the step's outer corner: exactly half a pixel off.
            QVERIFY(std::abs(caster.cast({4, t}, {-1, 0}, 10) - (4 - (side - t))) <= kHalfPixel);
            rays += 3;
        }
        QCOMPARE(rays, 51);
    }

    void boundaryAddsTheBorder()
    {
        QTemporaryDir dir;
        const QString path = write(dir, u"empty.png"_qs, whiteWith(10, 10));
        const auto none = MapBuilder::build(path, {8, 6}, {1, 2}, false);
        QVERIFY(none);
        QVERIFY(none->obstacles.empty());
        QVERIFY(none->edges.empty());
        const auto map = MapBuilder::build(path, {8, 6}, {1, 2}, true);
        QVERIFY(map);
        QCOMPARE(map->obstacles.size(), std::size_t(1));
        QCOMPARE(map->obstacles[0].points, (std::vector<Vec2>{{-3, -1}, {-3, 5}, {5, 5}, {5, -1}}));
        QCOMPARE(signedArea(map->obstacles[0]), -48.0); // free space inside: clockwise
        QCOMPARE(map->edges.size(), std::size_t(4));
        const RayCaster caster(map->edges);
        QCOMPARE(caster.cast({1, 2}, {1, 0}, 10), 4.0);
        QCOMPARE(caster.cast({1, 2}, {0, -1}, 10), 3.0);

        // With a wall pixel, the border comes last.
        const QString walled = write(dir, u"walled.png"_qs, whiteWith(10, 10, {{0, 0}}));
        const auto both = MapBuilder::build(walled, {10, 10}, {0, 0}, true);
        QVERIFY(both);
        QCOMPARE(both->obstacles.size(), std::size_t(2));
        QCOMPARE(signedArea(both->obstacles[0]), 1.0);
        QCOMPARE(signedArea(both->obstacles[1]), -100.0);
        QCOMPARE(both->edges.size(), std::size_t(8));
    }

    void randomBitmapsArePixelExact()
    {
        // Without simplification the loops are the pixel squares' union exactly: the area matches
        // the dark pixel count, every edge is axis-aligned, and each pixel centre is inside an
        // obstacle exactly when the pixel is dark (holes, pinches and islands included).
        Random random(2024);
        QTemporaryDir dir;
        for (const double density : {0.2, 0.5, 0.75}) {
            cv::Mat image = whiteWith(30, 40);
            int dark = 0;
            for (int r = 0; r < image.rows; ++r) {
                for (int c = 0; c < image.cols; ++c) {
                    if (random.uniform() < density) {
                        image.at<uchar>(r, c) = uchar(random.below(128));
                        ++dark;
                    } else {
                        image.at<uchar>(r, c) = uchar(128 + random.below(128));
                    }
                }
            }
            const QString path = write(dir, u"random.png"_qs, image);
            const auto map = MapBuilder::build(path, {40, 30}, {0, 0}, false, 0);
            QVERIFY(map);
            double area = 0;
            for (const Polygon& p : map->obstacles)
                area += signedArea(p);
            QCOMPARE(area, double(dark));
            for (const Segment& e : map->edges)
                QVERIFY(e.a.x == e.b.x || e.a.y == e.b.y);
            for (int r = 0; r < image.rows; ++r) {
                for (int c = 0; c < image.cols; ++c) {
                    const Vec2 centre{c + 0.5 - 20, 15 - (r + 0.5)};
                    QCOMPARE(insideObstacle(*map, centre), image.at<uchar>(r, c) < 128);
                }
            }
        }
    }

    void pixelFormats()
    {
        QTemporaryDir dir;
        // BGR: red (grey 76) is dark, yellow (grey 226) is free.
        cv::Mat colour(4, 4, CV_8UC3, cv::Scalar(255, 255, 255));
        colour.at<cv::Vec3b>(1, 1) = {0, 0, 255};
        colour.at<cv::Vec3b>(2, 2) = {0, 255, 255};
        auto map = MapBuilder::build(write(dir, u"colour.png"_qs, colour), {4, 4}, {0, 0}, false);
        QVERIFY(map);
        QCOMPARE(map->obstacles.size(), std::size_t(1));
        QCOMPARE(sortedPoints(map->obstacles[0]), (Points{{-1, 0}, {-1, 1}, {0, 0}, {0, 1}}));

        // BGRA: a transparent black pixel is free, an opaque one is a wall.
        cv::Mat alpha(4, 4, CV_8UC4, cv::Scalar(255, 255, 255, 255));
        alpha.at<cv::Vec4b>(0, 0) = {0, 0, 0, 0};
        alpha.at<cv::Vec4b>(3, 3) = {0, 0, 0, 255};
        map = MapBuilder::build(write(dir, u"alpha.png"_qs, alpha), {4, 4}, {0, 0}, false);
        QVERIFY(map);
        QCOMPARE(map->obstacles.size(), std::size_t(1));
        QCOMPARE(sortedPoints(map->obstacles[0]), (Points{{1, -2}, {1, -1}, {2, -2}, {2, -1}}));

        // 16-bit grey: 30000 of 65535 is dark, 40000 is not.
        cv::Mat deep(4, 4, CV_16U, cv::Scalar(65535));
        deep.at<quint16>(0, 3) = 30000;
        deep.at<quint16>(3, 0) = 40000;
        map = MapBuilder::build(write(dir, u"deep.png"_qs, deep), {4, 4}, {0, 0}, false);
        QVERIFY(map);
        QCOMPARE(map->obstacles.size(), std::size_t(1));
        QCOMPARE(sortedPoints(map->obstacles[0]), (Points{{1, 1}, {1, 2}, {2, 1}, {2, 2}}));

        // A custom threshold turns the light grey wall into an obstacle too.
        map = MapBuilder::build(write(dir, u"deep.png"_qs, deep), {4, 4}, {0, 0}, false, 0.5, 180);
        QVERIFY(map);
        QCOMPARE(map->obstacles.size(), std::size_t(2));
    }

    void caveExampleLoads()
    {
        // examples/avoid/cave.png (tools/make-cave.py): solid rock with one cave carved out of
        // it and four pillars standing in the cave.
        const auto map = MapBuilder::build(QStringLiteral(BEBAL_SOURCE_DIR "/examples/avoid/cave.png"), {16, 16},
                                           {0, 0}, false);
        QVERIFY(map);
        QCOMPARE(map->obstacles.size(), std::size_t(6));
        int holes = 0;
        double rock = 0;
        for (const Polygon& p : map->obstacles) {
            holes += signedArea(p) < 0;
            rock += signedArea(p);
        }
        QCOMPARE(holes, 1);
        QVERIFY2(std::abs(rock - (256 - 106.0)) < 1.0, qPrintable(QString::number(rock)));
        QVERIFY(map->edges.size() < 2000); // simplified, not one edge per pixel step

        // From the main chamber's centre every direction meets rock, none nearer than 1.2 m.
        const RayCaster caster(map->edges);
        double nearest = 100;
        double farthest = 0;
        for (int k = 0; k < 360; ++k) {
            const double d = caster.cast({-1.6, 0.6}, unit(k * std::numbers::pi / 180), 20);
            nearest = std::min(nearest, d);
            farthest = std::max(farthest, d);
        }
        QVERIFY2(nearest > 1.2 && farthest < 12, qPrintable(u"%1 %2"_qs.arg(nearest).arg(farthest)));
    }

    void errorsNameTheFile()
    {
        QTemporaryDir dir;
        const QString missing = dir.filePath(u"nope.png"_qs);
        auto map = MapBuilder::build(missing, {10, 10}, {0, 0}, false);
        QVERIFY(!map);
        QCOMPARE(map.error(), u"map bitmap '%1' not found"_qs.arg(missing));

        map = MapBuilder::build(dir.path(), {10, 10}, {0, 0}, false);
        QVERIFY(!map);
        QCOMPARE(map.error(), u"map bitmap '%1' not found"_qs.arg(dir.path()));

        const QString pixel = kData + u"pixel.png"_qs;
        map = MapBuilder::build(pixel, {0, 10}, {0, 0}, false);
        QVERIFY(!map);
        QCOMPARE(map.error(), u"map bitmap '%1' needs a positive size, got [0 10] m"_qs.arg(pixel));
        map = MapBuilder::build(pixel, {10, -2.5}, {0, 0}, false);
        QCOMPARE(map.error(), u"map bitmap '%1' needs a positive size, got [10 -2.5] m"_qs.arg(pixel));

        const QString garbage = dir.filePath(u"garbage.png"_qs);
        QFile file(garbage);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("this is not a picture\n");
        file.close();
        map = MapBuilder::build(garbage, {10, 10}, {0, 0}, false);
        QVERIFY(!map);
        QCOMPARE(map.error(),
                 u"map bitmap '%1' is not a readable image (use PNG, JPEG, BMP, PGM or TIFF)"_qs.arg(garbage));
    }
};

QTEST_GUILESS_MAIN(TestMapBuilder)
#include "tst_mapbuilder.moc"
