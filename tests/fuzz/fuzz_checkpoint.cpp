// libFuzzer target "checkpoint": a run's checkpoint.json (core/evolve/checkpoint).
// Checkpoint::load reads only from a run folder, so the input is written to a scratch folder
// (on /dev/shm) before each load.
#include "tests/fuzz/fuzzsupport.h"
#include "tests/fuzz/fuzztargets.h"

#include "core/evolve/checkpoint.h"

namespace bebal::fuzz {

void feedCheckpoint(QByteArrayView input)
{
    clearScratch();
    writeScratch(Checkpoint::fileName(), input);
    auto checkpoint = Checkpoint::load(scratchDirectory());
    if (!checkpoint) {
        require(checkpoint.error().startsWith(scratchDirectory()), "a checkpoint error names the file");
        return;
    }
    require(checkpoint->generation >= 0 && !checkpoint->population.empty(), "an accepted checkpoint has a generation");
    require(checkpoint->fitness.size() == checkpoint->population.size(), "one fitness per individual");
    require(checkpoint->history.size() == static_cast<size_t>(checkpoint->generation) + 1, "one history entry per generation");
    // Doubles are stored in the shortest form that reads back to the same value.
    require(!checkpoint->save(scratchDirectory()).has_value(), "an accepted checkpoint saves");
    auto again = Checkpoint::load(scratchDirectory());
    require(again.has_value() && *again == *checkpoint, "a saved checkpoint loads back equal");
}

} // namespace bebal::fuzz

BEBAL_FUZZ_TARGET(bebal::fuzz::feedCheckpoint)
