#include "core/control/approachblock.h"

#include "core/control/builtins.h"
#include "core/control/robotio.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bebal {

void ApproachBlockBehaviour::start()
{
}

CustomBehaviour::Status ApproachBlockBehaviour::run(CustomContext& context, std::span<const double> excluded)
{
    if (m_coefficient == -2)
        m_coefficient = context.variables.indexOf(u"VAR_APPROACH_BLOCK_SPEED_COEF");
    constexpr std::uint32_t kGreen = 0x00FF00; // the thesis compares with 65280
    const Blob* nearest = nullptr;
    const std::span<const Blob> blobs = context.io.blobs();
    for (const Blob& b : blobs) {
        if ((b.colour & 0xFFFFFFu) != kGreen || (nearest && b.range >= nearest->range))
            continue;
        bool claimed = false;
        for (double colour : excluded)
            claimed = claimed || blobNearColour(b, blobs, static_cast<std::uint32_t>(std::llround(std::abs(colour))) & 0xFFFFFFu);
        if (!claimed)
            nearest = &b;
    }
    if (!nearest) {
        if (!excluded.empty())
            context.io.setMotion(0, 30); // every green blob is claimed: look elsewhere
        return Status::Done;
    }
    double coef = context.variables.value(m_coefficient, 10.0);
    if (!(std::abs(coef) > 1e-9))
        coef = 1e-9;
    const double center = context.io.cameraWidth() / 2.0;
    // Player reported blob ranges in millimetres, which is what the thesis's 10–10000 gene range
    // of the coefficient was made for: speed (m/s) = range (mm) / coefficient, at most 1.
    double speed = std::min(1.0, nearest->range * 1000.0 / coef);
    double angle = center - nearest->x;
    if (angle > 90.0 || angle < -90.0)
        angle = 0;
    if (!std::isfinite(speed))
        speed = 0;
    context.io.setMotion(speed, angle);
    return Status::Done;
}

} // namespace bebal
