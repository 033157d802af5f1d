#include "core/sim/mapbuilder.h"

#include <QFile>
#include <QFileInfo>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace bebal {

namespace {

using Contour = std::vector<cv::Point>;

/// Grey levels on a 0–255 scale (CV_32F) and a mask of opaque pixels (CV_8U), or an empty
/// grey image if the pixel format is not one we read.
struct GreyImage {
    cv::Mat grey;
    cv::Mat opaque;
};

GreyImage toGrey(const cv::Mat& image)
{
    double scale = 1;
    switch (image.depth()) {
    case CV_8U: scale = 1; break;
    case CV_16U: scale = 255.0 / 65535.0; break;
    case CV_32F: scale = 255; break; // floating-point images hold 0–1
    default: return {};
    }
    cv::Mat values;
    image.convertTo(values, CV_MAKETYPE(CV_32F, image.channels()), scale);
    GreyImage out;
    switch (image.channels()) {
    case 1: out.grey = values; break;
    case 2: {
        cv::Mat planes[2];
        cv::split(values, planes);
        out.grey = planes[0];
        out.opaque = planes[1] > 0;
        break;
    }
    case 3: cv::cvtColor(values, out.grey, cv::COLOR_BGR2GRAY); break;
    case 4: {
        cv::cvtColor(values, out.grey, cv::COLOR_BGRA2GRAY);
        cv::Mat alpha;
        cv::extractChannel(values, alpha, 3);
        out.opaque = alpha > 0;
        break;
    }
    default: return {};
    }
    return out;
}

/// The obstacle mask on the pixel-corner lattice: cell (2i+1, 2j+1) is the centre of pixel
/// (i, j), even rows/columns are its edges and corners, shifted by one cell of free padding.
/// A lattice cell is set when it belongs to the closed square of an obstacle pixel, so the
/// outermost set cells lie exactly on pixel corners and edges.
cv::Mat cornerLattice(const cv::Mat& obstacle)
{
    cv::Mat lattice = cv::Mat::zeros(2 * obstacle.rows + 3, 2 * obstacle.cols + 3, CV_8U);
    for (int i = 0; i < obstacle.rows; ++i) {
        const uchar* row = obstacle.ptr<uchar>(i);
        for (int j = 0; j < obstacle.cols; ++j) {
            if (!row[j])
                continue;
            for (int r = 2 * i + 1; r <= 2 * i + 3; ++r)
                std::fill_n(lattice.ptr<uchar>(r) + 2 * j + 1, 3, uchar(255));
        }
    }
    return lattice;
}

/// findContours follows 8-connected borders, so it cuts each concave corner of the lattice
/// region with a diagonal step; put the corner back, so the contour runs along pixel edges only.
Contour restoreCorners(const Contour& contour, const cv::Mat& lattice)
{
    Contour out;
    out.reserve(contour.size() * 2);
    for (std::size_t i = 0, n = contour.size(); i < n; ++i) {
        const cv::Point p = contour[i];
        const cv::Point q = contour[(i + 1) % n];
        out.push_back(p);
        if (std::abs(q.x - p.x) == 1 && std::abs(q.y - p.y) == 1) {
            const cv::Point first{p.x, q.y};
            const cv::Point second{q.x, p.y};
            out.push_back(lattice.at<uchar>(first) ? first : second);
        }
    }
    return out;
}

/// Drops repeated points and the middle of straight runs (exact: lattice points are integers).
Contour dropStraightRuns(const Contour& contour)
{
    const auto redundant = [](cv::Point a, cv::Point b, cv::Point c) {
        const cv::Point u = b - a;
        const cv::Point v = c - b;
        if (u == cv::Point{} || v == cv::Point{})
            return true;
        return u.cross(v) == 0 && u.dot(v) > 0;
    };
    Contour out;
    out.reserve(contour.size());
    for (const cv::Point p : contour) {
        while (out.size() >= 2 && redundant(out[out.size() - 2], out.back(), p))
            out.pop_back();
        if (out.empty() || out.back() != p)
            out.push_back(p);
    }
    // The run through the start point wraps around.
    bool changed = true;
    while (changed && out.size() >= 3) {
        changed = false;
        if (redundant(out[out.size() - 2], out.back(), out.front())) {
            out.pop_back();
            changed = true;
        } else if (redundant(out.back(), out.front(), out[1])) {
            out.erase(out.begin());
            changed = true;
        }
    }
    return out;
}

} // namespace

