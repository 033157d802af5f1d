#pragma once

#include "core/control/robotio.h"
#include "core/sim/scene.h"

#include <cstdint>
#include <span>
#include <vector>

namespace bebal {

class World;

/// What one image column of Stage's blobfinder sees: the colour of the first thing its ray hits
/// if that colour is one of the camera's channels, and the distance to it.
struct BlobColumn {
    bool seen = false;           ///< the ray hit something of a channel colour
    std::uint32_t colour = 0;    ///< 0xRRGGBB (valid if seen)
    double range = 0;            ///< metres (valid if seen)
};

/// Stage 2.x's blob detection on a column image (src/model_blobfinder.c of Stage 2.0.1–2.1.x,
/// blobfinder_update): a blob is a run of columns of one colour, bridging gaps of one column
/// (two different columns end it); x = its middle column, its range that column's (or, if that
/// column is a gap, the left one's), in whole millimetres; its rows are those a 0.6 m tall
/// object at that range spans in an image of `height` rows over `fov` vertically (Stage's
/// `robotHeight`), clipped to the image; area = (bottom − top) × (right − left) as Stage
/// computes it (0 for a one-column blob). Appends the blobs left to right. `fov` in radians.
void stageBlobsFromColumns(std::span<const BlobColumn> columns, int height, double fov, std::vector<Blob>& out);

/// How StageBlobfinder::compute() casts a column's ray against the walls: `cast(context, origin,
/// dir, maxRange, clear)` must give World::castWalls(origin, dir, maxRange, clear)'s answer
/// (SimRobot passes its local wall list, which gives it bit for bit at less cost). Null `cast`:
/// World::castWalls.
struct StageWallCast {
    double (*cast)(void* context, Vec2 origin, Vec2 dir, double maxRange, double clear) = nullptr;
    void* context = nullptr;
};

/// A robot's blobfinder as Stage 2.x computes it (Scene::stageBlobfinder): one ray per image
/// column, column s at fov/2 − s · fov/width from the camera's axis (column 0 at the left edge),
/// each ending at the first robot, gripper paddle, block, zone (a floor marking, seen where the
/// ray enters it) or wall; then stageBlobsFromColumns(). A block or robot whose `blob_return`
/// is 0 is transparent; walls are grey: they hide what lies behind them but give no blob. The
/// camera's own robot, its paddles and what it carries are not seen. Exact: each column's ray is
/// cast against every outline in the field of view, without sampling.
class StageBlobfinder {
public:
    explicit StageBlobfinder(const CameraSpec& camera);

    /// The blobs seen from `origin` (world) facing `heading` (radians) by robot `self` of
    /// `world`, sorted by range (nearest first, as the default camera model sorts them).
    void compute(const World& world, int self, Vec2 origin, double heading, std::vector<Blob>& blobs, StageWallCast walls = {});
    /// The column image of the last compute().
    [[nodiscard]] const std::vector<BlobColumn>& columns() const { return m_columns; }

private:
    CameraSpec m_camera;
    std::vector<Vec2> m_dirs;          ///< per column: unit direction, camera frame
    std::vector<double> m_best;        ///< per column: nearest hit so far this compute()
    std::vector<std::uint32_t> m_hit;  ///< … its colour; kNone = nothing
    std::vector<BlobColumn> m_columns;
};

} // namespace bebal
