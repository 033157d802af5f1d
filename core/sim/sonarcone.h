#pragma once

#include "core/sim/scene.h"

#include <vector>

namespace bebal {

/// A sonar transducer as a cone of rays (Stage 2.x's ranger, src/model_ranger.c of Stage
/// 2.0.1–2.1.x: `sraycount` rays, default 3, over the transducer's `sview` field of view; the
/// reading is the nearest hit of any of them). Stage 3.x and 4.x cast one ray per transducer.
///
/// Ray r of n lies at -fov/2 + fov/n · (r + ½) from the transducer's axis: the centres of n
/// equal slices of the fov (so n = 1 is the axis itself, whatever the fov).
[[nodiscard]] std::vector<double> sonarConeOffsets(int rays, double fov);

/// The unit directions (robot frame) of every ray of every transducer of `sonar`: `rays` per
/// beam, beam k's at [k · rays, (k + 1) · rays). `rays` is clamped to [1, 64].
[[nodiscard]] std::vector<Vec2> sonarConeDirections(const SonarSpec& sonar, int rays);

/// The rays per transducer a SonarSpec is cast with for `requested` (Scene::sonarRays): clamped to [1, 64].
[[nodiscard]] int sonarConeRays(int requested);

} // namespace bebal