std::expected<MapGeometry, QString> MapBuilder::build(const QString& imagePath, Vec2 size, Vec2 centre, bool boundary,
                                                      double simplifyTolerance, int threshold)
{
    const QFileInfo info(imagePath);
    if (!info.exists() || info.isDir())
        return std::unexpected(QStringLiteral("map bitmap '%1' not found").arg(imagePath));
    if (!(std::isfinite(size.x) && std::isfinite(size.y) && size.x > 0 && size.y > 0))
        return std::unexpected(QStringLiteral("map bitmap '%1' needs a positive size, got [%2 %3] m")
                                   .arg(imagePath)
                                   .arg(size.x)
                                   .arg(size.y));
    const cv::Mat image = cv::imread(QFile::encodeName(imagePath).toStdString(), cv::IMREAD_UNCHANGED);
    if (image.empty())
        return std::unexpected(
            QStringLiteral("map bitmap '%1' is not a readable image (use PNG, JPEG, BMP, PGM or TIFF)").arg(imagePath));
    const GreyImage grey = toGrey(image);
    if (grey.grey.empty())
        return std::unexpected(
            QStringLiteral("map bitmap '%1' has an unsupported pixel format (use 8- or 16-bit grey, RGB or RGBA)")
                .arg(imagePath));

    cv::Mat obstacle = grey.grey < double(threshold);
    if (!grey.opaque.empty())
        obstacle &= grey.opaque;
    const cv::Mat lattice = cornerLattice(obstacle);
    std::vector<Contour> contours;
    std::vector<cv::Vec4i> hierarchy;
    cv::findContours(lattice, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);

    // Lattice (column, row) → world: two lattice cells per pixel, one cell of padding.
    const double width = image.cols;
    const double height = image.rows;
    const auto toWorld = [&](cv::Point p) {
        const double px = (p.x - 1) / 2.0;
        const double py = (p.y - 1) / 2.0;
        // Offsets from the centre in pixels are exact (multiples of 1/2): one rounding per axis.
        return Vec2{centre.x + (px - width / 2) * size.x / width, centre.y + (height / 2 - py) * size.y / height};
    };
    const double epsilon = 2 * std::max(0.0, std::isfinite(simplifyTolerance) ? simplifyTolerance : 0.0);

    MapGeometry map;
    map.pixelWidth = image.cols;
    map.pixelHeight = image.rows;
    for (std::size_t k = 0; k < contours.size(); ++k) {
        Contour loop = dropStraightRuns(restoreCorners(contours[k], lattice));
        if (epsilon > 0 && loop.size() > 4) {
            Contour simplified;
            cv::approxPolyDP(loop, simplified, epsilon, true);
            simplified = dropStraightRuns(simplified);
            // A tolerance larger than a feature would flatten it away: keep such loops as traced.
            if (simplified.size() >= 3 && std::abs(cv::contourArea(simplified)) >= 0.5)
                loop = std::move(simplified);
        }
        if (loop.size() < 3 || std::abs(cv::contourArea(loop)) < 0.5)
            continue;
        Polygon polygon;
        polygon.points.reserve(loop.size());
        for (const cv::Point p : loop)
            polygon.points.push_back(toWorld(p));
        // Obstacle on the left: outer borders counter-clockwise, holes clockwise.
        const bool hole = hierarchy[k][3] >= 0;
        if ((signedArea(polygon) < 0) != hole)
            std::reverse(polygon.points.begin(), polygon.points.end());
        map.obstacles.push_back(std::move(polygon));
    }
    if (boundary) {
        const Vec2 lo = centre - size / 2;
        const Vec2 hi = centre + size / 2;
        map.obstacles.push_back(Polygon{{lo, {lo.x, hi.y}, hi, {hi.x, lo.y}}});
    }
    for (const Polygon& polygon : map.obstacles) {
        const auto& p = polygon.points;
        for (std::size_t i = 0, n = p.size(); i < n; ++i)
            map.edges.push_back({p[i], p[(i + 1) % n]});
    }
    return map;
}

} // namespace bebal
