# Trial runner, metrics and fitness expressions (sits on sim, below evolve).
set(BEBAL_EXPERIMENT_SOURCES
  fitnessexpression.h fitnessexpression.cpp
  fitnessbreakdown.h fitnessbreakdown.cpp
  trial.h trial.cpp
  trialrobotio.h
  trialfunctionvalues.h trialfunctionvalues.cpp
  runlength.h runlength.cpp
  movementlog.h movementlog.cpp
  heatmap.h heatmap.cpp
  videofile.h videofile.cpp
  trialmovementlog.h trialmovementlog.cpp
  setup.h setup.cpp
  startposes.h startposes.cpp
  devicecheck.h devicecheck.cpp
  livesession.h livesession.cpp
  behaviourtimeline.h behaviourtimeline.cpp
  livetrace.h livetrace.cpp
  breakpoints.h breakpoints.cpp
  controllertemplate.h controllertemplate.cpp
  sweep.h sweep.cpp
  starterexperiment.h starterexperiment.cpp
  experimentloader.h experimentloader.cpp
  project.h projectloader.h projectloader.cpp
)
add_library(bebal_experiment STATIC ${BEBAL_EXPERIMENT_SOURCES})
add_library(bebal::experiment ALIAS bebal_experiment)
target_link_libraries(bebal_experiment PUBLIC bebal::control bebal::sim Qt6::Core PRIVATE muparser::muparser)
# VideoFile writes videos through OpenCV's videoio (FFmpeg/GStreamer backends; Debian's libopencv-dev has it).
target_link_libraries(bebal_experiment PRIVATE opencv_core opencv_imgproc opencv_videoio)
