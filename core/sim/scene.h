#pragma once

#include "core/sim/geometry.h"

#include <QList>
#include <QString>
#include <QStringList>
#include <cstdint>
#include <vector>

namespace bebal {

/// A range transducer or laser beam in the robot's frame.
struct Beam {
    Vec2 origin;       ///< metres, robot frame (x forward, y left)
    double angle = 0;  ///< radians, relative to the heading, positive = left
    double fov = 0;    ///< radians: a sonar transducer's field of view (Stage's `sview`/`fov`); 0 = a ray
};

/// Ranges and noise of a ring of sonar transducers (one ray each, or a cone of
/// Scene::sonarRays rays over each transducer's fov: core/sim/sonarcone.h).
struct SonarSpec {
    bool present = false; ///< the robot has a sonar ring
    QString model; ///< the Stage name of the world-file model that provides it (e.g. "r0.ranger:1")
    std::vector<Beam> beams; ///< the transducers
    std::vector<int> groups; ///< per beam: the SonarGroup it belongs to (All is implicit)
    double minRange = 0; ///< metres
    double maxRange = 5; ///< metres
    double noise = 0; ///< Gaussian standard deviation, metres
};

/// A scanning laser: `samples` beams spread evenly over `fov`, centred on `heading`.
struct LaserSpec {
    bool present = false; ///< the robot has a laser
    QString model; ///< the Stage name of the world-file model that provides it (e.g. "r0.ranger:1")
    Vec2 origin; ///< metres, robot frame
    double heading = 0; ///< radians, relative to the robot's heading
    double fov = 3.14159265358979323846; ///< radians
    int samples = 181; ///< beams per scan
    double minRange = 0; ///< metres
    double maxRange = 8; ///< metres
    /// Gaussian standard deviation, metres.
    double noise = 0;
};

/// A colour camera (blobfinder).
struct CameraSpec {
    bool present = false; ///< the robot has a camera
    QString model; ///< the Stage name of the world-file model that provides it (e.g. "r0.ranger:1")
    Vec2 origin; ///< metres, robot frame
    double heading = 0; ///< radians, relative to the robot's heading
    double fov = 60.0 * 3.14159265358979323846 / 180.0; ///< radians
    int width = 80; ///< image width, pixels
    int height = 60; ///< image height, pixels
    double range = 8; ///< metres
    std::vector<std::uint32_t> colours; ///< colours it reports; empty = every colour
    double noise = 0; ///< standard deviation of the reported range, metres
};

/// A two-paddle gripper at the front of the robot.
struct GripperSpec {
    bool present = false; ///< the robot has a gripper
    QString model; ///< the Stage name of the world-file model that provides it (e.g. "r0.ranger:1")
    Vec2 origin;            ///< the paddles' centre, robot frame
    double reach = 0.25;    ///< metres in front of `origin` that lie between the paddles
    double width = 0.3;     ///< metres between the paddles
    /// 0xRRGGBB.
    std::uint32_t colour = 0xFF0000;
};

/// A robot (`position` model) as the world file describes it.
struct RobotSpecScene {
    QString name;                       ///< the `name` property, else the name Stage gives it (`position:0`)
    QString stageName;                  ///< the name Stage generates (`position:0`); also found by Scene::robotIndex
    Vec2 position; ///< metres
    double heading = 0;                 ///< radians
    Polygon shape;                      ///< robot frame, metres, counter-clockwise
    double radius = 0.3;                ///< bounding circle around the centre
    /// 0xRRGGBB.
    std::uint32_t colour = 0x0000FF;
    double maxSpeed = 1.0;              ///< m/s
    double maxTurn = 100.0 * 3.14159265358979323846 / 180.0; ///< rad/s
    double acceleration = 2.0;          ///< m/s²
    double turnAcceleration = 8.0;      ///< rad/s²
    SonarSpec sonar; ///< its sonar ring
    LaserSpec laser; ///< its laser
    CameraSpec camera; ///< its camera
    GripperSpec gripper; ///< its gripper
    QString file; ///< the world file that describes it
    int line = 0; ///< the line of that file
};

/// A model that is not a robot: a static obstacle or a movable, graspable block.
struct ObjectSpec {
    QString name; ///< the `name` property, else the name Stage gives it
    Vec2 position; ///< metres
    double heading = 0; ///< radians
    Polygon shape; ///< object frame
    double radius = 0.1; ///< bounding circle around the position, metres
    /// 0xRRGGBB.
    std::uint32_t colour = 0x808080;
    bool movable = false;  ///< gripper_return 1
    bool blob = true;      ///< cameras see it
};

/// A named, non-colliding marked area, transparent to sonar and laser.
struct ZoneSpec {
    QString name;          ///< as written
    Vec2 position; ///< centre, metres
    Vec2 size; ///< metres
    double heading = 0; ///< radians
    /// 0xRRGGBB.
    std::uint32_t colour = 0xFFFF00;
    /// `bebal_wall_line [ d ]` or `[ d link ]` (core/sim/wallline.h): a block released in this
    /// zone counts only with its centre within `wallLine` m of the line through the block that
    /// began in it (the seed) along the zone's longer side, and, if `wallLink` > 0, within
    /// `wallLink` m (centre to centre) of the seed or of a block that counts. 0 = off.
    double wallLine = 0;
    double wallLink = 0; ///< see wallLine; 0 = off
};

/// A `map`/`floorplan` bitmap as the world uses it.
struct BitmapSpec {
    QString model;       ///< the model's name (or the name Stage gives it)
    QString path;        ///< the image file, resolved
    Vec2 size;           ///< metres the image is scaled to
    int pixelWidth = 0; ///< the image's width, pixels
    int pixelHeight = 0; ///< the image's height, pixels
    int edges = 0;       ///< wall edges traced from it
};

/// The initial view of the studio (`window` block).
struct ViewSpec {
    Vec2 size{700, 700}; ///< pixels
    Vec2 centre;         ///< metres
    double scale = 0;    ///< pixels per metre, 0 = fit
};

/// A world as the simulator builds it: everything from the world file, geometry already in
/// metres and radians. Pure data, no Box2D.
struct Scene {
    QString fileName; ///< the .world file
    Vec2 size{24, 24}; ///< the arena's size, metres
    double intervalSim = 0.1;   ///< seconds per step
    double intervalReal = 0.1;  ///< seconds per step when watched in real time
    double quitTime = 0;        ///< seconds, 0 = none
    std::vector<Segment> walls; ///< every static edge (maps, static models), for ray casting
    std::vector<Polygon> wallPolygons; ///< the same as closed loops, for drawing and Box2D chains
    QStringList wallOwners; ///< per wallPolygons entry: the name of the model (or map) it comes from
    QList<RobotSpecScene> robots; ///< the robots (`position` models)
    QList<ObjectSpec> objects; ///< the other models
    QList<ZoneSpec> zones; ///< the zones
    QList<BitmapSpec> bitmaps; ///< the bitmaps the walls come from
    ViewSpec view; ///< the studio's initial view
    std::uint64_t noiseSeed = 0; ///< the world's seed for sensor noise
    /// The Stage generation (2, 3 or 4) whose syntax the world is written in: 3-value poses mean
    /// Stage 2; `laser` models or `scount` sonar rings without `sensor` blocks, Stage 3; else 4.
    /// Unnamed models get the names that version of Stage gives them.
    int stageVersion = 4;
    /// Every sensor of every robot is computed every step to its full range, noise as
    /// configured (what Stage and Enki do), instead of only what the controllers read, each only
    /// as far as asked. Slower; readings and outcomes are otherwise the same kind. Set by the
    /// world key `bebal_all_sensors 1` (so also for an .exp that names the world) or `bebal run --all-sensors`.
    bool allSensors = false;
    /// Rays per sonar transducer, spread over its fov as Stage 2.x's ranger does (`sraycount`,
    /// model_ranger.c); the reading is the nearest. World key `bebal_sonar_rays N`; 1 = one ray
    /// along the transducer's axis (the default).
    int sonarRays = 1;
    /// Blobfinders compute Stage 2.x's image (world key `bebal_blobfinder "stage"`,
    /// core/sim/stageblobfinder.h): one ray per image column, blobs as bounding boxes of runs of
    /// columns of one channel colour. Default ("bebal"): one blob per object seen.
    bool stageBlobfinder = false;

    /// Index of the robot called `name` (its `name`, or else the name Stage generates for it,
    /// as Stage 3/4 register both), -1 if absent.
    [[nodiscard]] int robotIndex(const QString& name) const;
    /// Index of the zone whose upper-case name is `upper`, -1 if absent.
    [[nodiscard]] int zoneIndex(const QString& upper) const;
};

} // namespace bebal
