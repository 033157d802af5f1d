// tst_plugins' child process: loads one plugin, runs one trial of a world and a controller
// with it (5 s), exits 0 — unless the plugin crashes it (the crash report's test).
#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/experiment/setup.h"
#include "core/experiment/trial.h"
#include "core/plugin/pluginloader.h"

#include <cstdio>

int main(int argc, char** argv)
{
    using namespace bebal;
    if (argc != 4) {
        std::fprintf(stderr, "usage: plugin_trial_child PLUGIN WORLD XML\n");
        return 2;
    }
    auto registry = Registry::createDefault();
    PluginLoader loader(*registry);
    if (auto loaded = loader.load({QString::fromLocal8Bit(argv[1])}); !loaded) {
        std::fprintf(stderr, "%s\n", qPrintable(loaded.error().toString()));
        return 3;
    }
    RunFiles files;
    files.world = QString::fromLocal8Bit(argv[2]);
    files.behaviours = QString::fromLocal8Bit(argv[3]);
    auto run = loadRun(files, registry);
    if (!run) {
        for (const Diagnostic& d : run.error())
            std::fprintf(stderr, "%s\n", qPrintable(d.toString()));
        return 4;
    }
    run->setup->maxSimTime = 5;
    Trial trial(run->setup, run->setup->program->variableValues, 1);
    trial.run();
    return 0;
}
