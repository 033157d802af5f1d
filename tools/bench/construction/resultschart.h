#pragma once

#include "core/evolve/generationstats.h"

#include <QString>
#include <vector>

namespace bebal::bench {

/// Draws min/avg/max fitness per generation like the thesis's figures 6.2–6.4 (min dashed
/// light grey, average black, max dashed dark grey) to a PNG. Returns false if it cannot write.
bool drawFitnessChart(const std::vector<GenerationStats>& history, const QString& title, const QString& pngPath);

} // namespace bebal::bench
