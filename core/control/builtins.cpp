#include "core/control/builtins.h"

#include "core/control/approachblock.h"
#include "core/control/registry.h"
#include "core/control/robotio.h"

#include <cmath>
#include <limits>

namespace bebal {

namespace {

using namespace constants;

ArgSpec constantArg(const QString& name, const QString& group, const QString& description)
{
    return ArgSpec{name, ArgKind::Constant, group, QString(), description};
}
ArgSpec numberArg(const QString& name, const QString& unit, const QString& description)
{
    return ArgSpec{name, ArgKind::Number, QString(), unit, description};
}

int asInt(double v) { return static_cast<int>(std::lround(v)); }
std::uint32_t colourOf(double v) { return static_cast<std::uint32_t>(std::llabs(std::llround(v))) & 0xFFFFFFu; }

/// Threshold test on a minimum-range reading with the lazy `limit` contract of RobotIO.
template<typename Read>
bool compareRange(int comparator, double threshold, Read read)
{
    if (!(threshold == threshold)) // NaN threshold: nothing compares
        return false;
    if (comparator == kSmallerThan || comparator == kRobotSmallerThan)
        return read(threshold) < threshold;
    // greater-than: cast just past the threshold; a reading ≥ that limit is "greater".
    const double limit = std::nextafter(threshold, std::numeric_limits<double>::infinity());
    return read(limit) > threshold;
}

void registerSonar(Registry& r)
{
    const char* dirs[] = {"FRONT", "NE", "E", "SE", "BACK", "SW", "W", "NW", "ALL"};
    const char* what[] = {"the two front transducers (±10°)", "front-right (−30°, −50°)", "right side (−90°)",
                          "rear-right (−130°, −150°)", "the two rear transducers (±170°)", "rear-left (130°, 150°)",
                          "left side (90°)", "front-left (30°, 50°)", "all 16 transducers"};
    for (int i = 0; i < 9; ++i)
        r.registerConstant({QStringLiteral("SONAR_DIRECTION_%1").arg(QLatin1String(dirs[i])), double(i),
                            QStringLiteral("SONAR_DIRECTION"), QStringLiteral("minimum over %1").arg(QString::fromUtf8(what[i]))});
    r.registerConstant({QStringLiteral("SONAR_MIN_RANGE_SMALLER_THAN"), double(kSmallerThan), QStringLiteral("SONAR_COMPARE"),
                        QStringLiteral("holds if the group's minimum range is below the threshold")});
    r.registerConstant({QStringLiteral("SONAR_MIN_RANGE_GREATER_THAN"), double(kGreaterThan), QStringLiteral("SONAR_COMPARE"),
                        QStringLiteral("holds if the group's minimum range is above the threshold")});
    SensorInfo s;
    s.name = QStringLiteral("sonar");
    s.description = QStringLiteral("ring of 16 sonars at the Pioneer 2DX poses, 0–5 m");
    s.forms = {{{constantArg(QStringLiteral("direction"), QStringLiteral("SONAR_DIRECTION"), QStringLiteral("transducer group")),
                 constantArg(QStringLiteral("comparison"), QStringLiteral("SONAR_COMPARE"), QStringLiteral("smaller or greater")),
                 numberArg(QStringLiteral("range"), QStringLiteral("m"), QStringLiteral("threshold"))},
                QStringLiteral("minimum range of a transducer group compared with a threshold")}};
    s.devices = Device::Sonar;
    s.evaluate = [](RobotIO& io, std::span<const double> a) {
        const auto group = static_cast<SonarGroup>(std::clamp(asInt(a[0]), 0, 8));
        return compareRange(asInt(a[1]), a[2], [&](double limit) { return io.sonarMin(group, limit); });
    };
    r.registerSensor(std::move(s));
}

void registerLaser(Registry& r)
{
    const char* dirs[] = {"FRONT", "LEFT", "RIGHT", "ALL"};
    const char* what[] = {"the middle 60° of the scan", "the left 60°", "the right 60°", "the whole 180° scan"};
    for (int i = 0; i < 4; ++i)
        r.registerConstant({QStringLiteral("LASER_DIRECTION_%1").arg(QLatin1String(dirs[i])), double(i),
                            QStringLiteral("LASER_DIRECTION"), QStringLiteral("minimum over %1").arg(QString::fromUtf8(what[i]))});
    r.registerConstant({QStringLiteral("LASER_MIN_RANGE_SMALLER_THAN"), double(kSmallerThan), QStringLiteral("LASER_COMPARE"),
                        QStringLiteral("holds if the sector's minimum range is below the threshold")});
    r.registerConstant({QStringLiteral("LASER_MIN_RANGE_GREATER_THAN"), double(kGreaterThan), QStringLiteral("LASER_COMPARE"),
                        QStringLiteral("holds if the sector's minimum range is above the threshold")});
    r.registerConstant({QStringLiteral("LASER_ROBOT_MIN_RANGE_SMALLER_THAN"), double(kRobotSmallerThan), QStringLiteral("LASER_COMPARE"),
                        QStringLiteral("holds if another robot (a bright return) is closer than the threshold")});
    r.registerConstant({QStringLiteral("LASER_ROBOT_MIN_RANGE_GREATER_THAN"), double(kRobotGreaterThan), QStringLiteral("LASER_COMPARE"),
                        QStringLiteral("holds if no other robot is within the threshold")});
    SensorInfo s;
    s.name = QStringLiteral("laser");
    s.description = QStringLiteral("SICK-like laser scanner, 180°, 181 samples, 0–8 m; robots are bright returns");
    s.forms = {{{constantArg(QStringLiteral("direction"), QStringLiteral("LASER_DIRECTION"), QStringLiteral("scan sector")),
                 constantArg(QStringLiteral("comparison"), QStringLiteral("LASER_COMPARE"), QStringLiteral("smaller or greater, all or robots only")),
                 numberArg(QStringLiteral("range"), QStringLiteral("m"), QStringLiteral("threshold"))},
                QStringLiteral("minimum range of a scan sector compared with a threshold")}};
    s.devices = Device::Laser;
    s.evaluate = [](RobotIO& io, std::span<const double> a) {
        const auto sector = static_cast<LaserSector>(std::clamp(asInt(a[0]), 0, 3));
        const int cmp = asInt(a[1]);
        const bool robots = cmp == kRobotSmallerThan || cmp == kRobotGreaterThan;
        return compareRange(cmp, a[2], [&](double limit) { return io.laserMin(sector, limit, robots); });
    };
    r.registerSensor(std::move(s));
}

void registerBlob(Registry& r)
{
    r.registerConstant({QStringLiteral("BLOB_MIN_RANGE_SMALLER_THAN"), double(kSmallerThan), QStringLiteral("BLOB_COMPARE"),
                        QStringLiteral("holds if the nearest blob of the colour is closer than the threshold")});
    r.registerConstant({QStringLiteral("BLOB_MIN_RANGE_GREATER_THAN"), double(kGreaterThan), QStringLiteral("BLOB_COMPARE"),
                        QStringLiteral("holds if a blob of the colour is seen and the nearest is farther than the threshold")});
    r.registerConstant({QStringLiteral("BLOB_NOT_NEAR_COLOR"), double(kNotNear), QStringLiteral("BLOB_NEAR"),
                        QStringLiteral("holds if a blob of the first colour is seen with no blob of the second colour within 1 m of it")});
    SensorInfo s;
    s.name = QStringLiteral("blob");
    s.aliases = {QStringLiteral("blobfinder")};
    s.description = QStringLiteral("colour camera (Stage blobfinder), 60° field of view, 80×60 px, sees 0–8 m, occluded by walls and objects; "
                                   "blob ranges are metres from the camera to the blob's nearest visible point");
    const ArgSpec colour{QStringLiteral("colour"), ArgKind::Colour, QString(), QString(), QStringLiteral("0xRRGGBB or COLOR_*")};
    const ArgSpec other{QStringLiteral("other colour"), ArgKind::Colour, QString(), QString(), QStringLiteral("0xRRGGBB or COLOR_*")};
    s.forms = {{{}, QStringLiteral("sees a blob of any colour (thesis BlobSensor::eval with 0 arguments)")},
               {{colour}, QStringLiteral("sees a blob of the colour")},
               {{colour, constantArg(QStringLiteral("comparison"), QStringLiteral("BLOB_COMPARE"), QStringLiteral("smaller or greater")),
                 numberArg(QStringLiteral("range"), QStringLiteral("m"), QStringLiteral("threshold"))},
                QStringLiteral("the nearest blob of the colour compared with a threshold")},
               {{colour, constantArg(QStringLiteral("relation"), QStringLiteral("BLOB_NEAR"), QStringLiteral("BLOB_NOT_NEAR_COLOR")), other},
                QStringLiteral("sees a blob of the colour that is not next to a blob of the other colour (e.g. a block not held by a robot)")}};
    s.devices = Device::Camera;
    s.evaluate = [](RobotIO& io, std::span<const double> a) {
        if (a.empty())
            return !io.blobs().empty();
        const std::uint32_t wanted = colourOf(a[0]);
        if (a.size() == 3 && asInt(a[1]) == kNotNear) {
            const std::uint32_t excluded = colourOf(a[2]);
            const std::span<const Blob> blobs = io.blobs();
            for (const Blob& b : blobs)
                if ((b.colour & 0xFFFFFFu) == wanted && !blobNearColour(b, blobs, excluded))
                    return true;
            return false;
        }
        double nearest = std::numeric_limits<double>::infinity();
        for (const Blob& b : io.blobs())
            if ((b.colour & 0xFFFFFFu) == wanted && b.range < nearest)
                nearest = b.range;
        if (a.size() == 1)
            return nearest < std::numeric_limits<double>::infinity();
        if (nearest == std::numeric_limits<double>::infinity())
            return false; // the colour must be seen for either comparison
        return asInt(a[1]) == kSmallerThan ? nearest < a[2] : nearest > a[2];
    };
    r.registerSensor(std::move(s));
}

void registerGripper(Registry& r)
{
    const char* names[] = {"GRIPPER_HOLDING_OBJECT", "GRIPPER_NOT_HOLDING_OBJECT", "GRIPPER_IS_OPEN", "GRIPPER_IS_CLOSED",
                           "GRIPPER_BEAM_BROKEN"};
    const char* what[] = {"an object is grasped", "no object is grasped", "the paddles are open", "the paddles are closed",
                          "something is between the paddles"};
    for (int i = 0; i < 5; ++i)
        r.registerConstant({QLatin1String(names[i]), double(i), QStringLiteral("GRIPPER_STATE"), QStringLiteral("holds if %1").arg(QString::fromUtf8(what[i]))});
    r.registerConstant({QStringLiteral("GRIPPER_OPEN"), double(kGripperOpen), QStringLiteral("GRIPPER_COMMAND"),
                        QStringLiteral("open the paddles (releases a held object in front)")});
    r.registerConstant({QStringLiteral("GRIPPER_CLOSE"), double(kGripperClose), QStringLiteral("GRIPPER_COMMAND"),
                        QStringLiteral("close the paddles (grasps an object between them)")});
    SensorInfo s;
    s.name = QStringLiteral("gripper");
    s.description = QStringLiteral("two-paddle gripper at the front, with a break-beam");
    s.forms = {{{constantArg(QStringLiteral("state"), QStringLiteral("GRIPPER_STATE"), QStringLiteral("what to test"))},
                QStringLiteral("tests the gripper's state")}};
    s.devices = Device::Gripper;
    s.evaluate = [](RobotIO& io, std::span<const double> a) {
        return io.gripper(static_cast<GripperQuery>(std::clamp(asInt(a[0]), 0, 4)));
    };
    r.registerSensor(std::move(s));
}

void registerMotorAndSimulation(Registry& r)
{
    r.registerConstant({QStringLiteral("MOTOR_STALLED"), double(kMotorStalled), QStringLiteral("MOTOR_STATE"),
                        QStringLiteral("holds if the robot is commanded to move but does not")});
    SensorInfo m;
    m.name = QStringLiteral("motor");
    m.description = QStringLiteral("the differential drive");
    m.forms = {{{constantArg(QStringLiteral("state"), QStringLiteral("MOTOR_STATE"), QStringLiteral("what to test"))},
                QStringLiteral("tests the drive")}};
    m.evaluate = [](RobotIO& io, std::span<const double>) { return io.motorStalled(); };
    r.registerSensor(std::move(m));

    r.registerConstant({QStringLiteral("SIM_TIME_GREATER_THAN"), double(kSimTimeGreaterThan), QStringLiteral("SIM_TIME"),
                        QStringLiteral("holds once the simulated time exceeds the given seconds")});
    r.registerConstant({QStringLiteral("SIM_ROBOT_IN_ZONE"), double(kSimRobotInZone), QStringLiteral("SIM_ROBOT"),
                        QStringLiteral("holds while the robot's centre is inside the given zone")});
    SensorInfo s;
    s.name = QStringLiteral("simulation");
    s.description = QStringLiteral("the simulated world itself");
    s.forms = {{{constantArg(QStringLiteral("query"), QStringLiteral("SIM_TIME"), QStringLiteral("SIM_TIME_GREATER_THAN")),
                 numberArg(QStringLiteral("time"), QStringLiteral("s"), QStringLiteral("simulated seconds"))},
                QStringLiteral("simulated time compared with a threshold")},
               {{constantArg(QStringLiteral("query"), QStringLiteral("SIM_ROBOT"), QStringLiteral("SIM_ROBOT_IN_ZONE")),
                 constantArg(QStringLiteral("zone"), QStringLiteral("ZONE"), QStringLiteral("a zone of the world"))},
                QStringLiteral("the robot is inside a zone")}};
    s.evaluate = [](RobotIO& io, std::span<const double> a) {
        if (asInt(a[0]) == kSimRobotInZone)
            return io.inZone(asInt(a[1]));
        return io.simTime() > a[1];
    };
    r.registerSensor(std::move(s));
}

void registerColours(Registry& r)
{
    struct C { const char* name; int rgb; };
    const C colours[] = {{"RED", 0xFF0000},    {"GREEN", 0x00FF00},  {"BLUE", 0x0000FF},  {"YELLOW", 0xFFFF00},
                         {"CYAN", 0x00FFFF},   {"MAGENTA", 0xFF00FF}, {"WHITE", 0xFFFFFF}, {"BLACK", 0x000000},
                         {"ORANGE", 0xFFA500}, {"PURPLE", 0xA020F0}, {"GREY", 0xBEBEBE},  {"BROWN", 0xA52A2A}};
    for (const C& c : colours)
        r.registerConstant({QStringLiteral("COLOR_%1").arg(QLatin1String(c.name)), double(c.rgb), QStringLiteral("COLOR"),
                            QStringLiteral("X11 %1").arg(QLatin1String(c.name).toString().toLower())});
}

void registerActions(Registry& r)
{
    auto action = [&](const char* name, BuiltinAction a, QList<ArgSpec> args, const char* description, Devices devices = {}) {
        BehaviourInfo b;
        b.name = QLatin1String(name);
        b.action = a;
        b.devices = devices;
        b.args = std::move(args);
        b.description = QLatin1String(description);
        r.registerBuiltin(std::move(b));
    };
    action("move", BuiltinAction::Move,
           {numberArg(QStringLiteral("speed"), QStringLiteral("m/s"), QStringLiteral("forward speed, clamped to the robot's limit")),
            numberArg(QStringLiteral("turn"), QStringLiteral("deg/s"), QStringLiteral("turn rate, positive = left (counter-clockwise)"))},
           "drive: the command persists until replaced");
    action("gripper", BuiltinAction::Gripper,
           {constantArg(QStringLiteral("command"), QStringLiteral("GRIPPER_COMMAND"), QStringLiteral("GRIPPER_OPEN or GRIPPER_CLOSE"))},
           "open or close the gripper", Device::Gripper);
    action("stop", BuiltinAction::Stop, {}, "stand still");
    action("wait", BuiltinAction::Wait, {numberArg(QStringLiteral("duration"), QStringLiteral("s"), QStringLiteral("simulated seconds"))},
           "stand still; arbitration is suspended for the duration, then the remaining calls run");
    action("random_wait", BuiltinAction::RandomWait,
           {numberArg(QStringLiteral("min"), QStringLiteral("s"), QStringLiteral("shortest wait")),
            numberArg(QStringLiteral("max"), QStringLiteral("s"), QStringLiteral("longest wait"))},
           "like wait, for a uniformly random duration in [min, max]");
}

} // namespace

bool blobNearColour(const Blob& blob, std::span<const Blob> blobs, std::uint32_t colour)
{
    constexpr double kDeg = 3.14159265358979323846 / 180.0;
    const double bx = blob.range * std::cos(blob.bearing * kDeg), by = blob.range * std::sin(blob.bearing * kDeg);
    for (const Blob& o : blobs) {
        if ((o.colour & 0xFFFFFFu) != colour || &o == &blob)
            continue;
        const double ox = o.range * std::cos(o.bearing * kDeg), oy = o.range * std::sin(o.bearing * kDeg);
        if (std::hypot(ox - bx, oy - by) < constants::kBlobNearMetres)
            return true;
    }
    return false;
}

void registerBuiltins(Registry& registry)
{
    registerSonar(registry);
    registerLaser(registry);
    registerBlob(registry);
    registerGripper(registry);
    registerMotorAndSimulation(registry);
    registerColours(registry);
    registerActions(registry);
    registry.registerCustomBehaviour(QStringLiteral("approach_block"),
                                     QStringLiteral("thesis §5.5: drive to the nearest green blob, speed (m/s) = 1000 × range (m) / VAR_APPROACH_BLOCK_SPEED_COEF, at most 1"),
                                     {}, [] { return std::make_unique<ApproachBlockBehaviour>(); }, Device::Camera);
    const ArgSpec skip1{QStringLiteral("skip near"), ArgKind::Colour, QString(), QString(), QStringLiteral("blocks next to this colour are left alone")};
    const ArgSpec skip2{QStringLiteral("and near"), ArgKind::Colour, QString(), QString(), QStringLiteral("blocks next to this colour are left alone too")};
    registry.registerCustomBehaviour(QStringLiteral("approach_free_block"),
                                     QStringLiteral("like approach_block, but skips green blobs next to either colour (held by a robot, already built in)"),
                                     {skip1, skip2}, [] { return std::make_unique<ApproachBlockBehaviour>(); }, Device::Camera);
}

} // namespace bebal
