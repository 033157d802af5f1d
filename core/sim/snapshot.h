#pragma once

#include "core/control/robotio.h"
#include "core/control/threadhandoff.h"
#include "core/sim/scene.h"

#include <QMetaType>
#include <QString>
#include <array>
#include <memory>
#include <optional>
#include <vector>

namespace bebal {

class World;

/// Which kind of body a hand edit moves.
enum class BodyKind : int { Robot, Object };

/// One robot as a frame shows it.
struct RobotFrame {
    Vec2 position;             ///< metres
    double heading = 0;        ///< radians, counter-clockwise from +x
    bool gripperOpen = true;
    int held = -1;             ///< index of the object it holds, -1 = none
    bool controlled = false;   ///< a controller drives it
    QString behaviour;         ///< behaviour that had control in the last cycle, empty = none
    std::vector<Vec2> sonarHits; ///< per sonar beam, where the ray ends (world metres); empty unless rays are on
    std::vector<Vec2> laserHits; ///< per laser sample, where the ray ends; empty unless rays are on
    std::vector<Vec2> trail;   ///< positions passed since the previous snapshot, oldest first (a delta)
    bool trailBreak = false;   ///< moved by hand since the previous snapshot: the trail restarts here
};

/// One object (block) as a frame shows it.
struct ObjectFrame {
    Vec2 position;         ///< metres
    double heading = 0;    ///< radians
    int heldBy = -1;       ///< robot index, -1 = free
    bool delivered = false;///< counts for NR_OF_BLOCKS_DROPPED (World::delivered)
};

/// Full sensor readings of one robot, for the inspector. Readings are exact (noise-free) ray
/// casts at the frame's time, so inspecting a robot never changes the run.
struct SensorReadings {
    int robot = -1;                 ///< scene index
    std::vector<double> sonar;      ///< metres, one per beam in RobotSpecScene::sonar order; empty = no sonar
    bool laserPresent = false;
    /// Minimum laser range per LaserSector (Front, Left, Right, All), metres.
    std::array<double, 4> laserMin{0, 0, 0, 0};
    /// Laser samples the minimum came from, per sector (index into the scan), -1 = none.
    std::array<int, 4> laserMinSample{-1, -1, -1, -1};
    bool cameraPresent = false;
    bool blobsHidden = false;       ///< the camera has noise: listing blobs would change the run
    std::vector<Blob> blobs;        ///< nearest first
    bool gripperPresent = false;
    bool gripperOpen = true;
    bool gripperBeamBroken = false;
    int held = -1;                  ///< object index, -1 = none
    bool stalled = false;           ///< commanded to move but not moving
    double speed = 0;               ///< m/s, current forward speed
    double commandedSpeed = 0;      ///< m/s
    double commandedTurn = 0;       ///< degrees/s, positive = left
    double distance = 0;            ///< metres travelled
    int collisions = 0;
};

/// Everything the world view paints for one frame, by value: the studio's simulation thread
/// makes one at most ~60 times per second and sends it over a queued signal; the view never
/// touches the world. The geometry that never changes (walls, zones, shapes, colours) is
/// shared, immutable, through `scene`.
struct Snapshot {
    /// ThreadSanitizer: a Snapshot travels from the session's thread in queued signals.
    [[no_unique_address]] CopyAcquire<Snapshot> copyAcquire;
    std::shared_ptr<const Scene> scene; ///< immutable; shapes, colours, walls, zones (poses there are the start poses)
    quint64 loadId = 0;    ///< changes when another run is loaded: the view fits itself to the new world
    quint64 epoch = 0;     ///< changes on load and reset: trails restart
    quint64 sequence = 0;  ///< increases with every snapshot of a session
    double time = 0;       ///< simulated seconds since the trial started
    qint64 steps = 0;      ///< physics steps so far
    double interval = 0.1; ///< seconds of simulated time per step
    bool running = false;  ///< the session is playing
    bool over = false;     ///< the trial reached its time limit (or every controller finished)
    double speed = 1;      ///< requested pacing: multiple of interval_real, 0 = as fast as possible
    double realTimeFactor = 0; ///< measured simulated seconds per wall-clock second (0 when paused)
    double stepsPerSecond = 0; ///< measured, 0 when paused
    int blocksDropped = 0;
    bool raysIncluded = false; ///< RobotFrame::sonarHits / laserHits are filled
    std::vector<RobotFrame> robots;   ///< scene order
    std::vector<ObjectFrame> objects; ///< scene order
    std::optional<SensorReadings> selected; ///< readings of the selected robot, if one is selected
    [[no_unique_address]] CopyRelease<Snapshot> copyRelease; ///< the last member (see copyAcquire)

    /// Fills the poses, gripper states and objects from `world` (and the rays of every robot if
    /// `rays`, and `selected` for robot `selectedRobot` if it is ≥ 0). Behaviour names,
    /// controlled flags, trails and timing are the caller's. Same thread as the world.
    void capture(World& world, bool rays, int selectedRobot);
};

} // namespace bebal

Q_DECLARE_METATYPE(bebal::Snapshot)
Q_DECLARE_METATYPE(bebal::BodyKind)
