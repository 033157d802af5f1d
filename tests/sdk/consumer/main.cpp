// Loads an experiment with the installed SDK and runs one short trial of it: what an
// out-of-tree program does (tests/sdk/check_consumer.cmake builds and runs it).
#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/evolve/trialevaluator.h"
#include "core/experiment/experimentloader.h"
#include "core/experiment/trial.h"
#include "core/libraryversion.h"
#include "core/sim/simrobot.h"
#include "core/sim/world.h"

#include <QString>
#include <cstdio>
#include <cstring>

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: sdk_consumer EXP\n");
        return 2;
    }
    auto registry = bebal::Registry::createDefault();
    auto loaded = bebal::loadExperiment(QString::fromLocal8Bit(argv[1]), registry);
    if (!loaded) {
        for (const bebal::Diagnostic& d : loaded.error())
            std::fprintf(stderr, "%s\n", qPrintable(d.toString()));
        return 1;
    }
    auto setup = loaded->run.setup;
    bebal::Trial trial(setup, setup->program->variableValues, 7);
    for (int i = 0; i < 50 && trial.step(); ++i) {
    }
    const bebal::World& world = trial.world();
    if (world.robotCount() < 1 || !(world.time() > 0))
        return 1;
    auto evaluator = bebal::TrialEvaluator::create(*loaded, [](const bebal::TrialMetrics& m, std::span<const double>) {
        return m.distance;
    });
    if (!evaluator)
        return 1;
    std::printf("libbebal %s: %d robots, robot 0 at (%.2f, %.2f) after %.1f s\n", bebal::libraryVersion(), world.robotCount(),
                world.robot(0).position().x, world.robot(0).position().y, world.time());
    return std::strlen(bebal::libraryVersion()) > 0 ? 0 : 1;
}
