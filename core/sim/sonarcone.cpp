#include "core/sim/sonarcone.h"

#include <algorithm>
#include <cmath>

namespace bebal {

int sonarConeRays(int requested)
{
    return std::clamp(requested, 1, 64);
}

std::vector<double> sonarConeOffsets(int rays, double fov)
{
    rays = sonarConeRays(rays);
    if (!std::isfinite(fov) || fov < 0)
        fov = 0;
    std::vector<double> out;
    out.reserve(static_cast<size_t>(rays));
    // Stage 2.1 model_ranger.c: angle_per_ray = fov / ray_count;
    // ray_angle = -fov/2 + angle_per_ray * r + angle_per_ray/2.
    const double per = fov / rays;
    for (int r = 0; r < rays; ++r)
        out.push_back(rays == 1 ? 0.0 : -fov / 2 + per * r + per / 2);
    return out;
}

std::vector<Vec2> sonarConeDirections(const SonarSpec& sonar, int rays)
{
    rays = sonarConeRays(rays);
    std::vector<Vec2> out;
    out.reserve(sonar.beams.size() * static_cast<size_t>(rays));
    for (const Beam& b : sonar.beams)
        for (double offset : sonarConeOffsets(rays, b.fov)) {
            const double a = b.angle + offset;
            out.push_back(Vec2{std::cos(a), std::sin(a)});
        }
    return out;
}

} // namespace bebal
