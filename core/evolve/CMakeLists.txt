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
  statistics.h statistics.cpp
  summary.h summary.cpp
  summarychart.h summarychart.cpp
  sweeprunner.h sweeprunner.cpp
)
add_library(bebal::evolve ALIAS bebal_evolve)
target_link_libraries(bebal_evolve PUBLIC bebal::formats bebal::control bebal::experiment Qt6::Core Threads::Threads)
# The summary's PNG chart is drawn with OpenCV, so the headless build needs no Qt Gui.
target_link_libraries(bebal_evolve PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)

# MPI master-worker evaluation and sweeps (only with -DBEBAL_WITH_MPI=ON; docs/cluster.md).
# Its own library, so nothing else in the core sees mpi.h.
if(BEBAL_WITH_MPI)
  add_library(bebal_mpi STATIC
    mpisession.h mpisession.cpp
    mpiwire.h mpitransport.h
    mpievaluator.h mpievaluator.cpp
    mpisweep.h mpisweep.cpp
  )
  add_library(bebal::mpi ALIAS bebal_mpi)
  # On the shared core (never the evolve floor beside it: two copies).
  target_link_libraries(bebal_mpi PUBLIC bebal::core PRIVATE MPI::MPI_CXX)
  # The C API only: the deprecated C++ bindings are neither needed nor warning-free.
  target_compile_definitions(bebal_mpi PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()
