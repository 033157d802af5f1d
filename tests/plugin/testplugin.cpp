// The test plugins of tst_plugins, one per variant (TP_VARIANT): a good one and one for each
// way a plugin can be wrong.
#include "core/plugin/plugin.h"

#include <cstdlib>
#include <stdexcept>

#define TP_GOOD 1
#define TP_NOENTRY 2
#define TP_WRONGVERSION 3
#define TP_DUPLICATE 4
#define TP_THROWS 5
#define TP_FAILS 6
#define TP_BADGROUP 7
#define TP_CRASH 8

namespace {

using namespace bebal;

[[maybe_unused]] ArgSpec number(const char* name, const char* unit)
{
    return {QLatin1String(name), ArgKind::Number, QString(), QLatin1String(unit), QStringLiteral("test")};
}

#if TP_VARIANT == TP_GOOD
/// spin(): a random turn rate from the robot's plugin generator, full speed.
class Spin : public CustomBehaviour {
public:
    Status run(CustomContext& context, std::span<const double>) override
    {
        context.io.setMotion(0.5, context.io.random()->uniform(-90, 90));
        return Status::Done;
    }
};
/// explode(): throws, as a buggy plugin behaviour would.
class Explode : public CustomBehaviour {
public:
    Status run(CustomContext&, std::span<const double>) override { throw std::runtime_error("boom"); }
};

int registerGood(PluginContext& plugin)
{
    plugin.addConstant({QStringLiteral("COIN_HEADS"), 1, QStringLiteral("COIN_SIDE"), QStringLiteral("heads")});
    SensorInfo coin;
    coin.name = QStringLiteral("coin");
    coin.description = QStringLiteral("a coin flipped each time it is read");
    coin.forms = {{{number("chance", "")}, QStringLiteral("holds with the given chance")}};
    coin.evaluate = [](RobotIO& io, std::span<const double> a) { return io.random()->uniform() < a[0]; };
    plugin.addSensor(std::move(coin));
    SensorInfo east;
    east.name = QStringLiteral("east_half");
    east.description = QStringLiteral("the robot is in the world's east half");
    east.forms = {{{}, QStringLiteral("x > 0")}};
    east.evaluate = [](RobotIO& io, std::span<const double>) { return io.world()->robot(io.worldIndex()).pose.x > 0; };
    plugin.addSensor(std::move(east));
    plugin.addBehaviour(QStringLiteral("spin"), QStringLiteral("random turns"), {}, [] { return std::make_unique<Spin>(); });
    plugin.addBehaviour(QStringLiteral("explode"), QStringLiteral("throws"), {}, [] { return std::make_unique<Explode>(); });
    plugin.addFitnessFunction(QStringLiteral("EAST_SUM"), QStringLiteral("m"), QStringLiteral("sum of the robots' x"), [](const TrialContext& t) {
        double sum = 0;
        for (int r = 0; r < t.world.robotCount(); ++r)
            sum += t.world.robot(r).pose.x;
        return sum;
    });
    plugin.addFitnessFunction(QStringLiteral("LOTTERY"), QString(), QStringLiteral("a draw from the trial's generator"),
                              [](const TrialContext& t) { return t.random.uniform(); });
    plugin.addFitnessFunction(QStringLiteral("FAULTY"), QString(), QStringLiteral("throws"),
                              [](const TrialContext&) -> double { throw std::runtime_error("no score today"); });
    plugin.addAbortCondition(QStringLiteral("PAST_TWO_SECONDS"), QStringLiteral("time > 2 s"),
                             [](const TrialContext& t) { return t.world.time() > 2.0; });
    return 0;
}
BEBAL_PLUGIN(registerGood)

#elif TP_VARIANT == TP_NOENTRY
} // namespace
extern "C" BEBAL_PLUGIN_EXPORT int not_a_plugin() { return 1; }
namespace {

#elif TP_VARIANT == TP_WRONGVERSION
} // namespace
extern "C" BEBAL_PLUGIN_EXPORT const int bebal_plugin_api_version;
extern "C" BEBAL_PLUGIN_EXPORT const int bebal_plugin_api_version = 99;
extern "C" BEBAL_PLUGIN_EXPORT int bebal_plugin_register(bebal::PluginContext&) { std::abort(); } // never called
namespace {

#elif TP_VARIANT == TP_DUPLICATE
int registerDuplicate(PluginContext& plugin)
{
    SensorInfo sonar;
    sonar.name = QStringLiteral("sonar");
    sonar.forms = {{{}, QStringLiteral("a second sonar")}};
    sonar.evaluate = [](RobotIO&, std::span<const double>) { return true; };
    plugin.addSensor(std::move(sonar));
    plugin.addBehaviour(QStringLiteral("move"), QStringLiteral("a second move"), {}, [] { return std::unique_ptr<CustomBehaviour>(); });
    plugin.addFitnessFunction(QStringLiteral("COLLISIONS"), QString(), QString(), [](const TrialContext&) { return 0.0; });
    plugin.addConstant({QStringLiteral("UNIQUE_TO_DUPLICATE"), 1, QStringLiteral("DUP"), QString()});
    return 0;
}
BEBAL_PLUGIN(registerDuplicate)

#elif TP_VARIANT == TP_THROWS
int registerThrows(PluginContext& plugin)
{
    plugin.addConstant({QStringLiteral("NEVER_ADDED"), 1, QStringLiteral("NEVER"), QString()});
    throw std::runtime_error("cannot open compass.cal");
}
BEBAL_PLUGIN(registerThrows)

#elif TP_VARIANT == TP_FAILS
int registerFails(PluginContext& plugin)
{
    plugin.fail(QStringLiteral("needs a licence file"));
    return 1;
}
BEBAL_PLUGIN(registerFails)

#elif TP_VARIANT == TP_BADGROUP
int registerBadGroup(PluginContext& plugin)
{
    SensorInfo s;
    s.name = QStringLiteral("9lives");
    plugin.addSensor(std::move(s));
    SensorInfo t;
    t.name = QStringLiteral("thermo");
    t.forms = {{{{QStringLiteral("mode"), ArgKind::Constant, QStringLiteral("THERMO_MODE"), QString(), QString()}}, QString()}};
    plugin.addSensor(std::move(t));
    return 0;
}
BEBAL_PLUGIN(registerBadGroup)

#elif TP_VARIANT == TP_CRASH
int registerCrash(PluginContext& plugin)
{
    SensorInfo s;
    s.name = QStringLiteral("crash");
    s.forms = {{{}, QStringLiteral("writes through a null pointer")}};
    s.evaluate = [](RobotIO&, std::span<const double>) {
        volatile int* nowhere = nullptr;
        *nowhere = 42;
        return true;
    };
    plugin.addSensor(std::move(s));
    return 0;
}
BEBAL_PLUGIN(registerCrash)
#endif

} // namespace
