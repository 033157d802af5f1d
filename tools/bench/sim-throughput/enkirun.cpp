#include "tools/bench/sim-throughput/enkirun.h"

#include <enki/PhysicalEngine.h>
#include <enki/robots/e-puck/EPuck.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

namespace bebal::bench {

namespace {

constexpr double kCentimetres = 100.0;  ///< Enki length unit: cm
constexpr double kCruise = 10.0;        ///< cm/s (an e-puck's wheels top out at 12.8 cm/s)
constexpr double kGain = 12.0;          ///< cm/s of wheel-speed difference per unit activation
constexpr double kFullScale = 3731.0;   ///< the e-puck IR response's peak value (Enki's m)

/// Braitenberg avoidance: an obstacle on one side speeds up that side's wheel (turning away);
/// a frontal obstacle slows the robot and turns it left.
void control(Enki::EPuck& r)
{
    const std::array<const Enki::IRSensor*, 8> ir{&r.infraredSensor0, &r.infraredSensor1, &r.infraredSensor2, &r.infraredSensor3,
                                                 &r.infraredSensor4, &r.infraredSensor5, &r.infraredSensor6, &r.infraredSensor7};
    std::array<double, 8> a{};
    for (size_t i = 0; i < a.size(); ++i)
        a[i] = std::clamp(ir[i]->getValue() / kFullScale, 0.0, 1.0);
    const double right = a[0] + 0.7 * a[1] + 0.3 * a[2]; // sensors 0-2: front-right to right
    const double left = a[7] + 0.7 * a[6] + 0.3 * a[5];  // sensors 5-7: left to front-left
    const double front = std::max(a[0], a[7]);
    const double base = kCruise * (1.0 - 0.8 * front);
    r.leftSpeed = base + kGain * (left - right) - kGain * 0.5 * front;
    r.rightSpeed = base + kGain * (right - left) + kGain * 0.5 * front;
}

} // namespace

RunResult runEnki(const std::vector<Pose>& poses, int steps, std::uint64_t seed)
{
    const double side = kArenaSide * kCentimetres;
    Enki::World world(side, side);
    world.setRandomSeed(static_cast<unsigned long>(seed));
    std::vector<Enki::EPuck*> robots;
    robots.reserve(poses.size());
    for (const Pose& p : poses) {
        // Not CAPABILITY_BASIC_SENSORS: its value 0x1 also passes Enki's `capabilities &
        // CAPABILITY_SCANNER_TURRET` (0x3) test, which adds the 360° scanner turret (a camera)
        // and would make Enki pay for a sensor Bebal's robots do not have. Only the 8 IR sensors.
        auto* r = new Enki::EPuck(Enki::EPuck::CAPABILITY_NONE);
        for (Enki::IRSensor* ir : {&r->infraredSensor0, &r->infraredSensor1, &r->infraredSensor2, &r->infraredSensor3,
                                   &r->infraredSensor4, &r->infraredSensor5, &r->infraredSensor6, &r->infraredSensor7})
            r->addLocalInteraction(ir);
        r->pos = Enki::Point((p.x + kArenaSide / 2) * kCentimetres, (p.y + kArenaSide / 2) * kCentimetres);
        r->angle = p.heading;
        world.addObject(r); // the world owns it
        robots.push_back(r);
    }
    std::vector<Enki::Point> last(robots.size());
    for (size_t i = 0; i < robots.size(); ++i)
        last[i] = robots[i]->pos;
    double distance = 0;

    const auto start = std::chrono::steady_clock::now();
    for (int s = 0; s < steps; ++s) {
        for (Enki::EPuck* r : robots)
            control(*r);
        world.step(kStep);
        for (size_t i = 0; i < robots.size(); ++i) {
            const Enki::Point p = robots[i]->pos;
            distance += std::hypot(p.x - last[i].x, p.y - last[i].y);
            last[i] = p;
        }
    }
    const auto stop = std::chrono::steady_clock::now();

    RunResult result;
    result.seconds = std::chrono::duration<double>(stop - start).count();
    result.robotSteps = static_cast<std::int64_t>(robots.size()) * steps;
    result.distancePerRobot = robots.empty() ? 0 : distance / kCentimetres / static_cast<double>(robots.size());
    for (const Enki::EPuck* r : robots)
        result.allInside = result.allInside && r->pos.x >= 0 && r->pos.x <= side && r->pos.y >= 0 && r->pos.y <= side;
    return result;
}

} // namespace bebal::bench
