# The genetic algorithm: operators, worker pool, run logs, checkpoints, the evolution loop.
add_library(bebal_evolve STATIC
  evaluator.h evaluator.cpp
  geneticoperators.h geneticoperators.cpp
  generationstats.h
  evaluatorpool.h evaluatorpool.cpp
  watchedevaluator.h watchedevaluator.cpp
  runlog.h runlog.cpp
  checkpoint.h checkpoint.cpp
  evolution.h evolution.cpp
  trialevaluator.h trialevaluator.cpp
  movementrecorder.h movementrecorder.cpp
)
add_library(bebal::evolve ALIAS bebal_evolve)
find_package(Threads REQUIRED)
target_link_libraries(bebal_evolve PUBLIC bebal::formats bebal::control bebal::experiment Qt6::Core Threads::Threads)
