#include "core/control/random.h"

#include <cmath>
#include <numbers>

namespace bebal {

double Random::gaussian()
{
    // 1 - uniform() is in (0, 1], so the logarithm is finite.
    const double u1 = 1.0 - uniform();
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

} // namespace bebal
