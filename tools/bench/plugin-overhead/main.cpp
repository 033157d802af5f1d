// bench_plugin_overhead: what loading a plugin costs a controller that does not use it. With a
// plugin loaded, every robot reaches its controller through a forwarding RobotIO that adds the
// world and the plugins' generator (core/experiment/trialrobotio.h). This runs the same trials
// of the construction experiment (4 robots, built-in sensors only) with the default registry
// and with one that has a plugin, alternating, and prints both rates, their ratio, and whether
// every trial ended with the same fitness (it must: plugins draw from their own generators).
//
//   bench_plugin_overhead [--plugin FILE] [--trials N]     (run it under flock /tmp/bebal-build.lock)

#include "core/control/registry.h"
#include "core/evolve/trialevaluator.h"
#include "core/experiment/experimentloader.h"
#include "core/plugin/pluginloader.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace bebal;

namespace {

std::shared_ptr<TrialEvaluator> evaluatorFor(std::shared_ptr<const Registry> registry)
{
    const QString exp = QStringLiteral(BEBAL_SOURCE_DIR "/examples/construction/construction-4.exp");
    auto loaded = loadExperiment(exp, std::move(registry));
    if (!loaded) {
        for (const Diagnostic& d : loaded.error())
            std::fprintf(stderr, "%s\n", qPrintable(d.toString()));
        std::exit(1);
    }
    auto evaluator = TrialEvaluator::create(*loaded);
    if (!evaluator) {
        std::fprintf(stderr, "cannot evaluate %s\n", qPrintable(exp));
        std::exit(1);
    }
    return *evaluator;
}

} // namespace

int main(int argc, char** argv)
{
#ifdef BEBAL_COMPASS_PLUGIN
    std::string plugin = BEBAL_COMPASS_PLUGIN;
#else
    std::string plugin;
#endif
    int trials = 8;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--plugin" && i + 1 < argc)
            plugin = argv[++i];
        else if (arg == "--trials" && i + 1 < argc)
            trials = std::atoi(argv[++i]);
        else {
            std::fprintf(stderr, "usage: bench_plugin_overhead [--plugin FILE] [--trials N]\n");
            return 2;
        }
    }
    if (plugin.empty() || trials < 1) {
        std::fprintf(stderr, "bench_plugin_overhead: give --plugin FILE and --trials N >= 1\n");
        return 2;
    }
    auto withPlugin = Registry::createDefault();
    if (auto loaded = PluginLoader(*withPlugin).load({QString::fromStdString(plugin)}); !loaded) {
        std::fprintf(stderr, "%s\n", qPrintable(loaded.error().toString()));
        return 1;
    }
    const auto plain = evaluatorFor(Registry::createDefault());
    const auto extended = evaluatorFor(withPlugin);
    // No genes: every variable keeps its .var value (TrialEvaluator::variablesFor()).
    const std::vector<double> genes;
    double seconds[2] = {0, 0};
    double simSeconds[2] = {0, 0};
    bool same = true;
    for (int t = 0; t < trials; ++t) {
        double fitness[2] = {0, 0};
        for (int k = 0; k < 2; ++k) {
            const int which = (t + k) % 2; // alternate which goes first
            const auto& e = which == 0 ? plain : extended;
            const auto start = std::chrono::steady_clock::now();
            const Evaluation r = e->evaluate(genes, static_cast<std::uint64_t>(1000 + t));
            seconds[which] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            simSeconds[which] += r.simTime;
            fitness[which] = r.failed ? -1 : r.fitness;
        }
        same = same && fitness[0] == fitness[1] && simSeconds[0] == simSeconds[1];
    }
    const double robotSteps = simSeconds[0] / plain->setup().interval * static_cast<double>(plain->setup().robotOfController.size());
    std::printf("plugin overhead: construction-4 (4 robots), %d trials of the .var's values, each run with and without %s loaded\n", trials,
                plugin.c_str());
    std::printf("  without plugins: %.3f s (%.0f robot-steps/s)\n", seconds[0], robotSteps / seconds[0]);
    std::printf("  with a plugin:   %.3f s (%.0f robot-steps/s)\n", seconds[1], robotSteps / seconds[1]);
    std::printf("  ratio with/without: %.3f; identical outcomes: %s\n", seconds[1] / seconds[0], same ? "yes" : "NO");
    return same ? 0 : 1;
}
