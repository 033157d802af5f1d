// Test helper for tst_resume: runs the quadratic evolution slowly, so that the test can kill it
// part-way. Usage: evolve_child LOG_FOLDER GENERATIONS. Prints the run folder on the first line.

#include "core/evolve/evolution.h"

#include "syntheticevaluator.h"

#include <QCoreApplication>

#include <cstdio>

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments();
    if (args.size() != 3) {
        std::fprintf(stderr, "usage: evolve_child LOG_FOLDER GENERATIONS\n");
        return 2;
    }
    bebal::ExperimentFile settings = bebal::test::quadraticSettings(args[1]);
    settings.generations = args[2].toInt();
    // 3 ms per trial: 72 ms per generation, slow enough to kill in the middle of a run.
    auto evolution = bebal::Evolution::create(settings, bebal::test::quadraticVars(),
                                              std::make_shared<bebal::test::QuadraticEvaluator>(0, 3000));
    if (!evolution) {
        std::fprintf(stderr, "%s\n", qPrintable(evolution.error()));
        return 1;
    }
    std::printf("%s\n", qPrintable(evolution->runDirectory()));
    std::fflush(stdout);
    const auto outcome = evolution->run();
    if (!outcome) {
        std::fprintf(stderr, "%s\n", qPrintable(outcome.error()));
        return 1;
    }
    return 0;
}
