// A Bebal plugin (docs/extending.md, "Plugins"): a compass sensor, a behaviour that steers by
// it, a fitness function and an abort condition that read the world.
#include "core/plugin/plugin.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace {

using namespace bebal;

constexpr double kDeg = std::numbers::pi / 180.0;

/// The robot's heading as the compass reads it: degrees in [0, 360), 0 = east, 90 = north, with
/// 1° of Gaussian noise drawn from the trial's generator (so runs repeat with the seed).
double compassDegrees(RobotIO& io)
{
    const WorldReader* world = io.world();
    if (!world)
        throw std::runtime_error("the compass needs a simulated world");
    const double noise = io.random() ? io.random()->gaussian() : 0.0;
    const double deg = world->robot(io.worldIndex()).pose.heading / kDeg + noise;
    return std::fmod(std::fmod(deg, 360.0) + 360.0, 360.0);
}

/// Signed difference `to - from` in degrees, in (-180, 180].
double angleBetween(double from, double to)
{
    double d = std::fmod(to - from, 360.0);
    if (d > 180.0)
        d -= 360.0;
    if (d <= -180.0)
        d += 360.0;
    return d;
}

/// head_towards(direction, speed): turns towards a compass direction at VAR_COMPASS_GAIN
/// deg/s per degree of error and drives at `speed` scaled by how well it is aligned.
class HeadTowards : public CustomBehaviour {
public:
    Status run(CustomContext& context, std::span<const double> args) override
    {
        if (m_gain == -2)
            m_gain = context.variables.indexOf(u"VAR_COMPASS_GAIN");
        const double error = angleBetween(compassDegrees(context.io), args[0]);
        const double turn = std::clamp(context.variables.value(m_gain, 1.0) * error, -100.0, 100.0);
        context.io.setMotion(args[1] * std::max(0.0, std::cos(error * kDeg)), turn);
        return Status::Done;
    }

private:
    int m_gain = -2; ///< variable index, -2 = not looked up yet
};

int registerCompass(PluginContext& plugin)
{
    const char* names[] = {"COMPASS_EAST", "COMPASS_NORTH", "COMPASS_WEST", "COMPASS_SOUTH"};
    for (int i = 0; i < 4; ++i)
        plugin.addConstant({QLatin1String(names[i]), 90.0 * i, QStringLiteral("COMPASS_DIRECTION"),
                            QStringLiteral("%1° (0 = east, counter-clockwise)").arg(90 * i)});
    const ArgSpec direction{QStringLiteral("direction"), ArgKind::Constant, QStringLiteral("COMPASS_DIRECTION"), QString(),
                            QStringLiteral("a compass direction")};

    SensorInfo compass;
    compass.name = QStringLiteral("compass");
    compass.description = QStringLiteral("magnetic compass: the robot's heading, 1° noise");
    compass.forms = {{{direction, {QStringLiteral("tolerance"), ArgKind::Number, QString(), QStringLiteral("deg"),
                                   QStringLiteral("largest difference that counts as facing it")}},
                      QStringLiteral("the robot faces the direction within the tolerance")}};
    compass.evaluate = [](RobotIO& io, std::span<const double> a) {
        return std::abs(angleBetween(compassDegrees(io), a[0])) <= a[1];
    };
    plugin.addSensor(std::move(compass));

    plugin.addBehaviour(QStringLiteral("head_towards"),
                        QStringLiteral("turn towards a compass direction (VAR_COMPASS_GAIN deg/s per degree) and drive"),
                        {direction, {QStringLiteral("speed"), ArgKind::Number, QString(), QStringLiteral("m/s"), QStringLiteral("forward speed when aligned")}},
                        [] { return std::make_unique<HeadTowards>(); });

    plugin.addFitnessFunction(QStringLiteral("NORTHNESS"), QString(),
                              QStringLiteral("how far north the controlled robots are, on average: 0 = south edge, 1 = north edge"),
                              [](const TrialContext& trial) {
                                  double sum = 0;
                                  int n = 0;
                                  for (int r = 0; r < trial.world.robotCount(); ++r) {
                                      const WorldRobot robot = trial.world.robot(r);
                                      if (!robot.controlled)
                                          continue;
                                      sum += (robot.pose.y + trial.world.height() / 2) / trial.world.height();
                                      ++n;
                                  }
                                  return n > 0 ? sum / n : 0.0;
                              });
    plugin.addAbortCondition(QStringLiteral("ALL_IN_GOAL"), QStringLiteral("every controlled robot is inside the world's first zone"),
                             [](const TrialContext& trial) {
                                 if (trial.world.zoneCount() == 0)
                                     return false;
                                 for (int r = 0; r < trial.world.robotCount(); ++r) {
                                     const WorldRobot robot = trial.world.robot(r);
                                     if (robot.controlled && !trial.world.inZone(0, robot.pose.x, robot.pose.y))
                                         return false;
                                 }
                                 return true;
                             });
    return 0;
}

} // namespace

BEBAL_PLUGIN(registerCompass)
