#pragma once

#include "core/sim/geometry.h"

#include <QString>
#include <expected>
#include <vector>

namespace bebal {

/// Static geometry of a Stage `map`/`floorplan` bitmap, in world coordinates (metres).
struct MapGeometry {
    /// Closed loops, each with the obstacle on its left and free space on its right, which is
    /// the b2ChainShape::CreateLoop convention (one-sided, normal to the right): the outer
    /// boundary of a dark region runs counter-clockwise, a hole in it (free space enclosed by
    /// walls, e.g. a room) clockwise, and so does the `boundary` border. Loops may be concave;
    /// consecutive vertices are at least half a pixel apart.
    std::vector<Polygon> obstacles;
    /// Every edge of every loop, for the RayCaster.
    std::vector<Segment> edges;
    int pixelWidth = 0;  ///< the image's size in pixels
    int pixelHeight = 0;
};

/// Turns a map bitmap into polygons with OpenCV: threshold → obstacle mask → contours traced
/// along pixel corners (a single dark pixel becomes a square exactly one pixel in size) →
/// Douglas–Peucker simplification → world coordinates. Stateless.
class MapBuilder {
public:
    /// Grey level (0–255 scale) below which a pixel is an obstacle.
    static constexpr int kDefaultThreshold = 128;

    /// Loads `imagePath` (PNG, JPEG, BMP, PGM, TIFF…; grey, BGR or BGRA; 8 or 16 bits). Pixels
    /// darker than `threshold` are obstacles, fully transparent ones (alpha 0) are free. The
    /// image is scaled to `size` (metres; x = width, y = height) and centred at `centre`; image
    /// row 0 is the top (+y). `boundary` adds a border loop around the map's extent (Stage's
    /// `boundary 1`). `simplifyTolerance` is the largest deviation allowed when straightening
    /// contours, in pixels (0 keeps every pixel step). Errors name the file: missing or
    /// unreadable image, unsupported pixel format, size not positive.
    [[nodiscard]] static std::expected<MapGeometry, QString> build(const QString& imagePath, Vec2 size, Vec2 centre,
                                                                   bool boundary, double simplifyTolerance = 0.5,
                                                                   int threshold = kDefaultThreshold);
};

} // namespace bebal
